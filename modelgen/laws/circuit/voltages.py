"""The node variables (``variables: node``): node voltages measured from ground and inductor
currents, as nodal analysis writes them.

KCL at each node sums the currents leaving it (a capacitor's C (e_a' - e_b'), a resistor's
(e_a - e_b)/R, an inductor's own current); each inductor adds its law L i_L' = e_a - e_b. A
voltage source (or controlled voltage source, op-amp output) adds its current as an unknown,
fixed by its voltage e_a - e_b = value; an ideal op-amp's output current is fixed by the virtual
short e(+) = e(-) instead. The reduction then eliminates every node without a capacitor.
"""

from __future__ import annotations

import sympy

from modelgen.elements.base import Force
from modelgen.elements.controlled import Opamp
from modelgen.elements.coupling import DcMotor
from modelgen.elements.magnetic import Solenoid, Transformer
from modelgen.errors import SpecError
from modelgen.expr import symbols
from modelgen.expr.printer import to_text
from modelgen.laws.circuit.graph import GROUND, Branch, Circuit, UnionFind
from modelgen.laws.circuit.network import Coupling, by_voltage, has_law
from modelgen.laws.circuit.node_circuit import CHARGE, CURRENT, NodeCircuit
from modelgen.laws.circuit.part import CircuitPart, free_name
from modelgen.laws.circuit.states import DESCRIBE
from modelgen.laws.circuit.system import Unknown
from modelgen.laws.circuit.words import effort, flow, what_of, words_of
from modelgen.laws.derivation import Balance

ARMATURES = (Solenoid, DcMotor)  # the windings whose current acts on a body


def node_voltage_part(
    circuit: Circuit, couplings: list[Coupling], signals: set[str], taken: set[str]
) -> CircuitPart:
    _check_grounded(circuit)
    net = NodeCircuit(circuit, couplings, signals)
    taken = set(taken)
    unknowns: list[Unknown] = []
    capacitive = {n for b in circuit.branches if b.letter == "C" for n in (b.n1, b.n2)}
    first = circuit.branches[0].element
    words, prefix = words_of(first), effort(first)
    for node in circuit.nodes:
        if node == GROUND:
            continue
        name = free_name([f"{prefix}_{node}", f"e_{node}"], taken)
        taken.add(name)
        net.node[node] = symbols.signal(name)
        net.dynamic.add(name)
        loc = next(b.element.loc for b in circuit.branches if node in (b.n1, b.n2))
        unknowns.append(
            Unknown(
                name,
                "electrical",
                what_of(first, "node voltage"),
                f"node {node}",
                loc,
                f"{words['effort']} of node {node} (from {_REFERENCE.get(prefix, 'ground')})",
                inertial=node in capacitive,
            )
        )
    branch_unknowns: list[tuple[Branch, Unknown]] = []
    for branch in circuit.branches:
        made = _unknown(branch, taken)
        if made is not None:
            taken.add(made.name)
            net.symbol[branch.index] = symbols.signal(made.name)
            net.dynamic.add(made.name)
            branch_unknowns.append((branch, made))
    residuals: dict[str, sympy.Expr] = {}
    balances: list[Balance] = []
    for unknown in unknowns:
        node = unknown.origin.removeprefix("node ")
        forces = []
        for branch in circuit.branches:
            if node in (branch.n1, branch.n2) and branch.letter != "N":
                sign = 1 if branch.n1 == node else -1
                forces.append(
                    Force(
                        unknown.name,
                        sign * net.current(branch),
                        _label(branch),
                        branch.element.kind,
                    )
                )
        residuals[unknown.name] = sympy.Add(*(f.value for f in forces))
        balances.append(
            Balance(
                unknown.name,
                unknown.origin,
                f"{words['kcl'][0].upper() + words['kcl'][1:]} at {unknown.origin}: the "
                f"{words['flow']}s leaving sum to zero",
                tuple(forces),
                sympy.S.Zero,
                "current" if prefix == "v" else words["flow"],
            )
        )
    notes = []
    output_of = {b.element.name: u.name for b, u in branch_unknowns if b.letter == "O"}
    for branch in circuit.branches:
        letter = branch.letter
        if letter == "N":
            plus, minus = branch.n1, branch.n2
            residuals[output_of[branch.element.name]] = net.between(plus, minus)
            notes.append(
                f"op-amp {branch.element.name} is ideal: no current enters its inputs, and its "
                f"output current is whatever keeps the virtual short "
                f"{to_text(net.node[plus])} = {to_text(net.node[minus])}"
            )
        elif letter == "L":
            name = net.symbol[branch.index].name
            inertia = net.inductor_voltage(branch)
            across = (
                Force(name, net.node[branch.n1], f"node {branch.n1}", "node"),
                Force(name, -net.node[branch.n2], f"node {branch.n2}", "node"),
            )
            residuals[name] = inertia - sympy.Add(*(f.value for f in across))
            balances.append(
                Balance(
                    name,
                    f"inductor {branch.name}",
                    f"the law of inductor {branch.name}: its voltage is the difference of its "
                    "node voltages",
                    tuple(f for f in across if f.value != 0),
                    inertia,
                    "inductor voltage",
                )
            )
        elif branch.index in net.symbol:
            name = net.symbol[branch.index].name
            if letter in "MVE":
                value = net.fixed(branch)
                residuals[name] = net.voltage(branch) - value
                notes.append(
                    f"{_label(branch)} fixes its {words['effort']} "
                    f"{to_text(net.voltage(branch))} = {to_text(value)}; its {words['flow']} "
                    f"{name} follows from {'KCL' if prefix == 'v' else words['kcl']}"
                )
            elif letter in "CR":
                variable = CHARGE if letter == "C" else CURRENT
                law = branch.element.law.xreplace({variable: net.symbol[branch.index]})  # type: ignore[attr-defined]
                residuals[name] = law - net.voltage(branch)
                notes.append(
                    f"{branch.element.label} is given by its voltage: {to_text(law)} = "
                    f"{to_text(net.voltage(branch))}"
                )
    # A resistor's law v = R(i) is linear in its node voltage, KCL at that node in its
    # current: each writes the other's unknown.
    for branch, unknown in branch_unknowns:
        if branch.letter == "R":
            node = branch.n2 if branch.n2 != GROUND else branch.n1
            voltage = net.node[node].name
            residuals[voltage], residuals[unknown.name] = (
                residuals[unknown.name],
                residuals[voltage],
            )
    # Source currents first: each is eliminated by KCL at its node, which leaves the source's
    # voltage to fix that node; then the nodes, then the inductor currents.
    extra = [u for _, u in branch_unknowns if not u.inertial]
    stored = [u for _, u in branch_unknowns if u.inertial]
    ordered = [*extra, *unknowns, *stored]
    armature = {
        b.name: net.symbol[b.index] for b in circuit.of("LM") if isinstance(b.element, ARMATURES)
    }
    return CircuitPart(
        tuple(ordered),
        tuple(residuals[u.name] for u in ordered),
        tuple(balances),
        (),
        (),
        quantities(circuit, net),
        armature,
        tuple(notes),
    )


def _unknown(branch: Branch, taken: set[str]) -> Unknown | None:
    letter, element, name = branch.letter, branch.element, branch.name
    if letter == "L":
        prefix, what, stored = flow(element), "inductor current", True
    elif letter == "C" and has_law(branch):
        prefix, what, stored = "q", "capacitor charge", True
    elif letter == "R" and has_law(branch) and not by_voltage(branch):
        prefix, what, stored = "i", "resistor current", False
    elif letter in "VEO":
        prefix, what, stored = flow(element), "source current", False
    elif letter == "M":
        prefix, what, stored = "i", "armature current", False
    else:
        return None
    origin = _origin(branch)
    what = what_of(element, what)
    chosen = free_name([f"{prefix}_{name}", f"{prefix}_{name}_x"], taken)
    description = DESCRIBE.get(what, f"{what} of {{}} (algebraic)").format(origin)
    return Unknown(chosen, "electrical", what, origin, element.loc, description, stored)


_REFERENCE = {"T": "the ambient", "h": "the open surface"}


def _origin(branch: Branch) -> str:
    element = branch.element
    if isinstance(element, (Opamp, Transformer)):
        return _label(branch)
    return f"{element.type_name.replace('_', ' ')} {element.name}"


def _label(branch: Branch) -> str:
    element = branch.element
    if isinstance(element, Opamp):
        return f"op-amp {element.name} output"
    if isinstance(element, Transformer):
        side = "primary" if branch.name == element.name else "secondary"
        return f"transformer {element.name} {side}"
    return element.label


def _check_grounded(circuit: Circuit) -> None:
    joined = UnionFind()
    for branch in circuit.branches:
        joined.union(branch.n1, branch.n2)
    for branch in circuit.branches:
        if GROUND not in circuit.nodes or joined.find(branch.n1) != joined.find(GROUND):
            raise SpecError(
                f"node voltages are measured from 'ground', but {branch.name} is not "
                "connected to ground; name one node of each part of the circuit 'ground'",
                branch.element.loc,
            )


def quantities(circuit: Circuit, net: NodeCircuit) -> dict[str, sympy.Expr]:
    values: dict[str, sympy.Expr] = {}
    for branch in circuit.branches:
        element, name = branch.element, branch.name
        if branch.letter == "N":
            continue
        if isinstance(element, (Opamp, Transformer)):
            if name == element.name:
                values[f"i_{name}"] = net.current(branch)
            continue
        values[f"{effort(element)}_{name}"] = net.voltage(branch)
        values[f"{flow(element)}_{name}"] = net.current(branch)
        if isinstance(element, Solenoid):
            values[f"f_{name}"] = element.force(values[f"i_{name}"])
        if isinstance(element, DcMotor):
            values[f"tau_{name}"] = element.Kt * values[f"i_{name}"]
        if branch.letter == "C" and flow(element) == "i":
            values[f"q_{name}"] = (
                net.symbol[branch.index] if has_law(branch) else element.C * values[f"v_{name}"]  # type: ignore[attr-defined]
            )
    prefix = effort(circuit.branches[0].element)
    for node, value in net.node.items():
        if node != GROUND:
            values.setdefault(f"{prefix}_{node}", value)
    return values
