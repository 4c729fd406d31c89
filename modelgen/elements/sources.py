"""The ideal sources of a circuit: a voltage source keeps e(plus) - e(minus) = value, a current
source drives value through itself from n1 to n2 (the sign convention of ``elements.electrical``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, ClassVar

import sympy

from modelgen.elements.base import FieldSpec, register
from modelgen.elements.electrical import NAME, CircuitElement
from modelgen.expr.printer import to_display


@register
@dataclass(frozen=True)
class VoltageSource(CircuitElement):
    kind = "voltage_source"
    letter = "V"
    quantities = ("i",)
    summary = (
        "ideal voltage source, e(n1) - e(n2) = value (n1 is the + terminal); "
        "quantity i_X (its current, n1 to n2 through it)"
    )
    fields = (
        NAME,
        FieldSpec(
            "between", "nodes", "[plus, minus]: its + and - terminals", example=["a", "ground"]
        ),
        FieldSpec("value", "expression", "its voltage, from an input or disturbance", example="v"),
    )
    example: ClassVar[dict[str, Any]] = {
        "type": "voltage_source",
        "name": "V1",
        "value": "v",
        "between": ["a", "ground"],
    }

    value: sympy.Expr = sympy.S.Zero

    @property
    def label(self) -> str:
        return f"voltage source {self.name} ({to_display(self.value)})"


@register
@dataclass(frozen=True)
class CurrentSource(CircuitElement):
    kind = "current_source"
    letter = "I"
    quantities = ("v",)
    summary = (
        "ideal current source driving value through itself from n1 to n2 "
        "([ground, a] feeds node a); quantity v_X (the voltage across it)"
    )
    fields = (
        NAME,
        FieldSpec(
            "between",
            "nodes",
            "[from, to]: the current flows through the source from the first node to the second",
            example=["ground", "a"],
        ),
        FieldSpec("value", "expression", "its current, from an input or disturbance", example="i"),
    )
    example: ClassVar[dict[str, Any]] = {
        "type": "current_source",
        "name": "I1",
        "value": "i",
        "between": ["ground", "a"],
    }

    value: sympy.Expr = sympy.S.Zero

    @property
    def label(self) -> str:
        return f"current source {self.name} ({to_display(self.value)})"
