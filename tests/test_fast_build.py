"""The direct construction of sums and products (modelgen/expr/fast.py, issue 19) against sympy's
own evaluation: each built expression is the tree sympy builds, and every model derived with the
shortcut equals the model derived with it switched off (the general path), record for record
and in its text and JSON output."""

from __future__ import annotations

import random
from pathlib import Path

import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st

from modelgen.analysis.model import Model
from modelgen.api import build
from modelgen.expr import fast
from modelgen.render.document import plain
from modelgen.render.json_output import derive_json
from modelgen.render.text import derive_sections

ROOT = Path(__file__).resolve().parent.parent
MODELS = sorted((ROOT / "models").glob("*.yaml"))

x, y, z = sympy.symbols("x y z", real=True)
k, m = sympy.symbols("k m", positive=True)
other_x = sympy.Symbol("x")  # the same name as x, other assumptions: a different symbol
A = sympy.Symbol("A", commutative=False)
t = sympy.Symbol("t", real=True)
ATOMS = [x, y, z, k, m, other_x, sympy.Dummy("d"), sympy.sin(x), sympy.Function("f")(t), A]
NUMBERS = [0, 1, -1, 2, -3, sympy.Rational(1, 2), sympy.Rational(-2, 3), sympy.Float(0.5)]


INFINITE = (sympy.oo, -sympy.oo, sympy.zoo, sympy.nan)


def _leaf() -> st.SearchStrategy[sympy.Expr]:
    return st.one_of(
        st.sampled_from(ATOMS), st.sampled_from(NUMBERS).map(sympy.sympify), st.just(sympy.oo)
    )


def _combine(children: st.SearchStrategy[sympy.Expr]) -> st.SearchStrategy[sympy.Expr]:
    pairs = st.lists(children, min_size=1, max_size=3)
    return st.one_of(
        pairs.map(lambda args: sympy.Add(*args)),
        pairs.map(lambda args: sympy.Mul(*args)),
        st.tuples(children, st.sampled_from([-1, 2, -2, sympy.Rational(1, 2)])).map(
            lambda pair: sympy.Pow(*pair)
        ),
        children.map(lambda e: -e),
    )


EVALUATED = st.recursive(_leaf(), _combine, max_leaves=8)
_FINITE = st.lists(EVALUATED, min_size=1, max_size=3).filter(
    lambda args: not any(a.has(*INFINITE) for a in args)
)
# Also unevaluated products of evaluated parts, as terms.negated builds them (of finite parts:
# sympy cannot print an unevaluated oo*nan).
EXPRESSIONS = st.one_of(EVALUATED, _FINITE.map(lambda args: sympy.Mul(*args, evaluate=False)))


def _same(built: sympy.Expr, expected: sympy.Expr) -> None:
    assert sympy.srepr(built) == sympy.srepr(expected)
    assert built == expected and hash(built) == hash(expected)
    assert built.is_commutative == expected.is_commutative


@settings(max_examples=600, deadline=None)
@given(st.lists(EXPRESSIONS, min_size=0, max_size=5))
def test_add_is_sympys_sum(terms: list[sympy.Expr]) -> None:
    _same(fast.add(terms), sympy.Add(*terms))


@settings(max_examples=600, deadline=None)
@given(st.lists(EXPRESSIONS, min_size=0, max_size=5))
def test_mul_is_sympys_product(factors: list[sympy.Expr]) -> None:
    _same(fast.mul(factors), sympy.Mul(*factors))


@settings(max_examples=400, deadline=None)
@given(EXPRESSIONS, EXPRESSIONS)
def test_sub_is_sympys_difference(first: sympy.Expr, second: sympy.Expr) -> None:
    _same(fast.sub(first, second), first - second)


@settings(max_examples=300, deadline=None)
@given(EXPRESSIONS)
def test_free_symbols_are_sympys(expr: sympy.Expr) -> None:
    bound = sympy.Integral(x * y, (x, 0, 1))  # x is bound: not free
    for tree in (expr, expr + bound, sympy.Function("g")(expr) * bound):
        assert fast.free_symbols(tree) == tree.free_symbols


def test_the_shortcut_builds_what_a_chain_needs() -> None:
    """The cases the laws meet: a stretch, a spring force, a residual, a state-form entry;
    each is built directly (not handed to sympy) and is sympy's tree."""
    x1, x2, k2, m1 = sympy.symbols("x1 x2 k2 m1", real=True)
    cases = [
        ((x2, -x1), sympy.Add),
        ((k2 * x1, -k2 * x2, m1 * x1), sympy.Add),
        ((sympy.Rational(3), k2 * x1, x2), sympy.Add),
    ]
    for terms, _ in cases:
        built = fast.try_add(terms)
        assert built is not None
        _same(built, sympy.Add(*terms))
    for factors in [
        (k2, x2 - x1),
        (sympy.S.NegativeOne, sympy.Pow(m1, -1)),
        (k2 + x1, -1 / m1),
        (-k2, 1 / m1),
    ]:
        built = fast.try_mul(factors)
        assert built is not None
        _same(built, sympy.Mul(*factors))
    # What combines or distributes goes to sympy: x + x, 2 (x1 + x2), m1 / m1.
    assert fast.try_add((x1, x1)) is None
    assert fast.try_mul((sympy.Integer(2), x1 + x2)) is None
    assert fast.try_mul((m1, 1 / m1)) is None
    with fast.general():
        assert fast.try_add((x2, -x1)) is None and fast.try_mul((k2, x1)) is None


def _records(model: Model) -> list[str]:
    """Every record of the model as srepr: residuals, loads, ODE terms, classification, state
    form, matrices."""
    d = model.derivation
    show = sympy.srepr
    rows = [show(r) for r in d.residuals]
    rows += [show(f.value) + f.label + f.reason for b in d.balances for f in b.forces]
    rows += [show(b.inertia_term) + b.law for b in d.balances]
    rows += [name + show(e) for name, e in d.outputs]
    rows += [repr(d.notes), repr(d.meanings)]
    rows += [name + show(v) for name, v in sorted(d.quantities.items())]
    for ode in model.odes:
        terms = [(t.coefficient, t.monomial) for t in (*ode.lhs, "=", *ode.rhs) if t != "="]
        rows.append(f"{ode.unknown} {ode.order} {len(ode.lhs)} {show(terms)}")
    c = model.classification
    rows.append(show([c.orders, c.highest, c.conditions, c.linear, c.smooth, c.time_invariant]))
    rows.append(show([(n.value, n.how, n.of, n.degree) for n in c.nonlinear_terms]))
    rows.append(show([c.linear_in, c.forcing, c.time_parts, c.unheld_forcing]))
    form = model.state_space
    for terms in (*form.f_terms, *form.h_terms):
        rows.append(show([(t.coefficient, t.monomial) for t in terms]))
    for name, matrix in (form.matrices or {}).items():
        rows.append(name + show(sorted(matrix.entries.items())))
    rows.append(show(form.constant) + repr(form.inversion))
    return rows


def _outputs(model: Model) -> tuple[list[str], str, str]:
    text = plain(derive_sections(model))
    return _records(model), text, derive_json(model)


def _both_ways(path: Path) -> None:
    fast_way = _outputs(build(str(path)))
    with fast.general():
        general_way = _outputs(build(str(path)))
    assert fast_way[0] == general_way[0]
    assert fast_way[1:] == general_way[1:]


@pytest.mark.parametrize("path", MODELS, ids=[p.stem for p in MODELS])
def test_every_bundled_model_is_the_same_either_way(path: Path) -> None:
    _both_ways(path)


def _random_chain(draw: random.Random, bodies: int) -> str:
    """A chain with random links (spring, damper or both, symbolic or numeric), directions,
    a force on a random body, a ground link or not, and an output of a stretch or a velocity."""
    lines = ["name: random_chain", "domain: translational", "parameters:"]
    names = [f"{p}{i}" for i in range(1, bodies + 1) for p in "mkb"]
    lines += [f"  {name}: {{}}" for name in names]
    lines += ["inputs:", "  F: {}", "disturbances:", "  d: {}", "coordinates:"]
    for i in range(1, bodies + 1):
        sense = draw.choice(["right", "right", "left"])
        lines.append(f"  x{i}: {{inertia: m{i}, positive: {sense}}}")
    lines.append("elements:")
    for i in range(1, bodies + 1):
        other = f"x{i - 1}" if i > 1 else "ground"
        if i > 1 and draw.random() < 0.2:
            other = "ground"
        links = draw.choice([("spring",), ("damper",), ("spring", "damper")])
        for link in links:
            field = "k" if link == "spring" else "b"
            value = draw.choice([f"{field}{i}", f"2*{field}{i}", str(draw.randint(1, 9))])
            lines.append(f"  - {{type: {link}, {field}: {value}, between: [x{i}, {other}]}}")
    lines.append(f"  - {{type: force, value: F, on: x{draw.randint(1, bodies)}}}")
    if draw.random() < 0.5:
        lines.append(f"  - {{type: force, value: d, on: x{draw.randint(1, bodies)}}}")
    lines.append("outputs:")
    last = f"x{bodies}"
    output = draw.choice([last, f"{last}'", f"{last} - x1", f"m{bodies}*{last}''"])
    lines.append(f'  y: {{value: "{output}"}}')
    return "\n".join(lines) + "\n"


def test_random_chains_are_the_same_either_way(tmp_path: Path) -> None:
    draw = random.Random(1919)
    for case in range(25):
        path = tmp_path / f"chain{case}.yaml"
        path.write_text(_random_chain(draw, draw.randint(1, 7)), encoding="utf-8")
        _both_ways(path)


def test_ladders_are_the_same_either_way(tmp_path: Path) -> None:
    from ladder import ladder_yaml

    for sections, shared, method in [(1, False, "loop"), (4, True, "loop"), (6, False, "node")]:
        path = tmp_path / f"ladder{sections}.yaml"
        path.write_text(ladder_yaml(sections, shared, method), encoding="utf-8")
        _both_ways(path)
