"""The working record of a circuit (or coupled) derivation: unknowns paired with their equations,
the outputs, and the substitutions every reduction step applies to all of them alike."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace

import sympy

from modelgen.errors import Location
from modelgen.expr import symbols

TOP = 6  # derivatives substituted per symbol: outputs may ask for a rate of a rate
STORE = {"charge": "capacitor", "flux linkage": "inductor"}  # what holds a position


@dataclass(frozen=True)
class Unknown:
    """A dependent variable with its own equation (loop charge, node flux, body coordinate)."""

    name: str
    domain: str  # "electrical" or "mechanical"
    what: str  # charge, flux linkage, angle, position: what its position is
    origin: str  # where its equation comes from: "loop 1 (V1, R1, C1)", "node a", "rotor"
    loc: Location
    description: str = ""
    inertial: bool = False  # its equation holds an inductance (loop) or capacitance (node)
    rate: str = ""  # the name of its rate, when the model is written in the rate
    rate_what: str = ""  # current, voltage, velocity; "" once it is a rate (or has none)
    declared_rate: bool = False  # the spec named the rate (a coordinate's velocity)


@dataclass(frozen=True)
class Store:
    """An energy store whose effort depends on a position (the circuit's analogue of a spring):
    a capacitor's charge (loop method) or an inductor's flux linkage (node method), as a linear
    combination of positions."""

    element: str
    letter: str
    combo: Mapping[str, sympy.Expr]


@dataclass(frozen=True)
class Source:
    """The integral of a source's value through a branch: a current source's charge (loop
    method) or a voltage source's flux linkage (node method); its rate is the value."""

    name: str
    value: sympy.Expr
    what: str  # charge or flux linkage
    origin: str  # "current source I1"
    loc: Location


@dataclass(frozen=True)
class System:
    unknowns: tuple[Unknown, ...]
    residuals: tuple[sympy.Expr, ...]  # residuals[k] = 0 is the equation of unknowns[k]
    outputs: tuple[tuple[str, sympy.Expr], ...]
    signals: frozenset[str]  # inputs and disturbances: their derivatives are known signals
    taken: frozenset[str]  # names a new unknown may not take
    stores: tuple[Store, ...] = ()
    sources: tuple[Source, ...] = ()
    notes: tuple[str, ...] = ()
    renames: tuple[tuple[str, str], ...] = ()  # position -> the rate that replaced it
    # a coordinate a constraint eliminated: (gone, ratio, kept), gone = ratio * kept
    tied: tuple[tuple[str, sympy.Expr, str], ...] = ()

    def names(self) -> set[str]:
        return {u.name for u in self.unknowns}

    def dynamic(self) -> set[str]:
        """Every name whose derivative is another symbol (unknowns, signals, sources)."""
        return self.names() | set(self.signals) | {s.name for s in self.sources}

    def present(self) -> set[sympy.Basic]:
        return set().union(
            *(e.free_symbols for e in (*self.residuals, *(x for _, x in self.outputs)))
        )

    def substitute(self, mapping: Mapping[sympy.Basic, sympy.Expr]) -> System:
        if not mapping:
            return self
        residuals = tuple(r.xreplace(mapping) for r in self.residuals)
        outputs = tuple((n, e.xreplace(mapping)) for n, e in self.outputs)
        return replace(self, residuals=residuals, outputs=outputs)

    def with_note(self, note: str) -> System:
        return replace(self, notes=(*self.notes, note))


def family(
    name: str, values: Sequence[sympy.Expr], start: int = 0
) -> dict[sympy.Basic, sympy.Expr]:
    """{name^(start + j): values[j]}: one substitution for a symbol and its rates."""
    return {symbols.signal(name, start + j): value for j, value in enumerate(values)}


def renaming(name: str, rate: str) -> dict[sympy.Basic, sympy.Expr]:
    """name' -> rate, name'' -> rate', ...: a position written in its rate."""
    return {symbols.signal(name, k): symbols.signal(rate, k - 1) for k in range(1, TOP + 1)}


def scaled(name: str, factor: sympy.Expr, other: str) -> dict[sympy.Basic, sympy.Expr]:
    """name^(k) -> factor*other^(k): a coordinate tied to another by a constant ratio."""
    return {symbols.signal(name, k): factor * symbols.signal(other, k) for k in range(TOP + 1)}


def derivative(expr: sympy.Expr, dynamic: set[str]) -> sympy.Expr:
    """d/dt of an expression in plain symbols: each signal q^(k) contributes dexpr/dq^(k) q^(k+1)
    (plus the explicit time dependence of a varying parameter)."""
    total = sympy.S.Zero
    for symbol in sorted(expr.free_symbols, key=str):
        if isinstance(symbol, sympy.Symbol) and symbol != symbols.t:
            base, order = symbols.split_derivative(symbol)
            if base in dynamic:
                total += expr.diff(symbol) * symbols.signal(base, order + 1)
    if expr.has(symbols.t):
        total += expr.diff(symbols.t)
    return total


def derivatives(expr: sympy.Expr, dynamic: set[str], top: int = TOP) -> list[sympy.Expr]:
    """[expr, expr', expr'', ...] up to ``top``."""
    result = [expr]
    for _ in range(top):
        result.append(derivative(result[-1], dynamic) if result[-1] != 0 else sympy.S.Zero)
    return result


def linear_combination(combo: Mapping[str, sympy.Expr], order: int = 0) -> sympy.Expr:
    return sympy.Add(*(c * symbols.signal(n, order) for n, c in combo.items()))


def tidy(expr: sympy.Expr, variables: set[str]) -> sympy.Expr:
    """Collect an equation by its monomials in the variables and factor each coefficient, so
    that (1 - C2/(C1 + C2))/C1 reads 1/(C1 + C2) after an elimination."""
    collected: dict[sympy.Expr, sympy.Expr] = {}
    for term in sympy.Add.make_args(sympy.expand(expr, power_exp=False)):
        coefficient, monomial = sympy.S.One, sympy.S.One
        for factor in sympy.Mul.make_args(term):
            if any(
                isinstance(s, sympy.Symbol) and symbols.split_derivative(s)[0] in variables
                for s in factor.free_symbols
            ):
                monomial *= factor
            else:
                coefficient *= factor
        collected[monomial] = collected.get(monomial, sympy.S.Zero) + coefficient
    terms = []
    for monomial, coefficient in collected.items():
        if coefficient.has(sympy.Add):
            coefficient = sympy.factor(coefficient)
        if coefficient != 0:
            terms.append(coefficient * monomial)
    return sympy.Add(*terms)


def grouped(notes: list[str], labels: list[str], keep: int = 3) -> list[str]:
    """Many notes of one kind (a long ladder) read as the first and a count of the rest."""
    if len(notes) <= keep:
        return notes
    shown = ", ".join(labels[1:4]) + (", ..." if len(labels) > 4 else "")
    return [notes[0], f"likewise for {len(notes) - 1} more: {shown}"]
