"""The planar part of a spec: its bodies (mass, inertia, centre [x, y], angle), its gravity, and
the points, vectors and body names planar elements refer to."""

from __future__ import annotations

from typing import Any

import sympy

from modelgen.elements.base import FieldSpec
from modelgen.elements.planar import Pair, Point
from modelgen.errors import did_you_mean
from modelgen.expr import symbols
from modelgen.expr.namespace import Namespace
from modelgen.spec.fields import BODY_FIELDS, GRAVITY_FIELDS
from modelgen.spec.model import Body, Coordinate, Gravity
from modelgen.spec.reader import Reader
from modelgen.spec.yamltree import YNode

PLANAR_FIELD_KINDS = ("points", "point", "vector", "body")


class PlanarReader(Reader):
    """Reads ``bodies`` and ``gravity``; the element reader asks it for points and vectors."""

    bodies_read: dict[str, Body]

    def bodies(self, node: YNode | None, coordinates: tuple[Coordinate, ...]) -> tuple[Body, ...]:
        self.bodies_read = {}
        result = []
        coordinate_symbols = {symbols.signal(c.name, k) for c in coordinates for k in range(3)}
        for name, entry in self.mapping(node, "bodies").items():
            assert node is not None
            loc = node.keys[name]
            if not self.declare(name, "body", loc):
                continue
            if not isinstance(entry.value, dict):
                self.errors.add(
                    f"body '{name}' must be a mapping with 'mass' and 'position', "
                    f"not {entry.kind()}",
                    entry.loc,
                )
                continue
            self.check_keys(entry, BODY_FIELDS, f"body '{name}'")
            fields = entry.value
            for key in ("mass", "position"):
                if key not in fields:
                    self.errors.add(f"body '{name}' needs '{key}'", entry.loc)
            mass = self._positive(fields.get("mass"), f"the mass of '{name}'")
            inertia = self._positive(fields.get("inertia"), f"the inertia of '{name}'")
            position = self.vector(
                fields.get("position"), self.namespace, f"the position of '{name}'"
            )
            angle = None
            if "angle" in fields:
                angle = self.expression(fields["angle"], self.namespace, f"the angle of '{name}'")
            elif inertia is not None:
                self.errors.add(
                    f"body '{name}' has an inertia but no 'angle': give the angle it turns "
                    "through (an expression of the coordinates), or leave the inertia out",
                    entry.loc,
                )
            if mass is None or position is None or ("angle" in fields and angle is None):
                continue
            moves = {*position[0].free_symbols, *position[1].free_symbols}
            if angle is not None:
                moves |= angle.free_symbols
            if not moves & coordinate_symbols:
                self.errors.add(
                    f"body '{name}' does not move with any coordinate "
                    f"({', '.join(c.name for c in coordinates)}): write its position or "
                    "angle in the coordinates, or leave the body out",
                    fields["position"].loc,
                )
                continue
            body = Body(
                name,
                mass,
                position,
                inertia if inertia is not None else sympy.S.Zero,
                angle if angle is not None else sympy.S.Zero,
                self.text(fields.get("description"), "description"),
                loc,
            )
            self.bodies_read[name] = body
            result.append(body)
        return tuple(result)

    def _positive(self, node: YNode | None, what: str) -> sympy.Expr | None:
        if node is None:
            return None
        value = self.expression(node, self.parameter_namespace(), what)
        if value is not None and (value.is_zero or value.is_negative):
            self.errors.add(f"{what} is {value}; it must be positive", node.loc)
            return None
        return value

    def gravity(self, node: YNode | None) -> Gravity | None:
        if node is None or node.value is None:
            return None
        direction: Pair = (sympy.S.Zero, sympy.S.NegativeOne)
        if isinstance(node.value, dict):
            self.check_keys(node, GRAVITY_FIELDS, "gravity")
            fields = node.value
            if "value" not in fields:
                self.errors.add("gravity needs a 'value' (such as g)", node.loc)
                return None
            value = self.expression(fields["value"], self.parameter_namespace(), "gravity")
            if "direction" in fields:
                given = self.vector(
                    fields["direction"], self.parameter_namespace(), "the direction of gravity"
                )
                if given is None:
                    return None
                if not _unit(given):
                    self.errors.add(
                        "the direction of gravity must be a unit vector, such as [0, -1]",
                        fields["direction"].loc,
                    )
                    return None
                direction = given
        else:
            value = self.expression(node, self.parameter_namespace(), "gravity")
        if value is None:
            return None
        return Gravity(value, direction, node.loc)

    def vector(self, node: YNode | None, namespace: Namespace, what: str) -> Pair | None:
        if node is None:
            return None
        if not isinstance(node.value, list) or len(node.value) != 2:
            self.errors.add(f"{what} must be a list of two expressions [x, y]", node.loc)
            return None
        parts = [self.expression(item, namespace, what) for item in node.value]
        if parts[0] is None or parts[1] is None:
            return None
        for part, item in zip(parts, node.value):
            if self.mentions_reference(part, item):
                return None
        return parts[0], parts[1]

    def point(self, node: YNode, what: str) -> Point | None:
        if isinstance(node.value, list):
            position = self.vector(node, self.namespace, what)
            return None if position is None else Point(position=position)
        name = self.text(node, what)
        if name in ("ground", "0"):
            return Point(position=(sympy.S.Zero, sympy.S.Zero))
        return None if self.body_name(node, what) is None else Point(body=name)

    def body_name(self, node: YNode, what: str) -> str | None:
        name = self.text(node, what)
        if name in getattr(self, "bodies_read", {}):
            return name
        known = list(getattr(self, "bodies_read", {}))
        role = self.declared.get(name, ("",))[0]
        reason = (
            f"'{name}' is a {role}, not a body"
            if role and role != "body"
            else f"unknown body '{name}'{did_you_mean(name, known)}"
        )
        hint = "" if known else " (declare it under 'bodies')"
        self.errors.add(f"{what}: {reason}{hint}", node.loc)
        return None

    def planar_field(self, spec: FieldSpec, node: YNode, what: str) -> Any:
        if spec.kind == "points":
            if not isinstance(node.value, list) or len(node.value) != 2:
                self.errors.add(
                    f"{what} must be a list of two points, such as [bob, ground]", node.loc
                )
                return None
            points = [self.point(item, what) for item in node.value]
            if points[0] is None or points[1] is None:
                return None
            if points[0] == points[1]:
                self.errors.add(f"{what}: both ends are the same point", node.loc)
                return None
            return points[0], points[1]
        if spec.kind == "point":
            return self.point(node, what)
        if spec.kind == "body":
            return self.body_name(node, what)
        direction = self.vector(node, self.namespace, what)
        if direction is not None and not _unit(direction):
            self.errors.add(f"{what} must be a unit vector, such as [1, 0]", node.loc)
            return None
        return direction


def _unit(vector: Pair) -> bool:
    """Whether ``vector`` has length 1 ([1, 0], [cos(theta), sin(theta)])."""
    return bool(sympy.trigsimp(sympy.expand(vector[0] ** 2 + vector[1] ** 2)) == 1)
