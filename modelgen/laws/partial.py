"""Partial derivatives in one plain symbol (a coordinate q or its rate q'), by the chain rule
on the few kinds of expression an energy is made of: sums, products, integer powers, sin and
cos. Anything else goes to ``sympy.diff``.

sympy.diff builds and evaluates a Derivative at every level of the expression (up to 8 ms for
one mass-matrix entry of a 4-link chain on the loaded machine); the rule below gives the same
derivative, term for term, in a fraction of that. The energy method differentiates every entry of M(q), every
velocity and V and D by every coordinate, so this is most of its differentiation.
"""

from __future__ import annotations

import sympy

_ZERO = sympy.S.Zero


def partial(expr: sympy.Expr, symbol: sympy.Symbol) -> sympy.Expr:
    """∂expr/∂symbol for a plain Symbol ``symbol``."""
    if expr == symbol:
        return sympy.S.One
    if expr.is_Atom:
        return _ZERO
    if expr.is_Add:
        rates = [rate for term in expr.args if (rate := partial(term, symbol)) is not _ZERO]
        return sympy.Add(*rates) if rates else _ZERO
    if expr.is_Mul:
        factors = expr.args
        terms = []
        for index, factor in enumerate(factors):
            rate = partial(factor, symbol)
            if rate is not _ZERO:
                terms.append(sympy.Mul(*factors[:index], rate, *factors[index + 1 :]))
        return sympy.Add(*terms)
    if expr.is_Pow and expr.exp.is_Integer:
        base_rate = partial(expr.base, symbol)
        if base_rate is _ZERO:
            return _ZERO
        return sympy.Mul(expr.exp, expr.base ** (expr.exp - 1), base_rate)
    if isinstance(expr, (sympy.sin, sympy.cos)):
        angle = expr.args[0]
        angle_rate = partial(angle, symbol)
        if angle_rate is _ZERO:
            return _ZERO
        slope = sympy.cos(angle) if isinstance(expr, sympy.sin) else -sympy.sin(angle)
        return slope * angle_rate
    return sympy.diff(expr, symbol)
