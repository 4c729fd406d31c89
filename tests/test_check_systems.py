"""A system of governing equations judged as a whole (check/compare/system.py): answers that
combine the model's equations (one solved for x'' and substituted into the other, Ogata's
combined form, a sum, both solved for the highest derivatives) are right; one multiplied by a
factor that vanishes for some states is not; a perturbed combination is wrong with the fault
that matches the perturbation."""

from __future__ import annotations

from tests.check_helpers import grade

CART = "cart_pendulum"
X = "(M + m)*x'' + m*l*cos(theta)*theta'' - m*l*sin(theta)*theta'^2 + b*x' = F"
THETA = "l*theta'' + cos(theta)*x'' - g*sin(theta) = 0"
# Ogata's form: θ'' from the pendulum's equation substituted into the cart's.
OGATA = "(M + m*sin(theta)^2)*x'' + m*g*sin(theta)*cos(theta) - m*l*sin(theta)*theta'^2 + {b}x' = F"
SOLVED_X = (
    "x'' = (F - b*x' + m*l*sin(theta)*theta'^2 - m*g*sin(theta)*cos(theta))/(M + m*sin(theta)^2)"
)
SOLVED_THETA = (
    "theta'' = (-F*cos(theta) + b*x'*cos(theta) + (M + m)*g*sin(theta)"
    " - m*l*theta'^2*sin(theta)*cos(theta))/(l*(M + m*sin(theta)^2))"
)
COMBINED = (
    "compared with the model's equations of x and θ combined as your x'' and θ'' terms combine them"
)


def verdicts(name: str, *odes: str) -> list[tuple[str, str]]:
    return [(r.verdict, r.message) for r in grade(name, ode=list(odes)).results]


def faults(name: str, *odes: str) -> list[list[tuple[str, str]]]:
    return [[(f.kind, f.message) for f in r.faults] for r in grade(name, ode=list(odes)).results]


SCALED = ("correct", "equivalent: yours is the model's equation divided by m l")


def test_ogata_combined_form() -> None:
    assert verdicts(CART, OGATA.format(b="b*"), THETA) == [
        ("correct", "correct: the model's equations of x and θ combined, θ'' eliminated"),
        SCALED,
    ]


def test_both_solved_for_the_highest_derivatives() -> None:
    assert verdicts(CART, SOLVED_X, SOLVED_THETA) == [
        ("correct", "correct: the model's equations of x and θ combined, solved for x''"),
        ("correct", "correct: the model's equations of x and θ combined, solved for θ''"),
    ]


def test_a_sum_of_the_two_equations() -> None:
    total = (
        "(M + m)*x'' + m*l*cos(theta)*theta'' - m*l*sin(theta)*theta'^2 + b*x'"
        " + m*l*theta'' + m*cos(theta)*x'' - m*g*sin(theta) = F"
    )
    assert verdicts(CART, X, total) == [
        ("correct", "correct: matches the model's equation"),
        ("correct", "correct: the model's equations of x and θ combined"),
    ]


def test_multiplied_by_a_factor_that_vanishes() -> None:
    # cos(θ) times the pendulum's equation: at θ = ±π/2 it says 0 = 0, and θ'' is free.
    times_cos = "l*cos(theta)*theta'' + cos(theta)^2*x'' - g*sin(theta)*cos(theta) = 0"
    assert faults(CART, X, times_cos)[1] == [
        (
            "multiplied",
            "yours is the model's equation of θ multiplied by cos(θ), which is not a constant "
            "and is zero for some states: there your equations no longer determine x'' and θ''; "
            "divide both sides by cos(θ)",
        )
    ]


def test_dependent_equations_determine_nothing() -> None:
    results = grade(
        CART,
        ode=[
            X,
            "2*(M + m)*x'' + 2*m*l*cos(theta)*theta'' - 2*m*l*sin(theta)*theta'^2 + 2*b*x' = 2*F",
        ],
    ).results
    assert [(r.verdict, r.message) for r in results][-1] == (
        "wrong",
        "an equation is missing: your equations hold on the model's solutions but are "
        "dependent, so they do not determine x'' and θ''",
    )


def test_perturbed_combinations_are_wrong_with_their_fault() -> None:
    dropped = faults(CART, OGATA.format(b="0*").replace(" + 0*x'", ""), THETA)[0]
    assert dropped == [("combined", COMBINED), ("missing_term", "the term b x' is missing")]
    sign = OGATA.format(b="b*").replace("- m*l*sin(theta)*theta'^2", "+ m*l*sin(theta)*theta'^2")
    assert faults(CART, sign, THETA)[0] == [
        ("combined", COMBINED),
        (
            "sign_error",
            "sign error on the term: m l sin(θ) θ'^2 on the left-hand side should be "
            "-m l sin(θ) θ'^2",
        ),
    ]
    assert faults(CART, OGATA.format(b="2*b*"), THETA)[0] == [
        ("combined", COMBINED),
        ("wrong_coefficient", "wrong coefficient on the term (x'): 2 b where b is expected"),
    ]


def test_perturbations_of_the_model_form_keep_their_own_faults() -> None:
    no_damping = "(M + m)*x'' + m*l*cos(theta)*theta'' - m*l*sin(theta)*theta'^2 = F"
    assert faults(CART, no_damping, THETA)[0] == [("missing_term", "the term b x' is missing")]
    flipped = "(M + m)*x'' - m*l*cos(theta)*theta'' - m*l*sin(theta)*theta'^2 + b*x' = F"
    assert faults(CART, flipped, THETA)[0] == [
        (
            "sign_error",
            "sign error on the term: -m l cos(θ) θ'' on the left-hand side should be "
            "m l cos(θ) θ''",
        )
    ]


# The double pendulum solved for its angular accelerations as myphysicslab.com writes it (for
# no pivot torque), and with the model's pivot torque u added.
D1 = (
    "theta1'' = (-g*(2*m1+m2)*sin(theta1) - m2*g*sin(theta1-2*theta2) - 2*sin(theta1-theta2)*m2"
    "*(theta2'^2*l2 + theta1'^2*l1*cos(theta1-theta2)))/(l1*(2*m1+m2-m2*cos(2*theta1-2*theta2)))"
)
D2 = (
    "theta2'' = (2*sin(theta1-theta2)*(theta1'^2*l1*(m1+m2) + g*(m1+m2)*cos(theta1)"
    " + theta2'^2*l2*m2*cos(theta1-theta2)))/(l2*(2*m1+m2-m2*cos(2*theta1-2*theta2)))"
)
U1 = " + u/(l1^2*(m1 + m2*sin(theta1 - theta2)^2))"
U2 = " - u*cos(theta1 - theta2)/(l1*l2*(m1 + m2*sin(theta1 - theta2)^2))"


def test_double_pendulum_as_a_textbook_solves_it() -> None:
    assert verdicts("double_pendulum", D1 + U1, D2 + U2) == [
        ("correct", "correct: the model's equations of θ1 and θ2 combined, solved for θ1''"),
        ("correct", "correct: the model's equations of θ1 and θ2 combined, solved for θ2''"),
    ]


def test_double_pendulum_without_the_pivot_torque() -> None:
    combined = (
        "compared with the model's equations of θ1 and θ2 combined as your θ1'' and θ2'' "
        "terms combine them"
    )
    assert faults("double_pendulum", D1, D2 + U2)[0] == [
        ("combined", combined),
        (
            "missing_term",
            "it holds once u/(l1^2 (m1 + m2 sin(θ1)^2 + m2 sin(θ2)^2 - 2 m2 cos(θ1 - θ2) "
            "sin(θ1) sin(θ2))) is added to its right-hand side",
        ),
    ]
    assert verdicts("double_pendulum", D1, D2 + U2)[1] == (
        "correct",
        "correct: the model's equations of θ1 and θ2 combined, solved for θ2''",
    )


def test_crane_and_spring_pendulum_combined() -> None:
    crane = (
        "(M + m*sin(theta)^2)*x'' - m*g*sin(theta)*cos(theta) + b*x' - m*l*sin(theta)*theta'^2 = F"
    )
    assert verdicts("crane", crane, "l*theta'' + cos(theta)*x'' + g*sin(theta) = 0")[0] == (
        "correct",
        "correct: the model's equations of x and θ combined, θ'' eliminated",
    )
    radial = "s'' - s*theta'^2 - L0*theta'^2 + k*s/m - g*cos(theta) = 0"
    # The sum of the two equations (times m) is neither one, and still holds.
    both = (
        "m*s'' - m*s*theta'^2 - m*L0*theta'^2 + k*s - m*g*cos(theta) + m*L0^2*theta'' + m*s^2*theta''"
        " + 2*m*L0*s*theta'' + 2*m*L0*s'*theta' + 2*m*s*s'*theta' + m*g*s*sin(theta)"
        " + m*g*L0*sin(theta) = d"
    )
    assert verdicts("spring_pendulum", radial, both) == [
        ("correct", "equivalent: yours is the model's equation divided by m"),
        ("correct", "correct: the model's equations of s and θ combined"),
    ]


BALL = "(m + J_b/R^2)*r'' - (J_b/R)*alpha'' - m*r*alpha'^2 + m*g*sin(alpha) = 0"
BEAM_SUM = (
    "(m + J_b/R^2 - J_b/R)*r'' + (J + J_b + m*r^2 - J_b/R)*alpha'' - m*r*alpha'^2"
    " + m*g*sin(alpha) + 2*m*r*alpha'*r' + m*g*r*cos(alpha) = tau"
)


def test_ball_and_beam_sum_and_its_perturbation() -> None:
    assert verdicts("ball_beam", BALL, BEAM_SUM)[1] == (
        "correct",
        "correct: the model's equations of r and α combined",
    )
    dropped = BEAM_SUM.replace(" + 2*m*r*alpha'*r'", "")
    assert faults("ball_beam", BALL, dropped)[1] == [
        (
            "combined",
            "compared with the model's equations of r and α combined as your r'' and α'' terms "
            "combine them",
        ),
        ("missing_term", "the term 2 m r α' r' is missing"),
    ]


def test_a_linear_model_combined_too() -> None:
    body = "m_s x_s'' + b_s x_s' - b_s x_u' + k_s x_s - k_s x_u = u"
    # The sum of the two balances: the suspension's forces cancel, the tire's remain.
    assert verdicts("quarter_car", body, "m_s x_s'' + m_u x_u'' + k_t x_u = k_t y_r")[1] == (
        "correct",
        "correct: the model's equations of x_s and x_u combined",
    )
    assert faults("quarter_car", body, "m_s x_s'' + m_u x_u'' + k_t x_u = y_r")[1] == [
        (
            "combined",
            "compared with the model's equations of x_s and x_u combined as your x_s'' and "
            "x_u'' terms combine them",
        ),
        (
            "wrong_coefficient",
            "wrong coefficient on the tire stiffness term (y_r): 1 where k_t is expected",
        ),
    ]
    assert verdicts(
        "two_mesh_rlc", "R1 q_C1' + q_C1/C + R1 i2 = V", "R1 q_C1' + L i2' + R2 i2 + R1 i2 = V"
    )[1] == (
        "correct",
        "correct: the model's equations of q_C1 and i2 combined",
    )


def test_two_tanks_total_balance() -> None:
    # The sum of the tanks' balances (the orifice between them cancels), with square roots.
    first = "A1 h_T1' + q_O1 = q_in"
    assert verdicts("two_tank", first, "A1 h_T1' + A2 h_T2' + q_O2 = q_in")[1] == (
        "correct",
        "correct: the model's equations of h_T1 and h_T2 combined",
    )
    # The outflow the answer names, by its name (check/rereading.py).
    assert faults("two_tank", first, "A1 h_T1' + A2 h_T2' - q_O2 = q_in")[1] == [
        (
            "sign_error",
            "sign error on the flow q_O2 of the orifice O2 (a2 sqrt(2 g Δh)) on the left-hand "
            "side (q_O2 = a2 sqrt(g) sqrt(h_T2) sqrt(2))",
        )
    ]


MISSING_THETA = ("wrong", "the equation of θ is missing")
MISSING_X = ("wrong", "the equation of x is missing")


def test_one_equation_solved_from_the_system_given_alone() -> None:
    # A textbook often gives only x'' (or θ'') solved from the system: right on its own, and the
    # other equation is named as missing, not the answer's terms as wrong.
    assert verdicts(CART, SOLVED_X) == [
        ("correct", "correct: the model's equations of x and θ combined, solved for x''"),
        MISSING_THETA,
    ]
    assert verdicts(CART, SOLVED_THETA) == [
        ("correct", "correct: the model's equations of x and θ combined, solved for θ''"),
        MISSING_X,
    ]
    assert verdicts(CART, OGATA.format(b="b*")) == [
        ("correct", "correct: the model's equations of x and θ combined, θ'' eliminated"),
        MISSING_THETA,
    ]


def test_one_combined_equation_alone_with_a_dropped_term() -> None:
    dropped = "(M + m*sin(theta)^2)*x'' - m*l*sin(theta)*theta'^2 + b*x' = F"
    assert faults(CART, dropped) == [
        [
            ("combined", COMBINED),
            ("missing_term", "the term m g cos(θ) sin(θ) is missing"),
        ],
        [("missing_equation", "the equation of θ is missing")],
    ]


def test_an_extra_equation_solved_from_the_system_is_right() -> None:
    # Both equations, then x'' solved from them as a third: it holds, so it is right too.
    assert verdicts(CART, X, THETA, SOLVED_X)[2] == (
        "correct",
        "correct: the model's equations of x and θ combined, solved for x''",
    )


def test_an_equation_divided_by_a_state_given_alone_names_the_other_missing() -> None:
    # The spring pendulum's swing equation divided by m (L0 + s): it is θ's equation (paired
    # by its terms with s's), so s's is the one missing.
    swing = "(L0 + s) theta'' + 2 s' theta' + g sin(theta) = d/(m (L0 + s))"
    assert verdicts("spring_pendulum", swing) == [
        ("correct", "equivalent: yours is the model's equation divided by m (s + L0)"),
        ("wrong", "the equation of s is missing"),
    ]


def test_an_identity_is_no_equation_of_the_model() -> None:
    # 0 = 0 and x' = x' hold for every motion: never "correct".
    trivial = [
        (
            "mismatch",
            "it holds for every motion (its two sides are the same), so it is none of the "
            "model's equations",
        )
    ]
    for identity in ("0 = 0", "x' = x'"):
        assert faults(CART, identity) == [
            trivial,
            [("missing_equation", "the equation of θ is missing")],
        ]
