"""Build the analogue of a model as a spec record (see ``analogue.py``), deterministically;
``spec.writer`` writes it as YAML."""

from __future__ import annotations

import re
from collections.abc import Sequence
from typing import cast

import sympy

from modelgen.analysis.analogy.circuit import from_circuit, series_circuit
from modelgen.analysis.analogy.definitions import made_of
from modelgen.analysis.analogy.table import (
    COORDINATE,
    EFFORT,
    ELEMENT_NAMES,
    FLOW,
    MECHANICAL,
    NETWORKS,
    AnalogyError,
    element_kind,
    equations_text,
    expr_text,
    role_names,
)
from modelgen.analysis.model import Model
from modelgen.analysis.units.dimension import UnitError, parse_unit
from modelgen.elements.base import Element
from modelgen.expr import symbols
from modelgen.expr.printer import to_text
from modelgen.spec.model import Domain, Signal
from modelgen.spec.writer import Entry, Fields, SpecDocument, fields

_WORDS = {
    "translational": ("force", "forces"),
    "rotational": ("torque", "torques"),
    "electrical": ("voltage", "voltages"),
    "fluid": ("head", "heads"),
    "thermal": ("temperature", "temperatures"),
}
_FLOW_WORDS = {
    "electrical": ("current", "currents"),
    "fluid": ("flow", "flows"),
    "thermal": ("heat flow", "heat flows"),
}
_ARROW = "->"


def analogue_document(
    model: Model,
    source: str,
    target: str,
    names: dict[str, str],
    mapping: dict[sympy.Basic, sympy.Expr],
    roles: dict[str, str],
) -> SpecDocument:
    spec = model.spec
    by_name = {p.name: p.symbol for p in spec.parameters}
    pairs = ", ".join(
        f"{old} {_ARROW} {expr_text(by_name[old], mapping)}" for old in names if old in roles
    )
    assumptions = [f"the {target} analogue of {spec.name} under Lecture 2, Table 3"]
    for kind in ("inertia", "damping", "stiffness"):
        chosen = [names[p] for p, r in roles.items() if r == kind]
        if chosen:
            what = role_names(kind, target)[2]
            assumptions.append(f"linear, constant {what}: " + ", ".join(chosen))
    assumptions += definition_notes(model, roles, names)
    _check_dimensionless(model, source, target)
    coordinates: tuple[Entry, ...]
    elements: tuple[Fields, ...] | None = None
    equations: tuple[str, ...] | None = None
    if source == "electrical":
        coordinates, elements, equations = from_circuit(model, target, names, mapping)
    else:
        circuit = series_circuit(model, names, mapping) if target == "electrical" else None
        if circuit is not None:
            coordinates, elements = circuit
        else:
            coordinates = _coordinates(model, source, target, names, mapping)
        if target in NETWORKS and circuit is None:
            _check_network(model, target)
            unknowns = [
                names.get(model.derivation.meanings.get(u, u).rstrip("'"), u)
                for u in model.derivation.unknowns
            ]
            equations = tuple(equations_text(model, mapping, unknowns))
            # A massless coordinate the derivation eliminated (springs in series) is not one.
            coordinates = tuple(entry for entry in coordinates if entry[0] in unknowns)
        elif target in MECHANICAL:
            elements = tuple(_element(e, target, names, mapping) for e in spec.elements)
    return SpecDocument(
        comments=(
            f"The {target} analogue of {spec.name} (Lecture 2, Table 3: force-voltage analogy).",
            f"Written by 'modelgen analog'; {pairs or 'names unchanged'}.",
        ),
        name=f"{spec.name}_{target}",
        description=f"{target.capitalize()} analogue of {spec.name}",
        domain=cast(Domain, target),  # one of DOMAINS (analogue.analog checks it)
        assumptions=tuple(assumptions),
        parameters=parameters(model, target, names, mapping, roles),
        inputs=signals(spec.inputs, source, target),
        disturbances=signals(spec.disturbances, source, target),
        coordinates=coordinates,
        elements=elements,
        equations=equations,
        outputs=outputs(model, mapping),
    )


def definition_notes(model: Model, roles: dict[str, str], names: dict[str, str]) -> list[str]:
    """Why a defined parameter's factors are left out (R = 1/(h_c*A_w) becomes one R)."""
    notes = []
    for name, powers in made_of(model, roles).items():
        definition = next(p.definition for p in model.spec.parameters if p.name == name)
        assert definition is not None
        factors = ", ".join(sorted(str(b) for b in powers))
        notes.append(
            f"{name} = {to_text(definition)} in {model.spec.name} is one parameter "
            f"{names[name]} here ({factors}: of the source's domain)"
        )
    return notes


def _check_dimensionless(model: Model, source: str, target: str) -> None:
    """An angle is dimensionless (rad), its analogues are not (m, C): a function of it, such as
    the pendulum's m g l sin(theta), has no meaningful analogue, so it is refused with why."""
    if source != "rotational" or target == "rotational":
        return
    angles = {symbols.signal(c.name) for c in model.spec.coordinates}
    for element in model.spec.elements:
        for field in type(element).fields:
            value = getattr(element, field.name, None)
            if field.kind not in ("expression", "law") or not isinstance(value, sympy.Expr):
                continue
            for function in sorted(value.atoms(sympy.Function), key=str):
                if any(arg.free_symbols & angles for arg in function.args):
                    angle = COORDINATE[source]
                    twin = COORDINATE[target]
                    raise AnalogyError(
                        f"the term {to_text(value)} has no {target} analogue: "
                        f"{to_text(function)} needs a dimensionless argument, and the "
                        f"{angle[3]} ({angle[2]}) becomes a {twin[3]} ({twin[2]}); Table 3 maps "
                        "linear elements, so the analogue would be dimensionally meaningless",
                        element.loc,
                    )


def parameters(
    model: Model,
    target: str,
    names: dict[str, str],
    mapping: dict[sympy.Basic, sympy.Expr],
    roles: dict[str, str],
    units: dict[str, str] | None = None,
) -> tuple[Entry, ...]:
    """The analogue's parameters; ``units`` gives a role-less coefficient its unit in the target
    (an orifice's), otherwise it has none: a law's coefficient changes its dimension."""
    entries: list[Entry] = []
    factors = made_of(model, roles)
    inside = {str(base) for powers in factors.values() for base in powers}
    for parameter in model.spec.parameters:
        role = roles.get(parameter.name)
        if role is None and parameter.name in inside:
            continue  # a factor of a role's definition (h_c of R = 1/(h_c*A_w)): left out
        varying = True if parameter.time_varying else None
        value = (
            expr_text(parameter.definition, mapping)
            if parameter.definition is not None and parameter.name not in factors
            else _number(parameter.value)
        )
        if role is None:
            unit = (units or {}).get(parameter.name)
            entries.append(
                (
                    parameter.name,
                    fields(
                        description=parameter.description,
                        unit=unit,
                        value=value,
                        time_varying=varying,
                    ),
                )
            )
            continue
        _, unit, what = role_names(role, target)
        analogue = expr_text(parameter.symbol, mapping)
        description = f"{what}; {analogue} is the analogue of {parameter.name}"
        entries.append(
            (
                names[parameter.name],
                fields(description=description, unit=unit, value=value, time_varying=varying),
            )
        )
    return tuple(entries)


def signals(signals: Sequence[Signal], source: str, target: str) -> tuple[Entry, ...]:
    return tuple(
        (
            signal.name,
            fields(
                description=words(signal.description, source, target),
                unit=_unit(signal.unit, source, target),
            ),
        )
        for signal in signals
    )


def _coordinates(
    model: Model,
    source: str,
    target: str,
    names: dict[str, str],
    mapping: dict[sympy.Basic, sympy.Expr],
) -> tuple[Entry, ...]:
    entries: list[Entry] = []
    base_word = COORDINATE[target][3]
    rates = {m.rstrip("'") for m in model.derivation.meanings.values()}
    for coordinate in model.spec.coordinates:
        values: dict[str, object] = {"description": f"{base_word} (analogue of {coordinate.name})"}
        if target in MECHANICAL:
            values["body"] = coordinate.body or coordinate.name
            if coordinate.inertia is not None:
                values["inertia"] = expr_text(coordinate.inertia, mapping)
            values["positive"] = (
                coordinate.positive
                if target == source
                else ("counterclockwise" if target == "rotational" else "right")
            )
        elif target == "electrical":
            values["domain"] = "electrical"
            if coordinate.name in rates:
                values.update(
                    description=f"loop current (analogue of {coordinate.name}')", unit="A"
                )
        else:
            values["unit"] = COORDINATE[target][2]
            if coordinate.name in rates:
                values.update(
                    description=f"{FLOW[target][1]} (analogue of {coordinate.name}')",
                    unit=FLOW[target][0],
                )
        if coordinate.velocity and names[coordinate.velocity] != names[coordinate.name]:
            values["velocity"] = names[coordinate.velocity]
        entries.append((names[coordinate.name], tuple(values.items())))
    return tuple(entries)


def outputs(model: Model, mapping: dict[sympy.Basic, sympy.Expr]) -> tuple[Entry, ...]:
    """The derived outputs: element quantities (v_C1) are already written in the unknowns."""
    return tuple(
        (name, fields(value=expr_text(expr, mapping))) for name, expr in model.derivation.outputs
    )


def _check_network(model: Model, target: str) -> None:
    for element in model.spec.elements:
        kind = element_kind(element)
        ends = getattr(element, "between", ())
        if kind not in ("spring", "damper", "force") or getattr(element, "law", None) is not None:
            raise AnalogyError(
                f"a {element.type_name} has no {target} analogue in Table 3 "
                "(only linear masses, dampers, springs and forces do)",
                element.loc,
            )
        if any(end.kind == "signal" for end in ends):
            where = "series circuit" if target == "electrical" else f"{target} analogue"
            raise AnalogyError(
                f"a prescribed motion has no analogue in the force-voltage {where}",
                element.loc,
            )


def _element(
    element: Element, target: str, names: dict[str, str], mapping: dict[sympy.Basic, sympy.Expr]
) -> Fields:
    kind = element_kind(element)
    type_name = ELEMENT_NAMES[target].get(kind, kind)
    if kind == "weight" and target == "rotational":
        raise AnalogyError(
            "a weight has no rotational analogue in Table 3 (a gravity torque "
            "depends on the geometry: write it as a torque)",
            element.loc,
        )
    values: dict[str, object] = {"type": type_name}
    for field in type(element).fields:
        value = getattr(element, field.name, None)
        if value is None or field.name == "label" or value == field.default:
            continue
        if field.kind in ("parameters", "expression", "law"):
            values[field.name] = expr_text(value, mapping)
        elif field.kind == "ends":
            values[field.name] = [names.get(end.name, end.name) for end in value]
        elif field.kind == "coordinate":
            values[field.name] = names.get(value, value)
        else:
            values[field.name] = value
    return tuple(values.items())


def _number(value: float | None) -> str | None:
    return None if value is None else repr(value)


def words(text: str, source: str, target: str) -> str:
    old, olds = _WORDS[source]
    new, news = _WORDS[target]
    text = re.sub(rf"\b{olds}\b", news, re.sub(rf"\b{old}\b", new, text))
    if source in _FLOW_WORDS and target in _FLOW_WORDS:
        old, olds = _FLOW_WORDS[source]
        new, news = _FLOW_WORDS[target]
        text = re.sub(rf"\b{olds}\b", news, re.sub(rf"\b{old}\b", new, text))
    return text


def _unit(unit: str, source: str, target: str) -> str:
    """An effort signal (N) becomes the target's effort (N*m, V); a prescribed motion (m) the
    target's coordinate unit; anything else keeps its unit."""
    if not unit:
        return EFFORT[target][0]
    try:
        dimension = parse_unit(unit)
    except UnitError:
        return unit
    if dimension == parse_unit(EFFORT[source][0]):
        return EFFORT[target][0]
    if dimension == parse_unit(COORDINATE[source][2]):
        return COORDINATE[target][2]
    if dimension == parse_unit(FLOW[source][0]):
        return FLOW[target][0]
    return unit
