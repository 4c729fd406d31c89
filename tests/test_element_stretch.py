"""A named spring's or damper's element quantities: the stretch delta_X (the first end's motion
minus the second's), its rate, and the force f_X (tau_X between angles) it exerts, positive when
it opposes a positive stretch. Outputs and check answers may name them; each stands for its
definition in the ends' motions."""

from __future__ import annotations

from pathlib import Path

import pytest
import sympy

from modelgen.api import build
from modelgen.check.checker import Checker
from modelgen.check.read.answers import from_options
from modelgen.errors import ModelgenError
from modelgen.expr import symbols
from modelgen.render.equations import ModelPrinter
from tests.check_helpers import grade
from tests.conftest import model_path

NAMED = "quarter_car_named"
SHAFT = """name: shaft
parameters: {J: inertia, k: stiffness, b: damping}
inputs: {tau_in: torque}
coordinates:
  theta: {body: rotor, inertia: J, domain: rotational}
elements:
  - {type: spring, k: k, between: [theta, ground], name: sh}
  - {type: rotational_damper, b: b, between: [theta, ground], name: br}
  - {type: torque, value: tau_in, on: theta}
outputs:
  twist: {value: delta_sh}
  torque: {value: tau_sh + tau_br}
"""


def _sig(name: str, order: int = 0) -> sympy.Symbol:
    return symbols.signal(name, order)


def test_outputs_are_the_quantities_definitions() -> None:
    model = build(model_path(NAMED))
    ks, bs = sympy.symbols("k_s b_s", positive=True)
    outputs = dict(model.derivation.outputs)
    assert outputs["travel"] == _sig("x_s") - _sig("x_u")
    assert sympy.expand(outputs["f_susp"] - ks * (_sig("x_s") - _sig("x_u"))) == sympy.expand(
        bs * (_sig("x_s", 1) - _sig("x_u", 1))
    )
    quantities = model.derivation.quantities
    assert sorted(quantities) == ["delta_d", "delta_s", "f_d", "f_s"]
    assert quantities["delta_d"][1] == _sig("x_s", 1) - _sig("x_u", 1)
    # The named model is the unnamed quarter car: the same matrices, and C's rows for the names.
    plain = build(model_path("quarter_car"))
    matrices, unnamed = model.state_space.matrices, plain.state_space.matrices
    assert matrices is not None and unnamed is not None
    assert matrices["A"] == unnamed["A"]
    assert ModelPrinter(model, display=False).matrix_rows(matrices["C"])[1:] == [
        ["1", "0", "-1", "0"],
        ["k_s", "b_s", "-k_s", "-b_s"],
    ]


def test_a_torsional_element_exerts_a_torque(tmp_path: Path) -> None:
    spec = tmp_path / "shaft.yaml"
    spec.write_text(SHAFT, encoding="utf-8")
    model = build(str(spec))
    k, b = sympy.symbols("k b", positive=True)
    assert model.derivation.outputs == (
        ("twist", _sig("theta")),
        ("torque", k * _sig("theta") + b * _sig("theta", 1)),
    )
    # A plain 'spring' between angles is torsional too: its force is a torque, tau_sh.
    spec.write_text(SHAFT.replace("tau_sh +", "f_sh +"), encoding="utf-8")
    with pytest.raises(ModelgenError) as caught:
        build(str(spec))
    assert caught.value.render() == (
        f"{spec}:12:19: error: unknown name 'f_sh'; did you mean 'tau_sh'?"
    )


@pytest.mark.parametrize(
    ("replace", "message"),
    [
        (
            ("name: sh}", "name: 9x}"),
            ":7:5: error: '9x' is not a valid element name: use letters, digits and "
            "'_', starting with a letter (s, k_tire)",
        ),
        (
            ("name: br}", "name: sh}"),
            ":8:5: error: 'delta_sh' is already declared as a quantity of a spring at "
            "line 7; names must be unique",
        ),
    ],
)
def test_bad_names_are_located_errors(
    tmp_path: Path, replace: tuple[str, str], message: str
) -> None:
    spec = tmp_path / "shaft.yaml"
    spec.write_text(SHAFT.replace(*replace), encoding="utf-8")
    with pytest.raises(ModelgenError) as caught:
        build(str(spec))
    assert caught.value.render().splitlines()[0] == f"{spec}{message}"


def verdicts(**answers: object) -> list[tuple[str, str]]:
    return [(r.verdict, r.message) for r in grade(NAMED, **answers).results]


def test_odes_in_the_elements_quantities() -> None:
    body = "m_s x_s'' + f_s + f_d = u"
    wheel = "m_u x_u'' - f_s - f_d + k_t (x_u - y_r) = -u"
    assert verdicts(ode=[body, wheel]) == [
        ("correct", "correct: matches the model's equation"),
        ("correct", "correct: the model's equation with its terms rearranged"),
    ]
    rates = "m_s x_s'' + k_s delta_s + b_s delta_d' = u"
    assert verdicts(ode=[rates])[0] == ("correct", "correct: matches the model's equation")
    assert verdicts(ode=["m_s x_s'' + f_s - f_d = u", wheel]) == [
        (
            # Named as written: f_d, not the terms it expands to (check/rereading.py).
            "wrong",
            "sign error on the force f_d of the suspension damper on the left-hand side "
            "(f_d = b_s (x_s' - x_u'))",
        ),
        ("correct", "correct: the model's equation with its terms rearranged"),
    ]


def test_outputs_answered_in_the_elements_quantities() -> None:
    assert verdicts(output=["travel = delta_s", "f_susp = f_s + f_d"]) == [
        ("correct", "correct (in the states: travel = x1 - x3)"),
        ("correct", "correct (in the states: f_susp = k_s x1 + b_s x2 - k_s x3 - b_s x4)"),
    ]
    assert verdicts(output=["travel = -delta_s"]) == [
        (
            "wrong",
            "sign error on the stretch delta_s of the suspension spring on the right-hand side "
            "(delta_s = x_s - x_u)",
        )
    ]


def test_a_torsional_answer(tmp_path: Path) -> None:
    spec = tmp_path / "shaft.yaml"
    spec.write_text(SHAFT, encoding="utf-8")
    checker = Checker(build(str(spec)))
    results = checker.check(from_options({"ode": ["J theta'' + tau_sh + tau_br = tau_in"]}))
    assert [(r.verdict, r.message) for r in results.results] == [
        ("correct", "correct: matches the model's equation")
    ]
