"""Answer text -> sympy, only through modelgen's parser (plain syntax or its LaTeX front-end).

Every error is placed at the answer's own location, with a caret under the offending text.
"""

from __future__ import annotations

import re
from collections.abc import Iterable

import sympy

from modelgen.check.limits import TooLarge, guard_size
from modelgen.check.read.answers import Answer
from modelgen.check.reference import Reference
from modelgen.errors import ExprError, Location, caret_excerpt
from modelgen.expr.build import Builder
from modelgen.expr.latex import parse_latex
from modelgen.expr.namespace import Namespace
from modelgen.expr.printer import display_name
from modelgen.expr.syntax import Equation, Matrix, Node, parse


def located(error: ExprError, loc: Location) -> ExprError:
    """The error placed at the answer, always with its caret: an answer is one line the
    student typed, so the excerpt is what shows them where."""
    placed = error.at(loc)
    if not placed.excerpt and placed.source:
        placed.excerpt = caret_excerpt(placed.source, placed.offset, placed.end)
    return placed


# Leibniz's d^2x/dt^2 in plain text (the parser reads d^2x as d^(2 x), and d2x/dt2): x''.
_LEIBNIZ = re.compile(r"\bd\^([2-9])\s*([A-Za-z][A-Za-z0-9_]*)\s*/\s*dt\^\1\b")


def _leibniz(match: re.Match[str]) -> str:
    """d^2x/dt^2 as x'', the name in its own columns and padded to the length written, so that
    an error's column is the answer's."""
    lead = match.start(2) - match.start()
    return (" " * lead + match[2] + "'" * int(match[1])).ljust(len(match[0]))


def tree(answer: Answer, known: Iterable[str], form: str, text: str | None = None) -> Node:
    source = answer.text if text is None else text
    try:
        if answer.latex:
            return parse_latex(source, known, form)
        return parse(_LEIBNIZ.sub(_leibniz, source), form)
    except ExprError as error:
        error.source = source  # the answer as written (d^2x/dt^2 is read as x'')
        raise located(error, answer.loc) from None


def build(
    answer: Answer, node: Node, namespace: Namespace, ref: Reference, text: str | None = None
) -> sympy.Expr:
    """One expression node, normalised (velocity names, exact decimals) and size-checked."""
    source = answer.text if text is None else text
    try:
        value = Builder(source, namespace).build(node)
        if value.has(sympy.zoo, sympy.nan, sympy.oo, -sympy.oo):
            raise ExprError(
                "expression is undefined (division by zero or infinity)",
                source,
                node.start,
                node.end,
            )
        value = ref.normalise(value)
        guard_size(value)
    except TooLarge as error:
        raise located(ExprError(error.message, source, node.start, node.end), answer.loc) from None
    except ExprError as error:
        raise located(_for_student(error, answer, ref, namespace), answer.loc) from None
    return value


def _for_student(
    error: ExprError, answer: Answer, ref: Reference, namespace: Namespace
) -> ExprError:
    """An unknown name in a student's answer: name the model's variables instead of the
    parser's advice to declare it in the spec (the student cannot change the spec), and a name
    in the wrong case its twin whatever the parser suggested."""
    message = error.message
    if answer.from_spec or not message.startswith("unknown name '"):
        return error
    name = message.split("'")[1]
    spec = ref.model.spec
    states = [s.name for s in ref.model.state_space.states]
    # States the answer names itself (z1' = z2, or --states "z1=q, ..."): those it may use.
    own = [
        n
        for n in namespace.names()
        if (entry := namespace.get(n)) is not None and entry.kind == "state" and n not in states
    ]
    if own:
        also = f" (your states are {', '.join(own)})"
        states = own
    else:
        also = f" (its states are {', '.join(states)})" if states else ""
    names = [*ref.model.derivation.unknowns, *states]
    names += [q.name for q in (*spec.parameters, *spec.inputs, *spec.disturbances)]
    # A name in the wrong case (z_B) is its twin (z_b), before the parser's closer spelling.
    twin = next((n for n in names if n != name and n.lower() == name.lower()), None)
    if "declare it in the spec" not in message and twin is None:
        return error
    # Names to type, in text whatever the answer's notation (K_e reads as Ke, not \mathit{Ke}).
    unknowns = [display_name(u) for u in ref.model.derivation.unknowns]
    coordinates = (
        f"the model's coordinate is {unknowns[0]}"
        if len(unknowns) == 1
        else f"the model's coordinates are {', '.join(unknowns)}"
    )
    others = [display_name(q.name) for q in (*spec.parameters, *spec.inputs, *spec.disturbances)]
    if others:
        coordinates += f"; its parameters and inputs are {', '.join(others)}"
    said = (
        f"unknown name '{name}'; did you mean '{display_name(twin)}'? {coordinates[0].upper()}"
        f"{coordinates[1:]}"
        if twin
        else f"unknown name '{name}': {coordinates}"
    )
    return ExprError(
        f"{said}{also}",
        error.source,
        error.offset,
        error.end,
        error.location,
        error.syntax,
    )


def equation(
    answer: Answer, namespace: Namespace, ref: Reference, known: Iterable[str] | None = None
) -> tuple[sympy.Expr, sympy.Expr]:
    node = tree(answer, ref.known_names() if known is None else known, "equation")
    assert isinstance(node, Equation)
    return build(answer, node.left, namespace, ref), build(answer, node.right, namespace, ref)


def expression(answer: Answer, namespace: Namespace, ref: Reference) -> sympy.Expr:
    return build(answer, tree(answer, ref.known_names(), "expression"), namespace, ref)


def matrix(answer: Answer, namespace: Namespace, ref: Reference) -> list[list[sympy.Expr]]:
    """A matrix answer [[a, b], [c, d]] or [a b; c d] (a bare expression is a 1 x 1 matrix)."""
    return read_matrix(answer, namespace, ref)[0]


def read_matrix(
    answer: Answer, namespace: Namespace, ref: Reference
) -> tuple[list[list[sympy.Expr]], tuple[str, ...]]:
    """The matrix, and how its spacing was read where it reads two ways ([a -b])."""
    node = tree(answer, ref.known_names(), "expression")
    if not isinstance(node, Matrix):
        return [[build(answer, node, namespace, ref)]], ()
    return _cells(answer, node, namespace, ref), node.readings


def _cells(
    answer: Answer, node: Matrix, namespace: Namespace, ref: Reference
) -> list[list[sympy.Expr]]:
    rows = [[build(answer, cell, namespace, ref) for cell in row] for row in node.rows]
    if not rows or not rows[0]:
        raise located(ExprError("empty matrix", answer.text, node.start, node.end), answer.loc)
    return rows


def split_list(answer: Answer) -> list[tuple[str, int]]:
    """'x1 = q, x2 = q'' -> each item with its offset; commas inside brackets do not split."""
    text = answer.text
    items: list[tuple[str, int]] = []
    depth, start = 0, 0
    for index, ch in enumerate(text):
        if ch in "([{":
            depth += 1
        elif ch in ")]}":
            depth -= 1
        elif ch in ",;" and depth == 0:
            items.append((text[start:index], start))
            start = index + 1
    items.append((text[start:], start))
    return [(item, offset) for item, offset in items if item.strip()]


def item_error(answer: Answer, message: str, offset: int, length: int) -> ExprError:
    return located(ExprError(message, answer.text, offset, offset + max(1, length)), answer.loc)


def sub_answer(answer: Answer, item: str, offset: int) -> tuple[Answer, str]:
    """An item of a list answer as an answer of its own, placed where it sits in the text."""
    loc = answer.loc.shifted(offset) if "\n" not in answer.text[:offset] else answer.loc
    return Answer(answer.kind, item, answer.label, loc, answer.latex, answer.from_spec), item
