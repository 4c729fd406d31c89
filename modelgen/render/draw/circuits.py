"""The layout of circuits (and of fluid and thermal networks, drawn with the same symbols: an
effort source as a voltage source, a flow source as a current source, a capacitance as a
capacitor, a resistance as a resistor; a tank as an open vessel, an orifice as a valve).

Nodes other than ground sit on a top rail, in the order a walk from the first source meets
them; ground is the bottom rail. An element to ground hangs from its node down to the ground
rail (several side by side); an element between neighbouring nodes lies on the top rail, and
one between the same nodes again, or between nodes further apart, on a lane above it. An op-amp
sits between its inverting input's node and its output's node, with its output wired up to
the rail; a transformer or a mutual inductance puts its two coils side by side with the core
between them.
"""

from __future__ import annotations

from modelgen.elements.base import Element
from modelgen.elements.controlled import Opamp
from modelgen.elements.electrical import CircuitElement
from modelgen.elements.magnetic import MutualInductance, Transformer
from modelgen.render.draw import shapes
from modelgen.render.draw.circuit_parts import BOTTOM, GROUND, OPAMP, RAIL, CircuitParts, Slot
from modelgen.render.draw.labels import Namer
from modelgen.render.draw.scene import Pen, Piece, Point, Text, words
from modelgen.spec.model import Spec

SLOT = 1.5  # between elements hanging from one node
GAP = 2.8  # between nodes joined by an element on the rail
COUPLED = 1.3  # between the two coils of a transformer
LANE = 1.2  # between the lanes above the rail


class CircuitLayout(CircuitParts):
    def __init__(self, spec: Spec, namer: Namer) -> None:
        self.spec = spec
        self.namer = namer
        self.pen = Pen()
        self.branches = [
            e
            for e in spec.elements
            if isinstance(e, CircuitElement) and not isinstance(e, Opamp | Transformer)
        ]
        self.opamps = [e for e in spec.elements if isinstance(e, Opamp)]
        self.transformers = [e for e in spec.elements if isinstance(e, Transformer)]
        self.mutuals = [e for e in spec.elements if isinstance(e, MutualInductance)]
        self.order = self._order()
        self.coupled_pairs = self._coupled_pairs()
        self.x: dict[str, float] = {}
        self.slots: dict[str, list[Slot]] = {}
        self.coupling_points: dict[str, Point] = {}  # a motor's or solenoid's symbol centre
        self.wires: dict[str, list[Point]] = {}  # each branch as drawn, from n1 to n2
        self._columns()

    # -- order and columns ----------------------------------------------------------------

    def _links(self) -> list[tuple[str, str, str]]:
        """(node, node, why) for everything that joins two non-ground nodes."""
        links = []
        for element in self.branches:
            a, b = element.between
            if GROUND not in (a, b):
                links.append((a, b, "series"))
        for opamp in self.opamps:
            for node in opamp.inputs:
                links.append((node, opamp.output[0], "opamp"))
        for transformer in self.transformers:
            links.append((_top(transformer.primary), _top(transformer.secondary), "coupled"))
        for a, b in self._mutual_nodes():
            links.append((a, b, "coupled"))
        return [(a, b, why) for a, b, why in links if GROUND not in (a, b) and a != b]

    def _mutual_nodes(self) -> list[tuple[str, str]]:
        by_name = {e.name: e for e in self.branches}
        pairs = []
        for mutual in self.mutuals:
            inductors = [by_name[n] for n in mutual.inductors if n in by_name]
            if len(inductors) == 2:
                pairs.append((_top(inductors[0].between), _top(inductors[1].between)))
        return pairs

    def _order(self) -> list[str]:
        nodes: list[str] = []
        for element in self.spec.elements:
            for name in _nodes_of(element):
                if name != GROUND and name not in nodes:
                    nodes.append(name)
        sources = [e for e in self.branches if e.letter in "VI"]
        start = [n for e in sources for n in e.between if n != GROUND][:1] or nodes[:1]
        order: list[str] = []
        links = self._links()
        for root in [*start, *nodes]:
            if root in order:
                continue
            queue = [root]
            order.append(root)
            while queue:
                here = queue.pop(0)
                for a, b, _ in links:
                    for there in (b,) if a == here else (a,) if b == here else ():
                        if there not in order:
                            order.append(there)
                            queue.append(there)
        return order

    def _coupled_pairs(self) -> list[tuple[Element, Element, Piece]]:
        """(first coil, second coil, label) of each transformer and mutual inductance."""
        pairs: list[tuple[Element, Element, Piece]] = []
        by_name = {e.name: e for e in self.branches}
        for mutual in self.mutuals:
            coils = [by_name[n] for n in mutual.inductors if n in by_name]
            if len(coils) == 2:
                value = getattr(mutual, "M", None) or mutual.k
                pairs.append((coils[0], coils[1], self.namer.short(value, mutual.name)))
        return pairs

    def _columns(self) -> None:
        hanging: dict[str, list[Element]] = {node: [] for node in self.order}
        # Coils are named uniquely in a spec (the loader checks): their names say which is which.
        first_coils = {getattr(pair[0], "name", "") for pair in self.coupled_pairs}
        second_coils = {getattr(pair[1], "name", "") for pair in self.coupled_pairs}
        for element in self.branches:
            a, b = element.between
            if GROUND in (a, b) and a != b:
                node = b if a == GROUND else a
                hanging[node].append(element)
        for transformer in self.transformers:  # its coils face each other across the core
            hanging[_top(transformer.primary)].append(transformer)
            hanging[_top(transformer.secondary)].insert(0, transformer)
        for elements in hanging.values():
            # A mutual pair's coils face each other too: the first last, the second first.
            elements.sort(key=lambda e: _named(e, first_coils) - _named(e, second_coils))
        x = 0.0
        links = self._links()
        for index, node in enumerate(self.order):
            if index:
                previous = self.order[index - 1]
                why = {w for a, b, w in links if {a, b} == {previous, node}}
                gap = GAP
                if "opamp" in why:
                    gap = OPAMP + 1.6
                elif why == {"coupled"}:
                    gap = COUPLED
                x += gap
            self.x[node] = x
            self.slots[node] = [
                Slot(element, x + k * SLOT, upwards=bool(_named(element, second_coils)))
                for k, element in enumerate(hanging[node])
            ]
            x += max(0, len(hanging[node]) - 1) * SLOT

    # -- drawing --------------------------------------------------------------------------

    def draw(self) -> Pen:
        low, high = 0.0, 0.0
        for node in self.order:
            left, right = self.x[node], self.right(node)
            if right > left:
                self.pen.line((left, RAIL), (right, RAIL))
            self.pen.text((left - 0.08, RAIL + 0.12), [words(node)], "south east", 0.7, True)
            high = max(high, right)
        grounded = [s.x for slots in self.slots.values() for s in slots]
        grounded += list(self._opamp_grounds())
        if grounded:
            low, high = min(grounded), max(grounded)
            self.pen.line((low, BOTTOM), (high, BOTTOM))
            shapes.ground_symbol(self.pen, (low, BOTTOM))
        for slots in self.slots.values():
            for slot in slots:
                self._hanging(slot)
        self._series()
        for a, b, label in self.coupled_pairs:
            self._core(a, b, label)
        for opamp in self.opamps:
            self._opamp(opamp)
        for node in self.order:
            self._dots(node)
        from modelgen.render.draw.marks import element_senses, loop_arrows, node_voltages

        ground = (low, BOTTOM) if grounded else None
        node_voltages(self.spec, self.pen, self.namer, self.x, RAIL, ground)
        element_senses(self.spec, self.pen, self.namer, self.wires)
        loop_arrows(self.spec, self.pen, self.namer, self.wires)
        return self.pen

    def _hanging(self, slot: Slot) -> None:
        element = slot.element
        top, bottom = (slot.x, RAIL), (slot.x, BOTTOM)
        if isinstance(element, Transformer):
            first = _top(element.primary) == self._node_at(slot)
            if first:
                shapes.inductor(self.pen, top, bottom)
            else:
                shapes.inductor(self.pen, bottom, top)
            if first:
                self._core_bars(slot.x + COUPLED / 2, self.namer.short(element.n, element.name))
            winding = element.primary if first else element.secondary
            self._polarity(slot.x, winding[0], -1 if first else 1)
            return
        _a, b = element.between  # type: ignore[attr-defined]
        start, end = (top, bottom) if b == GROUND else (bottom, top)
        self.wires[getattr(element, "name", "")] = [start, end]
        if slot.upwards:
            start, end = bottom, top
        self._symbol(element, start, end)
        middle = (RAIL + BOTTOM) / 2
        reach = 0.6 if element.kind in ("tank", "voltage_source", "current_source") else 0.45
        if element.kind == "dc_motor":  # the circle says M; its shaft leaves on the right
            return
        if element.kind == "solenoid":  # under the plunger's pull, clear of the loop
            self.pen.text((slot.x + 0.35, middle - 0.3), [self._label(element)], "north west")
        elif any(pair[0] is element for pair in self.coupled_pairs):
            # The core is on its right.
            self.pen.text((slot.x - reach, middle), [self._label(element)], "east")
        else:
            self.pen.text((slot.x + reach, middle), [self._label(element)], "west")

    def _node_at(self, slot: Slot) -> str:
        return next(node for node, slots in self.slots.items() if slot in slots)

    def _symbol(self, element: Element, start: Point, end: Point) -> None:
        kind, letter = element.kind, getattr(element, "letter", "")
        if kind == "tank":
            shapes.tank(self.pen, start, end)
        elif kind == "orifice":
            shapes.valve(self.pen, start, end)
        elif kind == "dc_motor":
            shapes.motor(self.pen, start, end)
            self.coupling_points[element.name] = ((start[0] + end[0]) / 2, (start[1] + end[1]) / 2)  # type: ignore[attr-defined]
        elif kind == "solenoid":
            shapes.inductor(self.pen, start, end)
            self.coupling_points[element.name] = ((start[0] + end[0]) / 2, (start[1] + end[1]) / 2)  # type: ignore[attr-defined]
        elif letter == "R":
            shapes.resistor(self.pen, start, end)
        elif letter == "L":
            shapes.inductor(self.pen, start, end)
        elif letter == "C":
            shapes.capacitor(self.pen, start, end)
        elif letter == "V":
            shapes.voltage_source(self.pen, start, end)
        elif letter == "I":
            shapes.current_source(self.pen, start, end)
        else:  # a controlled source: a diamond
            shapes.diamond(self.pen, start, end)

    def label_width(self, element: Element) -> float:
        return Text((0.0, 0.0), (self._label(element),)).width()

    def _label(self, element: Element) -> Piece:
        name = getattr(element, "name", "") or element.kind
        for field_name in ("R", "L", "C", "value", "gain"):
            if field_name in {f.name for f in element.fields}:
                value = getattr(element, field_name, None)
                if value is not None:
                    return self.namer.short(value, name)
        return words(name)

    def _series(self) -> None:
        lanes: list[list[tuple[float, float]]] = [[]]
        for element in self.branches:
            a, b = element.between
            if GROUND in (a, b) or a == b:
                continue
            ia, ib = self.order.index(a), self.order.index(b)
            (left, right) = (a, b) if ia < ib else (b, a)
            x0, x1 = self.right(left), self.x[right]
            lane = 0 if abs(ia - ib) == 1 else 1
            while True:
                while len(lanes) <= lane:
                    lanes.append([])
                if all(x1 <= s or x0 >= e for s, e in lanes[lane]):
                    break
                lane += 1
            lanes[lane].append((x0, x1))
            y = RAIL + lane * LANE
            if lane:
                self.pen.line((x0, RAIL), (x0, y))
                self.pen.line((x1, RAIL), (x1, y))
            start, end = ((x0, y), (x1, y)) if left == a else ((x1, y), (x0, y))
            wire = [(x0, RAIL), (x0, y), (x1, y), (x1, RAIL)]
            self.wires[element.name] = wire if left == a else wire[::-1]
            self._symbol(element, start, end)
            self.pen.text(((x0 + x1) / 2, y + 0.4), [self._label(element)], "south")

    def _dots(self, node: str) -> None:
        """A dot where three or more wires meet on the node's rail: at the node, and where a
        lane's lead comes down onto it (a T or a crossing that is a junction)."""
        dotted = (
            {self.x[node]} if len(self.slots.get(node) or []) + self._degree(node) >= 3 else set()
        )
        left, right = self.x[node], self.right(node)
        feet = {round(p[0], 6) for wire in self.wires.values() for p in (wire[0], wire[-1])}
        for foot in sorted(feet):
            if not left - 1e-6 <= foot <= right + 1e-6 or foot in dotted:
                continue
            wires = sum(
                1
                for wire in self.wires.values()
                for p in (wire[0], wire[-1])
                if abs(p[1] - RAIL) < 1e-6 and abs(p[0] - foot) < 1e-6
            )
            rails = (foot > left + 1e-6) + (foot < right - 1e-6)
            if wires + rails >= 3 and abs(foot - self.x[node]) > 1e-6:
                dotted.add(foot)
        for x in sorted(dotted):
            shapes.dot(self.pen, (x, RAIL))

    def _degree(self, node: str) -> int:
        return sum(1 for a, b, _ in self._links() if node in (a, b))


def _named(element: Element, names: set[str]) -> int:
    """1 when ``element`` is a coil named in ``names`` (a transformer never is)."""
    return int(isinstance(element, CircuitElement) and element.name in names)


def _top(pair: tuple[str, str]) -> str:
    return pair[1] if pair[0] == GROUND else pair[0]


def _nodes_of(element: Element) -> list[str]:
    if isinstance(element, Opamp):
        return [*element.inputs, *element.output]
    if isinstance(element, Transformer):
        return [*element.primary, *element.secondary]
    if isinstance(element, CircuitElement):
        return list(element.between)
    return []
