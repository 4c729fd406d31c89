"""The lecture's homework 1-4, with correct and typical wrong answers, and the classification,
order and initial-condition answers they ask for."""

from __future__ import annotations

import pytest

from modelgen.check.read.vocabulary import Claims, parse_classification, parse_order
from modelgen.errors import ExprError
from tests.check_helpers import grade, messages, one


# ----- homework 1: J θ'' + b_θ θ' + k_θ θ = τ -----------------------------------------------
@pytest.mark.parametrize(
    "answer",
    [
        "J*theta'' + b_theta*theta' + k_theta*theta = tau",
        r"J\ddot{\theta}(t) + b_\theta\dot{\theta}(t) + k_\theta\theta(t) = \tau(t)",
        "J*θ'' = τ - b_θ*θ' - k_θ*θ",
        "theta'' + (b_theta/J)*theta' + (k_theta/J)*theta = tau/J",
    ],
)
def test_homework_1_correct(answer: str) -> None:
    assert one("rotational", "ode", answer).passed


def test_homework_1_typical_mistakes() -> None:
    assert messages(
        one("rotational", "ode", "J*theta'' + b_theta*theta' - k_theta*theta = tau")
    ) == [
        (
            "sign error on the spring term: -k_θ θ on the left-hand side should "
            "be k_θ θ (the spring force opposes the displacement)"
        )
    ]
    assert messages(one("rotational", "ode", "J*theta'' + k_theta*theta = tau")) == [
        "the damping term b_θ θ' is missing"
    ]
    assert messages(
        one("rotational", "ode", "J*theta'' + b_theta*theta' + k_theta*theta' = tau")
    ) == [
        "extra term k_θ θ': the model has no such term",
        "the spring term k_θ θ is missing",
        "dimensionally inconsistent: k_θ θ' has units W (kg*m^2/s^3), not N*m (kg*m^2/s^2)",
    ]


# ----- homework 2: velocity measured ---------------------------------------------------------
def test_homework_2_velocity_sensor() -> None:
    result = grade(
        "msd_velocity_output", ode=["m*q'' + b*q' + k*q = u + d"], output=["y = x2"], order="2"
    )
    assert result.all_right
    [result] = grade("msd_velocity_output", output=["y = x1"]).results
    assert result.verdict == "wrong"


# ----- homework 3: classify ------------------------------------------------------------------
@pytest.mark.parametrize(
    "model, answer",
    [
        ("hw3_a", "linear, time-invariant"),
        ("hw3_a", "LTI"),
        ("hw3_a", "linear time invariant"),
        ("hw3_b", "nonlinear, time-invariant"),
        ("hw3_b", "non-linear (smooth), time invariant"),
        ("hw3_c", "linear, time-varying"),
        ("hw3_c", "LTV"),
        ("hw3_c", "linear time-variant"),
        ("hw3_d", "nonlinear, time-invariant"),
        ("hw3_d", "nonlinear smooth stationary"),
    ],
)
def test_homework_3_correct(model: str, answer: str) -> None:
    assert one(model, "classification", answer).passed


@pytest.mark.parametrize(
    "model, answer, expected",
    [
        (
            "hw3_b",
            "linear, time-invariant",
            ["the model is nonlinear, not linear: k x^3 is cubic in x"],
        ),
        (
            "hw3_c",
            "nonlinear, time-varying",
            ["the model is linear, not nonlinear: every term is linear in x, x', x'', u"],
        ),
        (
            "hw3_c",
            "LTI",
            [("the model is time-varying, not time-invariant: b(t) depends explicitly on t")],
        ),
        (
            "hw3_d",
            "linear, time-invariant",
            ["the model is nonlinear, not linear: m g l sin(θ) is nonlinear in θ"],
        ),
        ("hw3_d", "nonlinear", ["say whether the model is time-invariant or time-varying"]),
        (
            "hw3_b",
            "nonlinear, nonsmooth, time-invariant",
            ["the model is smooth, not nonsmooth: every nonlinear term is differentiable"],
        ),
        (
            "coulomb_friction",
            "nonlinear, smooth, time-invariant",
            ["the model is nonsmooth, not smooth: F0 sgn(q') jumps at q' = 0"],
        ),
        (
            "hw3_a",
            "linear, time-invariant, first order",
            [
                (
                    "the model is of order 2, not 1: the highest derivative is x'': second order, 2 initial "
                    "conditions (x(0), x'(0))"
                )
            ],
        ),
    ],
)
def test_homework_3_mistakes(model: str, answer: str, expected: list[str]) -> None:
    result = one(model, "classification", answer)
    assert result.verdict == "wrong"
    assert messages(result) == expected


def test_vocabulary() -> None:
    assert parse_classification("LTI") == Claims(linear=True, time_invariant=True)
    assert parse_classification("a linear time-varying second-order model") == Claims(
        linear=True, time_invariant=False, order=2
    )
    assert parse_classification("Nonlinear and non-smooth") == Claims(linear=False, smooth=False)
    assert parse_order("second-order") == 2
    assert parse_order("2nd order") == 2


@pytest.mark.parametrize(
    "text, message",
    [
        (
            "linear, time-variing",
            ("unknown classification term 'time variing'; did you mean 'time varying'?"),
        ),
        ("linaer", "unknown classification term 'linaer'; did you mean 'linear'?"),
        ("linear, nonlinear", "contradictory classification: 'linear' and 'nonlinear'"),
        ("", "empty classification; say e.g. 'linear, time-invariant'"),
    ],
)
def test_error_classification(text: str, message: str) -> None:
    with pytest.raises(ExprError) as caught:
        parse_classification(text)
    assert caught.value.message == message


# ----- homework 4: first-order form ----------------------------------------------------------
def test_homework_4_correct() -> None:
    result = grade(
        "hw4_state_form",
        states="x1 = q, x2 = q'",
        state=["x1' = x2", "x2' = -(k/m)*x1 - (b/m)*x2 + (1/m)*u"],
        A="[[0, 1], [-k/m, -b/m]]",
        B="[[0], [1/m]]",
        order="2",
        initial_conditions="q(0), q'(0)",
    )
    assert result.all_right
    assert result.results[0].message == "correct: the spec's choice of states"


def test_homework_4_typical_mistakes() -> None:
    [_, second] = grade("hw4_state_form", state=["x1' = x2", "x2' = -k*x1 - b*x2 + u"]).results
    assert messages(second) == [
        ("every term of the right-hand side is multiplied by m: divide it by m")
    ]
    [first, _] = grade("hw4_state_form", state=["x1' = x1", "x2' = -k/m*x1 - b/m*x2 + u/m"]).results
    assert messages(first) == [
        "extra term x1: the model has no such term",
        "the term x2 is missing",
        "dimensionally inconsistent: x1 has units m, not m/s",
    ]


# ----- order and initial conditions ----------------------------------------------------------
def test_order_answers() -> None:
    assert one("mass_spring_damper", "order", "second").passed
    assert messages(one("two_inertia_shaft", "order", "2")) == [
        (
            "the model is of order 4, not 2: highest derivatives θ1'', θ2'': 4 first-order states, 4 "
            "initial conditions (θ1(0), θ1'(0), θ2(0), θ2'(0))"
        )
    ]


@pytest.mark.parametrize(
    "model, answer",
    [
        ("mass_spring_damper", "q(0), q'(0)"),
        ("mass_spring_damper", r"q(0), \dot{q}(0)"),
        ("mass_spring_damper", "x1(0), x2(0)"),
        ("rotational", "θ(0), θ'(0)"),
        ("cruise_control", "v(0)"),
        ("first_order", "y(0)"),
    ],
)
def test_initial_conditions_correct(model: str, answer: str) -> None:
    assert one(model, "initial_conditions", answer).passed


def test_initial_conditions_mistakes() -> None:
    assert messages(one("mass_spring_damper", "initial_conditions", "q(0)")) == [
        "q'(0) is missing: an order-2 model needs 2 initial conditions (q(0), q'(0))"
    ]
    assert messages(one("mass_spring_damper", "initial_conditions", "q(0), q'(0), q''(0)")) == [
        "q''(0) is not an initial condition of this model: its state is q, q'"
    ]
    assert messages(one("cruise_control", "initial_conditions", "x(0), x'(0)")) == [
        "x(0) is not an initial condition of this model: its state is v"
    ]
