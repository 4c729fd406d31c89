"""Fault texts that say what the student wrote, briefly: a sign error inside a solved θ'' as
that one term, factored; a number near a parameter's value as that number; an element quantity
the answer names (f_d) by its name, not by the terms it expands to."""

from __future__ import annotations

from tests.check_helpers import grade

SOLVED = (
    "theta'' = (b x' cos(theta) - F cos(theta) - (M + m) g sin(theta) - m l theta'^2 "
    "cos(theta) sin(theta))/(l (M + m sin(theta)^2))"
)


def faults(name: str, **answers: object) -> list[tuple[str, str]]:
    result = grade(name, **answers).results[0]
    assert result.verdict == "wrong"
    return [(f.kind, f.message) for f in result.faults]


def test_a_sign_error_inside_a_solved_second_derivative() -> None:
    assert faults("cart_pendulum", ode=[SOLVED]) == [
        (
            "combined",
            "compared with the model's equations of x and θ combined as your x'' and θ'' "
            "terms combine them",
        ),
        (
            "sign_error",
            "sign error on the term: -g (M + m) sin(θ)/(l (M + m sin(θ)^2)) on the right-hand "
            "side should be g (M + m) sin(θ)/(l (M + m sin(θ)^2))",
        ),
    ]


def test_a_sign_error_inside_a_solved_state_equation() -> None:
    state = (
        "x4' = ((b/l) x2 cos(x3) - F cos(x3)/l - ((M g + m g)/l) sin(x3) - m x4^2 cos(x3) "
        "sin(x3))/(M + m sin(x3)^2)"
    )
    assert faults("cart_pendulum", state=[state]) == [
        (
            "sign_error",
            "sign error on the term: -g (M + m) sin(x3)/(l (M + m sin(x3)^2)) on the "
            "right-hand side should be g (M + m) sin(x3)/(l (M + m sin(x3)^2))",
        )
    ]
    missing = "x4' = ((b/l) x2 cos(x3) - F cos(x3)/l - m x4^2 cos(x3) sin(x3))/(M + m sin(x3)^2)"
    assert faults("cart_pendulum", state=[missing]) == [
        ("missing_term", "the term g (M + m) sin(x3)/(l (M + m sin(x3)^2)) is missing")
    ]


def test_a_number_near_a_parameters_value() -> None:
    near = "9.8 differs from the spec's value of g, 9.81: write g"
    assert faults("pendulum", ode=["J theta'' + b theta' + 9.8 m l sin(theta) = u"]) == [
        ("wrong_coefficient", near)
    ]
    assert faults("pendulum", ode=["J theta'' - b theta' + 9.8 m l sin(theta) = u"]) == [
        ("wrong_coefficient", near),
        (
            "sign_error",
            "sign error on the damping term: -b θ' on the left-hand side should be b θ' (the "
            "damping force opposes the velocity)",
        ),
    ]
    assert faults(
        "pendulum", latex=True, ode=[r"J \ddot\theta + b \dot\theta + 9.8 m l \sin\theta = u"]
    ) == [("wrong_coefficient", "$9.8$ differs from the spec's value of $g$, $9.81$: write $g$")]
    # The value itself is right, with a note; far from it is a wrong coefficient as before.
    right = grade("pendulum", ode=["J theta'' + b theta' + 9.81 m l sin(theta) = u"]).results[0]
    assert (right.verdict, right.message) == (
        "correct",
        "correct: matches the model's equation (9.81 is g)",
    )
    assert faults("pendulum", ode=["J theta'' + b theta' + 12 m l sin(theta) = u"])[0] == (
        "wrong_coefficient",
        "wrong coefficient on the gravity torque term (sin(θ)): 12 m l where m g l is expected",
    )


DAMPER = "the force f_d of the suspension damper"
F_D = "f_d = b_s (x_s' - x_u')"


def test_an_element_quantity_named_in_the_answer() -> None:
    assert faults("quarter_car_named", ode=["m_s x_s'' - f_d + f_s = u"]) == [
        ("sign_error", f"sign error on {DAMPER} on the left-hand side ({F_D})")
    ]
    assert faults("quarter_car_named", ode=["m_s x_s'' + f_d + f_s + f_d = u"]) == [
        ("extra_term", f"{DAMPER} is written twice: the one on the left-hand side is extra ({F_D})")
    ]
    assert faults("quarter_car_named", ode=["m_s x_s'' + f_d + f_s = u + f_d"]) == [
        (
            "extra_term",
            f"{DAMPER} is written twice: the one on the right-hand side is extra ({F_D})",
        )
    ]
