"""Anticipated mistakes: wrong answers an instructor lists in the spec, each with the feedback
to give (as STACK's response trees and WeBWorK's answer hints do). A wrong answer equivalent to
one of them gets the instructor's words first."""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

import sympy

from modelgen.check.compare.equations import proportional_terms, read_equation
from modelgen.check.compare.feedback import best_scale, is_zero, order_key
from modelgen.check.kinds.classification import claims_of, conditions_of
from modelgen.check.kinds.state_equations import same, solve_answer
from modelgen.check.numeric import proportional
from modelgen.check.read.answers import MATRICES, Answer
from modelgen.check.read.parse import matrix
from modelgen.check.read.state_choice import Frame
from modelgen.check.read.vocabulary import parse_order
from modelgen.check.reference import Reference
from modelgen.errors import ExprError
from modelgen.expr.latex import looks_like_latex
from modelgen.expr.namespace import Entry
from modelgen.spec.model import Mistake


@dataclass(frozen=True)
class Prepared:
    kind: str
    feedback: str
    data: object  # the parsed wrong answer, in the form its kind compares


def kind_of(ref: Reference, mistake: Mistake) -> str:
    """The kind a mistake's answer is, when the spec does not say."""
    if mistake.kind:
        return mistake.kind
    text = mistake.answer
    if "=" in text:
        left = text.split("=", 1)[0].strip()
        if left in ref.outputs:
            return "output"
        names = "|".join(re.escape(s.name) for s in ref.model.state_space.states)
        if names and re.search(rf"(\\dot\{{?({names})\}}?|\b({names})')", left):
            return "state"
        return "ode"
    if re.search(r"\(\s*0\s*\)", text):
        return "initial_conditions"
    if re.fullmatch(r"\s*(\d+|first|second|third|fourth)(\s*-?\s*order)?\s*", text, re.IGNORECASE):
        return "order"
    return "classification"


def prepare(ref: Reference, frame: Frame) -> list[Prepared]:
    """Parse every mistake of the spec once; an unreadable one is an error in the spec."""
    prepared = []
    for mistake in ref.model.spec.mistakes:
        kind = kind_of(ref, mistake)
        answer = Answer(
            kind,
            mistake.answer,
            "mistake",
            mistake.loc,
            looks_like_latex(mistake.answer),
            from_spec=True,
        )
        prepared.append(Prepared(kind, mistake.feedback, data_of(ref, frame, answer)))
    return prepared


def data_of(ref: Reference, frame: Frame, answer: Answer) -> object:
    kind = answer.kind
    if kind == "ode":
        return read_equation(ref, answer)
    if kind in ("state", "output"):
        return _target(frame, answer)
    if kind in MATRICES:
        return matrix(answer, ref.namespace, ref)
    if kind == "classification":
        return claims_of(answer)
    if kind == "order":
        return parse_order(answer.text)
    names = {s.name: ref.show(s.definition) for s in frame.states}
    return frozenset(conditions_of(ref, answer, names))


def _target(frame: Frame, answer: Answer) -> tuple[int, sympy.Expr] | None:
    if answer.kind == "state":
        solved = solve_answer(frame, answer, [s.rate for s in frame.states], "a state equation")
    else:
        names = list(frame.ref.outputs)
        targets = [sympy.Symbol(n, real=True) for n in names]
        solved = solve_answer(
            frame,
            answer,
            targets,
            "an output equation",
            {n: Entry("output", s) for n, s in zip(names, targets)},
        )
    if not hasattr(solved, "value"):
        return None
    return solved.index, solved.value.xreplace(frame.to_model)  # type: ignore[union-attr]


def matching(ref: Reference, frame: Frame, answer: Answer, prepared: list[Prepared]) -> str:
    """The instructor's feedback for the first anticipated mistake this answer is, or ''."""
    candidates = [p for p in prepared if p.kind == answer.kind]
    if not candidates:
        return ""
    try:
        student = data_of(ref, frame, answer)
    except ExprError:
        return ""  # in names only its grading reads (y1 for x): not a mistake as written
    for candidate in candidates:
        if _same(ref, answer.kind, student, candidate.data):
            return candidate.feedback
    return ""


def _same(ref: Reference, kind: str, student: object, mistake: object) -> bool:
    if kind == "ode":
        # An ODE answer's data has its terms and residual (check/compare/equations.py).
        mine: Any = student
        theirs: Any = mistake
        c = best_scale(mine.terms, theirs.terms, order_key(ref))
        return (
            proportional_terms(mine.terms, theirs.terms, c)
            and proportional(mine.residual, theirs.residual, ref.is_signal) is not False
        )
    if kind in ("state", "output"):
        if not isinstance(student, tuple) or not isinstance(mistake, tuple):
            return False
        (i, a), (j, b) = student, mistake
        return bool(i == j and same(a, b, ref.is_signal))
    if kind in MATRICES:
        grid: Any = student
        other: Any = mistake
        return (len(grid), len(grid[0])) == (len(other), len(other[0])) and all(
            is_zero(a - b) for ra, rb in zip(grid, other) for a, b in zip(ra, rb)
        )
    if kind == "classification":
        return all(
            mistake.get(a) is None or student.get(a) == mistake.get(a)  # type: ignore[attr-defined]
            for a in ("linear", "time_invariant", "smooth", "order")
        )
    return student == mistake
