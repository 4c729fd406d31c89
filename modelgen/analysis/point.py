"""Assignments to a model's states and signals from the command line: ``theta=pi``, ``q'=0``,
``u=m*g*l``; names resolve against the model, values are parsed by modelgen's own parser."""

from __future__ import annotations

from collections.abc import Sequence

import sympy

from modelgen.analysis.model import Model
from modelgen.analysis.substitute import only_parameters, parameter_namespace
from modelgen.errors import ExprError, Location, SpecError, did_you_mean
from modelgen.expr import symbols
from modelgen.expr.build import Builder
from modelgen.expr.syntax import Equation, Name, parse


def assignable(model: Model) -> dict[str, sympy.Symbol]:
    """Every name an assignment may use, with the symbol it stands for: coordinates and their
    rates (theta, theta', omega), state names (x1), inputs and disturbances."""
    form = model.state_space
    names: dict[str, sympy.Symbol] = {}
    for state in form.states:
        names[state.name] = state.meaning
        names[state.meaning.name] = state.meaning
    for name, entry in model.spec.namespace.entries.items():
        if entry.kind == "coordinate" and entry.base:
            for primes in range(3):
                names.setdefault(
                    name + "'" * primes, symbols.signal(entry.base, entry.order + primes)
                )
    for signal in (*form.inputs, *form.disturbances):
        names[signal.name] = signal
    return names


def parse_assignments(
    model: Model, texts: Sequence[str], option: str, allowed: Sequence[sympy.Symbol] | None = None
) -> dict[sympy.Symbol, sympy.Expr]:
    """``NAME=VALUE`` each, or several split by commas (``theta=pi, u=0``, as ``check --at``
    takes them); ``allowed`` limits which symbols may be assigned."""
    where = Location.whole(option)
    names = assignable(model)
    default = [s.meaning for s in model.state_space.states] + [
        *model.state_space.inputs,
        *model.state_space.disturbances,
    ]
    targets = set(allowed if allowed is not None else default)
    result: dict[sympy.Symbol, sympy.Expr] = {}
    for text in (piece for given in texts for piece in _pieces(given)):
        try:
            tree = parse(text, "equation")
        except ExprError as error:
            if "expected an equation" in error.message:
                raise SpecError(f"{option} takes NAME=VALUE, not '{text}'", where) from None
            raise error.at(where) from None
        assert isinstance(tree, Equation)
        left = tree.left
        if not isinstance(left, Name):
            raise ExprError("the left side must be a name", text, left.start, left.end).at(where)
        written = left.name + "'" * left.primes
        symbol = names.get(written)
        if symbol is None or symbol not in targets:
            choices = sorted(n for n, s in names.items() if s in targets)
            reason = (
                f"'{written}' cannot be set here"
                if symbol is not None
                else f"unknown name '{written}'{did_you_mean(written, choices)}"
            )
            raise ExprError(
                f"{reason}; {option} takes one of {', '.join(choices)}", text, left.start, left.end
            ).at(where)
        if symbol in result:
            raise ExprError(f"{option} gives '{written}' twice", text, left.start, left.end).at(
                where
            )
        only_parameters(tree.right, text, model.spec, where)
        try:
            value = Builder(text, parameter_namespace(model.spec)).build(tree.right)
        except ExprError as error:
            raise error.at(where) from None
        if value.has(sympy.zoo, sympy.nan, sympy.oo, -sympy.oo):
            raise ExprError("the value is undefined", text, tree.right.start, tree.right.end).at(
                where
            )
        result[symbol] = value
    return result


def _pieces(text: str) -> list[str]:
    """``text`` split at its commas outside parentheses and brackets (``atan2(a, b)`` stays
    whole), each piece stripped (a trailing comma ends the list); one piece when there is no such comma."""
    pieces: list[str] = []
    depth = 0
    start = 0
    for index, char in enumerate(text):
        if char in "([":
            depth += 1
        elif char in ")]":
            depth -= 1
        elif char == "," and depth == 0:
            pieces.append(text[start:index].strip())
            start = index + 1
    if not pieces:
        return [text]
    last = text[start:].strip()
    return [*pieces, last] if last else pieces  # a trailing comma ends the list
