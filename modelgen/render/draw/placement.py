"""Where the bodies of a 1-D mechanical system go: each at its distance from an anchor (the
ground, a prescribed motion such as a road, a pulley's axle) along the axis, bodies the same
distance out stacked across it; the axis vertical for systems that move up and down or carry a
weight, hanging from a ceiling when such a system is held by the ground."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from modelgen.elements.base import Element
from modelgen.elements.coupling import Constraint
from modelgen.elements.mechanical import Weight
from modelgen.elements.pathway import TwoEnded
from modelgen.render.draw.labels import Namer
from modelgen.render.draw.scene import Pen, Point
from modelgen.spec.model import Coordinate, Spec

SPACING = 3.4  # between the levels of the layout, along the axis
ACROSS = 2.6  # between bodies stacked across the axis
ACROSS_ROTATION = 4.2
BLOCK = 1.3  # a mass's side
DISC = 0.65  # an inertia's radius
PARALLEL = 0.6  # between elements side by side


@dataclass(frozen=True)
class Link:
    """A two-ended element or constraint, with the names of its two ends."""

    element: Element
    first: str
    second: str


@dataclass(frozen=True)
class Frame:
    """Where the layout's axis lies: ``vertical``, and the world sign of the axis (away from
    the anchors): +1 is right (or up), -1 left (or down, a hanging system)."""

    vertical: bool
    sign: int

    def place(self, along: float, across: float) -> Point:
        if self.vertical:
            return (across, self.sign * along)
        return (self.sign * along, -across)


def mechanical_links(spec: Spec) -> list[Link]:
    links = []
    for element in spec.elements:
        if isinstance(element, TwoEnded | Constraint):
            first, second = element.between
            links.append(Link(element, first.name, second.name))
    return links


def is_vertical(spec: Spec, names: Sequence[str]) -> bool:
    """Whether the bodies move up and down: a coordinate says so, or one carries its weight
    along it (gravity down, not along an incline's ``direction:``)."""
    for coordinate in spec.coordinates:
        direction = coordinate.direction
        if coordinate.name in names and direction is not None and direction.line == "vertical":
            return True
    return any(_plumb(spec, e) for e in spec.elements if isinstance(e, Weight))


def _plumb(spec: Spec, weight: Weight) -> bool:
    """A weight acting down along its coordinate (not along an incline or a rotation)."""
    if weight.direction is not None:
        return False
    coordinate = next((c for c in spec.coordinates if c.name == weight.on), None)
    sideways = ("horizontal", "travel", "rotation")
    return (
        coordinate is None
        or coordinate.direction is None
        or coordinate.direction.line not in sideways
    )


def is_rotational(coordinate: Coordinate) -> bool:
    if coordinate.direction is not None:
        return coordinate.direction.rotational
    return coordinate.domain == "rotational"


FAR_WALL = "ground (far wall)"


class Placement:
    """The places of the coordinates in ``names`` of ``spec``, of their anchors, and the links
    among them. ``sign`` -1 puts the anchors on the right (a rotor driven from a motor on its
    left)."""

    def __init__(self, spec: Spec, names: Sequence[str], namer: Namer, sign: int = 1) -> None:
        self.spec = spec
        self.namer = namer
        self.coordinates = {c.name: c for c in spec.coordinates if c.name in names}
        self.links = [
            link
            for link in mechanical_links(spec)
            if link.first in self.coordinates or link.second in self.coordinates
        ]
        self.pen = Pen()
        self.vertical = is_vertical(spec, list(self.coordinates))
        self.hanging = self._hangs()
        self.frame = Frame(self.vertical, -1 if self.hanging else sign)
        # Discs stacked across leave room for their curved arrows and a gear between them.
        rotational = any(is_rotational(c) for c in self.coordinates.values())
        self.across = ACROSS_ROTATION if rotational else ACROSS
        self.levels = self._levels()
        self.places = self._places()

    def _hangs(self) -> bool:
        """A vertical system held by the ground hangs from a ceiling when it carries a weight,
        and stands on the ground otherwise; ``drawing: {ground: ...}`` decides for a body on a
        spring, whose law is the same either way. Bodies on a pulley always hang from it."""
        if any(link.element.kind == "pulley" for link in self.links):
            return self.vertical
        ground = self.spec.drawing_ground
        if ground and not self.vertical:
            self.pen.notes.append(
                f"drawing: ground '{ground}' is for a system that moves up and down; "
                "these bodies move sideways: the ground is drawn on the left"
            )
        if ground and self.vertical:
            return ground == "above"
        held = any("ground" in (link.first, link.second) for link in self.links)
        weight = any(isinstance(e, Weight) for e in self.spec.elements)
        return self.vertical and weight and held

    # -- where things go ------------------------------------------------------------------

    def _anchor(self, name: str) -> bool:
        return name not in self.coordinates

    def _between_walls(self) -> list[str]:
        """The bodies in order when they form one chain held by the ground at both of its ends
        (a wall, m1, m2, a wall): the textbook draws the second wall on the far side."""
        if self.vertical or any(link.element.kind == "pulley" for link in self.links):
            return []
        if self.frame.sign < 0:  # driven from the left (a motor's shaft): no wall there
            return []
        neighbours: dict[str, list[str]] = {name: [] for name in self.coordinates}
        grounded: set[str] = set()
        for link in self.links:
            ends = (link.first, link.second)
            bodies = [name for name in ends if name in self.coordinates]
            if len(bodies) == 2 and bodies[0] != bodies[1]:
                neighbours[bodies[0]].append(bodies[1])
                neighbours[bodies[1]].append(bodies[0])
            elif len(bodies) == 1 and "ground" in ends:
                grounded.add(bodies[0])
            elif len(bodies) == 1:
                return []  # a prescribed motion: anchored as it is
        pairs = {tuple(sorted((a, b))) for a, others in neighbours.items() for b in others}
        tips = [name for name, others in neighbours.items() if len(set(others)) == 1]
        if len(self.coordinates) < 2 or len(pairs) != len(self.coordinates) - 1 or len(tips) != 2:
            return []
        if any(len(set(others)) > 2 for others in neighbours.values()) or grounded != set(tips):
            return []
        chain = [tips[0]]
        while len(chain) < len(self.coordinates):
            chain.append(next(n for n in neighbours[chain[-1]] if n not in chain))
        return chain

    def _levels(self) -> dict[str, int]:
        """Each node's distance from an anchor (anchors 0); a body held by nothing gets 1."""
        chain = self._between_walls()
        if chain:
            far = chain[-1]
            self.links = [
                Link(
                    link.element,
                    *(
                        FAR_WALL if n == "ground" and far in (link.first, link.second) else n
                        for n in (link.first, link.second)
                    ),
                )
                for link in self.links
            ]
            placed = {"ground": 0, **{name: i + 1 for i, name in enumerate(chain)}}
            return {**placed, FAR_WALL: len(chain) + 1}
        levels: dict[str, int] = {}
        for link in self.links:
            for name in (link.first, link.second):
                if self._anchor(name):
                    levels[name] = 0
        for pulley in self._pulleys():
            levels[pulley] = 0
        frontier = list(levels)
        order = list(self.coordinates)
        pairs = self._pairs()
        while True:
            while frontier:
                following = []
                for ends in pairs:
                    for here, there in (ends, ends[::-1]):
                        if here in frontier and there not in levels:
                            levels[there] = levels[here] + 1
                            following.append(there)
                frontier = following
            rest = [name for name in order if name not in levels]
            if not rest:
                return levels
            levels[rest[0]] = 1
            frontier = [rest[0]]

    def _pulleys(self) -> list[str]:
        return [f"pulley {i}" for i, link in enumerate(self.links) if link.element.kind == "pulley"]

    def _pairs(self) -> list[tuple[str, str]]:
        """The nodes each link joins; a pulley joins its axle to both rope ends."""
        pairs = []
        for i, link in enumerate(self.links):
            if link.element.kind == "pulley":
                pairs += [(f"pulley {i}", link.first), (f"pulley {i}", link.second)]
            else:
                pairs.append((link.first, link.second))
        return pairs

    def _places(self) -> dict[str, Point]:
        by_level: dict[int, list[str]] = {}
        anchors = [n for n in self.levels if self.levels[n] == 0]
        far = [FAR_WALL] if FAR_WALL in self.levels else []
        for name in [*anchors, *self.coordinates, *far]:
            if name in self.levels:
                by_level.setdefault(self.levels[name], []).append(name)
        places = {}
        for level, names in by_level.items():
            for i, name in enumerate(names):
                across = (i - (len(names) - 1) / 2) * self.across
                places[name] = self.frame.place(level * SPACING, across)
        if self.hanging:  # the ceiling: anchors sit at the top, pulleys a little below
            for name in anchors:
                if name.startswith("pulley "):
                    places[name] = (places[name][0], -0.2)
        return places

    # -- drawing --------------------------------------------------------------------------

    def _neighbours(self, name: str) -> list[str]:
        found = []
        for first, second in self._pairs():
            if first == name:
                found.append(second)
            elif second == name:
                found.append(first)
        return found

    def world_sense(self, coordinate: Coordinate) -> int:
        """The world sign (+1 right or up, or counterclockwise) of the coordinate's positive
        direction; undeclared: away from the anchor."""
        if coordinate.direction is None:
            self.pen.notes.append(
                f"'{coordinate.name}' declares no positive direction: drawn away from the ground"
            )
            return 1 if is_rotational(coordinate) else self.frame.sign
        return coordinate.direction.sense

    def _beyond(self, name: str, link: Link) -> bool:
        """Whether ``link`` leaves the body ``name`` on its side away from the anchors."""
        if name not in (link.first, link.second):
            return False
        other = link.second if link.first == name else link.first
        return self.levels.get(other, 0) > self.levels.get(name, 0)
