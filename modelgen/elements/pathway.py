"""Two-ended elements: the force law apart from where the loads go.

As in sympy.physics.mechanics (a ``ForceActuator`` along a ``Pathway``), an element joined to
two ends only says how large its force is; the pathway between the ends measures the stretch
delta (the first end's motion minus the second's) and its rates, and places the equal and
opposite loads: the force on the first end opposes a positive stretch and the second end, when
it is a body, feels the reaction. Springs, dampers, friction and the inerter are force laws on
one pathway; a torsional spring or rotational damper is the same element in angle and angular
velocity.
"""

from __future__ import annotations

import re
from abc import abstractmethod
from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any, ClassVar

import sympy

from modelgen.elements.base import Element, FieldSpec, Force, MechanicalElement
from modelgen.errors import Location, SpecError
from modelgen.expr import fast, symbols
from modelgen.expr.printer import to_display

DELTA = "delta"  # the relative displacement in a force law; delta' is its rate


@dataclass(frozen=True)
class End:
    """One end of a two-terminal element: a coordinate, the ground, or a prescribed motion."""

    name: str
    kind: str  # "coordinate", "ground" or "signal"

    def position(self, order: int = 0) -> sympy.Expr:
        return sympy.S.Zero if self.kind == "ground" else symbols.signal(self.name, order)


GROUNDED = (End("", "ground"), End("", "ground"))

ENDS = FieldSpec(
    "between",
    "ends",
    "the two ends: coordinates, 'ground', or an input or "
    "disturbance that prescribes the motion of that end",
    example=["q", "ground"],
)
LABEL = FieldSpec("label", "text", "what the element is, in words", required=False, default="")
NAME = FieldSpec(
    "name",
    "text",
    "a name X for its element quantities: the stretch delta_X (the first end's motion minus "
    "the second's; delta_X' its rate) and the force f_X it exerts (tau_X for a torsional "
    "one), positive when it opposes a positive stretch: -f_X acts on the first end, +f_X on "
    "the second; outputs and answers may use them",
    required=False,
    default="",
    example="s",
)
_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]*\Z")
TORSIONAL = ("torsional_spring", "rotational_damper")


@dataclass(frozen=True)
class Pathway:
    """The straight path between two ends: it measures the stretch and places the loads."""

    ends: tuple[End, End]

    def stretch(self, order: int = 0) -> sympy.Expr:
        """delta (order 0), delta' (1) or delta'' (2): the first end's motion minus the second's."""
        first, second = self.ends
        return fast.sub(first.position(order), second.position(order))

    def in_stretch(self, law: sympy.Expr) -> sympy.Expr:
        """A force law written in delta and delta', in the ends' motions."""
        return law.xreplace(
            {symbols.signal(DELTA, 0): self.stretch(0), symbols.signal(DELTA, 1): self.stretch(1)}
        )

    def loads(self, opposing: sympy.Expr, label: str, kind: str) -> tuple[Force, ...]:
        """-F on the first end and +F on the second (when it is a body)."""
        first, second = self.ends
        forces = [Force(first.name, -opposing, label, kind)]
        if second.kind == "coordinate":
            forces.append(Force(second.name, opposing, label, kind))
        return tuple(forces)


@dataclass(frozen=True)
class TwoEnded(MechanicalElement):
    """A mechanical element along a pathway: subclasses give only the force law."""

    between: tuple[End, End] = GROUNDED
    label: str = ""

    @property
    def pathway(self) -> Pathway:
        return Pathway(self.between)

    @abstractmethod
    def force_law(self) -> tuple[sympy.Expr, str]:
        """The force F that opposes a positive stretch, and the element in words."""

    def forces(self, inertias: Mapping[str, sympy.Expr]) -> tuple[Force, ...]:
        value, words = self.force_law()
        return self.pathway.loads(value, self.label or words, self.kind)


@dataclass(frozen=True)
class LinearOrLaw(TwoEnded):
    """F = c * (the stretch's rate of order ``order``), or a ``law`` of delta and delta'."""

    coefficient: ClassVar[str]  # the field holding c: "k" for a spring, "b" for a damper
    order: ClassVar[int]  # 0: the stretch delta, 1: its rate delta'
    exclusive: ClassVar[tuple[str, ...]]

    law: sympy.Expr | None = None
    name: str = ""
    rotational: bool = False  # between angles: its force is a torque, tau_X

    @classmethod
    def create(cls, type_name: str, loc: Location, values: dict[str, Any]) -> Element:
        name = values.get("name", "")
        if name and (not _NAME.match(name) or len(name) > 24):
            raise SpecError(
                f"'{name[:30]}' is not a valid element name: use letters, digits "
                "and '_', starting with a letter (s, k_tire)",
                loc,
            )
        return super().create(type_name, loc, {"rotational": type_name in TORSIONAL, **values})

    def quantity_names(self) -> tuple[str, ...]:
        if not self.name:
            return ()
        return (f"delta_{self.name}", f"{'tau' if self.rotational else 'f'}_{self.name}")

    def quantities(self) -> dict[str, sympy.Expr]:
        """Each element quantity's value in the ends' motions: delta_X and f_X (tau_X)."""
        if not self.name:
            return {}
        delta, force = self.quantity_names()
        return {delta: self.pathway.stretch(0), force: self.force_law()[0]}

    def force_law(self) -> tuple[sympy.Expr, str]:
        name = self.type_name.replace("_", " ")
        if self.law is not None:
            return self.pathway.in_stretch(self.law), f"{name} {to_display(self.law)}"
        value = getattr(self, self.coefficient)
        assert isinstance(value, sympy.Expr)
        return fast.mul((value, self.pathway.stretch(self.order))), f"{name} {to_display(value)}"
