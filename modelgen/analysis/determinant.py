"""Determinants of sparse polynomial matrices, division-free: the Laplace expansion along the
rows, memoized on the set of columns already used.

A chain or ladder gives a banded P(s), whose expansion reaches only a few column sets per row,
so the cost grows with the size of the result rather than with n!; no entry is ever divided (no
fractions of polynomials, no gcd inside the elimination), unlike Bareiss or LU. The arithmetic is
sympy's sparse polynomial ring over QQ, much cheaper than expression trees. A budget on the
number of terms stops an expansion whose result would be too large to print or read.
"""

from __future__ import annotations

from collections.abc import Sequence

import sympy
from sympy.polys.domains import QQ
from sympy.polys.rings import PolyElement, PolyRing, ring


class TermBudgetExceeded(Exception):
    """An expanded determinant would have more terms than the budget allows."""


def polynomial_ring(entries: Sequence[sympy.Expr], first: sympy.Symbol) -> PolyRing:
    """QQ[first, the other symbols of the entries in name order, then the entries' other
    generators]: a function of the parameters (cos(alpha), sin(1/2)) or a root of one (sqrt(k)
    from --set b=2*sqrt(k*m)) is a generator of its own, so the entries are polynomials."""
    names: set[sympy.Symbol] = set()
    others: set[sympy.Expr] = set()
    for entry in entries:
        names |= entry.free_symbols
        others |= entry.atoms(sympy.Function)
        others |= {p for p in entry.atoms(sympy.Pow) if not p.exp.is_Integer}
    names.discard(first)
    others = {g for g in others if not g.has(first)}
    generators = [*sorted(names, key=str), *sorted(others, key=sympy.default_sort_key)]
    return ring([first, *generators], QQ)[0]


def to_ring(entry: sympy.Expr, polys: PolyRing) -> PolyElement:
    """A polynomial entry as an element of ``polys`` (raises if it is not a polynomial)."""
    return polys.from_expr(entry) if entry != 0 else polys.zero


def cleared_rows(
    rows: Sequence[Sequence[sympy.Expr]],
) -> tuple[list[list[sympy.Expr]], list[sympy.Expr]]:
    """Each row times the lcm of its entries' symbolic denominators (1/C1 -> C1-scaled), so that
    every entry is a polynomial over QQ; the scale of each row comes back too (det scales by their product)."""
    scaled: list[list[sympy.Expr]] = []
    scales: list[sympy.Expr] = []
    for row in rows:
        multiplier = sympy.S.One
        for entry in row:
            if entry != 0:
                multiplier = sympy.lcm(multiplier, sympy.fraction(sympy.together(entry))[1])
        # Only symbols are cleared (the ring is over QQ): numbers keep the model's own scale.
        multiplier = multiplier.as_coeff_Mul()[1]
        scales.append(multiplier)
        scaled.append(
            [
                entry if entry == 0 else sympy.expand(sympy.cancel(entry * multiplier))
                for entry in row
            ]
        )
    return scaled, scales


def sparse_det(rows: Sequence[dict[int, PolyElement]], polys: PolyRing, budget: int) -> PolyElement:
    """det of the square matrix whose row ``k`` has the nonzero entries ``rows[k]`` (column ->
    entry); raises TermBudgetExceeded when an intermediate minor has more than ``budget`` terms."""
    size = len(rows)
    memo: dict[int, PolyElement] = {}

    # minor(k, used): the minor of rows k.. on the columns not in ``used`` (a bit set); k is
    # the number of bits in ``used``, so the set alone is the memo's key. The recursion is as
    # deep as the matrix is large (callers keep that within the interpreter's limit).
    def minor(k: int, used: int) -> PolyElement:
        if k == size:
            return polys.one
        found = memo.get(used)
        if found is not None:
            return found
        total = polys.zero
        for column, entry in rows[k].items():
            bit = 1 << column
            if used & bit:
                continue
            rest = minor(k + 1, used | bit)
            if not rest:
                continue
            # The column's place among the free columns gives the cofactor's sign.
            place = column - (used & (bit - 1)).bit_count()
            total = total - entry * rest if place & 1 else total + entry * rest
        if len(total) > budget:
            raise TermBudgetExceeded(len(total))
        memo[used] = total
        return total

    return minor(0, 0)
