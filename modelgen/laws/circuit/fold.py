"""Fold the positions that enter only in fixed combinations into one coordinate each (so the
order counts independent energy stores, with no spurious integrator), and settle the integrals
of sources (a current source's charge, a voltage source's flux linkage)."""

from __future__ import annotations

from dataclasses import replace
from fractions import Fraction

import sympy

from modelgen.expr import symbols
from modelgen.expr.printer import to_text
from modelgen.laws.circuit.system import (
    STORE,
    TOP,
    Store,
    System,
    Unknown,
    derivatives,
    family,
    grouped,
    linear_combination,
)

# ----- positions entering only in combinations ------------------------------------------------
Echelon = list[tuple[int, dict[int, Fraction], dict[str, Fraction]]]  # (pivot, row, made of)


def fold_positions(system: System) -> System:
    """Positions enter the equations only through the stores' combinations X = K y. When the
    columns of K are dependent, X = K_B z_B with z_B = y_B + M y_N: z_B replaces y_B, and y_N
    (and any source integral or shaft angle in the span) then enters only through its rate."""
    stores = system.stores
    electrical = [u for u in system.unknowns if u.domain == "electrical"]
    if not stores or not electrical:
        return system
    # Loops without an inductor (nodes without a capacitor) become charges first, so that the
    # ones with one keep only their rate: that keeps the highest derivatives independent.
    columns = [u.name for u in sorted(electrical, key=lambda u: u.inertial)]
    echelon, basis, folded = _echelon(columns, stores)
    others = [s.name for s in system.sources] + [
        u.name for u in system.unknowns if u.domain == "mechanical"
    ]
    for name in others:
        made_by = _in_span(name, stores, echelon)
        if made_by is not None:
            folded[name] = made_by
    return _fold(system, basis, folded) if folded else system


def _echelon(
    columns: list[str], stores: tuple[Store, ...]
) -> tuple[Echelon, list[str], dict[str, dict[str, sympy.Expr]]]:
    """Row-reduce the columns of K in order (exact fractions): the independent ones form the
    basis; each dependent one is folded into the basis columns it is made of."""
    echelon: Echelon = []
    basis: list[str] = []
    folded: dict[str, dict[str, sympy.Expr]] = {}
    for name in columns:
        vector = {
            r: Fraction(int(s.combo[name]))
            for r, s in enumerate(stores)
            if s.combo.get(name, 0) != 0
        }
        combination = {name: Fraction(1)}
        for pivot, row, made in echelon:
            ratio = vector.get(pivot)
            if ratio:
                ratio /= row[pivot]
                _axpy(vector, -ratio, row)
                _axpy(combination, -ratio, made)
        if vector:
            echelon.append((min(vector), vector, combination))
            basis.append(name)
        elif len(combination) > 1:
            folded[name] = {
                c: sympy.Rational(-v.numerator, v.denominator)
                for c, v in combination.items()
                if c != name
            }
    return echelon, basis, folded


def _in_span(
    name: str, stores: tuple[Store, ...], echelon: Echelon
) -> dict[str, sympy.Expr] | None:
    """A source integral's or shaft angle's column (symbolic coefficients) as a combination of
    the basis columns, when it lies in their span; None when it does not (or is absent)."""
    exact = {
        r: sympy.S.One * s.combo[name] for r, s in enumerate(stores) if s.combo.get(name, 0) != 0
    }
    if not exact:
        return None
    made_by: dict[str, sympy.Expr] = {}
    for pivot, row, made in echelon:
        ratio = exact.get(pivot)
        if ratio is not None and ratio != 0:
            ratio = ratio / _rational(row[pivot])
            for r, v in row.items():
                exact[r] = sympy.expand(exact.get(r, 0) - ratio * _rational(v))
            for c, v in made.items():
                made_by[c] = made_by.get(c, 0) - ratio * _rational(v)
    if all(v == 0 for v in exact.values()):
        return {c: -v for c, v in made_by.items() if v != 0}
    return None


def _rational(value: Fraction) -> sympy.Rational:
    return sympy.Rational(value.numerator, value.denominator)


def _axpy(target: dict, factor: Fraction, source: dict) -> None:
    for key, value in source.items():
        updated = target.get(key, 0) + factor * value
        if updated:
            target[key] = updated
        else:
            target.pop(key, None)


def _fold(system: System, basis: list[str], folded: dict[str, dict[str, sympy.Expr]]) -> System:
    by_name = {u.name: u for u in system.unknowns}
    parts: dict[str, dict[str, sympy.Expr]] = {b: {b: sympy.S.One} for b in basis}
    for name, combination in folded.items():
        for b, coefficient in combination.items():
            parts[b][name] = coefficient
    absorbed = set(folded)
    mapping: dict[sympy.Basic, sympy.Expr] = {}
    renamed: dict[str, tuple[str, int]] = {}
    unknowns = list(system.unknowns)
    notes: list[str] = []
    labels: list[str] = []
    taken = set(system.taken) | system.names()
    for b in basis:
        if len(parts[b]) == 1:
            continue
        unknown = by_name[b]
        name, sign, store = _name_of(b, unknown, system.stores, absorbed, taken)
        taken.add(name)
        renamed[b] = (name, sign)
        rest = {c: v for c, v in parts[b].items() if c != b}
        mapping.update(
            family(
                b,
                [
                    sign * symbols.signal(name, k) - linear_combination(rest, k)
                    for k in range(TOP + 1)
                ],
            )
        )
        store_kind = STORE[unknown.what]
        meaning = (
            f"{unknown.what} of {store_kind} {store}"
            if store
            else f"a combination of the {unknown.what}s"
        )
        unknowns[[u.name for u in unknowns].index(b)] = replace(
            unknown, name=name, description=meaning, rate=""
        )
        moved = [c for c in rest if c in by_name]
        note = (
            f"the {unknown.what}s enter the equations only through the {store_kind} "
            f"{unknown.what}s, so {name} = {to_text(sign * linear_combination(parts[b]))} "
            f"({meaning}) replaces {b}"
        )
        if moved:
            note += (
                f"; {', '.join(moved)} then enter{'s' if len(moved) == 1 else ''} only "
                "through a rate, with no spurious state"
            )
        notes.append(note)
        labels.append(f"{name} replaces {b}")
    stores = tuple(_renamed_store(s, renamed, absorbed) for s in system.stores)
    return replace(
        system.substitute(mapping),
        unknowns=tuple(unknowns),
        stores=stores,
        notes=(*system.notes, *grouped(notes, labels)),
    )


def _name_of(
    b: str, unknown: Unknown, stores: tuple[Store, ...], absorbed: set[str], taken: set[str]
) -> tuple[str, int, str]:
    """A store whose combination is exactly ±z names z after its element (q_C1, phi_L1)."""
    prefix = "q" if unknown.what == "charge" else "phi"
    for store in stores:
        live = {n: c for n, c in store.combo.items() if n not in absorbed and c != 0}
        if list(live) == [b] and live[b] in (1, -1):
            name = f"{prefix}_{store.element}"
            own_quantity = prefix == "q"  # the loader declared q_C1 as C1's charge: it is this
            if own_quantity or name not in taken:
                return name, int(live[b]), store.element
    return b, 1, ""


def _renamed_store(store: Store, renamed: dict[str, tuple[str, int]], absorbed: set[str]) -> Store:
    combo: dict[str, sympy.Expr] = {}
    for name, coefficient in store.combo.items():
        if name in absorbed or coefficient == 0:
            continue
        new, sign = renamed.get(name, (name, 1))
        combo[new] = combo.get(new, 0) + sign * coefficient
    return replace(store, combo=combo)


# ----- integrals of sources ---------------------------------------------------------------------
def settle_sources(system: System) -> System:
    """A source's integral enters through its rate, the source's value; it stays an unknown,
    with the equation integral' = value, only where a position needs it."""
    if not system.sources:
        return system
    present = system.present() | {
        symbols.signal(n) for s in system.stores for n, c in s.combo.items() if c != 0
    }
    dynamic = system.dynamic()
    mapping: dict[sympy.Basic, sympy.Expr] = {}
    for source in system.sources:
        rates = derivatives(source.value, dynamic, TOP)
        mapping.update(family(source.name, rates, start=1))
    kept = [s for s in system.sources if symbols.signal(s.name) in present]
    system = replace(system.substitute(mapping), sources=())
    unknowns, residuals, notes = list(system.unknowns), list(system.residuals), list(system.notes)
    for source in kept:
        unknowns.append(
            Unknown(
                source.name,
                "electrical",
                source.what,
                source.origin,
                source.loc,
                f"the {source.what} of {source.origin} ({source.name}' = {to_text(source.value)})",
            )
        )
        residuals.append(symbols.signal(source.name, 1) - source.value)
        notes.append(
            f"the {source.what} {source.name} of {source.origin} reaches a "
            f"{STORE[source.what]}, so it is a state: {source.name}' = "
            f"{to_text(source.value)}"
        )
    return replace(system, unknowns=tuple(unknowns), residuals=tuple(residuals), notes=tuple(notes))
