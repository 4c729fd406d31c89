"""Classify a model (Lecture 2 §7): order and initial conditions, linear or nonlinear (smooth or
not), time-invariant or time-varying — each verdict with the term that decides it."""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass

import sympy

from modelgen.analysis.canonical import ODE
from modelgen.analysis.smoothness import NOT_SMOOTH, SWITCHING, is_smooth, switches
from modelgen.analysis.terms import Term
from modelgen.analysis.variables import Variables
from modelgen.expr import symbols
from modelgen.expr.printer import display_name, to_display, to_text

NONSMOOTH = SWITCHING  # the functions whose differentiability smoothness.switches decides
_DEGREE = {2: "quadratic", 3: "cubic", 4: "quartic", 5: "quintic"}


@dataclass(frozen=True)
class Classification:
    orders: tuple[int, ...]  # of each equation
    order: int  # of the system: the number of first-order states
    initial_conditions: tuple[str, ...]
    linear: bool
    smooth: bool  # a linear model is smooth
    time_invariant: bool
    constant_forcing: tuple[str, ...]
    reasons: dict[str, str]

    @property
    def lti(self) -> bool:
        return self.linear and self.time_invariant

    def summary(self) -> str:
        linear = (
            "linear"
            if self.linear
            else ("nonlinear (smooth)" if self.smooth else "nonlinear (nonsmooth)")
        )
        time = "time-invariant" if self.time_invariant else "time-varying"
        lti = " (LTI)" if self.lti else ""
        return f"order {self.order}, {linear}, {time}{lti}"


def _ordinal(n: int) -> str:
    return {1: "first", 2: "second", 3: "third", 4: "fourth"}.get(n, f"{n}th")


def classify(
    odes: Sequence[ODE],
    variables: Variables,
    order_names: Mapping[str, int],
    display: bool = False,
    show: Callable[[sympy.Expr], str] | None = None,
) -> Classification:
    """Classify; ``display`` writes the reasons in the textbook form (θ, sgn) instead of the
    parseable syntax form used in JSON; ``show`` prints their math another way (LaTeX)."""
    printer = to_display if display else to_text
    name_of = show or (lambda symbol: _name(symbol.name, display))
    show = show or (lambda expr: printer(expr, order_names))
    dynamic = set(variables.unknown_symbols()) | set(variables.signal_symbols())
    conditions = tuple(
        f"{name_of(symbols.signal(name, k))}(0)"
        for name, n in zip(variables.unknowns, variables.orders)
        for k in range(n)
    )
    order = sum(variables.orders)
    reasons: dict[str, str] = {}
    if len(odes) == 1:
        highest = symbols.signal(variables.unknowns[0], variables.orders[0]).name
        reasons["order"] = (
            f"the highest derivative is {show(sympy.Symbol(highest))}: "
            f"{_ordinal(order)} order, {order} initial condition"
            f"{'s' if order != 1 else ''} ({', '.join(conditions)})"
        )
    else:
        parts = [
            f"{show(sympy.Symbol(symbols.signal(n, k).name))}"
            for n, k in zip(variables.unknowns, variables.orders)
        ]
        reasons["order"] = (
            f"highest derivatives {', '.join(parts)}: {order} first-order states,"
            f" {order} initial conditions ({', '.join(conditions)})"
        )

    terms = [term for ode in odes for term in (*ode.lhs, *ode.rhs)]
    nonlinear = [(term, why) for term in terms if (why := _nonlinearity(term, dynamic, show))]
    nonsmooth = [(term, why) for term, why in nonlinear if _is_nonsmooth(term.monomial, dynamic)]
    constants = tuple(
        show(term.value)
        for term in terms
        if term.monomial == 1 and not term.coefficient.has(symbols.t)
    )
    if nonlinear:
        reasons["linearity"] = "nonlinear: " + "; ".join(why for _, why in nonlinear)
        if nonsmooth:
            reasons["smoothness"] = "nonsmooth: " + "; ".join(
                f"{show(term.value)} {_kink(term.monomial, dynamic, show)}" for term, _ in nonsmooth
            )
        else:
            reasons["smoothness"] = _smooth_reason([t for t, _ in nonlinear], dynamic, show)
    else:
        names = ", ".join(
            show(s) for s in [*variables.unknown_symbols(), *_present_signals(terms, variables)]
        )
        reasons["linearity"] = f"linear: every term is linear in {names}"
        if constants:
            reasons["linearity"] += (
                f"; {', '.join(constants)} is a constant forcing term "
                "(shift the coordinates to the equilibrium to remove it)"
            )
    varying = _time_dependence(terms)
    if varying:
        reasons["time"] = "time-varying: " + "; ".join(
            f"{show(part)} depends explicitly on t" for part in varying
        )
    else:
        signal = next(iter(variables.inputs + variables.disturbances), "")
        example = f" such as {_name(signal, display)}(t)" if signal else ""
        reasons["time"] = (
            "time-invariant: no coefficient depends explicitly on t (input "
            f"signals{example} do not make a model time-varying)"
        )
    return Classification(
        tuple(ode.order for ode in odes),
        order,
        conditions,
        not nonlinear,
        not nonsmooth,
        not varying,
        constants,
        reasons,
    )


def _name(name: str, display: bool) -> str:
    return display_name(name) if display else name


def _present_signals(terms: Sequence[Term], variables: Variables) -> list[sympy.Symbol]:
    present = set().union(*(term.monomial.free_symbols for term in terms)) if terms else set()
    return [s for s in variables.signal_symbols() if s in present]


def _nonlinearity(term: Term, dynamic: set[sympy.Symbol], show) -> str:  # type: ignore[no-untyped-def]
    monomial = term.monomial
    if monomial == 1 or monomial in dynamic:
        return ""
    text = show(term.value)
    factors = sympy.Mul.make_args(monomial)
    if len(factors) > 1:
        names = [show(f) for f in factors]
        return f"{text} is a product of {' and '.join(names)}"
    if monomial.is_Pow and monomial.base in dynamic and monomial.exp.is_Integer:
        degree = int(monomial.exp)
        word = _DEGREE.get(degree, f"of degree {degree}") if degree > 0 else f"of power {degree}"
        return f"{text} is {word} in {show(monomial.base)}"
    inside = sorted((s for s in monomial.free_symbols if s in dynamic), key=lambda s: s.name)
    kind = "nonlinear and nonsmooth" if _is_nonsmooth(monomial, dynamic) else "nonlinear"
    return f"{text} is {kind} in {', '.join(show(s) for s in inside)}"


def _kink(monomial: sympy.Expr, dynamic: set[sympy.Symbol], show) -> str:  # type: ignore[no-untyped-def]
    switch = next(s for s in switches(monomial, dynamic) if s.verdict in NOT_SMOOTH)
    if switch.verdict == "undecided" or isinstance(switch.atom, sympy.Piecewise):
        return "has a kink at its switch points"
    where = f"{show(switch.argument)} = 0"
    return f"{'jumps' if switch.verdict == 'jump' else 'has a kink'} at {where}"


def _is_nonsmooth(monomial: sympy.Expr, dynamic: set[sympy.Symbol]) -> bool:
    return not is_smooth(monomial, dynamic)


def _smooth_reason(terms: Sequence[Term], dynamic: set[sympy.Symbol], show) -> str:  # type: ignore[no-untyped-def]
    """Smooth: every nonlinear term is differentiable, or C¹ where it switches formula; a
    fractional power's point of unbounded slope is said, not hidden."""
    joined, singular = [], []
    for term in terms:
        for switch in switches(term.monomial, dynamic):
            where = f"{show(switch.argument)} = 0"
            if switch.verdict == "C1":
                joined.append(
                    f"{show(term.value)} is continuously differentiable at {where} (its two "
                    "pieces meet with equal slopes)"
                )
            elif switch.verdict == "singular":
                singular.append(
                    f"{show(term.value)} is not differentiable at {where} (its slope grows "
                    f"without bound there; smooth where {show(switch.argument)} > 0)"
                )
    if singular:
        return "smooth except at isolated points: " + "; ".join([*singular, *joined])
    reason = "smooth: every nonlinear term is differentiable"
    return reason + "".join(f"; {part}" for part in joined)


def _time_dependence(terms: Sequence[Term]) -> list[sympy.Expr]:
    """The smallest pieces of the coefficients that depend explicitly on t: m(t), cos(w t)."""
    found: list[sympy.Expr] = []
    for term in terms:
        for factor in sympy.Mul.make_args(term.coefficient):
            for part in _t_parts(factor):
                if part not in found:
                    found.append(part)
    return found


def _t_parts(expr: sympy.Expr) -> list[sympy.Expr]:
    if not expr.has(symbols.t):
        return []
    if isinstance(expr, sympy.Function) and expr.args == (symbols.t,):
        return [expr]
    if expr.is_Add or expr.is_Mul or expr.is_Pow:
        parts = [p for arg in expr.args for p in _t_parts(arg)]
        return parts or [expr]
    return [expr]
