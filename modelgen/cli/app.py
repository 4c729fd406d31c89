"""The typer app, the error boundary and output helpers shared by every command.

Nothing here imports sympy at module level: ``modelgen --help`` stays fast.
"""

from __future__ import annotations

import gc
import os
import re
import sys
from collections.abc import Callable
from enum import Enum
from typing import Annotated, Any, NoReturn

import typer

from modelgen import __version__
from modelgen.cli.groups import WorkflowGroup

EXIT_OK, EXIT_WRONG, EXIT_BAD_INPUT, EXIT_INTERNAL = 0, 1, 2, 3

app = typer.Typer(
    name="modelgen",
    cls=WorkflowGroup,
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


class Format(str, Enum):  # noqa: UP042  (typer shows a str-Enum choice by its value; a StrEnum is untested here)
    text = "text"
    json = "json"


def file_flag(
    instead: str, noun: str = "file"
) -> Callable[[typer.Context, typer.CallbackParam, Any], Any]:
    """The callback of a flag that names a file: an empty name (``-o ""``, a variable that
    expanded to nothing) is an error, not a quiet fall-back to what leaving the flag out does
    (``instead`` says what that is; ``noun`` what the flag names)."""

    def check(context: typer.Context, param: typer.CallbackParam, value: Any) -> Any:
        values = value if isinstance(value, list | tuple) else [value]
        if context.resilient_parsing or all(v is None or v.strip() for v in values):
            return value
        flag = max(param.opts, key=len)
        fail(
            f"{flag}: error: the {noun} name is empty; give a {noun} name, or leave out {flag} "
            + instead
        )

    return check


TO_STANDARD_OUTPUT = "to write to standard output"
FormatOption = Annotated[Format, typer.Option("--format", "-f", help="Output format.")]
PlainOption = Annotated[bool, typer.Option("--plain", help="Plain text, no colour or styling.")]
OutputOption = Annotated[
    str | None,
    typer.Option(
        "--output",
        "-o",
        metavar="FILE",
        help="Write to FILE (atomically) instead of standard output.",
        callback=file_flag(TO_STANDARD_OUTPUT),
    ),
]


def _spec_file(context: typer.Context, value: str) -> str:
    """SPEC as a file: a path wins over a bundled model's name (``modelgen derive pendulum``).
    While the shell completes a line, a SPEC typed so far is left as it is."""
    from modelgen.cli.specs import resolve

    if context.resilient_parsing:
        return value
    if not value.strip():
        fail(
            "SPEC: error: the spec's name is empty; give a spec file or a bundled model's name "
            "(see 'modelgen models')"
        )
    try:
        return resolve(value)
    except LookupError as error:
        fail(str(error))


def optional_spec_file(context: typer.Context, value: str | None) -> str | None:
    """An optional SPEC (``analog --table`` needs none), resolved as ``_spec_file`` does."""
    return None if value is None else _spec_file(context, value)


def complete_spec(incomplete: str) -> list[str]:
    """Shell completion of a spec: files and folders, then bundled names."""
    from modelgen.cli.specs import complete

    return complete(incomplete)


SpecArgument = Annotated[
    str,
    typer.Argument(
        metavar="SPEC",
        help="The model's YAML spec: a file, or a bundled model's name (see 'modelgen models').",
        callback=_spec_file,
        autocompletion=complete_spec,
    ),
]
OptionalSpecArgument = Annotated[
    str | None,
    typer.Argument(
        metavar="SPEC",
        help="The model's YAML spec: a file, or a bundled model's name (see 'modelgen models').",
        callback=optional_spec_file,
        autocompletion=complete_spec,
        show_default=False,
    ),
]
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
    say(message)
    raise typer.Exit(code)


_CONTROL = {i: f"\\x{i:02x}" for i in [*range(0x20), *range(0x7F, 0xA0)] if i not in (9, 10)}
_LONG_QUOTE = re.compile(r"'([^'\n]{80})[^'\n]+'")
_MAX_LINE = 2000  # the bundled models listed in one message take over 1000


def _short(line: str) -> str:
    """One line of a message, with its control characters escaped and an echo of user text
    (a quoted 980 KB value) cut to its first 80 characters."""
    line = _LONG_QUOTE.sub(lambda found: f"'{found.group(1)}...'", line.translate(_CONTROL))
    return line if len(line) <= _MAX_LINE else line[: _MAX_LINE - 3] + "..."


def say(message: str) -> None:
    """A message on standard error: no control character reaches the terminal raw (no escape
    sequence, no carriage return forging a line), and in the stream's own encoding."""
    from modelgen.files import encodable

    stream = sys.stderr
    if stream is None or getattr(stream, "closed", False):
        return
    text = "\n".join(_short(line) for line in message.rstrip("\n").split("\n")) + "\n"
    try:
        stream.write(encodable(text, stream))
        stream.flush()
    except (OSError, ValueError):
        pass  # standard error closed or broken: the exit code still tells


def guarded(action: Callable[[], int | None], seconds: float | None = None) -> None:
    """Run a command: modelgen's errors become one-line messages and exit code 2. ``seconds``
    replaces the configured time limit of the run (a batch's scales with it; 0: none)."""
    from modelgen.errors import ModelgenError
    from modelgen.files import forget_inputs
    from modelgen.limits import bounded

    forget_inputs()
    # A run builds many small, long-lived objects (tree nodes, sympy terms): freeze what the
    # imports made and collect the young and middle generations less often, or the collector's
    # full passes make a 10,000-body chain 20 % slower and the spec pass grow as N^1.16 (N^1.06
    # with these thresholds, benchmarks/phases.py; the 10,000-body run stays under 500 MB).
    gc.freeze()
    gc.set_threshold(100_000, 50, 1000)
    try:
        # A time limit and memory cap (MODELGEN_TIME_LIMIT, MODELGEN_MEMORY_LIMIT_MB): no input
        # may hang a run or exhaust the machine.
        code = bounded(action, seconds=seconds)
    except ModelgenError as error:
        fail(error.render())
    except RecursionError:
        fail("error: input is nested too deeply to process")
    except MemoryError:
        fail("error: input is too large to process")
    except KeyboardInterrupt:
        fail("interrupted", 130)
    except BrokenPipeError:
        # The reader went away (modelgen derive ... | head): quiet, as other tools are.
        _silence_stdout()
        raise typer.Exit(EXIT_OK) from None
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
    stream = sys.stdout
    return (
        not plain_flag
        and stream is not None  # closed by the caller (modelgen ... >&-): an error at emit
        and not getattr(stream, "closed", False)
        and stream.isatty()
        and not os.environ.get("NO_COLOR")
    )


def _silence_stdout() -> None:
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError, AttributeError):
        pass


def emit(text: str, output: str | None, flag: str = "--output") -> None:
    """Text to standard output, or to the file ``output`` (given by ``flag``) without
    destroying anything (modelgen.files.write_output: never an input, a device or a link)."""
    from modelgen.files import write_output, write_stdout

    if output:
        write_output(output, text, flag)
    else:
        write_stdout(text)


def show_sections(
    sections: list[Any], plain_flag: bool, output: str | None, flag: str = "--output"
) -> None:
    from modelgen.render.document import plain

    if output or not styled(plain_flag):
        emit(plain(sections), output, flag)
        return
    from modelgen.cli.console import print_sections

    print_sections(sections)


COMPLETE_VAR = "_MODELGEN_COMPLETE"


def main() -> None:
    """The ``modelgen`` command. The shell's completion script calls it with _MODELGEN_COMPLETE
    set; only then are the completion classes loaded, so ``--help`` does not pay for them."""
    if os.environ.get(COMPLETE_VAR):
        from typer.completion import completion_init

        completion_init()
    # The name the completion variable is made from, whether run as modelgen or python -m.
    app(prog_name="modelgen")
