"""Controlled sources and the operational amplifier: circuit elements whose voltage or current is
fixed by another voltage or current of the circuit (variables: element or node).

A voltage-controlled source senses the voltage e(a) - e(b) between the two nodes of its
``sense``; a current-controlled source senses the current i_X through the element X its
``sense`` names (from that element's n1 to its n2). The source itself keeps the sign convention
of every element: a voltage source ``between: [plus, minus]`` fixes e(plus) - e(minus), a
current source drives its current through itself from n1 to n2.

The ideal operational amplifier has a virtual short between its inputs (e(plus) = e(minus)), no
input current, and an output node driven to whatever voltage that takes; with a finite gain
``A`` its output is A (e(plus) - e(minus)) instead, measured from ground.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, ClassVar

import sympy

from modelgen.elements.base import FieldSpec, register
from modelgen.elements.electrical import NAME, NODES, CircuitElement
from modelgen.expr.printer import to_display

SENSE_NODES = FieldSpec(
    "sense",
    "nodes",
    "the two nodes [a, b] whose voltage e(a) - e(b) controls the source",
    example=["a", "ground"],
)
SENSE_ELEMENT = FieldSpec(
    "sense",
    "text",
    "the element whose current (n1 to n2 through it) controls the source",
    example="R1",
)


@dataclass(frozen=True)
class Port:
    """One two-terminal branch of an element: a controlled source is one, an op-amp two."""

    name: str
    n1: str
    n2: str
    letter: str  # E: voltage fixed by the circuit, F: current fixed, N: nullator, O: norator


@dataclass(frozen=True)
class ControlledSource(CircuitElement):
    """A source whose value is gain times a sensed voltage or current."""

    sensed: ClassVar[str]  # "voltage" or "current"
    gain_word: ClassVar[str]

    sense: Any = None
    gain: sympy.Expr = sympy.S.One

    def ports(self) -> tuple[Port, ...]:
        return (Port(self.name, self.between[0], self.between[1], self.letter),)

    def control(self) -> str:
        if self.sensed == "voltage":
            a, b = self.sense
            return f"e({a}) - e({b})"
        return f"i_{self.sense}"

    @property
    def label(self) -> str:
        return f"{self.type_name} {self.name} ({to_display(self.gain)} ({self.control()}))"


def _fields(letter: str, sensed: str, gain: str) -> tuple[FieldSpec, ...]:
    nodes = NODES
    if letter == "E":
        nodes = FieldSpec(
            "between", "nodes", "[plus, minus]: its + and - terminals", example=["b", "ground"]
        )
    return (
        NAME,
        nodes,
        SENSE_NODES if sensed == "voltage" else SENSE_ELEMENT,
        FieldSpec("gain", "parameters", gain, example="mu" if letter == "E" else "g"),
    )


@register
@dataclass(frozen=True)
class Vcvs(ControlledSource):
    kind = "vcvs"
    letter = "E"
    sensed = "voltage"
    gain_word = "voltage gain"
    quantities = ("i",)
    summary = (
        "voltage-controlled voltage source, e(n1) - e(n2) = gain (e(a) - e(b)) for "
        "sense: [a, b]; quantity i_X"
    )
    fields = _fields("E", "voltage", "the voltage gain (dimensionless)")
    example: ClassVar[dict[str, Any]] = {
        "type": "vcvs",
        "name": "E1",
        "between": ["b", "ground"],
        "sense": ["a", "ground"],
        "gain": "mu",
    }


@register
@dataclass(frozen=True)
class Vccs(ControlledSource):
    kind = "vccs"
    letter = "F"
    sensed = "voltage"
    gain_word = "transconductance"
    quantities = ("v",)
    summary = (
        "voltage-controlled current source, i = gain (e(a) - e(b)) from n1 to n2 "
        "for sense: [a, b]; quantity v_X"
    )
    fields = _fields("F", "voltage", "the transconductance (A/V)")
    example: ClassVar[dict[str, Any]] = {
        "type": "vccs",
        "name": "G1",
        "between": ["ground", "b"],
        "sense": ["a", "ground"],
        "gain": "g",
    }


@register
@dataclass(frozen=True)
class Ccvs(ControlledSource):
    kind = "ccvs"
    letter = "E"
    sensed = "current"
    gain_word = "transresistance"
    quantities = ("i",)
    summary = (
        "current-controlled voltage source, e(n1) - e(n2) = gain i_X for sense: X; quantity i_X"
    )
    fields = _fields("E", "current", "the transresistance (ohm)")
    example: ClassVar[dict[str, Any]] = {
        "type": "ccvs",
        "name": "H1",
        "between": ["b", "ground"],
        "sense": "R1",
        "gain": "r",
    }


@register
@dataclass(frozen=True)
class Cccs(ControlledSource):
    kind = "cccs"
    letter = "F"
    sensed = "current"
    gain_word = "current gain"
    quantities = ("v",)
    summary = "current-controlled current source, i = gain i_X from n1 to n2; quantity v_X"
    fields = _fields("F", "current", "the current gain (dimensionless)")
    example: ClassVar[dict[str, Any]] = {
        "type": "cccs",
        "name": "F1",
        "between": ["ground", "b"],
        "sense": "R1",
        "gain": "beta",
    }


@register
@dataclass(frozen=True)
class Opamp(CircuitElement):
    kind = "opamp"
    letter = "O"
    quantities = ("i",)
    summary = (
        "operational amplifier: ideal (virtual short e(plus) = e(minus), no input "
        "current, output driven), or with a finite gain A, e(out) = A (e(plus) - e(minus)); "
        "quantity i_X (the output current into the output node)"
    )
    fields = (
        NAME,
        FieldSpec(
            "inputs",
            "nodes",
            "[plus, minus]: the non-inverting and inverting input nodes",
            example=["ground", "n"],
        ),
        FieldSpec(
            "output",
            "nodes",
            "[out, ground]: the output node, driven against ground",
            example=["out", "ground"],
        ),
        FieldSpec("A", "parameters", "open-loop gain (left out: ideal)", required=False),
    )
    example: ClassVar[dict[str, Any]] = {
        "type": "opamp",
        "name": "U1",
        "inputs": ["ground", "n"],
        "output": ["out", "ground"],
    }

    inputs: tuple[str, str] = ("", "")
    output: tuple[str, str] = ("", "")
    A: sympy.Expr | None = None

    def ports(self) -> tuple[Port, ...]:
        # The output port runs from ground to the output node: its current is the current the
        # op-amp delivers into that node, its voltage e(ground) - e(out).
        out = Port(self.name, self.output[1], self.output[0], "O" if self.A is None else "E")
        if self.A is not None:
            return (out,)
        return (Port(f"{self.name} inputs", self.inputs[0], self.inputs[1], "N"), out)

    def without_feedback(self) -> str:
        """Why an ideal op-amp whose output reaches neither input cannot work, and what to do."""
        out = self.output[0]
        plus, minus = self.inputs
        return (
            f"op-amp {self.name} has no feedback: no element leads from its output (node "
            f"{out}) back to its inverting input (node {minus}), so its output cannot act on "
            f"its inputs and the ideal op-amp's virtual short v+ = v- (e({plus}) = e({minus})) "
            "cannot hold with a finite output: the equations do not determine it; connect a "
            f"feedback element (a resistor or capacitor) from {out} to {minus}, or give the "
            "op-amp its open-loop gain A to model it without feedback"
        )

    @property
    def label(self) -> str:
        gain = "ideal" if self.A is None else f"A = {to_display(self.A)}"
        return f"op-amp {self.name} ({gain})"
