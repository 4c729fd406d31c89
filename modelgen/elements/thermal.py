"""Thermal network elements: the same graph as a circuit, with temperature as the effort and
heat flow as the flow (variables: element or node; Ogata ch. 4, Palm ch. 7).

A ``between: [n1, n2]`` element has the temperature difference T = T(n1) - T(n2) and the heat
flow q through it from n1 to n2; 'ground' is the ambient (reference) temperature. Quantities:
T_X (temperature difference) and q_X (heat flow); each node n names its temperature T_n.
  thermal_capacitance  C T' = q (a body of heat capacity C = m c, at T(n1) - T(n2))
  thermal_resistance   q = T/R (conduction R = L/(k A), convection R = 1/(h A))
  heat_source          a heat flow q driven from n1 to n2 ([ground, a] heats node a)
  temperature_source   T(n1) - T(n2) = value (a bath or an ambient that varies)
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, ClassVar

from modelgen.elements.base import FieldSpec, register
from modelgen.elements.electrical import (
    Capacitor,
    Resistor,
)
from modelgen.elements.sources import CurrentSource, VoltageSource
from modelgen.expr.printer import to_display

# The classes below narrow their bases' fields, quantities and exclusive tuples, which mypy
# infers as fixed-length: hence the assignment ignores.
THERMAL_NAME = FieldSpec(
    "name",
    "text",
    "the element's name (C1, R1, Q1, ...); outputs use its quantities T_C1 (the temperature "
    "difference T(n1) - T(n2) across it: a capacitance's temperature above the ambient) "
    "and q_C1 (the heat flow through it)",
    example="C1",
)
THERMAL_NODES = FieldSpec(
    "between",
    "nodes",
    "its two nodes [n1, n2] ('ground' is the ambient): T = T(n1) - T(n2), and the heat "
    "flow q runs from n1 to n2 through it",
    example=["a", "ground"],
)


class Thermal:
    """The thermal domain's names for the effort and the flow."""

    domain: ClassVar[str] = "thermal"
    effort: ClassVar[str] = "T"
    flow: ClassVar[str] = "q"


@register
@dataclass(frozen=True)
class ThermalCapacitance(Thermal, Capacitor):
    kind = "thermal_capacitance"
    quantities = ("T", "q")  # type: ignore[assignment]
    summary = "thermal capacitance C T' = q (heat capacity m c); quantities T_X, q_X"
    fields = (  # type: ignore[assignment]
        THERMAL_NAME,
        THERMAL_NODES,
        FieldSpec("C", "parameters", "heat capacity (J/K)", example="C"),
    )
    example: ClassVar[dict[str, Any]] = {
        "type": "thermal_capacitance",
        "name": "C1",
        "C": "C",
        "between": ["a", "ground"],
    }
    exclusive = ()  # type: ignore[assignment]

    @property
    def label(self) -> str:
        return f"thermal capacitance {self.name} ({to_display(self.C)})"


@register
@dataclass(frozen=True)
class ThermalResistance(Thermal, Resistor):
    kind = "thermal_resistance"
    quantities = ("T", "q")
    summary = (
        "thermal resistance q = T/R (conduction L/(k A) or convection 1/(h A)); quantities T_X, q_X"
    )
    fields = (  # type: ignore[assignment]
        THERMAL_NAME,
        THERMAL_NODES,
        FieldSpec("R", "parameters", "thermal resistance (K/W)", example="R"),
    )
    example: ClassVar[dict[str, Any]] = {
        "type": "thermal_resistance",
        "name": "R1",
        "R": "R",
        "between": ["a", "b"],
    }
    exclusive = ()

    @property
    def label(self) -> str:
        return f"thermal resistance {self.name} ({to_display(self.R)})"


@register
@dataclass(frozen=True)
class HeatSource(Thermal, CurrentSource):
    kind = "heat_source"
    quantities = ("T",)
    summary = "heat flow driven from n1 to n2 ([ground, a] heats node a); quantity T_X"
    fields = (
        THERMAL_NAME,
        THERMAL_NODES,
        FieldSpec(
            "value", "expression", "its heat flow (W), from an input or disturbance", example="q_in"
        ),
    )
    example: ClassVar[dict[str, Any]] = {
        "type": "heat_source",
        "name": "Q1",
        "value": "q_in",
        "between": ["ground", "a"],
    }

    @property
    def label(self) -> str:
        return f"heat source {self.name} ({to_display(self.value)})"


@register
@dataclass(frozen=True)
class TemperatureSource(Thermal, VoltageSource):
    kind = "temperature_source"
    quantities = ("q",)
    summary = "temperature T(n1) - T(n2) = value (an ambient or bath); quantity q_X"
    fields = (
        THERMAL_NAME,
        THERMAL_NODES,
        FieldSpec(
            "value",
            "expression",
            "its temperature (K), from an input or disturbance",
            example="T_a",
        ),
    )
    example: ClassVar[dict[str, Any]] = {
        "type": "temperature_source",
        "name": "Ta",
        "value": "T_a",
        "between": ["a", "ground"],
    }

    @property
    def label(self) -> str:
        return f"temperature source {self.name} ({to_display(self.value)})"
