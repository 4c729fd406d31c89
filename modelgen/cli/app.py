"""The typer app, the error boundary and output helpers shared by every command.

Nothing here imports sympy at module level: ``modelgen --help`` stays fast.
"""

from __future__ import annotations

import gc
import os
import sys
from collections.abc import Callable
from enum import Enum
from typing import Annotated, Any, NoReturn

import typer

from modelgen import __version__

EXIT_OK, EXIT_WRONG, EXIT_BAD_INPUT, EXIT_INTERNAL = 0, 1, 2, 3

app = typer.Typer(
    name="modelgen",
    help="Derive governing ODEs, classification and state form of lumped physical systems "
    "from a YAML spec.",
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    # Plain click help: typer's rich help imports rich.markdown and pygments, which costs more
    # than the whole start-up budget of --help.
    rich_markup_mode=None,
    context_settings={"help_option_names": ["-h", "--help"]},
)


class Format(str, Enum):
    text = "text"
    json = "json"


FormatOption = Annotated[Format, typer.Option("--format", "-f", help="Output format.")]
PlainOption = Annotated[bool, typer.Option("--plain", help="Plain text, no colour or styling.")]
OutputOption = Annotated[
    str | None,
    typer.Option(
        "--output",
        "-o",
        metavar="FILE",
        help="Write to FILE (atomically) instead of standard output.",
    ),
]
SpecArgument = Annotated[str, typer.Argument(metavar="SPEC", help="The model's YAML spec.")]
Many = list[str] | None
SetOption = Annotated[
    Many,
    typer.Option(
        "--set",
        metavar="NAME=VALUE",
        help="Put a parameter to a value or an expression of the "
        "others before deriving (a limiting case: --set b=0). Repeatable.",
    ),
]


def _version(value: bool) -> None:
    if value:
        typer.echo(f"modelgen {__version__}")
        raise typer.Exit(EXIT_OK)


@app.callback()
def _root(
    version: Annotated[
        bool,
        typer.Option(
            "--version", callback=_version, is_eager=True, help="Show the version and exit."
        ),
    ] = False,
) -> None:
    """modelgen: from a physical system to a dynamic model (Lecture 2's workflow)."""


def fail(message: str, code: int = EXIT_BAD_INPUT) -> NoReturn:
    sys.stderr.write(message.rstrip("\n") + "\n")
    raise typer.Exit(code)


def guarded(action: Callable[[], int | None]) -> None:
    """Run a command: modelgen's errors become one-line messages and exit code 2."""
    from modelgen.errors import ModelgenError
    from modelgen.limits import bounded

    # A run builds many small, long-lived objects (tree nodes, sympy terms): freeze what the
    # imports made and collect the young generation less often, or the collector's full passes
    # make a 10,000-body chain 20 % slower and its growth superlinear (benchmarks/phases.py).
    gc.freeze()
    gc.set_threshold(50_000, 20, 100)
    try:
        # A time limit and memory cap (MODELGEN_TIME_LIMIT, MODELGEN_MEMORY_LIMIT_MB): no input
        # may hang a run or exhaust the machine.
        code = bounded(action)
    except ModelgenError as error:
        fail(error.render())
    except RecursionError:
        fail("error: input is nested too deeply to process")
    except MemoryError:
        fail("error: input is too large to process")
    except KeyboardInterrupt:
        fail("interrupted", 130)
    except (typer.Exit, typer.Abort, SystemExit):
        raise
    except Exception as error:
        fail(
            f"internal error: {type(error).__name__}: {error} (please report this with the "
            "spec that caused it)",
            EXIT_INTERNAL,
        )
    raise typer.Exit(code or EXIT_OK)


def styled(plain_flag: bool) -> bool:
    """Rich styling only on a terminal, never when piped, with NO_COLOR, or with --plain."""
    return not plain_flag and sys.stdout.isatty() and not os.environ.get("NO_COLOR")


def emit(text: str, output: str | None) -> None:
    if output:
        from modelgen.api import write_atomic

        write_atomic(output, text)
    else:
        sys.stdout.write(text)
        sys.stdout.flush()


def show_sections(sections: list[Any], plain_flag: bool, output: str | None) -> None:
    from modelgen.render.document import plain

    if output or not styled(plain_flag):
        emit(plain(sections), output)
        return
    from modelgen.cli.console import print_sections

    print_sections(sections)


def main() -> None:
    app()
