"""Mesh charges numbered, directed and chosen as the student chose: modelgen's loop method picks
its own loops q1, q2, ... (loop 1 (V1, R1, C1)), in its own order and direction; equations in
mesh charges that hold once the student's charges are matched to modelgen's loops (another
order, a charge of the opposite direction, a mesh that is two of modelgen's loops together) are
right, with the matching said."""

from __future__ import annotations

import itertools
from collections.abc import Iterator
from dataclasses import replace

import sympy

from modelgen.check.compare.formulation import ONE, Description, Ranks, Row, as_row
from modelgen.check.reference import Reference
from modelgen.expr import symbols

MAX_MESHES = 3  # matchings are tried for up to 3 meshes (at most 48 at 3, 80 at 2)
RATES = 3  # a charge and its derivatives up to q'''


Matching = tuple[tuple[int, ...], ...]  # the student's charges in modelgen's: q = T Q, rows of T
MAX_MIXED = 2  # up to 2 meshes, any basis of loops (q1 = Q1 + Q2); up to 3, the order and signs


def _bases(n: int) -> Iterator[sympy.Matrix]:
    """The changes of loop basis tried: every matrix of -1, 0, 1 with determinant ±1 for up to
    MAX_MIXED meshes, else the orders and directions (signed permutations)."""
    if n <= MAX_MIXED:
        for entries in itertools.product((1, 0, -1), repeat=n * n):
            T = sympy.Matrix(n, n, entries)
            if T.det() in (1, -1):
                yield T
        return
    for order in itertools.permutations(range(n)):
        for signs in itertools.product((1, -1), repeat=n):
            T = sympy.zeros(n, n)
            for i, (j, sign) in enumerate(zip(order, signs)):
                T[i, j] = sign
            yield T


def matchings(chosen: Description) -> Iterator[tuple[dict[sympy.Basic, sympy.Expr], Matching]]:
    """Each other matching of the student's charges q to modelgen's loop charges Q (q = T Q),
    identity excluded: the mapping of each Q_j (and its rates) to the student's, and T."""
    names = list(chosen.variables)
    n = len(names)
    if n > MAX_MESHES:
        return
    for T in _bases(n):
        if sympy.eye(n) == T:
            continue
        inverse = T.inv()
        mapping: dict[sympy.Basic, sympy.Expr] = {}
        for j in range(n):
            for k in range(RATES + 1):
                mapping[symbols.signal(names[j], k)] = sympy.Add(
                    *(inverse[j, i] * symbols.signal(names[i], k) for i in range(n))
                )
        yield mapping, tuple(tuple(int(T[i, j]) for j in range(n)) for i in range(n))


def matched(
    ref: Reference,
    chosen: Description,
    student: list[Row],
    inputs: list[str],
    is_signal,
    holding: int,
) -> tuple[Description, str, bool] | None:
    """The description with its loops matched to the student's charges, the matching in
    words, and whether every equation holds so; else the matching under which more equations
    hold than the ``holding`` of modelgen's own loops (to diagnose the rest in the student's
    loops); None when there is none."""
    best: tuple[int, Description, str] | None = None
    for mapping, which in matchings(chosen):
        rows = tuple(r.xreplace(mapping) for r in chosen.rows)
        relations = [as_row(r, is_signal) for r in rows]
        if any(r is None for r in relations):
            return None
        kept = [r for r in relations if r is not None]
        ranks = Ranks([*chosen.variables, *inputs, ONE], [*kept, *student])
        whole = ranks.rank(kept)
        if whole is None:
            return None
        holds = sum(1 for row in student if ranks.rank([*kept, row]) == whole)
        if holds == len(student):
            return replace(chosen, rows=rows), charges_said(ref, chosen, which), True
        if holds > holding and (best is None or holds > best[0]):
            best = (holds, replace(chosen, rows=rows), charges_said(ref, chosen, which))
    return None if best is None else (best[1], best[2], False)


def charges_said(ref: Reference, chosen: Description, matching: Matching) -> str:
    """'q1 the charge of loop 1 (V1, R1, C1), q2 that of loop 2 (C1, R2, C2) in the opposite
    direction', or 'q1 the charge of loop 1 (...) plus that of loop 2 (...)'."""
    parts: list[str] = []
    for i, row in enumerate(matching):
        name = ref.show(sympy.Symbol(chosen.variables[i]))
        loops = [
            (sign, chosen.meanings[j] if chosen.meanings else f"loop {j + 1}")
            for j, sign in enumerate(row)
            if sign
        ]
        lead = "the charge" if not parts else "that"
        if len(loops) == 1:
            against = " in the opposite direction" if loops[0][0] == -1 else ""
            parts.append(f"{name} {lead} of {loops[0][1]}{against}")
            continue
        text = f"{name} {'minus ' if loops[0][0] == -1 else ''}{lead} of {loops[0][1]}"
        for sign, where in loops[1:]:
            text += f" {'plus' if sign == 1 else 'minus'} that of {where}"
        parts.append(text)
    return ", ".join(parts)
