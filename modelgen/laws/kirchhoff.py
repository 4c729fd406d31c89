"""Kirchhoff's laws for circuits, and the coupled law for circuits, motors and drive trains.

The loop method (the default; ``method: loop``) writes KVL around the fundamental loops of a
normal tree in loop charges — a series RLC circuit gives L q_e'' + R q_e' + q_e/C = v, as in
Lecture 2 §9 — and the node method (``method: node``) writes KCL at each node in node flux
linkages. Either way the reduction (circuit_reduce) leaves as many states as there are
independent energy stores, and says why when a loop of capacitors or a cutset of inductors
lowers the order. Bodies obey Newton's law with the motor torques; gears and the like
eliminate coordinates. ``LAWS`` is the table ``laws.derive`` picks from.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

import sympy

from modelgen.elements.coupling import Constraint, DcMotor
from modelgen.elements.electrical import CircuitElement
from modelgen.elements.magnetic import Solenoid
from modelgen.errors import SpecError
from modelgen.expr import symbols
from modelgen.expr.namespace import RESERVED, Namespace, signal_entry
from modelgen.laws.circuit.eliminate import orders_of
from modelgen.laws.circuit.graph import (
    check_bridges,
    circuit_of,
    fundamental_loops,
    normal_tree,
)
from modelgen.laws.circuit.loops import loop_part
from modelgen.laws.circuit.mech import constrain, mechanical_part
from modelgen.laws.circuit.network import refuse_in_charges
from modelgen.laws.circuit.nodes import node_part
from modelgen.laws.circuit.order import order_notes
from modelgen.laws.circuit.part import CircuitPart
from modelgen.laws.circuit.reduce import reduce
from modelgen.laws.circuit.system import System, Unknown, derivatives, family, renaming
from modelgen.laws.circuit.variables import (
    NEW_VARIABLES,
    UNITS,
    finish,
    law_name,
    quantity_outputs,
    settle_quantities,
    tree_shift,
    unknown_quantity,
    variables_part,
    with_default_variables,
    with_node_voltages,
)
from modelgen.laws.derivation import Balance, Derivation
from modelgen.laws.massless import massless_notes
from modelgen.laws.signs import line_conventions
from modelgen.spec.model import Coordinate, Spec

_UNITS = {"charge": "C", "flux linkage": "Wb", **UNITS}


def coupled(spec: Spec) -> Derivation:
    spec = with_default_variables(spec)
    electrical, mechanical = _split(spec)
    method = spec.method or "loop"
    declared_rates = {c.velocity for c in spec.coordinates if c.velocity}
    # a node's voltage v_<node> is what the node method names the rate of its flux linkage
    nodes = {n for n, e in spec.namespace.entries.items() if e.kind == "node voltage"}
    taken = (set(spec.namespace.names()) | set(RESERVED)) - declared_rates - nodes
    part, notes = _circuit_part(spec, electrical, method, taken)
    _no_circuit_inertia(electrical)
    mech_unknowns, mech_residuals, mech_balances, mech_notes = mechanical_part(
        spec, mechanical, part.armature if part else {}, taken | _names(part)
    )
    notes += mech_notes
    electrical_first = not spec.coordinates or spec.coordinates[0] in electrical
    groups = [
        (list(part.unknowns), list(part.residuals)) if part else ([], []),
        (mech_unknowns, mech_residuals),
    ]
    if not electrical_first:
        groups.reverse()
    system = _system(spec, part, groups, frozenset(taken | _names(part)), notes)
    system = _reduced(spec, system)
    if spec.variables in NEW_VARIABLES:
        system = finish(spec, system, notes, lambda ideal: coupled(ideal).unknowns)
    system, quantities = settle_quantities(system)
    if spec.variables in NEW_VARIABLES:
        quantities.update(tied_quantities(system))
    known = _known(part, system)
    circuit_balances = [_settled(b, known) for b in (part.balances if part else ())]
    balances = (
        [*circuit_balances, *mech_balances]
        if electrical_first
        else [*mech_balances, *circuit_balances]
    )
    renames = dict(system.renames)
    finals = {u.name for u in system.unknowns}
    meanings = {rate: f"{position}'" for position, rate in renames.items() if rate in finals}
    return Derivation(
        _derived_spec(spec, system, mechanical),
        _law_name(method, part is not None, bool(mech_unknowns), spec),
        tuple(u.name for u in system.unknowns),
        system.residuals,
        tuple(_renamed(b, system.renames) for b in balances),
        system.outputs,
        system.notes,
        meanings,
        line_conventions(spec.elements, mechanical),
        quantities=quantities,
    )


def tied_quantities(system: System) -> dict[str, tuple[sympy.Expr, ...]]:
    """A coordinate a constraint eliminated (a motor's shaft behind a gear) and its rates in
    the kept coordinate's, so that an answer's (and a step's) theta_m' reads n w."""
    rename: dict[sympy.Basic, sympy.Expr] = {}
    for position, rate in system.renames:
        rename.update(renaming(position, rate))
    return {
        gone: tuple((ratio * symbols.signal(kept, k)).xreplace(rename) for k in range(3))
        for gone, ratio, kept in system.tied
    }


def _system(
    spec: Spec,
    part: CircuitPart | None,
    groups: list[tuple[list[Unknown], list[sympy.Expr]]],
    taken: frozenset[str],
    notes: list[str],
) -> System:
    """The circuit's and the bodies' equations in one system, in the order of ``groups``."""
    system = System(
        tuple(u for group, _ in groups for u in group),
        tuple(r for _, group in groups for r in group),
        (),
        frozenset(s.name for s in (*spec.inputs, *spec.disturbances)),
        taken,
        stores=part.stores if part else (),
        sources=part.sources if part else (),
        notes=tuple(notes) + (part.notes if part else ()),
    )
    outputs = (*_outputs(spec, part, system), *quantity_outputs(spec, part))
    return replace(system, outputs=outputs)


def _circuit_part(
    spec: Spec, electrical: list[Coordinate], method: str, taken: set[str]
) -> tuple[CircuitPart | None, list[str]]:
    """The circuit's equations by the loop or node method (None without a circuit), and notes."""
    circuit = circuit_of(spec)
    if circuit is None:
        if electrical:
            raise SpecError(
                f"coordinate '{electrical[0].name}' is electrical, but the spec has no "
                "circuit elements",
                electrical[0].loc,
            )
        return None, []
    new_variables = spec.variables in NEW_VARIABLES
    if not new_variables:
        refuse_in_charges(spec)
    tree = normal_tree(circuit, tree_shift(circuit) if new_variables else None)
    loops = fundamental_loops(circuit, tree)
    check_bridges(circuit, loops)
    notes = order_notes(circuit, loops)
    if new_variables:
        return variables_part(spec, circuit, tree, loops, electrical, taken), notes
    if method == "loop":
        return with_node_voltages(loop_part(circuit, loops, electrical, taken), circuit), notes
    _unused_in_node_method(spec, electrical)
    part = node_part(circuit, taken)
    if electrical:
        notes.append(
            "the node method writes the circuit in node flux linkages and "
            "voltages; the declared loop charge"
            f"{'s' if len(electrical) > 1 else ''} "
            f"{', '.join(c.name for c in electrical)} "
            f"{'are' if len(electrical) > 1 else 'is'} not used"
        )
    return with_node_voltages(part, circuit), notes


def _no_circuit_inertia(electrical: list[Coordinate]) -> None:
    for coordinate in electrical:
        if coordinate.inertia is not None:
            raise SpecError(
                f"coordinate '{coordinate.name}' is a circuit coordinate: its "
                "inertia comes from the inductors (capacitors in the node method); "
                "leave 'inertia' out",
                coordinate.loc,
            )


def _reduced(spec: Spec, system: System) -> System:
    """Constraints applied, then the reduction to independent stores; an error if none is left."""
    constraints = [e for e in spec.elements if isinstance(e, Constraint)]
    system = constrain(system, constraints, spec.coordinates)
    system = reduce(system)
    for note in massless_notes(spec, system.names(), orders_of(system)):
        system = system.with_note(note)
    if not system.unknowns:
        if not spec.outputs:
            raise SpecError(
                "the circuit stores no energy (no capacitor or inductor, or none that "
                "is independent): every current follows algebraically from the sources, "
                "so there is no differential equation; name the voltages or currents you "
                "want under 'outputs' (y: {value: v_out}) to get its algebraic model",
                spec.elements[0].loc,
            )
        system = system.with_note(STATIC_NOTE)
    return system


STATIC_NOTE = (
    "no independent energy store is left: the model is static (order 0), with no state and "
    "no differential equation; each output follows algebraically from the inputs at every "
    "instant"
)


def _law_name(method: str, circuit: bool, bodies: bool, spec: Spec) -> str:
    if not circuit:
        # Bodies with massless points come here too, without a constraint.
        constraints = any(isinstance(e, Constraint) for e in spec.elements)
        return "Newton's second law" + (" with kinematic constraints" if constraints else "")
    law = f"Kirchhoff's {'voltage' if method == 'loop' else 'current'} law ({method} method)"
    law = law_name(spec.variables, spec, law)
    return law + " and Newton's second law" if bodies else law


def _split(spec: Spec) -> tuple[list[Coordinate], list[Coordinate]]:
    """Circuit coordinates: declared electrical, or generic ones no body element uses."""
    used: set[str] = set()
    for element in spec.elements:
        if isinstance(element, DcMotor):
            used.add(element.shaft)
        elif isinstance(element, Solenoid):
            used.add(element.coordinate)
        elif not isinstance(element, CircuitElement):
            used |= {end.name for end in getattr(element, "between", ())}
            used.add(getattr(element, "on", ""))
    electrical, mechanical = [], []
    for coordinate in spec.coordinates:
        generic = coordinate.domain == "generic" and coordinate.inertia is None
        if coordinate.domain == "electrical" or (generic and coordinate.name not in used):
            electrical.append(coordinate)
        else:
            mechanical.append(coordinate)
    return electrical, mechanical


def _names(part: CircuitPart | None) -> set[str]:
    if part is None:
        return set()
    return {u.name for u in part.unknowns} | {s.name for s in part.sources}


def _unused_in_node_method(spec: Spec, electrical: list[Coordinate]) -> None:
    for output in spec.outputs:
        for coordinate in electrical:
            if any(
                symbols.split_derivative(s)[0] == coordinate.name
                for s in output.expr.free_symbols
                if isinstance(s, sympy.Symbol)
            ):
                raise SpecError(
                    f"output '{output.name}' uses the loop charge "
                    f"'{coordinate.name}', which the node method does not use; "
                    "name an element quantity instead (v_C1, i_L1, ...)",
                    output.loc,
                )


def _outputs(
    spec: Spec, part: CircuitPart | None, system: System
) -> tuple[tuple[str, sympy.Expr], ...]:
    """The spec's outputs with element quantities (v_C1, ...) replaced by their values."""
    quantities = part.quantities if part else {}
    dynamic = system.dynamic()
    mapping: dict[sympy.Basic, sympy.Expr] = {}
    result = []
    for output in spec.outputs:
        for symbol in output.expr.free_symbols:
            base = symbols.split_derivative(symbol)[0] if isinstance(symbol, sympy.Symbol) else ""
            if base in quantities and symbols.signal(base) not in mapping:
                rates = derivatives(quantities[base], dynamic, 2)
                mapping.update(family(base, rates))
            elif base not in quantities and base not in system.names():
                unknown_quantity(spec, output, base)
        result.append((output.name, output.expr.xreplace(mapping)))
    return tuple(result)


def _known(part: CircuitPart | None, system: System) -> dict[sympy.Basic, sympy.Expr]:
    """A source's integral has the source's value as its rate: q_I1' = i."""
    mapping: dict[sympy.Basic, sympy.Expr] = {}
    for source in part.sources if part else ():
        rates = derivatives(source.value, system.dynamic(), 3)
        mapping.update(family(source.name, rates, start=1))
    return mapping


def _settled(balance: Balance, known: dict[sympy.Basic, sympy.Expr]) -> Balance:
    if not known:
        return balance
    return replace(
        balance, forces=tuple(replace(f, value=f.value.xreplace(known)) for f in balance.forces)
    )


def _renamed(balance: Balance, renames: tuple[tuple[str, str], ...]) -> Balance:
    """Write a loop's (node's, body's) steps in a rate where the rate simply replaced it."""
    exprs = [balance.inertia_term, *(f.value for f in balance.forces)]
    present = set().union(*(e.free_symbols for e in exprs))
    bases = {symbols.split_derivative(s)[0] for s in present if isinstance(s, sympy.Symbol)}
    mapping: dict[sympy.Basic, sympy.Expr] = {}
    rates = {}
    for position, rate in renames:
        if position in bases and symbols.signal(position) not in present:
            mapping.update(renaming(position, rate))
            rates[position] = rate
    if not mapping:
        return balance
    return replace(
        balance,
        inertia_term=balance.inertia_term.xreplace(mapping),
        coordinate=rates.get(balance.coordinate, balance.coordinate),
        forces=tuple(
            replace(f, value=f.value.xreplace(mapping), on=rates.get(f.on, f.on))
            for f in balance.forces
        ),
    )


def _derived_spec(spec: Spec, system: System, mechanical: list[Coordinate]) -> Spec:
    """The spec with the circuit's actual coordinates (loop charges, node fluxes) declared."""
    positions = {rate: position for position, rate in system.renames}
    declared = {c.name: c for c in spec.coordinates}
    namespace = Namespace(dict(spec.namespace.entries))
    coordinates = []
    for unknown in system.unknowns:
        if unknown.domain != "electrical":
            continue
        position = positions.get(unknown.name, unknown.name)
        rate = unknown.name if position != unknown.name else ""
        what = _what(unknown, position != unknown.name)
        coordinate = declared.get(position) or Coordinate(
            position,
            "coordinate",
            unknown.description,
            _UNITS.get(what, ""),
            unknown.loc,
            body=unknown.origin,
            domain="electrical",
        )
        coordinates.append(replace(coordinate, velocity=rate or coordinate.velocity))
        namespace.add(position, signal_entry("coordinate", position, 9))
        if rate:
            namespace.add(rate, signal_entry("coordinate", rate, 9, base=position, order=1))
    ordered = [*coordinates, *mechanical]
    if spec.coordinates and spec.coordinates[0] in mechanical:
        ordered = [*mechanical, *coordinates]
    return replace(spec, coordinates=tuple(ordered), namespace=namespace)


def _what(unknown: Unknown, renamed: bool) -> str:
    if not renamed:
        return unknown.what
    return {"current": "charge", "voltage": "flux linkage"}.get(unknown.what, unknown.what)


_DOMAINS = (
    {"electrical"},
    {"electrical", "coupling"},
    {"electrical", "mechanical"},
    {"electrical", "coupling", "mechanical"},
    {"coupling"},
    {"coupling", "mechanical"},
    {"thermal"},
    {"fluid"},
)
LAWS: dict[frozenset[str], Callable[[Spec], Derivation]] = {
    frozenset(domains): coupled for domains in _DOMAINS
}
