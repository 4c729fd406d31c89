"""The loads of mechanical elements, signed by the coordinates' declared directions.

An element between two coordinates is written in its first end's sense: when the second end
counts motion the other way along the line, its position in that sense is minus its
coordinate, and the reaction on it, in its own sense, changes sign. A force or weight takes
its sign from its ``direction`` (or, for a weight, from gravity acting down). When any sign
depends on such a convention, every load gets its reason for the free-body table.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import replace

import sympy

from modelgen.elements.base import Element, Force, MechanicalElement
from modelgen.expr import symbols
from modelgen.expr.printer import to_display
from modelgen.spec.conventions import flipped, load_sign, two_ended
from modelgen.spec.model import Coordinate

_ORDERS = 10  # every derivative of a coordinate an element may use


def _sign_of(element: Element, coordinates: Mapping[str, Coordinate]) -> tuple[int, str] | None:
    """A force's or weight's resolved sign and reason (None for other elements)."""
    if element.kind not in ("force", "weight") or not hasattr(element, "direction"):
        return None
    if element.on not in coordinates:  # type: ignore[attr-defined]
        return None  # a circuit coordinate: the law refuses it
    sign, reason = load_sign(element, coordinates[element.on])  # type: ignore[attr-defined]
    assert sign is not None, reason  # the loader refused it
    return sign, reason


def _is_flipped(element: Element, coordinates: Mapping[str, Coordinate]) -> bool:
    pair = two_ended(element)
    # Membership per end, not set(coordinates): that set of every coordinate, built once per
    # element, made a 10,000-body chain quadratic.
    if pair is None or pair[0] not in coordinates or pair[1] not in coordinates:
        return False
    return flipped(coordinates[pair[0]].direction, coordinates[pair[1]].direction)


def explained(elements: Sequence[Element], coordinates: Mapping[str, Coordinate]) -> bool:
    """Whether a sign convention, not the all-positive reading, decides some load's sign.

    That is a line with two senses, gravity along a coordinate's positive direction, or a
    load's direction given as a word (down, left).
    """
    for element in elements:
        if _is_flipped(element, coordinates):
            return True
        found = _sign_of(element, coordinates)
        if found is None:
            continue
        text = element.direction  # type: ignore[attr-defined]
        if element.kind == "weight" and text is None and found[0] > 0:
            return True
        if text is not None and text not in ("positive", "negative"):
            return True
    return False


def _stretch_reasons(element: Element, sense: int) -> dict[str, str]:
    """Why each end's load has its sign: it opposes the stretch, or is its reaction."""
    first, second = element.between  # type: ignore[attr-defined]
    order = getattr(element, "order", {"spring": 0, "inerter": 2}.get(element.kind, 1))
    motion = ("stretch", "relative velocity", "relative acceleration")[min(order, 2)]
    stretch = to_display(first.position(order) - sense * second.position(order))
    if sense < 0:
        return {
            first.name: f"opposes the {motion} {stretch} ({second.name} counts the other way)",
            second.name: f"reaction, equal and opposite ({second.name} counts the other way)",
        }
    return {
        first.name: f"opposes the {motion} {stretch}",
        second.name: "reaction, equal and opposite",
    }


def element_loads(
    element: MechanicalElement,
    inertias: Mapping[str, sympy.Expr],
    coordinates: Mapping[str, Coordinate],
    explain: bool,
) -> tuple[Force, ...]:
    """The element's loads, each along its coordinate's own positive direction."""
    found = _sign_of(element, coordinates)
    if found is not None:
        sign, reason = found
        element = replace(element, direction="positive" if sign > 0 else "negative")  # type: ignore[call-arg]
        forces = element.forces(inertias)
        return tuple(replace(f, reason=reason) for f in forces) if explain else forces
    forces = element.forces(inertias)
    if not hasattr(element, "between"):
        return forces
    sense = -1 if _is_flipped(element, coordinates) else 1
    second = element.between[1].name
    if sense < 0:
        mirror = {
            symbols.signal(second, order): -symbols.signal(second, order)
            for order in range(_ORDERS)
        }
        forces = tuple(
            replace(f, value=(-1 if f.on == second else 1) * f.value.xreplace(mirror))
            for f in forces
        )
    if not explain:
        return forces
    reasons = _stretch_reasons(element, sense)
    return tuple(replace(f, reason=reasons[f.on]) for f in forces)


def line_conventions(
    elements: Sequence[Element], coordinates: Sequence[Coordinate]
) -> dict[str, str]:
    """Step 1's word on each coordinate an element joins to one counting the other way."""
    by_name = {c.name: c for c in coordinates}
    place = {c.name: index for index, c in enumerate(coordinates)}
    result: dict[str, str] = {}
    for element in elements:
        if not _is_flipped(element, by_name):
            continue
        pair = two_ended(element)
        assert pair is not None
        first, second = sorted(pair, key=place.__getitem__)  # the later one counts the other way
        lead = by_name[first].direction
        assert lead is not None
        stretch = to_display(symbols.signal(first) + symbols.signal(second))
        result.setdefault(
            second,
            f"opposite to {to_display(symbols.signal(first))} along {lead.line_words()}: "
            f"the {element.type_name.replace('_', ' ')} between them stretches by {stretch}",
        )
    return result
