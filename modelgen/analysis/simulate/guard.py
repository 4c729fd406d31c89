"""Numerics that refuse instead of crash: the state form made fit for numpy (sgn and Heaviside as
numpy's, DiracDelta as 0 away from its instant), values that leave the equations undefined
(m = 0) refused before the run, and a run that leaves the model's domain (the square root of a
negative level, the log of 0) or overflows stopped where it happens, with the reason in the
model's words: "the state left the model's domain at t = 4.52: h = -0.02 under sqrt".
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from typing import Any

import sympy

from modelgen.errors import Location, ModelgenError
from modelgen.expr import symbols
from modelgen.expr.printer import to_display


class UndefinedValues(ModelgenError):
    """Parameter values that make the state equations undefined (a division by zero)."""


class Stopped(Exception):
    """Raised inside the right-hand side: the run cannot go on past ``t`` (``where``: the
    input that caused it, if one did)."""

    def __init__(self, t: float, reason: str, where: Location | None = None) -> None:
        super().__init__(reason)
        self.t, self.reason, self.where = t, reason, where


class SimulationStopped(ModelgenError):
    """A run that left the model's domain or overflowed: the message says where and why, and
    ``rows`` hold the samples up to there."""

    def __init__(
        self,
        message: str,
        columns: tuple[str, ...],
        rows: tuple[tuple[float, ...], ...],
        location: Any,
    ) -> None:
        super().__init__(message, location)
        self.columns, self.rows = columns, rows


UNDEFINED = (sympy.zoo, sympy.nan, sympy.oo, -sympy.oo)


def numeric(expr: sympy.Expr) -> sympy.Expr:
    """``expr`` for numpy: DiracDelta is 0 away from its instant (an impulse from an input is a
    jump of the states, made by the run itself), Heaviside takes 1/2 at 0 as numpy's does."""
    if expr.has(sympy.DiracDelta):
        expr = expr.replace(sympy.DiracDelta, lambda *args: sympy.S.Zero)
    return expr


def refuse_undefined(
    f: Sequence[sympy.Expr],
    h: Sequence[sympy.Expr],
    names: Sequence[str],
    outputs: Sequence[str],
    zeros: Sequence[str],
) -> None:
    """UndefinedValues when a parameter's number leaves an equation undefined (m = 0)."""
    for label, expr in [*zip((f"{n}'" for n in names), f), *zip(outputs, h)]:
        if expr.has(*UNDEFINED):
            given = f" ({', '.join(f'{z} = 0' for z in zeros)})" if zeros else ""
            # A zero inertia, inductance or capacitance removes a derivative: the model derived
            # with it symbolic divides by it, and only re-deriving gives the lower order.
            hint = (
                f", or derive the limiting case with {' '.join(f'--set {z}=0' for z in zeros)} "
                "(a zero mass, inertia, inductance or capacitance removes a derivative: the "
                "order drops)"
                if zeros
                else ""
            )
            raise UndefinedValues(
                f"the equation of {label} is undefined with these parameter values{given}: "
                f"it divides by zero; give the parameters values that keep the model defined{hint}"
            )


def guarded(function: Callable[..., Any], describe: Callable[..., str]) -> Callable[..., Any]:
    """``function(t, y, w)`` that raises Stopped (with ``describe``'s reason) instead of
    returning a value that is not finite or raising a floating-point error."""
    import numpy

    def call(t: float, y: Any, w: Any) -> Any:
        try:
            value = function(t, y, w)
        except (OverflowError, ZeroDivisionError, ValueError) as error:
            raise Stopped(t, describe(t, y, w, str(error))) from None
        if not numpy.all(numpy.isfinite(numpy.asarray(value, dtype=float))):
            raise Stopped(t, describe(t, y, w, ""))
        return value

    return call


def domain_reason(
    f: Sequence[sympy.Expr],
    x: Sequence[sympy.Symbol],
    w: Sequence[sympy.Symbol],
    meanings: Mapping[sympy.Symbol, sympy.Symbol],
) -> Callable[..., str]:
    """The reason a right-hand side stopped at (t, y, w), in the model's words: which state
    took a value outside the domain of which function, or which one overflowed."""
    pieces = _domain_pieces(f)

    def describe(t: float, y: Any, w_values: Any, error: str) -> str:
        numbers = [t, *map(float, y), *map(float, w_values)]
        at = dict(zip([symbols.t, *x, *w], map(sympy.Float, numbers)))
        for function, argument, bad in pieces:
            try:
                value = complex(argument.xreplace(at).evalf(15))
            except (TypeError, ValueError, ZeroDivisionError, OverflowError):
                continue
            if value.imag == 0 and bad(value.real):
                return f"the state left the model's domain at t = {t:.6g}: " + _where(
                    argument, value.real, x, y, meanings, function
                )
        for state, value in zip(x, y):
            if not math.isfinite(float(value)) or abs(float(value)) > 1e300:
                name = to_display(meanings.get(state, state))
                return f"the state {name} overflows at t = {t:.6g}"
        overflow = " (a number past 1e308)" if "range" in error or "overflow" in error else ""
        return f"the state equations have no finite value at t = {t:.6g}{overflow}"

    return describe


def _where(
    argument: sympy.Expr,
    value: float,
    x: Sequence[sympy.Symbol],
    y: Any,
    meanings: Mapping[sympy.Symbol, sympy.Symbol],
    function: str,
) -> str:
    states = [(s, v) for s, v in zip(x, y) if argument.has(s)]
    if len(states) == 1 and argument.free_symbols - {states[0][0]} <= {symbols.t}:
        state, number = states[0]
        return f"{to_display(meanings.get(state, state))} = {float(number):.3g} under {function}"
    shown = to_display(argument.xreplace({s: meanings.get(s, s) for s in x}))
    return f"{shown} = {value:.3g} under {function}"


def _domain_pieces(
    f: Sequence[sympy.Expr],
) -> list[tuple[str, sympy.Expr, Callable[[float], bool]]]:
    """Every (function, argument, is-outside) of the state equations with a restricted domain."""
    pieces: list[tuple[str, sympy.Expr, Callable[[float], bool]]] = []
    for expr in f:
        for atom in sorted(
            expr.atoms(sympy.Pow, sympy.log, sympy.asin, sympy.acos), key=sympy.default_sort_key
        ):
            if isinstance(atom, sympy.Pow):
                exponent = atom.exp
                if exponent.is_Rational and not exponent.is_Integer:
                    name = "sqrt" if exponent.q == 2 else f"the power {to_display(exponent)}"
                    pieces.append((name, atom.base, lambda v: v < 0))
                if exponent.is_negative:
                    pieces.append(("a division", atom.base, lambda v: v == 0))
            elif isinstance(atom, sympy.log):
                pieces.append(("log", atom.args[0], lambda v: v <= 0))
            else:
                pieces.append((type(atom).__name__, atom.args[0], lambda v: abs(v) > 1))
    return pieces
