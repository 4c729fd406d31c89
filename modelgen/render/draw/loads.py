"""Forces, weights and torques on the bodies of a 1-D mechanical layout, as labelled arrows in
their declared directions: a force on the body's free side along the axis (Fig. 2), or beside
it when both sides are taken; a torque as a curved arrow round its disc."""

from __future__ import annotations

import math

import sympy

from modelgen.elements.mechanical import Load, Weight
from modelgen.render.draw import shapes
from modelgen.render.draw.placement import BLOCK, DISC, Placement, is_rotational
from modelgen.render.draw.scene import Piece, Point, Text
from modelgen.spec.direction import read_direction
from modelgen.spec.model import Coordinate


class LoadArrows(Placement):
    # -- loads ----------------------------------------------------------------------------

    def _loads(self, coordinate: Coordinate) -> None:
        loads: list[tuple[int, Piece]] = []
        for element in self.spec.elements:
            if isinstance(element, Load) and element.on == coordinate.name:
                loads.append(
                    (
                        self._load_sense(coordinate, element.direction),
                        self.namer.short(element.value, element.label or "F"),
                    )
                )
            elif isinstance(element, Weight) and element.on == coordinate.name:
                mass = element.mass if element.mass is not None else coordinate.inertia
                # Gravity acts down, unless the spec says how it acts along the coordinate.
                sense = (
                    -1
                    if element.direction is None
                    else self._load_sense(coordinate, element.direction)
                )
                loads.append((sense, self._weight(mass, element.g)))
        place = self.places[coordinate.name]
        self._beside_labels: list[tuple[int, Piece]] = []  # the loads beside this body so far
        for index, (sense, label) in enumerate(loads):
            if is_rotational(coordinate):
                self._torque(place, sense, label, index)
            else:
                self._force(coordinate, place, sense, label, index, len(loads))

    def _weight(self, mass: sympy.Expr | None, g: sympy.Expr) -> Piece:
        """The weight as the textbook writes it, the mass before g: m₂ g, (m₁ + m₂) g."""
        gravity = self.namer.expr(g)
        if mass is None:
            return gravity
        body = self.namer.expr(mass)
        if isinstance(mass, sympy.Add):
            body = Piece(f"({body.text})", f"\\left({body.latex}\\right)", True)
        return Piece(f"{body.text} {gravity.text}", f"{body.latex} {gravity.latex}", True)

    def _load_sense(self, coordinate: Coordinate, direction: str | None) -> int:
        base = self.world_sense(coordinate)
        if direction in (None, "positive"):
            return base
        if direction == "negative":
            return -base
        word = read_direction(direction)
        return word.sense if word is not None else base

    def _torque(self, place: Point, sense: int, label: Piece, index: int) -> None:
        low = 215.0 + 100.0 * index
        start, end = (low, low + 80.0) if sense > 0 else (low + 80.0, low)
        shapes.curved_arrow(self.pen, place, DISC + 0.3, start, end)
        middle = math.radians(low + 40.0)
        spot = (
            place[0] + (DISC + 0.55) * math.cos(middle),
            place[1] + (DISC + 0.55) * math.sin(middle),
        )
        anchor = "north east" if math.cos(middle) < 0 else "north west"
        self.pen.text(spot, [label], anchor)

    def _force(
        self, coordinate: Coordinate, place: Point, sense: int, label: Piece, index: int, count: int
    ) -> None:
        """A force arrow on the body's free side along the axis (Fig. 2), else beside it."""
        x, y = place
        half = BLOCK / 2 if coordinate.inertia is not None else 0.1
        far = self.frame.sign
        free = not any(self._beyond(coordinate.name, link) for link in self.links)
        offset = (index - (count - 1) / 2) * 0.5
        length = 1.1
        if free:
            edge = half
            if self.vertical:
                base = (x + offset, y + far * edge)
                tip = (base[0], base[1] + far * length)
            else:
                base = (x + far * edge, y - offset)
                tip = (base[0] + far * length, base[1])
            start, end = (base, tip) if sense == far else (tip, base)
            shapes.arrow(self.pen, start, end, width=1.2)
            outer = tip
            if self.vertical:
                left = count > 1 and offset < 0
                spot = (outer[0] + (-0.12 if left else 0.12), outer[1])
                self.pen.text(spot, [label], "east" if left else "west")
            else:
                self.pen.text(
                    (outer[0] + 0.12 * far, outer[1]), [label], "west" if far > 0 else "east"
                )
            return
        if self.vertical:
            # Side by side on the body's right, each named at its tip (above an upward one,
            # below a downward one), as far apart as the names before it are wide.
            widths = [0.0, *(Text((0, 0), (piece,)).width() for _, piece in self._beside_labels)]
            side = x + half + 0.35 + sum(max(0.5, w + 0.15) for w in widths[1:])
            self._beside_labels.append((sense, label))
            start, end = (side, y - sense * length / 2), (side, y + sense * length / 2)
            shapes.arrow(self.pen, start, end, width=1.2)
            self.pen.text((side, end[1] + 0.08 * sense), [label], "south" if sense > 0 else "north")
        else:
            low = y - half - 0.35 - 0.45 * index
            start, end = (x - sense * length / 2, low), (x + sense * length / 2, low)
            shapes.arrow(self.pen, start, end, width=1.2)
            self.pen.text((end[0] + 0.1 * sense, low), [label], "west" if sense > 0 else "east")
