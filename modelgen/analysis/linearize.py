"""Linearization about an operating point, and the equilibria of a model for constant inputs.

The Jacobians are taken of modelgen's own state form f(x, u, d), h(x, u, d), whose states and
signals are plain symbols: nothing like sympy's Derivative objects can be left over in A, B, C,
D (the bugs of sympy's own linearizer, sympy issues 20486 and 9506). A nonsmooth term is
replaced by its smooth branch on the side of its kink where the operating point lies; at the
kink itself there is no derivative, and that is an error that says so.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace

import sympy

from modelgen.analysis import roots
from modelgen.analysis.canonical import ODE, canonical
from modelgen.analysis.classify import NONSMOOTH
from modelgen.analysis.model import Model
from modelgen.analysis.point import parse_assignments
from modelgen.analysis.slopes import UNDEFINED, element_location, simplified, undefined_at
from modelgen.analysis.smoothness import NOT_SMOOTH, branches, is_smooth, switches
from modelgen.analysis.variables import Variables
from modelgen.errors import Location, ModelgenError
from modelgen.expr import symbols
from modelgen.expr.printer import display_name, to_display
from modelgen.limits import TimeLimitExceeded, remaining, time_limit

SOLVE_SECONDS = 10
MAX_SOLVE_STATES = 6


class LinearizeError(ModelgenError):
    pass


@dataclass(frozen=True)
class Linearization:
    """x' ≈ f0 + A δx + B δu + E δd, y ≈ h0 + C δx + D δu + F δd about the point."""

    point: tuple[tuple[sympy.Symbol, sympy.Expr], ...]  # states (by meaning) and signals
    defaulted: tuple[sympy.Symbol, ...]  # those not given, taken as 0
    matrices: dict[str, sympy.ImmutableMatrix]
    f0: tuple[sympy.Expr, ...]  # f at the point: all zero at an equilibrium
    h0: tuple[sympy.Expr, ...]
    notes: tuple[str, ...] = ()

    @property
    def equilibrium(self) -> bool:
        return all(value == 0 for value in self.f0)


@dataclass(frozen=True)
class Equilibrium:
    states: tuple[tuple[sympy.Symbol, sympy.Expr | None], ...]  # None: any value
    linearization: Linearization
    stability: str


def linearize(model: Model, at: Sequence[str] = (), option: str = "point") -> Linearization:
    """Linearize about the point given as NAME=VALUE texts (the rest at 0)."""
    return linearize_about(model, parse_assignments(model, at, option))


def linearize_about(model: Model, given: Mapping[sympy.Symbol, sympy.Expr]) -> Linearization:
    form = model.state_space
    x = [s.symbol for s in form.states]
    meaning = {s.meaning: s.symbol for s in form.states}
    point: dict[sympy.Symbol, sympy.Expr] = {}
    defaulted = []
    for symbol in [s.meaning for s in form.states] + list(form.inputs) + list(form.disturbances):
        if symbol in given:
            point[symbol] = given[symbol]
        else:
            point[symbol] = sympy.S.Zero
            defaulted.append(symbol)
    at = {meaning.get(k, k): v for k, v in point.items()}
    notes: list[str] = []
    f = [_smooth_branch(e, at, point, model, notes) for e in form.f]
    h = [_smooth_branch(e, at, point, model, notes) for e in form.h]
    u, d = list(form.inputs), list(form.disturbances)

    def jacobian(exprs: list[sympy.Expr], wrt: list[sympy.Symbol]) -> sympy.ImmutableMatrix:
        rows = [[_slope(e, v, at, point, model) for v in wrt] for e in exprs]
        return sympy.ImmutableMatrix(len(exprs), len(wrt), [c for row in rows for c in row])

    matrices = {
        "A": jacobian(f, x),
        "B": jacobian(f, u),
        "E": jacobian(f, d),
        "C": jacobian(h, x),
        "D": jacobian(h, u),
        "F": jacobian(h, d),
    }
    if any(e.has(symbols.t) for m in matrices.values() for e in m):
        notes.append("the model is time-varying: the matrices depend on t")
    return Linearization(
        tuple(point.items()),
        tuple(defaulted),
        matrices,
        tuple(simplified(_value(e, at, point, model)) for e in f),
        tuple(_value(e, at, point, model) for e in h),
        tuple(notes),
    )


def _at(expr: sympy.Expr, at: Mapping[sympy.Symbol, sympy.Expr]) -> sympy.Expr:
    # xreplace, not subs: the point is put in as given, and sympy evaluates cos(pi) = -1.
    return expr.xreplace(at)


def _slope(
    expr: sympy.Expr,
    wrt: sympy.Symbol,
    at: Mapping[sympy.Symbol, sympy.Expr],
    point: Mapping[sympy.Symbol, sympy.Expr],
    model: Model,
) -> sympy.Expr:
    """d expr/d wrt at the point; an error naming the term when it is not finite."""
    value = _at(sympy.diff(expr, wrt), at)
    if value.has(*UNDEFINED):
        raise LinearizeError(*undefined_at(expr, wrt, at, point, model))
    return value


def _value(
    expr: sympy.Expr,
    at: Mapping[sympy.Symbol, sympy.Expr],
    point: Mapping[sympy.Symbol, sympy.Expr],
    model: Model,
) -> sympy.Expr:
    value = _at(expr, at)
    if value.has(*UNDEFINED):
        raise LinearizeError(*undefined_at(expr, None, at, point, model))
    return value


def _smooth_branch(
    expr: sympy.Expr,
    at: Mapping[sympy.Symbol, sympy.Expr],
    point: Mapping[sympy.Symbol, sympy.Expr],
    model: Model,
    notes: list[str],
) -> sympy.Expr:
    """Replace sgn, abs, Heaviside, min, max by the smooth branch the point lies on."""
    order = model.order_names
    meanings = {s.symbol: s.meaning for s in model.state_space.states}

    def show(e: sympy.Expr) -> str:
        return to_display(e.xreplace(meanings), order)

    replacements: dict[sympy.Expr, sympy.Expr] = {}
    for atom in sorted(expr.atoms(*NONSMOOTH), key=sympy.default_sort_key):
        if not atom.free_symbols & set(at):
            continue
        if isinstance(atom, (sympy.Min, sympy.Max)):
            first, second = (
                atom.args[0],
                sympy.Max(*atom.args[1:])
                if isinstance(atom, sympy.Max)
                else sympy.Min(*atom.args[1:]),
            )
            argument = first - second
        elif isinstance(atom, (sympy.sign, sympy.Abs, sympy.Heaviside)):
            argument = atom.args[0]
        else:
            raise LinearizeError(f"cannot linearize {show(atom)}: it is not differentiable")
        value = argument.xreplace(at)
        where = ", ".join(f"{show(k)} = {show(v)}" for k, v in point.items())
        if value == 0 and _joined_smoothly(expr, atom, set(at)):
            pieces = branches(atom)
            assert pieces is not None
            replacements[atom] = pieces[1]
            term = next(t for t in sympy.Add.make_args(expr) if t.has(atom))
            notes.append(
                f"{show(term)} is continuously differentiable where {show(argument)} = 0 "
                "(its two pieces meet with equal slopes): either piece gives its derivative"
            )
            continue
        if value == 0:
            state = show(argument)
            raise LinearizeError(
                f"cannot linearize at {where}: {show(atom)} has a kink or jump where {state} = 0, "
                f"and {state} = 0 at this point, so it has no derivative there (a nonsmooth "
                f"model, Lecture 2 §6); linearize about a point with {state} ≠ 0, or model "
                "the effect smoothly (e.g. viscous instead of Coulomb friction)",
                element_location(model, atom.xreplace(meanings)),
            )
        side = 1 if value.is_positive else -1 if value.is_negative else 0
        if side == 0:
            raise LinearizeError(
                f"cannot linearize at {where}: the sign of {show(argument)} "
                f"= {show(value)} is unknown, so the side of the kink of "
                f"{show(atom)} is unknown",
                Location(model.spec.file),
            )
        if isinstance(atom, sympy.sign):
            replacements[atom] = sympy.Integer(side)
        elif isinstance(atom, sympy.Abs):
            replacements[atom] = side * argument
        elif isinstance(atom, sympy.Heaviside):
            replacements[atom] = sympy.Integer(1 if side > 0 else 0)
        else:
            larger = side > 0
            keep_first = larger if isinstance(atom, sympy.Max) else not larger
            replacements[atom] = first if keep_first else second
        notes.append(
            f"{show(atom)} is smooth near the point ({show(argument)} "
            f"{'>' if side > 0 else '<'} 0): it is {show(replacements[atom])} there"
        )
    return expr.xreplace(replacements) if replacements else expr


def _joined_smoothly(expr: sympy.Expr, atom: sympy.Expr, dynamic: set[sympy.Symbol]) -> bool:
    """Whether ``expr`` is C¹ across the switch of ``atom`` (v|v| at v = 0)."""
    return any(s.atom == atom and s.verdict == "C1" for s in switches(expr, dynamic))


class SolveTimeout(LinearizeError, TimeLimitExceeded):
    """The symbolic solve for the equilibria ran past its bound (or the run's)."""


@dataclass(frozen=True)
class EquilibriumSearch:
    """The equilibria found, and a note when the list may be incomplete (no closed form: the
    obvious ones and a numeric search, modelgen.analysis.roots)."""

    found: tuple[Equilibrium, ...]
    note: str = ""


def equilibria(
    model: Model, inputs: Sequence[str] = (), option: str = "inputs"
) -> tuple[Equilibrium, ...]:
    """The states where f(x, u0, d0) = 0 for the constant inputs given (the rest 0)."""
    return equilibria_search(model, inputs, option).found


def equilibria_search(
    model: Model, inputs: Sequence[str] = (), option: str = "inputs"
) -> EquilibriumSearch:
    """The equilibria, by sympy's solve where it has a closed form; else the obvious ones and
    a numeric search, with a note that the list may be incomplete."""
    form = model.state_space
    signals = [*form.inputs, *form.disturbances]
    given = parse_assignments(model, inputs, option, allowed=signals)
    constant = {s: given.get(s, sympy.S.Zero) for s in signals}
    x = [s.symbol for s in form.states]
    f = [e.xreplace(constant) for e in form.f]
    if not all(is_smooth(e, set(x)) for e in f):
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
    known: dict[sympy.Symbol, sympy.Expr] = {}
    # x1' = x2 forces x2 = 0: the rate states are found without solving.
    for expr in f:
        if expr in x:
            known[expr] = sympy.S.Zero
    rest = [e.xreplace(known) for e in f if e not in x]
    rest = [e for e in rest if e != 0]
    unknown = [s for s in x if s not in known]
    if len(unknown) > MAX_SOLVE_STATES:
        raise LinearizeError(
            f"{len(unknown)} states to solve for: more than "
            f"{MAX_SOLVE_STATES}; linearize about an operating point you know"
        )
    note = ""
    numbers: dict[sympy.Basic, sympy.Expr] = {}
    meaning = {s.symbol: s.meaning for s in form.states}
    try:
        # Nested in the run's own limit (modelgen.limits): the solve ends at the earlier of
        # its own bound and the run's, and never resets the run's timer (the run's own limit
        # raises its own error, which is not caught here).
        left = remaining()  # half of what the run has left, so that the fallback has time
        with time_limit(
            SOLVE_SECONDS if left is None else min(SOLVE_SECONDS, left / 2),
            "solving for the equilibria took longer than {seconds} s",
            SolveTimeout,
            Location(model.spec.file),
        ):
            solutions = sympy.solve(rest, unknown, dict=True) if rest else [{}]
    except (NotImplementedError, TypeError, SolveTimeout) as error:
        # TypeError: sympy's solve fails inside (a relational of a complex candidate root of
        # k q |q| + k q^3 = 0); the numeric search below still finds the real ones.
        from modelgen.analysis.substitute import parameter_values

        why = (
            "sympy found none in its time"
            if isinstance(error, SolveTimeout)
            else ("sympy cannot solve them")
        )
        values = parameter_values(model.spec)
        names = [to_display(meaning[s]) for s in unknown]
        solutions, note = roots.without_closed_form(rest, unknown, values, why, names)
        if solutions:  # roots found with these numbers: linearized in the same numbers
            numbers = values
    obvious = roots.origin(rest, unknown)
    if obvious is not None and not any(roots.same(obvious, s, unknown) for s in solutions):
        solutions.append(obvious)
    if rest and not solutions:
        return EquilibriumSearch((), note)
    result = []
    for solution in sorted(
        solutions, key=lambda s: [sympy.default_sort_key(s.get(v, v)) for v in unknown]
    ):
        values = {**known, **solution}
        states = tuple((meaning[s], values.get(s)) for s in x)
        point = {**{meaning[s]: v for s, v in values.items()}, **constant}
        linear = _numbered(linearize_about(model, point), numbers)
        result.append(Equilibrium(states, linear, stability(linear.matrices["A"])))
    return EquilibriumSearch(tuple(result), note)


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


def periodic(model: Model) -> bool:
    """Whether shifting every state that appears under sin, cos or tan by 2 pi leaves f as it
    is (a pendulum; not one with a torsional spring, whose k θ grows with the angle)."""
    form = model.state_space
    trig = (sympy.sin, sympy.cos, sympy.tan)
    angles = [
        s.symbol
        for s in form.states
        if any(atom.has(s.symbol) for e in form.f for atom in e.atoms(*trig))
    ]
    if not angles:
        return False
    shift = {a: a + 2 * sympy.pi for a in angles}
    return all(sympy.simplify(e.xreplace(shift) - e) == 0 for e in form.f)


def stability(a: sympy.ImmutableMatrix) -> str:
    """Asymptotic stability from the signs of the characteristic polynomial's coefficients
    (Routh-Hurwitz up to third order); 'unknown' when the parameters do not decide it."""
    s = sympy.Symbol("s")
    coefficients = [sympy.factor(c) for c in a.charpoly(s).all_coeffs()]
    n = len(coefficients) - 1
    signs = [c.is_positive for c in coefficients]
    if any(c.is_negative for c in coefficients):
        return "unstable (a coefficient of the characteristic polynomial is negative)"
    if any(c == 0 for c in coefficients):
        return "not asymptotically stable (a coefficient of the characteristic polynomial is 0)"
    if not all(signs):
        return "unknown (the signs of the characteristic polynomial depend on the parameters)"
    if n <= 2:
        return "asymptotically stable"
    if n == 3:
        a3, a2, a1, a0 = coefficients
        test = sympy.factor(a2 * a1 - a3 * a0)
        if test.is_positive:
            return "asymptotically stable"
        if test.is_negative or test == 0:
            return "not asymptotically stable (Routh-Hurwitz: a2 a1 <= a3 a0)"
    return "unknown (decide with Routh-Hurwitz for the parameter values)"


def linear_odes(model: Model, linear: Linearization) -> tuple[ODE, ...]:
    """The governing ODEs linearized about an equilibrium, in deviation variables δq, δu
    (named so), in the canonical form of the model's own ODEs."""
    point = dict(linear.point)
    variables = model.variables
    dynamic = [*variables.unknown_symbols(), *variables.signal_symbols()]
    at = {symbol: point.get(symbol, sympy.S.Zero) for symbol in dynamic}
    rename = {}
    for symbol in dynamic:
        base, order = symbols.split_derivative(symbol)
        rename[symbol] = symbols.signal("δ" + display_name(base), order)
    notes: list[str] = []
    residuals = []
    for residual in model.derivation.residuals:
        smooth = _smooth_branch(residual, at, point, model, notes)
        residuals.append(
            sympy.Add(
                *(_slope(smooth, v, at, point, model) * rename[v] for v in dynamic if smooth.has(v))
            )
        )
    deviations = Variables(
        tuple("δ" + display_name(n) for n in variables.unknowns),
        tuple("δ" + display_name(n) for n in variables.inputs),
        tuple("δ" + display_name(n) for n in variables.disturbances),
        variables.orders,
    )
    return tuple(canonical(r, i, deviations) for i, r in enumerate(residuals))
