"""The explicit inverse of a one-variable law, x = h(y) from y = f(x), when it has exactly one.

A diode's i = Is (exp(v/VT) - 1) gives v = VT log(1 + i/Is); a cubic v = R i + a i^3 (three
roots) has none that holds for every value, so it gets no inverse."""

from __future__ import annotations

from functools import cache

import sympy

MAX_OPS = 40  # a law longer than this is not given to the solver
_VALUE = sympy.Dummy("y", real=True)


def explicit_inverse(law: sympy.Expr, variable: sympy.Symbol) -> sympy.Expr | None:
    """h with law(h(y)) = y for every y (y is ``inverse_value()``), or None."""
    if not law.has(variable) or sympy.count_ops(law) > MAX_OPS:
        return None
    return _inverse(law, variable)


def inverse_value() -> sympy.Dummy:
    """The symbol an inverse is written in: substitute the known value for it."""
    return _VALUE


@cache
def _inverse(law: sympy.Expr, variable: sympy.Symbol) -> sympy.Expr | None:
    try:
        solutions = sympy.solve(sympy.Eq(law, _VALUE), variable, dict=False)
    except (NotImplementedError, ValueError, TypeError):
        return None
    if len(solutions) != 1:
        return None
    solution = solutions[0]
    if not isinstance(solution, sympy.Expr) or solution.has(sympy.I, sympy.Piecewise):
        return None
    if solution.has(sympy.zoo, sympy.nan, sympy.oo):
        return None
    # the parameters are physical constants: checked as positive, as the course takes them
    positive = {
        s: sympy.Dummy(s.name, positive=True)
        for s in (law.free_symbols | solution.free_symbols) - {variable, _VALUE}
        if isinstance(s, sympy.Symbol)
    }
    residual = (law.xreplace({variable: solution}) - _VALUE).xreplace(positive)
    return solution if sympy.simplify(residual) == 0 else None
