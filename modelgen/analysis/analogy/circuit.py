"""The circuit side of the force-voltage analogy: a one-loop circuit read off as a body with a
spring, a damper and forces, and a body tied to ground as the series loop of Lecture 2, §9."""

from __future__ import annotations

import sympy

from modelgen.analysis.analogy.table import (
    COORDINATE,
    ELEMENT_NAMES,
    AnalogyError,
    element_kind,
    equations_text,
    expr_text,
    in_coordinates,
)
from modelgen.analysis.model import Model
from modelgen.expr import symbols
from modelgen.spec.conventions import load_sign
from modelgen.spec.writer import Entry, Fields, fields


def from_circuit(
    model: Model, target: str, names: dict[str, str], mapping: dict[sympy.Basic, sympy.Expr]
) -> tuple[tuple[Entry, ...], tuple[Fields, ...] | None, tuple[str, ...] | None]:
    """A one-loop circuit becomes a body with a spring, a damper and forces, read off its ODE
    (L q'' + R q' + q/C = v -> m q'' + b q' + k q = v); more loops keep their ODEs."""
    _base, _, _, word = COORDINATE[target]
    (coordinate,) = model.spec.coordinates if len(model.spec.coordinates) == 1 else (None,)
    unknowns = [
        names.get(model.derivation.meanings.get(u, u).rstrip("'"), u)
        for u in model.derivation.unknowns
    ]
    coordinates = [
        (names[old.name], fields(description=f"{word} (analogue of {old.name})"))
        for old in model.spec.coordinates
    ]
    if coordinate is None or len(unknowns) != 1:
        return tuple(coordinates), None, tuple(equations_text(model, mapping, unknowns))
    q = names[coordinate.name]
    residual = in_coordinates(model, model.derivation.residuals[0]).xreplace(mapping)
    position = [symbols.signal(q, k) for k in range(3)]
    coefficients = [residual.coeff(p) for p in position]
    rest = sympy.expand(residual - sum(c * p for c, p in zip(coefficients, position)))
    if rest.has(*position) or any(c.has(*position) for c in coefficients):
        raise AnalogyError("the circuit's equation is not linear in its charge", None)
    stiffness, damping, inertia = coefficients
    coordinates[0] = (
        q,
        fields(
            description=f"{word} (analogue of {coordinate.name})",
            body="body",
            inertia=expr_text(inertia, {}) if inertia != 0 else None,
        ),
    )
    kinds = ELEMENT_NAMES[target]
    elements: list[Fields] = []
    if stiffness != 0:
        elements.append(
            fields(type=kinds["spring"], k=expr_text(stiffness, {}), between=[q, "ground"])
        )
    if damping != 0:
        elements.append(
            fields(type=kinds["damper"], b=expr_text(damping, {}), between=[q, "ground"])
        )
    for term in sympy.Add.make_args(-rest):
        elements.append(fields(type=kinds["force"], on=q, value=expr_text(term, {})))
    return tuple(coordinates), tuple(elements), None


def series_circuit(
    model: Model, names: dict[str, str], mapping: dict[sympy.Basic, sympy.Expr]
) -> tuple[tuple[Entry, ...], tuple[Fields, ...]] | None:
    """One body tied to ground by springs and dampers, driven by signals, as the series loop of
    §9: voltage sources, resistors, an inductor and capacitors in a chain from ground and back.
    None when the body has any other element (its ODEs are written out instead)."""
    from modelgen.elements import element_types

    spec = model.spec
    if (
        len(spec.coordinates) != 1
        or model.derivation.meanings
        or not {"voltage_source", "resistor", "inductor", "capacitor"} <= set(element_types())
    ):
        return None
    (coordinate,) = spec.coordinates
    sources: list[sympy.Expr] = []
    resistors: list[sympy.Expr] = []
    capacitors: list[sympy.Expr] = []
    for element in spec.elements:
        kind = element_kind(element)
        ends = getattr(element, "between", None)
        if kind in ("spring", "damper") and ends and ends[1].kind == "ground":
            value = getattr(element, "k" if kind == "spring" else "b")
            (capacitors if kind == "spring" else resistors).append(value.xreplace(mapping))
        elif kind == "force" and element.value.free_symbols <= {  # type: ignore[attr-defined]
            *(symbols.signal(q.name) for q in (*spec.inputs, *spec.disturbances))
        }:
            sign, _ = load_sign(element, coordinate)
            if sign is None:
                return None
            sources.append(sign * element.value)  # type: ignore[attr-defined]
        else:
            return None
    if coordinate.inertia is None or not capacitors:
        return None
    chain: list[tuple[str, str, sympy.Expr]] = [
        *((f"V{i}", "voltage_source", v) for i, v in enumerate(sources, 1)),
        *((f"R{i}", "resistor", r) for i, r in enumerate(resistors, 1)),
        ("L1", "inductor", coordinate.inertia.xreplace(mapping)),
        *((f"C{i}", "capacitor", 1 / c) for i, c in enumerate(capacitors, 1)),
    ]
    coordinates = (
        (
            names[coordinate.name],
            fields(
                description=f"charge of C1 (analogue of {coordinate.name})",
                body="C1",
                positive="clockwise loop current",
            ),
        ),
    )
    elements: list[Fields] = []
    for index, (name, kind, value) in enumerate(chain):
        # Each element from node n<index> to n<index+1>; the chain closes at ground.
        start = "ground" if index == 0 else f"n{index}"
        end = "ground" if index == len(chain) - 1 else f"n{index + 1}"
        field = {"voltage_source": "value", "resistor": "R", "inductor": "L", "capacitor": "C"}[
            kind
        ]
        ends = [end, start] if kind == "voltage_source" else [start, end]
        elements.append(fields(type=kind, name=name, **{field: expr_text(value, {})}, between=ends))
    return coordinates, tuple(elements)
