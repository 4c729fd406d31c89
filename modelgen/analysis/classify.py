"""Classify a model (Lecture 2 §7): order and initial conditions, linear or nonlinear (smooth or
not), time-invariant or time-varying — each verdict with the terms that decide it, as records;
``render.reasons`` words them."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, replace
from typing import Literal

import sympy

from modelgen.analysis.canonical import ODE
from modelgen.analysis.smoothness import NOT_SMOOTH, SWITCHING, Switch, switches
from modelgen.analysis.terms import Term, is_one, split_terms
from modelgen.analysis.variables import Variables
from modelgen.expr import symbols

NONSMOOTH = SWITCHING  # the functions whose differentiability smoothness.switches decides


@dataclass(frozen=True)
class Kink:
    """Where a nonsmooth term is not differentiable: ``at`` = 0 (None: at its switch points);
    ``jumps`` for a sign, step or rounding, a kink for an absolute value, min or max."""

    at: sympy.Expr | None
    jumps: bool


@dataclass(frozen=True)
class Nonlinearity:
    """A term that makes a model nonlinear and what decides it: a product of the factors
    ``of``, a power ``degree`` of ``of[0]``, or a function of the signals ``of``."""

    value: sympy.Expr  # the whole term, coefficient included
    how: Literal["product", "power", "function"]
    of: tuple[sympy.Expr, ...]
    degree: int = 0
    kink: Kink | None = None  # where it is not differentiable, when it is nonsmooth
    # Switch points where it stays smooth enough to say so: C¹ joins (v|v| at v = 0) and
    # points of unbounded slope (sqrt(h) at h = 0), from analysis.smoothness.
    joins: tuple[Switch, ...] = ()


@dataclass(frozen=True)
class Classification:
    """The verdicts of Lecture 2 §7 and the terms that decide them (``render.reasons`` words
    them)."""

    orders: tuple[int, ...]  # of each equation
    order: int  # of the system: the number of first-order states
    highest: tuple[sympy.Symbol, ...]  # the highest derivative of each unknown: q''
    conditions: tuple[sympy.Symbol, ...]  # the signals whose values at 0 are needed: q, q'
    linear: bool
    smooth: bool  # a linear model is smooth
    time_invariant: bool
    nonlinear_terms: tuple[Nonlinearity, ...]
    linear_in: tuple[sympy.Symbol, ...]  # the unknowns and the signals present
    forcing: tuple[sympy.Expr, ...]  # constant terms (-m g): a shifted equilibrium
    time_parts: tuple[sympy.Expr, ...]  # the pieces of coefficients that depend on t
    first_signal: str  # an input or disturbance, for the time-invariance reason ("" if none)
    # Constant terms of equations where no unknown's position appears: nothing at rest opposes
    # them (the Atwood machine's (m2 - m1) g), so no shift of the coordinates removes them.
    unheld_forcing: tuple[sympy.Expr, ...] = ()

    @property
    def lti(self) -> bool:
        return self.linear and self.time_invariant

    @property
    def static(self) -> bool:
        """No unknown, so no derivative: an algebraic model (a resistive circuit) of order 0."""
        return not self.highest

    @property
    def initial_conditions(self) -> tuple[str, ...]:
        return tuple(f"{signal.name}(0)" for signal in self.conditions)

    @property
    def nonsmooth_terms(self) -> tuple[Nonlinearity, ...]:
        return tuple(term for term in self.nonlinear_terms if term.kink is not None)

    def summary(self) -> str:
        linear = (
            "linear"
            if self.linear
            else ("nonlinear (smooth)" if self.smooth else "nonlinear (nonsmooth)")
        )
        time = "time-invariant" if self.time_invariant else "time-varying"
        lti = " (LTI)" if self.lti else ""
        static = " (static)" if self.static else ""
        return f"order {self.order}{static}, {linear}, {time}{lti}"


def classify(odes: Sequence[ODE], variables: Variables) -> Classification:
    """Classify the canonical ODEs of a model in its variables."""
    dynamic = set(variables.unknown_symbols()) | set(variables.signal_symbols())
    terms = [term for ode in odes for term in (*ode.lhs, *ode.rhs)]
    nonlinear = tuple(n for term in terms if (n := _nonlinearity(term, dynamic)) is not None)
    varying = _time_dependence(terms)
    return Classification(
        orders=tuple(ode.order for ode in odes),
        order=sum(variables.orders),
        highest=tuple(symbols.signal(n, k) for n, k in zip(variables.unknowns, variables.orders)),
        conditions=tuple(
            symbols.signal(name, k)
            for name, n in zip(variables.unknowns, variables.orders)
            for k in range(n)
        ),
        linear=not nonlinear,
        smooth=all(n.kink is None for n in nonlinear),
        time_invariant=not varying,
        nonlinear_terms=nonlinear,
        linear_in=(*variables.unknown_symbols(), *_present_signals(terms, variables)),
        forcing=tuple(
            term.value
            for term in terms
            if is_one(term.monomial) and not term.coefficient.has(symbols.t)
        ),
        time_parts=tuple(varying),
        first_signal=next(iter(variables.inputs + variables.disturbances), ""),
        unheld_forcing=_unheld_forcing(odes, variables),
    )


def classify_static(
    outputs: Sequence[tuple[str, sympy.Expr]], variables: Variables
) -> Classification:
    """A static model (no unknown, order 0) classified by its output equations y = h(u): as
    linear as h is, time-varying when h depends explicitly on t."""
    rank = variables.equation_rank(0)
    relations = [ODE(name, (), tuple(split_terms(value, rank)), 0) for name, value in outputs]
    # a constant in h is an offset of the output, not a forcing that shifts an equilibrium
    return replace(classify(relations, variables), orders=(), forcing=(), unheld_forcing=())


def _unheld_forcing(odes: Sequence[ODE], variables: Variables) -> tuple[sympy.Expr, ...]:
    """The constant terms of equations that hold no unknown's position."""
    positions = {symbols.signal(name) for name in variables.unknowns}
    found = []
    for ode in odes:
        terms = (*ode.lhs, *ode.rhs)
        if any(term.monomial.free_symbols & positions for term in terms):
            continue
        found += [t.value for t in terms if t.monomial == 1 and not t.coefficient.has(symbols.t)]
    return tuple(found)


def _present_signals(terms: Sequence[Term], variables: Variables) -> list[sympy.Symbol]:
    present = set().union(*(term.monomial.free_symbols for term in terms)) if terms else set()
    return [s for s in variables.signal_symbols() if s in present]


def _nonlinearity(term: Term, dynamic: set[sympy.Symbol]) -> Nonlinearity | None:
    monomial = term.monomial
    if monomial in dynamic or is_one(monomial):
        return None
    found = switches(monomial, dynamic)
    kink = _kink(found)
    joins = tuple(s for s in found if s.verdict in ("C1", "singular"))
    factors = sympy.Mul.make_args(monomial)
    if len(factors) > 1:
        return Nonlinearity(term.value, "product", factors, kink=kink, joins=joins)
    if monomial.is_Pow and monomial.base in dynamic and monomial.exp.is_Integer:
        return Nonlinearity(term.value, "power", (monomial.base,), int(monomial.exp), kink, joins)
    inside = sorted((s for s in monomial.free_symbols if s in dynamic), key=lambda s: s.name)
    return Nonlinearity(term.value, "function", tuple(inside), kink=kink, joins=joins)


def _kink(found: Sequence[Switch]) -> Kink | None:
    """The first switch point where the term is not C¹ (a kink or a jump), if any: decided
    by the values and slopes of its pieces there, not by the function's name."""
    switch = next((s for s in found if s.verdict in NOT_SMOOTH), None)
    if switch is None:
        return None
    known = switch.verdict != "undecided" and not isinstance(switch.atom, sympy.Piecewise)
    return Kink(switch.argument if known else None, switch.verdict == "jump")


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
    if type(expr) is sympy.Symbol:  # the usual parameter: no walk of the tree
        return [expr] if expr == symbols.t else []
    if not expr.has(symbols.t):
        return []
    if isinstance(expr, sympy.Function) and expr.args == (symbols.t,):
        return [expr]
    if expr.is_Add or expr.is_Mul or expr.is_Pow:
        parts = [p for arg in expr.args for p in _t_parts(arg)]
        return parts or [expr]
    return [expr]
