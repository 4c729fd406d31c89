"""Helpers for the check tests: one Checker per bundled model, built once per test run."""

from __future__ import annotations

import os
from functools import cache

from modelgen.api import build
from modelgen.check.checker import Checker
from modelgen.check.read.answers import from_options
from modelgen.check.verdict import Grade, Result
from tests.conftest import MODELS, model_path


def bundled() -> list[str]:
    return sorted(name[:-5] for name in os.listdir(MODELS) if name.endswith(".yaml"))


@cache
def checker(name: str) -> Checker:
    return Checker(build(model_path(name)))


def grade(name: str, latex: bool = False, **answers: object) -> Grade:
    return checker(name).check(from_options(answers, latex))  # type: ignore[arg-type]


def one(name: str, kind: str, text: str, **more: object) -> Result:
    """The result of a single answer (more: other answers it is given with, e.g. states)."""
    results = grade(
        name, **{kind: [text] if kind in ("ode", "state", "output") else text}, **more
    ).results
    return next(r for r in results if r.kind == kind and r.answer == text)


def messages(result: Result) -> list[str]:
    return [fault.message for fault in result.faults]


def invalid(graded: Grade) -> Grade:
    """Raise the first unreadable answer's error as a ModelgenError (per-item grading reports it
    as that item's INVALID result, with the other answers graded), so tests can read its
    message and location as they did when it stopped the whole check."""
    import re

    from modelgen.errors import Location, ModelgenError

    for result in graded.results:
        if result.verdict == "invalid":
            found = re.match(r"(.*?):(\d+):(\d+): error: (.*)", result.message)
            if found:
                where = Location(found[1], int(found[2]), int(found[3]))
                raise ModelgenError(found[4], where)
            raise ModelgenError(result.message.split("error: ", 1)[-1])
    if graded.error:
        raise ModelgenError(graded.error.split("error: ", 1)[-1])
    return graded
