"""The choice of circuit variables: the lecture's charges (loop charges, node flux linkages),
the element variables (capacitor voltages, inductor currents) or the node variables (node
voltages, inductor currents); and the order a choice ends with, explained."""

from __future__ import annotations

from dataclasses import replace

import sympy

from modelgen.errors import SpecError
from modelgen.expr import symbols
from modelgen.laws.circuit.graph import Circuit, fundamental_loops, normal_tree
from modelgen.laws.circuit.network import (
    check_sense_nodes,
    couplings,
    has_law,
    node_voltages,
)
from modelgen.laws.circuit.part import CircuitPart
from modelgen.laws.circuit.states import element_part
from modelgen.laws.circuit.system import System, tidy
from modelgen.laws.circuit.voltages import node_voltage_part
from modelgen.spec.model import Coordinate, Spec

PLACEHOLDERS = ("element quantity", "node voltage")
LAW_NAMES = {
    "element": "Kirchhoff's current and voltage laws (element variables: capacitor voltages "
    "and inductor currents)",
    "node": "Kirchhoff's current law (node variables: node voltages and inductor currents)",
}
UNITS = {
    "capacitor voltage": "V",
    "capacitor charge": "C",
    "inductor current": "A",
    "node voltage": "V",
}


def variables_part(
    spec: Spec, circuit: Circuit, electrical: list[Coordinate], taken: set[str]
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
    signals = {s.name for s in (*spec.inputs, *spec.disturbances)}
    own = {n for n, e in spec.namespace.entries.items() if e.kind in PLACEHOLDERS}
    free = set(taken) - own
    if spec.variables == "element":
        prefer = frozenset(b.index for b in circuit.of("R") if has_law(b))
        tree = normal_tree(circuit, prefer)
        return element_part(circuit, tree, fundamental_loops(circuit, tree), pairs, signals, free)
    return node_voltage_part(circuit, pairs, signals, free)


def with_node_voltages(part: CircuitPart, circuit: Circuit) -> CircuitPart:
    """The charge variables' quantities with v_<node> added."""
    quantities = dict(part.quantities)
    for name, value in node_voltages(circuit, quantities).items():
        quantities.setdefault(name, value)
    return replace(part, quantities=quantities)


def tidied(system: System) -> System:
    """Each equation collected by its variables, every coefficient in lowest terms, and scaled
    by the denominator that leaves the fewest parameters (R C v_C' + v_C = v_in)."""
    variables = system.dynamic()
    residuals = tuple(_lowest(tidy(r, variables), variables) for r in system.residuals)
    outputs = tuple((n, tidy(x, variables)) for n, x in system.outputs)
    return replace(system, residuals=residuals, outputs=outputs)


def _weight(expr: sympy.Expr, variables: set[str]) -> int:
    """How many parameters the distributed equation shows, a ratio of them counting double."""
    total = 0
    for term in sympy.Add.make_args(sympy.expand(expr)):
        coefficient = sympy.Mul(
            *(
                f
                for f in sympy.Mul.make_args(term)
                if not any(symbols.split_derivative(s)[0] in variables for s in f.free_symbols)
            )
        )
        numerator, denominator = (
            len([s for s in part.free_symbols if s != symbols.t])
            for part in sympy.fraction(coefficient)
        )
        total += numerator + denominator + (2 if numerator and denominator else 0)
    return total


def _lowest(residual: sympy.Expr, variables: set[str]) -> sympy.Expr:
    best, weight = residual, _weight(residual, variables)
    seen: set[sympy.Expr] = set()
    for term in sympy.Add.make_args(residual):
        denominator = sympy.fraction(sympy.factor_terms(term))[1]
        if denominator == 1 or denominator in seen or not denominator.is_positive:
            continue
        seen.add(denominator)
        scaled = tidy(residual * denominator, variables)
        if (w := _weight(scaled, variables)) < weight:
            best, weight = scaled, w
    return best


def order_note(notes: list[str], system: System) -> tuple[str, ...]:
    """The order the graph counts, corrected when op-amps or controlled sources tie a store."""
    order = len(system.unknowns)
    head = next((n for n in notes if ": its order is " in n), None)
    if head is None:
        return ()
    counted = int(head.rsplit(" ", 1)[1])
    if counted == order:
        return ()
    return (
        f"the order is {order}, not the {counted} the stores count: an op-amp's virtual "
        "short or a controlled source fixes a capacitor voltage or inductor current "
        "algebraically (above)",
    )
