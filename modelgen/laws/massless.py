"""What a derivation says about its massless points (coordinates without inertia).

A massless point's balance has no inertia term. With springs and loads only it is algebraic
and fixes the point (two springs in series act as one, k1 k2/(k1 + k2)); with a damper it is
first order, so the point adds one state, not two (the Maxwell element).
"""

from __future__ import annotations

from collections.abc import Collection

import sympy

from modelgen.elements.base import Element
from modelgen.expr.printer import to_text
from modelgen.spec.model import Spec


def _acting(spec: Spec) -> dict[str, list[Element]]:
    """The elements touching each coordinate, in the spec's order (one pass over them)."""
    found: dict[str, list[Element]] = {}
    for element in spec.elements:
        ends = getattr(element, "between", ())
        names = {getattr(end, "name", end) for end in ends} | {getattr(element, "on", None)}
        for name in names:
            if isinstance(name, str):
                found.setdefault(name, []).append(element)
    return found


def has_massless_points(spec: Spec) -> bool:
    """Whether some coordinate without inertia is a point elements act on."""
    if all(c.inertia is not None for c in spec.coordinates):
        return False
    acting = _acting(spec)
    return any(c.inertia is None and acting.get(c.name) for c in spec.coordinates)


def massless_notes(spec: Spec, remaining: Collection[str], orders: dict[str, int]) -> list[str]:
    """Notes on each massless point: eliminated (springs in series) or first order."""
    notes = []
    touching = _acting(spec)
    for coordinate in spec.coordinates:
        if coordinate.inertia is not None or coordinate.domain == "electrical":
            continue
        name = coordinate.name
        acting = touching.get(name, [])
        if not acting:  # a circuit's charge: no body element reaches it
            continue
        if name in remaining and orders.get(name) == 1:
            notes.append(
                f"{name} is a massless point: with no inertia its balance is first order in "
                f"{name} (a damper acts on it), so it adds one state, {name}, not two; the "
                "order is one less than if it had a mass"
            )
            continue
        springs = [e for e in acting if e.kind == "spring" and getattr(e, "k", None) is not None]
        if name in remaining or len(acting) != 2 or len(springs) != 2:
            continue
        k1, k2 = (spring.k for spring in springs)  # type: ignore[attr-defined]
        others = [
            end.name
            for spring in springs
            for end in spring.between  # type: ignore[attr-defined]
            if end.name != name
        ]
        equivalent = sympy.factor(k1 * k2 / (k1 + k2))
        notes.append(
            f"the springs {to_text(k1)} and {to_text(k2)} meet at the massless point {name}: in "
            f"series they act as one spring {to_text(equivalent)} between {others[0]} and "
            f"{others[1]} (1/k = 1/{to_text(k1)} + 1/{to_text(k2)})"
        )
    return notes
