"""The text of a linear row's terms (k2/m1 x2, -(b1 + b2)/m1 x1', F/m1), worked out directly.

A 1000-body chain prints some 14,000 of them, and ``terms.term_text`` builds sympy products
(the signed coefficient, its numerator and denominator) for each only to compare them with 1.
Any other term goes to ``term_text``; both give the same text for every term.
"""

from __future__ import annotations

import sympy

from modelgen.analysis.terms import Term, numer_denom, term_text
from modelgen.expr.printer import SyntaxPrinter


def linear_term_text(term: Term, printer: SyntaxPrinter) -> tuple[bool, str]:
    """(negative, text) of one term, as ``terms.term_text`` gives it; direct for a symbol times a
    coefficient that is a rational number or a product of one with symbols, their integer
    powers and sums (k, -k/m, 1/m, 2 g/l, -(k1 + k2)/m1, b1 + b2); anything else goes to ``term_text``."""
    monomial, coefficient = term.monomial, term.coefficient
    if not monomial.is_Symbol:
        return term_text(term, printer)
    mono = printer.parenthesize(monomial, 50, strict=False)
    if coefficient.is_Add:  # (b1 + b2) x1': a sum keeps its signs inside
        return False, f"({printer.doprint(coefficient)}){printer.times}{mono}"
    if not _plain(coefficient):
        return term_text(term, printer)
    number, rest = coefficient.as_coeff_Mul()
    negative = number.p < 0
    if negative:
        if coefficient.is_Rational:
            coefficient = -coefficient
        elif number is sympy.S.NegativeOne:
            coefficient = rest  # what terms.negated gives: the minus off the number
        else:
            return term_text(term, printer)  # -2 k: negated keeps it unevaluated
    elif coefficient.is_Mul and any(factor.is_Add for factor in coefficient.args):
        return term_text(term, printer)  # (-k1 - k2)/m: the sign is inside the sum
    if coefficient is sympy.S.One:
        return negative, mono
    # Read off the negative powers as terms.numer_denom does, without building the products.
    above = below = False
    for factor in sympy.Mul.make_args(coefficient):
        if factor.is_Rational:
            above = above or factor.p != 1
            below = below or factor.q != 1
        elif factor.is_Pow and factor.exp.is_negative:
            below = True
        else:
            above = True
    times = printer.times
    if not above and below:
        denominator = numer_denom(coefficient)[1]
        text = printer.doprint(denominator)
        if denominator.is_Mul or denominator.is_Add:
            text = f"({text})"
        return negative, f"{mono}/{text}"
    if below:
        return negative, f"({printer.doprint(coefficient)}){times}{mono}"
    return negative, f"{printer.doprint(coefficient)}{times}{mono}"


def _plain(coefficient: sympy.Expr) -> bool:
    """A rational number, a symbol, an integer power of one, or a product of these and sums
    (-(k1 + k2)/m1: terms.numer_denom does not look inside a sum)."""
    if coefficient.is_Rational or _power(coefficient):
        return True
    return bool(coefficient.is_Mul) and all(
        factor.is_Rational or factor.is_Add or _power(factor) for factor in coefficient.args
    )


def _power(factor: sympy.Expr) -> bool:
    return bool(factor.is_Symbol) or bool(
        factor.is_Pow and factor.base.is_Symbol and factor.exp.is_Integer
    )
