"""Every answer graded on its own: an answer that cannot be read, or not decided in time, is
that item's error (its file:line:col, what to do, a caret), and the others are graded without
it. The checker compares answers in groups (the state equations together), so an error is
traced to the answer written where it points, or else to the one that fails when checked alone.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import replace

from modelgen.check.read.answers import KINDS, Answer, Submission, Unreadable, unreadable
from modelgen.check.verdict import INVALID, Fault, Grade, Result
from modelgen.errors import ErrorList, Location, ModelgenError
from modelgen.limits import LimitExceeded

Check = Callable[[Submission], tuple[Result, ...]]


def check_errors(error: ModelgenError) -> str:
    """A submission's error as one report line."""
    return error.render().splitlines()[0] if error.render() else str(error)


def each_answer(check: Check, submission: Submission) -> Grade:
    """Every answer of the submission; an answer that cannot be read (or decided in time) is
    that item's error, and the others are graded without it."""
    started = time.perf_counter()
    invalid = [_invalid(u) for u in submission.unreadable]
    remaining = submission
    results: tuple[Result, ...] = ()
    while remaining.answers:
        try:
            results = check(remaining)
            break
        except LimitExceeded:
            raise  # the run's own limit (an answer's own is a located ModelgenError): it ends
        except ModelgenError as error:
            culprit = _culprit(check, remaining, error)
            if culprit is None:
                return Grade(
                    submission.source,
                    submission.student,
                    tuple(invalid),
                    error=check_errors(error),
                    seconds=time.perf_counter() - started,
                )
            invalid.append(_invalid(unreadable(error, culprit.label, culprit.kind, culprit.text)))
            left = tuple(a for a in remaining.answers if a is not culprit)
            remaining = replace(remaining, answers=left, withdrawn=(*remaining.withdrawn, culprit))
    # An answer that could not be read is not also "missing" from the equations.
    unread = {r.kind for r in invalid}
    written = {a.label for a in submission.answers}
    results = tuple(
        r
        for r in results
        if not (
            r.kind in unread
            and r.label not in written
            and r.faults
            and all(f.kind == "missing_equation" for f in r.faults)
        )
    )
    # The unreadable answers among the graded ones, in the order of the answer kinds.
    order = {answer.label: index for index, answer in enumerate(submission.answers)}
    merged = sorted(
        [*results, *invalid], key=lambda r: (_kind_rank(r.kind), order.get(r.label, len(order)))
    )
    return Grade(
        submission.source,
        submission.student,
        tuple(merged),
        seconds=time.perf_counter() - started,
    )


def _culprit(check: Check, submission: Submission, error: ModelgenError) -> Answer | None:
    """The answer an error belongs to: the one written where the error points, else the
    one that fails when checked alone (with the state definitions)."""
    where = _first_location(error)
    if where is not None:
        placed = [
            a
            for a in submission.answers
            if a.loc.file == where.file
            and a.loc.line <= where.line <= a.loc.line + a.text.count("\n")
            and (a.loc.line < where.line or a.loc.column <= where.column)
        ]
        if placed:
            return max(placed, key=lambda a: (a.loc.line, a.loc.column))
    definitions = submission.definitions
    for answer in submission.answers:
        alone = (answer,) if answer is definitions or definitions is None else (definitions, answer)
        try:
            check(replace(submission, answers=alone))
        except ModelgenError:
            return answer
    return None


def _invalid(item: Unreadable) -> Result:
    return Result(
        item.label,
        item.kind,
        item.text,
        INVALID,
        item.error,
        (Fault("unreadable", item.error),),
        item.excerpt,
    )


def _kind_rank(kind: str) -> int:
    return KINDS.index(kind) if kind in KINDS else len(KINDS)


def _first_location(error: ModelgenError) -> Location | None:
    if isinstance(error, ErrorList) and error.errors:
        return error.errors[0].location
    return error.location
