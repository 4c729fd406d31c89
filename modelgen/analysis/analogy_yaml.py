"""Write the analogue of a model as spec YAML text (see ``analogy.py``), deterministically."""
from __future__ import annotations

import re

import sympy

from ..elements.base import Element
from .analogy import (
    COORDINATE,
    EFFORT,
    ELEMENT_NAMES,
    ROLES,
    AnalogyError,
    element_kind,
    equations_text,
    expr_text,
    quoted,
)
from .dimension import UnitError, parse_unit
from .model import Model

_WORDS = {"translational": ("force", "forces"), "rotational": ("torque", "torques"),
          "electrical": ("voltage", "voltages")}
_ARROW = "->"


def write_spec(model: Model, source: str, target: str, names: dict[str, str],
               mapping: dict[sympy.Basic, sympy.Expr], roles: dict[str, str]) -> str:
    spec = model.spec
    by_name = {p.name: p.symbol for p in spec.parameters}
    pairs = ", ".join(f"{old} {_ARROW} {expr_text(by_name[old], mapping)}" for old in names
                      if old in roles)
    lines = [(f"# The {target} analogue of {spec.name} (Lecture 2, Table 3: force-voltage "
              "analogy)."), f"# Written by 'modelgen analog'; {pairs or 'names unchanged'}.",
             f"name: {spec.name}_{target}",
             f"description: {quoted(f'{target.capitalize()} analogue of {spec.name}')}",
             f"domain: {target}",
             "assumptions:",
             f"  - {quoted(f'the {target} analogue of {spec.name} under Lecture 2, Table 3')}"]
    for kind in ("inertia", "damping", "stiffness"):
        chosen = [names[p] for p, r in roles.items() if r == kind]
        if chosen:
            what = ROLES[kind][target][2]
            lines.append(f"  - {quoted(f'linear, constant {what}: ' + ', '.join(chosen))}")
    lines.append("parameters:")
    for parameter in spec.parameters:
        role = roles.get(parameter.name)
        varying = True if parameter.time_varying else None
        value = (expr_text(parameter.definition, mapping) if parameter.definition is not None
                 else _number(parameter.value))
        if role is None:
            # Its unit is left out: the dimension of a law's coefficient changes with the domain.
            entry = _fields(description=parameter.description, value=value,
                            time_varying=varying)
            lines.append(f"  {parameter.name}: {entry}")
            continue
        _, unit, what = ROLES[role][target]
        analogue = expr_text(parameter.symbol, mapping)
        description = f"{what}; {analogue} is the analogue of {parameter.name}"
        lines.append(f"  {names[parameter.name]}: "
                     f"{_fields(description=description, unit=unit, value=value, time_varying=varying)}")
    for section, signals in (("inputs", spec.inputs), ("disturbances", spec.disturbances)):
        if signals:
            lines.append(f"{section}:")
            for signal in signals:
                lines.append(f"  {signal.name}: "
                             f"{_fields(description=_words(signal.description, source, target), unit=_unit(signal.unit, source, target))}")
    lines.append("coordinates:")
    base_word = COORDINATE[target][3]
    rates = {m.rstrip("'") for m in model.derivation.meanings.values()}
    for coordinate in spec.coordinates:
        fields: dict[str, object] = {"description": f"{base_word} (analogue of {coordinate.name})"}
        if target != "electrical":
            fields["body"] = coordinate.body or coordinate.name
            if coordinate.inertia is not None:
                fields["inertia"] = expr_text(coordinate.inertia, mapping)
            fields["positive"] = coordinate.positive if target == source else (
                "counterclockwise" if target == "rotational" else "right")
        else:
            fields["domain"] = "electrical"
            if coordinate.name in rates:
                fields.update(description=f"loop current (analogue of {coordinate.name}')",
                              unit="A")
        if coordinate.velocity and names[coordinate.velocity] != names[coordinate.name]:
            fields["velocity"] = names[coordinate.velocity]
        lines.append(f"  {names[coordinate.name]}: {_fields(**fields)}")
    if target == "electrical":
        _check_electrical(model)
        unknowns = [names.get(model.derivation.meanings.get(u, u).rstrip("'"), u)
                    for u in model.derivation.unknowns]
        lines.append("equations:")
        lines.extend(f"  - {quoted(text)}" for text in equations_text(model, mapping,
                                                                      unknowns))
    else:
        lines.append("elements:")
        lines.extend(f"  - {_element(e, target, names, mapping)}" for e in spec.elements)
    if spec.outputs:
        lines.append("outputs:")
        for output in spec.outputs:
            lines.append(f"  {output.name}: "
                         f"{_fields(value=expr_text(output.expr, mapping))}")
    return "\n".join(lines) + "\n"


def _check_electrical(model: Model) -> None:
    for element in model.spec.elements:
        kind = element_kind(element)
        ends = getattr(element, "between", ())
        if kind not in ("spring", "damper", "force") or getattr(element, "law", None) is not None:
            raise AnalogyError(f"a {element.type_name} has no electrical analogue in Table 3 "
                               "(only linear masses, dampers, springs and forces do)",
                               element.loc)
        if any(end.kind == "signal" for end in ends):
            raise AnalogyError("a prescribed motion has no analogue in the force-voltage "
                               "series circuit", element.loc)


def _element(element: Element, target: str, names: dict[str, str],
             mapping: dict[sympy.Basic, sympy.Expr]) -> str:
    kind = element_kind(element)
    type_name = ELEMENT_NAMES[target].get(kind, kind)
    if kind == "weight" and target == "rotational":
        raise AnalogyError("a weight has no rotational analogue in Table 3 (a gravity torque "
                           "depends on the geometry: write it as a torque)", element.loc)
    fields: dict[str, object] = {"type": type_name}
    for field in type(element).fields:
        value = getattr(element, field.name, None)
        if value is None or field.name == "label" or value == field.default:
            continue
        if field.kind in ("parameters", "expression", "law"):
            fields[field.name] = expr_text(value, mapping)
        elif field.kind == "ends":
            fields[field.name] = [names.get(end.name, end.name) for end in value]
        elif field.kind == "coordinate":
            fields[field.name] = names.get(value, value)
        else:
            fields[field.name] = value
    return _fields(**fields)


def _fields(**values: object) -> str:
    parts = []
    for key, value in values.items():
        if value in (None, ""):
            continue
        if value is True:
            parts.append(f"{key}: true")
        elif isinstance(value, list):
            parts.append(f"{key}: [{', '.join(_scalar(str(v)) for v in value)}]")
        else:
            parts.append(f"{key}: {_scalar(str(value))}")
    return "{" + ", ".join(parts) + "}"


def _scalar(text: str) -> str:
    """Plain when it is a simple name or number, double-quoted otherwise."""
    if re.fullmatch(r"[A-Za-z][A-Za-z0-9_]*|-?\d+(\.\d+)?", text) and text not in (
            "true", "false", "yes", "no", "on", "off", "null", "y", "n"):
        return text
    return quoted(text)


def _number(value: float | None) -> str | None:
    return None if value is None else repr(value)


def _words(text: str, source: str, target: str) -> str:
    old, olds = _WORDS[source]
    new, news = _WORDS[target]
    return re.sub(rf"\b{olds}\b", news, re.sub(rf"\b{old}\b", new, text))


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
    return unit
