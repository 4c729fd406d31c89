"""The numeric cross-check: evaluate expressions at random points of parameters and signals.

Points come from a fixed seed, so a verdict never depends on the run. Values are mpmath numbers
at 30 digits, computed by walking the sympy tree (sympy's own evalf is the fallback for what
the walk does not know); huge powers stay cheap and the work stays interruptible.
"""

from __future__ import annotations

import random
from collections.abc import Callable, Iterable, Sequence

import mpmath
import sympy
from sympy.core.function import AppliedUndef

from modelgen.expr import symbols

DIGITS = 30
TOLERANCE = mpmath.mpf("1e-18")
SEED = 41100
Point = dict[sympy.Basic, mpmath.mpf]
Signals = Callable[[sympy.Basic], bool]
_CONTEXT = mpmath.MPContext()
_CONTEXT.dps = DIGITS


def atoms_of(exprs: Iterable[sympy.Expr]) -> list[sympy.Basic]:
    """Every free symbol, applied function m(t) and derivative of one, in a stable order."""
    found: set[sympy.Basic] = set()
    for expr in exprs:
        found |= expr.free_symbols
        if expr.has(AppliedUndef):
            found |= expr.atoms(AppliedUndef)
            found |= expr.atoms(sympy.Derivative)
    return sorted(found, key=sympy.default_sort_key)


class Sampler:
    """Random points: parameters (and t, m(t)) fixed per draw, signals varied within it."""

    def __init__(self, is_signal: Signals) -> None:
        self.is_signal = is_signal
        self.random = random.Random(SEED)

    def value(self, atom: sympy.Basic, signal: bool) -> mpmath.mpf:
        negative = signal or (
            isinstance(atom, sympy.Symbol) and not atom.is_positive and atom != symbols.t
        )
        low, high = (-2.0, 2.0) if negative else (0.5, 3.0)
        return _CONTEXT.mpf(round(self.random.uniform(low, high), 12))

    def draws(
        self, atoms: Sequence[sympy.Basic], parameter_draws: int = 2, signal_draws: int = 3
    ) -> list[list[Point]]:
        """``parameter_draws`` groups of ``signal_draws`` points each."""
        fixed = [a for a in atoms if not self.is_signal(a)]
        varied = [a for a in atoms if self.is_signal(a)]
        groups = []
        for _ in range(parameter_draws):
            base = {a: self.value(a, False) for a in fixed}
            groups.append(
                [{**base, **{a: self.value(a, True) for a in varied}} for _ in range(signal_draws)]
            )
        return groups


class _Undefined(Exception):
    pass


_FUNCTIONS: dict[type, Callable[..., mpmath.mpf]] = {
    sympy.sin: _CONTEXT.sin,
    sympy.cos: _CONTEXT.cos,
    sympy.tan: _CONTEXT.tan,
    sympy.asin: _CONTEXT.asin,
    sympy.acos: _CONTEXT.acos,
    sympy.atan: _CONTEXT.atan,
    sympy.sinh: _CONTEXT.sinh,
    sympy.cosh: _CONTEXT.cosh,
    sympy.tanh: _CONTEXT.tanh,
    sympy.exp: _CONTEXT.exp,
    sympy.log: _CONTEXT.log,
    sympy.Abs: abs,
    sympy.sign: _CONTEXT.sign,
    sympy.atan2: _CONTEXT.atan2,
    sympy.Heaviside: lambda x, *rest: (
        _CONTEXT.mpf(1) if x > 0 else _CONTEXT.mpf(0) if x < 0 else _CONTEXT.mpf("0.5")
    ),
    sympy.Min: lambda *args: min(args),
    sympy.Max: lambda *args: max(args),
    # Samples are real, so an argument that evaluates is real: re(x) = x, im(x) = 0.
    sympy.re: lambda x: x,
    sympy.im: lambda x: _CONTEXT.mpf(0),
}


MAX_MAGNITUDE = 2000  # binary exponent past which a value counts as overflow


def _bounded(value: mpmath.mpf) -> mpmath.mpf:
    """exp(exp(exp(q))) overflows any sample: call it undefined before it eats memory."""
    if value and _CONTEXT.mag(value) > MAX_MAGNITUDE:
        raise _Undefined
    return value


def _walk(expr: sympy.Basic, point: Point) -> mpmath.mpf:
    return _bounded(_value(expr, point))


def _value(expr: sympy.Basic, point: Point) -> mpmath.mpf:
    if expr in point:
        return point[expr]
    if expr.is_Rational:
        return _CONTEXT.mpf(expr.p) / expr.q
    if expr.is_Float:
        return _CONTEXT.mpf(expr)
    if expr.is_Add:
        return _CONTEXT.fsum(_walk(arg, point) for arg in expr.args)
    if expr.is_Mul:
        result = _CONTEXT.mpf(1)
        for arg in expr.args:
            result *= _walk(arg, point)
        return result
    if expr.is_Pow:
        base = _walk(expr.base, point)
        exponent = expr.exp
        if exponent.is_Integer:
            if base == 0 and exponent < 0:
                raise _Undefined
            return base ** int(exponent)
        power = _walk(exponent, point)
        if base < 0 or (base == 0 and power <= 0):
            raise _Undefined  # complex or infinite
        if base and abs(power * _CONTEXT.log(abs(base), 2)) > MAX_MAGNITUDE:
            raise _Undefined
        return base**power
    function = _FUNCTIONS.get(type(expr))
    if function is not None:
        args = [_walk(arg, point) for arg in expr.args]
        if type(expr) is sympy.log and args[0] <= 0:
            raise _Undefined
        if type(expr) in (sympy.asin, sympy.acos) and abs(args[0]) > 1:
            raise _Undefined
        if type(expr) in (sympy.exp, sympy.sinh, sympy.cosh) and abs(args[0]) > MAX_MAGNITUDE:
            raise _Undefined
        return function(*args)
    if expr is sympy.pi:
        return _CONTEXT.pi
    if expr is sympy.E:
        return _CONTEXT.e
    value = (
        (sympy.S.One * expr)
        .xreplace({k: sympy.Float(v, DIGITS) for k, v in point.items()})
        .evalf(DIGITS)
    )
    if not value.is_Number or not value.is_real or value.has(sympy.zoo, sympy.nan):
        raise _Undefined
    return _CONTEXT.mpf(value)


def evaluate(expr: sympy.Expr, point: Point) -> mpmath.mpf | None:
    """The real value of ``expr`` at ``point``, or None where it is undefined or complex."""
    try:
        value = _walk(sympy.S.One * expr, point)
    except (_Undefined, ZeroDivisionError, OverflowError, ValueError, TypeError, ArithmeticError):
        return None
    if not isinstance(value, type(_CONTEXT.mpf(0))) or not _CONTEXT.isfinite(value):
        return None
    return value


def close(a: mpmath.mpf, b: mpmath.mpf, scale: mpmath.mpf | None = None) -> bool:
    size = max(abs(a), abs(b), abs(scale) if scale is not None else 0, 1)
    return bool(abs(a - b) <= TOLERANCE * size)


def equal_everywhere(left: sympy.Expr, right: sympy.Expr, is_signal: Signals) -> bool | None:
    """Whether ``left == right`` at every sampled point; None if no point could be evaluated."""
    groups = Sampler(is_signal).draws(atoms_of([left, right]))
    checked = 0
    for group in groups:
        for point in group:
            a, b = evaluate(left, point), evaluate(right, point)
            if a is None or b is None:
                continue
            checked += 1
            if not close(a, b):
                return False
    return True if checked else None


def proportional(student: sympy.Expr, model: sympy.Expr, is_signal: Signals) -> bool | None:
    """Whether ``student = c * model`` with c nonzero and free of the signals.

    Within one parameter draw the ratio must be the same at every signal point.
    """
    groups = Sampler(is_signal).draws(atoms_of([student, model]), 2, 4)
    decided = False
    for group in groups:
        ratio = None
        ratios = 0  # one ratio alone proves nothing about proportionality
        for point in group:
            s, m = evaluate(student, point), evaluate(model, point)
            if s is None or m is None:
                continue
            if abs(m) <= TOLERANCE:
                if not close(s, _CONTEXT.mpf(0)):
                    return False
                continue
            current = s / m
            if abs(current) <= TOLERANCE:
                return False
            if ratio is not None and not close(current, ratio):
                return False
            ratio = current
            ratios += 1
            decided = decided or ratios > 1
    return True if decided else None


def exact_point(exprs: Iterable[sympy.Expr]) -> dict[sympy.Basic, sympy.Rational]:
    """A random point of rational numbers: an exact value there that is nonzero proves an
    expression nonzero."""
    chooser = random.Random(SEED)
    return {
        atom: sympy.Rational(chooser.randint(11, 97), chooser.randint(7, 31))
        for atom in atoms_of(exprs)
    }


def solve(matrix: Sequence[Sequence[mpmath.mpf]], vector: Sequence[mpmath.mpf]) -> list | None:
    """The solution of ``matrix x = vector`` at 30 digits; None when the matrix is singular
    there (relative to the size of its entries)."""
    size = max((abs(v) for row in matrix for v in row), default=0)
    if not size:
        return None
    try:
        A = _CONTEXT.matrix([list(row) for row in matrix])
        if abs(_CONTEXT.det(A)) <= TOLERANCE * size ** len(matrix):
            return None
        x = _CONTEXT.lu_solve(A, _CONTEXT.matrix(list(vector)))
    except (ZeroDivisionError, ValueError):
        return None
    return [x[i] for i in range(len(vector))]
