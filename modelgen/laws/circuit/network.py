"""What the element and node variables share: the circuit's elements read as branch kinds, the
controls of controlled sources, the mutual inductances, and the refusals of the lecture's
charge variables for elements it has no loop charge for."""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import sympy

from modelgen.elements.controlled import ControlledSource, Opamp
from modelgen.elements.electrical import Capacitor, Resistor
from modelgen.elements.fluid import Fluid, Orifice
from modelgen.elements.magnetic import MutualInductance, Solenoid, Transformer
from modelgen.elements.thermal import Thermal
from modelgen.errors import SpecError
from modelgen.laws.circuit.graph import GROUND, Branch, Circuit
from modelgen.spec.model import Spec

NEW_KINDS = (ControlledSource, Opamp, Transformer, MutualInductance, Solenoid, Thermal, Fluid)


def refuse_in_charges(spec: Spec) -> None:
    """Loop charges and node fluxes have no place for a controlled source, an op-amp or a
    coupled winding: those need the element or node variables."""
    for element in spec.elements:
        if isinstance(element, NEW_KINDS):
            raise SpecError(
                f"{element.label} needs 'variables: element' or 'variables: node' "
                "(the charge variables write only R, L, C, sources and motors)",
                element.loc,
            )


def has_law(branch: Branch) -> bool:
    """Its voltage is a law of its current (a resistor's v = R(i), or a current_law with an
    explicit inverse) or of its charge (a capacitor's v = f(q))."""
    element = branch.element
    if isinstance(element, Orifice):
        return False  # its law gives the flow from the head: a conductance, read directly
    if isinstance(element, Resistor):
        return element.voltage_law() is not None
    return isinstance(element, Capacitor) and element.law is not None


def voltage_law(branch: Branch) -> sympy.Expr:
    """The law of a branch ``has_law`` holds: v in delta (a capacitor's charge) or delta' (a
    resistor's current)."""
    element = branch.element
    law = element.voltage_law() if isinstance(element, Resistor) else element.law  # type: ignore[attr-defined]
    assert isinstance(law, sympy.Expr)
    return law


def by_voltage(branch: Branch) -> bool:
    """Its current is an explicit function of its voltage: an orifice, a resistor's
    current_law i = g(v)."""
    element = branch.element
    return isinstance(element, Orifice) or (
        isinstance(element, Resistor) and element.current_law is not None
    )


@dataclass(frozen=True)
class Coupling:
    """A mutual inductance M between two inductor branches (signed by the dots)."""

    first: Branch
    second: Branch
    M: sympy.Expr
    label: str


def couplings(spec: Spec, circuit: Circuit) -> list[Coupling]:
    by_name = {b.name: b for b in circuit.branches}
    result = []
    pairs: set[frozenset[str]] = set()
    for element in spec.elements:
        if not isinstance(element, MutualInductance):
            continue
        found = []
        for name in element.inductors:
            branch = by_name.get(name)
            if branch is None or branch.letter != "L":
                raise SpecError(
                    f"mutual inductance {element.name} couples '{name}', which is not an "
                    "inductor of the circuit; name two inductors",
                    element.loc,
                )
            found.append(branch)
        pair = frozenset(element.inductors)
        if pair in pairs:
            raise SpecError(
                f"mutual inductance {element.name} couples {' and '.join(element.inductors)} "
                "a second time; give one M per pair",
                element.loc,
            )
        pairs.add(pair)
        l1, l2 = (b.element.L for b in found)  # type: ignore[attr-defined]
        result.append(Coupling(found[0], found[1], element.mutual(l1, l2), element.label))
    return result


def sensed_branch(circuit: Circuit, source: Branch) -> Branch:
    """The branch whose current a current-controlled source senses."""
    element = source.element
    assert isinstance(element, ControlledSource)
    for branch in circuit.branches:
        if branch.name == element.sense and branch.letter != "N":
            if branch is source:
                break
            return branch
    names = [b.name for b in circuit.branches if b is not source and b.letter != "N"]
    raise SpecError(
        f"{element.label} senses the current of '{element.sense}', which is not "
        f"another element of the circuit (elements: {', '.join(names)})",
        element.loc,
    )


def check_sense_nodes(circuit: Circuit) -> None:
    nodes = set(circuit.nodes) | {GROUND}
    for branch in circuit.branches:
        element = branch.element
        if isinstance(element, ControlledSource) and element.sensed == "voltage":
            for node in element.sense:
                if node not in nodes:
                    raise SpecError(
                        f"{element.label} senses node '{node}', which no element of the "
                        f"circuit touches (nodes: {', '.join(circuit.nodes)})",
                        element.loc,
                    )
        if isinstance(element, Opamp):
            for node in element.inputs:
                if node not in nodes:
                    raise SpecError(
                        f"{element.label}: input node '{node}' connects to nothing else",
                        element.loc,
                    )


def node_voltages(circuit: Circuit, quantities: dict[str, sympy.Expr]) -> dict[str, sympy.Expr]:
    """v_<node> from the element voltages: walk from ground, e(n2) = e(n1) - v_X."""
    if GROUND not in circuit.nodes:
        return {}
    touching: dict[str, list[Branch]] = {}
    for branch in circuit.branches:
        touching.setdefault(branch.n1, []).append(branch)
        touching.setdefault(branch.n2, []).append(branch)
    voltage: dict[str, sympy.Expr] = {GROUND: sympy.S.Zero}
    queue = deque([GROUND])
    while queue:
        node = queue.popleft()
        for branch in touching.get(node, []):
            across = (
                branch.element.value  # type: ignore[attr-defined]
                if branch.letter == "V"
                else quantities.get(f"v_{branch.name}")
            )
            other = branch.n2 if branch.n1 == node else branch.n1
            if across is None or other in voltage:
                continue
            voltage[other] = (
                voltage[node] - across if other == branch.n2 else voltage[node] + across
            )
            queue.append(other)
    return {f"v_{n}": v for n, v in voltage.items() if n != GROUND}


def check_solenoids(spec: Spec) -> list[str]:
    """A solenoid's L may depend on parameters and its own coordinate only; the notes that
    explain its voltage and force (energy method)."""
    signals = {s.name for s in (*spec.inputs, *spec.disturbances)} | {
        c.name for c in spec.coordinates
    }
    notes = []
    for element in spec.elements:
        if not isinstance(element, Solenoid):
            continue
        for symbol in sorted(element.L.free_symbols, key=str):
            base = symbol.name.rstrip("'") if isinstance(symbol, sympy.Symbol) else ""
            if (base in signals and symbol.name != element.coordinate) or base == "t":
                raise SpecError(
                    f"the inductance of solenoid {element.name} depends on '{symbol.name}'; "
                    f"write it in parameters and its coordinate {element.coordinate} only",
                    element.loc,
                )
        x = element.coordinate
        notes.append(
            f"solenoid {element.name}: its flux linkage is L({x}) i, so its voltage is "
            f"d(L i)/dt = L({x}) i' + (dL/d{x}) {x}' i (the second term is the emf of the "
            f"moving armature); by the energy method its magnetic co-energy (1/2) L({x}) i^2 "
            f"gives the force (1/2) i^2 dL/d{x} on {x}"
        )
    return notes
