"""Liquid-level (fluid) network elements: the same graph as a circuit, with the head h (level, or
pressure over rho g) as the effort and the volume flow q as the flow (Ogata ch. 4, Palm ch. 7).

A ``between: [n1, n2]`` element has the head difference h = h(n1) - h(n2) and the flow q through
it from n1 to n2; 'ground' is the open surface (zero head). Quantities: h_X and q_X; each node n
names its head h_n.
  tank                A h' = q (cross-section A; a capacitance C = A in head units)
  laminar_resistance  q = h/R (laminar pipe or porous plug)
  orifice             q = a sqrt(2 g h) (turbulent, Torricelli), or a ``law`` q(delta) in the
                      head difference delta
  inertance           h = I q' (the fluid in a long pipe, I = L/(g A_pipe))
  flow_source, pump   a flow q driven from n1 to n2 ([ground, a] fills node a)
  pressure_source     h(n1) - h(n2) = value (a head held by a reservoir or a pump's pressure)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, ClassVar

import sympy

from modelgen.elements.base import FieldSpec, register
from modelgen.elements.electrical import (
    Capacitor,
    Inductor,
    Resistor,
)
from modelgen.elements.pathway import DELTA
from modelgen.elements.sources import CurrentSource, VoltageSource
from modelgen.errors import Location, SpecError
from modelgen.expr import symbols
from modelgen.expr.printer import to_display

# The classes below narrow their bases' fields, quantities and exclusive tuples, which mypy
# infers as fixed-length: hence the assignment ignores.
FLUID_NAME = FieldSpec(
    "name",
    "text",
    "the element's name (T1, R1, P1, ...); outputs use its quantities h_T1 (the head "
    "h(n1) - h(n2) across it, a pressure over rho g: a tank's level) and q_T1 (the volume "
    "flow through it)",
    example="T1",
)
FLUID_NODES = FieldSpec(
    "between",
    "nodes",
    "its two nodes [n1, n2] ('ground' is the open surface): h = h(n1) - h(n2), and the "
    "flow q runs from n1 to n2 through it",
    example=["a", "ground"],
)


class Fluid:
    """The fluid domain's names for the effort and the flow."""

    domain: ClassVar[str] = "fluid"
    effort: ClassVar[str] = "h"
    flow: ClassVar[str] = "q"


@register
@dataclass(frozen=True)
class Tank(Fluid, Capacitor):
    kind = "tank"
    quantities = ("h", "q")  # type: ignore[assignment]
    summary = "tank A h' = q (cross-section A, or a capacitance C); quantities h_X, q_X"
    fields = (
        FLUID_NAME,
        FLUID_NODES,
        FieldSpec("A", "parameters", "cross-section area (m^2)", required=False, example="A"),
        FieldSpec("C", "parameters", "fluid capacitance (m^2 in head units)", required=False),
    )
    example: ClassVar[dict[str, Any]] = {
        "type": "tank",
        "name": "T1",
        "A": "A",
        "between": ["a", "ground"],
    }
    exclusive = ("A", "C")

    A: sympy.Expr | None = None

    @classmethod
    def create(cls, type_name: str, loc: Location, values: dict[str, Any]) -> Any:
        if "A" in values:
            values = {**values, "C": values["A"]}
        return super().create(type_name, loc, values)

    @property
    def label(self) -> str:
        return f"tank {self.name} ({to_display(self.C)})"


@register
@dataclass(frozen=True)
class LaminarResistance(Fluid, Resistor):
    kind = "laminar_resistance"
    quantities = ("h", "q")
    summary = "laminar flow resistance q = h/R; quantities h_X, q_X"
    fields = (  # type: ignore[assignment]
        FLUID_NAME,
        FLUID_NODES,
        FieldSpec("R", "parameters", "resistance (s/m^2)", example="R"),
    )
    example: ClassVar[dict[str, Any]] = {
        "type": "laminar_resistance",
        "name": "R1",
        "R": "R",
        "between": ["a", "ground"],
    }
    exclusive = ()

    @property
    def label(self) -> str:
        return f"laminar resistance {self.name} ({to_display(self.R)})"


@register
@dataclass(frozen=True)
class Orifice(Fluid, Resistor):
    kind = "orifice"
    quantities = ("h", "q")
    summary = (
        "orifice q = a sqrt(2 g h) (Torricelli), or a law q(delta) in the head difference "
        "delta; quantities h_X, q_X"
    )
    fields = (
        FLUID_NAME,
        FLUID_NODES,
        FieldSpec(
            "a",
            "parameters",
            "effective area (discharge coefficient times area)",
            required=False,
            example="a",
        ),
        FieldSpec("g", "parameters", "gravitational acceleration", required=False, example="g"),
        FieldSpec("law", "law", "flow as a function of the head difference delta", required=False),
    )
    example: ClassVar[dict[str, Any]] = {
        "type": "orifice",
        "name": "O1",
        "a": "a",
        "g": "g",
        "between": ["a", "ground"],
    }
    exclusive = ("a", "law")

    a: sympy.Expr | None = None
    g: sympy.Expr | None = None

    def check(self) -> None:
        if self.law is not None and self.law.has(symbols.signal(DELTA, 1)):
            raise SpecError(
                f"the law of orifice {self.name} is a flow as a function of the head difference "
                "delta only, not of delta'",
                self.loc,
            )
        if self.law is None and self.g is None:
            raise SpecError(f"orifice {self.name} needs 'g' with its area 'a'", self.loc)

    def flow_of(self, head: sympy.Expr) -> sympy.Expr:
        """q for the head difference h (positive from n1 to n2)."""
        if self.law is not None:
            return self.law.xreplace({symbols.signal(DELTA): head})
        return self.a * sympy.sqrt(2 * self.g * head)  # type: ignore[operator]

    @property
    def label(self) -> str:
        if self.law is not None:
            return f"orifice {self.name} ({to_display(self.law)})"
        return f"orifice {self.name} ({to_display(self.a)} sqrt(2 {to_display(self.g)} Δh))"


@register
@dataclass(frozen=True)
class Inertance(Fluid, Inductor):
    kind = "inertance"
    quantities = ("h", "q")
    summary = "fluid inertance h = I q' (a long pipe, I = L/(g A)); quantities h_X, q_X"
    fields = (
        FLUID_NAME,
        FLUID_NODES,
        FieldSpec("I", "parameters", "inertance (s^2/m^2)", example="I"),
    )
    example: ClassVar[dict[str, Any]] = {
        "type": "inertance",
        "name": "P1",
        "I": "I",
        "between": ["a", "b"],
    }

    I: sympy.Expr = sympy.S.One

    @classmethod
    def create(cls, type_name: str, loc: Location, values: dict[str, Any]) -> Any:
        return super().create(type_name, loc, {**values, "L": values.get("I", sympy.S.One)})

    @property
    def label(self) -> str:
        return f"inertance {self.name} ({to_display(self.I)})"


@register
@dataclass(frozen=True)
class FlowSource(Fluid, CurrentSource):
    kind = "flow_source"
    aliases = ("pump",)
    quantities = ("h",)
    summary = "volume flow driven from n1 to n2 ([ground, a] fills node a); quantity h_X"
    fields = (
        FLUID_NAME,
        FLUID_NODES,
        FieldSpec(
            "value", "expression", "its flow (m^3/s), from an input or disturbance", example="q_in"
        ),
    )
    example: ClassVar[dict[str, Any]] = {
        "type": "flow_source",
        "name": "Q1",
        "value": "q_in",
        "between": ["ground", "a"],
    }

    @property
    def label(self) -> str:
        return f"{self.type_name.replace('_', ' ')} {self.name} ({to_display(self.value)})"


@register
@dataclass(frozen=True)
class PressureSource(Fluid, VoltageSource):
    kind = "pressure_source"
    quantities = ("q",)
    summary = "head h(n1) - h(n2) = value (pressure over rho g); quantity q_X"
    fields = (
        FLUID_NAME,
        FLUID_NODES,
        FieldSpec(
            "value", "expression", "its head (m), from an input or disturbance", example="h_s"
        ),
    )
    example: ClassVar[dict[str, Any]] = {
        "type": "pressure_source",
        "name": "S1",
        "value": "h_s",
        "between": ["a", "ground"],
    }

    @property
    def label(self) -> str:
        return f"pressure source {self.name} ({to_display(self.value)})"
