"""Sign conventions as data: the direction vocabulary of ``positive:`` and what it implies.

A coordinate's ``positive:`` names a direction on a line: right or left (the horizontal line),
up or down (the vertical line), forward or backward (the line of travel), counterclockwise or
clockwise (rotation in the drawing's plane), or ``+x`` / ``-x`` along an axis the spec names.
Two coordinates on one line with opposite senses then have opposite signs of motion, and the
law signs the stretch of an element between them accordingly; gravity acts down, so a weight's
sign follows from its coordinate's direction.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

# line -> (the word for its positive sense, the word for its negative sense, aliases)
LINES: dict[str, tuple[str, str]] = {
    "horizontal": ("right", "left"),
    "vertical": ("up", "down"),
    "travel": ("forward", "backward"),
    "rotation": ("counterclockwise", "clockwise"),
}
ALIASES = {"ccw": "counterclockwise", "cw": "clockwise", "upward": "up", "downward": "down"}
WORDS = tuple(word for pair in LINES.values() for word in pair)
AXIS_PATTERN = "^[+\\-\u2212]\\s*[A-Za-z][A-Za-z0-9_]*$"  # +x, -y: along a named axis
_AXIS = re.compile(r"([+\-\u2212])\s*([A-Za-z][A-Za-z0-9_]*)\Z")
VOCABULARY = (
    "right, left, up, down, forward, backward, counterclockwise, clockwise, "
    "or +x / -x along a named axis"
)


@dataclass(frozen=True)
class Direction:
    """A positive direction: a line and a sense on it (+1 along the line's positive word)."""

    line: str  # "horizontal", "vertical", "travel", "rotation" or "axis x"
    sense: int
    word: str  # as the spec wrote it

    def line_words(self) -> str:
        """The line in words: 'the horizontal line', 'the x axis', 'rotation'."""
        if self.line.startswith("axis "):
            return f"the {self.line[5:]} axis"
        return "rotation" if self.line == "rotation" else f"the {self.line} line"

    @property
    def rotational(self) -> bool:
        return self.line == "rotation"

    @property
    def translational(self) -> bool:
        return self.line in ("horizontal", "vertical", "travel")


def read_direction(text: str) -> Direction | None:
    """The direction a ``positive:`` text names, or None when it names none."""
    word = " ".join(text.split()).lower()
    word = ALIASES.get(word, word)
    for line, (plus, minus) in LINES.items():
        if word == plus:
            return Direction(line, 1, text.strip())
        if word == minus:
            return Direction(line, -1, text.strip())
    match = _AXIS.match(text.strip())
    if match:
        sense = 1 if match.group(1) == "+" else -1
        return Direction(f"axis {match.group(2)}", sense, text.strip())
    return None


def direction_error(name: str, text: str, domain: str) -> str:
    """Why a ``positive:`` text cannot be a coordinate's direction ('' when it can)."""
    direction = read_direction(text)
    if direction is None:
        return (
            f"the positive direction of '{name}' must be a direction ({VOCABULARY}), not "
            f"'{text}'; put free text in 'description'"
        )
    if domain == "rotational" and direction.translational:
        return (
            f"'{name}' is an angle: its positive direction is counterclockwise or clockwise "
            f"(or +z along a named axis), not '{text}'"
        )
    if domain == "translational" and direction.rotational:
        return (
            f"'{name}' is a translation: its positive direction is right, left, up, down, "
            f"forward, backward or +x along a named axis, not '{text}'"
        )
    return ""


def relative_sense(first: Direction | None, second: Direction | None) -> int:
    """+1 when two coordinates count motion the same way (or either declares no direction)."""
    if first is None or second is None or first.line != second.line:
        return 1
    return first.sense * second.sense


def gravity_sign(direction: Direction | None) -> tuple[int, str] | None:
    """The sign of a weight along a coordinate and why; None when gravity is off its line.

    Gravity acts down: against an 'up' coordinate, along a 'down' one. A coordinate without a
    declared direction, or along a named axis, keeps the reading 'positive up' (weight -m g).
    """
    if direction is None:
        return -1, "gravity taken downward, against the coordinate (no direction declared)"
    if direction.line == "vertical":
        along = "along" if direction.sense < 0 else "against"
        return (
            -direction.sense,
            f"gravity acts down, {along} the coordinate (positive {direction.word})",
        )
    if direction.line.startswith("axis "):
        return -1, f"gravity taken along -{direction.line[5:]}"
    return None
