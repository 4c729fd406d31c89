"""Mesh charges numbered and directed as the student chose: modelgen's loop method names its
loops q1, q2, ... (loop 1 (V1, R1, C1)) in its own order and direction; equations in mesh
charges that hold once the student's charges are matched to modelgen's loops (another order, a
charge of the opposite direction) are right, with the matching said."""

from __future__ import annotations

import itertools
from collections.abc import Iterator
from dataclasses import replace

import sympy

from modelgen.check.compare.formulation import ONE, Description, Ranks, Row, as_row
from modelgen.check.reference import Reference
from modelgen.expr import symbols

MAX_MESHES = 3  # every order and direction up to 3 meshes: 48 matchings
RATES = 3  # a charge and its derivatives up to q'''


Matching = tuple[tuple[int, int, int], ...]  # (modelgen's loop, the student's charge, sign)


def matchings(chosen: Description) -> Iterator[tuple[dict[sympy.Basic, sympy.Expr], Matching]]:
    """Each other matching of the student's charges to modelgen's loops, identity excluded:
    the mapping of modelgen's charges Q_j to the student's (Q_j = ±q_i), and the matching."""
    names = list(chosen.variables)
    if len(names) > MAX_MESHES:
        return
    for order in itertools.permutations(range(len(names))):
        for signs in itertools.product((1, -1), repeat=len(names)):
            if list(order) == list(range(len(names))) and all(s == 1 for s in signs):
                continue
            mapping: dict[sympy.Basic, sympy.Expr] = {}
            for loop, (charge, sign) in enumerate(zip(order, signs)):
                for k in range(RATES + 1):
                    mapping[symbols.signal(names[loop], k)] = sign * symbols.signal(
                        names[charge], k
                    )
            yield (
                mapping,
                tuple(
                    sorted(
                        (loop, charge, sign)
                        for loop, (charge, sign) in enumerate(zip(order, signs))
                    )
                ),
            )


def matched(
    ref: Reference, chosen: Description, student: list[Row], inputs: list[str], is_signal
) -> tuple[Description, str] | None:
    """The description with its loops matched to the student's charges, and the matching in
    words, when every equation holds only so; None when none (or the identity) makes them."""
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
        if all(ranks.rank([*kept, row]) == whole for row in student):
            return replace(chosen, rows=rows), words(ref, chosen, which)
    return None


def words(ref: Reference, chosen: Description, matching: Matching) -> str:
    """'q1 the charge of loop 1 (V1, R1, C1), q2 that of loop 2 (C1, R2, C2) in the opposite
    direction'."""
    parts: list[str] = []
    for loop, charge, sign in sorted(matching, key=lambda m: m[1]):
        name = ref.show(sympy.Symbol(chosen.variables[charge]))
        where = chosen.meanings[loop] if chosen.meanings else f"loop {loop + 1}"
        against = " in the opposite direction" if sign == -1 else ""
        parts.append(f"{name} {'the charge' if not parts else 'that'} of {where}{against}")
    return ", ".join(parts)
