"""A circuit's branch voltages and currents written in tree voltages and link currents (the
normal tree's fundamental loops and cutsets): what the element variables are built from."""

from __future__ import annotations

import sympy

from modelgen.elements.controlled import ControlledSource, Opamp
from modelgen.elements.coupling import DcMotor
from modelgen.elements.magnetic import Transformer
from modelgen.elements.pathway import DELTA
from modelgen.errors import SpecError
from modelgen.expr import symbols
from modelgen.laws.circuit.graph import Branch, Circuit, Loop, Tree
from modelgen.laws.circuit.network import (
    Coupling,
    by_voltage,
    has_law,
    sensed_branch,
    voltage_law,
)
from modelgen.laws.circuit.system import derivative

CHARGE = symbols.signal(DELTA, 0)  # the stretch delta of a law: a capacitor's charge
CURRENT = symbols.signal(DELTA, 1)  # its rate: a resistor's current


class TreeCircuit:
    """Branch voltages and currents of a circuit in tree voltages and link currents."""

    def __init__(
        self,
        circuit: Circuit,
        tree: Tree,
        loops: list[Loop],
        couplings: list[Coupling],
        signals: set[str],
    ) -> None:
        self.circuit, self.tree, self.couplings = circuit, tree, couplings
        self.loop_of = {loop.link.index: loop for loop in loops}
        self.cutset: dict[int, list[tuple[Branch, int]]] = {}
        for loop in loops:
            for branch, sign in loop.branches[1:]:
                self.cutset.setdefault(branch.index, []).append((loop.link, sign))
        self.symbol: dict[int, sympy.Symbol] = {}  # the unknown a branch is written in
        self.dynamic = set(signals)

    def in_tree(self, branch: Branch) -> bool:
        return branch.index in self.tree.branches

    def ddt(self, expr: sympy.Expr) -> sympy.Expr:
        return derivative(expr, self.dynamic)

    def voltage(self, branch: Branch) -> sympy.Expr:
        if not self.in_tree(branch):
            loop = self.loop_of[branch.index]
            return -sympy.Add(*(s * self.voltage(b) for b, s in loop.branches[1:]))
        letter = branch.letter
        if letter in "MV":
            return self.fixed(branch)
        if letter == "N":
            return sympy.S.Zero
        if letter == "L":
            return self.inductor_voltage(branch)
        unknown = self.symbol[branch.index]
        if has_law(branch):  # a capacitor's v = f(q), a resistor's v = R(i)
            return voltage_law(branch).xreplace({CHARGE if letter == "C" else CURRENT: unknown})
        return unknown

    def current(self, branch: Branch) -> sympy.Expr:
        if self.in_tree(branch):
            return sympy.Add(*(s * self.current(b) for b, s in self.cutset.get(branch.index, [])))
        letter, element = branch.letter, branch.element
        if letter == "I":
            return element.value  # type: ignore[attr-defined]
        if letter == "N":
            return sympy.S.Zero
        if by_voltage(branch):
            return element.flow_of(self.voltage(branch))  # type: ignore[attr-defined]
        if letter == "R" and not has_law(branch):
            return self.voltage(branch) / element.R  # type: ignore[attr-defined]
        if letter == "C":
            return element.C * self.ddt(self.voltage(branch))  # type: ignore[attr-defined]
        return self.symbol[branch.index]

    def inductor_voltage(self, branch: Branch, own: sympy.Expr | None = None) -> sympy.Expr:
        """L i' plus the mutual terms M i_other' (own: the branch's own current)."""
        current = self.current(branch) if own is None else own
        # d(L i)/dt: L i' for a fixed inductance, plus (dL/dx) x' i for a solenoid's L(x)
        total = self.ddt(branch.element.L * current)  # type: ignore[attr-defined]
        for coupling in self.couplings:
            if branch in (coupling.first, coupling.second):
                other = coupling.second if branch is coupling.first else coupling.first
                total += coupling.M * self.ddt(self.current(other))
        return total

    def between(self, a: str, b: str, what: str, where: Branch) -> sympy.Expr:
        """e(a) - e(b): the tree voltages along the path from a to b."""
        if self.root(a) != self.root(b):
            raise SpecError(
                f"{what}: nodes {a} and {b} lie in parts of the circuit that no element "
                "joins, so the voltage between them is undefined",
                where.element.loc,
            )
        return sympy.Add(*(s * self.voltage(x) for x, s in self.tree.path(a, b)))

    def root(self, node: str) -> str:
        while (step := self.tree.parent.get(node)) is not None:
            node = step[0]
        return node

    def fixed(self, branch: Branch) -> sympy.Expr:
        """What a source fixes: a voltage source's value, a motor's back emf Ke theta', or a
        controlled source's control."""
        element = branch.element
        if isinstance(element, DcMotor):
            return element.back_emf()
        if branch.letter == "V":
            return element.value  # type: ignore[attr-defined]
        return self.control(branch)

    def control(self, branch: Branch) -> sympy.Expr:
        """The value a controlled source, op-amp output or transformer winding must take."""
        element = branch.element
        if isinstance(element, Opamp):  # finite gain
            plus, minus = element.inputs
            # the port runs ground -> out: its voltage is -e(out)
            return -element.A * self.between(plus, minus, element.label, branch)  # type: ignore[operator]
        if isinstance(element, Transformer):
            primary, secondary = (b for b in self.circuit.branches if b.element is element)
            if branch is secondary:
                return element.n * self.voltage(primary)
            return -element.n * self.current(secondary)
        assert isinstance(element, ControlledSource)
        if element.sensed == "voltage":
            a, b = element.sense
            return element.gain * self.between(a, b, element.label, branch)
        return element.gain * self.current(sensed_branch(self.circuit, branch))
