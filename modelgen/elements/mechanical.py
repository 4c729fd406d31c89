"""Translational and rotational elements (Lecture 2, Table 2) and their loads on the bodies.

Springs, dampers and friction act on the *relative* displacement and velocity of their two
ends (the first end's motion minus the second's); the force on the first end opposes it and the
second end feels the reaction. A torsional spring or rotational damper is the same element in
angle and angular velocity.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import sympy

from modelgen.elements.base import FieldSpec, Force, MechanicalElement, register
from modelgen.expr import symbols
from modelgen.expr.printer import to_display

DELTA = "delta"  # the relative displacement in a force law; delta' is its rate


@dataclass(frozen=True)
class End:
    """One end of a two-terminal element: a coordinate, the ground, or a prescribed motion."""

    name: str
    kind: str  # "coordinate", "ground" or "signal"

    def position(self, order: int = 0) -> sympy.Expr:
        return sympy.S.Zero if self.kind == "ground" else symbols.signal(self.name, order)


ENDS = FieldSpec(
    "between",
    "ends",
    "the two ends: coordinates, 'ground', or an input or "
    "disturbance that prescribes the motion of that end",
    example=["q", "ground"],
)


def _reactions(
    ends: tuple[End, End], opposing: sympy.Expr, label: str, kind: str
) -> tuple[Force, ...]:
    """-F on the first end and +F on the second (when it is a body)."""
    first, second = ends
    forces = [Force(first.name, -opposing, label, kind)]
    if second.kind == "coordinate":
        forces.append(Force(second.name, opposing, label, kind))
    return tuple(forces)


def _stretch(ends: tuple[End, End], order: int) -> sympy.Expr:
    return ends[0].position(order) - ends[1].position(order)


def _law_value(law: sympy.Expr, ends: tuple[End, End]) -> sympy.Expr:
    return law.xreplace(
        {symbols.signal(DELTA, 0): _stretch(ends, 0), symbols.signal(DELTA, 1): _stretch(ends, 1)}
    )


@register
@dataclass(frozen=True)
class Spring(MechanicalElement):
    kind = "spring"
    aliases = ("torsional_spring",)
    summary = (
        "linear or nonlinear spring F = k*delta (or a law of delta), delta = relative displacement"
    )
    fields = (
        ENDS,
        FieldSpec("k", "parameters", "stiffness (linear spring)", required=False, example="k"),
        FieldSpec(
            "law",
            "law",
            "restoring force as a function of the stretch delta "
            "(nonlinear spring), e.g. k1*delta + k3*delta^3",
            required=False,
            example="k1*delta + k3*delta^3",
        ),
        FieldSpec("label", "text", "what the element is, in words", required=False, default=""),
    )
    example = {"type": "spring", "k": "k", "between": ["q", "ground"]}
    exclusive = ("k", "law")

    between: tuple[End, End] = (End("", "ground"), End("", "ground"))
    k: sympy.Expr | None = None
    law: sympy.Expr | None = None
    label: str = ""

    def forces(self, inertias: Mapping[str, sympy.Expr]) -> tuple[Force, ...]:
        if self.law is not None:
            value = _law_value(self.law, self.between)
            label = f"{self.type_name.replace('_', ' ')} {to_display(self.law)}"
        else:
            assert self.k is not None
            value = self.k * _stretch(self.between, 0)
            label = f"{self.type_name.replace('_', ' ')} {to_display(self.k)}"
        return _reactions(self.between, value, self.label or label, self.kind)


@register
@dataclass(frozen=True)
class Damper(MechanicalElement):
    kind = "damper"
    aliases = ("rotational_damper", "dashpot")
    summary = "viscous damper F = b*delta' (or a law of delta'), delta' = relative velocity"
    fields = (
        ENDS,
        FieldSpec("b", "parameters", "viscous damping coefficient", required=False, example="b"),
        FieldSpec(
            "law",
            "law",
            "damping force as a function of the relative velocity delta' "
            "(nonlinear damper), e.g. c*delta'*abs(delta')",
            required=False,
        ),
        FieldSpec("label", "text", "what the element is, in words", required=False, default=""),
    )
    example = {"type": "damper", "b": "b", "between": ["q", "ground"]}
    exclusive = ("b", "law")

    between: tuple[End, End] = (End("", "ground"), End("", "ground"))
    b: sympy.Expr | None = None
    law: sympy.Expr | None = None
    label: str = ""

    def forces(self, inertias: Mapping[str, sympy.Expr]) -> tuple[Force, ...]:
        if self.law is not None:
            value = _law_value(self.law, self.between)
            label = f"{self.type_name.replace('_', ' ')} {to_display(self.law)}"
        else:
            assert self.b is not None
            value = self.b * _stretch(self.between, 1)
            label = f"{self.type_name.replace('_', ' ')} {to_display(self.b)}"
        return _reactions(self.between, value, self.label or label, self.kind)


@register
@dataclass(frozen=True)
class CoulombFriction(MechanicalElement):
    kind = "coulomb_friction"
    aliases = ("friction",)
    summary = "idealized Coulomb friction F = F0*sgn(delta'), opposing the relative velocity"
    fields = (
        ENDS,
        FieldSpec("F0", "parameters", "friction force magnitude at nonzero velocity", example="F0"),
        FieldSpec("label", "text", "what the element is, in words", required=False, default=""),
    )
    example = {"type": "coulomb_friction", "F0": "F0", "between": ["q", "ground"]}

    between: tuple[End, End] = (End("", "ground"), End("", "ground"))
    F0: sympy.Expr = sympy.S.Zero
    label: str = ""

    def forces(self, inertias: Mapping[str, sympy.Expr]) -> tuple[Force, ...]:
        value = self.F0 * sympy.sign(_stretch(self.between, 1))
        label = self.label or f"Coulomb friction {to_display(self.F0)}"
        return _reactions(self.between, value, label, self.kind)


@register
@dataclass(frozen=True)
class Load(MechanicalElement):
    kind = "force"
    aliases = ("torque",)
    summary = "a force (torque) on a body: a source from an input or disturbance, or any law"
    fields = (
        FieldSpec("on", "coordinate", "the coordinate of the body it acts on", example="q"),
        FieldSpec(
            "value", "expression", "the force, as an expression of any declared names", example="u"
        ),
        FieldSpec(
            "direction",
            "direction",
            "'positive' (along the coordinate, the default), 'negative', or a direction "
            "word on the coordinate's line (up, left, clockwise, ...)",
            required=False,
        ),
        FieldSpec("label", "text", "what the force is, in words", required=False, default=""),
    )
    example = {"type": "force", "value": "u", "on": "q"}

    on: str = ""
    value: sympy.Expr = sympy.S.Zero
    direction: str | None = None  # None: along the coordinate
    label: str = ""

    def forces(self, inertias: Mapping[str, sympy.Expr]) -> tuple[Force, ...]:
        sign = -1 if self.direction == "negative" else 1
        label = self.label or f"{self.type_name} {to_display(self.value)}"
        return (Force(self.on, sign * self.value, label, self.kind),)


@register
@dataclass(frozen=True)
class Weight(MechanicalElement):
    kind = "weight"
    aliases = ("gravity",)
    summary = (
        "the weight m*g of a body, a constant load acting down: its sign follows the "
        "coordinate's positive direction (up: -m*g, down: +m*g)"
    )
    fields = (
        FieldSpec("on", "coordinate", "the coordinate of the body", example="q"),
        FieldSpec("g", "parameters", "gravitational acceleration", example="g"),
        FieldSpec("mass", "parameters", "the mass (default: the body's inertia)", required=False),
        FieldSpec(
            "direction",
            "direction",
            "override of gravity's direction along the coordinate: 'positive', 'negative' "
            "or a direction word (default: down, signed by the coordinate's direction)",
            required=False,
        ),
    )
    example = {"type": "weight", "on": "q", "g": "g"}

    on: str = ""
    g: sympy.Expr = sympy.S.Zero
    mass: sympy.Expr | None = None
    direction: str | None = None  # None: down (the law signs it by the coordinate)

    def forces(self, inertias: Mapping[str, sympy.Expr]) -> tuple[Force, ...]:
        sign = 1 if self.direction == "positive" else -1
        mass = self.mass if self.mass is not None else inertias[self.on]
        return (
            Force(self.on, sign * mass * self.g, f"weight {to_display(mass * self.g)}", self.kind),
        )
