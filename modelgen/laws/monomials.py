"""``sympy.expand`` for the expressions of the energy method: sums and products of monomials in
symbols, numbers, integer powers and functions (sin, cos, l(t)) of already expanded arguments.

Such an expression expands by distributing products over sums alone: every product of two of
its monomials is again such a monomial, which ``sympy.expand`` would leave as it is, so the sum
of the products is exactly what ``sympy.expand`` returns (the same terms, collected by the same
Add). ``sympy.expand`` walks each term with five hints until nothing changes (about half the
time of a 4-link chain); anything outside the form above (exp, log, a power of a sum, a
fractional power) still goes to it.
"""

from __future__ import annotations

import functools
import itertools
from collections.abc import Sequence

import sympy
from sympy.core.function import AppliedUndef

_ZERO = sympy.S.Zero
_SIMPLE_FUNCTIONS = (sympy.sin, sympy.cos, AppliedUndef)


def expanded(expr: sympy.Expr) -> sympy.Expr:
    """``sympy.expand(expr)``, by distribution when every factor is a plain monomial factor."""
    terms = _terms(expr)
    if terms is None:
        return sympy.expand(expr)
    return sympy.Add(*terms)


def expanded_sum(products: Sequence[Sequence[sympy.Expr]]) -> sympy.Expr:
    """``sympy.expand`` of a sum of products (each a sequence of factors), distributed from the
    plain monomials of each factor; by sympy.expand when a factor has none."""
    found: list[sympy.Expr] = []
    for factors in products:
        if any(factor is _ZERO for factor in factors):
            continue
        split = []
        for factor in factors:
            terms = plain_terms(factor)
            if terms is None:
                return sympy.expand(sympy.Add(*(sympy.Mul(*f) for f in products)))
            split.append(terms)
        found.extend(sympy.Mul(*choice) for choice in itertools.product(*split))
    return sympy.Add(*found)


@functools.lru_cache(maxsize=4096)
def plain_terms(expr: sympy.Expr) -> tuple[sympy.Expr, ...] | None:
    """The monomials whose sum is ``expr`` expanded, or None where it needs sympy.expand.
    Any product of such monomials is again one: its own expansion."""
    terms = _terms(expr)
    return None if terms is None else tuple(terms)


def _terms(expr: sympy.Expr) -> list[sympy.Expr] | None:
    if expr.is_Add:
        found: list[sympy.Expr] = []
        for term in expr.args:
            parts = _terms(term)
            if parts is None:
                return None
            found.extend(parts)
        return found
    if expr.is_Mul:
        if all(not factor.is_Add for factor in expr.args):
            return [expr] if all(_plain(factor) for factor in expr.args) else None
        products: list[sympy.Expr] = [sympy.S.One]
        plain: list[sympy.Expr] = []
        for factor in expr.args:
            if factor.is_Add:
                parts = _terms(factor)
                if parts is None:
                    return None
                products = [sympy.Mul(p, q) for p in products for q in parts]
            elif _plain(factor):
                plain.append(factor)
            else:
                return None
        if not plain:
            return products
        return [sympy.Mul(*plain, p) for p in products]
    return [expr] if _plain(expr) else None


def _plain(factor: sympy.Expr) -> bool:
    """A factor sympy.expand leaves alone, whatever it is multiplied by: a number, a symbol,
    an integer power of a symbol or function, or a function of expanded arguments."""
    if factor.is_Atom:
        return bool(factor.is_Symbol or factor.is_Rational)
    if factor.is_Pow:
        base = factor.base
        if not factor.exp.is_Integer:
            return False
        return bool(base.is_Symbol) or (isinstance(base, _SIMPLE_FUNCTIONS) and _plain(base))
    if isinstance(factor, _SIMPLE_FUNCTIONS):
        return all(_expanded_argument(argument) for argument in factor.args)
    return False


def _expanded_argument(argument: sympy.Expr) -> bool:
    if argument.is_Add:
        return all(_monomial(term) for term in argument.args)
    return _monomial(argument)


def _monomial(term: sympy.Expr) -> bool:
    if term.is_Mul:
        return all(not factor.is_Add and _plain(factor) for factor in term.args)
    return _plain(term)
