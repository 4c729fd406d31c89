"""The grade command: grade a class's submissions (or one student's, as an autograder) against
an assignment file, and write the gradebooks, autograder results and feedback files.

Exit 0 when every required item of every student is right, 1 when something is wrong,
missing, unreadable or left for the instructor, 2 when the run cannot start (a bad assignment,
bad flags, no submissions), 130 when interrupted (what was graded is still written).
"""

from __future__ import annotations

import os
import sys
from typing import Annotated, Any

import typer

from modelgen.cli.app import (
    EXIT_BAD_INPUT,
    EXIT_OK,
    EXIT_WRONG,
    PlainOption,
    app,
    emit,
    fail,
    guarded,
    say,
)

_FORMATS = "text, canvas, moodle, json, gradescope, prairielearn, markdown, latex, feedback"


@app.command()
def grade(
    assignment: Annotated[
        str, typer.Argument(metavar="ASSIGNMENT", help="The assignment file (YAML).")
    ],
    submissions: Annotated[
        str,
        typer.Argument(
            metavar="SUBMISSIONS",
            help="A folder of submissions: a file per student (all problems), or a folder per "
            "student (a file per problem). With --submission: one student's file or folder.",
        ),
    ],
    fmt: Annotated[
        str, typer.Option("--format", "-f", metavar="NAME", help=f"Standard output: {_FORMATS}.")
    ] = "text",
    report: Annotated[
        list[str] | None,
        typer.Option(
            "--report",
            metavar="NAME=PATH",
            help="Also write a report (repeatable): canvas=grades.csv, json=report.json; a "
            "per-student one (markdown, latex, gradescope, ...) into the folder PATH, or the "
            "file PATH with --submission.",
        ),
    ] = None,
    one: Annotated[
        bool,
        typer.Option(
            "--submission",
            help="SUBMISSIONS is one student's submission (an autograder: Gradescope, "
            "PrairieLearn).",
        ),
    ] = False,
    jobs: Annotated[
        int,
        typer.Option("--jobs", "-j", min=1, help="Worker processes (at most the cores)."),
    ] = os.cpu_count() or 1,
    file_time_limit: Annotated[
        float,
        typer.Option("--file-time-limit", min=0.0, help="Seconds allowed per file (0: none)."),
    ] = 5.0,
    file_memory_limit: Annotated[
        float,
        typer.Option(
            "--file-memory-limit", min=0.0, help="Megabytes a worker may use per file (0: none)."
        ),
    ] = 1500.0,
    time_limit: Annotated[
        float,
        typer.Option("--time-limit", min=0.0, help="Seconds allowed per answer (0: no limit)."),
    ] = 5.0,
    latex: Annotated[
        bool, typer.Option("--latex", help="Read every answer as LaTeX (default: detect).")
    ] = False,
    numbers_symbols: Annotated[
        bool,
        typer.Option(
            "--symbols",
            help="Numbers must stay symbols: 9.81 written for g is wrong (default: right, "
            "with a note; a spec's check: {numbers: symbols}).",
        ),
    ] = False,
    plain: PlainOption = False,
) -> None:
    """Grade every submission against ASSIGNMENT: points per item, gradebooks, feedback."""

    def action() -> int:
        from modelgen.check.gradebook import RENDERERS

        targets = _targets(report or [], RENDERERS)
        if fmt not in RENDERERS:
            fail(f"--format: error: no such format '{fmt}'; the formats are {_FORMATS}")
        from modelgen.check.assignment import read_assignment

        chosen = read_assignment(assignment)
        _refuse_inputs(targets, [assignment, *(p.spec for p in chosen.problems)], submissions)
        grades = _grade(
            chosen,
            submissions,
            one,
            jobs,
            file_time_limit,
            file_memory_limit,
            time_limit,
            latex,
            plain,
            "symbols" if numbers_symbols else None,
        )
        from modelgen.check.gradebook import render_each
        from modelgen.check.gradebook.tables import identity_notes

        if not grades.students and not grades.stopped:
            fail(f"{submissions}: error: no submissions (*.yaml files or folders)")
        for name, path in targets:
            renderer = RENDERERS[name]
            _write(renderer, path, grades, one, render_each)
        renderer = RENDERERS[fmt]
        if renderer.per_student:
            for text in render_each(renderer, grades).values():
                emit(text, None)
        else:
            emit(renderer.whole(grades), None)  # type: ignore[misc]
        if fmt != "text" and {fmt, *(name for name, _ in targets)} & {"canvas", "moodle"}:
            # The summary (standard output's default) holds them; a gradebook alone does not.
            for note in identity_notes(grades):
                say(f"note: {note}")
        if grades.stopped == "interrupted":
            say("interrupted: the reports hold what was graded before")
            return 130
        if grades.stopped:
            say(f"{grades.stopped}: the reports hold what was graded before")
        if not grades.students:
            say(f"{submissions}: error: no submissions (*.yaml files or folders)")
            return EXIT_BAD_INPUT
        return EXIT_OK if grades.all_right else EXIT_WRONG

    # No overall time limit: each file has its own, and a class may take as long as it takes.
    guarded(action, seconds=0)


def _targets(reports: list[str], renderers: dict[str, Any]) -> list[tuple[str, str]]:
    targets = []
    for given in reports:
        name, _, path = given.partition("=")
        if not path or name not in renderers:
            fail(f"--report: error: give NAME=PATH, NAME one of {_FORMATS}; not '{given}'")
        targets.append((name, path))
    return targets


def _refuse_inputs(targets: list[tuple[str, str]], files: list[str], submissions: str) -> None:
    """No report may be written over the assignment, its specs, or into the submissions."""
    inputs = os.path.realpath(submissions)
    read = {os.path.realpath(path) for path in files}
    for name, path in targets:
        real = os.path.realpath(path)
        if real in read or real == inputs or real.startswith(inputs + os.sep):
            fail(f"--report: error: {name}={path} would write over the input; write elsewhere")


def _grade(
    chosen: Any,
    submissions: str,
    one: bool,
    jobs: int,
    file_time_limit: float,
    file_memory_limit: float,
    time_limit: float,
    latex: bool,
    plain: bool,
    numbers: str | None = None,
) -> Any:
    from modelgen.api import build
    from modelgen.check.checker import Checker
    from modelgen.check.homework import Grader, grade_class
    from modelgen.limits import time_limit as bounded_time
    from modelgen.limits import time_limit_seconds

    # The specs are the instructor's; they still get the configured limit to be derived.
    with bounded_time(time_limit_seconds(), "the assignment's specs"):
        checkers = {
            p.name: Checker(build(p.spec), time_limit or None, numbers=numbers)
            for p in chosen.problems
        }
    grader = Grader(chosen, checkers, latex, file_time_limit)
    if plain or not sys.stderr.isatty():
        return grade_class(grader, submissions, one, jobs, None, file_memory_limit)
    from rich.console import Console
    from rich.progress import Progress

    # On standard error: standard output holds the report, which may be redirected.
    with Progress(console=Console(stderr=True), transient=True) as bar:
        task = bar.add_task("grading", total=None)
        return grade_class(
            grader,
            submissions,
            one,
            jobs,
            lambda done, total: bar.update(task, completed=done, total=total),
            file_memory_limit,
        )


def _write(renderer: Any, path: str, grades: Any, one: bool, render_each: Any) -> None:
    from modelgen.files import write_output

    flag = "--report"
    if not renderer.per_student:
        write_output(path, renderer.whole(grades), flag)
        return
    files = render_each(renderer, grades)
    if one and len(files) == 1 and not os.path.isdir(path):
        write_output(path, next(iter(files.values())), flag)
        return
    if os.path.exists(path) and not os.path.isdir(path):
        fail(
            f"--report: error: {renderer.name}={path} is a file; per-student reports go in a folder"
        )
    try:
        os.makedirs(path, exist_ok=True)
    except OSError as error:
        fail(
            f"--report: error: {renderer.name}={path}: cannot make the folder "
            f"({error.strerror or error}); give a folder that can be written"
        )
    for name, text in files.items():
        write_output(os.path.join(path, name), text, flag)
