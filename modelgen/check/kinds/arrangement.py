"""A matrix answer with the model's entries in the wrong places: rows or columns swapped, the
transpose, B and E mixed up, a column missing or extra. Named as such, instead of entry by
entry (the verdict stays wrong; only the wording changes)."""

from __future__ import annotations

import itertools
from collections.abc import Callable

import sympy

from modelgen.check.compare.feedback import is_zero
from modelgen.check.verdict import Fault

Grid = list[list[sympy.Expr]]
MAX_PERMUTED = 4  # rows (columns) tried in every order up to this size
_PARTNER = {"B": "E", "E": "B", "D": "F", "F": "D"}
_COLUMN_OF = {"B": "input", "D": "input", "E": "disturbance", "F": "disturbance"}


def _same(a: Grid, b: Grid) -> bool:
    if len(a) != len(b) or any(len(x) != len(y) for x, y in zip(a, b)):
        return False
    return all(is_zero(x - y) for ra, rb in zip(a, b) for x, y in zip(ra, rb))


def _columns(grid: Grid) -> list[list[sympy.Expr]]:
    return [list(column) for column in zip(*grid)] if grid else []


def _swapped(order: tuple[int, ...], what: str) -> str:
    moved = [i + 1 for i, j in enumerate(order) if i != j]
    if len(moved) == 2:
        return f"{what}s {moved[0]} and {moved[1]} are swapped"
    return f"the {what}s are in the order {', '.join(str(j + 1) for j in order)}"


def _orders(size: int) -> list[tuple[int, ...]]:
    """Every reordering of ``size`` rows (columns), fewest moved first: a single swap is named
    as such, never as a longer cycle that moves zero rows along with it."""
    identity = tuple(range(size))
    orders = [order for order in itertools.permutations(identity) if order != identity]
    return sorted(orders, key=lambda order: sum(i != j for i, j in enumerate(order)))


def arrangement(
    name: str,
    grid: Grid,
    expected: dict[str, Grid],
    column: Callable[[int], str] = lambda j: f"column {j + 1}",
    vector: str = "",
) -> Fault | None:
    """What is out of place in ``grid`` (the student's ``name``), or None; ``column`` names a
    column by its signal (the column of s''), ``vector`` is its signals (u = [s, s''])."""
    wanted = expected[name]
    if not grid or not wanted or not wanted[0]:
        return None
    rows, cols = len(wanted), len(wanted[0])
    shape = (len(grid), len(grid[0]))
    if shape == (rows, cols) and rows <= MAX_PERMUTED:
        for order in _orders(rows):
            if _same([grid[j] for j in order], wanted):
                return Fault("swapped", f"{name}: {_swapped(order, 'row')}")
    if shape == (rows, cols) and cols <= MAX_PERMUTED:
        columns = _columns(grid)
        for order in _orders(cols):
            if _same(_columns([columns[j] for j in order]), wanted):
                return Fault("swapped", f"{name}: {_swapped(order, 'column')}")
    if shape == (cols, rows) and rows > 1 and cols > 1 and _same(_columns(grid), wanted):
        return Fault("transposed", f"{name} is transposed: its rows are the model's columns")
    partner = _PARTNER.get(name)
    other = expected.get(partner or "") or []
    if partner and other and other[0]:
        if _same(grid, other):
            return Fault(
                "mixed_up",
                f"this is {partner}, the {_COLUMN_OF[partner]} matrix; {name} holds the "
                f"{_COLUMN_OF[name]} columns",
            )
        joined = [list(a) + list(b) for a, b in zip(wanted, other)]
        if _same(grid, joined):
            return Fault(
                "extra_column",
                f"{name} holds {partner}'s column{'s' if len(other[0]) > 1 else ''} too: "
                f"the {_COLUMN_OF[partner]} terms go in {partner}",
            )
    if shape[0] == rows and shape[1] != cols:
        theirs, mine = _columns(grid), _columns(wanted)
        present = [any(_same([c], [m]) for m in mine) for c in theirs]
        if all(present) and shape[1] < cols:
            missing = [
                j + 1 for j, m in enumerate(mine) if not any(_same([m], [c]) for c in theirs)
            ]
            if missing:
                listed = " and ".join(column(j - 1) for j in missing)
                why = f"{vector}, so it must be" if vector else "it must be"
                return Fault(
                    "missing_column",
                    f"{name} lacks {listed} ({why} {rows}x{cols})",
                )
        if shape[1] > cols and sum(present) == cols:
            extra = [j + 1 for j, kept in enumerate(present) if not kept]
            listed = ", ".join(map(str, extra))
            why = f"{vector}, so it must be" if vector else "it must be"
            return Fault(
                "extra_column",
                f"{name} has an extra column {listed} ({why} {rows}x{cols})",
            )
    return None
