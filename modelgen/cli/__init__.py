"""The command-line interface: the one place where errors become messages and exit codes."""

from __future__ import annotations

from . import (
    beyond,  # noqa: F401  (registers units, linearize, tf, analog, simulate)
    check,  # noqa: F401  (registers `modelgen check`)
    commands,  # noqa: F401  (registers the commands on app)
    latex,  # noqa: F401  (registers `modelgen latex`)
)
from .app import app, main

__all__ = ["app", "main"]
