"""A, B ... of a nonlinear model: the student's matrices are checked against the model's
linearization at each of its equilibria (modelgen.analysis.equilibria: the upright and the
hanging pendulum, the two-link arm's cos q1 = 0), since such a model has no constant matrices
of its own; the result names the equilibrium it was compared with."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

import sympy

from modelgen.analysis.equilibria import equilibria_search
from modelgen.analysis.linearize import Linearization, LinearizeError
from modelgen.analysis.model import Model
from modelgen.check.read.answers import Answer
from modelgen.check.read.state_choice import Frame
from modelgen.check.verdict import Fault, Result
from modelgen.expr.printer import to_display
from modelgen.limits import TimeLimitExceeded

_FOUND: dict[int, tuple[Model, tuple[tuple[str, Linearization], ...]]] = {}


def equilibrium_points(model: Model) -> tuple[tuple[str, Linearization], ...]:
    """The linearizations at the model's equilibria with every input 0, each with the point
    in words (the coordinates that have a value: θ = 0; the rates are 0 at each)."""
    cached = _FOUND.get(id(model))
    if cached is not None and cached[0] is model:
        return cached[1]
    if model.derivation.energy is None:  # a 1-D model's matrices keep their not-LTI verdict
        return ()
    try:
        search = equilibria_search(model, judged=False)
    except LinearizeError as error:  # none to compare with (nonsmooth, too many coordinates)
        if isinstance(error, TimeLimitExceeded):
            raise
        search = None
    found = []
    for equilibrium in search.found if search is not None else ():
        where = ", ".join(
            f"{to_display(k, model.order_names)} = {to_display(v, model.order_names)}"
            for k, v in equilibrium.states
            if v is not None and not k.name.endswith("'")
        )
        found.append((where or "the origin", equilibrium.linearization))
    _FOUND[id(model)] = (model, tuple(found))
    return _FOUND[id(model)][1]


def check_linearized(
    frame: Frame,
    answer: Answer,
    grid: list[list[sympy.Expr]],
    check: Callable[[Frame, Answer, list[list[sympy.Expr]], list[list[sympy.Expr]]], Result],
) -> Result | None:
    """The result against the equilibrium whose linearization the answer matches; if none
    matches, the faults against the one it is nearest (the fewest faults; the first listed,
    the hanging or the origin, on a tie), named."""
    # Planar models only, for now: a 1-D model's matrices keep their not-LTI verdict.
    if frame.ref.model.derivation.energy is None or (frame.explicit and not frame.same_as_spec):
        return None
    points = equilibrium_points(frame.ref.model)
    nearest: tuple[int, str, Result] | None = None
    for where, linear in points:
        wanted = linear.matrices[answer.kind]
        rows = [[wanted[i, j] for j in range(wanted.cols)] for i in range(wanted.rows)]
        result = check(frame, answer, grid, rows)
        if result.passed:
            message = f"{result.message}: the linearization at the equilibrium {where}"
            return Result(result.label, result.kind, result.answer, result.verdict, message)
        if nearest is None or len(result.faults) < nearest[0]:
            nearest = (len(result.faults), where, result)
    if nearest is None:
        return None
    _, where, result = nearest
    among = f" (the nearest of its {len(points)} equilibria)" if len(points) > 1 else ""
    note = Fault(
        "linearised",
        f"the model is nonlinear: compared with its linearization at the equilibrium "
        f"{where}{among}",
    )
    return replace(result, faults=(note, *result.faults))
