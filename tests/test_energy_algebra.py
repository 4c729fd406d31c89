"""The energy method's own algebra gives exactly what sympy gives: partial derivatives as
sympy.diff, expansion by distribution as sympy.expand, and the tidying short cuts as
sympy.factor_terms and sympy.factor (the same tree, compared by srepr)."""

from __future__ import annotations

import random

import pytest
import sympy

from modelgen.expr import symbols
from modelgen.laws import tidy
from modelgen.laws.monomials import expanded, expanded_sum, plain_terms
from modelgen.laws.partial import partial

x, y, m, l = sympy.symbols("x y m l", positive=True)
a, b = symbols.signal("theta1"), symbols.signal("theta2")
a_dot = symbols.signal("theta1", 1)
reel = symbols.varying_parameter("r")
LEAVES = [
    x,
    y,
    m,
    a,
    b,
    a_dot,
    2,
    -1,
    sympy.Rational(1, 2),
    1 / x,
    reel,
    reel**2,
    sympy.sin(a),
    sympy.cos(a - b),
    sympy.cos(a) ** 2,
    sympy.sin(a + 2 * b),
    sympy.sin(2 * (a + b)),
    1 / sympy.cos(a),
    sympy.exp(x),
    sympy.sqrt(x),
    (x + a) ** 2,
    1 / (x + y),
    sympy.log(x * y),
    sympy.pi,
]


def _expressions(count: int, seed: int) -> list[sympy.Expr]:
    rng = random.Random(seed)

    def draw(depth: int) -> sympy.Expr:
        if depth == 0:
            return sympy.sympify(rng.choice(LEAVES))
        parts = [draw(depth - 1) for _ in range(rng.randint(2, 3))]
        return sympy.Add(*parts) if rng.random() < 0.5 else sympy.Mul(*parts)

    return [draw(rng.choice((1, 2, 2, 3))) for _ in range(count)]


EXPRESSIONS = _expressions(60, seed=18)


@pytest.mark.parametrize("index", range(0, len(EXPRESSIONS), 3))
def test_expanded_is_sympy_expand(index: int) -> None:
    for expr in EXPRESSIONS[index : index + 3]:
        assert sympy.srepr(expanded(expr)) == sympy.srepr(sympy.expand(expr)), expr


def test_distribution_is_taken_and_refused_where_it_should_be() -> None:
    # sums of plain monomials distribute; exp, log, a power of a sum, sqrt go to sympy.expand
    found = plain_terms(m * (x * sympy.cos(a) + sympy.sin(a) * a_dot))
    assert found is not None
    assert set(found) == {m * x * sympy.cos(a), m * a_dot * sympy.sin(a)}
    for refused in (sympy.exp(x) * (x + y), (x + a) ** 2, sympy.sqrt(x) * y, sympy.log(x * y)):
        assert plain_terms(refused) is None
    assert sum(plain_terms(e) is not None for e in EXPRESSIONS) >= 10  # the fast path is tried


def test_expanded_sum_is_the_expansion_of_the_sum_of_products() -> None:
    products = [(e, EXPRESSIONS[i + 1], a_dot) for i, e in enumerate(EXPRESSIONS[:60:2])]
    products.append((sympy.S.Zero, x))
    whole = sympy.expand(sympy.Add(*(sympy.Mul(*p) for p in products)))
    assert sympy.srepr(expanded_sum(products)) == sympy.srepr(whole)
    plain = [(m, l * sympy.cos(a), l * sympy.cos(b)), (m, l * sympy.sin(a), l * sympy.sin(b))]
    assert expanded_sum(plain) == l**2 * m * sympy.cos(a) * sympy.cos(b) + l**2 * m * sympy.sin(
        a
    ) * sympy.sin(b)


@pytest.mark.parametrize("index", range(0, len(EXPRESSIONS), 3))
def test_partial_is_sympy_diff(index: int) -> None:
    for expr in EXPRESSIONS[index : index + 3]:
        for symbol in (a, a_dot, x):
            ours, theirs = partial(expr, symbol), sympy.diff(expr, symbol)
            assert sympy.srepr(sympy.expand(ours)) == sympy.srepr(sympy.expand(theirs)), expr


def test_partial_by_the_chain_rule() -> None:
    entry = l**2 * (m + x) * sympy.cos(a - b)
    assert partial(entry, a) == -(l**2) * (m + x) * sympy.sin(a - b)
    assert partial(entry, b) == l**2 * (m + x) * sympy.sin(a - b)
    assert partial(sympy.sin(a) ** 3, a) == 3 * sympy.sin(a) ** 2 * sympy.cos(a)
    assert partial(reel * sympy.sin(a), a) == reel * sympy.cos(a)
    assert partial(x * y, a) == 0


def test_tidy_short_cuts_are_factor_terms_and_factor() -> None:
    rng = random.Random(7)
    names = [m, l, x, symbols.signal("x"), a_dot]
    for _ in range(200):
        monomial = sympy.Mul(
            rng.choice([1, -1, 2, -3, sympy.Rational(1, 2), sympy.Rational(-3, 4)]),
            *(rng.choice(names) ** rng.choice([1, 2, 3, -1, -2]) for _ in range(3)),
        )
        assert tidy._factor(monomial) == sympy.factor(monomial)
        assert sympy.srepr(tidy._factor(monomial)) == sympy.srepr(sympy.factor(monomial))
        trig = rng.choice(
            [sympy.cos(a - b), sympy.sin(b - a), sympy.cos(a) ** 2, sympy.cos(2 * a + 2 * b)]
        )
        term = monomial * trig
        assert sympy.srepr(tidy._factor_terms(term)) == sympy.srepr(sympy.factor_terms(term))
    total = m * l * sympy.cos(a) + m * x * sympy.cos(b)
    assert tidy._factor_terms(total) == m * (l * sympy.cos(a) + x * sympy.cos(b))


def test_tidy_pairs_the_identities() -> None:
    rod = m * l**2 * (sympy.cos(a) ** 2 + sympy.sin(a) ** 2)
    assert tidy.tidy(rod) == l**2 * m
    coupling = m * l * x * (sympy.cos(a) * sympy.cos(b) + sympy.sin(a) * sympy.sin(b))
    assert tidy.tidy(coupling) == l * m * x * sympy.cos(a - b)
