"""Split an expression into coefficient x monomial terms, ordered the way a textbook writes them.

``m*q'' + b*q' + k*q`` : each term is a coefficient free of the model's variables (parameters,
t) times a monomial in them; terms with the same monomial are collected ((b1 + b2) x1').
"""
from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import sympy

from ..expr.printer import SyntaxPrinter


@dataclass(frozen=True)
class Term:
    coefficient: sympy.Expr
    monomial: sympy.Expr  # 1 for a term free of the variables

    @property
    def value(self) -> sympy.Expr:
        return self.coefficient * self.monomial


def expand_linear(expr: sympy.Expr) -> sympy.Expr:
    """Distribute products over sums, but leave powers, and function arguments, alone."""
    return sympy.expand(expr, deep=False, mul=True, multinomial=False, power_exp=False,
                        power_base=False, log=False)


def split_terms(expr: sympy.Expr, variables: Sequence[sympy.Symbol]) -> list[Term]:
    """Collect ``expr`` by monomials in ``variables``, ordered: the linear terms in the order of
    ``variables``, then nonlinear terms, then the terms free of the variables."""
    variable_set = set(variables)
    position = {v: i for i, v in enumerate(variables)}
    collected: dict[sympy.Expr, sympy.Expr] = {}
    for term in sympy.Add.make_args(expand_linear(expr)):
        if not term.free_symbols & variable_set:
            coefficient, monomial = term, sympy.S.One
        else:
            coefficient, monomial = term.as_independent(*variable_set, as_Add=False)
        collected[monomial] = collected.get(monomial, sympy.S.Zero) + coefficient

    def key(item: tuple[sympy.Expr, sympy.Expr]) -> tuple[int, int, str]:
        monomial = item[0]
        if monomial in position:
            return (0, position[monomial], "")
        if monomial == 1:
            return (2, 0, "")
        first = min((position[s] for s in monomial.free_symbols if s in position), default=0)
        return (1, first, sympy.srepr(monomial))

    terms = [Term(c, m) for m, c in sorted(collected.items(), key=key) if c != 0]
    return terms


def term_text(term: Term, printer: SyntaxPrinter) -> tuple[bool, str]:
    """(negative, text) of one term, the coefficient written as a textbook does: (b1 + b2) x1',
    q_e/C, (k/m) x1, m g l sin(θ)."""
    coefficient, monomial = term.coefficient, term.monomial
    negative = coefficient.could_extract_minus_sign()
    if negative:
        coefficient = -coefficient
    times = printer.times
    if monomial == 1:
        return negative, printer.doprint(coefficient)
    mono = printer.parenthesize(monomial, 50, strict=False)
    if monomial.is_Add:
        mono = f"({printer.doprint(monomial)})"
    if coefficient == 1:
        return negative, mono
    if coefficient.is_Add:
        return negative, f"({printer.doprint(coefficient)}){times}{mono}"
    numerator, denominator = coefficient.as_numer_denom()
    if numerator == 1 and denominator != 1:
        below = printer.doprint(denominator)
        if denominator.is_Mul or denominator.is_Add:
            below = f"({below})"
        return negative, f"{mono}/{below}"
    if denominator != 1:
        return negative, f"({printer.doprint(coefficient)}){times}{mono}"
    return negative, f"{printer.doprint(coefficient)}{times}{mono}"


def join_terms(terms: Sequence[Term], printer: SyntaxPrinter) -> str:
    if not terms:
        return "0"
    parts = []
    for index, term in enumerate(terms):
        negative, text = term_text(term, printer)
        if index == 0:
            parts.append(f"-{text}" if negative else text)
        else:
            parts.append(f" - {text}" if negative else f" + {text}")
    return "".join(parts)


def make_printer(order: Mapping[str, int], display: bool) -> SyntaxPrinter:
    return SyntaxPrinter(order, display=display)
