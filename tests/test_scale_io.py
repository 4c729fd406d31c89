"""The input/output fast paths of issue 19, each against the computation it replaces: the text of
a linear row's terms, the printer that remembers what it printed, and the YAML reader's guard
on flow nesting."""

from __future__ import annotations

import random

import pytest
import sympy

from modelgen.analysis.terms import Term, term_text
from modelgen.errors import Location, SpecError
from modelgen.expr import symbols
from modelgen.expr.printer import SyntaxPrinter
from modelgen.render.linear_terms import linear_term_text
from modelgen.spec import yamltree

NAMES = ("m1", "k1", "k2", "b1", "theta", "g", "l")
ORDER = {name: index for index, name in enumerate(("x1", "x2", "F", *NAMES))}


def _coefficients(draw: random.Random) -> sympy.Expr:
    """A coefficient of the shapes a model's rows have, and of a few they do not."""
    parameters = [symbols.parameter(name) for name in NAMES]
    numbers = [sympy.Integer(n) for n in (0, 1, -1, 2, -2, 3)]
    numbers += [sympy.Rational(1, 2), sympy.Rational(-1, 2), sympy.Rational(3, 4)]
    numbers += [sympy.Rational(-3, 4), sympy.Float(0.5), sympy.Float(-2.0)]

    def factor() -> sympy.Expr:
        kind = draw.randrange(7)
        if kind == 0:
            return draw.choice(numbers)
        if kind == 1:
            return draw.choice(parameters) ** draw.choice([-2, -1, -1, 2, 3])
        if kind == 2:  # a sum: k1 + k2, -k1 - k2, k1 - b1/m1
            parts = draw.sample(parameters, draw.randint(2, 3))
            return sympy.Add(*(p * draw.choice([1, -1, 2, sympy.Rational(1, 2)]) for p in parts))
        if kind == 3:
            return sympy.sin(draw.choice(parameters))
        return draw.choice(parameters)

    product = sympy.Mul(*(factor() for _ in range(draw.randint(1, 4))))
    if draw.random() < 0.1:  # the unevaluated products terms.negated can leave
        return sympy.Mul(draw.choice(numbers[3:]), product, evaluate=False)
    return product


@pytest.mark.parametrize("display", [False, True])
def test_linear_term_text_is_term_text(display: bool) -> None:
    draw = random.Random(19)
    monomials = [symbols.signal(name) for name in ("x1", "x2", "F")]
    monomials += [symbols.signal("x1") ** 2, symbols.signal("x1") * symbols.signal("x2")]
    direct = 0
    fast = SyntaxPrinter(ORDER, display=display)  # one printer, as a model's rendering has
    for _ in range(4000):
        term = Term(_coefficients(draw), draw.choice(monomials))
        expected = term_text(term, SyntaxPrinter(ORDER, display=display))
        assert linear_term_text(term, fast) == expected, term
        direct += term.monomial.is_Symbol
    assert direct > 2000  # the direct path is taken, and agrees each time


def test_the_printer_remembers_without_mixing_contexts() -> None:
    """Printing many expressions with one printer (which remembers each subexpression's text,
    grouping and precedence) gives what a fresh printer gives for each."""
    draw = random.Random(7)
    shared = SyntaxPrinter(ORDER)
    for _ in range(1500):
        expr = _coefficients(draw) * draw.choice([symbols.signal("x1"), sympy.S.One])
        if draw.random() < 0.3:
            expr = expr + _coefficients(draw)
        if draw.random() < 0.2:
            expr = expr ** draw.choice([2, -1, sympy.Rational(1, 2)])
        assert shared.doprint(expr) == SyntaxPrinter(ORDER).doprint(expr), expr


def _flow_depth_by_character(text: str, file: str) -> None:
    """The guard as it was first written, a character at a time."""
    depth, quote, comment = 0, "", False
    line, column = 1, 0
    for ch in text:
        column += 1
        if ch == "\n":
            line, column, comment = line + 1, 0, False
            continue
        if comment:
            continue
        if quote:
            if ch == quote:
                quote = ""
            continue
        if ch in "'\"":
            quote = ch
        elif ch == "#":
            comment = True
        elif ch in "[{":
            depth += 1
            if depth >= yamltree.MAX_DEPTH:
                raise SpecError(
                    f"spec is nested more than {yamltree.MAX_DEPTH} levels deep",
                    Location(file, line, column),
                )
        elif ch in "]}":
            depth = max(depth - 1, 0)


def _refusal(guard: object, text: str) -> str | None:
    try:
        guard(text, "spec.yaml")  # type: ignore[operator]
    except SpecError as exc:
        return exc.render()
    return None


@pytest.mark.parametrize("depth", [1, 2, 3, 5])
def test_flow_depth_guard_refuses_where_it_did(depth: int, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(yamltree, "MAX_DEPTH", depth)
    draw = random.Random(depth)
    refused = 0
    for _ in range(5000):
        text = "".join(draw.choice("[[{{]}}'\"#\na \t") for _ in range(draw.randint(0, 30)))
        expected = _refusal(_flow_depth_by_character, text)
        assert _refusal(yamltree._flow_depth, text) == expected, repr(text)
        refused += expected is not None
    assert refused > 100


def test_flow_depth_guard_at_full_depth() -> None:
    text = "a: 'x # [' # [[\nb: " + "[" * 39 + "1" + "]" * 39 + "\nc: " + "{x: " * 40
    assert _refusal(yamltree._flow_depth, text) == _refusal(_flow_depth_by_character, text)
    assert _refusal(yamltree._flow_depth, text) == (
        "spec.yaml:3:160: error: spec is nested more than 40 levels deep"
    )
