"""The governing ODEs in canonical textbook form: unknowns on the left, inputs on the right."""
from __future__ import annotations

from dataclasses import dataclass

import sympy

from .terms import Term, split_terms
from .variables import Variables, derivative_order, is_unknown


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
    order = variables.lhs_order(index)
    terms = split_terms(residual, [*order, *variables.signal_symbols()])
    lhs = [term for term in terms if any(is_unknown(s, variables.unknowns)
                                         for s in term.monomial.free_symbols)]
    rhs = [Term(-term.coefficient, term.monomial) for term in terms if term not in lhs]
    # The leading term is written positive (m q'', not -m q'').
    if lhs and lhs[0].coefficient.could_extract_minus_sign():
        lhs = [Term(-t.coefficient, t.monomial) for t in lhs]
        rhs = [Term(-t.coefficient, t.monomial) for t in rhs]
    unknown = variables.unknowns[index]
    highest = max(derivative_order(residual, name) for name in variables.unknowns)
    return ODE(unknown, tuple(lhs), tuple(rhs), max(highest, 0))
