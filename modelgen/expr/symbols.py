"""The sympy symbols modelgen works in: plain Symbols for q, q', q'' (fast), and the time t."""

from __future__ import annotations

from functools import cache

import sympy

t = sympy.Symbol("t", real=True)


@cache
def signal(name: str, order: int = 0) -> sympy.Symbol:
    """The symbol of a signal or coordinate, or of its time derivative of the given order.

    q, q', q'' are distinct plain symbols named as written; all are real.
    """
    return sympy.Symbol(name + "'" * order, real=True)


@cache
def parameter(name: str, positive: bool = True) -> sympy.Symbol:
    return sympy.Symbol(name, positive=True) if positive else sympy.Symbol(name, real=True)


@cache
def varying_parameter(name: str, positive: bool = True) -> sympy.Expr:
    """A parameter that changes with time, m(t)."""
    function = sympy.Function(name, positive=True) if positive else sympy.Function(name, real=True)
    return function(t)


def split_derivative(symbol: sympy.Symbol) -> tuple[str, int]:
    """'q''' -> ('q', 2): the base name and the derivative order of a signal symbol."""
    name = symbol.name
    base = name.rstrip("'")
    return base, len(name) - len(base)
