"""A drawing as plain data: paths, circles and text in drawing units (y up), with no backend.

Layouts build a ``Scene`` from a spec; the SVG, TikZ and PNG backends each write the same scene,
so the three formats cannot disagree about what is drawn. Coordinates are rounded when written,
never here, and arrowheads are filled paths the layout makes, so backends stay small.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field

Point = tuple[float, float]

FONT = 0.36  # the height of text, in drawing units (1 unit is 1 cm in TikZ, 40 px in SVG)


@dataclass(frozen=True)
class Piece:
    """A run of a label: words in upright type, or math (a spec name or an expression)
    already printed twice, as Unicode for SVG and PNG and as LaTeX for TikZ."""

    text: str
    latex: str = ""
    math: bool = False


def words(text: str) -> Piece:
    return Piece(text, text)


@dataclass(frozen=True)
class Path:
    points: tuple[Point, ...]
    closed: bool = False
    fill: str = "none"  # "none", "black", "white" or "gray"
    width: float = 1.0  # relative line width: 0.6 thin, 1 normal, 2 thick
    dashed: bool = False


@dataclass(frozen=True)
class Circle:
    center: Point
    radius: float
    fill: str = "none"
    width: float = 1.0


@dataclass(frozen=True)
class Text:
    """A label at ``at``; ``anchor`` is the side of the text that sits there (as TikZ's:
    "center", "west", "east", "north", "south", or a corner such as "south west")."""

    at: Point
    pieces: tuple[Piece, ...]
    anchor: str = "center"
    size: float = 1.0  # relative to FONT
    gray: bool = False

    def width(self) -> float:
        return sum(_glyphs(piece.text) for piece in self.pieces) * 0.55 * FONT * self.size

    def box(self) -> tuple[float, float, float, float]:
        """(left, bottom, right, top): an estimate from the number of glyphs."""
        width, height = self.width(), FONT * self.size * 1.2
        x, y = self.at
        left = x - width / 2
        bottom = y - height / 2
        if "west" in self.anchor:
            left = x
        elif "east" in self.anchor:
            left = x - width
        if "south" in self.anchor:
            bottom = y
        elif "north" in self.anchor:
            bottom = y - height
        return left, bottom, left + width, bottom + height


def _glyphs(text: str) -> float:
    # Subscripts are set smaller; "_" is not drawn.
    return sum(0.0 if char == "_" else 1.0 for char in text)


Shape = Path | Circle | Text


@dataclass(frozen=True)
class Scene:
    shapes: tuple[Shape, ...] = ()
    notes: tuple[str, ...] = field(default=(), compare=False)  # what the layout chose, in words

    def bounds(self, margin: float = 0.3) -> tuple[float, float, float, float]:
        xs: list[float] = []
        ys: list[float] = []
        for shape in self.shapes:
            if isinstance(shape, Path):
                xs += [p[0] for p in shape.points]
                ys += [p[1] for p in shape.points]
            elif isinstance(shape, Circle):
                (x, y), r = shape.center, shape.radius
                xs += [x - r, x + r]
                ys += [y - r, y + r]
            else:
                left, bottom, right, top = shape.box()
                xs += [left, right]
                ys += [bottom, top]
        if not xs:
            return (0.0, 0.0, 1.0, 1.0)
        return (min(xs) - margin, min(ys) - margin, max(xs) + margin, max(ys) + margin)

    def moved(self, dx: float, dy: float) -> Scene:
        return Scene(tuple(move(shape, dx, dy) for shape in self.shapes), self.notes)

    def joined(self, other: Scene) -> Scene:
        return Scene(self.shapes + other.shapes, self.notes + other.notes)


def move(shape: Shape, dx: float, dy: float) -> Shape:
    if isinstance(shape, Path):
        return Path(
            tuple((x + dx, y + dy) for x, y in shape.points),
            shape.closed,
            shape.fill,
            shape.width,
            shape.dashed,
        )
    if isinstance(shape, Circle):
        return Circle(
            (shape.center[0] + dx, shape.center[1] + dy), shape.radius, shape.fill, shape.width
        )
    return Text(
        (shape.at[0] + dx, shape.at[1] + dy), shape.pieces, shape.anchor, shape.size, shape.gray
    )


class Pen:
    """Collects shapes; the drawing helpers of ``shapes`` add to one."""

    def __init__(self) -> None:
        self.shapes: list[Shape] = []
        self.notes: list[str] = []

    def add(self, *shapes: Shape) -> None:
        self.shapes.extend(shapes)

    def line(self, *points: Point, width: float = 1.0, dashed: bool = False) -> None:
        self.shapes.append(Path(tuple(points), width=width, dashed=dashed))

    def polygon(self, points: Iterable[Point], fill: str = "none", width: float = 1.0) -> None:
        self.shapes.append(Path(tuple(points), closed=True, fill=fill, width=width))

    def text(
        self,
        at: Point,
        pieces: Sequence[Piece],
        anchor: str = "center",
        size: float = 1.0,
        gray: bool = False,
    ) -> None:
        self.shapes.append(Text(at, tuple(pieces), anchor, size, gray))

    def scene(self) -> Scene:
        return Scene(tuple(self.shapes), tuple(self.notes))


def unit(start: Point, end: Point) -> tuple[Point, Point]:
    """The unit vector from start to end and its left normal."""
    dx, dy = end[0] - start[0], end[1] - start[1]
    length = math.hypot(dx, dy) or 1.0
    along = (dx / length, dy / length)
    return along, (-along[1], along[0])


def at(origin: Point, along: Point, normal: Point, s: float, n: float = 0.0) -> Point:
    """origin + s along + n normal."""
    return (
        origin[0] + s * along[0] + n * normal[0],
        origin[1] + s * along[1] + n * normal[1],
    )
