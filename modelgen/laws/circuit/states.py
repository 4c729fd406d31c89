"""The element variables (``variables: element``): capacitor voltages and inductor currents, the
textbook's state choice, written by the normal tree.

Each tree capacitor gives KCL over its fundamental cutset (C v_C' is the sum of the link
currents through it); each link inductor gives KVL around its fundamental loop (L i_L' is the
sum of the tree voltages around it). A tree resistor adds its voltage as an unknown fixed by
its cutset (eliminated later); so do controlled sources and op-amp outputs. A capacitor out of
the tree (a loop of capacitors) and an inductor in it (a cutset of inductors) carry no state:
their currents and voltages are derivatives of the others', and the order drops.
"""

from __future__ import annotations

import sympy

from modelgen.elements.base import Force
from modelgen.elements.controlled import Opamp
from modelgen.elements.coupling import DcMotor
from modelgen.elements.fluid import Orifice
from modelgen.elements.magnetic import Solenoid, Transformer
from modelgen.errors import SpecError
from modelgen.expr import symbols
from modelgen.expr.printer import to_text
from modelgen.laws.circuit.graph import GROUND, Branch, Circuit, Loop, Tree
from modelgen.laws.circuit.network import Coupling, by_voltage, has_law
from modelgen.laws.circuit.part import CircuitPart, free_name
from modelgen.laws.circuit.system import Unknown
from modelgen.laws.circuit.tree_circuit import CURRENT, TreeCircuit
from modelgen.laws.circuit.words import effort, flow, what_of, words_of
from modelgen.laws.derivation import Balance

WHAT = {
    "v": "capacitor voltage",
    "q": "capacitor charge",
    "i": "inductor current",
}


DESCRIBE = {
    "capacitor voltage": "voltage across {}",
    "capacitor charge": "charge of {}",
    "inductor current": "current through {}",
    "temperature": "temperature of {}",
    "level": "level in {}",
    "pipe flow": "flow through {}",
    "node head": "head at {} (from the open surface)",
    "node temperature": "temperature of {} (from the ambient)",
}


def element_part(
    circuit: Circuit,
    tree: Tree,
    loops: list[Loop],
    couplings: list[Coupling],
    signals: set[str],
    taken: set[str],
) -> CircuitPart:
    net = TreeCircuit(circuit, tree, loops, couplings, signals)
    taken = set(taken)
    states: list[Unknown] = []
    algebraic: list[Unknown] = []
    for branch in circuit.branches:
        made = _unknown(branch, net.in_tree(branch), taken)
        if made is None:
            continue
        unknown, stored = made
        taken.add(unknown.name)
        net.symbol[branch.index] = symbols.signal(unknown.name)
        net.dynamic.add(unknown.name)
        (states if stored else algebraic).append(unknown)
    equation: dict[str, sympy.Expr] = {}
    balances: list[Balance] = []
    notes: list[str] = []
    output_of = {
        b.element.name: net.symbol[b.index].name for b in circuit.branches if b.letter == "O"
    }
    for branch in circuit.branches:
        owner = _owner(branch, net, output_of)
        if owner is None:
            continue
        if branch.letter in "EFMV" and not (branch.letter == "V" and net.in_tree(branch)):
            value = net.fixed(branch)
            own = net.voltage(branch) if branch.letter in "EMV" else net.current(branch)
            equation[owner] = own - value
            notes.append(_constraint_note(branch, own, value))
            continue
        balance = _balance(branch, owner, net)
        equation[owner] = balance.inertia_term - sympy.Add(*(f.value for f in balance.forces))
        balances.append(balance)
    # capacitor voltages first, then inductor currents, as textbooks list them
    states.sort(key=lambda u: u.what in (WHAT["i"], "pipe flow"))
    unknowns = [*states, *algebraic]
    missing = [u for u in unknowns if u.name not in equation]
    if missing:
        raise SpecError(
            f"nothing fixes the {missing[0].what} {missing[0].name} ({missing[0].origin}): "
            "an op-amp's output needs its inputs in the circuit",
            missing[0].loc,
        )
    armature = {b.name: net.current(b) for b in circuit.of("L") if isinstance(b.element, Solenoid)}
    armature.update({b.name: net.current(b) for b in circuit.of("M")})
    return CircuitPart(
        tuple(unknowns),
        tuple(equation[u.name] for u in unknowns),
        tuple(balances),
        (),
        (),
        quantities(circuit, net),
        armature,
        tuple(notes),
    )


def _unknown(branch: Branch, in_tree: bool, taken: set[str]) -> tuple[Unknown, bool] | None:
    """The unknown a branch adds (and whether it stores energy), or None."""
    letter, element, name = branch.letter, branch.element, branch.name
    # a link whose current is a function of its voltage is read directly (as an orifice)
    law = has_law(branch) and (in_tree or not by_voltage(branch))
    if letter == "C" and in_tree:
        prefix, what, stored = ("q", "capacitor charge", True) if law else ("v", WHAT["v"], True)
        prefix = prefix if law else effort(element)
    elif letter == "C" and law:
        raise SpecError(
            f"capacitor {name} is given by a law v = f(q) and closes a loop of capacitors "
            "and voltage sources: its charge is not independent and its law cannot be "
            "inverted; give it a capacitance C",
            element.loc,
        )
    elif letter == "L" and not in_tree:
        prefix, what, stored = flow(element), WHAT["i"], True
    elif letter == "R" and in_tree and isinstance(element, Orifice):
        raise SpecError(
            f"orifice {name} is the only path to its node: give the node a tank (or a "
            "source) so that its head is a state",
            element.loc,
        )
    elif letter == "R" and (in_tree or law):
        prefix, what, stored = (
            ("i", "resistor current", False)
            if law
            else (effort(element), "resistor voltage", False)
        )
    elif letter in "EO" and in_tree:
        prefix, what, stored = "v", "source voltage", False
    elif letter in "EFOV" and not in_tree:
        prefix, what, stored = flow(element), "source current", False
    elif letter in "IF" and in_tree:
        raise SpecError(
            f"{element.label} lies on a cutset of current sources only: KCL fixes its "
            "current twice; connect a resistor across it",
            element.loc,
        )
    elif letter == "M" and not in_tree:
        prefix, what, stored = "i", "armature current", False
    else:
        return None
    if isinstance(element, Opamp) and letter in "EO":
        origin = f"the output of op-amp {element.name}"
    elif isinstance(element, Transformer):
        side = "primary" if name == element.name else "secondary"
        origin = f"the {side} of transformer {element.name}"
    else:
        origin = f"{element.type_name.replace('_', ' ')} {element.name}"
    chosen = free_name([f"{prefix}_{name}", f"{prefix}_{name}_x"], taken)
    what = what_of(element, what)
    description = DESCRIBE.get(what, f"{what} of {{}} (algebraic)").format(origin)
    return Unknown(chosen, "electrical", what, origin, element.loc, description, stored), stored


def _owner(branch: Branch, net: TreeCircuit, output_of: dict[str, str]) -> str | None:
    """The unknown whose equation this branch writes."""
    letter = branch.letter
    if letter == "N":
        return output_of.get(branch.element.name)
    if branch.index in net.symbol and letter != "O":
        return net.symbol[branch.index].name
    return None


def _balance(branch: Branch, owner: str, net: TreeCircuit) -> Balance:
    element = branch.element
    words = words_of(element)
    kcl, flows = words["kcl"][0].upper() + words["kcl"][1:], words["flow"]
    if net.in_tree(branch):
        forces = tuple(
            Force(owner, s * net.current(link), _label(link), link.element.kind)
            for link, s in sorted(net.cutset.get(branch.index, []), key=lambda x: x[0].index)
        )
        unknown = net.symbol.get(branch.index)
        if branch.letter == "C":
            rate = net.ddt(unknown)
            inertia = rate if has_law(branch) else element.C * rate  # type: ignore[attr-defined]
            law = (
                f"{kcl} over the cutset of {words['C']} {branch.name}: its {flows} is the "
                f"sum of the link {flows}s through it"
            )
        elif branch.letter == "N":
            inertia = sympy.S.Zero
            law = (
                f"op-amp {element.name} draws no input current: Kirchhoff's current law "
                "over the cutset of its inputs"
            )
        else:
            if has_law(branch):
                inertia = unknown
            elif by_voltage(branch):
                inertia = element.flow_of(unknown)  # type: ignore[attr-defined]
            else:
                inertia = unknown / element.R  # type: ignore[attr-defined]
            law = (
                f"{kcl} over the cutset of {words['R']} {branch.name}: its {flows} is the "
                f"sum of the link {flows}s through it"
            )
        place = f"inputs of {element.name}" if branch.letter == "N" else branch.name
        return Balance(owner, f"cutset of {place}", law, forces, inertia, f"cutset {flows}")
    loop = net.loop_of[branch.index]
    forces = tuple(
        Force(owner, -s * net.voltage(b), _label(b), b.element.kind)
        for b, s in sorted(loop.branches[1:], key=lambda x: x[0].index)
    )
    if branch.letter == "L":
        inertia = net.inductor_voltage(branch)
        law = (
            f"Kirchhoff's voltage law around the loop of inductor {branch.name} "
            f"({loop.names()}): its voltage is the sum of the tree voltages around it"
        )
    elif branch.letter == "N":
        inertia = sympy.S.Zero
        law = (
            f"op-amp {element.name}'s virtual short: Kirchhoff's voltage law around the "
            f"loop of its inputs ({loop.names()}) gives e(+) - e(-) = 0"
        )
    else:
        inertia = element.law.xreplace({CURRENT: net.symbol[branch.index]})  # type: ignore[attr-defined]
        law = (
            f"Kirchhoff's voltage law around the loop of resistor {branch.name} "
            f"({loop.names()}): its voltage R(i) is the sum of the tree voltages around it"
        )
    place = f"inputs of {element.name}" if branch.letter == "N" else branch.name
    return Balance(owner, f"loop of {place}", law, forces, inertia, "loop voltage")


def _label(branch: Branch) -> str:
    element = branch.element
    if branch.letter == "N":
        return f"op-amp {element.name} inputs"
    if branch.letter in "OE" and isinstance(element, Opamp):
        return f"op-amp {element.name} output"
    if isinstance(element, Transformer):
        side = "primary" if branch.name == element.name else "secondary"
        return f"transformer {element.name} {side}"
    return element.label


def _constraint_note(branch: Branch, own: sympy.Expr, value: sympy.Expr) -> str:
    what = "voltage" if branch.letter in "EMV" else "current"
    return f"{_label(branch)} fixes its {what}: {to_text(own)} = {to_text(value)}"


def quantities(circuit: Circuit, net: TreeCircuit) -> dict[str, sympy.Expr]:
    """v_X, i_X (q_X) of every element and v_<node> of every node joined to ground."""
    values: dict[str, sympy.Expr] = {}
    for branch in circuit.branches:
        element, name = branch.element, branch.name
        if branch.letter == "N":
            continue
        if isinstance(element, Opamp):
            values[f"i_{name}"] = net.current(branch)  # delivered into the output node
            continue
        if isinstance(element, Transformer):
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
            unknown = net.symbol.get(branch.index)
            if has_law(branch) and unknown is not None:
                values[f"q_{name}"] = unknown
            else:
                values[f"q_{name}"] = element.C * values[f"v_{name}"]  # type: ignore[attr-defined]
    if GROUND in circuit.nodes:
        prefix = effort(circuit.branches[0].element)
        for node in circuit.nodes:
            if node != GROUND and net.root(node) == net.root(GROUND):
                value = net.between(node, GROUND, "", circuit.branches[0])
                values.setdefault(f"{prefix}_{node}", value)
    return values
