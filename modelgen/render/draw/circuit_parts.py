"""The parts of a schematic drawn once the columns are laid out (``circuits``): op-amps with
their inputs wired to the rail, the cores and polarity dots of coupled coils, and the junction
dots where three or more wires meet."""

from __future__ import annotations

from dataclasses import dataclass

from modelgen.elements.base import Element
from modelgen.elements.controlled import Opamp
from modelgen.elements.magnetic import MutualInductance
from modelgen.render.draw import shapes
from modelgen.render.draw.labels import Namer
from modelgen.render.draw.scene import Pen, Piece, Point

GROUND = "ground"
RAIL = 0.0
BOTTOM = -2.6  # the ground rail
OPAMP = 1.3  # an op-amp triangle's length


@dataclass(frozen=True)
class Slot:
    """Where an element hanging to ground is drawn: its node, x, and whether it is drawn
    upwards (the second coil of a coupled pair faces the first)."""

    element: Element
    x: float
    upwards: bool = False


class CircuitParts:
    """What ``CircuitLayout`` has laid out, as these parts use it."""

    pen: Pen
    namer: Namer
    x: dict[str, float]
    slots: dict[str, list[Slot]]
    mutuals: list[MutualInductance]
    wires: dict[str, list[Point]]
    opamps: list[Opamp]

    def right(self, node: str) -> float:
        """Where the node's rail ends: at its last element hanging to ground."""
        slots = self.slots.get(node) or []
        return max([self.x[node], *(s.x for s in slots)])

    def _core_bars(self, x: float, label: Piece) -> None:
        for dx in (-0.07, 0.07):
            self.pen.line((x + dx, RAIL - 0.55), (x + dx, BOTTOM + 0.55), width=1.2)
        self.pen.text((x, BOTTOM + 0.45), [label], "north")

    def _core(self, first: Element, second: Element, label: Piece) -> None:
        places = {id(s.element): s.x for slots in self.slots.values() for s in slots}
        if id(first) not in places or id(second) not in places:
            return
        self._core_bars((places[id(first)] + places[id(second)]) / 2, label)
        names = {getattr(first, "name", ""), getattr(second, "name", "")}
        mutual = next(m for m in self.mutuals if set(m.inductors) == names)
        ends = (first.between, second.between)  # type: ignore[attr-defined]
        opposite = mutual.dots == "opposite"
        self._polarity(places[id(first)], ends[0][0], -1)
        self._polarity(places[id(second)], ends[1][1] if opposite else ends[1][0], 1)

    def _polarity(self, x: float, node: str, side: int) -> None:
        """A coil's dot (the coupling's polarity), at its end on ``node``, on the side
        ``side`` (-1 left, +1 right) away from the core."""
        y = BOTTOM + 0.85 if node == GROUND else RAIL - 0.85
        shapes.circle(self.pen, (x + side * 0.28, y), 0.07, fill="black")

    def _opamp_grounds(self) -> list[float]:
        found = []
        for opamp in self.opamps:
            if GROUND in opamp.inputs:
                found.append(self._opamp_back(opamp) - 0.3)
        return found

    def _opamp_back(self, opamp: Opamp) -> float:
        out = opamp.output[0]
        return self.x.get(out, 0.0) - 0.3 - OPAMP

    def _opamp(self, opamp: Opamp) -> None:
        out = opamp.output[0]
        x_out = self.x.get(out, 0.0)
        y = (RAIL + BOTTOM) / 2
        tip = (x_out - 0.3, y)
        minus, plus = shapes.opamp(self.pen, tip, OPAMP)
        self.pen.line(tip, (x_out, y), (x_out, RAIL))
        self.pen.text((tip[0] - OPAMP / 2, y), [self.namer.name(opamp.name)], "center", 0.7)
        for node, stub in zip((opamp.inputs[1], opamp.inputs[0]), (minus, plus)):
            lead = (stub[0] - 0.3, stub[1])
            if node == GROUND:
                self.pen.line(stub, lead, (lead[0], BOTTOM))
            elif node == out:  # a follower: the output fed back over the triangle
                high = y + OPAMP * 0.55 + 0.3
                self.pen.line(stub, lead, (lead[0], high), (x_out, high))
                shapes.dot(self.pen, (x_out, high))
            else:  # into the rail between the node's last element and the op-amp
                x_node = self.right(node)
                if self.slots.get(node) and x_node < lead[0] - 0.3:
                    x_node = (x_node + lead[0]) / 2
                    self.pen.line((self.right(node), RAIL), (x_node, RAIL))
                    shapes.dot(self.pen, (self.right(node), RAIL))
                self.pen.line(stub, (x_node, stub[1]), (x_node, RAIL))
