"""The analogue of a network in another network domain (electrical, fluid, thermal): the same
graph, element for element, effort for effort (voltage, head, temperature) and flow for flow
(current, volume flow, heat flow). A resistor becomes a laminar or thermal resistance, a
capacitor a tank or thermal capacitance (C for C: both store the flow's integral), an inductor
an inertance, a voltage source a pressure or temperature source, a current source a flow or heat
source. The thermal domain has no inertance, and the fluid and thermal networks have no charge
variables: a circuit in loop charges becomes a network in element variables.
"""

from __future__ import annotations

from typing import cast

import sympy

from modelgen.analysis.analogy.analogue_spec import (
    definition_notes,
    outputs,
    parameters,
    signals,
    words,
)
from modelgen.analysis.analogy.table import (
    COORDINATE,
    EFFORT,
    FLOW,
    NETWORK_TYPES,
    NO_THERMAL_INERTANCE,
    PREFIXES,
    AnalogyError,
    element_kind,
    equations_text,
    expr_text,
    role_names,
)
from modelgen.analysis.model import Model
from modelgen.elements.electrical import Capacitor, CircuitElement
from modelgen.elements.fluid import Orifice
from modelgen.expr import symbols
from modelgen.expr.printer import to_text
from modelgen.spec.model import Domain
from modelgen.spec.writer import Entry, Fields, SpecDocument, fields
from modelgen.spec.yamltree import article


def network_elements(
    model: Model, source: str, target: str, mapping: dict[sympy.Basic, sympy.Expr]
) -> tuple[Fields, ...]:
    """The source's elements under their names in the target domain, in the source's order."""
    out: list[Fields] = []
    check_twins(model, source, target, laws=False)
    for element in model.spec.elements:
        assert isinstance(element, CircuitElement)  # check_twins: a twin of each element
        letter = type(element).letter
        kind = NETWORK_TYPES[target][letter]
        if kind is None:
            raise AnalogyError(
                NO_THERMAL_INERTANCE.format(what=f"the {element.type_name} {element.name}", why=""),
                element.loc,
            )
        type_name, field = kind
        value = getattr(element, "L" if letter == "L" else ("value" if letter in "VI" else letter))
        values: dict[str, object] = {"type": type_name, "name": element.name}
        values[field] = to_text(value.xreplace(mapping))
        values["between"] = list(element.between)
        out.append(tuple(values.items()))
    return tuple(out)


def check_twins(model: Model, source: str, target: str, laws: bool) -> None:
    """Each element has a twin in the target: a linear R, L, C or independent source (with
    ``laws``, an orifice or a nonlinear law too, whose law goes into the analogue's ODEs)."""
    for element in model.spec.elements:
        letter = str(getattr(type(element), "letter", ""))
        twin = NETWORK_TYPES[source].get(letter)
        lawful = isinstance(element, Orifice) or getattr(element, "law", None) is not None
        if lawful and laws:
            continue
        if (
            not isinstance(element, CircuitElement)
            or twin is None
            or element_kind(element) != twin[0]
            or lawful
        ):
            raise AnalogyError(
                f"{article(element.type_name)} {element.type_name} has no {target} analogue in "
                "Table 3 (only linear resistances, capacitances, inductances and independent "
                "sources have one)",
                element.loc,
            )


def needs_equations(model: Model) -> bool:
    """True when an element has no twin element in another network (an orifice, a law)."""
    return any(
        isinstance(e, Orifice) or getattr(e, "law", None) is not None for e in model.spec.elements
    )


def quantity_names(model: Model, source: str, target: str) -> dict[str, str]:
    """Element and node quantities renamed by their prefix: T_Cb1 -> v_Cb1, q_R_1 -> i_R_1,
    i_L1 -> q_L1 (the charges q_C of a circuit are written C v_C instead: see renamed)."""
    names: dict[str, str] = {}
    source_effort, source_flow, target_effort, target_flow = _prefixes(source, target)
    nodes = {n for e in model.spec.elements for n in getattr(e, "between", ())}
    for element in model.spec.elements:
        for prefix in (source_effort, source_flow):
            new = target_effort if prefix == source_effort else target_flow
            names[f"{prefix}_{element.name}"] = f"{new}_{element.name}"  # type: ignore[attr-defined]
    for node in sorted(nodes - {"ground", "0", "gnd"}):
        names[f"{source_effort}_{node}"] = f"{target_effort}_{node}"
    return names


def renamed(
    expr: sympy.Expr, model: Model, source: str, target: str, mapping: dict[sympy.Basic, sympy.Expr]
) -> sympy.Expr:
    """An output or unknown's expression in the target's quantities and parameters."""
    names = quantity_names(model, source, target)
    charges: dict[sympy.Basic, sympy.Expr] = {}
    if source == "electrical":
        _, _, target_effort, _ = _prefixes(source, target)
        for element in model.spec.elements:
            if isinstance(element, Capacitor) and element.C is not None:
                capacitance = element.C.xreplace(mapping)
                effort_of = symbols.signal(f"{target_effort}_{element.name}")
                charges[symbols.signal(f"q_{element.name}")] = capacitance * effort_of
    replacement: dict[sympy.Basic, sympy.Expr] = dict(charges)
    for symbol in expr.free_symbols:
        assert isinstance(symbol, sympy.Symbol)
        name, order = symbols.split_derivative(symbol)
        if symbol not in charges and name in names:
            replacement[symbol] = symbols.signal(names[name], order)
    return expr.xreplace(replacement).xreplace(mapping)


def signal_mapping(model: Model, source: str, target: str) -> dict[sympy.Basic, sympy.Expr]:
    """The source's unknowns (and their derivatives) as the target's: T_Cb1' -> v_Cb1'."""
    names = quantity_names(model, source, target)
    mapping: dict[sympy.Basic, sympy.Expr] = {}
    for unknown in model.derivation.unknowns:
        if unknown in names:
            for order in range(10):
                mapping[symbols.signal(unknown, order)] = symbols.signal(names[unknown], order)
    return mapping


def network_words(source: str, target: str) -> str:
    """What maps to what, for the spec's comment and the command's output."""
    return (
        f"{EFFORT[source][1]} -> {EFFORT[target][1]}, {FLOW[source][1]} -> {FLOW[target][1]}, "
        f"{COORDINATE[source][3]} -> {COORDINATE[target][3]}"
    )


def _prefixes(source: str, target: str) -> tuple[str, str, str, str]:
    return (*PREFIXES[source], *PREFIXES[target])


def network_document(
    model: Model,
    source: str,
    target: str,
    names: dict[str, str],
    mapping: dict[sympy.Basic, sympy.Expr],
    roles: dict[str, str],
) -> SpecDocument:
    """The analogue network (``model`` in element or node variables), or its ODEs when an
    element has no twin (an orifice, a nonlinear law)."""
    spec = model.spec
    by_name = {p.name: p.symbol for p in spec.parameters}
    pairs = ", ".join(
        f"{old} -> {expr_text(by_name[old], mapping)}" for old in names if old in roles
    )
    assumptions = [
        f"the {target} analogue of {spec.name} under Table 3 (effort for effort, flow for flow)"
    ]
    for kind in ("inertia", "damping", "stiffness"):
        chosen = [names[p] for p, r in roles.items() if r == kind]
        if chosen:
            assumptions.append(
                f"linear, constant {role_names(kind, target)[2]}: " + ", ".join(chosen)
            )
    assumptions += definition_notes(model, roles, names)
    elements: tuple[Fields, ...] | None = None
    equations: tuple[str, ...] | None = None
    coordinates: tuple[Entry, ...] = ()
    variables: str | None = None
    units: dict[str, str] = {}
    if needs_equations(model):
        check_twins(model, source, target, laws=True)
        coordinates, equations = _as_equations(model, source, target, mapping)
        units = orifice_units(model, target)
        assumptions.append(
            "an element with no twin element (an orifice, a nonlinear law) keeps its law in the "
            "ODEs: an orifice's flow a sqrt(2 g Δ) becomes a nonlinear conductance's, with g "
            "kept and a in the target's units; a law's coefficients keep no unit"
        )
        written = outputs(model, mapping)
    else:
        elements = network_elements(model, source, target, mapping)
        variables = spec.variables or None
        written = tuple(
            (
                o.name,
                fields(
                    value=to_text(renamed(o.expr, model, source, target, mapping)),
                    description=words(o.description, source, target),
                ),
            )
            for o in spec.outputs
        )
    return SpecDocument(
        comments=(
            f"The {target} analogue of {spec.name} (Table 3 grown to five domains: "
            f"{network_words(source, target)}).",
            f"Written by 'modelgen analog'; {pairs or 'names unchanged'}.",
        ),
        name=f"{spec.name}_{target}",
        description=f"{target.capitalize()} analogue of {spec.name}",
        domain=cast(Domain, target),  # one of DOMAINS (analogue.analog checks it)
        assumptions=tuple(assumptions),
        parameters=parameters(model, target, names, mapping, roles, units),
        inputs=signals(spec.inputs, source, target),
        disturbances=signals(spec.disturbances, source, target),
        coordinates=coordinates,
        elements=elements,
        equations=equations,
        outputs=written,
        variables=variables,
    )


def _as_equations(
    model: Model, source: str, target: str, mapping: dict[sympy.Basic, sympy.Expr]
) -> tuple[tuple[Entry, ...], tuple[str, ...]]:
    names = quantity_names(model, source, target)
    unknowns = [names.get(u, u) for u in model.derivation.unknowns]
    source_effort = PREFIXES[source][0]
    entries: list[Entry] = []
    for old, new in zip(model.derivation.unknowns, unknowns):
        effort_like = old.startswith(source_effort + "_")
        unit, word = (EFFORT if effort_like else FLOW)[target]
        entries.append((new, fields(description=f"{word} (analogue of {old})", unit=unit)))
    return tuple(entries), tuple(equations_text(model, mapping, unknowns))


def orifice_units(model: Model, target: str) -> dict[str, str]:
    """An orifice's a and g in the target: g keeps its unit, and a is the unit that makes
    a sqrt(2 g Δ) the target's flow for Δ its effort (m^2 in head units, A*s/(m*V)^(1/2))."""
    declared = {p.symbol: p for p in model.spec.parameters}
    units: dict[str, str] = {}
    for element in model.spec.elements:
        if not isinstance(element, Orifice) or element.law is not None:
            continue
        area, gravity = declared.get(element.a), declared.get(element.g)
        if area is None or gravity is None or gravity.unit != "m/s^2":
            continue
        units[gravity.name] = gravity.unit
        flow_unit, effort_unit = FLOW[target][0], EFFORT[target][0]
        units[area.name] = f"{flow_unit}*s/(m*{effort_unit})^(1/2)"
    return units
