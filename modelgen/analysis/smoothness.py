"""Smoothness by differentiability: where a term's formula switches, is it C¹ there?

A term such as c v|v| changes formula where v = 0 (c v² on one side, -c v² on the other). It is
continuously differentiable (C¹) when both pieces meet with equal values and equal slopes,
which is all linearization needs: v|v|, v³ sgn(v) and max(0, x)² are; |v| and max(0, x) have a
kink (equal values, different slopes) and sgn(v) a jump. A fractional power h^p with p < 1
(the orifice's sqrt(h)) is smooth for h > 0 but not differentiable at h = 0, where its slope
grows without bound. Each verdict comes with the place that decides it.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import sympy

SWITCHING = (
    sympy.sign,
    sympy.Abs,
    sympy.Heaviside,
    sympy.Min,
    sympy.Max,
    sympy.Piecewise,
    sympy.floor,
    sympy.ceiling,
)
# verdicts: "C1" (pieces meet with equal slopes), "kink" (equal values, different slopes),
# "jump" (different values), "singular" (not differentiable at a point: unbounded slope),
# "undecided" (the switch could not be analysed: taken as not smooth).
NOT_SMOOTH = ("kink", "jump", "undecided")


@dataclass(frozen=True)
class Switch:
    """A point where a term may fail to be differentiable, and the verdict there."""

    atom: sympy.Expr  # abs(v), sgn(v), max(0, x), sqrt(h)
    argument: sympy.Expr  # the expression that is 0 there (v, x, h); the atom when unknown
    verdict: str


def branches(atom: sympy.Expr) -> tuple[sympy.Expr, sympy.Expr, sympy.Expr] | None:
    """(g, piece where g > 0, piece where g < 0) of a switching function; None if it has none."""
    if isinstance(atom, sympy.sign):
        return atom.args[0], sympy.S.One, sympy.S.NegativeOne
    if isinstance(atom, sympy.Abs):
        return atom.args[0], atom.args[0], -atom.args[0]
    if isinstance(atom, sympy.Heaviside):
        return atom.args[0], sympy.S.One, sympy.S.Zero
    if isinstance(atom, (sympy.Max, sympy.Min)):
        first = atom.args[0]
        rest = atom.func(*atom.args[1:]) if len(atom.args) > 2 else atom.args[1]
        larger, smaller = (first, rest) if isinstance(atom, sympy.Max) else (rest, first)
        return first - rest, larger, smaller
    return None


def _solved_for(argument: sympy.Expr, dynamic: set[sympy.Symbol]) -> dict | None:
    """{s: s0} with argument = 0 at s = s0, for a dynamic s the argument is linear in."""
    for s in sorted(argument.free_symbols & dynamic, key=lambda x: x.name):
        slope = sympy.diff(argument, s)
        if slope != 0 and not slope.has(s):
            return {s: sympy.expand(s - argument / slope)}
    return None


def _vanishes(expr: sympy.Expr) -> bool:
    return sympy.simplify(expr) == 0


def across(expr: sympy.Expr, atom: sympy.Expr, dynamic: set[sympy.Symbol]) -> str:
    """The verdict on ``expr`` where the switching ``atom`` changes piece."""
    if isinstance(atom, (sympy.floor, sympy.ceiling)):
        return "jump"
    pieces = branches(atom)
    if pieces is None:
        return "undecided"
    argument, plus, minus = pieces
    at = _solved_for(argument, dynamic)
    if at is None:
        return "undecided"
    gap = expr.xreplace({atom: plus}) - expr.xreplace({atom: minus})
    if not _vanishes(gap.xreplace(at)):
        return "jump"
    for variable in sorted(gap.free_symbols & dynamic, key=lambda x: x.name):
        if not _vanishes(sympy.diff(gap, variable).xreplace(at)):
            return "kink"
    return "C1"


def _singular_powers(expr: sympy.Expr, dynamic: set[sympy.Symbol]) -> list[sympy.Expr]:
    """Fractional powers h^p, p < 1, of a dynamic base: not differentiable where h = 0."""
    found = []
    for power in expr.atoms(sympy.Pow):
        exponent = power.exp
        if (
            exponent.is_Rational
            and not exponent.is_Integer
            and exponent < 1
            and power.base.free_symbols & dynamic
        ):
            found.append(power)
    return sorted(found, key=sympy.default_sort_key)


def switches(expr: sympy.Expr, dynamic: Iterable[sympy.Symbol]) -> tuple[Switch, ...]:
    """Every place in ``expr`` where its differentiability is in question, with the verdict."""
    moving = set(dynamic)
    result = []
    for atom in sorted(expr.atoms(*SWITCHING), key=sympy.default_sort_key):
        if not atom.free_symbols & moving:
            continue
        pieces = branches(atom)
        argument = pieces[0] if pieces is not None else atom
        if isinstance(atom, (sympy.floor, sympy.ceiling)):
            argument = atom.args[0]
        if argument.could_extract_minus_sign():
            argument = -argument  # max(0, x) switches at x = 0, not -x = 0
        result.append(Switch(atom, argument, across(expr, atom, moving)))
    for power in _singular_powers(expr, moving):
        result.append(Switch(power, power.base, "singular"))
    return tuple(result)


def is_smooth(expr: sympy.Expr, dynamic: Iterable[sympy.Symbol]) -> bool:
    """C¹ wherever it switches (a fractional power's singular point does not count)."""
    return not any(s.verdict in NOT_SMOOTH for s in switches(expr, dynamic))
