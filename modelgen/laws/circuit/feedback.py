"""An ideal op-amp needs feedback: its virtual short v+ = v- is held by its output only when the
output acts on its inputs through the circuit. Without such a path the equations leave the output
undetermined; the op-amp is then named as the cause, not the node or resistor it leaves free."""

from __future__ import annotations

from collections import deque

from modelgen.elements.controlled import ControlledSource, Opamp
from modelgen.elements.electrical import CircuitElement
from modelgen.errors import SpecError
from modelgen.laws.circuit.graph import GROUND, Branch, Circuit, UnionFind
from modelgen.laws.circuit.network import Coupling, sensed_branch


def refuse_open_loop(circuit: Circuit, couplings: list[Coupling]) -> None:
    """An error at the first ideal op-amp whose output reaches neither of its inputs through
    nodes that no source holds (ground, and what independent voltage sources fix from it)."""
    held = _held(circuit)
    for element in dict.fromkeys(b.element for b in circuit.branches if b.letter == "O"):
        assert isinstance(element, Opamp)
        out = element.output[0]
        plus, minus = element.inputs
        targets = {plus, minus} - held
        if out in held or out in targets:
            continue
        reached = _reach(out, _links(circuit, couplings, element), held)
        if not targets & reached:
            raise SpecError(element.without_feedback(), element.loc)


def _held(circuit: Circuit) -> set[str]:
    """Ground and the nodes independent voltage sources (and motors) fix from it."""
    joined = UnionFind()
    for branch in circuit.of("VM"):
        joined.union(branch.n1, branch.n2)
    root = joined.find(GROUND)
    return {node for node in (*circuit.nodes, GROUND) if joined.find(node) == root}


def _links(circuit: Circuit, couplings: list[Coupling], skipped: Opamp) -> dict[str, set[str]]:
    """Which nodes act on which: each element joins all its terminals (a controlled source its
    sensed nodes too, a transformer both windings, an op-amp its inputs and output); a current
    source acts on no voltage, and the op-amp under test is left out."""
    groups: dict[int, set[str]] = {}
    elements: dict[int, CircuitElement] = {}
    for branch in circuit.branches:
        if branch.element is skipped or branch.letter == "I":
            continue
        key = id(branch.element)
        elements[key] = branch.element
        groups.setdefault(key, set()).update((branch.n1, branch.n2))
        if isinstance(branch.element, ControlledSource):
            groups[key].update(_sensed(circuit, branch))
    for coupling in couplings:
        groups[id(coupling)] = {
            coupling.first.n1,
            coupling.first.n2,
            coupling.second.n1,
            coupling.second.n2,
        }
    links: dict[str, set[str]] = {}
    for nodes in groups.values():
        for node in nodes:
            links.setdefault(node, set()).update(nodes - {node})
    return links


def _sensed(circuit: Circuit, branch: Branch) -> tuple[str, ...]:
    element = branch.element
    assert isinstance(element, ControlledSource)
    if element.sensed == "voltage":
        return tuple(element.sense)
    sensed = sensed_branch(circuit, branch)
    return (sensed.n1, sensed.n2)


def _reach(start: str, links: dict[str, set[str]], held: set[str]) -> set[str]:
    """The nodes reached from ``start`` without passing through a held node."""
    seen = {start}
    queue = deque([start])
    while queue:
        node = queue.popleft()
        for neighbour in sorted(links.get(node, ())):
            if neighbour not in seen:
                seen.add(neighbour)
                if neighbour not in held:
                    queue.append(neighbour)
    return seen
