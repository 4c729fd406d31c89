"""The check command: grade answers (one submission, or a folder of them) against a spec.

Exit 0 when every answer checked is right, 1 when something is wrong (or undecided, or a file
of a batch could not be graded), 2 for bad input (a malformed answer, with a caret).
"""

from __future__ import annotations

import math
import sys
from typing import Annotated, Any

import typer

from modelgen.cli.app import (
    EXIT_BAD_INPUT,
    EXIT_OK,
    EXIT_WRONG,
    Format,
    FormatOption,
    PlainOption,
    SpecArgument,
    app,
    emit,
    fail,
    file_flag,
    guarded,
    say,
    styled,
)
from modelgen.limits import MAX_TIME_LIMIT

BATCH_SECONDS_PER_FILE = 0.5
_COLOURS = {
    "correct": "green",
    "different_states": "green",
    "wrong": "red",
    "undecided": "yellow",
    "invalid": "red",
}


def _matrix(name: str) -> Any:
    return typer.Option(
        f"--{name}", metavar="MATRIX", help=f"The matrix {name}, as [[a, b], [c, d]]."
    )


@app.command()
def check(
    spec: SpecArgument,
    ode: Annotated[
        list[str] | None,
        typer.Option("--ode", metavar="EQ", help="A governing ODE (repeat for a system)."),
    ] = None,
    state: Annotated[
        list[str] | None,
        typer.Option("--state", metavar="EQ", help="A state equation x1' = ... (repeat)."),
    ] = None,
    output: Annotated[
        list[str] | None,
        typer.Option("--output", metavar="EQ", help="An output equation y = ... (repeat)."),
    ] = None,
    states: Annotated[
        str | None,
        typer.Option(
            "--states",
            metavar="DEFS",
            help="Your state definitions, as \"x1=q, x2=q'\" (default: the spec's); "
            "fixed: only the spec's states are right.",
        ),
    ] = None,
    a: Annotated[str | None, _matrix("A")] = None,
    b: Annotated[str | None, _matrix("B")] = None,
    c: Annotated[str | None, _matrix("C")] = None,
    d: Annotated[str | None, _matrix("D")] = None,
    e: Annotated[str | None, _matrix("E")] = None,
    f: Annotated[str | None, _matrix("F")] = None,
    k: Annotated[
        str | None,
        typer.Option("--K", metavar="VECTOR", help="The constant forcing K of x' = Ax + Bu + K."),
    ] = None,
    at: Annotated[
        str | None,
        typer.Option(
            "--at",
            metavar="POINT",
            help='The matrices are a linearization at POINT, as "theta=0, u=0".',
        ),
    ] = None,
    classification: Annotated[
        str | None,
        typer.Option(
            "--classification", metavar="TEXT", help='e.g. "nonlinear, time-invariant" or LTI.'
        ),
    ] = None,
    order: Annotated[
        str | None, typer.Option("--order", metavar="N", help="The order (2, or second).")
    ] = None,
    initial_conditions: Annotated[
        str | None,
        typer.Option("--initial-conditions", metavar="LIST", help='e.g. "q(0), q\'(0)".'),
    ] = None,
    answers: Annotated[
        str | None,
        typer.Option(
            "--answers",
            metavar="FILE",
            help="A YAML file of answers (keys: ode, state, output, "
            "states, A..F, K, at, linearized, classification, order, "
            "initial_conditions).",
            callback=file_flag("and give the answers as flags (--ode ...)"),
        ),
    ] = None,
    answers_dir: Annotated[
        str | None,
        typer.Option(
            "--answers-dir",
            metavar="DIR",
            help="Grade every *.yaml answers file in DIR.",
            callback=file_flag("and give the answers as flags (--ode ...)", "folder"),
        ),
    ] = None,
    latex: Annotated[
        bool, typer.Option("--latex", help="Read every answer as LaTeX (default: detect).")
    ] = False,
    numbers_symbols: Annotated[
        bool,
        typer.Option(
            "--symbols",
            help="Numbers must stay symbols: 9.81 written for g is wrong (default: right, "
            "with a note; the spec's check: {numbers: symbols}).",
        ),
    ] = False,
    fmt: FormatOption = Format.text,
    report: Annotated[
        str | None,
        typer.Option(
            "--report",
            metavar="FILE",
            help="Also write the results to FILE.csv or FILE.json (atomically).",
            callback=file_flag("for no report"),
        ),
    ] = None,
    jobs: Annotated[
        int,
        typer.Option(
            "--jobs", "-j", min=1, help="Worker processes for --answers-dir (at most the cores)."
        ),
    ] = 2,
    time_limit: Annotated[
        float,
        typer.Option("--time-limit", min=0.0, help="Seconds allowed per answer (0: no limit)."),
    ] = 5.0,
    plain: PlainOption = False,
) -> None:
    """Check answers against the model derived from SPEC, naming each fault."""
    given = {
        "ode": ode,
        "state": state,
        "output": output,
        "states": states,
        "A": a,
        "B": b,
        "C": c,
        "D": d,
        "E": e,
        "F": f,
        "K": k,
        "at": at,
        "classification": classification,
        "order": order,
        "initial_conditions": initial_conditions,
    }

    def action() -> int:
        from modelgen.files import shown

        if report and not report.endswith((".csv", ".json")):
            fail(
                f"--report: error: the report file must end in .csv or .json, not '{shown(report)}'"
            )
        if not math.isfinite(time_limit) or time_limit > MAX_TIME_LIMIT:
            fail(
                f"--time-limit: error: give a number of seconds from 0 to "
                f"{MAX_TIME_LIMIT:g} (0: no limit), not {time_limit:g}"
            )
        if report:
            from modelgen.files import check_writable

            check_writable(report, "--report", [spec, answers or "", *_folder_files(answers_dir)])
        sources = [bool(answers), bool(answers_dir), any(v for v in given.values())]
        if sum(sources) > 1:
            fail("error: give answers one way: options, --answers FILE, or --answers-dir DIR")
        from modelgen.api import checker_for

        checker = checker_for(spec, time_limit or None, "symbols" if numbers_symbols else None)
        if answers_dir:
            return _batch(checker, spec, answers_dir, latex, jobs, fmt, report, plain)
        return _single(checker, spec, answers, given, latex, fmt, report, plain)

    seconds = None
    if answers_dir:
        from modelgen.check.grade import count_files
        from modelgen.limits import time_limit_seconds

        # The run's limit scales with the batch (each file also has its own limit); what was
        # graded before it passes is still reported.
        configured = time_limit_seconds()
        seconds = configured and configured + BATCH_SECONDS_PER_FILE * count_files(answers_dir)
    guarded(action, seconds)


def _single(
    checker: Any,
    spec: str,
    answers: str | None,
    given: dict[str, Any],
    latex: bool,
    fmt: Format,
    report: str | None,
    plain: bool,
) -> int:
    from modelgen.check import report as reports
    from modelgen.check.read.answers import from_options, read_answers

    submission = read_answers(answers, latex) if answers else from_options(given, latex)
    grade = checker.check(submission)
    # The results first: a report that cannot be written loses none of them.
    if fmt is Format.json:
        emit(reports.dumps({"spec": spec, **reports.grade_dict(grade)}), None)
    elif styled(plain):
        _print_styled(grade)
    else:
        emit(reports.grade_text(grade), None)
    if report:
        _write_report(report, spec, [grade])
    return EXIT_OK if grade.all_right else EXIT_WRONG


def _print_styled(grade: Any) -> None:
    from rich.console import Console
    from rich.text import Text

    from modelgen.check.verdict import VERDICT_WORDS
    from modelgen.errors import printable

    console = Console(highlight=False, soft_wrap=True)
    for result in grade.results:
        head = Text(f"{result.label}: ", style="bold")
        head.append(printable(result.answer))
        console.print(head)
        colour = _COLOURS.get(result.verdict, "")
        if result.faults:
            console.print(Text(f"  {VERDICT_WORDS[result.verdict]}:", style=colour))
            for fault in result.faults:
                console.print(Text(f"    - {printable(fault.message)}"))
        else:
            console.print(Text(f"  {printable(result.message)}", style=colour))
    console.print(Text(f"score: {grade.passed}/{grade.total} answers right", style="bold"))


def _batch(
    checker: Any,
    spec: str,
    folder: str,
    latex: bool,
    jobs: int,
    fmt: Format,
    report: str | None,
    plain: bool,
) -> int:
    from modelgen.check import report as reports
    from modelgen.check.grade import grade_folder
    from modelgen.files import shown

    show_progress = (
        not plain and sys.stderr is not None and sys.stderr.isatty() and fmt is Format.text
    )
    if show_progress:
        from rich.console import Console
        from rich.progress import Progress

        # On standard error: standard output holds the report, which may be redirected.
        with Progress(console=Console(stderr=True), transient=True) as bar:
            task = bar.add_task("grading", total=None)
            batch = grade_folder(
                checker,
                spec,
                folder,
                latex,
                jobs,
                lambda done, total: bar.update(task, completed=done, total=total),
            )
    else:
        batch = grade_folder(checker, spec, folder, latex, jobs)
    grades = list(batch.grades)
    for note in batch.notes:
        say(note)
    if batch.stopped:
        say(f"{batch.stopped}: the files not reached are listed as not graded")
    if fmt is Format.json:
        emit(reports.batch_json(spec, grades), None)
    else:
        if styled(plain):
            _print_table(grades)
        else:
            emit(reports.table_text(grades), None)
        emit(reports.summary_line(grades) + reports.errors_text(grades), None)
    if report and grades:
        _write_report(report, spec, grades)
    if batch.stopped == "interrupted":
        return 130
    if not grades:
        say(f"{shown(folder)}: error: no answers files (*.yaml) in the folder")
        return EXIT_BAD_INPUT
    return EXIT_OK if batch.all_right else EXIT_WRONG


def _print_table(grades: list[Any]) -> None:
    from rich.console import Console
    from rich.table import Table
    from rich.text import Text

    from modelgen.check import report as reports

    header, rows = reports.table(grades)
    table = Table(show_edge=False, header_style="bold", pad_edge=False)
    for column in header:
        table.add_column(column)
    styles = {"ok": "green", "ok*": "green", "wrong": "red", "?": "yellow"}
    for row in rows:
        table.add_row(*(Text(cell, style=styles.get(cell, "")) for cell in row))
    Console(highlight=False).print(table)


def _folder_files(folder: str | None) -> list[str]:
    import os

    from modelgen.check.read.files import list_folder

    if not folder or not os.path.isdir(folder):
        return []
    return [entry.path for entry in list_folder(folder).entries]


def _write_report(path: str, spec: str, grades: list[Any]) -> None:
    from modelgen.check import report as reports
    from modelgen.files import write_output

    text = reports.batch_csv(grades) if path.endswith(".csv") else reports.batch_json(spec, grades)
    write_output(path, text, "--report")
