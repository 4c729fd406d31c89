"""The governing ODEs in canonical textbook form: unknowns on the left, inputs on the right."""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import sympy

from modelgen.analysis.terms import Term, collect_terms, looks_negative
from modelgen.analysis.variables import Variables


@dataclass(frozen=True)
class ODE:
    """``sum(lhs) = sum(rhs)``: m q'' + b q' + k q = u + d."""

    unknown: str
    lhs: tuple[Term, ...]
    rhs: tuple[Term, ...]
    order: int

    @property
    def lhs_expr(self) -> sympy.Expr:
        return sympy.Add(*(term.value for term in self.lhs))

    @property
    def rhs_expr(self) -> sympy.Expr:
        return sympy.Add(*(term.value for term in self.rhs))


def canonical(residual: sympy.Expr, index: int, variables: Variables) -> ODE:
    terms, monomials = collect_terms(residual, variables.equation_rank(index))
    lhs, rhs = [], []
    for term in terms:
        if _has_unknown(term.monomial, variables):
            lhs.append(term)
        else:
            rhs.append(Term(-term.coefficient, term.monomial))
    # The leading term is written positive (m q'', not -m q'').
    if lhs and looks_negative(lhs[0].coefficient):
        lhs = [Term(-t.coefficient, t.monomial) for t in lhs]
        rhs = [Term(-t.coefficient, t.monomial) for t in rhs]
    lhs, rhs = _drives_on_the_right(lhs, rhs, index, variables)
    # The unknowns' index (not a set rebuilt per equation: that was quadratic in the bodies);
    # every unknown of the residual is in a monomial, also one whose terms cancel.
    highest = max(
        (
            found[1]
            for monomial in monomials
            for s in _symbols_of(monomial)
            if (found := variables.unknown_index(s)) is not None
        ),
        default=0,
    )
    return ODE(variables.unknowns[index], tuple(lhs), tuple(rhs), highest)


def _symbols_of(expr: sympy.Expr) -> Iterable[sympy.Basic]:
    return (expr,) if type(expr) is sympy.Symbol else expr.free_symbols


def _has_unknown(monomial: sympy.Expr, variables: Variables) -> bool:
    return any(variables.unknown_index(s) is not None for s in _symbols_of(monomial))


def _drives_on_the_right(
    lhs: list[Term], rhs: list[Term], index: int, variables: Variables
) -> tuple[list[Term], list[Term]]:
    """A linear term in another physical domain's unknown that drives this equation — the
    motor torque Kt i on the rotor — goes to the right with the inputs: J w' + b w = Kt i - tl.
    (The back emf Ke w opposes the armature current, so it stays a drop on the left.)"""
    families = variables.families
    if not families or families[index] == "generic":
        return lhs, rhs
    moved = []
    for term in lhs:
        found = variables.unknown_index(term.monomial)
        if (
            found is not None
            and families[found[0]] not in (families[index], "generic")
            and looks_negative(term.coefficient)
        ):
            moved.append(term)
    if not moved:
        return lhs, rhs
    drives = [Term(-t.coefficient, t.monomial) for t in moved]
    return [t for t in lhs if t not in moved], drives + rhs
