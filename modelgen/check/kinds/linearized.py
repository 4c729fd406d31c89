"""A, B ... of a nonlinear model: the student's matrices are checked against the model's
linearization at its equilibria (the upright and the hanging pendulum), since such a model has
no constant matrices of its own."""

from __future__ import annotations

import itertools
from dataclasses import replace

import sympy

from modelgen.analysis.linearize import Linearization, linearize_about
from modelgen.analysis.model import Model
from modelgen.check.read.answers import Answer
from modelgen.check.read.state_choice import Frame
from modelgen.check.verdict import Fault, Result
from modelgen.errors import ModelgenError
from modelgen.expr.printer import display_name, to_display

MAX_ANGLES = 3  # 2^3 candidate equilibria at most
_FOUND: dict[int, tuple[tuple[str, Linearization], ...]] = {}


def equilibrium_points(model: Model) -> tuple[tuple[str, Linearization], ...]:
    """The linearizations at the equilibria among the points with every rate 0 and every
    angle 0 or π (the inputs 0), each with the point in words."""
    key = id(model)
    if key in _FOUND:
        return _FOUND[key]
    form = model.state_space
    angles = [c.name for c in model.spec.coordinates if c.domain == "rotational"][:MAX_ANGLES]
    found = []
    for values in itertools.product((sympy.S.Zero, sympy.pi), repeat=len(angles)):
        point = {
            state.meaning: dict(zip(angles, values)).get(state.meaning.name, sympy.S.Zero)
            for state in form.states
        }
        try:
            linear = linearize_about(model, point)
        except ModelgenError:
            continue
        if linear.equilibrium:
            shown = ", ".join(f"{model_name(a)} = {to_display(v)}" for a, v in zip(angles, values))
            found.append((shown or "the origin", linear))
    _FOUND[key] = tuple(found)
    return _FOUND[key]


def model_name(name: str) -> str:
    return display_name(name)


def check_linearized(
    frame: Frame,
    answer: Answer,
    grid: list[list[sympy.Expr]],
    check,
) -> Result | None:
    """The result against the first equilibrium whose linearization the answer matches; if
    none matches, the faults against the first equilibrium's (the one a course linearizes
    about: the origin of the coordinates)."""
    # Planar models only, for now: a 1-D model's matrices keep their not-LTI verdict.
    if frame.ref.model.derivation.energy is None or (frame.explicit and not frame.same_as_spec):
        return None
    first: Result | None = None
    for where, linear in equilibrium_points(frame.ref.model):
        wanted = linear.matrices[answer.kind]
        rows = [[wanted[i, j] for j in range(wanted.cols)] for i in range(wanted.rows)]
        result = check(frame, answer, grid, rows)
        if result.passed:
            message = f"{result.message}: the linearization at the equilibrium {where}"
            return Result(result.label, result.kind, result.answer, result.verdict, message)
        if first is None:
            note = Fault(
                "linearised",
                f"the model is nonlinear: compared with its linearization at the "
                f"equilibrium {where}",
            )
            first = replace(result, faults=(note, *result.faults))
    return first
