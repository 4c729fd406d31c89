"""The dimension of a sympy expression from the dimensions of its symbols."""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from fractions import Fraction

import sympy

from modelgen.analysis.units.dimension import ONE, TIME, Dimension
from modelgen.expr import symbols

Lookup = Mapping[sympy.Basic, Dimension]
_TRANSCENDENTAL = (
    sympy.sin,
    sympy.cos,
    sympy.tan,
    sympy.asin,
    sympy.acos,
    sympy.atan,
    sympy.sinh,
    sympy.cosh,
    sympy.tanh,
    sympy.exp,
    sympy.log,
)
_DIMENSIONLESS_RESULT = (sympy.sign, sympy.Heaviside)


class DimensionConflict(Exception):
    """Inside one expression, two things that must agree do not (sin of a length, q + q')."""


class Dimensions:
    """The dimension of a sympy expression from the dimensions of its symbols (None: unknown)."""

    def __init__(self, lookup: Lookup, show: Callable[[sympy.Expr], str] = str) -> None:
        self.lookup = lookup
        self.show = show

    def of(self, expr: sympy.Expr) -> Dimension | None:
        if expr.is_Number or expr.is_NumberSymbol or expr in (sympy.E, sympy.I):
            return ONE
        if expr in self.lookup:
            return self.lookup[expr]
        if expr == symbols.t:
            return TIME
        if isinstance(expr, sympy.Symbol) or (
            isinstance(expr, sympy.Function)
            and expr.args == (symbols.t,)
            and not isinstance(expr, _TRANSCENDENTAL)
        ):
            return None
        if expr.is_Add:
            return self.common(expr.args, expr)
        if expr.is_Mul:
            result = ONE
            for factor in expr.args:
                found = self.of(factor)
                if found is None:
                    return None
                result = result * found
            return result
        if expr.is_Pow:
            return self.power(expr)
        if isinstance(expr, _TRANSCENDENTAL):
            self.dimensionless(expr.args[0], expr)
            return ONE
        if isinstance(expr, _DIMENSIONLESS_RESULT):
            self.of(expr.args[0])
            return ONE
        if isinstance(expr, sympy.atan2):
            self.common(expr.args, expr)
            return ONE
        if isinstance(expr, (sympy.Abs, sympy.Min, sympy.Max)):
            return self.common(expr.args, expr)
        return None

    def power(self, expr: sympy.Expr) -> Dimension | None:
        base, exponent = expr.as_base_exp()
        if exponent.is_Rational:
            found = self.of(base)
            return None if found is None else found ** Fraction(int(exponent.p), int(exponent.q))
        self.dimensionless(exponent, expr)
        self.dimensionless(base, expr)
        return ONE

    def dimensionless(self, argument: sympy.Expr, whole: sympy.Expr) -> None:
        found = self.of(argument)
        if found is not None and not found.dimensionless:
            raise DimensionConflict(
                f"{self.show(whole)} needs a dimensionless argument, but "
                f"{self.show(argument)} is {found}"
            )

    def common(self, parts: Sequence[sympy.Expr], whole: sympy.Expr) -> Dimension | None:
        known: tuple[sympy.Expr, Dimension] | None = None
        for part in parts:
            found = self.of(part)
            if found is None:
                continue
            if known is None:
                known = (part, found)
            elif found != known[1]:
                raise DimensionConflict(
                    f"{self.show(whole)} combines {self.show(known[0])} "
                    f"({known[1]}) with {self.show(part)} ({found})"
                )
        return known[1] if known else None
