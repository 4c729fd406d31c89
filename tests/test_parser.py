"""The expression parser: valid forms, every error class, hostile strings, the print round trip."""

from __future__ import annotations

import time

import pytest
import sympy
from hypothesis import given, settings
from hypothesis import strategies as st
from sympy.calculus.accumulationbounds import AccumBounds

from modelgen.errors import ExprError
from modelgen.expr import symbols
from modelgen.expr.build import build_equation, build_expression
from modelgen.expr.namespace import Namespace, parameter_entry, signal_entry
from modelgen.expr.printer import to_display, to_text

m, b, k, g, l, k1, k3 = (symbols.parameter(n) for n in ("m", "b", "k", "g", "l", "k1", "k3"))
q, q1, q2 = symbols.signal("q"), symbols.signal("q", 1), symbols.signal("q", 2)
theta = symbols.signal("theta")
u, d = symbols.signal("u"), symbols.signal("d")


def namespace() -> Namespace:
    space = Namespace()
    for name in ("m", "b", "k", "g", "l", "k1", "k3"):
        space.add(name, parameter_entry(name))
    space.add("c", parameter_entry("c", varying=True))
    space.add("q", signal_entry("coordinate", "q", 9))
    space.add("theta", signal_entry("coordinate", "theta", 9))
    space.add("v", signal_entry("coordinate", "v", 9, base="q", order=1))
    space.add("u", signal_entry("input", "u", 2))
    space.add("d", signal_entry("disturbance", "d", 2))
    return space


def expr(text: str) -> sympy.Expr:
    return build_expression(text, namespace())


def error(text: str, equation: bool = False) -> ExprError:
    with pytest.raises(ExprError) as caught:
        if equation:
            build_equation(text, namespace())
        else:
            build_expression(text, namespace())
    return caught.value


@pytest.mark.parametrize(
    "text, expected",
    [
        ("m*q'' + b*q' + k*q", m * q2 + b * q1 + k * q),
        ("m q'' + b q' + k q", m * q2 + b * q1 + k * q),
        ("diff(q, t, 2)", q2),
        ("diff(q, t)", q1),
        ("diff(q(t), t)", q1),
        ("q(t)", q),
        ("q'(t)", q1),
        ("q''(t) + q(t)''", 2 * q2),
        ("v", q1),
        ("v'", q2),
        ("k1*q + k3*q^3", k1 * q + k3 * q**3),
        ("k3*q**3", k3 * q**3),
        ("-x^2".replace("x", "q"), -(q**2)),
        ("2^-1", sympy.Rational(1, 2)),
        ("1/2*k", k / 2),
        ("m*g*l*sin(theta)", m * g * l * sympy.sin(theta)),
        ("m*g*l*sin(θ)", m * g * l * sympy.sin(theta)),
        ("sgn(q')", sympy.sign(q1)),
        ("abs(q)", sympy.Abs(q)),
        ("c(t)*q", symbols.varying_parameter("c") * q),
        ("c*q", symbols.varying_parameter("c") * q),
        ("cos(2*pi*t)", sympy.cos(2 * sympy.pi * symbols.t)),
        ("0.5*k", sympy.Float("0.5") * k),
        ("1e3*k", sympy.Float(1000) * k),
        ("u + d", u + d),
        ("(b + k)*(q - 1)", (b + k) * (q - 1)),
        ("sqrt(k/m)", sympy.sqrt(k / m)),
        ("q′", q1),
        ("q″", q2),
    ],
)
def test_valid_forms(text: str, expected: sympy.Expr) -> None:
    assert expr(text) == expected


def test_equation() -> None:
    lhs, rhs = build_equation("m*q'' + b*q' + k*q = u + d", namespace())
    assert (lhs, rhs) == (m * q2 + b * q1 + k * q, u + d)


@pytest.mark.parametrize(
    "text, message, caret",
    [
        ("2k", "missing '*' between 2 and k?", "     ^"),
        ("k q +", "expected an expression after '+'", "         ^"),
        ("(k + q", "expected ')', found end of input", "          ^"),
        ("k + q)", "unmatched ')'", "         ^"),
        ("kq", "unknown name 'kq'; did you mean k*q?", "    ^^"),
        (
            "mass",
            "unknown name 'mass'; declare it in the spec (parameters, inputs, disturbances or coordinates)",
            "    ^^^^",
        ),
        ("sin(q, q)", "sin() takes 1 argument, got 2", "    ^^^^^^^^^"),
        ("foo(q)", "unknown function 'foo'", "    ^^^^^^"),
        ("sin", "'sin' is a function; write sin(...)", "    ^^^"),
        (
            "k'",
            "'k' is a parameter and has no time derivative; only coordinates, states and "
            "signals take a prime",
            "    ^^",
        ),
        ("k/0", "division by zero", "      ^"),
        ("q'(x)", "'q' is a coordinate, not a function; write q or q(t)", "    ^^^^^"),
        (
            "k'(t)",
            "'k' is a parameter and has no time derivative; only coordinates, states and "
            "signals take a prime",
            "    ^^^^^",
        ),
        ("q = u", "an equation ('=') is not allowed here; write an expression", "      ^"),
        ("", "empty expression", "    ^"),
        ("()", "empty parentheses", "     ^"),
        (
            "q'''''''''''",
            "q''''''''''' is a derivative of order 11; at most 9 prime(s) are allowed on 'q'",
            "    ^^^^^^^^^^^^",
        ),
        ("diff(q, x)", "diff differentiates with respect to t", "            ^"),
        ("'q", "a prime (') must follow a name, as in q'", "    ^"),
        ("k @ q", "unexpected character '@'", "      ^"),
        ('"k"', "unexpected '\"': strings are not part of an expression", "    ^"),
        ("k.q", "unexpected '.': attribute access is not part of an expression", "     ^"),
        (
            "kа",
            "unexpected character 'а' (U+0430): names must be ASCII letters, digits and '_'",
            "     ^",
        ),
    ],
)
def test_error_classes(text: str, message: str, caret: str) -> None:
    caught = error(text)
    assert caught.message == message
    assert caught.excerpt.splitlines()[1] == caret


def test_error_equation_required() -> None:
    assert error("m*q''", equation=True).message == "expected an equation 'left = right'"
    assert error("a = b = c", equation=True).message == "only one '=' is allowed in an equation"


@pytest.mark.parametrize(
    "text, message",
    [
        (
            "__import__('os').system('ls')",
            "'__import__' is not a valid name: names may not start with '__'",
        ),
        ("().__class__", "unexpected '.': attribute access is not part of an expression"),
        ("()", "empty parentheses"),
        ("lambda: 0", "unexpected character ':'"),
        ("f'{q}'", "unexpected '{': LaTeX is accepted only in answers (use --latex)"),
        ("os.system('rm')", "unexpected '.': attribute access is not part of an expression"),
        ("10^10^10", "exponent 10000000000 is too large (the limit is 100)"),
        ("2^1000", "exponent 1000 is too large (the limit is 100)"),
        (
            "(10^50)^50",
            "100000000000000000000000000000000000000000000000000^50 has too many digits",
        ),
        ("(" * 100 + "q" + ")" * 100, "expression is nested more than 60 levels deep"),
        (
            "(" * 10_000 + "q" + ")" * 10_000,
            "expression is 20001 characters long; the limit is 20000",
        ),
        ("q+" * 5000 + "q", "expression has more than 2000 tokens; split it or simplify it"),
        ("1" * 100, "number has more than 60 digits"),
        ("q" * 30_000, "expression is 30000 characters long; the limit is 20000"),
        ("q\x00", "unexpected NUL byte in expression"),
        # A float zero is zero: sympy (>= 1.13) holds Float(0.0) != 0 (a fuzz find: 0.0^0).
        ("0.0^-1", "division by zero (0 to a negative power)"),
        ("q/0.0", "division by zero"),
        ("log(0.0)", "log(0) is undefined"),
    ],
)
def test_error_hostile_rejected_fast(text: str, message: str) -> None:
    started = time.perf_counter()
    caught = error(text)
    assert time.perf_counter() - started < 1.0
    assert caught.message == message


def test_error_located_in_file() -> None:
    from modelgen.errors import Location

    placed = error("m*q'' + 2k").at(Location("spec.yaml", 12, 20))
    assert str(placed.location) == "spec.yaml:12:29"
    assert placed.render().splitlines()[0] == (
        "spec.yaml:12:29: error: missing '*' between 2 and k?"
    )


def test_printing_forms() -> None:
    order = {"m": 0, "g": 1, "l": 2}
    pendulum = m * g * l * sympy.sin(theta)
    assert to_text(pendulum, order) == "m*g*l*sin(theta)"
    assert to_display(pendulum, order) == "m g l sin(θ)"
    assert to_text(k3 * q**3) == "k3*q^3"
    assert to_text(sympy.Mul(-1, b + k, 1 / m)) == "-(b + k)/m"
    assert to_display(sympy.sign(q1)) == "sgn(q')"


# ----- round trip: whatever modelgen prints parses back to the same expression ---------------
def same_value(parsed: sympy.Expr, value: sympy.Expr) -> bool:
    """The same expression, or (where sympy re-evaluates a held form such as abs(abs(q)) on
    parsing) the same value at several points."""
    if parsed == value:
        return True
    import random

    rng = random.Random(7)
    names = sorted(value.free_symbols | parsed.free_symbols, key=str)
    functions = sorted(value.atoms(sympy.Function) | parsed.atoms(sympy.Function), key=str)
    for _ in range(5):
        point = {
            s: sympy.Rational(rng.randint(1, 40), 7) * (1 if s.is_positive else rng.choice((-1, 1)))
            for s in names
        }
        point.update(
            {f: sympy.Rational(rng.randint(1, 40), 7) for f in functions if f.args == (symbols.t,)}
        )
        difference = (parsed.xreplace(point) - value.xreplace(point)).evalf()
        scale = parsed.xreplace(point).evalf()
        # Compared in sympy's numbers: exp(exp(pi - q)) at a point overflows a complex.
        if abs(difference) > sympy.Float(1e-9) * sympy.Max(1, abs(scale)):
            return False
    return True


_atoms = st.sampled_from(
    [
        m,
        b,
        k,
        g,
        k1,
        q,
        q1,
        q2,
        theta,
        u,
        d,
        symbols.varying_parameter("c"),
        sympy.Integer(2),
        sympy.Integer(3),
        sympy.Rational(1, 2),
        sympy.Float("0.25"),
        sympy.pi,
    ]
)


def _combine(children: st.SearchStrategy) -> st.SearchStrategy:
    return st.one_of(
        st.tuples(children, children).map(lambda p: p[0] + p[1]),
        st.tuples(children, children).map(lambda p: p[0] * p[1]),
        st.tuples(children, children).map(lambda p: p[0] - p[1]),
        st.tuples(children, st.sampled_from([m, k, b, sympy.Integer(2)])).map(
            lambda p: p[0] / p[1]
        ),
        st.tuples(children, st.integers(-3, 4)).map(lambda p: p[0] ** p[1]),
        children.map(sympy.sin),
        children.map(sympy.cos),
        children.map(sympy.sign),
        children.map(sympy.Abs),
        children.map(sympy.exp),
        children.map(sympy.sqrt),
        children.map(lambda e: -e),
    )


expressions = st.recursive(_atoms, _combine, max_leaves=8)


def _undefined(value: sympy.Expr) -> bool:
    """A generated value with no meaning as a model's term: a division by zero (zoo, or oo once
    taken through Abs, and then sin(oo) = AccumBounds(-1, 1)), nan, or a complex number."""
    return value.has(sympy.zoo, sympy.nan, sympy.I, sympy.oo, -sympy.oo) or bool(
        value.atoms(AccumBounds)
    )


@settings(max_examples=300, deadline=None)
@given(expressions)
def test_round_trip_text(value: sympy.Expr) -> None:
    if _undefined(value) or (
        not value.free_symbols and value.is_number and abs(complex(value)) > 1e50
    ):
        return
    parsed = build_expression(to_text(value), namespace())
    assert same_value(parsed, value)


def test_round_trip_of_a_real_part() -> None:
    """Found by test_round_trip_text: sympy writes abs(exp(z)) as exp(re(z)) for a z that may
    be complex (sign(sqrt(q)) is i for q < 0), and the parser once refused re."""
    value = sympy.Abs(sympy.exp(sympy.sign(sympy.sqrt(q))))
    assert to_text(value) == "exp(re(sign(sqrt(q))))"
    assert build_expression(to_text(value), namespace()) == value
    assert build_expression("im(sqrt(q)) + re(q)", namespace()) == sympy.im(sympy.sqrt(q)) + q
    # Not reserved: a spec may still call a parameter Re or re (a Reynolds number).
    from modelgen.expr.namespace import RESERVED

    assert not {"re", "im"} & RESERVED


@settings(max_examples=300, deadline=None)
@given(expressions)
def test_round_trip_display(value: sympy.Expr) -> None:
    if _undefined(value):
        return
    parsed = build_expression(to_display(value), namespace())
    assert same_value(parsed, value)


@pytest.mark.parametrize(
    "text, expected", [("0.0^0", 1), ("00000E0900^0", 1), ("-100000000*00000E0900^0", -100000000)]
)
def test_float_zero_to_power_zero_is_one(text: str, expected: int) -> None:
    # 0^0 is 1 by sympy's convention, whether the zero is written 0 or 0.0.
    assert expr(text) == expected


def test_nodes_walks_every_node_before_its_children() -> None:
    from modelgen.expr.syntax import Name, Num, nodes, parse

    tree = parse("-(q + 2) * sin(u) = k", "equation")
    walked = list(nodes(tree))
    assert walked[0] is tree
    assert [n.name for n in walked if isinstance(n, Name)] == ["k", "u", "q"]
    assert [n.text for n in walked if isinstance(n, Num)] == ["2"]
    assert len(walked) == 9  # =, *, -, +, q, 2, sin, u, k
