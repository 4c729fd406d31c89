"""Governing equations of a nonlinear model in the names it defines (outputs y1 = x, y2 = θ; y =
s of the spring pendulum): the names substituted by their definitions, then graded as in the
model's variables; the mesh charges of a reduced nonlinear circuit stay undecided."""

from __future__ import annotations

from tests.check_helpers import grade

NOTE = "y1 = x, y2 = θ substituted"
THETA = "l*y2'' + cos(y2)*y1'' - g*sin(y2) = 0"


def results(name: str, *odes: str) -> list[tuple[str, str]]:
    return [(r.verdict, r.message) for r in grade(name, ode=list(odes)).results]


def test_cart_pendulum_in_its_outputs() -> None:
    cart = "(M + m)*y1'' + m*l*cos(y2)*y2'' - m*l*sin(y2)*y2'^2 + b*y1' = F"
    assert results("cart_pendulum", cart, THETA) == [
        ("correct", f"correct: matches the model's equation ({NOTE})"),
        ("correct", f"equivalent: yours is the model's equation divided by m l ({NOTE})"),
    ]
    ogata = "(M + m*sin(y2)^2)*y1'' + m*g*sin(y2)*cos(y2) - m*l*sin(y2)*y2'^2 + b*y1' = F"
    assert results("cart_pendulum", ogata, THETA)[0] == (
        "correct",
        f"correct: the model's equations of x and θ combined, θ'' eliminated ({NOTE})",
    )


def test_a_wrong_equation_in_the_outputs_names_its_fault() -> None:
    dropped = "(M + m)*y1'' + m*l*cos(y2)*y2'' - m*l*sin(y2)*y2'^2 = F"
    result = grade("cart_pendulum", ode=[dropped, THETA]).results[0]
    assert result.verdict == "wrong"
    assert [(f.kind, f.message) for f in result.faults] == [
        ("substituted", f"read with {NOTE}"),
        ("missing_term", "the term b x' is missing"),
    ]


def test_spring_pendulum_in_its_output() -> None:
    radial = "y'' - (y + L0)*theta'^2 + k*y/m - g*cos(theta) = 0"
    angular = "(L0 + y)^2*theta'' + 2*(L0 + y)*y'*theta' + g*(L0 + y)*sin(theta) = d/m"
    note = "(y = s substituted)"
    assert results("spring_pendulum", radial, angular) == [
        ("correct", f"equivalent: yours is the model's equation divided by m {note}"),
        ("correct", f"equivalent: yours is the model's equation divided by m {note}"),
    ]


TANK_NOTE = "q_out = a2 sqrt(g) sqrt(h_T2) sqrt(2), y = h_T2 substituted"


def test_two_tanks_in_outputs_and_element_quantities() -> None:
    first = "A1 h_T1' + q_O1 = q_in"
    assert results("two_tank", first, "A2 y' = q_O1 - q_out") == [
        ("correct", "correct: matches the model's equation"),
        ("correct", f"correct: the model's equation with its terms rearranged ({TANK_NOTE})"),
    ]
    wrong = grade("two_tank", ode=[first, "A2 y' = q_O1 + q_out"]).results[1]
    assert [(f.kind, f.message) for f in wrong.faults] == [
        ("substituted", f"read with {TANK_NOTE}"),
        (
            "sign_error",
            "sign error on the orifice O2 (a2 sqrt(2 g Δh)) term: a2 sqrt(g) sqrt(2) sqrt(h_T2) "
            "on the right-hand side should be -a2 sqrt(g) sqrt(2) sqrt(h_T2)",
        ),
    ]


def test_beyond_the_models_orders_is_undecided() -> None:
    # The derivative of the second tank's balance: not the model's equation, but it holds on
    # the model's solutions, and it is not decided which for a nonlinear model.
    assert results("two_tank", "A1 h_T1' + q_O1 = q_in", "A2 y'' = q_O1' - q_out'")[1] == (
        "undecided",
        f"undecided: with {TANK_NOTE}, it is not one of the model's equations nor a "
        "combination of them; for a nonlinear model other forms are not decided",
    )
