"""The command-line interface: the one place where errors become messages and exit codes."""

from __future__ import annotations

from modelgen.cli import (
    analyses,  # noqa: F401  (registers units, linearize, tf, analog)
    check,  # noqa: F401  (registers `modelgen check`)
    commands,  # noqa: F401  (registers the commands on app)
    draw_command,  # noqa: F401  (registers `modelgen draw`)
    fit_command,  # noqa: F401  (registers `modelgen fit`)
    grade,  # noqa: F401  (registers `modelgen grade`)
    latex_command,  # noqa: F401  (registers `modelgen latex`)
    simulate_command,  # noqa: F401  (registers `modelgen simulate`)
)
from modelgen.cli.app import app, main

__all__ = ["app", "main"]
