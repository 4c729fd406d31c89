"""Input signals for simulation: ``u=step``, ``step(2, 1)``, ``impulse(3)``, ``sine(1, 2)``,
``constant(3)``, a number, or an expression of t (``0.5*sin(2*t)``), parsed by our own parser.

A signal is a smooth expression of t on each side of its one breakpoint (a step's jump, an
impulse's instant); the simulator turns a jump into a jump of the states where a derivative of
the signal (or the impulse itself) enters the state equations.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Literal

import sympy

from modelgen.analysis.substitute import only_parameters, parameter_namespace
from modelgen.errors import ExprError, Location, ModelgenError
from modelgen.expr import symbols
from modelgen.expr.build import Builder
from modelgen.expr.syntax import Call, Equation, Name, Node, parse
from modelgen.spec.model import Spec

# name: (argument names, default arguments); sine's frequency is in rad/s.
KINDS: dict[str, tuple[tuple[str, ...], tuple[float, ...]]] = {
    "step": (("amplitude", "start"), (1.0, 0.0)),
    "impulse": (("area", "start"), (1.0, 0.0)),
    "sine": (("amplitude", "frequency", "phase"), (1.0, 1.0, 0.0)),
    "constant": (("value",), (1.0,)),
}


SignalKind = Literal["step", "impulse", "sine", "constant", "expression"]


@dataclass(frozen=True)
class InputSignal:
    name: str
    kind: SignalKind
    before: sympy.Expr  # the signal for t < start
    after: sympy.Expr  # and for t >= start
    start: float = 0.0
    area: float = 0.0  # of an impulse at ``start``
    text: str = ""
    where: Location | None = None  # where it was written (the CLI's flag), for its errors

    def value(self, t_after: bool) -> sympy.Expr:
        return self.after if t_after else self.before

    def jump(self) -> float:
        """How much the signal jumps at ``start`` (a step's amplitude)."""
        return float((self.after - self.before).subs(symbols.t, self.start))


def parse_inputs(
    spec: Spec,
    texts: Sequence[str],
    values: Mapping[sympy.Basic, sympy.Expr],
    option: str,
) -> dict[str, InputSignal]:
    """Each NAME=SIGNAL of ``texts`` by input name (``option`` labels errors: the CLI's flag)."""
    where = Location.whole(option)
    names = [q.name for q in (*spec.inputs, *spec.disturbances)]
    result: dict[str, InputSignal] = {}
    for text in texts:
        try:
            tree = parse(text, "equation")
        except ExprError as error:
            if "expected an equation" in error.message:
                raise ModelgenError(
                    f"{option} takes NAME=SIGNAL (u=step, u=sine(1, 2)), not '{text}'", where
                ) from None
            raise error.at(where) from None
        assert isinstance(tree, Equation)
        left = tree.left
        if not isinstance(left, Name) or left.primes or left.name not in names:
            shown = text[left.start : left.end]
            raise ExprError(
                f"'{shown}' is not an input or disturbance of this model; choose "
                f"from {', '.join(names) or '(none)'}",
                text,
                left.start,
                left.end,
            ).at(where)
        if left.name in result:
            raise ExprError(f"{option} gives '{left.name}' twice", text, left.start, left.end).at(
                where
            )
        result[left.name] = _signal(left.name, tree.right, text, spec, values, where)
    return result


def _signal(
    name: str,
    node: Node,
    text: str,
    spec: Spec,
    values: Mapping[sympy.Basic, sympy.Expr],
    where: Location,
) -> InputSignal:
    kind = ""
    args: tuple[Node, ...] = ()
    if isinstance(node, Name) and node.name in KINDS and not node.primes:
        kind = node.name
    elif isinstance(node, Call) and node.function in KINDS:
        kind, args = node.function, node.args
    only_parameters(node, text, spec, where)
    builder = Builder(text, parameter_namespace(spec))

    def number(arg: Node, what: str) -> float:
        try:
            value = builder.build(arg).subs(values)
        except ExprError as error:
            raise error.at(where) from None
        if not value.is_number or not value.is_real:
            raise ExprError(
                f"the {what} of {kind} must be a number (give the parameters it uses values)",
                text,
                arg.start,
                arg.end,
            ).at(where)
        return float(value)

    t = symbols.t
    if not kind:
        try:
            expr = builder.build(node).subs(values)
        except ExprError as error:
            raise error.at(where) from None
        if expr.free_symbols - {t}:
            raise ExprError(
                "a signal may use t, numbers and parameters with values only",
                text,
                node.start,
                node.end,
            ).at(where)
        return InputSignal(
            name, "constant" if expr.is_number else "expression", expr, expr, text=text, where=where
        )
    labels, defaults = KINDS[kind]
    if len(args) > len(labels):
        raise ExprError(
            f"{kind} takes at most {len(labels)} arguments ({', '.join(labels)})",
            text,
            node.start,
            node.end,
        ).at(where)
    given = [number(arg, label) for arg, label in zip(args, labels)]
    a = [*given, *defaults[len(given) :]]
    if kind in ("step", "impulse") and a[1] < 0:
        raise ExprError(f"the start of {kind} must be at t >= 0", text, node.start, node.end).at(
            where
        )
    if kind == "step":
        return InputSignal(
            name, "step", sympy.S.Zero, sympy.Float(a[0]), a[1], text=text, where=where
        )
    if kind == "impulse":
        return InputSignal(
            name, "impulse", sympy.S.Zero, sympy.S.Zero, a[1], a[0], text=text, where=where
        )
    if kind == "sine":
        wave = sympy.Float(a[0]) * sympy.sin(sympy.Float(a[1]) * t + sympy.Float(a[2]))
        return InputSignal(name, "sine", wave, wave, text=text, where=where)
    return InputSignal(
        name, "constant", sympy.Float(a[0]), sympy.Float(a[0]), text=text, where=where
    )
