"""The lecture's symbols, drawn along a line between two points: a spring's zig-zag, a
damper's dashpot, a torsional coil, circuit elements, sources; and a block, a disc, hatched
ground and arrows. Each helper adds paths to a ``Pen`` and returns the points others attach to.
"""

from __future__ import annotations

import math

from modelgen.render.draw.scene import Pen, Piece, Point, at, unit

HEAD = 0.22  # an arrowhead's length


def arrow(pen: Pen, start: Point, end: Point, width: float = 1.0) -> None:
    """A straight arrow from ``start`` to ``end`` (the head at ``end``)."""
    along, normal = unit(start, end)
    base = at(end, along, normal, -HEAD)
    pen.line(start, base, width=width)
    pen.polygon(
        [end, at(base, along, normal, 0, HEAD * 0.4), at(base, along, normal, 0, -HEAD * 0.4)],
        fill="black",
        width=0.6,
    )


def arc_points(center: Point, radius: float, start: float, end: float) -> list[Point]:
    """Points of a circular arc from angle ``start`` to ``end`` (degrees, either way round)."""
    steps = max(6, int(abs(end - start) / 8))
    return [
        (
            center[0] + radius * math.cos(math.radians(start + (end - start) * i / steps)),
            center[1] + radius * math.sin(math.radians(start + (end - start) * i / steps)),
        )
        for i in range(steps + 1)
    ]


def curved_arrow(
    pen: Pen, center: Point, radius: float, start: float, end: float, chord: bool = False
) -> None:
    """An arc with its head at angle ``end``: counterclockwise when end > start. The head
    points along the tangent at the tip, or with ``chord`` (a small arc, whose tangent would
    turn the head off it) from where the arc stops to the tip."""
    points = arc_points(center, radius, start, end)
    tip = points[-1]
    turn = math.radians(end) + (math.pi / 2 if end > start else -math.pi / 2)
    direction = (math.cos(turn), math.sin(turn))
    # The arc stops where the head starts.
    cut = max(1, round(HEAD / (math.radians(abs(end - start)) * radius / (len(points) - 1))))
    pen.line(*points[: len(points) - cut])
    if chord:
        along, _ = unit(points[len(points) - cut - 1], tip)
        direction = along
    base = (tip[0] - HEAD * direction[0], tip[1] - HEAD * direction[1])
    normal = (-direction[1], direction[0])
    pen.polygon(
        [
            tip,
            at(base, direction, normal, 0, HEAD * 0.4),
            at(base, direction, normal, 0, -HEAD * 0.4),
        ],
        fill="black",
        width=0.6,
    )


def _ends(pen: Pen, start: Point, end: Point, body: float) -> tuple[Point, Point, Point, Point]:
    """Leads from both ends to a symbol ``body`` long in the middle; returns the symbol's start,
    the unit vector, its normal and the symbol's end."""
    along, normal = unit(start, end)
    length = math.dist(start, end)
    lead = max(0.0, (length - body) / 2)
    first, last = at(start, along, normal, lead), at(start, along, normal, length - lead)
    pen.line(start, first)
    pen.line(last, end)
    return first, along, normal, last


def zigzag(pen: Pen, start: Point, end: Point, body: float = 1.2, teeth: int = 6) -> None:
    """A spring: leads and a zig-zag of ``teeth`` half-waves."""
    first, along, normal, last = _ends(pen, start, end, body)
    step = math.dist(first, last) / (2 * teeth)
    points = [first]
    for i in range(teeth):
        points.append(
            at(first, along, normal, (2 * i + 1) * step, 0.22 * (1 if i % 2 == 0 else -1))
        )
    points.append(last)
    pen.line(*points)


def coil(pen: Pen, start: Point, end: Point, body: float = 1.2, turns: int = 4) -> None:
    """A torsional spring: a helix seen from the side (loops along the shaft)."""
    first, along, normal, last = _ends(pen, start, end, body)
    length = math.dist(first, last)
    points = []
    count = turns * 16
    for i in range(count + 1):
        phase = 2 * math.pi * turns * i / count
        s = length * i / count + 0.12 * math.sin(phase)
        points.append(at(first, along, normal, s, 0.25 * -math.cos(phase) + 0.0))
    pen.line(first, *points[1:], last)


def dashpot(pen: Pen, start: Point, end: Point, body: float = 0.9) -> None:
    """A viscous damper: a cylinder open towards ``end`` and a piston from ``end``."""
    first, along, normal, last = _ends(pen, start, end, body)
    half = 0.22
    mouth = at(first, along, normal, body * 0.75)
    pen.line(at(mouth, along, normal, 0, half), at(first, along, normal, 0, half))
    pen.line(at(first, along, normal, 0, half), at(first, along, normal, 0, -half))
    pen.line(at(first, along, normal, 0, -half), at(mouth, along, normal, 0, -half))
    piston = at(first, along, normal, body * 0.4)
    pen.line(
        at(piston, along, normal, 0, half * 0.75),
        at(piston, along, normal, 0, -half * 0.75),
        width=1.6,
    )
    pen.line(piston, last)


def friction_pad(pen: Pen, start: Point, end: Point) -> None:
    """Coulomb friction: a pad pressed on a rough surface, drawn as a box with a hatched face."""
    first, along, normal, last = _ends(pen, start, end, 0.6)
    corners = [at(first, along, normal, 0, 0.2), at(last, along, normal, 0, 0.2)]
    corners += [at(last, along, normal, 0, -0.2), at(first, along, normal, 0, -0.2)]
    pen.polygon(corners, fill="gray")


def inerter(pen: Pen, start: Point, end: Point) -> None:
    """An inerter: a flywheel (a circle) in a cylinder, as in Smith's figure."""
    first, along, normal, last = _ends(pen, start, end, 0.9)
    middle = at(first, along, normal, 0.45)
    pen.polygon(
        [
            at(first, along, normal, 0, 0.2),
            at(last, along, normal, 0, 0.2),
            at(last, along, normal, 0, -0.2),
            at(first, along, normal, 0, -0.2),
        ]
    )
    circle(pen, middle, 0.14)


def rigid(pen: Pen, start: Point, end: Point) -> None:
    """A rigid link: a thick bar."""
    pen.line(start, end, width=2.4)


def circle(pen: Pen, center: Point, radius: float, fill: str = "none") -> None:
    from modelgen.render.draw.scene import Circle

    pen.add(Circle(center, radius, fill))


def block(pen: Pen, center: Point, width: float, height: float) -> None:
    x, y = center
    pen.polygon(
        [
            (x - width / 2, y - height / 2),
            (x + width / 2, y - height / 2),
            (x + width / 2, y + height / 2),
            (x - width / 2, y + height / 2),
        ],
        width=1.4,
    )


def hatch(pen: Pen, start: Point, end: Point, side: float = -1.0) -> None:
    """Ground: a line from ``start`` to ``end`` hatched on the side ``side`` (-1: right of the
    direction of travel, +1: left)."""
    along, normal = unit(start, end)
    pen.line(start, end, width=1.6)
    length = math.dist(start, end)
    count = max(2, int(length / 0.25))
    for i in range(count + 1):
        foot = at(start, along, normal, length * i / count)
        pen.line(foot, at(foot, along, normal, -0.18, 0.22 * side), width=0.6)


def resistor(pen: Pen, start: Point, end: Point) -> None:
    zigzag(pen, start, end, body=1.0, teeth=6)


def inductor(pen: Pen, start: Point, end: Point, humps: int = 4) -> None:
    """An inductor: humps on one side of the wire."""
    first, along, normal, last = _ends(pen, start, end, 1.0)
    radius = math.dist(first, last) / (2 * humps)
    points: list[Point] = []
    for i in range(humps):
        centre = at(first, along, normal, radius * (2 * i + 1))
        for k in range(13):
            angle = math.pi - math.pi * k / 12
            points.append(
                at(centre, along, normal, radius * math.cos(angle), radius * math.sin(angle))
            )
    pen.line(first, *points, last)


def capacitor(pen: Pen, start: Point, end: Point) -> None:
    first, along, normal, last = _ends(pen, start, end, 0.2)
    for plate in (first, last):
        pen.line(at(plate, along, normal, 0, 0.32), at(plate, along, normal, 0, -0.32), width=1.6)


def voltage_source(pen: Pen, start: Point, end: Point, signs: bool = True) -> None:
    """A voltage source, + at ``start`` (the first node of ``between``)."""
    first, along, normal, _last = _ends(pen, start, end, 0.8)
    middle = at(first, along, normal, 0.4)
    circle(pen, middle, 0.4)
    if signs:
        plus, minus = at(middle, along, normal, -0.2), at(middle, along, normal, 0.2)
        pen.line((plus[0] - 0.08, plus[1]), (plus[0] + 0.08, plus[1]), width=0.8)
        pen.line((plus[0], plus[1] - 0.08), (plus[0], plus[1] + 0.08), width=0.8)
        pen.line((minus[0] - 0.08, minus[1]), (minus[0] + 0.08, minus[1]), width=0.8)


def current_source(pen: Pen, start: Point, end: Point) -> None:
    """A current source driving current from ``start`` towards ``end`` through itself."""
    first, along, normal, _last = _ends(pen, start, end, 0.8)
    middle = at(first, along, normal, 0.4)
    circle(pen, middle, 0.4)
    arrow(pen, at(middle, along, normal, -0.25), at(middle, along, normal, 0.27), width=0.9)


def opamp(pen: Pen, tip: Point, size: float = 1.3) -> tuple[Point, Point]:
    """An op-amp triangle pointing right with its output at ``tip``; returns the (minus, plus)
    input points on its back."""
    x, y = tip
    back = x - size
    pen.polygon([(back, y + size * 0.55), (back, y - size * 0.55), tip], width=1.3)
    minus, plus = (back, y + size * 0.28), (back, y - size * 0.28)
    pen.line((back + 0.1, minus[1]), (back + 0.26, minus[1]), width=0.8)
    pen.line((back + 0.1, plus[1]), (back + 0.26, plus[1]), width=0.8)
    pen.line((back + 0.18, plus[1] - 0.08), (back + 0.18, plus[1] + 0.08), width=0.8)
    return minus, plus


def ground_symbol(pen: Pen, top: Point) -> None:
    """The circuit's ground: three shrinking bars under ``top``."""
    x, y = top
    pen.line(top, (x, y - 0.2))
    for i, half in enumerate((0.3, 0.2, 0.1)):
        pen.line((x - half, y - 0.2 - 0.09 * i), (x + half, y - 0.2 - 0.09 * i))


def dot(pen: Pen, center: Point) -> None:
    circle(pen, center, 0.06, fill="black")


def motor(pen: Pen, start: Point, end: Point) -> None:
    """A motor: a circle marked M."""
    first, along, normal, _last = _ends(pen, start, end, 0.9)
    middle = at(first, along, normal, 0.45)
    circle(pen, middle, 0.45)
    pen.text(middle, [Piece("M", "M")])


def diamond(pen: Pen, start: Point, end: Point) -> None:
    """A controlled source."""
    first, along, normal, last = _ends(pen, start, end, 0.8)
    middle = at(first, along, normal, 0.4)
    pen.polygon(
        [first, at(middle, along, normal, 0, 0.4), last, at(middle, along, normal, 0, -0.4)]
    )


def tank(pen: Pen, start: Point, end: Point) -> None:
    """A tank: an open vessel with its liquid level, standing on the line."""
    first, along, normal, _last = _ends(pen, start, end, 1.0)
    middle = at(first, along, normal, 0.5)
    x, y = middle
    pen.line(
        (x - 0.45, y + 0.5),
        (x - 0.45, y - 0.5),
        (x + 0.45, y - 0.5),
        (x + 0.45, y + 0.5),
        width=1.4,
    )
    pen.line((x - 0.45, y + 0.15), (x + 0.45, y + 0.15), width=0.6, dashed=True)


def valve(pen: Pen, start: Point, end: Point) -> None:
    """An orifice or valve: two triangles tip to tip."""
    first, along, normal, last = _ends(pen, start, end, 0.6)
    middle = at(first, along, normal, 0.3)
    for side in (first, last):
        pen.polygon([at(side, along, normal, 0, 0.25), middle, at(side, along, normal, 0, -0.25)])
