"""Smoothness by differentiability: the verdict at each switch point, the classification's
reasons, and linearize refusing (with the term and the point) where a slope is undefined."""

from __future__ import annotations

import pytest
import sympy

from modelgen.analysis.equilibria import equilibria
from modelgen.analysis.linearize import LinearizeError, linearize
from modelgen.analysis.model import Model, analyse
from modelgen.analysis.smoothness import Switch, is_smooth, switches
from modelgen.laws import derive
from modelgen.render.reasons import printed_reasons
from modelgen.spec import yamltree
from modelgen.spec.load import load_spec_tree

v, x, h = sympy.symbols("v x h", real=True)
c = sympy.Symbol("c", positive=True)


@pytest.mark.parametrize(
    ("expr", "verdicts"),
    [
        (c * v * sympy.Abs(v), [(sympy.Abs(v), v, "C1")]),
        (v**3 * sympy.sign(v), [(sympy.sign(v), v, "C1")]),
        (sympy.Max(0, x) ** 2, [(sympy.Max(0, x), x, "C1")]),
        (sympy.Abs(v), [(sympy.Abs(v), v, "kink")]),
        (sympy.sign(v), [(sympy.sign(v), v, "jump")]),
        (sympy.Max(0, x), [(sympy.Max(0, x), x, "kink")]),
        (sympy.Heaviside(x) * x**2, [(sympy.Heaviside(x), x, "C1")]),
        (sympy.sqrt(h), [(sympy.sqrt(h), h, "singular")]),
        (h ** sympy.Rational(1, 3), [(h ** sympy.Rational(1, 3), h, "singular")]),
        (h ** sympy.Rational(3, 2), []),
        (sympy.sign(x - v), [(sympy.sign(x - v), v - x, "jump")]),
    ],
)
def test_switch_verdicts(expr: sympy.Expr, verdicts: list[tuple]) -> None:
    assert switches(expr, {v, x, h}) == tuple(Switch(*verdict) for verdict in verdicts)


def test_smooth_for_linearization() -> None:
    assert is_smooth(c * v * sympy.Abs(v), {v})
    assert is_smooth(sympy.sqrt(h), {h})  # smooth where h > 0; its point is said elsewhere
    assert not is_smooth(sympy.Abs(v), {v})
    assert not is_smooth(sympy.sign(v), {v})


def reasons_of(model: Model) -> dict[str, str]:
    return printed_reasons(model.classification, model.order_names, display=False)[1]


def model_of(text: str) -> Model:
    return analyse(derive(load_spec_tree(yamltree.load_tree(text, "s.yaml"), "s.yaml")))


DRAG = """name: drag
domain: translational
parameters: {m: mass, c: drag coefficient}
inputs: {u: thrust}
coordinates:
  x: {body: vehicle, inertia: m, positive: forward, velocity: v}
elements:
  - {type: damper, law: "LAW", between: [x, ground]}
  - {type: force, value: u, on: x}
outputs: {y: v}
"""

TANK = """name: tank
parameters: {A: area, a: orifice, g: gravity}
inputs: {q: inflow}
coordinates: {h: level}
equations:
  - "A*h' = q - a*sqrt(2*g*h)"
outputs: {y: h}
"""


def test_quadratic_drag_is_smooth() -> None:
    model = model_of(DRAG.replace("LAW", "c*delta'*abs(delta')"))
    assert model.classification.smooth
    assert reasons_of(model)["smoothness"] == (
        "smooth: every nonlinear term is differentiable; c*v*abs(v) is continuously "
        "differentiable at v = 0 (its two pieces meet with equal slopes)"
    )
    linear = linearize(model, ["v=0"])
    assert linear.matrices["A"] == sympy.ImmutableMatrix([[0]])
    assert linear.notes == (
        "-c v abs(v)/m is continuously differentiable where v = 0 (its two pieces meet with "
        "equal slopes): either piece gives its derivative",
    )
    (found,) = equilibria(model, ["u=1"])
    assert str(found.states) == "((v, 1/sqrt(c)),)"
    assert found.stability == "asymptotically stable"


def test_abs_drag_is_nonsmooth_and_names_no_friction() -> None:
    model = model_of(DRAG.replace("LAW", "c*abs(delta')"))
    assert not model.classification.smooth
    assert reasons_of(model)["smoothness"] == ("nonsmooth: c*abs(v) has a kink at v = 0")
    with pytest.raises(LinearizeError) as caught:
        equilibria(model, ["u=1"])
    assert caught.value.message == (
        "the model is nonsmooth: its equilibria are not isolated roots (abs(v) has a kink "
        "or jump, where a whole range of states may balance); linearize about an operating "
        "point instead"
    )


def test_orifice_is_not_differentiable_at_empty() -> None:
    model = model_of(TANK)
    assert model.classification.smooth
    assert reasons_of(model)["smoothness"] == (
        "smooth except at isolated points: a*sqrt(g)*sqrt(h)*sqrt(2) is not differentiable "
        "at h = 0 (its slope grows without bound there; smooth where h > 0)"
    )
    with pytest.raises(LinearizeError) as caught:
        linearize(model, ["h=0"])
    assert caught.value.render() == (
        "s.yaml:6:5: error: cannot linearize at h = 0, q = 0: the slope of "
        "-a sqrt(g) sqrt(h) sqrt(2)/A with respect to h is undefined there: sqrt(h) is not "
        "differentiable at h = 0 (its slope grows without bound); linearize about a point "
        "with h > 0"
    )
    linear = linearize(model, ["h=1"])
    assert str(linear.matrices["A"]) == "Matrix([[-sqrt(2)*a*sqrt(g)/(2*A)]])"


def test_check_grades_quadratic_drag_smooth() -> None:
    """The issue's report: 'nonlinear, smooth' was graded wrong for c v|v|."""
    from typer.testing import CliRunner

    from modelgen.cli import app
    from tests.conftest import model_path

    spec = model_path("quadratic_drag")
    right = CliRunner().invoke(
        app, ["check", spec, "--classification", "nonlinear, smooth, time-invariant"]
    )
    assert right.exit_code == 0, right.output
    wrong = CliRunner().invoke(
        app, ["check", spec, "--classification", "nonlinear, nonsmooth, time-invariant"]
    )
    assert wrong.exit_code == 1
    assert (
        "the model is smooth, not nonsmooth: every nonlinear term is differentiable; "
        "c v abs(v) is continuously differentiable at v = 0 (its two pieces meet with equal "
        "slopes)" in wrong.output
    )
