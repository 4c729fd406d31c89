"""Linearization about an operating point (the equilibria: modelgen.analysis.equilibria).

The Jacobians are taken of modelgen's own state form f(x, u, d), h(x, u, d), whose states and
signals are plain symbols: nothing like sympy's Derivative objects can be left over in A, B, C,
D (the bugs of sympy's own linearizer, sympy issues 20486 and 9506). A nonsmooth term is
replaced by its smooth branch on the side of its kink where the operating point lies; at the
kink itself there is no derivative, and that is an error that says so.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, replace

import sympy

from modelgen.analysis.canonical import ODE, canonical
from modelgen.analysis.classify import NONSMOOTH
from modelgen.analysis.model import Model
from modelgen.analysis.point import parse_assignments
from modelgen.analysis.slopes import UNDEFINED, element_location, simplified, undefined_at
from modelgen.analysis.smoothness import branches, switches
from modelgen.analysis.variables import Variables
from modelgen.errors import Location, ModelgenError
from modelgen.expr import symbols
from modelgen.expr.printer import display_name, to_display

MAX_CANCEL_OPS = 2000  # a longer matrix entry is left as the Jacobian gives it
MAX_FACTORED_OPS = 30  # an entry is shown factored (g (M + m)/(M l)) up to this size


def floats_held(action: Callable[[sympy.Expr], sympy.Expr], value: sympy.Expr) -> sympy.Expr:
    """``action`` (cancel, factor, a charpoly) done with each float of ``value`` held as a
    positive symbol times its sign: over floats sympy writes 1.0*(1.0*C*R + 17.76*L) for
    C R + 17.76 L, and -(-17.76 R - 1) for 17.76 R + 1."""
    floats = value.atoms(sympy.Float)
    if not floats:
        return action(value)
    held = {f: sympy.Dummy(positive=True) for f in {abs(f) for f in floats}}
    signed = {f: (held[abs(f)] if f > 0 else -held[abs(f)]) for f in floats}
    return action(value.xreplace(signed)).xreplace({d: f for f, d in held.items()})


def lowest_terms(
    entry: sympy.Expr, factored: bool = True, limit: int | None = MAX_CANCEL_OPS
) -> sympy.Expr:
    """An entry over one denominator in lowest terms, as the state form writes it (a/D - b/D^2
    is one fraction), factored when short. Its floats are held as symbols meanwhile: sympy's
    cancel and factor over floats write 1.0*(1.0*C*R + 17.76*L) for C R + 17.76 L."""
    if not entry.free_symbols or (limit is not None and sympy.count_ops(entry) > limit):
        return entry
    return floats_held(lambda e: _lowest(e, factored), entry)


def _lowest(entry: sympy.Expr, factored: bool) -> sympy.Expr:
    entry = sympy.cancel(entry)
    if factored and sympy.count_ops(entry) <= MAX_FACTORED_OPS:
        return sympy.factor(entry)
    if factored:
        # One fraction, its denominator as the factors it came from: D^2, not D^2 expanded.
        top, bottom = sympy.fraction(entry)
        if not bottom.is_number:
            return top / sympy.factor(bottom)
    return entry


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


def linearize(model: Model, at: Sequence[str] = (), option: str = "point") -> Linearization:
    """Linearize about the point given as NAME=VALUE texts (the rest at 0), each matrix entry
    in lowest terms."""
    found = linearize_about(model, parse_assignments(model, at, option))
    return replace(
        found,
        matrices={k: m.applyfunc(lowest_terms) for k, m in found.matrices.items()},
        f0=tuple(lowest_terms(e, False) for e in found.f0),
    )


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
        if value.is_zero and _joined_smoothly(expr, atom, set(at)):
            pieces = branches(atom)
            assert pieces is not None
            replacements[atom] = pieces[1]
            term = next(t for t in sympy.Add.make_args(expr) if t.has(atom))
            notes.append(
                f"{show(term)} is continuously differentiable where {show(argument)} = 0 "
                "(its two pieces meet with equal slopes): either piece gives its derivative"
            )
            continue
        if value.is_zero:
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
