"""The equilibria of a model for constant inputs, each with its linearization (A, B ...) and the
stability its eigenvalues decide.

They are solved from the governing equations at rest (modelgen.analysis.rest: q' = q'' = 0,
the inputs at their values), coordinate by coordinate, not from the state form, whose M(q)⁻¹
entries are too large to solve (the spring pendulum, the two-link arm). The whole solve runs
under SOLVE_SECONDS, nested in the run's own limit (modelgen.limits); what it cannot decide in
that time or in closed form is said to be undecided, with the numeric search's roots
(modelgen.analysis.roots) where the parameters have numbers.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, replace

import sympy

from modelgen.analysis import roots
from modelgen.analysis.linearize import (
    Linearization,
    LinearizeError,
    linearize_about,
    lowest_terms,
)
from modelgen.analysis.model import Model
from modelgen.analysis.point import parse_assignments
from modelgen.analysis.rest import Point, Solved, at_rest, solve_rest, sort_key
from modelgen.analysis.slopes import UNDEFINED
from modelgen.analysis.smoothness import NOT_SMOOTH, is_smooth, switches
from modelgen.analysis.stability import Eigenvalues, eigenvalues, undamped_side, verdict
from modelgen.errors import Location
from modelgen.expr import symbols
from modelgen.expr.printer import to_display
from modelgen.limits import TimeLimitExceeded, remaining, time_limit

SOLVE_SECONDS = 10
MAX_SOLVE_STATES = 6
MAX_FACTORED_OPS = 30  # a matrix entry is shown factored (g (M + m)/(M l)) up to this size


class SolveTimeout(LinearizeError, TimeLimitExceeded):
    """The symbolic solve for the equilibria ran past its bound (or the run's)."""


@dataclass(frozen=True)
class Equilibrium:
    states: tuple[tuple[sympy.Symbol, sympy.Expr | None], ...]  # None: any value
    linearization: Linearization
    stability: str
    eigenvalues: Eigenvalues | None = None


@dataclass(frozen=True)
class EquilibriumSearch:
    """The equilibria found, and a note when the list may be incomplete or a point was left
    out; ``periodic`` are the angles whose shifts by 2π give the same equilibria again."""

    found: tuple[Equilibrium, ...]
    note: str = ""
    periodic: tuple[sympy.Symbol, ...] = ()


def equilibria(
    model: Model, inputs: Sequence[str] = (), option: str = "inputs"
) -> tuple[Equilibrium, ...]:
    """The states where f(x, u0, d0) = 0 for the constant inputs given (the rest 0)."""
    return equilibria_search(model, inputs, option).found


def equilibria_search(
    model: Model, inputs: Sequence[str] = (), option: str = "inputs", judged: bool = True
) -> EquilibriumSearch:
    """The equilibria for the constant inputs given (the rest 0); ``judged``: each with its
    eigenvalues and stability (check, which compares the matrices, needs neither)."""
    form = model.state_space
    signals = [*form.inputs, *form.disturbances]
    given = parse_assignments(model, inputs, option, allowed=signals)
    constant = {s: given.get(s, sympy.S.Zero) for s in signals}
    _smooth_or_raise(model, constant)
    variables = model.variables
    rest = at_rest(model.derivation.residuals, variables.unknowns, variables.orders, constant)
    if any(symbols.split_derivative(s.meaning)[0] not in variables.unknowns for s in form.states):
        raise LinearizeError(
            "the states are not the coordinates and their rates; linearize about an operating "
            "point instead",
            Location(model.spec.file),
        )
    if len(rest.coordinates) > MAX_SOLVE_STATES:
        raise LinearizeError(
            f"{len(rest.coordinates)} coordinates to solve for: more than "
            f"{MAX_SOLVE_STATES}; linearize about an operating point you know"
        )
    solved = Solved(show=lambda e: to_display(e, model.order_names))
    left = remaining()  # half of what the run has left, so that the numeric search has time
    seconds = SOLVE_SECONDS if left is None else min(SOLVE_SECONDS, left / 2)
    try:
        with time_limit(
            seconds,
            "solving for the equilibria took longer than {seconds} s",
            SolveTimeout,
            Location(model.spec.file),
        ):
            solve_rest(rest, _admissible(model, constant), solved)
    except SolveTimeout as error:
        solved.undecided.append(error.message)
    points: list[tuple[Point, Mapping[sympy.Basic, sympy.Expr]]] = [(p, {}) for p in solved.points]
    how = ""
    if solved.undecided and rest.equations:
        from modelgen.analysis.substitute import parameter_values

        points, how = roots.with_numeric_roots(rest, points, parameter_values(model.spec))
    angles = [q for q in rest.coordinates if q in rest.periodic]
    order = angles + [q for q in rest.coordinates if q not in angles] + list(rest.free)
    points.sort(key=lambda item: sort_key(item[0], order))
    found = []
    for point, numbers in points:
        try:
            equilibrium = _equilibrium(model, point, constant, numbers, judged)
        except LinearizeError as error:  # the state form undefined there: no equilibrium of it
            solved.excluded.append(error.message)
            continue
        linear = equilibrium.linearization
        if not numbers and not linear.equilibrium and not _zero_to_rounding(model, linear):
            where = ", ".join(
                f"{to_display(q)} = {to_display(v)}" for q, v in point.items() if v is not None
            )
            solved.undecided.append(f"f(x0) does not simplify to 0 at {where}")
            continue
        found.append(equilibrium)
    return EquilibriumSearch(tuple(found), _note(solved, how), rest.periodic)


ROUNDING = 1e-9  # |f0| this small beside its terms' sizes is a float root's rounding


def _zero_to_rounding(model: Model, linear: Linearization) -> bool:
    """True when f at a point solved in floats (a spec's decimals) is zero but for rounding:
    every f0 a number, each below ROUNDING times the sum of its terms' sizes."""
    if not any(v.has(sympy.Float) for _, v in linear.point):
        return False
    form = model.state_space
    meaning = {s.meaning: s.symbol for s in form.states}
    at = {meaning.get(k, k): v for k, v in linear.point}
    for expr in form.f:
        terms = [t.xreplace(at) for t in sympy.Add.make_args(sympy.expand(expr))]
        if not all(t.is_number for t in terms):
            return False
        values = [complex(t) for t in terms]
        if abs(sum(values)) > ROUNDING * sum(abs(v) for v in values):
            return False
    return True


def _smooth_or_raise(model: Model, constant: Mapping[sympy.Symbol, sympy.Expr]) -> None:
    form = model.state_space
    x = [s.symbol for s in form.states]
    f = [e.xreplace(constant) for e in form.f]
    if all(is_smooth(e, set(x)) for e in f):
        return
    friction = any(e.kind == "coulomb_friction" for e in model.spec.elements)
    kinks = [
        switch.atom for e in f for switch in switches(e, set(x)) if switch.verdict in NOT_SMOOTH
    ]
    meanings = {s.symbol: s.meaning for s in form.states}
    named = ", ".join(
        dict.fromkeys(to_display(k.xreplace(meanings), model.order_names) for k in kinks)
    )
    why = (
        "friction can hold a body anywhere in its stiction band"
        if friction
        else f"{named} has a kink or jump, where a whole range of states may balance"
    )
    raise LinearizeError(
        f"the model is nonsmooth: its equilibria are not isolated roots ({why}); "
        "linearize about an operating point instead",
        Location(model.spec.file),
    )


def _admissible(
    model: Model, constant: Mapping[sympy.Symbol, sympy.Expr]
) -> Callable[[Mapping[sympy.Symbol, sympy.Expr]], str | None]:
    """Why a (partial) point at rest is no equilibrium of the state form: it is undefined
    there (det M = 0: the coordinates are singular, the spring pendulum's bob at its pivot)."""
    form = model.state_space
    symbol = {s.meaning: s.symbol for s in form.states}
    rates = {s.symbol: sympy.S.Zero for s in form.states if "'" in s.meaning.name}
    inversion = form.inversion

    def why(point: Mapping[sympy.Symbol, sympy.Expr]) -> str | None:
        if not point:
            return None
        at = {**{symbol[q]: v for q, v in point.items() if q in symbol}, **rates, **constant}
        if not any(e.xreplace(at).has(*UNDEFINED) for e in form.f):
            return None
        where = ", ".join(f"{to_display(q)} = {to_display(v)}" for q, v in point.items())
        if inversion is not None and sympy.simplify(inversion.determinant.xreplace(at)) == 0:
            det = to_display(
                sympy.factor(inversion.determinant.xreplace({v: k for k, v in symbol.items()}))
            )
            return f"{where}: det M(q) = {det} is 0 there, so the state form is undefined"
        return f"{where}: the state form is undefined there"

    return why


def _equilibrium(
    model: Model,
    point: Point,
    constant: Mapping[sympy.Symbol, sympy.Expr],
    numbers: Mapping[sympy.Basic, sympy.Expr],
    judged: bool = True,
) -> Equilibrium:
    form = model.state_space
    states = []
    given: dict[sympy.Symbol, sympy.Expr] = dict(constant)
    for state in form.states:
        base, order = symbols.split_derivative(state.meaning)
        value = sympy.S.Zero if order else point.get(symbols.signal(base))
        states.append((state.meaning, value))
        if value is not None:
            given[state.meaning] = value
        elif any(e.has(state.symbol) for e in form.f):
            given[state.meaning] = state.meaning  # free, and the matrices depend on it
    linear = _tidied(linearize_about(model, given), numbers, judged)
    if not judged:
        return Equilibrium(tuple(states), linear, "")
    a = linear.matrices["A"]
    found = eigenvalues(a, lambda: _undamped(model, a, given, numbers))
    return Equilibrium(tuple(states), linear, verdict(found), found)


def _undamped(
    model: Model,
    a: sympy.MatrixBase,
    given: Mapping[sympy.Symbol, sympy.Expr],
    numbers: Mapping[sympy.Basic, sympy.Expr],
) -> str | None:
    """The side of A's eigenvalues for a mechanism without damping, from M(q0) and K."""
    form = model.state_space
    inversion = form.inversion
    if inversion is None:
        return None
    index = {s.meaning: i for i, s in enumerate(form.states)}
    pairs = []
    for highest in inversion.highest:
        base, _ = symbols.split_derivative(highest)
        position, rate = symbols.signal(base), symbols.signal(base, 1)
        if position not in index or rate not in index:
            return None
        pairs.append((index[position], index[rate]))
    if len(pairs) * 2 != len(form.states):
        return None
    at = {s.symbol: given.get(s.meaning, sympy.S.Zero) for s in form.states}
    mass = inversion.mass.xreplace(at).xreplace(dict(numbers))
    return undamped_side(a, mass, pairs)


def _numbered(linear: Linearization, numbers: Mapping[sympy.Basic, sympy.Expr]) -> Linearization:
    """A linearization about a root found with these parameter values, in the same values."""
    if not numbers:
        return linear
    return replace(
        linear,
        matrices={k: m.xreplace(numbers) for k, m in linear.matrices.items()},
        f0=tuple(e.xreplace(numbers) for e in linear.f0),
        h0=tuple(e.xreplace(numbers) for e in linear.h0),
    )


def _tidied(
    linear: Linearization, numbers: Mapping[sympy.Basic, sympy.Expr], thorough: bool = True
) -> Linearization:
    """The matrices at an equilibrium in their simplest form (g (M + m)/(M l)), and in the
    parameters' numbers when the point was found with them."""

    def tidy(entry: sympy.Expr) -> sympy.Expr:
        if not entry.free_symbols or (not thorough and sympy.count_ops(entry) > MAX_FACTORED_OPS):
            return entry  # (check compares; a long entry is left as it is, in its time)
        return lowest_terms(entry, limit=None)

    linear = _numbered(linear, numbers)
    return replace(linear, matrices={k: m.applyfunc(tidy) for k, m in linear.matrices.items()})


def _note(solved: Solved, how: str) -> str:
    parts = []
    if solved.undecided:
        reasons = "; ".join(dict.fromkeys(solved.undecided))
        if how.startswith("Newton"):
            listed = f"the equilibria solved in closed form, the obvious ones and the roots found by {how}"
        else:
            listed = f"the equilibria solved in closed form and the obvious ones (no numeric search: {how})"
        parts.append(f"undecided: {reasons}; listed are {listed}; the list may be incomplete")
    if solved.excluded:
        parts.append("left out, no equilibrium: " + "; ".join(dict.fromkeys(solved.excluded)))
    return ". ".join(parts)
