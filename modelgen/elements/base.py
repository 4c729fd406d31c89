"""What an element is: a small record that turns itself into neutral loads, registered by name.

The registry drives everything else about elements: the spec schema, the docs listing and the
validation of each element's fields come from the ``fields`` an element class declares.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any, ClassVar

import sympy

from modelgen.errors import Location


@dataclass(frozen=True)
class FieldSpec:
    """One field of an element in the spec.

    kinds: "parameters" (an expression of parameters and t), "expression" (of any declared
    name), "law" (an expression of the stretch delta and its rate delta'), "ends" (two of:
    coordinate, ground, input or disturbance), "coordinate", "direction", "nodes" (two circuit
    node names), "text".
    """

    name: str
    kind: str
    description: str
    required: bool = True
    default: Any = None
    example: Any = None


@dataclass(frozen=True)
class Force:
    """One load in a free-body diagram: a generalized force on a coordinate.

    ``value`` is signed along the coordinate's positive direction, as the lecture's Fig. 3 draws
    it (the spring force on a mass at q > 0 is -k q).
    """

    on: str
    value: sympy.Expr
    label: str  # what it is, in words: "spring k", "control input u"
    element: str  # the element kind that applies it
    reason: str = ""  # why the sign, when a sign convention decided it (shown in Step 2)


@dataclass(frozen=True)
class Element(ABC):
    """An element of a spec. Subclasses are frozen dataclasses registered with ``@register``."""

    kind: ClassVar[str]
    aliases: ClassVar[tuple[str, ...]] = ()
    summary: ClassVar[str]
    domain: ClassVar[str]  # "mechanical", "electrical" or "coupling"
    fields: ClassVar[tuple[FieldSpec, ...]]
    example: ClassVar[dict[str, Any]]

    type_name: str  # as written in the spec (an alias shows as written)
    loc: Location = field(compare=False)

    @classmethod
    def create(cls, type_name: str, loc: Location, values: dict[str, Any]) -> Element:
        return cls(type_name, loc, **values)

    def quantity_names(self) -> tuple[str, ...]:
        """Names of element quantities an output may use (a capacitor's voltage v_C1).

        The loader declares each as a placeholder signal; the law that derives the model
        replaces the placeholders in the outputs by their values.
        """
        return ()


@dataclass(frozen=True)
class MechanicalElement(Element):
    domain: ClassVar[str] = "mechanical"

    @abstractmethod
    def forces(self, inertias: Mapping[str, sympy.Expr]) -> tuple[Force, ...]:
        """The loads this element puts on the coordinates it touches (``inertias`` by body)."""


REGISTRY: dict[str, type[Element]] = {}


def register(cls: type[Element]) -> type[Element]:
    for name in (cls.kind, *cls.aliases):
        if name in REGISTRY:
            raise ValueError(f"element type {name!r} registered twice")
        REGISTRY[name] = cls
    return cls
