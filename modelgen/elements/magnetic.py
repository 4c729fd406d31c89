"""Magnetic coupling between inductors: a mutual inductance and the ideal transformer
(variables: element or node).

Dot convention: the dot of each coupled winding sits at the first node of its ``between``
(``primary``, ``secondary``). A current entering a dot induces a positive voltage at the other
winding's dot: v1 = L1 i1' + M i2', v2 = M i1' + L2 i2' for currents n1 -> n2 through each.
``dots: opposite`` puts the second dot at the other end (M enters with a minus sign).
The ideal transformer of turns ratio n = N2/N1 has v2 = n v1 and i1 = -n i2 (no power stored).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, ClassVar

import sympy

from modelgen.elements.base import Element, FieldSpec, register
from modelgen.elements.controlled import Port
from modelgen.elements.electrical import NAME, NODES, CircuitElement
from modelgen.errors import Location, SpecError
from modelgen.expr import symbols
from modelgen.expr.printer import to_display


@register
@dataclass(frozen=True)
class MutualInductance(Element):
    kind = "mutual_inductance"
    domain: ClassVar[str] = "electrical"
    summary = (
        "mutual inductance between two inductors, M or a coupling coefficient k "
        "(M = k sqrt(L1 L2)); dots at the first node of each inductor's between"
    )
    fields = (
        NAME,
        FieldSpec("inductors", "elements", "the two coupled inductors", example=["L1", "L2"]),
        FieldSpec("M", "parameters", "mutual inductance (H)", required=False, example="M"),
        FieldSpec("k", "parameters", "coupling coefficient, 0 < k <= 1", required=False),
        FieldSpec(
            "dots",
            "text",
            "same (the dots at each inductor's first node, the default) or opposite",
            required=False,
            default="same",
        ),
    )
    example: ClassVar[dict[str, Any]] = {
        "type": "mutual_inductance",
        "name": "K1",
        "inductors": ["L1", "L2"],
        "M": "M",
    }
    exclusive = ("M", "k")

    name: str = ""
    inductors: tuple[str, ...] = ()
    M: sympy.Expr | None = None
    k: sympy.Expr | None = None
    dots: str = "same"

    @classmethod
    def create(cls, type_name: str, loc: Location, values: dict[str, Any]) -> Element:
        if values.get("dots", "same") not in ("same", "opposite"):
            raise SpecError(
                f"'dots' of mutual inductance {values.get('name', '')} is 'same' or "
                f"'opposite', not '{values['dots']}'",
                loc,
            )
        return super().create(type_name, loc, values)

    @property
    def label(self) -> str:
        value = self.M if self.M is not None else self.k
        word = "M" if self.M is not None else "k"
        return f"mutual inductance {self.name} ({word} = {to_display(value)})"

    def mutual(self, l1: sympy.Expr, l2: sympy.Expr) -> sympy.Expr:
        value = self.M if self.M is not None else self.k * sympy.sqrt(l1 * l2)
        return -value if self.dots == "opposite" else value


@register
@dataclass(frozen=True)
class Transformer(CircuitElement):
    kind = "transformer"
    letter = "T"
    quantities = ("i",)
    summary = (
        "ideal transformer of turns ratio n = N2/N1: v2 = n v1, i1 = -n i2 (dots at the "
        "first node of primary and secondary); quantity i_X (the primary current)"
    )
    fields = (
        NAME,
        FieldSpec("primary", "nodes", "[dot, other]: the primary winding", example=["a", "ground"]),
        FieldSpec(
            "secondary", "nodes", "[dot, other]: the secondary winding", example=["b", "ground"]
        ),
        FieldSpec("n", "parameters", "turns ratio N2/N1", example="n"),
    )
    example: ClassVar[dict[str, Any]] = {
        "type": "transformer",
        "name": "T1",
        "primary": ["a", "ground"],
        "secondary": ["b", "ground"],
        "n": "n",
    }

    primary: tuple[str, str] = ("", "")
    secondary: tuple[str, str] = ("", "")
    n: sympy.Expr = sympy.S.One

    def ports(self) -> tuple[Port, ...]:
        return (
            Port(self.name, self.primary[0], self.primary[1], "F"),
            Port(f"{self.name}_2", self.secondary[0], self.secondary[1], "E"),
        )

    @property
    def label(self) -> str:
        return f"ideal transformer {self.name} (n = {to_display(self.n)})"


@register
@dataclass(frozen=True)
class Solenoid(CircuitElement):
    kind = "solenoid"
    domain: ClassVar[str] = "coupling"
    letter = "L"
    quantities = ("v", "i", "f")
    summary = (
        "coil whose inductance L(x) depends on a body's coordinate (solenoid, "
        "electromagnet): v = d(L(x) i)/dt, force (1/2) i^2 dL/dx on the body; quantities "
        "v_X, i_X, f_X"
    )
    fields = (
        NAME,
        NODES,
        FieldSpec(
            "L",
            "expression",
            "inductance as a function of the coordinate, e.g. L0/(1 + x/a)",
            example="L0/(1 + x/a)",
        ),
        FieldSpec("coordinate", "coordinate", "the body (armature) coordinate x", example="x"),
    )
    example: ClassVar[dict[str, Any]] = {
        "type": "solenoid",
        "name": "L1",
        "between": ["b", "ground"],
        "L": "L0/(1 + x/a)",
        "coordinate": "x",
    }

    L: sympy.Expr = sympy.S.One
    coordinate: str = ""

    @property
    def label(self) -> str:
        return f"solenoid {self.name} ({to_display(self.L)})"

    def force(self, current: sympy.Expr) -> sympy.Expr:
        """The magnetic force on the coordinate: the co-energy (1/2) L(x) i^2, differentiated."""
        return (
            sympy.Rational(1, 2) * current**2 * sympy.diff(self.L, symbols.signal(self.coordinate))
        )
