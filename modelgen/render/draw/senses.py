"""The positive senses of a circuit's variables, as a schematic shows them: each loop charge's
circulation as a curved arrow inside its loop, named (the loops, their senses and their names
are the ones the loop method writes KVL around: ``laws.circuit``), and in node variables each
node's voltage named at its node, ground the reference.

``marks`` draws them.
"""

from __future__ import annotations

from dataclasses import dataclass

from modelgen.errors import SpecError
from modelgen.expr.namespace import RESERVED
from modelgen.laws.circuit.graph import Loop, circuit_of, fundamental_loops, normal_tree

# The drawing shows exactly the loops and senses the derivation writes: the loop method's own
# binding of declared charges to loops and its orientation of each, and its split of the
# coordinates into the circuit's and the bodies'.
from modelgen.laws.circuit.loops import _bind, _orient
from modelgen.laws.circuit.part import free_name
from modelgen.laws.circuit.variables import NEW_VARIABLES, with_default_variables
from modelgen.laws.circuit.words import effort
from modelgen.laws.kirchhoff import _split
from modelgen.spec.model import Coordinate, Spec


@dataclass(frozen=True)
class LoopSense:
    """A loop charge: its name, the branches of its loop in walking order (+1 where the walk
    runs a branch n1 -> n2), and +1 when the charge's positive sense is the walk's."""

    name: str
    walk: tuple[tuple[str, int], ...]
    sense: int
    coordinate: Coordinate | None


def loop_senses(spec: Spec) -> list[LoopSense]:
    """The loop charges of a circuit written by the loop method ([] in any other variables, or
    when the circuit is one the derivation refuses: its error is derive's to give)."""
    spec = with_default_variables(spec)
    if spec.variables in NEW_VARIABLES or (spec.method or "loop") != "loop":
        return []
    try:
        circuit = circuit_of(spec)
        if circuit is None:
            return []
        loops = [
            loop
            for loop in fundamental_loops(circuit, normal_tree(circuit))
            if loop.link.letter != "I"  # a current source's loop carries a known current
        ]
        electrical, _mechanical = _split(spec)
        bound = _bind(loops, electrical)
    except SpecError:
        return []
    declared_rates = {c.velocity for c in spec.coordinates if c.velocity}
    nodes = {n for n, e in spec.namespace.entries.items() if e.kind == "node voltage"}
    taken = (set(spec.namespace.names()) | set(RESERVED)) - declared_rates - nodes
    taken |= {c.name for c in electrical}
    senses = []
    for number, loop in enumerate(loops, start=1):
        coordinate = bound.get(loop.number)
        renumbered = Loop(number, loop.link, loop.branches)
        oriented = _orient(renumbered, coordinate)
        if coordinate is not None:
            name = coordinate.name
        else:
            name = free_name([f"q{number}", f"q_loop{number}"], taken)
        taken.add(name)
        walk = tuple((branch.name, sign) for branch, sign in loop.branches)
        sense = 1 if oriented.branches[0][1] == loop.branches[0][1] else -1
        senses.append(LoopSense(name, walk, sense, coordinate))
    return senses


def node_effort(spec: Spec) -> str:
    """The prefix of the node variables (v, T, h) when the circuit is written in them (node
    voltages, or the node method's flux linkages, whose rates they are), else ''."""
    spec = with_default_variables(spec)
    if spec.variables == "node" or (spec.variables not in NEW_VARIABLES and spec.method == "node"):
        first = next((e for e in spec.elements if hasattr(e, "letter")), None)
        return effort(first) if first is not None else "v"
    return ""


def caption_sense(coordinate: Coordinate | None) -> int:
    """+1 (counterclockwise) or -1 (clockwise) when a loop charge's ``positive:`` caption says
    which, else 0."""
    if coordinate is None:
        return 0
    words = coordinate.positive.lower().replace("-", "").replace(" ", "")
    if any(word in words for word in ("counterclockwise", "anticlockwise", "ccw")):
        return 1
    if "clockwise" in words or words.startswith("cw"):
        return -1
    return 0
