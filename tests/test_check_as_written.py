"""Issue 16, item 7: answers as they arrive from a document ($...$, \\[ \\], \\boxed{},
a closing stop, equation numbers) and classification words as people write them (TI, TV, LTV,
affine, negations, short sentences by their keywords)."""

from __future__ import annotations

import pytest

from modelgen.check.read.wrapping import unwrap
from modelgen.errors import ModelgenError
from tests.check_helpers import grade, one

MSD = "mass_spring_damper"
LATEX = r"m\ddot{q} + b\dot{q} + kq = u + d"


@pytest.mark.parametrize(
    "written",
    [
        f"${LATEX}$",
        f"$${LATEX}$$.",
        f"\\[ {LATEX} \\]",
        f"\\[ \\boxed{{{LATEX}}} \\quad (8) \\]",
        f"{LATEX} \\tag{{8}}",
        f"{LATEX}.",
    ],
)
def test_wrapping_is_taken_off(written: str) -> None:
    assert unwrap(written).text == LATEX
    result = grade(MSD, ode=[written]).results[0]
    assert (result.verdict, result.message) == ("correct", "correct: matches the model's equation")


def test_error_caret_lands_in_the_students_text() -> None:
    with pytest.raises(ModelgenError) as raised:
        grade(MSD, ode=["$m\\ddot{q} + b\\dot{q} + kq = u + $"])
    assert str(raised.value.location) == "--ode:1:33"


@pytest.mark.parametrize(
    "model, text, message",
    [
        ("hw3_c", "LTV", "correct: order 2, linear, time-varying"),
        ("hw3_c", "linear, TV", "correct: order 2, linear, time-varying"),
        ("mass_spring_damper", "TI, linear", "correct: order 2, linear, time-invariant (LTI)"),
        ("hanging_mass", "affine, TI", "correct: order 2, linear, time-invariant (LTI)"),
        (
            "hanging_mass",
            "linear with constant forcing, time-invariant",
            "correct: order 2, linear, time-invariant (LTI)",
        ),
        (
            "mass_spring_damper",
            "not nonlinear, not time-varying",
            "correct: order 2, linear, time-invariant (LTI)",
        ),
        (
            "mass_spring_damper",
            "linear and time-invariant because every term is first degree",
            "correct: order 2, linear, time-invariant (LTI) (words not read: because, every, "
            "term, first, degree)",
        ),
    ],
)
def test_classification_words(model: str, text: str, message: str) -> None:
    result = one(model, "classification", text)
    assert (result.verdict, result.message) == ("correct", message)


def test_negation_is_a_claim() -> None:
    result = one("mass_spring_damper", "classification", "not linear, time-invariant")
    assert result.verdict == "wrong"
    assert result.faults[0].message.startswith("the model is linear, not nonlinear")


def test_error_an_ambiguous_negation() -> None:
    with pytest.raises(ModelgenError) as raised:
        grade(MSD, classification="not LTI")
    assert raised.value.message == (
        "'not LTI' is ambiguous: say which attribute does not hold, as in "
        "'nonlinear, time-invariant'"
    )


def test_error_a_sentence_without_a_classification() -> None:
    with pytest.raises(ModelgenError) as raised:
        grade(MSD, classification="the cat sat on the mat")
    assert raised.value.message == (
        "unknown classification term 'cat'; use words such as linear, nonlinear, "
        "time-invariant, time-varying, smooth, nonsmooth, LTI"
    )


@pytest.mark.parametrize(
    "state",
    [
        ["x_1' = x_2", "x_2' = -k/m*x_1 - b/m*x_2 + u/m + d/m"],
        ["x1dot = x2", "ẋ2 = -k/m x1 - b/m x2 + u/m + d/m"],
    ],
)
def test_state_names_as_written(state: list[str]) -> None:
    assert [r.verdict for r in grade(MSD, state=state).results] == ["correct", "correct"]


@pytest.mark.parametrize(
    "ode",
    [
        "m d2q/dt2 + b dq/dt + k q = u + d",
        "m qddot + b qdot + k q = u + d",
        "m q̈ + b q̇ + k q = u + d",
    ],
)
def test_derivatives_as_written(ode: str) -> None:
    [result] = grade(MSD, ode=[ode]).results
    assert (result.verdict, result.message) == ("correct", "correct: matches the model's equation")


def test_error_unreadable_names_the_models_variables() -> None:
    with pytest.raises(ModelgenError) as raised:
        grade("rotational", ode=["J x'' = tau"])
    assert raised.value.message == (
        "unknown name 'x': the model's coordinate is θ; its parameters and inputs are J, b_θ, "
        "k_θ, τ (its states are x1, x2)"
    )
