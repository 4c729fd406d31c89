"""Translational and rotational elements (Lecture 2, Table 2) and their loads on the bodies.

Springs, dampers, friction and the inerter act on the *relative* displacement, velocity or
acceleration of their two ends (see ``pathway``: the first end's motion minus the second's);
the force on the first end opposes it and the second end feels the reaction. A torsional
spring or rotational damper is the same element in angle and angular velocity.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, ClassVar

import sympy

from modelgen.elements.base import FieldSpec, Force, MechanicalElement, register
from modelgen.elements.pathway import ENDS, LABEL, NAME, LinearOrLaw, TwoEnded
from modelgen.expr.printer import to_display


@register
@dataclass(frozen=True)
class Spring(LinearOrLaw):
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
        LABEL,
        NAME,
    )
    example: ClassVar[dict[str, Any]] = {"type": "spring", "k": "k", "between": ["q", "ground"]}
    exclusive = ("k", "law")
    coefficient = "k"
    order = 0

    k: sympy.Expr | None = None


@register
@dataclass(frozen=True)
class Damper(LinearOrLaw):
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
        LABEL,
        NAME,
    )
    example: ClassVar[dict[str, Any]] = {"type": "damper", "b": "b", "between": ["q", "ground"]}
    exclusive = ("b", "law")
    coefficient = "b"
    order = 1

    b: sympy.Expr | None = None


@register
@dataclass(frozen=True)
class CoulombFriction(TwoEnded):
    kind = "coulomb_friction"
    aliases = ("friction",)
    summary = "idealized Coulomb friction F = F0*sgn(delta'), opposing the relative velocity"
    fields = (
        ENDS,
        FieldSpec("F0", "parameters", "friction force magnitude at nonzero velocity", example="F0"),
        LABEL,
    )
    example: ClassVar[dict[str, Any]] = {
        "type": "coulomb_friction",
        "F0": "F0",
        "between": ["q", "ground"],
    }

    F0: sympy.Expr = sympy.S.Zero

    def force_law(self) -> tuple[sympy.Expr, str]:
        value = self.F0 * sympy.sign(self.pathway.stretch(1))
        return value, f"Coulomb friction {to_display(self.F0)}"


@register
@dataclass(frozen=True)
class Inerter(TwoEnded):
    kind = "inerter"
    summary = "inerter F = b*delta'', proportional to the relative acceleration of its two ends"
    fields = (
        ENDS,
        FieldSpec(
            "b", "parameters", "inertance (kg; kg*m^2 for a rotational inerter)", example="b"
        ),
        LABEL,
    )
    example: ClassVar[dict[str, Any]] = {"type": "inerter", "b": "b", "between": ["q", "ground"]}

    b: sympy.Expr = sympy.S.Zero

    def force_law(self) -> tuple[sympy.Expr, str]:
        return self.b * self.pathway.stretch(2), f"inerter {to_display(self.b)}"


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
    example: ClassVar[dict[str, Any]] = {"type": "force", "value": "u", "on": "q"}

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
    example: ClassVar[dict[str, Any]] = {"type": "weight", "on": "q", "g": "g"}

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
