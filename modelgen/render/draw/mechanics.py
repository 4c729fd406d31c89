"""The layout of 1-D mechanical systems: bodies along one axis from the ground, as the
lecture's Fig. 2 draws them.

Bodies are placed by their distance from an anchor (the ground, or a prescribed motion such as
the road under a tire): a chain is one row, bodies the same distance out are stacked across the
axis (a tree, a ladder). Elements between two bodies are drawn between their facing sides,
several between the same pair side by side. A system whose coordinates move up or down, or that
carries a weight, is drawn vertically: hanging from a ceiling when it has a weight and is held
by the ground, standing on its anchor otherwise (the quarter car on the road). Rotation is drawn
with discs seen face-on, torsional springs as coils, and curved arrows for the angle and the
torques, in their declared senses.
"""

from __future__ import annotations

import math

from modelgen.elements.base import Element
from modelgen.render.draw import shapes
from modelgen.render.draw.loads import LoadArrows
from modelgen.render.draw.placement import BLOCK, DISC, FAR_WALL, PARALLEL, Link, is_rotational
from modelgen.render.draw.scene import Pen, Piece, Point, Text, words
from modelgen.spec.model import Coordinate


class MechanicalLayout(LoadArrows):
    """Draws the bodies, anchors, links and loads of a ``Placement``."""

    def draw(self) -> Pen:
        groups: dict[tuple[str, str], list[Link]] = {}
        for link in self.links:
            key = tuple(sorted((link.first, link.second)))
            groups.setdefault(key, []).append(link)  # type: ignore[arg-type]
        for name, place in self.places.items():
            if name in self.coordinates:
                self._body(self.coordinates[name], place)
        self._anchors()
        for group in groups.values():
            for index, link in enumerate(group):
                self._link(link, index, len(group))
        for coordinate in self.coordinates.values():
            self._loads(coordinate)
        return self.pen

    def _rotational(self, name: str) -> bool:
        coordinate = self.coordinates.get(name)
        return coordinate is not None and is_rotational(coordinate)

    def _body(self, coordinate: Coordinate, place: Point) -> None:
        inertia = self.namer.short(coordinate.inertia, coordinate.body or coordinate.name)
        if is_rotational(coordinate):
            shapes.circle(self.pen, place, DISC)
            shapes.dot(self.pen, place)
            if coordinate.inertia is not None:  # a massless gear is named by its angle alone
                self.pen.text((place[0], place[1] - 0.12), [inertia], "north")
            self._angle_arrow(coordinate, place)
            return
        if coordinate.inertia is None:  # a massless point: a dot, named by its arrow
            shapes.dot(self.pen, place)
            self._position_arrow(coordinate, place, 0.1)
            return
        shapes.block(self.pen, place, BLOCK, BLOCK)
        self.pen.text(place, [inertia])
        self._position_arrow(coordinate, place)

    def _position_arrow(
        self, coordinate: Coordinate, place: Point, half: float = BLOCK / 2
    ) -> None:
        """The coordinate's positive sense: an arrow from a tick beside the body (above it, or
        on its left when the system is vertical), with the coordinate's name."""
        sense = self.world_sense(coordinate)
        x, y = place
        label = [self.namer.name(coordinate.name)]
        if self.vertical:
            side = x - half - 0.45
            self.pen.line((side - 0.2, y), (side + 0.2, y), width=0.8)
            shapes.arrow(self.pen, (side, y), (side, y + sense * 0.9), width=0.8)
            self.pen.text((side - 0.15, y + sense * 0.6), label, "east")
        else:
            top = y + half + 0.4
            self.pen.line((x - 0.45, top - 0.2), (x - 0.45, top + 0.2), width=0.8)
            shapes.arrow(self.pen, (x - 0.45, top), (x - 0.45 + sense * 0.9, top), width=0.8)
            self.pen.text((x - 0.45 + sense * 0.45, top + 0.1), label, "south")

    def _angle_arrow(self, coordinate: Coordinate, place: Point) -> None:
        """The angle's curved arrow over its disc, or under it when a link leaves the disc
        upwards (a gear to a disc stacked above) and none downwards."""
        sense = self.world_sense(coordinate)
        ends = [self.places[n] for n in self._neighbours(coordinate.name) if n in self.places]
        up = any(y > place[1] + 0.5 and abs(x - place[0]) < 0.5 for x, y in ends)
        down = any(y < place[1] - 0.5 and abs(x - place[0]) < 0.5 for x, y in ends)
        low = 35.0 if not up or down else 235.0
        start, end = (low, low + 90.0) if sense > 0 else (low + 90.0, low)
        shapes.curved_arrow(self.pen, place, DISC + 0.3, start, end)
        label = [self.namer.name(coordinate.name)]
        if low < 180.0:
            self.pen.text((place[0] + 0.2, place[1] + DISC + 0.45), label, "south west")
        else:
            self.pen.text((place[0] + 0.2, place[1] - DISC - 0.45), label, "north west")

    def _anchors(self) -> None:
        for name, place in self.places.items():
            if name in self.coordinates:
                continue
            attached = [self.places[n] for n in self._neighbours(name) if n in self.places]
            if name.startswith("pulley "):
                self._pulley(name, place, attached)
                continue
            acrosses = [p[0] if self.vertical else p[1] for p in attached] or [0.0]
            low, high = min(acrosses) - 1.0, max(acrosses) + 1.0
            x, y = place
            if self.vertical:
                start, end = (low, y), (high, y)
            else:
                start, end = (x, low), (x, high)
            if name in ("ground", FAR_WALL):
                # Hatched on the side away from the bodies: the wall runs left to right or
                # upwards, and hatch's side +1 is its left, -1 its right.
                side = (-1.0 if self.vertical else 1.0) * (-1.0 if name == FAR_WALL else 1.0)
                shapes.hatch(self.pen, start, end, side * self.frame.sign)
            else:
                self._moving_anchor(name, start, end)

    def _moving_anchor(self, name: str, start: Point, end: Point) -> None:
        """A prescribed motion (a road, a shaker table): a plate with its displacement arrow."""
        self.pen.line(start, end, width=2.4)
        if self.vertical:
            x, y = end
            shapes.arrow(
                self.pen,
                (x + 0.3, y - 0.45 * self.frame.sign),
                (x + 0.3, y + 0.45 * self.frame.sign),
                width=0.8,
            )
            self.pen.text((x + 0.45, y), [self.namer.name(name)], "west")
        else:
            x, y = end
            shapes.arrow(self.pen, (x - 0.45, y - 0.35), (x + 0.45, y - 0.35), width=0.8)
            self.pen.text((x, y - 0.5), [self.namer.name(name)], "north")
        self.pen.notes.append(f"'{name}' prescribes the motion of an end: drawn as a moving plate")

    def _pulley(self, name: str, place: Point, attached: list[Point]) -> None:
        xs = [p[0] for p in attached] or [-0.9, 0.9]
        radius = max(0.5, (max(xs) - min(xs)) / 2)
        centre = ((max(xs) + min(xs)) / 2, place[1])
        shapes.circle(self.pen, centre, radius)
        shapes.dot(self.pen, centre)
        ceiling = centre[1] + radius + 0.8
        self.pen.line(centre, (centre[0], ceiling))
        shapes.hatch(self.pen, (centre[0] - 1.0, ceiling), (centre[0] + 1.0, ceiling), 1.0)
        pulley = next(link.element for link in self.links if link.element.kind == "pulley")
        inertia = getattr(pulley, "inertia", None)
        if inertia is not None:
            self.pen.text(
                (centre[0] + 0.15, centre[1] - 0.1), [self.namer.expr(inertia)], "north west"
            )

    def face(self, name: str, towards: Point) -> Point:
        """The point of a node's outline facing ``towards``, along the axis or across it."""
        x, y = self.places[name]
        dx, dy = towards[0] - x, towards[1] - y
        if name not in self.coordinates:
            return (x, y)
        coordinate = self.coordinates[name]
        half = (
            DISC
            if is_rotational(coordinate)
            else (BLOCK / 2 if coordinate.inertia is not None else 0.0)
        )
        # A block's branches to bodies off its axis (a tree) leave from its face towards each,
        # not all from the middle, so that two branches never cross at the face.
        spread = BLOCK / 5 if half == BLOCK / 2 and not is_rotational(coordinate) else 0.0
        if abs(dx) >= abs(dy):
            return (x + half * (1 if dx > 0 else -1), y + max(-spread, min(spread, dy)))
        return (x + max(-spread, min(spread, dx)), y + half * (1 if dy > 0 else -1))

    def _link(self, link: Link, index: int, count: int) -> None:
        if link.element.kind == "pulley":
            top = self.places[f"pulley {self.links.index(link)}"][1]
            for name in (link.first, link.second):
                x, y = self.places[name]
                self.pen.line((x, y + BLOCK / 2), (x, top))
            return
        first, second = self.places[link.first], self.places[link.second]
        offset = (index - (count - 1) / 2) * PARALLEL
        # Anchors are lines: the element meets them straight, at the other end's height.
        if self._anchor(link.first):
            first = self._on_anchor(first, second)
        if self._anchor(link.second):
            second = self._on_anchor(second, first)
        start, end = self.face(link.first, second), self.face(link.second, first)
        if self._anchor(link.first):
            start = first
        if self._anchor(link.second):
            end = second
        along_x = abs(end[0] - start[0]) >= abs(end[1] - start[1])
        shift = (0.0, -offset) if along_x else (offset, 0.0)
        start = (start[0] + shift[0], start[1] + shift[1])
        end = (end[0] + shift[0], end[1] + shift[1])
        self._symbol(link, start, end)
        if link.element.kind in ("rigid_link",):  # the bar says what it is
            return
        # The label goes on the outer side of its element: above (left) of the upper (left)
        # one of a pair, below (right) of the lower (right) one.
        outer = -1 if offset > 0 else 1
        middle = ((start[0] + end[0]) / 2, (start[1] + end[1]) / 2)
        label = self._fitting(link.element, math.dist(start, end) if along_x else 99.0)
        reach = 0.55 if link.element.kind == "gear" else 0.3  # clear of the gear wheels
        if count >= 3 and offset == 0:  # between its neighbours: beside its lead, past the symbol
            length = abs(end[0] - start[0]) + abs(end[1] - start[1])
            past = min(length / 2 - 0.1, 0.75)
            if along_x:
                self.pen.text((middle[0] + past, middle[1] + 0.05), [label], "south west")
            else:
                self.pen.text((middle[0] + 0.08, middle[1] + past), [label], "west")
            return
        rise, run = end[1] - start[1], end[0] - start[0]
        if abs(rise) > 0.05 and abs(run) > 0.05:  # slanted (a tree's branch)
            self._slanted_label(link, start, end, label, outer, reach, along_x)
        elif along_x:
            place = (middle[0], middle[1] + reach * outer)
            self.pen.text(place, [label], "south" if outer > 0 else "north")
        else:
            place = (middle[0] - (reach + 0.05) * outer, middle[1])
            self.pen.text(place, [label], "east" if outer > 0 else "west")

    def _slanted_label(
        self,
        link: Link,
        start: Point,
        end: Point,
        label: Piece,
        outer: int,
        reach: float,
        along_x: bool,
    ) -> None:
        """A slanted element's label: square to it, clear of its teeth, on its outer side (up
        of a branch along x, left of one along y), past the middle away from the body the
        branches leave (the end with more links), where neighbouring branches are apart."""
        run, rise = end[0] - start[0], end[1] - start[1]
        length = math.hypot(run, rise)
        side = outer if (run if along_x else rise) > 0 else -outer
        normal = (-rise / length * side, run / length * side)
        ahead = 0.3 if self._degree(link.first) >= self._degree(link.second) else -0.3
        clear = reach + 0.2
        place = (
            start[0] + run / 2 + normal[0] * clear + run / length * ahead,
            start[1] + rise / 2 + normal[1] * clear + rise / length * ahead,
        )
        across = ("west" if normal[0] > 0 else "east") if abs(normal[0]) > 0.3 else ""
        upright = ("south" if normal[1] > 0 else "north") if abs(normal[1]) > 0.3 else ""
        self.pen.text(place, [label], f"{upright} {across}".strip())

    def _degree(self, name: str) -> int:
        return sum(1 for link in self.links if name in (link.first, link.second))

    def _on_anchor(self, anchor: Point, other: Point) -> Point:
        if self.vertical:
            return (other[0], anchor[1])
        return (anchor[0], other[1])

    def _symbol(self, link: Link, start: Point, end: Point) -> None:
        kind = link.element.kind
        rotational = self._rotational(link.first) or self._rotational(link.second)
        if kind == "spring":
            (shapes.coil if rotational else shapes.zigzag)(self.pen, start, end)
        elif kind == "damper":
            shapes.dashpot(self.pen, start, end)
        elif kind == "coulomb_friction":
            shapes.friction_pad(self.pen, start, end)
        elif kind == "inerter":
            shapes.inerter(self.pen, start, end)
        elif kind == "gear":
            middle = ((start[0] + end[0]) / 2, (start[1] + end[1]) / 2)
            length = max(0.4, abs(end[0] - start[0]) + abs(end[1] - start[1]))
            radius = min(0.45, length / 4)
            along = ((end[0] - start[0]) / length, (end[1] - start[1]) / length)
            for sign in (-1, 1):
                centre = (
                    middle[0] + sign * radius * along[0],
                    middle[1] + sign * radius * along[1],
                )
                shapes.circle(self.pen, centre, radius)
            self.pen.line(
                start, (middle[0] - 2 * radius * along[0], middle[1] - 2 * radius * along[1])
            )
            self.pen.line(
                (middle[0] + 2 * radius * along[0], middle[1] + 2 * radius * along[1]), end
            )
        else:  # a rigid link, lever, rack and pinion: a bar
            shapes.rigid(self.pen, start, end)

    def _fitting(self, element: Element, room: float) -> Piece:
        """The element's label, or, when its words are wider than the element drawn along x
        (over a body beside it), its law written out when that is short."""
        label = self._label(element)
        law = getattr(element, "law", None)
        if label.math or law is None or Text((0, 0), (label,)).width() <= room + 0.2:
            return label
        written = self.namer.short(law, "")
        return written if written.text else label

    def _label(self, element: Element) -> Piece:
        for field_name in ("k", "b", "F0", "ratio", "arm", "radius"):
            value = getattr(element, field_name, None)
            if value is not None and field_name in {f.name for f in element.fields}:
                piece = self.namer.short(value, element.type_name.replace("_", " "))
                if element.kind == "gear":
                    return Piece(f"gear {piece.text}", f"\\mathrm{{gear}}\\ {piece.latex}", True)
                return piece
        text = getattr(element, "label", "") or element.type_name.replace("_", " ")
        return words(text)
