"""The governing ODEs in canonical textbook form: unknowns on the left, inputs on the right."""
from __future__ import annotations

from dataclasses import dataclass

import sympy

from .terms import Term, looks_negative, split_terms
from .variables import Variables, orders_of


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
    terms = split_terms(residual, variables.equation_rank(index))
    lhs, rhs = [], []
    for term in terms:
        if any(variables.unknown_index(s) is not None for s in term.monomial.free_symbols):
            lhs.append(term)
        else:
            rhs.append(Term(-term.coefficient, term.monomial))
    # The leading term is written positive (m q'', not -m q'').
    if lhs and looks_negative(lhs[0].coefficient):
        lhs = [Term(-t.coefficient, t.monomial) for t in lhs]
        rhs = [Term(-t.coefficient, t.monomial) for t in rhs]
    highest = max(orders_of([residual], variables.unknowns).values(), default=0)
    return ODE(variables.unknowns[index], tuple(lhs), tuple(rhs), highest)
