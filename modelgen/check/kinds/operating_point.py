"""Matrices answered as a linearization at an operating point (--at "theta=0", or an answers
file's linearized: {at: ..., A: ...}), checked against `modelgen linearize`; and the constant
forcing K of an affine model (x' = A x + B u + K: gravity on a hanging mass)."""

from __future__ import annotations

from dataclasses import replace

import sympy

from modelgen.analysis.linearize import linearize
from modelgen.check.kinds.matrices import Grid, expected_matrices, graded_matrix
from modelgen.check.read.answers import Answer
from modelgen.check.read.parse import split_list
from modelgen.check.read.state_choice import Frame
from modelgen.check.verdict import Fault, Result, joined, wrong
from modelgen.errors import ModelgenError

_NAMES = ("A", "B", "E", "C", "D", "F")


def operating_point(answer: Answer) -> list[str]:
    return [item.strip() for item, _ in split_list(answer)]


def _constant(frame: Frame) -> Grid:
    """K in the student's states: each state's rate with every state and input at 0 (an
    affine shift z = q - q0 moves the constant forcing into the states, K = 0 there)."""
    form = frame.ref.model.state_space
    zero = {s.symbol: sympy.S.Zero for s in frame.states}
    zero |= dict.fromkeys((*form.inputs, *form.disturbances), sympy.S.Zero)
    column = []
    for rate in frame.expected:
        in_states = frame.in_states(rate)
        value = sympy.S.Zero if in_states is None else sympy.cancel(in_states.xreplace(zero))
        column.append([value])
    return column


def check_linear_matrices(
    frame: Frame, at: Answer | None, answers: list[Answer]
) -> tuple[list[Result], dict[str, Grid]]:
    """Every matrix answer (A ... F, K) against the linearization at ``at``, or K against the
    model's constant forcing when no point is given."""
    if at is not None and frame.explicit and not frame.same_as_spec:
        raise ModelgenError(
            "a linearization is checked in the spec's states; leave out --states", at.loc
        )
    ref = frame.ref
    point = ""
    which = ""
    if at is not None:
        option = at.loc.file if at.loc.file.startswith("--") else "at"
        try:
            found = linearize(ref.model, operating_point(at), option=option)
        except ModelgenError as error:
            if option == "--at":
                raise
            raise ModelgenError(error.message, at.loc, error.excerpt) from None
        expected = {name: found.matrices[name].tolist() for name in _NAMES}
        expected["K"] = [[value] for value in found.f0]
        point = ", ".join(
            f"{ref.show(symbol)} = {ref.show(value)}" for symbol, value in found.point
        )
        which = (
            f"compared with the linearization at the equilibrium {point}"
            if found.equilibrium
            else f"compared with the linearization at {point} (not an equilibrium: f(x0, u0) ≠ 0)"
        )
    else:
        model = expected_matrices(frame)
        if isinstance(model, str):
            return [wrong(a.label, a.kind, a.text, [Fault("not_lti", model)]) for a in answers], {}
        expected = dict(model)
        expected["K"] = _constant(frame)
    results, grids = [], {}
    for answer in answers:
        result, grids[answer.kind] = graded_matrix(frame, answer, expected)
        if point and result.passed:
            result = Result(
                result.label,
                result.kind,
                result.answer,
                result.verdict,
                f"{result.message} (linearized at {point})",
            )
        elif which and not result.passed:
            faults = (Fault("linearised", which), *result.faults)
            result = replace(result, faults=faults, message=joined(faults))
        results.append(result)
    return results, grids
