"""Equilibria without a closed form: the obvious one (the origin) and a numeric search, so that
``linearize --equilibria`` always answers, and says when its list may be incomplete.

The search, when sympy finds no closed form (-m g l sin θ - k_θ θ = 0) or takes too long:
with every parameter at its number (the spec's ``value``s, or ``--set``), Newton's method
(mpmath.findroot, 30 digits) from each point of a grid over [-10, 10] in every unknown state
(41 points for one unknown, 9 a side for two, 5 a side for three or more: at most 625 starts),
each root kept once (to 1e-9), checked (every |f| < 1e-9 there), rounded to 12 digits and
sorted. It can miss roots outside the box or between its points, and the note says so; with
parameters that have no numbers there is nothing to search, and the list holds the origin only.
"""

from __future__ import annotations

import itertools
from collections.abc import Mapping, Sequence

import sympy

from modelgen.analysis.rest import Point, Rest
from modelgen.limits import remaining

BOX = 10.0
TOLERANCE = 1e-9
MAX_STARTS = 625


def origin(
    rest: Sequence[sympy.Expr], unknown: Sequence[sympy.Symbol]
) -> dict[sympy.Symbol, sympy.Expr] | None:
    """{state: 0} if every equation holds with every unknown state at 0 (an obvious
    equilibrium, whatever the parameters), else None."""
    zero = dict.fromkeys(unknown, sympy.S.Zero)
    for expr in rest:
        value = expr.xreplace(zero)
        if value != 0 and sympy.expand(value) != 0:
            return None
    return zero


def _starts(count: int) -> list[tuple[float, ...]]:
    side = 41 if count == 1 else 9 if count == 2 else 5
    axis = [-BOX + 2 * BOX * k / (side - 1) for k in range(side)]
    return list(itertools.islice(itertools.product(axis, repeat=count), MAX_STARTS))


def numeric_roots(
    rest: Sequence[sympy.Expr],
    unknown: Sequence[sympy.Symbol],
    values: Mapping[sympy.Basic, sympy.Expr],
    names: Sequence[str] = (),
) -> tuple[list[dict[sympy.Symbol, sympy.Expr]], str]:
    """The roots the grid search finds with the parameters at ``values``, and how it searched
    (or why it could not); ``names`` are the unknowns' names in the model's words."""
    import mpmath

    from modelgen.expr.printer import to_display

    used = sorted((k for k in values if any(e.has(k) for e in rest)), key=sympy.default_sort_key)
    numbered = [e.subs(values) for e in rest]
    stray = set().union(*(e.free_symbols for e in numbered)) - set(unknown)
    if stray or len(numbered) != len(unknown):
        listed = ", ".join(sorted(to_display(s) for s in stray))
        return [], (
            f"{listed} {'has' if len(stray) == 1 else 'have'} no number"
            if stray
            else "it needs as many equations as unknown states"
        )
    listed = sympy.lambdify(list(unknown), numbered, modules="mpmath")
    functions = listed if len(unknown) > 1 else (lambda v: listed(v)[0])
    found: list[tuple[float, ...]] = []
    starts = _starts(len(unknown))
    tried = 0
    with mpmath.workdps(30):
        for start in starts:
            left = remaining()
            if left is not None and left < 1.0:  # the run's limit: report what was found
                break
            tried += 1
            try:
                root = mpmath.findroot(functions, start if len(start) > 1 else start[0])
            except (ZeroDivisionError, ValueError, OverflowError, TypeError):
                continue
            point = tuple(float(mpmath.re(r)) for r in (root if len(unknown) > 1 else [root]))
            residual = listed(*point)
            if any(abs(complex(r)) > TOLERANCE for r in residual):
                continue
            if not any(all(abs(a - b) < TOLERANCE for a, b in zip(point, p)) for p in found):
                found.append(point)
    roots = [{s: _rounded(v) for s, v in zip(unknown, point)} for point in sorted(found)]
    given = ", ".join(f"{to_display(k)} = {to_display(values[k])}" for k in used)
    how = (
        f"Newton's method from {tried} starting points in [-{BOX:g}, {BOX:g}] for "
        f"{', '.join(names or [str(s) for s in unknown])}" + (f", with {given}" if given else "")
    )
    return roots, how


def _rounded(value: float) -> sympy.Expr:
    if abs(value) < TOLERANCE:
        return sympy.S.Zero
    return sympy.Float(float(f"{value:.12g}"))  # prints as its 12 digits


def without_closed_form(
    rest: Sequence[sympy.Expr],
    unknown: Sequence[sympy.Symbol],
    values: Mapping[sympy.Basic, sympy.Expr],
    why: str,
    names: Sequence[str] = (),
) -> tuple[list[dict[sympy.Symbol, sympy.Expr]], str]:
    """The numeric search's roots, and the note that says how they were found."""
    found, how = numeric_roots(rest, unknown, values, names)
    if not how.startswith("Newton"):
        return found, (
            f"no closed form for the equilibria ({why}), and no numeric search ({how}): "
            "listed are the obvious ones only; the list may be incomplete"
        )
    return found, (
        f"no closed form for the equilibria ({why}): listed are the obvious ones and the "
        f"roots found by {how}; the list may be incomplete"
    )


def same(
    one: Mapping[sympy.Symbol, sympy.Expr],
    other: Mapping[sympy.Symbol, sympy.Expr],
    unknown: Sequence[sympy.Symbol],
) -> bool:
    return all(sympy.simplify(one.get(s, s) - other.get(s, s)) == 0 for s in unknown)


def with_numeric_roots(
    rest: Rest,
    points: list[tuple[Point, Mapping[sympy.Basic, sympy.Expr]]],
    values: Mapping[sympy.Basic, sympy.Expr],
) -> tuple[list[tuple[Point, Mapping[sympy.Basic, sympy.Expr]]], str]:
    """The points found in closed form, the obvious one (every coordinate 0) and the roots
    of the numeric search (with the parameters at their numbers), each once."""
    unknown = list(rest.coordinates)
    result = list(points)
    obvious = origin(rest.equations, unknown)
    if obvious is not None:
        candidate: Point = {**obvious, **dict.fromkeys(rest.free)}
        if not any(_close(candidate, p, {}) for p, _ in result):
            result.append((candidate, {}))
    names = [_name(q) for q in unknown]
    found, how = numeric_roots(rest.equations, unknown, values, names)
    for root in found:
        point: Point = {q: _wrapped(v) if q in rest.periodic else v for q, v in root.items()}
        point.update(dict.fromkeys(rest.free))
        if not any(_close(point, p, values) for p, _ in result):
            result.append((point, values))
    return result, how


def _wrapped(value: sympy.Expr) -> sympy.Expr:
    """An angle found numerically, moved into (-π, π]."""
    import math

    angle = math.remainder(float(value), 2 * math.pi)
    if abs(angle + math.pi) < TOLERANCE:
        angle = math.pi
    return sympy.S.Zero if abs(angle) < TOLERANCE else sympy.Float(float(f"{angle:.12g}"))


def _close(one: Point, other: Point, values: Mapping[sympy.Basic, sympy.Expr]) -> bool:
    for q, value in one.items():
        there = other.get(q)
        if (value is None) != (there is None):
            return False
        if value is None or there is None:
            continue
        difference = (value - there).subs(values)
        if not difference.is_number or abs(complex(difference)) > 1e-9:
            return False
    return True


def _name(symbol: sympy.Symbol) -> str:
    from modelgen.expr.printer import to_display

    return to_display(symbol)
