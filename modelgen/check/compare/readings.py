"""Another reading of the same answers: a parameter defined by an expression may be answered by
its definition (k0 (1 + e cos(w t)) for k(t)), and a parameter with a numeric value by that
number (9.81 for g). The checker grades a wrong answer once more in this reading; the answer is
right when it passes there, with a note saying what was read."""

from __future__ import annotations

from dataclasses import dataclass, replace

import sympy

from modelgen.check.read.answers import Answer
from modelgen.check.read.parse import tree
from modelgen.check.reference import ModelEquation, Reference, terms_of
from modelgen.errors import ExprError
from modelgen.expr import symbols
from modelgen.expr.syntax import Name, Num, nodes


@dataclass(frozen=True)
class Reading:
    ref: Reference  # the reference that reads definitions and values
    definitions: tuple[tuple[str, sympy.Expr], ...]  # k -> its definition (time-varying ones)
    values: tuple[tuple[str, sympy.Expr], ...]  # g -> 981/100


def reading(ref: Reference) -> Reading | None:
    """The other reading of ``ref``'s model (None when no parameter has a definition or value)."""
    expand: dict[sympy.Expr, sympy.Expr] = {}
    numbers: dict[sympy.Expr, sympy.Expr] = {}
    definitions, values = [], []
    for parameter in ref.model.spec.parameters:
        if parameter.definition is not None and parameter.symbol != parameter.definition:
            expand[parameter.symbol] = parameter.definition
            definitions.append((parameter.name, parameter.definition))
        elif parameter.value is not None:
            number = sympy.Rational(repr(parameter.value))
            # 0 and 1 are everywhere in an answer; they stand for no parameter.
            if abs(number) not in (0, 1) and number not in numbers:
                numbers[number] = parameter.symbol
                values.append((parameter.name, number))
    if not expand and not numbers:
        return None
    odes = tuple(_expanded(ref, equation, expand) for equation in ref.odes)
    other = replace(
        ref,
        odes=odes,
        f=tuple(e.xreplace(expand) for e in ref.f),
        outputs={name: e.xreplace(expand) for name, e in ref.outputs.items()},
        expand=expand,
        numbers=numbers,
    )
    return Reading(other, tuple(definitions), tuple(values))


def _expanded(
    ref: Reference, equation: ModelEquation, expand: dict[sympy.Expr, sympy.Expr]
) -> ModelEquation:
    if not expand:
        return equation
    residual = equation.residual.xreplace(expand)
    return replace(equation, residual=residual, terms=terms_of(residual, ref.is_signal))


def numbers_used(reading: Reading, answer: Answer) -> list[tuple[str, sympy.Expr]]:
    """The parameters whose values the answer writes as numbers (as read by the parser)."""
    try:
        root = tree(answer, reading.ref.known_names(), _form(answer))
    except ExprError:
        return []
    written = set()
    for node in nodes(root):
        if isinstance(node, Num):
            try:
                written.add(abs(sympy.Rational(node.text)))
            except (TypeError, ValueError):
                continue
    return [(name, number) for name, number in reading.values if number in written]


def uses_definitions(reading: Reading, answer: Answer) -> bool:
    """The answer writes a definition's own names (k0, e, w) for a parameter it stands for."""
    inner = {
        getattr(s, "name", "")
        for _, definition in reading.definitions
        for s in definition.free_symbols
    }
    try:
        root = tree(answer, reading.ref.known_names(), _form(answer))
    except ExprError:
        return False
    return any(isinstance(node, Name) and node.name in inner for node in nodes(root))


def note(reading: Reading, answer: Answer) -> str:
    """What the other reading read in this answer: '9.81 is g', 'k = k0 (1 + e cos(w t))'."""
    ref = reading.ref
    parts = [
        f"{ref.quote(decimal(number))} is {ref.show_name(name)}"
        for name, number in numbers_used(reading, answer)
    ]
    parts += [ref.show_equal(name, definition) for name, definition in reading.definitions]
    return "; ".join(parts)


def decimal(number: sympy.Expr) -> str:
    value = float(number)
    return str(int(value)) if value == int(value) else repr(value)


def _form(answer: Answer) -> str:
    return "equation" if "=" in answer.text else "expression"


def signed_coordinates(ref: Reference) -> tuple[str, ...]:
    """The coordinates whose sign the model's equations keep (|r|, sgn(r)): those not declared
    ``range: positive``, where a spring along r has length |r|."""
    used: set[sympy.Basic] = set()
    for equation in ref.odes:
        used |= equation.residual.atoms(sympy.Abs, sympy.sign)
    inside = {atom.args[0] for atom in used}
    return tuple(
        c.name
        for c in ref.model.spec.coordinates
        if c.range != "positive" and symbols.signal(c.name) in inside
    )


def positive_reading(ref: Reference, names: tuple[str, ...]) -> Reference:
    """``ref`` read as if the coordinates ``names`` were positive: |r| = r, sgn(r) = 1."""
    mapping: dict[sympy.Basic, sympy.Expr] = {}
    for name in names:
        q = symbols.signal(name)
        mapping[sympy.Abs(q)] = q
        mapping[sympy.sign(q)] = sympy.S.One
    odes = tuple(_expanded(ref, equation, mapping) for equation in ref.odes)
    return replace(
        ref,
        odes=odes,
        f=tuple(e.xreplace(mapping) for e in ref.f),
        outputs={name: e.xreplace(mapping) for name, e in ref.outputs.items()},
    )


NEAR = sympy.Rational(1, 20)  # a number within 5 % of a parameter's value stands for it


@dataclass(frozen=True)
class NearValue:
    """A number written close to a parameter's value but not it (9.8 for g = 9.81)."""

    name: str
    value: sympy.Expr  # the spec's value
    written: str  # as the answer writes it
    start: int
    end: int


def near_values(reading: Reading, answer: Answer) -> list[NearValue]:
    """The numbers of the answer near a parameter's value (within NEAR), each where it is
    written; only where the answer's text at that place is the number itself."""
    try:
        root = tree(answer, reading.ref.known_names(), _form(answer))
    except ExprError:
        return []
    found: list[NearValue] = []
    for node in nodes(root):
        if isinstance(node, Num):
            try:
                number = sympy.Rational(node.text)
            except (TypeError, ValueError):
                continue
            if answer.text[node.start : node.end] != node.text:
                continue
            for name, value in reading.values:
                if number != value and abs(number - value) <= NEAR * abs(value):
                    found.append(NearValue(name, value, node.text, node.start, node.end))
                    break
    return sorted(found, key=lambda n: n.start)


def with_values(answer: Answer, near: list[NearValue]) -> Answer:
    """The answer with each near number written as the spec's value (9.8 -> 9.81)."""
    text = answer.text
    for item in sorted(near, key=lambda n: -n.start):
        text = text[: item.start] + decimal(item.value) + text[item.end :]
    return replace(answer, text=text)
