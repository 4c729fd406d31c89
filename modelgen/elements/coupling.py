"""Elements that couple domains or coordinates: the DC motor (circuit <-> rotor), the ideal gear,
the rack and pinion and the lever (kinematic constraints between two coordinates).

A DC motor's armature is a branch ``between: [n1, n2]`` of the circuit: with the armature
current i flowing from n1 to n2 it puts the back emf e(n1) - e(n2) = Ke*theta' in the loop and
the torque Kt*i on its ``shaft`` coordinate (armature resistance and inductance are separate
resistor and inductor elements). Quantities: i_X (armature current), v_X (back emf), tau_X
(torque).

A constraint ties two coordinates by a constant ratio: a gear ``between: [theta1, theta2]``
with ``ratio: n`` means theta1 = n*theta2; a rack and pinion ``between: [theta, x]`` with
``radius: r`` means x = r*theta; a lever ``between: [theta, x]`` with ``arm: l`` means
x = l*theta (small angles). The law eliminates one coordinate (``keep`` names the other; by
default the first end is kept) and adds its balance, scaled by the ratio, to the kept one's:
the ideal constraint force does no net work.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, ClassVar

import sympy

from modelgen.elements.base import Element, FieldSpec, Force, register
from modelgen.elements.electrical import NAME, NODES, CircuitElement
from modelgen.elements.pathway import End
from modelgen.errors import Location, SpecError
from modelgen.expr import symbols
from modelgen.expr.printer import to_display, to_text


@register
@dataclass(frozen=True)
class DcMotor(CircuitElement):
    kind = "dc_motor"
    aliases = ("motor",)
    domain: ClassVar[str] = "coupling"
    letter = "M"
    quantities = ("i", "v", "tau")
    summary = (
        "armature of a DC motor: back emf Ke*theta' in the circuit, torque Kt*i on the "
        "shaft; quantities i_X, v_X, tau_X"
    )
    fields = (
        NAME,
        NODES,
        FieldSpec("shaft", "coordinate", "the rotor's angle coordinate", example="theta"),
        FieldSpec("Ke", "parameters", "back-emf constant (V*s/rad)", example="Ke"),
        FieldSpec("Kt", "parameters", "torque constant (N*m/A)", example="Kt"),
    )
    example: ClassVar[dict[str, Any]] = {
        "type": "dc_motor",
        "name": "M1",
        "between": ["c", "ground"],
        "shaft": "theta",
        "Ke": "Ke",
        "Kt": "Kt",
    }

    shaft: str = ""
    Ke: sympy.Expr = sympy.S.One
    Kt: sympy.Expr = sympy.S.One

    @property
    def label(self) -> str:
        return f"back emf of motor {self.name} ({to_display(self.Ke)})"

    def back_emf(self) -> sympy.Expr:
        return self.Ke * symbols.signal(self.shaft, 1)

    def back_flux(self) -> sympy.Expr:
        """The integral of the back emf: the armature's flux linkage Ke*theta."""
        return self.Ke * symbols.signal(self.shaft, 0)


@dataclass(frozen=True)
class Constraint(Element):
    """Two coordinates tied by a constant ratio: ``eliminated = ratio * kept``."""

    domain: ClassVar[str] = "coupling"
    ratio_field: ClassVar[str]

    between: tuple[End, End] = (End("", "ground"), End("", "ground"))
    keep: str | None = None

    @classmethod
    def create(cls, type_name: str, loc: Location, values: dict[str, Any]) -> Element:
        element = super().create(type_name, loc, values)
        assert isinstance(element, Constraint)
        first, second = element.between
        if second.kind != "coordinate":
            raise SpecError(f"a {type_name} ties two coordinates; '{second.name}' is not one", loc)
        if element.keep is not None and element.keep not in (first.name, second.name):
            raise SpecError(
                f"'keep' of a {type_name} must be one of its ends, {first.name} "
                f"or {second.name}, not '{element.keep}'",
                loc,
            )
        if element.factor().has(symbols.t):
            raise SpecError(f"the {cls.ratio_field} of a {type_name} must be constant", loc)
        return element

    def factor(self) -> sympy.Expr:
        value = getattr(self, self.ratio_field)
        assert isinstance(value, sympy.Expr)
        return value

    def relation(self) -> tuple[str, str, sympy.Expr]:
        """(a, b, g) with a = g*b, in the element's own statement."""
        raise NotImplementedError

    def signed_relation(self, sense: int) -> tuple[str, str, sympy.Expr]:
        """The relation for ends that count motion the same way (sense 1) or opposite ways
        (-1) along their line. A gear's statement already holds its reversal: it ignores it."""
        return self.relation()

    def loads(self, inertias: Mapping[str, sympy.Expr | None]) -> tuple[Force, ...]:
        """Loads the constraint itself puts on its ends (a pulley's reflected inertia)."""
        return ()

    def kept(self) -> str:
        return self.keep or self.between[0].name

    def describe(self) -> str:
        a, b, g = self.relation()
        return f"{a} = {to_text(g * symbols.signal(b))}"


_ENDS_ROTATION = FieldSpec(
    "between", "ends", "[theta, x]: the angle and the translation it drives", example=["theta", "x"]
)
_KEEP = FieldSpec(
    "keep",
    "coordinate",
    "the coordinate the model keeps (default: the first end); the other is eliminated",
    required=False,
)


@register
@dataclass(frozen=True)
class Gear(Constraint):
    kind = "gear"
    aliases = ("ideal_gear",)
    ratio_field = "ratio"
    summary = "ideal gear pair: theta1 = ratio*theta2 (ratio = N2/N1, the speed reduction)"
    fields = (
        FieldSpec(
            "between",
            "ends",
            "[theta1, theta2]: the driving and driven shaft angles",
            example=["theta1", "theta2"],
        ),
        FieldSpec("ratio", "parameters", "gear ratio n: theta1 = n*theta2", example="n"),
        _KEEP,
    )
    example: ClassVar[dict[str, Any]] = {
        "type": "gear",
        "ratio": "n",
        "between": ["theta1", "theta2"],
    }

    ratio: sympy.Expr = sympy.S.One

    def relation(self) -> tuple[str, str, sympy.Expr]:
        return self.between[0].name, self.between[1].name, self.ratio


@register
@dataclass(frozen=True)
class RackAndPinion(Constraint):
    kind = "rack_and_pinion"
    ratio_field = "radius"
    summary = "rack and pinion: x = radius*theta (pinion angle theta, rack displacement x)"
    fields = (
        _ENDS_ROTATION,
        FieldSpec("radius", "parameters", "pitch radius r of the pinion", example="r"),
        _KEEP,
    )
    example: ClassVar[dict[str, Any]] = {
        "type": "rack_and_pinion",
        "radius": "r",
        "between": ["theta", "x"],
    }

    radius: sympy.Expr = sympy.S.One

    def relation(self) -> tuple[str, str, sympy.Expr]:
        return self.between[1].name, self.between[0].name, self.radius


@register
@dataclass(frozen=True)
class Lever(Constraint):
    kind = "lever"
    ratio_field = "arm"
    summary = (
        "rigid lever about a pivot: x = arm*theta at the arm's end (small angles), or between "
        "two translations on opposite sides of the pivot x2 = -(arm2/arm)*x1"
    )
    fields = (
        FieldSpec(
            "between",
            "ends",
            "[theta, x]: the lever's angle and a translation it drives; or [x1, x2]: two "
            "translations (with arm2)",
            example=["theta", "x"],
        ),
        FieldSpec(
            "arm",
            "parameters",
            "distance l from the pivot to the point that moves by x (to x1, with arm2)",
            example="l",
        ),
        FieldSpec(
            "arm2",
            "parameters",
            "between two translations: the distance from the pivot to x2, on the other side",
            required=False,
        ),
        _KEEP,
    )
    example: ClassVar[dict[str, Any]] = {"type": "lever", "arm": "l", "between": ["theta", "x"]}

    arm: sympy.Expr = sympy.S.One
    arm2: sympy.Expr | None = None

    def relation(self) -> tuple[str, str, sympy.Expr]:
        if self.arm2 is not None:  # the ends move opposite ways, in the ratio of the arms
            return self.between[1].name, self.between[0].name, -self.arm2 / self.arm
        return self.between[1].name, self.between[0].name, self.arm

    def signed_relation(self, sense: int) -> tuple[str, str, sympy.Expr]:
        a, b, ratio = self.relation()
        return a, b, ratio * sense if self.arm2 is not None else ratio
