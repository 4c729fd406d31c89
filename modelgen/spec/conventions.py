"""The sign conventions a spec's elements rely on, checked against its coordinates' directions.

An element between two coordinates needs them on one line (a spring cannot join a horizontal
and a vertical motion); a weight needs a coordinate gravity acts along; a load's ``direction:``
word must lie on its coordinate's line. Each resolved sign comes with its reason, for the
free-body diagram.
"""

from __future__ import annotations

from collections.abc import Iterable

from modelgen.elements.base import Element, MechanicalElement
from modelgen.errors import Location
from modelgen.spec.direction import Direction, gravity_sign, read_direction
from modelgen.spec.model import Coordinate

SIGNS = ("positive", "negative")


def _shown(coordinate: Coordinate) -> str:
    if coordinate.direction is None:
        return f"'{coordinate.name}'"
    return f"'{coordinate.name}' (positive {coordinate.direction.word})"


def two_ended(element: Element) -> tuple[str, str] | None:
    """The two coordinates a mechanical element joins, when both ends are coordinates."""
    ends = getattr(element, "between", None)
    if not isinstance(element, MechanicalElement) or not ends or len(ends) != 2:
        return None
    first, second = ends
    if first.kind == "coordinate" and second.kind == "coordinate":
        return first.name, second.name
    return None


def load_sign(element: Element, coordinate: Coordinate) -> tuple[int, str] | tuple[None, str]:
    """The sign of a force's or weight's ``direction`` along its coordinate, with the reason.

    (None, message) when the direction cannot be read along that coordinate.
    """
    text = getattr(element, "direction", None)
    weight = element.kind == "weight"
    if text in SIGNS:
        sign = 1 if text == "positive" else -1
        side = "along" if sign > 0 else "against"
        what = "gravity given" if weight else "given"
        return sign, f"{what} {side} {coordinate.name} ('direction: {text}')"
    if text is None:
        if not weight:
            return 1, f"given along {coordinate.name}"
        found = gravity_sign(coordinate.direction)
        if found is None:
            assert coordinate.direction is not None
            return None, (
                f"a weight on {_shown(coordinate)}: gravity acts down, which is not along "
                f"{coordinate.direction.line_words()}; give 'direction: positive' or "
                "'negative' for a coordinate along an incline"
            )
        return found
    word = read_direction(str(text))
    own = coordinate.direction
    if own is None:
        return None, (
            f"'direction: {text}' of a {element.type_name} on '{coordinate.name}' needs the "
            f"coordinate's positive direction: declare 'positive:' on '{coordinate.name}', "
            "or say 'positive' or 'negative'"
        )
    if word is None or word.line != own.line:
        return None, (
            f"'direction: {text}' of a {element.type_name} is not along {_shown(coordinate)} "
            f"({own.line_words()}); use 'positive', 'negative' or a direction on that line"
        )
    sign = word.sense * own.sense
    side = "along" if sign > 0 else "against"
    return sign, f"acts {word.word}, {side} {coordinate.name} (positive {own.word})"


def convention_errors(
    coordinates: Iterable[Coordinate], elements: Iterable[Element], unreadable: set[str]
) -> list[tuple[str, Location]]:
    """Every element whose signs the coordinates' directions cannot decide, with its place.

    Elements on a coordinate whose direction is ``unreadable`` (already reported) are skipped.
    """
    by_name = {c.name: c for c in coordinates}
    errors = []
    for element in elements:
        ends = getattr(element, "between", ())
        touched = {getattr(element, "on", None), *(getattr(e, "name", e) for e in ends)}
        if touched & unreadable:
            continue
        pair = two_ended(element)
        if pair is not None:
            first, second = by_name[pair[0]], by_name[pair[1]]
            a, b = first.direction, second.direction
            if a is not None and b is not None and a.line != b.line:
                errors.append(
                    (
                        f"a {element.type_name} between {_shown(first)} and {_shown(second)}: "
                        f"its ends move along different lines ({a.line_words()} and "
                        f"{b.line_words()}); give both coordinates directions on one line",
                        element.loc,
                    )
                )
        if element.kind in _KINEMATIC and not touched & unreadable:
            ends = [by_name.get(end.name) for end in element.between]  # type: ignore[attr-defined]
            if all(ends):
                message = _kinematic_error(element, ends[0], ends[1])
                if message:
                    errors.append((message, element.loc))
        on = getattr(element, "on", None)
        if element.kind in ("weight", "force") and on in by_name:
            sign, message = load_sign(element, by_name[on])
            if sign is None:
                errors.append((message, element.loc))
    return errors


def flipped(first: Direction | None, second: Direction | None) -> bool:
    """Whether two coordinates on one line count motion in opposite senses."""
    return (
        first is not None
        and second is not None
        and first.line == second.line
        and (first.sense != second.sense)
    )


_KINEMATIC = ("rigid_link", "pulley", "lever")


def motion_kind(coordinate: Coordinate) -> str:
    """'rotational', 'translational' or '' (not known) for a coordinate."""
    if coordinate.domain in ("rotational", "translational"):
        return coordinate.domain
    direction = coordinate.direction
    if direction is not None and direction.rotational:
        return "rotational"
    if direction is not None and direction.translational:
        return "translational"
    return ""


def _kinematic_error(element: Element, first: Coordinate, second: Coordinate) -> str:
    """Why a rigid link, pulley or lever cannot join these two coordinates ('' if it can)."""
    a, b = motion_kind(first), motion_kind(second)
    shown = f"{_shown(first)} and {_shown(second)}"
    if element.kind == "lever":
        two_arms = getattr(element, "arm2", None) is not None
        if two_arms and "rotational" in (a, b):
            return (
                f"a lever with 'arm2' joins two translations; {shown} are not both "
                "translations (a lever between an angle and a translation takes 'arm' alone)"
            )
        if not two_arms and a == b == "translational":
            return (
                f"a lever between the translations {shown} needs 'arm2' too: the distances "
                "from the pivot to each end ('arm' to the first, 'arm2' to the second)"
            )
        if not two_arms and a == b == "rotational":
            return (
                f"a lever ties its angle to a translation, and {shown} are both angles: two "
                "angles that turn together are a rigid_link (or a gear)"
            )
        if not two_arms and (a, b) == ("translational", "rotational"):
            return f"a lever's ends are [angle, translation]: write [{second.name}, {first.name}]"
        return ""
    if a and b and a != b:
        return (
            f"a {element.type_name} joins two coordinates of one kind; {shown} are a "
            f"{a[:-2]} and a {b[:-2]} (a rack_and_pinion or a lever ties an angle to a "
            "translation)"
        )
    if element.kind == "pulley" and "rotational" in (a, b):
        return f"a pulley's rope ends move along lines; {shown} are angles"
    one, other = first.direction, second.direction
    if one is not None and other is not None and one.line != other.line:
        return (
            f"a {element.type_name} between {shown}: its ends move along different lines "
            f"({one.line_words()} and {other.line_words()}); give both coordinates "
            "directions on one line"
        )
    return ""
