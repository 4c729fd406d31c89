"""Each fault kind is named, in the student's notation, with the exact message."""

from __future__ import annotations

import pytest

from tests.check_helpers import grade, messages, one

MSD = "mass_spring_damper"


def faults(name: str, text: str, kind: str = "ode") -> list[tuple[str, str]]:
    result = one(name, kind, text)
    assert result.verdict == "wrong"
    return [(f.kind, f.message) for f in result.faults]


def test_missing_term() -> None:
    assert faults(MSD, "m*q'' + k*q = u + d") == [
        ("missing_term", "the damping term b q' is missing")
    ]
    assert faults(MSD, "m*q'' + b*q' + k*q = u") == [
        ("missing_term", "the disturbance term d is missing")
    ]
    assert faults("hw3_a", "m*x'' + b*x' = u") == [("missing_term", "the term k x is missing")]


def test_missing_term_in_the_students_scale() -> None:
    assert faults(MSD, "q'' + (k/m)*q = (u + d)/m") == [
        ("missing_term", "the damping term (b/m) q' is missing")
    ]


def test_extra_term() -> None:
    assert faults(MSD, "m*q'' + b*q' + k*q + k*q^3 = u + d") == [
        ("extra_term", "extra term k q^3: the model has no such term"),
        ("units", "dimensionally inconsistent: k q^3 has units kg*m^3/s^2, not N (kg*m/s^2)"),
    ]


def test_extra_term_written_beside_the_right_one() -> None:
    assert faults(MSD, "m*q'' + b*q'' + k*q = u + d") == [
        ("extra_term", "extra term b q'': the model has no such term"),
        ("missing_term", "the damping term b q' is missing"),
        (
            "units",
            "dimensionally inconsistent: b q'' has units (N*s/m)*(m/s^2) (kg*m/s^3), "
            "not N (kg*m/s^2)",
        ),
    ]


def test_sign_error_on_either_side() -> None:
    assert faults(MSD, "m*q'' - b*q' + k*q = u + d") == [
        (
            "sign_error",
            (
                "sign error on the damping term: -b q' on the left-hand side should be "
                "b q' (the damping force opposes the velocity)"
            ),
        )
    ]
    assert faults(MSD, "m*q'' + b*q' = u + d + k*q") == [
        (
            "sign_error",
            (
                "sign error on the spring term: k q on the right-hand side should be "
                "-k q (the spring force opposes the displacement)"
            ),
        )
    ]
    assert faults(MSD, "m*q'' + b*q' + k*q = u - d") == [
        (
            "sign_error",
            ("sign error on the disturbance term: -d on the right-hand side should be d"),
        )
    ]
    assert faults("pendulum", r"J\ddot\theta + b\dot\theta - mgl\sin\theta = u") == [
        (
            "sign_error",
            (
                "sign error on the gravity torque term: $-m g l \\sin {\\theta}$ on the "
                "left-hand side should be $m g l \\sin {\\theta}$"
            ),
        )
    ]


def test_wrong_coefficient_after_normalising() -> None:
    assert faults(MSD, "m*q'' + b*q' + k/m*q = u + d") == [
        (
            "wrong_coefficient",
            ("wrong coefficient on the spring term (q): k/m where k is expected"),
        ),
        ("units", "dimensionally inconsistent: (k/m) q has units m/s^2, not N (kg*m/s^2)"),
    ]
    # Divided by m everywhere but the spring term: the scale is the student's (1/m).
    assert faults(MSD, "q'' + b/m*q' + k*q = (u + d)/m") == [
        (
            "wrong_coefficient",
            ("wrong coefficient on the spring term (q): k where k/m is expected"),
        ),
        ("units", "dimensionally inconsistent: k q has units N (kg*m/s^2), not m/s^2"),
    ]


def test_wrong_order() -> None:
    assert faults(MSD, "b*q' + k*q = u + d") == [
        (
            "wrong_order",
            (
                "wrong order: yours is first order (highest derivative q'), the model "
                "is second order (q'')"
            ),
        ),
        ("missing_term", "the inertia term m q'' is missing"),
    ]
    assert faults(MSD, "k*q = u + d")[0] == (
        "wrong_order",
        (
            "wrong order: yours has no derivative of q (it is algebraic), the model "
            "is second order (q'')"
        ),
    )


def test_linear_answer_to_a_nonlinear_model() -> None:
    assert faults("pendulum", "J*theta'' + b*theta' + m*g*l*theta = u") == [
        (
            "linearised",
            (
                "your equation is linear, but the model is nonlinear: m g l sin(θ) is "
                "nonlinear in θ; m g l θ is the linearisation of m g l sin(θ) about θ = "
                "0, valid only for small θ"
            ),
        )
    ]
    assert faults("cubic_spring", "m*q'' + b*q' + k1*q = u + d") == [
        (
            "linearised",
            ("your equation is linear, but the model is nonlinear: k3 q^3 is cubic in q"),
        ),
        ("missing_term", "the cubic spring term k3 q^3 is missing"),
    ]
    assert faults("coulomb_friction", "m*q'' + F0*q' + k*q = u + d")[:3] == [
        (
            "linearised",
            (
                "your equation is linear, but the model is nonlinear: F0 sgn(q') is "
                "nonlinear and nonsmooth in q'"
            ),
        ),
        ("extra_term", "extra term F0 q': the model has no such term"),
        ("missing_term", "the friction term F0 sgn(q') is missing"),
    ]


def test_dimensional_inconsistency_only_where_units_are_declared() -> None:
    # hw3_a declares no units: no unit fault, however odd the answer.
    assert [k for k, _ in faults("hw3_a", "m*x'' + b*x'' + k*x = u")] == [
        "extra_term",
        "missing_term",
    ]


def test_missing_and_extra_equations() -> None:
    result = grade(
        "two_inertia_shaft",
        ode=["J1*theta1'' + (b1 + c)*theta1' - c*theta2' + k*theta1 - k*theta2 = tau"],
    )
    assert [(r.label, r.verdict, r.message) for r in result.results] == [
        ("ode", "correct", "correct: matches the model's equation"),
        ("ode for θ2", "wrong", "the equation of θ2 is missing"),
    ]
    result = grade(
        MSD, ode=["m*q'' + b*q' + k*q = u + d", "q'' + (b/m)*q' = (u + d - k*q)/m", "m*q'' = u"]
    )
    assert [(r.verdict, r.message) for r in result.results] == [
        ("correct", "correct: matches the model's equation"),
        (
            "correct",
            ("equivalent: yours is the model's equation divided by m (the same equation as ode 1)"),
        ),
        (
            "wrong",
            (
                "extra equation: the model has 1 governing equation; the damping term b q' "
                "is missing; the spring term k q is missing; the disturbance term d is "
                "missing"
            ),
        ),
    ]


def test_identities_between_functions_are_proved() -> None:
    # 2 sin(q/2) cos(q/2) is sin(q): the term-by-term check cannot see it, the second symbolic
    # look (exponentials, expanded) can, so the numbers do not make it undecided.
    result = one(MSD, "ode", "m*q'' + b*q' + k*q + 2*m*sin(q/2)*cos(q/2) = u + d + m*sin(q)")
    assert (result.verdict, result.message) == (
        "correct",
        ("correct: the model's equation with its terms rearranged"),
    )
    [_, result] = grade(
        MSD, state=["x1' = x2", ("x2' = -k/m*x1 - b/m*x2 + u/m + d/m + sin(x1)^2 + cos(x1)^2 - 1")]
    ).results
    assert (result.verdict, result.message) == ("correct", "correct")
    [result] = grade(MSD, A="[[0, sin(k)^2 + cos(k)^2], [-k/m, -b/m]]").results
    assert (result.verdict, result.message) == ("correct", "correct")


def test_undecided_when_symbolic_and_numeric_disagree() -> None:
    # atan(sinh(q)) = asin(tanh(q)) (the Gudermannian function): true, and numerically equal,
    # but no bounded symbolic step proves it, so no guess is made.
    result = one(MSD, "ode", "m*q'' + b*q' + k*q + m*atan(sinh(q)) = u + d + m*asin(tanh(q))")
    assert (result.verdict, result.message) == (
        "undecided",
        (
            "undecided: the symbolic check finds it different but the numeric check at random "
            "parameter values does not agree; ask your instructor"
        ),
    )


def test_expanded_powers_are_compared_exactly() -> None:
    result = one(MSD, "ode", "(q + 1)^2 - q^2 - 2*q + m*q'' + b*q' + k*q = u + d + 1")
    assert result.verdict == "correct"


def test_decimals_are_exact() -> None:
    assert one(MSD, "ode", "m*q'' + b*q' + k*q = u + d + 0.5*k*q - k*q/2").verdict == "correct"
    assert messages(one(MSD, "ode", "m*q'' + b*q' + 0.333*k*q = u + d"))[0] == (
        "wrong coefficient on the spring term (q): 333 k/1000 where k is expected"
    )


@pytest.mark.parametrize(
    "text",
    [
        "m*q'' + b*q' + k*q = u + d",
        r"m\ddot{q} + b\dot{q} + kq = u + d",
        "m*diff(q, t, 2) + b*diff(q, t) + k*q = u + d",
        "m*q(t)'' + b*q(t)' + k*q(t) = u(t) + d(t)",
        "m q''(t) + b q'(t) + k q(t) = u(t) + d(t)",
    ],
)
def test_notations_of_the_same_equation(text: str) -> None:
    assert one(MSD, "ode", text).message == "correct: matches the model's equation"
