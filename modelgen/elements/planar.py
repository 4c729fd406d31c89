"""Elements of a planar spec (Lagrange's equations): springs and dampers between points, forces
on points, torques on body angles, and springs and dampers on angles.

Each element gives its energies and its virtual work, not forces on coordinates: a linear
spring its potential ½ k δ², a damper its Rayleigh dissipation ½ b δ'², a force or a nonlinear
spring the pairs (amount, displacement) whose virtual work Σ amount δ(displacement) is the
generalized force Q_i = Σ amount ∂displacement/∂q_i. The law resolves points and rates.
"""

from __future__ import annotations

from abc import abstractmethod
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any, ClassVar

import sympy

from modelgen.elements.base import Element, FieldSpec, register
from modelgen.expr import symbols
from modelgen.expr.printer import to_display

Pair = tuple[sympy.Expr, sympy.Expr]


@dataclass(frozen=True)
class Point:
    """A point of the plane: a body's centre (``body``), or a position [x, y] (ground: [0, 0])."""

    body: str = ""
    position: Pair | None = None

    def text(self) -> str:
        if self.body:
            return self.body
        assert self.position is not None
        if self.position == (sympy.S.Zero, sympy.S.Zero):
            return "ground"
        return f"[{to_display(self.position[0])}, {to_display(self.position[1])}]"


@dataclass(frozen=True)
class Geometry:
    """What the law gives an element: where a point is, a body's angle, and the time rate."""

    where: Callable[[Point], Pair]
    angle_of: Callable[[str], sympy.Expr]
    rate: Callable[[sympy.Expr], sympy.Expr]  # the total time derivative


@dataclass(frozen=True)
class EnergyLoad:
    """One element's share of T, V, D and of the generalized forces (as virtual work)."""

    label: str
    element: str
    potential: sympy.Expr = sympy.S.Zero
    dissipation: sympy.Expr = sympy.S.Zero
    work: tuple[Pair, ...] = ()  # (amount, displacement): Q_i += amount * ∂displacement/∂q_i


@dataclass(frozen=True)
class PlanarElement(Element):
    domain = "planar"

    @abstractmethod
    def loads(self, geometry: Geometry) -> tuple[EnergyLoad, ...]:
        """The element's energies and virtual work, its points resolved by ``geometry``."""


def _squared_distance(first: Pair, second: Pair) -> sympy.Expr:
    dx, dy = first[0] - second[0], first[1] - second[1]
    # sin² + cos² = 1 where it occurs (a bob on a rod), so a rod's length reads l, not a sum.
    return sympy.trigsimp(sympy.expand(dx**2 + dy**2))


def _length(first: Pair, second: Pair) -> sympy.Expr:
    squared = _squared_distance(first, second)
    return sympy.sqrt(sympy.factor(squared))


POINTS = FieldSpec(
    "between",
    "points",
    "the two points: body names (their centres), 'ground' (the origin) or positions [x, y]",
    example=["cart", "ground"],
)


@register
@dataclass(frozen=True)
class PointSpring(PlanarElement):
    kind = "point_spring"
    summary = (
        "a spring between two points of the plane: V = ½ k (d - length)^2 with d their "
        "distance, or a law of the stretch delta = d - length"
    )
    fields = (
        POINTS,
        FieldSpec("k", "parameters", "stiffness (linear spring)", required=False, example="k"),
        FieldSpec(
            "law",
            "law",
            "the tension as a function of the stretch delta (nonlinear spring)",
            required=False,
        ),
        FieldSpec(
            "length", "parameters", "its free length (default 0)", required=False, example="L0"
        ),
        FieldSpec("label", "text", "what the element is, in words", required=False, default=""),
    )
    example: ClassVar[dict[str, Any]] = {
        "type": "point_spring",
        "k": "k",
        "between": ["bob", "ground"],
        "length": "L0",
    }
    exclusive = ("k", "law")

    between: tuple[Point, Point] = (Point(), Point())
    k: sympy.Expr | None = None
    law: sympy.Expr | None = None
    length: sympy.Expr | None = None
    label: str = ""

    def loads(self, geometry: Geometry) -> tuple[EnergyLoad, ...]:
        first, second = (geometry.where(p) for p in self.between)
        ends = f"{self.between[0].text()}–{self.between[1].text()}"
        if self.length is None and self.law is None:
            assert self.k is not None
            potential = sympy.Rational(1, 2) * self.k * _squared_distance(first, second)
            label = self.label or f"spring {to_display(self.k)} ({ends})"
            return (EnergyLoad(label, self.kind, potential=potential),)
        stretch = _length(first, second) - (self.length or sympy.S.Zero)
        if self.law is None:
            assert self.k is not None
            label = self.label or f"spring {to_display(self.k)} ({ends})"
            potential = sympy.Rational(1, 2) * self.k * stretch**2
            return (EnergyLoad(label, self.kind, potential=potential),)
        tension = self.law.xreplace(
            {
                symbols.signal("delta", 0): stretch,
                symbols.signal("delta", 1): geometry.rate(stretch),
            }
        )
        label = self.label or f"spring {to_display(self.law)} ({ends})"
        return (EnergyLoad(label, self.kind, work=((-tension, stretch),)),)


@register
@dataclass(frozen=True)
class PointDamper(PlanarElement):
    kind = "point_damper"
    summary = (
        "a viscous damper between two points of the plane, along the line joining them: "
        "D = ½ b d'^2 with d their distance"
    )
    fields = (
        POINTS,
        FieldSpec("b", "parameters", "viscous damping coefficient", example="b"),
        FieldSpec("label", "text", "what the element is, in words", required=False, default=""),
    )
    example: ClassVar[dict[str, Any]] = {
        "type": "point_damper",
        "b": "b",
        "between": ["bob", "ground"],
    }

    between: tuple[Point, Point] = (Point(), Point())
    b: sympy.Expr = sympy.S.Zero
    label: str = ""

    def loads(self, geometry: Geometry) -> tuple[EnergyLoad, ...]:
        first, second = (geometry.where(p) for p in self.between)
        rate = geometry.rate(_length(first, second))
        label = self.label or (
            f"damper {to_display(self.b)} ({self.between[0].text()}–{self.between[1].text()})"
        )
        return (EnergyLoad(label, self.kind, dissipation=sympy.Rational(1, 2) * self.b * rate**2),)


@register
@dataclass(frozen=True)
class PointForce(PlanarElement):
    kind = "point_force"
    summary = "a force of the given value on a point, along a unit direction [dx, dy]"
    fields = (
        FieldSpec("at", "point", "where it acts: a body name or a position [x, y]", example="cart"),
        FieldSpec("value", "expression", "the force along the direction", example="F"),
        FieldSpec(
            "direction",
            "vector",
            "the unit vector it acts along, e.g. [1, 0] or [cos(theta), sin(theta)]",
            example=[1, 0],
        ),
        FieldSpec("label", "text", "what the force is, in words", required=False, default=""),
    )
    example: ClassVar[dict[str, Any]] = {
        "type": "point_force",
        "at": "cart",
        "value": "F",
        "direction": [1, 0],
    }

    at: Point = Point()
    value: sympy.Expr = sympy.S.Zero
    direction: Pair = (sympy.S.One, sympy.S.Zero)
    label: str = ""

    def loads(self, geometry: Geometry) -> tuple[EnergyLoad, ...]:
        x, y = geometry.where(self.at)
        work = tuple(
            (self.value * component, coordinate)
            for component, coordinate in zip(self.direction, (x, y))
            if component != 0
        )
        label = self.label or f"force {to_display(self.value)} on {self.at.text()}"
        return (EnergyLoad(label, self.kind, work=work),)


@register
@dataclass(frozen=True)
class BodyTorque(PlanarElement):
    kind = "body_torque"
    summary = "a torque on a body, counterclockwise: its virtual work is the torque times δ(angle)"
    fields = (
        FieldSpec("on", "body", "the body it turns (its angle)", example="beam"),
        FieldSpec("value", "expression", "the torque, counterclockwise", example="tau"),
        FieldSpec("label", "text", "what the torque is, in words", required=False, default=""),
    )
    example: ClassVar[dict[str, Any]] = {"type": "body_torque", "on": "beam", "value": "tau"}

    on: str = ""
    value: sympy.Expr = sympy.S.Zero
    label: str = ""

    def loads(self, geometry: Geometry) -> tuple[EnergyLoad, ...]:
        label = self.label or f"torque {to_display(self.value)} on {self.on}"
        return (EnergyLoad(label, self.kind, work=((self.value, geometry.angle_of(self.on)),)),)


@register
@dataclass(frozen=True)
class AngleSpring(PlanarElement):
    kind = "angle_spring"
    summary = "a torsional spring on an angle (an expression of the coordinates): V = ½ k angle^2"
    fields = (
        FieldSpec("angle", "expression", "the angle it twists", example="theta2 - theta1"),
        FieldSpec("k", "parameters", "torsional stiffness", example="k"),
        FieldSpec("label", "text", "what the element is, in words", required=False, default=""),
    )
    example: ClassVar[dict[str, Any]] = {
        "type": "angle_spring",
        "angle": "theta2 - theta1",
        "k": "k",
    }

    angle: sympy.Expr = sympy.S.Zero
    k: sympy.Expr = sympy.S.Zero
    label: str = ""

    def loads(self, geometry: Geometry) -> tuple[EnergyLoad, ...]:
        label = self.label or f"torsional spring {to_display(self.k)} on {to_display(self.angle)}"
        potential = sympy.Rational(1, 2) * self.k * self.angle**2
        return (EnergyLoad(label, self.kind, potential=potential),)


@register
@dataclass(frozen=True)
class AngleDamper(PlanarElement):
    kind = "angle_damper"
    summary = "a rotational damper on an angle (an expression of the coordinates): D = ½ b angle'^2"
    fields = (
        FieldSpec(
            "angle", "expression", "the angle whose rate it resists", example="theta2 - theta1"
        ),
        FieldSpec("b", "parameters", "rotational damping coefficient", example="b"),
        FieldSpec("label", "text", "what the element is, in words", required=False, default=""),
    )
    example: ClassVar[dict[str, Any]] = {
        "type": "angle_damper",
        "angle": "theta2 - theta1",
        "b": "b",
    }

    angle: sympy.Expr = sympy.S.Zero
    b: sympy.Expr = sympy.S.Zero
    label: str = ""

    def loads(self, geometry: Geometry) -> tuple[EnergyLoad, ...]:
        label = self.label or f"rotational damper {to_display(self.b)} on {to_display(self.angle)}"
        dissipation = sympy.Rational(1, 2) * self.b * geometry.rate(self.angle) ** 2
        return (EnergyLoad(label, self.kind, dissipation=dissipation),)
