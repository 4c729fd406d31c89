"""The commands in the order of the workflow (Lecture 2 §10), in groups, each with a one-line
description that fits the help's width: derive the model, check answers against it, analyse it
further, and manage specs. A command not in the table (a new one) is listed last under "Other"
until it is given its place here."""

from __future__ import annotations

from typer import _click
from typer.core import TyperGroup

# (group heading, ((command, one-line description), ...)); a command listed here but not
# registered (yet) is skipped.
GROUPS: tuple[tuple[str, tuple[tuple[str, str], ...]], ...] = (
    (
        "Derive the model",
        (
            ("derive", "ODEs with their derivation, classification, state form"),
            ("classify", "order, initial conditions, linearity, time variance"),
            ("state", "state form x' = f(x,u,d), y = h(x,u,d); A..F if LTI"),
            ("latex", "the equations as LaTeX, or a write-up (--standalone)"),
            ("draw", "a figure of the system (SVG, TikZ, PNG)"),
        ),
    ),
    (
        "Check answers",
        (
            ("check", "check a student's answers against the model"),
            ("grade", "grade a folder of submissions"),
        ),
    ),
    (
        "Analyse further",
        (
            ("units", "check that every term has one dimension"),
            ("linearize", "linearize about a point, or list the equilibria"),
            ("tf", "transfer functions: poles, zeros, DC gain, ωn, ζ"),
            ("analog", "the analogous spec in another domain (Table 3)"),
            ("simulate", "the response in time (CSV, plots; the sim extra)"),
            ("fit", "estimate parameters from measured data"),
        ),
    ),
    (
        "Specs",
        (
            ("models", "list the bundled models"),
            ("new", "start a spec from a bundled model"),
            ("validate", "check a spec and report every error in it"),
            ("schema", "the JSON Schema of the spec format"),
            ("completion", "the shell completion script (bash, zsh, fish)"),
        ),
    ),
)


def ordered(registered: list[str]) -> list[tuple[str, list[tuple[str, str | None]]]]:
    """The registered commands by group, in the table's order; unlisted ones under "Other"."""
    present = set(registered)
    listed = {name for _, rows in GROUPS for name, _ in rows}
    groups: list[tuple[str, list[tuple[str, str | None]]]] = [
        (heading, [(name, line) for name, line in rows if name in present])
        for heading, rows in GROUPS
    ]
    groups.append(("Other", [(name, None) for name in registered if name not in listed]))
    return [(heading, rows) for heading, rows in groups if rows]


class WorkflowGroup(TyperGroup):
    """The root command: its commands listed and helped in the workflow's order and groups."""

    def list_commands(self, ctx: _click.Context) -> list[str]:
        return [name for _, rows in ordered(list(self.commands)) for name, _ in rows]

    def format_commands(self, ctx: _click.Context, formatter: _click.HelpFormatter) -> None:
        for heading, rows in ordered(list(self.commands)):
            command_rows = []
            for name, line in rows:
                command = self.commands[name]
                if not command.hidden:
                    command_rows.append((name, line or command.get_short_help_str(60)))
            if command_rows:
                with formatter.section(heading):
                    formatter.write_dl(command_rows)
