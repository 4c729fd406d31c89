"""Issue 16, item 3 (leftovers): feedback names what the student wrote. An unknown name in a
mesh-charge answer is that name (with the model's name it mistypes), not the first mesh charge;
a term repeated on the other side of '=' is quoted as written, on the side it was written; and
a LaTeX answer's fault quotes an element's parameter in LaTeX."""

from __future__ import annotations

from tests.check_helpers import grade

MESH = "two_mesh_rlc"
MESH_2 = "L q2'' + R2 q2' + (q2 - q1)/C = 0"
HOLDS = "correct: it holds on the model's solutions (Kirchhoff's laws before reduction, in q1, q2)"


def verdicts(name: str, latex: bool = False, **answers: object) -> list[tuple[str, str]]:
    return [(r.verdict, r.message) for r in grade(name, latex, **answers).results]


def test_a_mistyped_input_in_mesh_charges_is_named() -> None:
    assert verdicts(MESH, ode=["R1 q1' + (q1 - q2)/C = v", MESH_2]) == [
        (
            "invalid",
            "--ode:1:24: error: unknown name 'v'; did you mean 'V'? The model's coordinates "
            "are q_C1, i2; its parameters and inputs are R1, R2, C, L, V (its states are x1, x2)",
        ),
        ("correct", HOLDS),
    ]


def test_a_mistyped_name_in_the_models_variables_suggests_its_case_twin() -> None:
    assert verdicts("mass_spring_damper", ode=["m q'' + b q' + k q = U"]) == [
        (
            "invalid",
            "--ode:1:22: error: unknown name 'U'; did you mean 'u'? The model's coordinate is "
            "q; its parameters and inputs are m, b, k, u, d (its states are x1, x2)",
        )
    ]


UNITS = "dimensionally inconsistent: k q' has units (N/m)*(m/s) (kg*m/s^3), not N (kg*m/s^2)"


def test_a_term_repeated_on_the_other_side_is_quoted_where_it_was_written() -> None:
    # b q' on both sides cancels: the right-hand side's b q' (and -k q') are the extra terms.
    assert verdicts("mass_spring_damper", ode=["m q'' + b q' + k q = u + d - k q' + b q'"]) == [
        (
            "wrong",
            "extra term b q' on the right-hand side: the model has no such term; extra term "
            f"-k q' on the right-hand side: the model has no such term; {UNITS}",
        )
    ]
    assert verdicts("mass_spring_damper", ode=["m q'' - b q' + k q = u + d - k q'"]) == [
        (
            "wrong",
            "sign error on the damping term: -b q' on the left-hand side should be b q' (the "
            "damping force opposes the velocity); extra term -k q' on the right-hand side: the "
            f"model has no such term; {UNITS}",
        )
    ]


def test_an_extra_term_on_one_side_keeps_its_words() -> None:
    assert verdicts("mass_spring_damper", ode=["m q'' + b q' + k q + k q' = u + d"]) == [
        ("wrong", f"extra term k q': the model has no such term; {UNITS}")
    ]


def test_latex_feedback_quotes_the_elements_parameter_in_latex() -> None:
    odes = [
        r"R_1 \dot{q}_1 + \frac{q_1 - q_2}{C} = V",
        r"L \ddot{q}_2 + R_1 \dot{q}_2 + \frac{q_2 - q_1}{C} = 0",
    ]
    assert verdicts(MESH, latex=True, ode=odes) == [
        (
            "correct",
            "correct: it holds on the model's solutions (Kirchhoff's laws before reduction, "
            "in $q_{1}$, $q_{2}$)",
        ),
        (
            "wrong",
            r"wrong coefficient on the resistor R2 ($R_{2}$) term ($\dot{q}_{2}$): $R_{1}$ "
            r"where $R_{2}$ is expected",
        ),
    ]
    assert verdicts("rlc_series", latex=True, ode=[r"L \ddot{q}_e + R \dot{q}_e - q_e/C = v"]) == [
        (
            "wrong",
            r"sign error on the capacitor C1 ($C$) term: $-\frac{1}{C} q_{e}$ on the left-hand "
            r"side should be $\frac{1}{C} q_{e}$",
        )
    ]
    # The same answer in text keeps the text label.
    assert verdicts("rlc_series", ode=["L q_e'' + R q_e' - q_e/C = v"]) == [
        (
            "wrong",
            "sign error on the capacitor C1 (C) term: -q_e/C on the left-hand side should be q_e/C",
        )
    ]
