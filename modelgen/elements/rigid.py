"""Rigid connections as kinematic constraints: a massless rigid link (two bodies move as one)
and a pulley with an inextensible rope (the Atwood machine).

A rigid link ``between: [x1, x2]`` makes x2 = x1 (x2 = -x1 when the two count motion opposite
ways along their line); a pulley's rope makes the ends move opposite ways, y2 = -y1 when both
count upward. The law eliminates one coordinate as for a gear: the two inertias then add, one
kinetic-energy store instead of two. A pulley with ``inertia: J`` and ``radius: r`` turns with
the rope, theta = y1/r: its inertia, reflected to the rope, is a load -(J/r^2) y1'' on the first
end.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, ClassVar

import sympy

from modelgen.elements.base import FieldSpec, Force, register
from modelgen.elements.coupling import Constraint
from modelgen.errors import Location, SpecError
from modelgen.expr import symbols
from modelgen.expr.printer import to_display

_KEEP = FieldSpec(
    "keep",
    "coordinate",
    "the coordinate the model keeps (default: the first end); the other is eliminated",
    required=False,
)


@register
@dataclass(frozen=True)
class RigidLink(Constraint):
    kind = "rigid_link"
    aliases = ("rigid_rod",)
    ratio_field = "ratio"
    summary = (
        "massless rigid link: the two ends move together, x2 = x1 (their inertias add; "
        "x2 = -x1 when they count motion opposite ways)"
    )
    fields = (
        FieldSpec(
            "between",
            "ends",
            "[x1, x2]: two coordinates of one kind (translations, or angles) that move together",
            example=["x1", "x2"],
        ),
        _KEEP,
    )
    example: ClassVar[dict[str, Any]] = {"type": "rigid_link", "between": ["x1", "x2"]}

    ratio: sympy.Expr = sympy.S.One

    def relation(self) -> tuple[str, str, sympy.Expr]:
        return self.between[1].name, self.between[0].name, sympy.S.One

    def signed_relation(self, sense: int) -> tuple[str, str, sympy.Expr]:
        return self.between[1].name, self.between[0].name, sympy.Integer(sense)


@register
@dataclass(frozen=True)
class Pulley(Constraint):
    kind = "pulley"
    ratio_field = "ratio"
    summary = (
        "pulley with an inextensible rope: its ends move opposite ways, y2 = -y1 when both "
        "count upward; with inertia J and radius r the pulley's inertia J/r^2 is reflected"
    )
    fields = (
        FieldSpec(
            "between",
            "ends",
            "[y1, y2]: the rope's two ends (the bodies hanging from it)",
            example=["y1", "y2"],
        ),
        FieldSpec("radius", "parameters", "the pulley's radius r", required=False),
        FieldSpec(
            "inertia",
            "parameters",
            "the pulley's moment of inertia J about its axle (needs radius)",
            required=False,
        ),
        _KEEP,
    )
    example: ClassVar[dict[str, Any]] = {
        "type": "pulley",
        "between": ["y1", "y2"],
        "radius": "r",
        "inertia": "J",
    }

    ratio: sympy.Expr = sympy.S.NegativeOne
    radius: sympy.Expr | None = None
    inertia: sympy.Expr | None = None

    @classmethod
    def create(cls, type_name: str, loc: Location, values: dict[str, Any]) -> Pulley:
        element = super().create(type_name, loc, values)
        assert isinstance(element, Pulley)
        if element.inertia is not None and element.radius is None:
            raise SpecError(
                f"a {type_name} with an inertia needs its 'radius': the rope turns it by "
                "theta = y1/r",
                loc,
            )
        for value in (element.radius, element.inertia):
            if value is not None and value.has(symbols.t):
                raise SpecError(f"the radius and inertia of a {type_name} must be constant", loc)
        return element

    def relation(self) -> tuple[str, str, sympy.Expr]:
        return self.between[1].name, self.between[0].name, sympy.S.NegativeOne

    def signed_relation(self, sense: int) -> tuple[str, str, sympy.Expr]:
        return self.between[1].name, self.between[0].name, sympy.Integer(-sense)

    def loads(self, inertias: Mapping[str, sympy.Expr | None]) -> tuple[Force, ...]:
        if self.inertia is None or self.radius is None:
            return ()
        first = self.between[0].name
        reflected = self.inertia / self.radius**2
        return (
            Force(
                first,
                -reflected * symbols.signal(first, 2),
                f"pulley inertia {to_display(self.inertia)} (reflected: {to_display(reflected)})",
                self.kind,
            ),
        )
