"""The marks of a circuit's sign conventions in its schematic (the senses come from
``senses``): a curved arrow inside each loop in its charge's positive sense, with its name; in
node variables each node's voltage named at its node, ground marked as the reference; in
element (and node) variables each inductor's current and each capacitor's voltage.

Whether a loop turns clockwise in the picture depends on where the layout put its elements, so
it is read off the drawing: the loop's wires in its running order make a polygon whose signed
area gives the sense. The arrow goes where the loop's inside is clearest of what is drawn.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence

from modelgen.laws.circuit.variables import NEW_VARIABLES, with_default_variables
from modelgen.render.draw import shapes
from modelgen.render.draw.labels import Namer
from modelgen.render.draw.scene import Circle, Path, Pen, Piece, Point, Shape, Text, at, unit, words
from modelgen.render.draw.senses import caption_sense, loop_senses, node_effort
from modelgen.spec.model import Spec

ARROW_RADIUS = 0.5  # a loop arrow's radius: its name fits inside


def loop_polygon(walk: Sequence[tuple[str, int]], wires: dict[str, list[Point]]) -> list[Point]:
    """The loop as drawn: each branch's wire from the node it leaves to the node it enters
    (consecutive wires meet on one node's rail, joined along it); [] when a branch of the loop
    is not drawn as a wire (an op-amp's port, a transformer's winding)."""
    points: list[Point] = []
    for name, sign in walk:
        if name not in wires:
            return []
        wire = wires[name] if sign > 0 else wires[name][::-1]
        points.extend(wire)
    return points


def signed_area(points: Sequence[Point]) -> float:
    """Positive when ``points`` go round counterclockwise (y up)."""
    total = 0.0
    for (x0, y0), (x1, y1) in zip(points, [*points[1:], points[0]]):
        total += x0 * y1 - x1 * y0
    return total / 2


def inside(point: Point, polygon: Sequence[Point]) -> bool:
    x, y = point
    crossings = 0
    for (x0, y0), (x1, y1) in zip(polygon, [*polygon[1:], polygon[0]]):
        if (y0 > y) != (y1 > y) and x < x0 + (y - y0) * (x1 - x0) / (y1 - y0):
            crossings += 1
    return crossings % 2 == 1


def clearest_spot(
    polygon: Sequence[Point], drawn: Sequence[Shape], step: float = 0.1
) -> tuple[Point, float]:
    """The point inside ``polygon`` farthest from every drawn line, circle and label, with its
    clearance (ties go to the point nearest the polygon's middle, so the choice is stable)."""
    xs, ys = [p[0] for p in polygon], [p[1] for p in polygon]
    left, bottom, right, top = min(xs), min(ys), max(xs), max(ys)
    middle = ((left + right) / 2, (bottom + top) / 2)
    segments = _segments(drawn, (left - 1, bottom - 1, right + 1, top + 1))
    best: tuple[float, float, Point] = (-1.0, 0.0, middle)
    columns, rows = int((right - left) / step), int((top - bottom) / step)
    for i in range(1, columns):
        for j in range(1, rows):
            point = (left + i * step, bottom + j * step)
            if not inside(point, polygon):
                continue
            clear = min((_distance(point, a, b) for a, b in segments), default=math.inf)
            key = (round(clear, 6), -math.dist(point, middle), point)
            if key[:2] > best[:2]:
                best = key
    return best[2], best[0]


def _segments(
    drawn: Sequence[Shape], window: tuple[float, float, float, float]
) -> list[tuple[Point, Point]]:
    """The drawing as line segments near ``window``: paths, circles (as their boxes' sides)
    and label boxes."""
    found: list[tuple[Point, Point]] = []
    for shape in drawn:
        if isinstance(shape, Path):
            points = list(shape.points) + ([shape.points[0]] if shape.closed else [])
            found.extend(itertools.pairwise(points))
        elif isinstance(shape, Circle):
            (x, y), r = shape.center, shape.radius
            found.extend(_box_sides((x - r, y - r, x + r, y + r)))
        elif isinstance(shape, Text):
            found.extend(_box_sides(shape.box()))
    left, bottom, right, top = window
    return [
        (a, b)
        for a, b in found
        if max(a[0], b[0]) >= left
        and min(a[0], b[0]) <= right
        and max(a[1], b[1]) >= bottom
        and min(a[1], b[1]) <= top
    ]


def _box_sides(box: tuple[float, float, float, float]) -> list[tuple[Point, Point]]:
    left, bottom, right, top = box
    corners = [(left, bottom), (right, bottom), (right, top), (left, top)]
    return list(zip(corners, [*corners[1:], corners[0]]))


def _distance(point: Point, a: Point, b: Point) -> float:
    (px, py), (ax, ay), (bx, by) = point, a, b
    dx, dy = bx - ax, by - ay
    length = dx * dx + dy * dy
    s = 0.0 if length == 0 else max(0.0, min(1.0, ((px - ax) * dx + (py - ay) * dy) / length))
    return math.hypot(px - ax - s * dx, py - ay - s * dy)


def loop_arrows(spec: Spec, pen: Pen, namer: Namer, wires: dict[str, list[Point]]) -> None:
    """A curved arrow in each loop charge's positive sense, inside its loop, with its name."""
    for loop in loop_senses(spec):
        polygon = loop_polygon(loop.walk, wires)
        area = signed_area(polygon) if len(polygon) >= 3 else 0.0
        if abs(area) < 1e-6:
            pen.notes.append(
                f"the loop of {loop.name} passes through a part drawn without its own wire "
                "(an op-amp, a transformer): its sense is not marked; derive's step 1 "
                "lists its branches"
            )
            continue
        turning = loop.sense * (1 if area > 0 else -1)  # +1: counterclockwise as drawn
        spot, clear = clearest_spot(polygon, pen.shapes)
        radius = max(0.3, min(ARROW_RADIUS, clear - 0.12))
        start, end = (-60.0, 210.0) if turning > 0 else (240.0, -30.0)
        shapes.curved_arrow(pen, spot, radius, start, end, chord=True)
        pen.text(spot, [namer.name(loop.name)], size=0.85)
        said = caption_sense(loop.coordinate)
        if said and said != turning:
            words = {1: "counterclockwise", -1: "clockwise"}
            pen.notes.append(
                f"'{loop.name}' is captioned '{loop.coordinate.positive}', but the loop "  # type: ignore[union-attr]
                f"method runs its loop {words[turning]} in this drawing: its sense is the "
                "node order of the element its 'body' names (else its voltage source's, "
                "from - to +)"
            )


def node_voltages(
    spec: Spec,
    pen: Pen,
    namer: Namer,
    nodes: dict[str, float],
    rail: float,
    ground: Point | None,
) -> None:
    """In node variables, each node's voltage named at its node (a dot on its rail) and the
    ground marked as their reference."""
    prefix = node_effort(spec)
    if not prefix:
        return
    for node, x in nodes.items():
        name = f"{prefix}_{node}"
        entry = spec.namespace.entries.get(name)
        if entry is not None and entry.kind != "node voltage":
            name = f"e_{node}"
        shapes.dot(pen, (x, rail))
        pen.text((x + 0.1, rail + 0.1), [namer.name(name)], "south west", 0.85)
    if ground is not None:
        x, y = ground
        origin = _ORIGINS.get(prefix)
        said = words(f" measured from {origin} (ground)" if origin else " = 0: the reference")
        pen.text((x + 0.45, y - 0.12), [namer.name(prefix), said], "north west", 0.75)


# Where a thermal or fluid network's ground is (an electrical one's is 0 V).
_ORIGINS = {"T": "the ambient", "h": "the open surface"}


def element_senses(spec: Spec, pen: Pen, namer: Namer, wires: dict[str, list[Point]]) -> None:
    """In element or node variables, the senses of a circuit's element quantities: each
    inductor's current i_X as an arrowhead on its lead from its first node, and (element
    variables) each capacitor's voltage v_X as + at its first node and - at its second."""
    variables = with_default_variables(spec).variables
    if variables not in NEW_VARIABLES:
        return
    for element in spec.elements:
        name, letter = getattr(element, "name", ""), getattr(element, "letter", "")
        if name not in wires or getattr(type(element), "domain", "") not in _ELECTRICAL:
            continue
        if letter == "L":
            _current_arrow(pen, namer, name, wires[name])
        elif letter == "C" and variables == "element":
            _voltage_signs(pen, namer, name, wires[name])


_ELECTRICAL = ("electrical", "coupling")


def _body_segment(wire: list[Point]) -> tuple[Point, Point, bool]:
    """The straight run a symbol sits on (the wire's longest segment, from the first node's
    side), and whether it is upright."""
    start, end = max(itertools.pairwise(wire), key=lambda pair: math.dist(*pair))
    return start, end, abs(end[0] - start[0]) < abs(end[1] - start[1])


def _current_arrow(pen: Pen, namer: Namer, name: str, wire: list[Point]) -> None:
    start, end, upright = _body_segment(wire)
    along, _ = unit(start, end)
    tail, tip = at(start, along, along, 0.28), at(start, along, along, 0.74)
    shapes.arrow(pen, tail, tip, width=0.9)
    middle = ((tail[0] + tip[0]) / 2, (tail[1] + tip[1]) / 2)
    label = [namer.name(f"i_{name}")]
    if upright:
        pen.text((middle[0] + 0.12, middle[1]), label, "west", 0.8)
    else:
        pen.text((middle[0], middle[1] - 0.12), label, "north", 0.8)


def _voltage_signs(pen: Pen, namer: Namer, name: str, wire: list[Point]) -> None:
    start, end, upright = _body_segment(wire)
    along, _ = unit(start, end)
    middle = ((start[0] + end[0]) / 2, (start[1] + end[1]) / 2)
    # Upright: the signs on the left, the name under them; lying
    # on a rail or lane: the signs over the plates' ends, the name after them (below may be
    # another lane).
    side, reach = ((-0.3, 0.0), 0.32) if upright else ((0.0, 0.2), 0.4)
    for sign, offset in (("+", -reach), ("\u2212", reach)):
        spot = at(middle, along, along, offset)
        pen.text((spot[0] + side[0], spot[1] + side[1]), [Piece(sign, sign)], size=0.8)
    label = [namer.name(f"v_{name}")]
    if upright:  # under the "-": the value's label and a neighbour's are level with the plates
        pen.text((middle[0] - 0.3, middle[1] - 0.5), label, "north", 0.8)
    else:
        pen.text((middle[0] + 0.62, middle[1] + 0.08), label, "south west", 0.8)
