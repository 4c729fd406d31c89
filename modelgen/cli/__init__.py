"""The command-line interface: the one place where errors become messages and exit codes."""
from __future__ import annotations

from .app import app, main
from . import commands  # noqa: F401,E402  (registers the commands on app)
from . import check  # noqa: F401,E402  (registers `modelgen check`)
from . import latex  # noqa: F401,E402  (registers `modelgen latex`)
from . import beyond  # noqa: F401,E402  (registers units, linearize, tf, analog, simulate)

__all__ = ["app", "main"]
