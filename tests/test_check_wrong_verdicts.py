"""Issue 16: the wrong verdicts and misleading feedback seen by an instructor's trial, each
turned into the right verdict with its exact message."""

from __future__ import annotations

import pytest

from modelgen.errors import ModelgenError
from tests.check_helpers import grade, invalid, one

MSD = "mass_spring_damper"


@pytest.mark.parametrize("text", ["-2", "2²", "2.5", "2 - 1"])
def test_error_an_order_is_a_whole_number(text: str) -> None:
    with pytest.raises(ModelgenError) as raised:
        invalid(grade(MSD, order=text))
    assert raised.value.message == (
        "an order is a whole number (2, or 0 for a static model) or a word (second)"
    )


@pytest.mark.parametrize("text", ["0", "zero", "zeroth order"])
def test_order_zero_is_a_wrong_order_of_a_dynamic_model(text: str) -> None:
    result = one(MSD, "order", text)
    assert result.verdict == "wrong"
    assert [f.message for f in result.faults] == [
        "the model is of order 2, not 0: the highest derivative is q'': second order, 2 "
        "initial conditions (q(0), q'(0))"
    ]


@pytest.mark.parametrize("text", ["2", "second", "2nd order", "second-order", "Second order."])
def test_orders_as_written(text: str) -> None:
    assert grade(MSD, order=text).results[0].verdict == "correct"


def test_error_dependent_states_are_not_graded() -> None:
    with pytest.raises(ModelgenError) as raised:
        invalid(grade(MSD, states="x1=q, x2=q", state=["x1' = x2"]))
    assert raised.value.message == (
        "the states x1, x2 are not independent: they do not determine q, q'; define 2 "
        "independent states, as x1 = q, x2 = q'"
    )


def test_error_the_time_is_no_state() -> None:
    with pytest.raises(ModelgenError) as raised:
        invalid(grade(MSD, states="t=q, x2=q'", state=["t' = x2"]))
    assert raised.value.message == (
        "'t' is reserved (the time); choose another name for the state, as in x1 = q"
    )


def test_equation_multiplied_by_a_signal() -> None:
    result = one(MSD, "ode", "q*(m q'' + b q' + k q) = q*(u + d)")
    assert (result.verdict, result.message) == (
        "wrong",
        "yours is the model's equation multiplied by q, which is not a constant: divide both "
        "sides by q",
    )


def test_a_term_with_the_wrong_derivative_is_no_factor() -> None:
    result = one("rl_series", "ode", "L i' + R i' = v")
    assert [f.message for f in result.faults][:2] == [
        "extra term R i': the model has no such term",
        "the resistor R1 (R) term R i is missing",
    ]


def test_an_output_that_measures_another_quantity() -> None:
    result = one("msd_velocity_output", "output", "y = q''")
    assert (result.verdict, result.message) == (
        "wrong",
        "y = q'' measures q'', but this model's output y is q' (= x2): velocity of the mass "
        "(velocity sensor)",
    )
