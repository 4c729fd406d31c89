"""Units in feedback: terms whose dimension differs from the rest of their equation, and the
units of an inverted coefficient in the unit the spec declared (C in F where 1/F is needed)."""

from __future__ import annotations

from typing import Any

import sympy

from modelgen.check.compare.feedback import is_zero, order_key
from modelgen.check.reference import Reference
from modelgen.check.verdict import Fault
from modelgen.expr import symbols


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
                    f"units {_term_unit(ref, finder, dimension, monomial, coefficient)}, "
                    f"not {_unit(ref, finder, reference)}"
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
        f": {ref.show(coefficient)} is in {_unit(ref, finder, own, True)} where "
        f"{_unit(ref, finder, needed, True)} is needed"
    )


def _term_unit(
    ref: Reference, finder: Any, dimension: Any, monomial: sympy.Expr, coefficient: sympy.Expr
) -> str:
    """A term's units; where no unit names them, as its coefficient's unit times its signal's
    (C q_e: F*C, b q: (N*s/m)*m), each a unit the spec declared or a named one, where the
    base units are three or more (m/s^2 stays)."""
    named = _named(ref, finder, dimension)
    if named is not None or monomial == 1 or coefficient.is_Number:
        return _unit(ref, finder, dimension)
    if sum(1 for e in dimension.exponents if e) < 3:
        return str(dimension)  # m/s^2 reads as it is
    from modelgen.analysis.units.consistency import DimensionConflict

    try:
        parts = [finder.of(coefficient), finder.of(monomial)]
    except DimensionConflict:
        return str(dimension)
    names = [None if part is None else _named(ref, finder, part, True) for part in parts]
    names[1] = names[1] or _signal_unit(ref, monomial)
    if any(name is None for name in names):
        return str(dimension)
    shown = "*".join(f"({n})" if "/" in n else n for n in names if n)
    return f"{shown} ({dimension.base_text()})"


def _unit(ref: Reference, finder: Any, dimension: Any, whole: bool = False) -> str:
    """A dimension in a unit the spec declared when one matches (1/F for 1/C, N*s/m for b),
    with the base units; else as the units module writes it (N (kg*m/s^2))."""
    named = _named(ref, finder, dimension, whole)
    if named is None or named == dimension.base_text():
        return str(dimension)
    return f"{named} ({dimension.base_text()})"


def _signal_unit(ref: Reference, monomial: sympy.Expr) -> str | None:
    """The unit of a derivative of a signal whose unit the spec declares: q' in m/s."""
    if not isinstance(monomial, sympy.Symbol):
        return None
    base, order = symbols.split_derivative(monomial)
    spec = ref.model.spec
    for quantity in (*spec.inputs, *spec.disturbances, *spec.coordinates):
        if quantity.name == base and quantity.unit:
            unit = f"({quantity.unit})" if "/" in quantity.unit else quantity.unit
            return f"{unit}/s" if order == 1 else f"{unit}/s^{order}"
    return None


def _named(ref: Reference, finder: Any, dimension: Any, whole: bool = False) -> str | None:
    """The unit the spec declares for a quantity of this dimension (or 1/it), else a named
    unit (N, V, ohm), else None. ``whole``: the dimension is one quantity's (a coefficient's),
    not a product's, so a unit per radian fits it."""
    spec = ref.model.spec
    # The signals' units first: an equation's units are its input's (tau: N*m, not N*m/rad).
    for quantity in (*spec.inputs, *spec.disturbances, *spec.coordinates, *spec.parameters):
        if not quantity.unit:
            continue
        own = finder.lookup.get(sympy.Symbol(quantity.name, positive=True)) or finder.lookup.get(
            sympy.Symbol(quantity.name, real=True)
        )
        if own is None or own.dimensionless:
            continue
        if not whole and "rad" in quantity.unit:
            continue  # N*m*s/rad is b_theta's unit, not that of a momentum b_theta theta
        if own == dimension:
            return quantity.unit
        if own**-1 == dimension:
            # 1/(s/m^2), not 1/s/m^2 (which reads 1/(s m^2))
            unit = quantity.unit
            return f"1/({unit})" if any(c in unit for c in "/* ") else f"1/{unit}"
    shown = str(dimension)
    if dimension.dimensionless or shown == dimension.base_text():
        return None
    return shown.split(" (", 1)[0]
