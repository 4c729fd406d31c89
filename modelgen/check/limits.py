"""Bounds that keep every comparison of an answer finite: expansion size, exponents, wall time.

The parser already limits length, depth, tokens and each written exponent; an answer can still
ask for ``(q + q' + u)^100`` or ``((q^100)^100)^100``, so before any expansion the size the
expansion would reach is estimated and refused past a limit, and each answer runs under a
deadline (SIGALRM) that turns a runaway computation into an error instead of a stall.
"""
from __future__ import annotations

import math
import signal
import threading
from collections.abc import Iterator
from contextlib import contextmanager

import sympy

from ..errors import ModelgenError

MAX_TERMS = 3000  # terms an answer may expand to
MAX_POWER = 100  # the largest integer exponent anywhere in a built answer
DEFAULT_TIME_LIMIT = 5.0  # seconds per answer


class TooLarge(ModelgenError):
    """An answer that cannot be compared within the bounds (exit 2, like any bad input)."""


def guard_size(expr: sympy.Basic, what: str = "answer") -> None:
    """Refuse an expression whose full expansion would exceed MAX_TERMS terms."""
    terms, inner = _estimate(expr)
    if terms > MAX_TERMS or inner > MAX_TERMS:
        raise TooLarge(f"{what} is too large to compare: it expands to more than {MAX_TERMS} "
                       "terms")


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
    return sympy.expand(expr, deep=True, mul=True, multinomial=True, power_exp=False,
                        power_base=False, log=False)


class Deadline(ModelgenError):
    """An answer whose comparison ran past its time limit."""


@contextmanager
def deadline(seconds: float | None, what: str = "answer") -> Iterator[None]:
    """Raise Deadline in the block after ``seconds`` (main thread on Unix; else unbounded)."""
    usable = (seconds and seconds > 0 and hasattr(signal, "setitimer")
              and threading.current_thread() is threading.main_thread())
    if not usable:
        yield
        return

    def expire(signum: int, frame: object) -> None:
        raise Deadline(f"{what} is too large to decide within {seconds:g} s")

    previous = signal.signal(signal.SIGALRM, expire)
    signal.setitimer(signal.ITIMER_REAL, float(seconds or 0))
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)
