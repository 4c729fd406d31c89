"""What a derivation says about its massless points (coordinates without inertia).

A massless point's balance has no inertia term. With springs and loads only it is algebraic
and fixes the point (two springs in series act as one, k1 k2/(k1 + k2)); with a damper it is
first order, so the point adds one state, not two (the Maxwell element).
"""

from __future__ import annotations

from collections.abc import Collection

import sympy

from modelgen.elements.base import Element
from modelgen.expr import symbols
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
    return notes + _through_gears(spec, touching)


def _through_gears(spec: Spec, touching: dict[str, list[Element]]) -> list[str]:
    """Compliant shafts on both sides of a massless gear pair act as one spring, the far
    shaft's stiffness reflected through the ratio (k2/n^2 seen from the driving side)."""
    massless = {c.name for c in spec.coordinates if c.inertia is None}
    notes = []
    for gear in (e for e in spec.elements if e.kind == "gear"):
        a, b = (end.name for end in gear.between)  # type: ignore[attr-defined]
        if not {a, b} <= massless:
            continue
        shafts = []
        for end in (a, b):
            others = [e for e in touching.get(end, []) if e is not gear]
            if (
                len(others) != 1
                or others[0].kind != "spring"
                or getattr(others[0], "k", None) is None
            ):
                break
            shafts.append(others[0])
        if len(shafts) != 2:
            continue
        k1, k2 = (shaft.k for shaft in shafts)  # type: ignore[attr-defined]
        far = [
            next(end.name for end in shaft.between if end.name != own)  # type: ignore[attr-defined]
            for shaft, own in zip(shafts, (a, b))
        ]
        n = gear.ratio  # type: ignore[attr-defined]
        equivalent = sympy.factor(k1 * k2 / (k2 + k1 * n**2))
        notes.append(
            f"the massless gears {a}, {b} pass the shaft {to_text(k2)} to {a}'s side as "
            f"{to_text(k2 / n**2)}, in series with {to_text(k1)}: one spring "
            f"{to_text(equivalent)} between {far[0]} and {to_text(n * symbols.signal(far[1]))}"
        )
    return notes
