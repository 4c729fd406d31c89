"""A sketch of bodies in the plane (a cart and pendulum, a crane, a ball on a beam), drawn at
a sample configuration: every angle at 0.5 rad, every translation at 1, each parameter at its
value (or 1).

Each body hangs from the point whose position, subtracted from its own, leaves the fewest
coordinates (a pendulum's bob from its cart; the second bob from the first): a rod when only
angles remain (a constant length), a spring when a sprung length remains, nothing when the body
slides along it (a ball on a beam). Angles are marked from where they are zero to where the
sketch puts them, so the arc's arrow shows the positive sense. What the sketch cannot place is
listed beneath it.
"""

from __future__ import annotations

import math

import sympy
from sympy.core.function import AppliedUndef

from modelgen.elements.mechanical import Load
from modelgen.elements.planar import PointForce
from modelgen.render.draw import shapes
from modelgen.render.draw.labels import Namer
from modelgen.render.draw.scene import Pen, Point, Text, words
from modelgen.spec.model import Body, Spec

ANGLE = 0.5
SIZE = 3.2  # the sketch's largest distance, in drawing units


class PlanarSketch:
    def __init__(self, spec: Spec, namer: Namer) -> None:
        self.spec = spec
        self.namer = namer
        self.pen = Pen()
        self.angles = {
            c.name
            for c in spec.coordinates
            if (c.direction is not None and c.direction.rotational) or c.domain == "rotational"
        }
        self.coordinates = {c.name for c in spec.coordinates}
        self.values = {p.name: p.value for p in spec.parameters if p.value is not None}
        self.scale = 1.0
        self.drawn: set[int] = set()  # the elements drawn, by their place in the spec
        self.joints: dict[str, Point] = {}  # where each angle is measured from
        # The directions (degrees) of what leaves each joint: bars, zero lines, angle arcs.
        self.spokes: dict[Point, list[float]] = {}

    def number(self, expr: sympy.Expr, zero: str = "") -> float:
        """The value of ``expr`` at the sample configuration (``zero``: that coordinate at 0)."""
        table: dict[sympy.Basic, float] = {}
        for atom in expr.atoms(AppliedUndef):
            table[atom] = float(self.values.get(type(atom).__name__) or 1.0)
        for symbol in expr.free_symbols:
            name = getattr(symbol, "name", "")
            if name in self.angles:
                table[symbol] = 0.0 if name == zero else ANGLE
            elif name in self.coordinates:  # a translation at 1: a ball out along its beam
                table[symbol] = 0.0 if name == zero else 1.0
            else:
                table[symbol] = float(self.values.get(name) or 1.0)
        return float(expr.xreplace(table))

    def where(self, body: Body, zero: str = "") -> Point:
        x, y = (self.number(part, zero) for part in body.position)
        return (x * self.scale, y * self.scale)

    def draw(self) -> Pen:
        bodies = self.spec.bodies
        reach = max([math.hypot(*self.where(body)) for body in bodies] + [1e-9])
        self.scale = SIZE / reach if reach > 1e-6 else 1.0
        parents = [self._parent(body, bodies[:index]) for index, body in enumerate(bodies)]
        for body, (parent, remaining) in zip(bodies, parents):
            start = self.where(parent) if parent is not None else (0.0, 0.0)
            end = self.where(body)
            # An angle the parent already turns by (a second link's q1) is marked there.
            own = remaining - (self._moved_by(parent) if parent is not None else set())
            joint = self._joint(body, own)
            link = joint is not None
            tip = end  # a link's far end, once drawn
            if remaining and remaining <= self.angles:
                if joint is not None:  # a link: a bar from its joint to the next or its end
                    start = joint
                    children = [
                        self._joint(b, r - self._moved_by(body))
                        for b, (p, r) in zip(bodies, parents)
                        if p is body
                    ]
                    ends = [c for c in children if c is not None]
                    tip = ends[0] if ends else (2 * end[0] - start[0], 2 * end[1] - start[1])
                    self.pen.line(start, tip, width=3.0)
                    self._spoke(start, tip)
                    self._spoke(tip, start)
                    shapes.circle(self.pen, end, 0.1, fill="gray")
                    if parent is not None:
                        shapes.circle(self.pen, start, 0.08, fill="white")
                else:
                    self.pen.line(start, end, width=1.6)
                    self._spoke(start, end)
                    self._spoke(end, start)
                if parent is None:
                    self._pivot(end)
                for angle in sorted(own):
                    self._angle(body, parent, angle, joint)
            elif remaining and self._sprung(remaining):
                shapes.zigzag(self.pen, start, end, body=min(1.6, math.dist(start, end) * 0.6))
                if parent is None:
                    self._pivot(end)
                for angle in sorted(own & self.angles):
                    self._angle(body, parent, angle)
            if link:
                self._link_label(body, start, tip)
                continue
            self._body(body, remaining - self.angles if not self._sprung(remaining) else set())
        self._loads()
        if self.spec.gravity is not None:
            _left, _bottom, right, top = self.pen.scene().bounds(0.0)
            shapes.arrow(self.pen, (right + 0.6, top), (right + 0.6, top - 1.0))
            self.pen.text(
                (right + 0.75, top - 0.5), [self.namer.expr(self.spec.gravity.value)], "west"
            )
        self._rest()
        self.pen.notes.append("bodies in the plane: a sketch at a sample configuration")
        return self.pen

    def _parent(self, body: Body, earlier: tuple[Body, ...]) -> tuple[Body | None, set[str]]:
        best: tuple[int, Body | None, set[str]] = (10**6, None, set())
        for candidate in (None, *earlier):
            if candidate is None:
                difference = body.position
            else:
                difference = tuple(
                    sympy.expand(a - b) for a, b in zip(body.position, candidate.position)
                )
            names = {getattr(s, "name", "") for d in difference for s in d.free_symbols}
            remaining = names & self.coordinates
            if len(remaining) <= best[0]:
                best = (len(remaining), candidate, remaining)
        return best[1], best[2]

    def _moved_by(self, body: Body) -> set[str]:
        """The coordinates a body's position and angle depend on."""
        parts = (*body.position, body.angle)
        return {getattr(s, "name", "") for p in parts for s in p.free_symbols} & self.coordinates

    def _joint(self, body: Body, own: set[str]) -> Point | None:
        """Where a rigid link turns about when its own angle changes (an arm's joint), or None
        for what is not such a link (a point mass on a rod, a beam pivoted at its centre): the
        centre moves square to the arm r at the angle's rate, dc/dq = (dφ/dq) k × r."""
        if body.inertia == 0 or body.angle == 0 or len(own) != 1 or not own <= self.angles:
            return None
        (name,) = own
        found = [s for s in body.angle.free_symbols if getattr(s, "name", "") == name]
        if not found:
            return None
        turn = self.number(sympy.diff(body.angle, found[0]))
        if abs(turn) < 1e-9:
            return None
        vx, vy = (self.number(sympy.diff(part, found[0])) * self.scale for part in body.position)
        x, y = self.where(body)
        joint = (x - vy / turn, y + vx / turn)
        return joint if math.dist(joint, (x, y)) > 1e-6 else None

    def _link_label(self, body: Body, joint: Point, tip: Point) -> None:
        """The link's mass beside the middle of its bar, on the side farther from the labels
        already drawn (its joints carry the angles and torques)."""
        run, rise = tip[0] - joint[0], tip[1] - joint[1]
        length = math.hypot(run, rise)
        middle = ((joint[0] + tip[0]) / 2, (joint[1] + tip[1]) / 2)
        labels = [shape.at for shape in self.pen.shapes if isinstance(shape, Text)]

        def room(normal: Point) -> float:
            spot = (middle[0] + 0.5 * normal[0], middle[1] + 0.5 * normal[1])
            return min((math.dist(spot, other) for other in labels), default=math.inf)

        normal = max(((-rise / length, run / length), (rise / length, -run / length)), key=room)
        spot = (middle[0] + 0.3 * normal[0], middle[1] + 0.3 * normal[1])
        across = "west" if normal[0] >= 0 else "east"
        upright = "south" if normal[1] > 0.3 else ("north" if normal[1] < -0.3 else "")
        self.pen.text(spot, [self.namer.short(body.mass, body.name)], f"{upright} {across}".strip())

    def _sprung(self, remaining: set[str]) -> bool:
        for element in self.spec.elements:
            ends = getattr(element, "between", ())
            if element.kind == "spring" and any(getattr(e, "name", "") in remaining for e in ends):
                self.drawn.add(self.spec.elements.index(element))
                return True
        return False

    def _pivot(self, child: Point) -> None:
        shapes.circle(self.pen, (0.0, 0.0), 0.08, fill="white")
        if child[1] < 0:  # hanging: a ceiling above the pivot
            self.pen.line((0.0, 0.0), (0.0, 0.5))
            shapes.hatch(self.pen, (-0.7, 0.5), (0.7, 0.5), 1.0)
            self._spoke((0.0, 0.0), (0.0, 0.5))
        else:
            self.pen.polygon([(0.0, 0.0), (-0.3, -0.45), (0.3, -0.45)])
            shapes.hatch(self.pen, (0.6, -0.45), (-0.6, -0.45), 1.0)
            self._spoke((0.0, 0.0), (-0.3, -0.45))
            self._spoke((0.0, 0.0), (0.3, -0.45))

    def _spoke(self, joint: Point, towards: Point) -> None:
        key = (round(joint[0], 6), round(joint[1], 6))
        angle = math.degrees(math.atan2(towards[1] - joint[1], towards[0] - joint[0]))
        self.spokes.setdefault(key, []).append(angle % 360.0)

    def _free_sector(self, joint: Point) -> float:
        """The middle (degrees) of the widest opening between what leaves ``joint``."""
        taken = sorted(self.spokes.get((round(joint[0], 6), round(joint[1], 6)), []))
        if not taken:
            return 245.0
        gaps = [(b - a, a) for a, b in zip(taken, [*taken[1:], taken[0] + 360.0])]
        width, low = max(gaps)
        return (low + width / 2) % 360.0

    def _angle(
        self, body: Body, parent: Body | None, angle: str, joint: Point | None = None
    ) -> None:
        origin = joint or (self.where(parent) if parent is not None else (0.0, 0.0))
        now, zero = self.where(body), self.where(body, zero=angle)
        start = math.degrees(math.atan2(zero[1] - origin[1], zero[0] - origin[0]))
        end = math.degrees(math.atan2(now[1] - origin[1], now[0] - origin[0]))
        if end - start > 180:
            end -= 360
        elif start - end > 180:
            end += 360
        self.pen.line(
            origin,
            (
                origin[0] + 1.2 * math.cos(math.radians(start)),
                origin[1] + 1.2 * math.sin(math.radians(start)),
            ),
            dashed=True,
            width=0.6,
        )
        shapes.curved_arrow(self.pen, origin, 1.0, start, end)
        self.joints.setdefault(angle, origin)
        steps = max(1, int(abs(end - start) / 10))
        for step in range(steps + 1):  # the zero line and the arc leave the joint too
            turn = math.radians(start + (end - start) * step / steps)
            self._spoke(origin, (origin[0] + math.cos(turn), origin[1] + math.sin(turn)))
        middle = math.radians((start + end) / 2)
        spot = (origin[0] + 1.3 * math.cos(middle), origin[1] + 1.3 * math.sin(middle))
        self.pen.text(spot, [self.namer.name(angle)])

    def _body(self, body: Body, sliding: set[str]) -> None:
        """A cart, a beam, a ball or a bob; ``sliding``: the translations it moves along its
        parent by (the ball's r on the beam)."""
        place = self.where(body)
        names = {getattr(s, "name", "") for d in body.position for s in d.free_symbols}
        moving = names & self.coordinates
        label = [self.namer.short(body.mass, body.name)]
        if moving and not moving & self.angles and body.angle == 0:  # a cart on the ground
            x, y = place
            shapes.block(self.pen, place, 1.5, 0.8)
            for dx in (-0.45, 0.45):
                shapes.circle(self.pen, (x + dx, y - 0.55), 0.15)
            shapes.hatch(self.pen, (x + 2.2, y - 0.7), (x - 2.2, y - 0.7), 1.0)
            self.pen.text(place, label)
            # Under the ground line, clear of a rod standing up from the cart; above the cart
            # when a load hangs below it (a crane).
            hanging = any(self.where(other)[1] < y for other in self.spec.bodies)
            for name in sorted(moving):
                low = y + 0.65 if hanging else y - 1.3
                self.pen.line((x - 0.5, low - 0.2), (x - 0.5, low + 0.2), width=0.8)
                shapes.arrow(self.pen, (x - 0.5, low), (x + 0.4, low), width=0.8)
                self.pen.text((x + 0.5, low), [self.namer.name(name)], "west")
            return
        if body.angle != 0 and body.inertia != 0 and not moving - self.angles:  # a beam
            angle = self.number(body.angle)
            along = (math.cos(angle), math.sin(angle))
            half = SIZE * 1.1
            self.pen.line(
                (place[0] - half * along[0], place[1] - half * along[1]),
                (place[0] + half * along[0], place[1] + half * along[1]),
                width=3.0,
            )
            self._pivot((0.0, 1.0))
            self.pen.text(
                (place[0] - half * along[0], place[1] - half * along[1] + 0.2), label, "south"
            )
            return
        radius = 0.3 if body.inertia != 0 else 0.2
        shapes.circle(self.pen, place, radius, fill="none" if body.inertia != 0 else "gray")
        self.pen.text((place[0] + radius + 0.1, place[1] + radius), label, "south west")
        for name in sorted(sliding):
            self.pen.text(
                (place[0] + radius + 0.1, place[1] - radius),
                [words("along "), self.namer.name(name)],
                "north west",
                0.75,
                True,
            )

    def _loads(self) -> None:
        for element in self.spec.elements:
            if isinstance(element, PointForce) and element.at.body:
                body = next((b for b in self.spec.bodies if b.name == element.at.body), None)
                if body is None:
                    continue
                dx, dy = (self.number(part) for part in element.direction)
                length = math.hypot(dx, dy) or 1.0
                x, y = self.where(body)
                start = (x - 2.0 * dx / length, y - 2.0 * dy / length)
                shapes.arrow(
                    self.pen, start, (x - 0.8 * dx / length, y - 0.8 * dy / length), width=1.2
                )
                self.pen.text(
                    (start[0] - 0.1, start[1]), [self.namer.short(element.value, "F")], "east"
                )
                self.drawn.add(self.spec.elements.index(element))
            elif isinstance(element, Load):
                body = next(
                    (
                        b
                        for b in self.spec.bodies
                        if element.on in {getattr(s, "name", "") for s in b.angle.free_symbols}
                    ),
                    None,
                )
                place = self.where(body) if body is not None else (0.0, 0.0)
                sense = -1 if element.direction == "negative" else 1
                label = [self.namer.short(element.value, "τ")]
                self.drawn.add(self.spec.elements.index(element))
                if element.on not in self.joints:
                    low, high = (200.0, 290.0) if sense > 0 else (290.0, 200.0)
                    shapes.curved_arrow(self.pen, place, 0.6, low, high)
                    self.pen.text((place[0] - 0.55, place[1] - 0.6), label, "north east")
                    continue
                # A joint's torque acts there, in the widest opening between its bars.
                place = self.joints[element.on]
                middle = self._free_sector(place)
                low, high = middle - 40.0, middle + 40.0
                shapes.curved_arrow(
                    self.pen, place, 0.6, *((low, high) if sense > 0 else (high, low))
                )
                self._spoke(
                    place,
                    (
                        place[0] + math.cos(math.radians(low)),
                        place[1] + math.sin(math.radians(low)),
                    ),
                )
                self._spoke(
                    place,
                    (
                        place[0] + math.cos(math.radians(high)),
                        place[1] + math.sin(math.radians(high)),
                    ),
                )
                out = (math.cos(math.radians(middle)), math.sin(math.radians(middle)))
                across = "east" if out[0] < -0.3 else ("west" if out[0] > 0.3 else "")
                upright = "north" if out[1] < -0.3 else ("south" if out[1] > 0.3 else "")
                spot = (place[0] + 0.75 * out[0], place[1] + 0.75 * out[1])
                self.pen.text(spot, label, f"{upright} {across}".strip() or "center")

    def _rest(self) -> None:
        rest = [e for i, e in enumerate(self.spec.elements) if i not in self.drawn]
        if not rest:
            return
        left, bottom, _right, _top = self.pen.scene().bounds(0.0)
        for index, element in enumerate(rest):
            text = getattr(element, "label", "") or element.type_name.replace("_", " ")
            self.pen.text(
                (left, bottom - 0.4 - 0.4 * index),
                [words(f"also: {text}")],
                "north west",
                0.75,
                True,
            )


def planar_drawing(spec: Spec, namer: Namer) -> Pen:
    return PlanarSketch(spec, namer).draw()
