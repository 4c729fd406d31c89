"""The choice of circuit variables: the lecture's charges (loop charges, node flux linkages),
the element variables (capacitor voltages, inductor currents) or the node variables (node
voltages, inductor currents); and the order a choice ends with, explained."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

import sympy

from modelgen.elements.controlled import Opamp
from modelgen.elements.coupling import DcMotor
from modelgen.elements.magnetic import Transformer
from modelgen.errors import SpecError
from modelgen.expr.printer import to_text
from modelgen.laws.circuit.feedback import refuse_open_loop
from modelgen.laws.circuit.graph import Circuit, Loop, Tree
from modelgen.laws.circuit.lowest import absorb_input_rates, tidied
from modelgen.laws.circuit.network import (
    by_voltage,
    check_sense_nodes,
    check_solenoids,
    couplings,
    has_law,
    node_voltages,
)
from modelgen.laws.circuit.part import CircuitPart
from modelgen.laws.circuit.states import element_part
from modelgen.laws.circuit.system import System, derivatives
from modelgen.laws.circuit.voltages import node_voltage_part
from modelgen.spec.model import Coordinate, Output, Spec

PLACEHOLDERS = ("element quantity", "node voltage")
NEW_VARIABLES = ("element", "node")
MAX_ANSWER_QUANTITIES = 120  # a long ladder's answers name its states, not every element
_MARK = "\0"  # marks a quantity carried through the reduction among the outputs
THERMAL_LAW = "the heat balance, Kirchhoff's current law of a thermal network ({})"
LAW_NAMES = {
    "element": "Kirchhoff's current and voltage laws (element variables: capacitor voltages "
    "and inductor currents)",
    "node": "Kirchhoff's current law (node variables: node voltages and inductor currents)",
}
UNITS = {
    "level": "m",
    "pipe flow": "m^3/s",
    "node head": "m",
    "temperature": "K",
    "node temperature": "K",
    "capacitor voltage": "V",
    "capacitor charge": "C",
    "inductor current": "A",
    "node voltage": "V",
}


def tree_shift(circuit: Circuit) -> dict[int, float]:
    """The element variables' normal tree takes a resistor given by a law v = R(i) before the
    other resistors (its law is then explicit), one whose current is a law of its voltage (a
    current_law, an orifice) after them, as a link, for the same reason, and a transformer's
    secondary after the capacitors (a capacitor across it keeps its state)."""
    shift = {b.index: -0.5 for b in circuit.of("R") if has_law(b) and not by_voltage(b)}
    shift.update({b.index: 1.5 for b in circuit.of("E") if isinstance(b.element, Transformer)})
    shift.update({b.index: 2.5 for b in circuit.of("R") if by_voltage(b)})
    return shift


def variables_part(
    spec: Spec,
    circuit: Circuit,
    tree: Tree,
    loops: list[Loop],
    electrical: list[Coordinate],
    taken: set[str],
) -> CircuitPart:
    """The circuit written in element or node variables."""
    check_sense_nodes(circuit)
    for coordinate in electrical:
        raise SpecError(
            f"coordinate '{coordinate.name}' is a loop charge, but 'variables: "
            f"{spec.variables}' writes the circuit in "
            f"{'capacitor voltages and inductor currents' if spec.variables == 'element' else 'node voltages and inductor currents'}"
            "; leave the coordinate out (outputs name v_C1, i_L1, v_a, ...)",
            coordinate.loc,
        )
    pairs = couplings(spec, circuit)
    refuse_open_loop(circuit, pairs)
    notes = check_solenoids(spec)
    # the mechanical coordinates are dynamic too: a solenoid's L(x) has a rate
    signals = {s.name for s in (*spec.inputs, *spec.disturbances)} | {
        c.name for c in spec.coordinates
    }
    own = {n for n, e in spec.namespace.entries.items() if e.kind in PLACEHOLDERS}
    free = set(taken) - own
    if spec.variables == "element":
        part = element_part(circuit, tree, loops, pairs, signals, free)
    else:
        part = node_voltage_part(circuit, pairs, signals, free)
    return replace(part, notes=(*notes, *part.notes))


def with_node_voltages(part: CircuitPart, circuit: Circuit) -> CircuitPart:
    """The charge variables' quantities with v_<node> added."""
    quantities = dict(part.quantities)
    for name, value in node_voltages(circuit, quantities).items():
        quantities.setdefault(name, value)
    return replace(part, quantities=quantities)


def order_note(notes: list[str], system: System, motors: bool = False) -> tuple[str, ...]:
    """The order the stores count, corrected when an op-amp, a controlled source or a motor's
    back emf ties a store algebraically."""
    order = len([u for u in system.unknowns if u.domain == "electrical"])
    head = next((n for n in notes if ": its order is " in n), None)
    if head is None:
        return ()
    counted = int(head.rsplit(" ", 1)[1])
    if counted == order:
        return ()
    why = (
        (
            "a motor's back emf ties a capacitor voltage to its shaft's speed, whose state "
            "then carries it (above)"
            if motors
            else "an op-amp's virtual short or a controlled source fixes a capacitor voltage "
            "or an inductor current algebraically (above)"
        )
        if order < counted
        else "a controlled source's or op-amp's law holds a derivative (above)"
    )
    return (
        f"the equations keep {order} state{'s' if order != 1 else ''}, not the {counted} "
        f"the stores count: {why}",
    )


def gain_notes(
    spec: Spec, order: int, derive: Callable[[Spec], tuple[str, ...]]
) -> tuple[str, ...]:
    """What a finite open-loop gain changes: the output A (e(+) - e(-)) instead of the virtual
    short, and the order against the ideal op-amp's (derived again with A -> infinity)."""
    finite = [e for e in spec.elements if isinstance(e, Opamp) and e.A is not None]
    if not finite:
        return ()
    ideal = replace(
        spec,
        elements=tuple(replace(e, A=None) if isinstance(e, Opamp) else e for e in spec.elements),
    )
    try:
        states = derive(ideal)
        ideal_order: int | None = len(states)
    except SpecError:
        ideal_order = None
    names = ", ".join(f"{e.name} (A = {to_text(e.A)})" for e in finite)
    note = (
        f"op-amp {names} has a finite gain: its output is A (e(+) - e(-)) rather than the "
        "virtual short e(+) = e(-) it tends to as A grows without bound"
    )
    if not ideal_order:  # None: refused; 0: static
        note += "; with an ideal op-amp the circuit would have no differential equation"
    elif ideal_order == order:
        note += f"; the order, {order}, is the same as with an ideal op-amp"
    elif ideal_order < order:
        note += (
            f"; the order is {order}, against {ideal_order} with an ideal op-amp: the virtual "
            f"short fixes {order - ideal_order} capacitor voltage"
            f"{'s' if order - ideal_order > 1 else ''} (or inductor current) that the finite "
            "gain leaves free"
        )
    else:
        note += (
            f"; the order is {order}, against {ideal_order} with an ideal op-amp: the finite "
            "gain ties a store that the virtual short leaves free"
        )
    return (note,)


def quantity_outputs(spec: Spec, part: CircuitPart | None) -> tuple[tuple[str, sympy.Expr], ...]:
    """The element and node quantities an answer may name (v_C1, i_L1, v_a), carried through
    the reduction among the outputs (an eliminated resistor voltage becomes R i_L1)."""
    if part is None:
        return ()
    names = sorted(
        n
        for n, e in spec.namespace.entries.items()
        if e.kind in PLACEHOLDERS and n in part.quantities
    )
    if len(names) > MAX_ANSWER_QUANTITIES:
        return ()
    return tuple((f"{_MARK}{n}", part.quantities[n]) for n in names)


def settle_quantities(
    system: System,
) -> tuple[System, dict[str, tuple[sympy.Expr, ...]]]:
    """The reduced system without the carried quantities, and each quantity with its rates."""
    kept = tuple((n, x) for n, x in system.outputs if not n.startswith(_MARK))
    quantities = {
        n[1:]: tuple(derivatives(x, system.dynamic(), 2))
        for n, x in system.outputs
        if n.startswith(_MARK) and n[1:] not in system.names()
    }
    return replace(system, outputs=kept), quantities


def finish(
    spec: Spec, system: System, notes: list[str], derive: Callable[[Spec], tuple[str, ...]]
) -> System:
    """The element and node variables' last steps: input rates absorbed, equations in lowest
    terms, the order checked against the stores' count, a finite op-amp gain explained."""
    system = tidied(absorb_input_rates(system))
    order = len([u for u in system.unknowns if u.domain == "electrical"])
    motors = any(isinstance(e, DcMotor) for e in spec.elements)
    more = (*order_note(notes, system, motors), *gain_notes(spec, order, derive))
    return replace(system, notes=(*system.notes, *more))


def unknown_quantity(spec: Spec, output: Output, name: str) -> None:
    """An output naming a quantity the circuit does not define (a node voltage where no ground
    is in reach) is an error, never a silent zero."""
    entry = spec.namespace.get(name)
    if entry is None or entry.kind not in PLACEHOLDERS:
        return
    what = (
        f"the voltage of node {name[2:]}, but that part of the circuit has no 'ground' to "
        "measure it from; name one of its nodes 'ground'"
        if entry.kind == "node voltage"
        else "a quantity the circuit does not define in these variables"
    )
    raise SpecError(f"output '{output.name}' uses {name}, {what}", output.loc)


def law_name(variables: str, spec: Spec, default: str) -> str:
    """The law in the domain's words: Kirchhoff's laws, or a thermal network's heat balance."""
    if any(getattr(type(e), "domain", "") == "fluid" for e in spec.elements):
        return (
            "continuity (the volume balance) and the head differences, Kirchhoff's laws of a "
            "fluid network ("
            + (
                "element variables: the tank levels and pipe flows"
                if variables == "element"
                else "node variables: the node heads and pipe flows"
            )
            + ")"
        )
    if any(getattr(type(e), "domain", "") == "thermal" for e in spec.elements):
        return THERMAL_LAW.format(
            "element variables: the capacitances' temperatures"
            if variables == "element"
            else "node variables: the node temperatures"
        )
    return LAW_NAMES.get(variables, default)


def with_default_variables(spec: Spec) -> Spec:
    """A thermal network has no loop charges: it is written in element variables by default."""
    thermal = any(getattr(type(e), "domain", "") in ("thermal", "fluid") for e in spec.elements)
    return replace(spec, variables="element") if thermal and not spec.variables else spec
