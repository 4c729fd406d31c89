"""Circuit elements between named nodes: resistor, inductor, capacitor (the sources are in
``elements.sources``).

Sign convention (passive, the same for every element): an element ``between: [n1, n2]`` has
voltage v = e(n1) - e(n2) and current i flowing through it from n1 to n2. So a voltage source
``between: [plus, minus]`` keeps e(plus) - e(minus) = value, and a current source drives
i = value through itself from n1 to n2 (``between: [ground, a]`` feeds node a). 'ground' (or 0,
gnd) is the reference node.

Element quantities an output may name (X is the element's ``name``):
  v_X  voltage across X, e(n1) - e(n2)     (not for a voltage source: that is its value)
  i_X  current through X from n1 to n2     (not for a current source: that is its value)
  q_X  charge of a capacitor, C v_X
A voltage source's i_X is therefore negative while it delivers power.

A nonlinear resistor or capacitor gives its voltage as a ``law`` in the stretch variables of the
mechanical laws: delta is the charge that has passed through the element and delta' its rate,
the current (so a resistor's v = R(i) is written in delta', a capacitor's v = f(q) in delta).
"""

from __future__ import annotations

import re
from abc import abstractmethod
from dataclasses import dataclass
from typing import Any, ClassVar

import sympy

from modelgen.elements.base import Element, FieldSpec, register
from modelgen.elements.inverse import explicit_inverse, inverse_value
from modelgen.elements.pathway import DELTA
from modelgen.errors import Location, SpecError
from modelgen.expr import symbols
from modelgen.expr.printer import to_display

_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]*\Z")
_CHARGE = symbols.signal(DELTA, 0)
_CURRENT = symbols.signal(DELTA, 1)

NAME = FieldSpec(
    "name",
    "text",
    "the element's name (R1, L1, C1, V1, ...); outputs use its quantities v_R1, i_R1, q_C1",
    example="R1",
)
NODES = FieldSpec(
    "between",
    "nodes",
    "its two nodes [n1, n2] ('ground' is the reference): "
    "v = e(n1) - e(n2), and i flows from n1 to n2 through it",
    example=["a", "ground"],
)


@dataclass(frozen=True)
class CircuitElement(Element):
    """A two-terminal branch of a circuit."""

    domain: ClassVar[str] = "electrical"
    letter: ClassVar[str]  # R, L, C, V, I: the branch kind the laws act on
    quantities: ClassVar[tuple[str, ...]] = ("v", "i")

    name: str = ""
    between: tuple[str, str] = ("", "")

    @classmethod
    def create(cls, type_name: str, loc: Location, values: dict[str, Any]) -> Element:
        name = values.get("name", "")
        if not _NAME.match(name) or len(name) > 24:
            raise SpecError(
                f"'{name[:30]}' is not a valid element name: use letters, digits "
                "and '_', starting with a letter (R1, L_arm)",
                loc,
            )
        element = super().create(type_name, loc, values)
        assert isinstance(element, CircuitElement)
        element.check()
        return element

    def check(self) -> None:
        """Raise a SpecError if the fields contradict each other (a law in the wrong variable)."""

    def quantity_names(self) -> tuple[str, ...]:
        return tuple(f"{quantity}_{self.name}" for quantity in self.quantities)

    @property
    def label(self) -> str:
        return f"{self.type_name.replace('_', ' ')} {self.name}"

    def voltage(self, charge: sympy.Expr, current: sympy.Expr, rate: sympy.Expr) -> sympy.Expr:
        """v in terms of the branch charge, its rate (the current) and the current's rate."""
        raise NotImplementedError  # sources: the laws read their value instead

    def current(self, flux: sympy.Expr, voltage: sympy.Expr, rate: sympy.Expr) -> sympy.Expr:
        """i in terms of the branch flux linkage (integral of v), v and v' (node method)."""
        raise NotImplementedError


@dataclass(frozen=True)
class LinearOrLawBranch(CircuitElement):
    """A resistor or capacitor: a linear value, or a nonlinear voltage ``law``.

    The law is written in one stretch variable (see the module docstring): delta' for a
    resistor, delta for a capacitor. The node method needs the current from the voltage, which
    only the linear element gives.
    """

    coefficient: ClassVar[str]  # the field of the linear value: "R" or "C"
    law_order: ClassVar[int]  # 0: v = f(delta), the charge; 1: v = R(delta'), the current
    law_form: ClassVar[str]  # the law in words: "v = R(i)"
    exclusive: ClassVar[tuple[str, ...]]

    law: sympy.Expr | None = None

    def check(self) -> None:
        if self.law is None:
            return
        allowed, other = (_CHARGE, _CURRENT) if self.law_order == 0 else (_CURRENT, _CHARGE)
        if self.law.has(other):
            raise SpecError(
                f"the law of {self.kind} {self.name} is a function of {allowed.name} only "
                f"({'the charge' if self.law_order == 0 else 'the current'}), "
                f"not of {other.name}",
                self.loc,
            )

    def characteristic(self) -> sympy.Expr:
        """The linear value (R or C) or the law."""
        value = self.law if self.law is not None else getattr(self, self.coefficient)
        assert isinstance(value, sympy.Expr)
        return value

    @property
    def label(self) -> str:
        return f"{self.kind} {self.name} ({to_display(self.characteristic())})"

    def voltage(self, charge: sympy.Expr, current: sympy.Expr, rate: sympy.Expr) -> sympy.Expr:
        if self.law is not None:
            return self.law.xreplace(
                {symbols.signal(DELTA, self.law_order): (charge, current)[self.law_order]}
            )
        return self.linear_voltage(self.characteristic(), charge, current)

    def current(self, flux: sympy.Expr, voltage: sympy.Expr, rate: sympy.Expr) -> sympy.Expr:
        if self.law is None:
            return self.linear_current(self.characteristic(), voltage, rate)
        inverse = explicit_inverse(self.law, symbols.signal(DELTA, self.law_order))
        if inverse is None:
            raise SpecError(
                f"{self.kind} {self.name} is given by a law {self.law_form} that has no single "
                f"explicit inverse, which the node method needs for its current; use method: "
                "loop, or variables: element or node (which keep the law's "
                f"{'charge' if self.law_order == 0 else 'current'} as an unknown)",
                self.loc,
            )
        return self.inverse_current(inverse, voltage, rate)

    def inverse_current(
        self, inverse: sympy.Expr, voltage: sympy.Expr, rate: sympy.Expr
    ) -> sympy.Expr:
        """i from the law's inverse (the current, or the charge of the voltage), v and v'."""
        return inverse.xreplace({inverse_value(): voltage})

    @staticmethod
    @abstractmethod
    def linear_voltage(value: sympy.Expr, charge: sympy.Expr, current: sympy.Expr) -> sympy.Expr:
        """v of the linear element of this value (R i, q/C)."""

    @staticmethod
    @abstractmethod
    def linear_current(value: sympy.Expr, voltage: sympy.Expr, rate: sympy.Expr) -> sympy.Expr:
        """i of the linear element of this value from v and v' (v/R, C v')."""


@register
@dataclass(frozen=True)
class Resistor(LinearOrLawBranch):
    kind = "resistor"
    letter = "R"
    summary = (
        "resistor v = R*i, or a nonlinear law v = R(i) written in delta' (the current); "
        "quantities v_X, i_X"
    )
    fields = (
        NAME,
        NODES,
        FieldSpec("R", "parameters", "resistance (linear resistor)", required=False, example="R"),
        FieldSpec(
            "law",
            "law",
            "voltage as a function of the current delta' (nonlinear "
            "resistor), e.g. R0*delta' + R3*delta'^3",
            required=False,
        ),
        FieldSpec(
            "current_law",
            "law",
            "current as a function of the voltage delta (a nonlinear conductance), e.g. a "
            "diode's Is*(exp(delta/VT) - 1)",
            required=False,
        ),
    )
    example: ClassVar[dict[str, Any]] = {
        "type": "resistor",
        "name": "R1",
        "R": "R",
        "between": ["a", "b"],
    }
    exclusive: ClassVar[tuple[str, ...]] = ("R", "law", "current_law")
    coefficient = "R"
    law_order = 1
    law_form = "v = R(i)"

    R: sympy.Expr | None = None
    current_law: sympy.Expr | None = None

    def check(self) -> None:
        super().check()
        if self.current_law is not None and self.current_law.has(_CURRENT):
            raise SpecError(
                f"the current_law of resistor {self.name} is a function of delta only (the "
                "voltage), not of delta'",
                self.loc,
            )

    @property
    def label(self) -> str:
        if self.current_law is None:
            return super().label
        shown = self.current_law.xreplace({_CHARGE: sympy.Symbol("v")})
        return f"resistor {self.name} (i = {to_display(shown)})"

    def flow_of(self, voltage: sympy.Expr) -> sympy.Expr:
        """The current of a current_law i = g(v) at this voltage."""
        assert self.current_law is not None
        return self.current_law.xreplace({_CHARGE: voltage})

    def voltage_law(self) -> sympy.Expr | None:
        """The law v = R(i) in delta': the given law, or a current_law's explicit inverse."""
        if self.law is not None or self.current_law is None:
            return self.law
        inverse = explicit_inverse(self.current_law, _CHARGE)
        return None if inverse is None else inverse.xreplace({inverse_value(): _CURRENT})

    def voltage(self, charge: sympy.Expr, current: sympy.Expr, rate: sympy.Expr) -> sympy.Expr:
        if self.current_law is None:
            return super().voltage(charge, current, rate)
        law = self.voltage_law()
        if law is None:
            raise SpecError(
                f"resistor {self.name} is given by a current_law i = g(v) that has no single "
                "explicit inverse, which the loop method needs for its voltage; use method: "
                "node, or variables: element or node",
                self.loc,
            )
        return law.xreplace({_CURRENT: current})

    def current(self, flux: sympy.Expr, voltage: sympy.Expr, rate: sympy.Expr) -> sympy.Expr:
        if self.current_law is None:
            return super().current(flux, voltage, rate)
        return self.flow_of(voltage)

    @staticmethod
    def linear_voltage(value: sympy.Expr, charge: sympy.Expr, current: sympy.Expr) -> sympy.Expr:
        return value * current

    @staticmethod
    def linear_current(value: sympy.Expr, voltage: sympy.Expr, rate: sympy.Expr) -> sympy.Expr:
        return voltage / value


@register
@dataclass(frozen=True)
class Inductor(CircuitElement):
    kind = "inductor"
    letter = "L"
    summary = "inductor v = L*i' (stores magnetic energy); quantities v_X, i_X"
    fields = (NAME, NODES, FieldSpec("L", "parameters", "inductance", example="L"))
    example: ClassVar[dict[str, Any]] = {
        "type": "inductor",
        "name": "L1",
        "L": "L",
        "between": ["b", "c"],
    }

    L: sympy.Expr = sympy.S.One

    @property
    def label(self) -> str:
        return f"inductor {self.name} ({to_display(self.L)})"

    def voltage(self, charge: sympy.Expr, current: sympy.Expr, rate: sympy.Expr) -> sympy.Expr:
        return self.L * rate

    def current(self, flux: sympy.Expr, voltage: sympy.Expr, rate: sympy.Expr) -> sympy.Expr:
        # The flux linkage of an inductor is L i.
        return flux / self.L


@register
@dataclass(frozen=True)
class Capacitor(LinearOrLawBranch):
    kind = "capacitor"
    letter = "C"
    quantities = ("v", "i", "q")
    summary = (
        "capacitor v = q/C, or a nonlinear law v = f(q) written in delta (the charge); "
        "quantities v_X, i_X, q_X"
    )
    fields = (
        NAME,
        NODES,
        FieldSpec("C", "parameters", "capacitance (linear capacitor)", required=False, example="C"),
        FieldSpec(
            "law",
            "law",
            "voltage as a function of the charge delta (nonlinear "
            "capacitor), e.g. delta/C0 + a*delta^3",
            required=False,
        ),
    )
    example: ClassVar[dict[str, Any]] = {
        "type": "capacitor",
        "name": "C1",
        "C": "C",
        "between": ["c", "ground"],
    }
    exclusive = ("C", "law")
    coefficient = "C"
    law_order = 0
    law_form = "v = f(q)"

    C: sympy.Expr | None = None

    def inverse_current(
        self, inverse: sympy.Expr, voltage: sympy.Expr, rate: sympy.Expr
    ) -> sympy.Expr:
        # q = h(v), so i = q' = h'(v) v'
        return sympy.diff(inverse, inverse_value()).xreplace({inverse_value(): voltage}) * rate

    def charge_of(self, voltage: sympy.Expr) -> sympy.Expr:
        """q = C v, or the law's explicit inverse q = h(v) (the node method has it)."""
        if self.law is None:
            return self.characteristic() * voltage
        inverse = explicit_inverse(self.law, _CHARGE)
        assert inverse is not None  # current() refused the law already
        return inverse.xreplace({inverse_value(): voltage})

    @staticmethod
    def linear_voltage(value: sympy.Expr, charge: sympy.Expr, current: sympy.Expr) -> sympy.Expr:
        return charge / value

    @staticmethod
    def linear_current(value: sympy.Expr, voltage: sympy.Expr, rate: sympy.Expr) -> sympy.Expr:
        return value * rate
