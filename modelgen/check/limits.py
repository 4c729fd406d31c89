"""Bounds that keep every comparison of an answer finite: expansion size, exponents, wall time.

The parser already limits length, depth, tokens and each written exponent; an answer can still
ask for ``(q + q' + u)^100`` or ``((q^100)^100)^100``, so before any expansion the size the
expansion would reach is estimated and refused past a limit, and each answer runs under a
deadline (SIGALRM) that turns a runaway computation into an error instead of a stall.
"""

from __future__ import annotations

import math
from collections.abc import Iterator
from contextlib import contextmanager

import sympy

from modelgen.errors import Location, ModelgenError
from modelgen.limits import TimeLimitExceeded, time_limit

MAX_TERMS = 3000  # terms an answer may expand to
MAX_POWER = 100  # the largest integer exponent anywhere in a built answer
DEFAULT_TIME_LIMIT = 5.0  # seconds per answer


class TooLarge(ModelgenError):
    """An answer that cannot be compared within the bounds (exit 2, like any bad input)."""


def guard_size(expr: sympy.Basic, what: str = "answer") -> None:
    """Refuse an expression whose full expansion would exceed MAX_TERMS terms."""
    terms, inner = _estimate(expr)
    if terms > MAX_TERMS or inner > MAX_TERMS:
        raise TooLarge(f"{what} is too large to compare: it expands to more than {MAX_TERMS} terms")


def _estimate(expr: sympy.Basic) -> tuple[int, int]:
    """(terms after expansion, work spent expanding inside function arguments), both capped."""
    cap = MAX_TERMS + 1
    if expr.is_Atom:
        return 1, 0
    if expr.is_Add:
        total, inner = 0, 0
        for arg in expr.args:
            terms, work = _estimate(arg)
            total, inner = min(cap, total + terms), min(cap, inner + work)
        return total, inner
    if expr.is_Mul:
        total, inner = 1, 0
        for arg in expr.args:
            terms, work = _estimate(arg)
            total, inner = min(cap, total * terms), min(cap, inner + work)
        return total, inner
    if expr.is_Pow:
        base, exponent = expr.args
        terms, inner = _estimate(base)
        work = _estimate(exponent)[0] if not exponent.is_Number else 0
        if exponent.is_Integer:
            power = abs(int(exponent)) if abs(exponent) <= MAX_POWER else None
            if power is None:
                raise TooLarge(f"exponent {exponent} is too large (the limit is {MAX_POWER})")
            if exponent > 0 and terms > 1:
                # Monomials of a multinomial (a + b + ...)^n: C(terms + n - 1, n).
                terms = min(cap, math.comb(min(terms, cap) + power - 1, power))
            elif exponent < 0:
                terms = 1  # 1/(...) stays one term; its base is expanded on its own
                inner = min(cap, inner + _estimate(base)[0])
        else:
            terms = 1
        return terms, min(cap, inner + work)
    # A function (sin, sign, m(t)): one term, with its arguments expanded on their own.
    inner = 0
    for arg in expr.args:
        terms, work = _estimate(arg)
        inner = min(cap, inner + terms + work)
    return 1, inner


def expand_full(expr: sympy.Expr) -> sympy.Expr:
    """Distribute products and integer powers (bounded by ``guard_size`` first)."""
    guard_size(expr)
    return sympy.expand(
        expr, deep=True, mul=True, multinomial=True, power_exp=False, power_base=False, log=False
    )


class Deadline(TimeLimitExceeded):
    """An answer whose comparison ran past its time limit."""


@contextmanager
def deadline(
    seconds: float | None, what: str = "answer", location: Location | None = None
) -> Iterator[None]:
    """Raise Deadline in the block after ``seconds`` (main thread on Unix; else unbounded).
    Nested in the run's own limit (modelgen.limits), which keeps running across answers; when
    the run's limit passes first, its message is located at ``location`` (the answer)."""
    with time_limit(seconds, what, Deadline, location):
        yield


MAX_IDENTITY_OPS = 40  # operations a difference may have for the identity look to be tried
MAX_IDENTITY_TERMS = 500  # terms its numerator may expand to


def proves_zero(expr: sympy.Expr) -> bool:
    """Whether ``expr`` is zero once its functions are written as exponentials and expanded.

    The term-by-term comparison cannot see an identity between functions (sin(q)^2 + cos(q)^2
    = 1, 2 sin(q/2) cos(q/2) = sin(q), tan = sin/cos); this second symbolic look proves those
    before the numeric check may disagree with it. sympy's simplify would prove more, but it
    can take minutes on a 60-operation expression; this is bounded and fast, and a difference
    it cannot prove stays undecided. Small differences only; deterministic (no timing).
    """
    if sympy.count_ops(expr) > MAX_IDENTITY_OPS:
        return proves_trig_zero(expr)
    try:
        rewritten = expr.rewrite(sympy.exp)
        if max(_estimate(rewritten)) > MAX_IDENTITY_TERMS:
            return False
        flat = _expand_exp(rewritten)
        if flat == 0:
            return True
        top = sympy.numer(sympy.together(flat))
        if max(_estimate(top)) > MAX_IDENTITY_TERMS:
            return False
        return bool(_expand_exp(top) == 0)
    except (TooLarge, ValueError, TypeError, ZeroDivisionError):
        return False


MAX_TRIG_OPS = 400  # a mass-matrix solution of two or three coordinates fits


def proves_trig_zero(expr: sympy.Expr) -> bool:
    """Whether ``expr``, a rational function of parameters, signals and the sines and cosines
    of their sums (a mass matrix M(q) solved), is zero: its numerator is a polynomial in
    sin(a), cos(a) of single angles (after expand_trig), and reducing it modulo
    sin(a)^2 + cos(a)^2 - 1 (these are a Groebner basis) gives 0 exactly when it is zero."""
    if sympy.count_ops(expr) > MAX_TRIG_OPS or not expr.has(sympy.sin, sympy.cos):
        return False
    try:
        top = sympy.numer(sympy.together(sympy.expand_trig(expr)))
        top = sympy.expand(top)
        if max(_estimate(top)) > MAX_IDENTITY_TERMS:
            return False
        angles = sorted(
            {f.args[0] for f in top.atoms(sympy.sin, sympy.cos)}, key=sympy.default_sort_key
        )
        if not angles or top.atoms(sympy.tan, sympy.exp):
            return bool(top == 0)
        sines = [sympy.Dummy(f"s{i}") for i in range(len(angles))]
        cosines = [sympy.Dummy(f"c{i}") for i in range(len(angles))]
        table = {sympy.sin(a): s for a, s in zip(angles, sines)}
        table.update({sympy.cos(a): c for a, c in zip(angles, cosines)})
        polynomial = top.xreplace(table)
        if polynomial.has(*angles):
            return False  # an angle outside a sine or cosine: not this kind of identity
        basis = [s**2 + c**2 - 1 for s, c in zip(sines, cosines)]
        _, remainder = sympy.reduced(polynomial, basis, *sines, *cosines)
        return bool(sympy.expand(remainder) == 0)
    except (TooLarge, ValueError, TypeError, ZeroDivisionError, sympy.PolynomialError):
        return False


def _expand_exp(expr: sympy.Expr) -> sympy.Expr:
    """Expand, merging products of exponentials (e^a e^b = e^(a+b)) so that they cancel."""
    expanded = sympy.expand(expr, power_exp=True)
    return sympy.expand(sympy.powsimp(expanded, combine="exp"))
