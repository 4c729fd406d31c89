"""The LaTeX front-end of the answer parser: LaTeX in, the same trees and sympy as plain syntax."""

from __future__ import annotations

import pytest

from modelgen.api import build
from modelgen.errors import ExprError
from modelgen.expr.build import Builder
from modelgen.expr.latex import looks_like_latex, parse_latex
from modelgen.expr.namespace import signal_entry
from modelgen.expr.syntax import Equation, Matrix, parse
from tests.conftest import model_path

MSD = build(model_path("mass_spring_damper")).spec
PENDULUM = build(model_path("pendulum")).spec
ROTATIONAL = build(model_path("rotational")).spec


def namespace(spec, states=("x1", "x2")):
    return spec.namespace.with_entries({s: signal_entry("state", s, 1) for s in states})


def built(source: str, spec=MSD, form: str = "either"):
    space = namespace(spec)
    tree = parse_latex(source, space.names(), form)
    builder = Builder(source, space)
    if isinstance(tree, Equation):
        return builder.build(tree.left), builder.build(tree.right)
    if isinstance(tree, Matrix):
        return [[builder.build(cell) for cell in row] for row in tree.rows]
    return builder.build(tree)


def plain(source: str, spec=MSD):
    space = namespace(spec)
    tree = parse(source, "either")
    builder = Builder(source, space)
    if isinstance(tree, Equation):
        return builder.build(tree.left), builder.build(tree.right)
    return builder.build(tree)


@pytest.mark.parametrize(
    "latex, text",
    [
        (r"m\ddot{q} + b\dot{q} + kq = u + d", "m*q'' + b*q' + k*q = u + d"),
        (r"m\ddot{q}(t) + b\dot{q}(t) + kq(t) = u(t) + d(t)", "m*q'' + b*q' + k*q = u + d"),
        # An unbraced \ddot q(t) and a power of a rate, \dot q^2(t): the (t) is the signal's.
        (r"m\ddot q(t) + b\dot q^2(t) = u(t)", "m*q'' + b*q'^2 = u"),
        (r"\dot{q}^{2}(t) + q^2 (t + 1)", "q'^2 + q^2*(t + 1)"),
        (r"\frac{d^2 q}{dt^2} m + \frac{dq}{dt} b + k q = u", "m*q'' + b*q' + k*q = u"),
        (r"\frac{\mathrm{d} q}{\mathrm{d} t} = \dot q", "q' = q'"),
        (
            r"\dot{x}_{2} = -\frac{k}{m}x_1 - \frac{b}{m}x_2 + \frac{1}{m}u",
            "x2' = -k/m*x1 - b/m*x2 + 1/m*u",
        ),
        (r"\dot x_1 = x_2", "x1' = x2"),
        (r"\dot{x_1} = x_{2}", "x1' = x2"),
        (r"\left(k + b\right) \cdot q^{3}", "(k + b)*q^3"),
        (r"k \times q^2 + \frac{k}{m} q", "k*q^2 + k/m*q"),
        (r"2kq'", "2*k*q'"),
        (r"\sqrt{k/m} + \sqrt[3]{q}", "sqrt(k/m) + q^(1/3)"),
        (r"|q| + \lvert q\rvert + \left| q \right|", "3*abs(q)"),
        (r"\operatorname{sgn}(\dot q) + \mathrm{sign}(q)", "sign(q') + sign(q)"),
        (r"\sin^2 q", "sin(q)^2"),
        (r"\sin 2q", "sin(2*q)"),
        (r"e^{q}", "exp(q)"),
        (r"\frac{d}{m}", "d/m"),
        (r"u + d", "u + d"),
    ],
)
def test_latex_builds_the_same_as_plain_syntax(latex: str, text: str) -> None:
    assert built(latex) == plain(text)


def test_implicit_products_resolve_against_declared_names() -> None:
    assert built(r"J\ddot{\theta} + b\dot{\theta} + mgl\sin\theta = u", PENDULUM) == plain(
        "J*theta'' + b*theta' + m*g*l*sin(theta) = u", PENDULUM
    )
    assert built(
        r"J\ddot\theta + b_\theta\dot\theta + k_{\theta}\theta = \tau", ROTATIONAL
    ) == plain("J*theta'' + b_theta*theta' + k_theta*theta = tau", ROTATIONAL)
    # Greek letters typed as Unicode read the same.
    assert built("J\\ddot{θ} + b\\dot{θ} + mgl\\sin θ = u", PENDULUM) == plain(
        "J*theta'' + b*theta' + m*g*l*sin(theta) = u", PENDULUM
    )


def test_unbraced_greek_rate_with_its_time_argument() -> None:
    # \ddot\theta(t): the name's (t) is the signal's, not a second name inside \ddot.
    assert built(
        r"J\ddot\theta(t) + b\dot\theta(t) + m g l \sin\theta(t) = u(t)", PENDULUM
    ) == plain("J*theta'' + b*theta' + m*g*l*sin(theta) = u", PENDULUM)
    assert built(r"\dot\theta^2(t)", PENDULUM) == plain("theta'^2", PENDULUM)


def test_bmatrix_is_a_matrix() -> None:
    rows = built(r"\begin{bmatrix} 0 & 1 \\ -\frac{k}{m} & -\frac{b}{m} \end{bmatrix}")
    assert rows == [[0, plain("1")], [plain("-k/m"), plain("-b/m")]]
    column = built(r"\begin{pmatrix} 0 \\ \frac{1}{m} \\ \end{pmatrix}")
    assert column == [[0], [plain("1/m")]]


def test_detection() -> None:
    assert looks_like_latex(r"m\ddot q = u")
    assert looks_like_latex("x^{3}")
    assert not looks_like_latex("m*q'' + b*q' = u")


def error(source: str, spec=MSD) -> str:
    with pytest.raises(ExprError) as caught:
        built(source, spec)
    return caught.value.render()


def test_error_unknown_command_has_caret() -> None:
    assert error(r"\input{/etc/passwd}") == (
        "error: unknown LaTeX command '\\input'\n    \\input{/etc/passwd}\n    ^^^^^^"
    )


def test_error_unknown_run_of_letters_points_at_it() -> None:
    assert error(r"m\ddot{q} + kz = u") == (
        "error: unknown name 'kz'; did you mean 'k'?\n    m\\ddot{q} + kz = u\n                ^^"
    )


def test_error_multidigit_exponent_needs_braces() -> None:
    assert error("q^10") == (
        "error: LaTeX reads only the first digit here; write {10} in braces\n    q^10\n      ^^"
    )


def test_error_unclosed_brace() -> None:
    assert error(r"\frac{k}{m q") == (
        "error: expected '}' to close '{'\n    \\frac{k}{m q\n                ^"
    )


def test_error_unclosed_absolute_value() -> None:
    # A fuzz find: a \left| that the answer never closes read past the end of the tokens.
    assert error(r"\left| q + u") == (
        "error: expected \\right| to close \\left|\n    \\left| q + u\n                ^"
    )
    assert error(r"\left| q \right) + u").startswith("error: expected \\right| to close \\left|")
    assert built(r"\left| q \rvert + \bigl| u \bigr|") == plain("abs(q) + abs(u)")


def test_error_dollar_signs() -> None:
    assert error("$kq$") == "error: remove the $ signs around the LaTeX\n    $kq$\n    ^"


def test_error_dot_of_a_sum() -> None:
    assert error(r"\dot{q + u}").startswith("error: \\dot takes one name, as in \\dot{q}")


def test_bounds_are_kept() -> None:
    assert error("{" * 70 + "q" + "}" * 70).startswith(
        "error: expression is nested more than 60 levels deep"
    )
    assert error("q+" * 1500 + "q").startswith("error: expression has more than 2000 tokens")
    assert error("q" * 20001).startswith("error: expression is 20001 characters long")
