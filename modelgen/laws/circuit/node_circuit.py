"""A circuit's branch voltages and currents written in node voltages and the extra branch
currents (voltage sources, inductors, op-amp outputs): what the node variables are built
from."""

from __future__ import annotations

import sympy

from modelgen.elements.controlled import ControlledSource, Opamp
from modelgen.elements.coupling import DcMotor
from modelgen.elements.magnetic import Transformer
from modelgen.elements.pathway import DELTA
from modelgen.errors import SpecError
from modelgen.expr import symbols
from modelgen.laws.circuit.graph import GROUND, Branch, Circuit
from modelgen.laws.circuit.network import Coupling, by_voltage, has_law, sensed_branch
from modelgen.laws.circuit.system import derivative

CHARGE = symbols.signal(DELTA, 0)  # the stretch delta of a law: a capacitor's charge
CURRENT = symbols.signal(DELTA, 1)  # its rate: a resistor's current


class NodeCircuit:
    """Branch voltages and currents in node voltages and the extra branch currents."""

    def __init__(self, circuit: Circuit, couplings: list[Coupling], signals: set[str]) -> None:
        self.circuit, self.couplings = circuit, couplings
        self.node: dict[str, sympy.Expr] = {GROUND: sympy.S.Zero}
        self.symbol: dict[int, sympy.Symbol] = {}
        self.dynamic = set(signals)

    def ddt(self, expr: sympy.Expr) -> sympy.Expr:
        return derivative(expr, self.dynamic)

    def voltage(self, branch: Branch) -> sympy.Expr:
        return self.node[branch.n1] - self.node[branch.n2]

    def between(self, a: str, b: str) -> sympy.Expr:
        return self.node[a] - self.node[b]

    def current(self, branch: Branch, seen: frozenset[int] = frozenset()) -> sympy.Expr:
        letter, element = branch.letter, branch.element
        if branch.index in self.symbol and letter != "C":
            return self.symbol[branch.index]
        if by_voltage(branch):
            return element.flow_of(self.voltage(branch))  # type: ignore[attr-defined]
        if letter == "R":
            return self.voltage(branch) / element.R  # type: ignore[attr-defined]
        if letter == "C":
            if has_law(branch):
                return self.ddt(self.symbol[branch.index])
            return element.C * self.ddt(self.voltage(branch))  # type: ignore[attr-defined]
        if letter == "I":
            return element.value  # type: ignore[attr-defined]
        if letter == "N":
            return sympy.S.Zero
        assert letter == "F"
        if branch.index in seen:
            raise SpecError(
                f"{element.label} is controlled, through other current-controlled sources, "
                "by its own current: the circuit does not fix it",
                element.loc,
            )
        return self.control(branch, seen | {branch.index})

    def fixed(self, branch: Branch) -> sympy.Expr:
        """What a source fixes: a voltage source's value, a motor's back emf Ke theta', or a
        controlled source's control."""
        element = branch.element
        if isinstance(element, DcMotor):
            return element.back_emf()
        if branch.letter == "V":
            return element.value  # type: ignore[attr-defined]
        return self.control(branch)

    def control(self, branch: Branch, seen: frozenset[int] = frozenset()) -> sympy.Expr:
        element = branch.element
        if isinstance(element, Opamp):  # finite gain; the port runs ground -> out
            plus, minus = element.inputs
            return -element.A * self.between(plus, minus)  # type: ignore[operator]
        if isinstance(element, Transformer):
            primary, secondary = (b for b in self.circuit.branches if b.element is element)
            if branch is secondary:
                return element.n * self.voltage(primary)
            return -element.n * self.current(secondary, seen)
        assert isinstance(element, ControlledSource)
        if element.sensed == "voltage":
            return element.gain * self.between(*element.sense)
        sensed = sensed_branch(self.circuit, branch)
        return element.gain * self.current(sensed, seen)

    def inductor_voltage(self, branch: Branch) -> sympy.Expr:
        # d(L i)/dt: L i' for a fixed inductance, plus (dL/dx) x' i for a solenoid's L(x)
        total = self.ddt(branch.element.L * self.symbol[branch.index])  # type: ignore[attr-defined]
        for coupling in self.couplings:
            if branch in (coupling.first, coupling.second):
                other = coupling.second if branch is coupling.first else coupling.first
                total += coupling.M * self.ddt(self.symbol[other.index])
        return total
