"""State equations, output equations, matrices, state definitions and different state choices."""

from __future__ import annotations

import pytest

from modelgen.errors import ModelgenError
from tests.check_helpers import grade, messages

MSD = "mass_spring_damper"
X2 = "x2' = -k/m*x1 - b/m*x2 + u/m + d/m"


def verdicts(result) -> list[tuple[str, str, str]]:  # type: ignore[no-untyped-def]
    return [(r.label, r.verdict, r.message) for r in result.results]


def test_spec_convention() -> None:
    result = grade(MSD, state=["x1' = x2", X2], output=["y = x1"])
    assert verdicts(result) == [
        ("state 1", "correct", "correct"),
        ("state 2", "correct", "correct"),
        ("output", "correct", "correct"),
    ]


def test_scaled_state_equation() -> None:
    [_, second] = grade(MSD, state=["x1' = x2", "m*x2' = -k*x1 - b*x2 + u + d"]).results
    assert second.message == "correct (yours is the state equation multiplied by m)"


def test_state_equation_faults() -> None:
    [_, second] = grade(MSD, state=["x1' = x2", "x2' = -k/m*x1 + b/m*x2 + u/m"]).results
    assert messages(second) == [
        (
            "sign error on the damping term: (b/m) x2 on the right-hand side should be -(b/m) x2 "
            "(the damping force opposes the velocity)"
        ),
        "the disturbance term d/m is missing",
    ]


def test_forgetting_to_divide_by_the_mass() -> None:
    [_, second] = grade(MSD, state=["x1' = x2", "x2' = -k*x1 - b*x2 + u + d"]).results
    assert messages(second) == [
        ("every term of the right-hand side is multiplied by m: divide it by m")
    ]


def test_not_in_state_form() -> None:
    [first, _] = grade(MSD, state=["x1' = q'", X2]).results
    assert messages(first) == [
        (
            "uses q', which is not a state: write the right-hand side in the "
            "states x1, x2 and the inputs"
        )
    ]
    [first, _, missing] = grade(MSD, state=["x1' + x2' = x2", X2]).results
    assert messages(first) == [
        ("a state equation gives exactly one state derivative, as in x2' = ...; yours has x1', x2'")
    ]
    assert missing.message == "the state equation for x1' is missing"


def test_missing_and_repeated_state_equations() -> None:
    result = grade(MSD, state=["x1' = x2", "x1' = x2"])
    assert verdicts(result)[1:] == [
        ("state 2", "wrong", "a second equation for x1' (the first is state 1)"),
        ("state x2'", "wrong", "the state equation for x2' is missing"),
    ]


def test_different_state_choice_is_recognised() -> None:
    # States of the student's own names, not defined: what they stand for comes from the answer.
    result = grade(MSD, state=["z1' = -k/m*z2 - b/m*z1 + u/m + d/m", "z2' = z1"])
    message = (
        "correct for a different state choice: your states are z1 = q', z2 = q (the "
        "spec's are x1 = q, x2 = q'); the characteristic polynomial is the model's, "
        "s^2 + (b/m) s + k/m"
    )
    assert verdicts(result) == [
        ("state 1", "different_states", message),
        ("state 2", "different_states", message),
    ]
    assert result.all_right


def test_the_specs_state_names_mean_the_specs_states() -> None:
    # x1, x2 are q, q' (Lecture 2 Eq. 12): swapped meanings are wrong, with the states named.
    result = grade(MSD, state=["x1' = -k/m*x2 - b/m*x1 + u/m + d/m", "x2' = x1"])
    assert [r.verdict for r in result.results] == ["wrong", "wrong"]
    assert [messages(r)[-1] for r in result.results] == [
        "it would be right for the states x1 = q', x2 = q"
    ] * 2
    assert not result.all_right


def test_momentum_as_a_state() -> None:
    result = grade(MSD, state=["z1' = z2/m", "z2' = -k*z1 - b/m*z2 + u + d"])
    assert [r.verdict for r in result.results] == ["different_states", "different_states"]
    assert "your states are z1 = q, z2 = m q'" in result.results[0].message


def test_wrong_answers_are_not_a_different_choice() -> None:
    result = grade(MSD, state=["x1' = x2", "x2' = -k/m*x1 + b/m*x2 + u/m + d/m"])
    assert [r.verdict for r in result.results] == ["correct", "wrong"]


def test_explicit_state_definitions() -> None:
    result = grade(
        MSD,
        states="x1 = q', x2 = q",
        state=["x1' = -k/m*x2 - b/m*x1 + u/m + d/m", "x2' = x1"],
        output=["y = x2"],
        A="[[-b/m, -k/m], [1, 0]]",
    )
    assert verdicts(result) == [
        (
            "state definitions",
            "different_states",
            ("a valid choice of states, different from the spec's (x1 = q, x2 = q')"),
        ),
        ("state 1", "different_states", "correct for a different state choice"),
        ("state 2", "different_states", "correct for a different state choice"),
        ("output", "different_states", "correct for a different state choice"),
        ("A", "different_states", "correct for your states"),
    ]


def test_explicit_definitions_in_other_names_and_latex() -> None:
    result = grade(
        MSD,
        states=r"z_1 = q, z_2 = \dot{q}",
        state=[
            r"\dot z_1 = z_2",
            (
                r"\dot{z}_2 = -\frac{k}{m} z_1 - \frac{b}{m} z_2 + "
                r"\frac{u + d}{m}"
            ),
        ],
    )
    assert [r.verdict for r in result.results] == ["correct", "correct", "correct"]
    assert result.results[0].message == "correct: the spec's choice of states"


def test_wrong_equations_for_explicit_definitions() -> None:
    [_, first, _] = grade(MSD, states="x1 = q', x2 = q", state=["x1' = x2", "x2' = x1"]).results
    assert first.verdict == "wrong"
    # x1 is q' here, so x1' = q'': x2 (= q) enters with -k/m, not 1.
    assert messages(first) == [
        "the damping term -(b/m) x1 is missing",
        "wrong coefficient on the spring term (x2): 1 where -k/m is expected",
        "the input term u/m is missing",
        "the disturbance term d/m is missing",
        "dimensionally inconsistent: x2 has units m, not m/s^2",
    ]


def test_invalid_definitions() -> None:
    # Invalid states are an error before any grading (issue 16): an answer in them has no
    # meaning, so no verdict is given in the spec's states instead.
    cases = {
        "x1 = q, x2 = 2*q": "the states x1, x2 are not independent: they do not determine q, q'",
        "x1 = q, x2 = q''": "x2 = q'' is not a state: states are made of q, q', not q''",
        "x1 = q": "the model has 2 states (order 2); you defined 1",
    }
    for text, problem in cases.items():
        with pytest.raises(ModelgenError) as raised:
            grade(MSD, states=text, state=["x1' = x2"])
        assert raised.value.message == (
            f"{problem}; define 2 independent states, as x1 = q, x2 = q'"
        )


def test_matrices_entry_by_entry() -> None:
    result = grade(
        MSD, A="[[0, 1], [-k/m, -b/m]]", B="[[0], [1/m]]", E="[0, 1/m]", C="[1, 0]", D="[0]", F="0"
    )
    assert verdicts(result) == [
        ("A", "correct", "correct"),
        ("B", "correct", "correct"),
        ("C", "correct", "correct"),
        ("D", "correct", "correct"),
        ("E", "correct", "correct (read as a column)"),
        ("F", "correct", "correct"),
    ]
    result = grade(MSD, A="[[0, 1], [-k, b/m]]", B="[[0, 0], [1/m, 1/m]]")
    assert [messages(r) for r in result.results] == [
        ["A[2,1]: -k where -k/m is expected", ("sign error in A[2,2]: b/m where -b/m is expected")],
        ["B holds E's column too: the disturbance terms go in E"],
    ]


def test_latex_matrix() -> None:
    result = grade(MSD, A=r"\begin{bmatrix} 0 & 1 \\ -\frac{k}{m} & -\frac{b}{m} \end{bmatrix}")
    assert result.all_right


def test_transposed_a_is_named() -> None:
    # A matrix answer is in the spec's states; the transpose is named as such (issue 16).
    [result] = grade(MSD, A="[[0, -k/m], [1, -b/m]]").results
    assert result.verdict == "wrong"
    assert messages(result) == ["A is transposed: its rows are the model's columns"]


def test_matrices_of_a_nonlinear_model() -> None:
    [result] = grade("pendulum", A="[[0, 1], [-m*g*l/J, -b/J]]").results
    assert messages(result) == [
        (
            "the model is not LTI (nonlinear: m g l sin(θ) is nonlinear in "
            "θ), so it has no constant A, B, C, D matrices"
        )
    ]


def test_no_disturbance_matrix_without_disturbances() -> None:
    [result] = grade("hw4_state_form", E="[0, 1]").results
    assert messages(result) == ["the model has no disturbances, so it has no E matrix"]


def test_velocity_output() -> None:
    result = grade("msd_velocity_output", output=["y = x2"], C="[0, 1]")
    assert result.all_right
    [result] = grade("msd_velocity_output", output=["y = x1"]).results
    assert (result.verdict, messages(result)) == (
        "wrong",
        ["y = x1 measures q, but this model's output y is q' (= x2)"],
    )


def test_nonlinear_state_equations() -> None:
    result = grade("pendulum", state=["x1' = x2", "x2' = -m*g*l/J*sin(x1) - b/J*x2 + u/J"])
    assert result.all_right
    [_, second] = grade("pendulum", state=["x1' = x2", "x2' = -m*g*l/J*x1 - b/J*x2 + u/J"]).results
    assert messages(second)[0].startswith("your equation is linear, but the model is nonlinear")
