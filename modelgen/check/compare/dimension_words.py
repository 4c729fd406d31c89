"""Units in feedback: terms whose dimension differs from the rest of their equation, and the
units of an inverted coefficient in the unit the spec declared (C in F where 1/F is needed)."""

from __future__ import annotations

from typing import Any

import sympy

from modelgen.check.compare.feedback import is_zero, order_key
from modelgen.check.compare.reference import Reference
from modelgen.check.verdict import Fault


def dimension_faults(
    ref: Reference,
    terms: list[tuple[sympy.Expr, sympy.Expr]],
    extra: dict[sympy.Basic, Any] | None = None,
) -> list[Fault]:
    """Terms whose units differ from the rest (only where the spec declares units)."""
    if ref.dimensions is None:
        return []
    from modelgen.analysis.units.consistency import DimensionConflict, Dimensions

    base: Any = ref.dimensions
    finder = Dimensions({**base.lookup, **(extra or {})}, base.show)
    faults: list[Fault] = []
    found: list[tuple[sympy.Expr, sympy.Expr, Any]] = []
    written = [(m, c) for m, c in sorted(terms, key=lambda mc: order_key(ref)(mc[0]))]
    for monomial, coefficient in written:
        value = coefficient * monomial
        if is_zero(value):
            continue  # a side written as 0 has whatever units the other side has
        try:
            dimension = finder.of(value)
        except DimensionConflict as conflict:
            faults.append(Fault("units", f"dimensionally inconsistent: {conflict}"))
            continue
        if dimension is not None:
            found.append((monomial, coefficient, dimension))
    counts: dict[Any, int] = {}
    for _, _, dimension in found:
        counts[dimension] = counts.get(dimension, 0) + 1
    if len(counts) < 2:
        return list(dict.fromkeys(faults))  # m - b inside two terms is one conflict
    # The dimension most terms share is the equation's; the leading term breaks a tie.
    order = [d for _, _, d in found]
    reference = max(counts, key=lambda d: (counts[d], -order.index(d)))
    for monomial, coefficient, dimension in found:
        if dimension != reference:
            faults.append(
                Fault(
                    "units",
                    f"dimensionally inconsistent: "
                    f"{ref.show_term(monomial, coefficient, signed=False)} has "
                    f"units {dimension}, not {reference}"
                    f"{_coefficient_units(ref, finder, monomial, coefficient, reference)}",
                )
            )
    return list(dict.fromkeys(faults))


def _coefficient_units(
    ref: Reference, finder: Any, monomial: sympy.Expr, coefficient: sympy.Expr, wanted: Any
) -> str:
    """': C is in F where 1/F is needed': the units of the coefficient, which is what a
    student writes wrong (C for 1/C)."""
    from modelgen.analysis.units.consistency import DimensionConflict

    if monomial == 1 or coefficient.is_Number:
        return ""
    try:
        own, signal = finder.of(coefficient), finder.of(monomial)
    except DimensionConflict:
        return ""
    if own is None or signal is None:
        return ""
    needed = wanted / signal
    if needed != own**-1 or own.dimensionless:
        return ""  # said only for the inverted coefficient (C for 1/C), where it is the fault
    return (
        f": {ref.show(coefficient)} is in {_unit(ref, finder, own)} where "
        f"{_unit(ref, finder, needed)} is needed"
    )


def _unit(ref: Reference, finder: Any, dimension: Any) -> str:
    """A dimension in a unit the spec declared when one matches (1/F for 1/C, N*s/m for b),
    with the base units; else as the units module writes it (N (kg*m/s^2))."""
    declared = [(q.name, q.unit) for q in (*ref.model.spec.parameters, *ref.model.spec.inputs)]
    for name, unit in declared:
        if not unit:
            continue
        own = finder.lookup.get(sympy.Symbol(name, positive=True)) or finder.lookup.get(
            sympy.Symbol(name, real=True)
        )
        if own is None:
            continue
        if own == dimension and unit != dimension.base_text():
            return f"{unit} ({dimension.base_text()})"
        if own**-1 == dimension and not own.dimensionless:
            return f"1/{unit} ({dimension.base_text()})"
    return str(dimension)
