"""Order reduction of a circuit's (or coupled model's) equations, so that the order is the
number of independent energy stores and the state form needs no matrix solve: fold positions
that enter only in combinations, settle source integrals, write positions that never enter in
their rates, eliminate what no derivative constrains, and give each equation one highest
derivative."""

from __future__ import annotations

from dataclasses import replace

import sympy

from modelgen.expr import symbols
from modelgen.laws.circuit.eliminate import (
    eliminate_algebraic,
    highest_row,
    orders_of,
    resolve_dependent,
)
from modelgen.laws.circuit.fold import fold_positions, settle_sources
from modelgen.laws.circuit.system import STORE, System, Unknown, grouped, renaming


def reduce(system: System) -> System:
    system = settle_sources(fold_positions(system))
    for _ in range(2 * len(system.unknowns) + 1):
        before = (len(system.unknowns), system.renames)
        system = resolve_dependent(eliminate_algebraic(in_rates(system)))
        if (len(system.unknowns), system.renames) == before:
            break
    return separate_highest(system) if system.unknowns else system


# ----- positions that never enter: rates ------------------------------------------------------
def in_rates(system: System) -> System:
    present = system.present()
    taken = set(system.taken) | system.names()
    mapping: dict[sympy.Basic, sympy.Expr] = {}
    unknowns = list(system.unknowns)
    renames = list(system.renames)
    notes: list[str] = []
    labels: list[str] = []
    for index, unknown in enumerate(system.unknowns):
        if not unknown.rate_what or symbols.signal(unknown.name) in present:
            continue
        if unknown.declared_rate and unknown.rate not in system.names():
            rate = unknown.rate
        else:
            candidates = [unknown.rate, f"{unknown.name}_dot", f"{unknown.name}_rate"]
            rate = next(c for c in candidates if c and c not in taken)
        taken.add(rate)
        mapping.update(renaming(unknown.name, rate))
        unknowns[index] = replace(unknown, name=rate, what=unknown.rate_what, rate_what="")
        renames.append((unknown.name, rate))
        notes.append(_rate_note(unknown, rate))
        labels.append(f"{rate} = {unknown.name}'")
    if not mapping:
        return system
    return replace(
        system.substitute(mapping),
        unknowns=tuple(unknowns),
        notes=(*system.notes, *grouped(notes, labels)),
        renames=tuple(renames),
    )


def _rate_note(unknown: Unknown, rate: str) -> str:
    if unknown.domain == "mechanical":
        word = "velocity" if unknown.what == "position" else "rate"
        return (
            f"{unknown.name} never enters the equations (no spring acts on it), so the model "
            f"is written in the {word} {rate} = {unknown.name}' and needs no "
            f"{unknown.what} state"
        )
    return (
        f"no {STORE[unknown.what]} {unknown.what} depends on {unknown.name} "
        f"({unknown.origin}), so it is written in its {unknown.rate_what} {rate} = "
        f"{unknown.name}' and needs no {unknown.what} state"
    )


# ----- one highest derivative per equation ------------------------------------------------------
def separate_highest(system: System) -> System:
    """Add or subtract equations (KCL over two nodes, KVL around two loops) where that leaves
    each with only its own highest derivative: the state form then needs no matrix solve, which
    is what keeps a 100-section ladder fast. Only whole-number multiples are used, so every
    equation still reads as a sum of element voltages or currents."""
    orders = orders_of(system)
    index = {
        symbols.signal(u.name, max(orders.get(u.name, 0), 0)): j
        for j, u in enumerate(system.unknowns)
    }
    residuals = list(system.residuals)
    # Only an equation holding another's highest derivative needs expanding (none, in a mesh
    # ladder): the rest keep a cheap stand-in row.
    rows: list[dict[int, sympy.Expr] | None] = []
    for i, residual in enumerate(residuals):
        found = {index[s] for s in residual.free_symbols if s in index}
        if found - {i}:
            residuals[i] = sympy.expand(residual)
            rows.append(highest_row(residuals[i], index))
        else:
            rows.append(dict.fromkeys(found, sympy.S.One))
    combined = 0
    for _ in range(len(rows)):
        changed = False
        for i, row in enumerate(rows):
            for j in [j for j in (row or {}) if j != i]:
                pivot = _exact_row(j, residuals, rows, index)
                if row is None or pivot is None or list(pivot) != [j] or j not in row:
                    continue
                factor = row[j] / pivot[j]
                if not factor.is_Rational:
                    continue
                residuals[i] = sympy.expand(residuals[i] - factor * residuals[j])
                row = rows[i] = highest_row(residuals[i], index)
                changed, combined = True, combined + 1
        if not changed:
            break
    if not combined:
        return system
    note = (
        f"{combined} equation{'s were' if combined > 1 else ' was'} combined with "
        "another (a sum of KCL at two nodes, or of KVL around two loops) so that each holds "
        "a single highest derivative"
    )
    return replace(system, residuals=tuple(residuals)).with_note(note)


def _exact_row(
    j: int,
    residuals: list[sympy.Expr],
    rows: list[dict[int, sympy.Expr] | None],
    index: dict[sympy.Basic, int],
) -> dict[int, sympy.Expr] | None:
    row = rows[j]
    if row is not None and all(c is sympy.S.One for c in row.values()):
        residuals[j] = sympy.expand(residuals[j])
        row = rows[j] = highest_row(residuals[j], index)
    return row
