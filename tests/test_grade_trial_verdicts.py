"""Wrong verdicts and imprecise feedback found by grading the homework of tests/grade_trial/ as
an instructor would. They come from modelgen/check/compare and modelgen/check/read (worked on
elsewhere at the time), so each is a failing test here, marked xfail with its reason, for that
work to fix; the expected results are the right ones."""

from __future__ import annotations

from functools import cache

import pytest

from modelgen.api import build
from modelgen.check.checker import Checker
from modelgen.check.read.answers import from_options
from modelgen.check.verdict import DIFFERENT_STATES, Result
from tests.check_helpers import grade
from tests.conftest import ROOT

TRIAL = ROOT / "tests" / "grade_trial"


@cache
def _checker(spec: str) -> Checker:
    return Checker(build(str(TRIAL / f"{spec}.yaml")))


def _results(spec: str, **answers: object) -> list[Result]:
    return list(_checker(spec).check(from_options(answers, False)).results)  # type: ignore[arg-type]


def _verdicts(results: list[Result]) -> list[tuple[str, str]]:
    return [(r.label, r.verdict) for r in results]


@pytest.mark.xfail(
    strict=True,
    reason="check/compare: the series RLC circuit's one ODE in its capacitor voltage (the "
    "inductor current eliminated), L C v_C'' + R C v_C' + v_C = v_s, is judged wrong, with "
    "'extra term L C v_C'': the model has no such term' and 'the equation of v_C is missing'",
)
def test_the_capacitor_voltage_ode_of_a_circuit_in_element_variables_is_right() -> None:
    results = _results("rlc_vc", ode=["L*C*v_C'' + R*C*v_C' + v_C = v_s"])
    assert _verdicts(results) == [("ode", "correct")]


@pytest.mark.xfail(
    strict=True,
    reason="check/read: in a circuit written in charges (rlc_series), the output quantity v_C1 "
    "takes at most one prime, so the textbook ODE L C v_C1'' + R C v_C1' + v_C1 = v cannot be "
    "written ('v_C1'' is a derivative of order 2; at most 1 prime(s) are allowed')",
)
def test_the_capacitor_voltage_ode_of_a_circuit_in_charges_is_right() -> None:
    results = grade("rlc_series", ode=["L*C*v_C1'' + R*C*v_C1' + v_C1 = v"]).results
    assert _verdicts(list(results)) == [("ode", "correct")]


@pytest.mark.xfail(
    strict=True,
    reason="check/compare: the circuit in the textbook's variables, L i_L1' + R i_L1 + v_C1 = v "
    "and C v_C1' = i_L1, is half wrong on a spec in charges: the second equation (i_L1 = q_e' "
    "by definition) is an 'extra equation' whose feedback lists the four terms of the other "
    "one as missing",
)
def test_the_element_variable_system_is_right_on_a_spec_in_charges() -> None:
    results = grade("rlc_series", ode=["L*i_L1' + R*i_L1 + v_C1 = v", "C*v_C1' = i_L1"]).results
    assert [r.verdict for r in results] == ["correct", "correct"]


def test_state_equations_in_the_circuit_quantities_are_another_state_choice() -> None:
    # v_C1 = q_e/C and i_L1 = q_e' on a spec in charges: states of the student's choice, named
    # by the circuit's own quantities.
    results = grade(
        "rlc_series",
        state=["v_C1' = i_L1/C", "i_L1' = -v_C1/L - R/L*i_L1 + v/L"],
        output=["y = v_C1"],
    ).results
    assert [(r.label, r.verdict, r.message) for r in results] == [
        ("state 1", DIFFERENT_STATES, "correct for a different state choice"),
        ("state 2", DIFFERENT_STATES, "correct for a different state choice"),
        ("output", DIFFERENT_STATES, "correct for a different state choice"),
    ]


def test_a_wrong_state_equation_in_the_circuit_quantities_is_wrong() -> None:
    results = grade("rlc_series", state=["v_C1' = i_L1/C", "i_L1' = -v_C1/L + v/L"]).results
    assert [(r.label, r.verdict) for r in results] == [
        ("state 1", DIFFERENT_STATES),
        ("state 2", "wrong"),
    ]


def test_a_missing_resistor_term_in_a_state_equation_is_named_by_its_element() -> None:
    [first, second] = _results("rlc_vc", state=["x1' = x2/C", "x2' = (v_s - x1)/L"])
    assert first.verdict == "correct"
    assert [f.message for f in second.faults] == ["the resistor R1 (R) term -(R/L) x2 is missing"]


def test_a_missing_capacitor_term_in_a_state_equation_is_named_by_its_element() -> None:
    [_, second] = _results("rlc_vc", state=["x1' = x2/C", "x2' = (v_s - R*x2)/L"])
    assert [f.message for f in second.faults] == ["the capacitor C (C) term -x1/L is missing"]


def test_a_reciprocal_unit_is_written_with_parentheses() -> None:
    # 1/s/m^2 would read 1/(s m^2): the reciprocal of s/m^2 is 1/(s/m^2).
    [ode] = _results("tank_laminar", ode=["A*h_T1' + R*h_T1 = q_in"])
    assert [f.message for f in ode.faults] == [
        "wrong coefficient on the laminar resistance R1 (R) term (h_T1): R where 1/R is expected",
        "dimensionally inconsistent: R h_T1 has units s/m, not m^3/s: R is in s/m^2 where "
        "1/(s/m^2) (m^2/s) is needed",
    ]
    [state] = _results("tank_laminar", state=["x1' = (q_in - R*x1)/A"])
    assert [f.message for f in state.faults] == [
        "wrong coefficient on the laminar resistance R1 (R) term (x1): -R/A where -1/(A R) is "
        "expected",
        "dimensionally inconsistent: (R/A) x1 has units 1/(m^3/s) (s/m^3), not m/s",
    ]


def test_a_plain_second_derivative_in_leibniz_notation_is_read() -> None:
    results = _results(
        "quarter_car_road",
        ode=[
            "M*d^2z_b/dt^2 + c*(dz_b/dt - dz_w/dt) + k*(z_b - z_w) = 0",
            "m*d^2z_w/dt^2 + c*(dz_w/dt - dz_b/dt) + k*(z_w - z_b) + k_t*(z_w - r) = 0",
        ],
    )
    assert [(r.verdict, r.message) for r in results] == [
        ("correct", "correct: matches the model's equation"),
        ("correct", "correct: the model's equation with its terms rearranged"),
    ]


def test_an_error_after_a_leibniz_derivative_is_placed_in_the_answer_as_written() -> None:
    [ode] = _results("quarter_car_road", ode=["M*d^2z_q/dt^2 + k*(z_b - z_w) = 0"])
    assert ode.message == "--ode:1:6: error: unknown name 'z_q'; did you mean 'z_w'?"
    [ode] = _results("quarter_car_road", ode=["M*d^2z_b/dt^2 + k*(z_b - z_w = 0"])
    assert ode.message == "--ode:1:33: error: expected ')', found end of input"


def test_a_name_in_the_wrong_case_suggests_its_case_twin() -> None:
    [ode] = _results("quarter_car_road", ode=["M*z_B'' + c*(z_b' - z_w') + k*(z_b - z_w) = 0"])
    assert ode.message == (
        "--ode:1:3: error: unknown name 'z_B'; did you mean 'z_b'? The model's coordinates are "
        "z_b, z_w; its parameters and inputs are M, m, k, c, k_t, r (its states are x1, x2, x3, x4)"
    )
    # A misspelling that is no case twin keeps the parser's closest spelling.
    [ode] = _results("quarter_car_road", ode=["M*z_q'' + c*(z_b' - z_w') + k*(z_b - z_w) = 0"])
    assert ode.message == "--ode:1:3: error: unknown name 'z_q'; did you mean 'z_w'?"


@pytest.mark.parametrize(
    "spec, states",
    [
        ("rlc_vc", ["v_C' = i_L/C", "i_L' = (v_s - v_C - R*i_L)/L"]),
        ("rlc_vc", ["i_L' = (v_s - v_C - R*i_L)/L", "v_C' = i_L/C"]),
        ("tank_laminar", ["h_T1' = (q_in - h_T1/R)/A"]),
    ],
)
def test_state_equations_in_the_state_variables_names_are_right(spec, states) -> None:
    # Nise's v_C' = i_L/C where the spec's states are x1 = v_C, x2 = i_L: the spec's states.
    results = _results(spec, state=states)
    assert [(r.verdict, r.message) for r in results] == [("correct", "correct")] * len(states)


def test_a_wrong_state_equation_in_the_state_variables_names_names_its_fault() -> None:
    [ode] = _results("tank_laminar", state=["h_T1' = (q_in - h_T1)/A"])
    assert [f.message for f in ode.faults] == [
        "wrong coefficient on the laminar resistance R1 (R) term (h_T1): -1/A where -1/(A R) "
        "is expected",
        "dimensionally inconsistent: h_T1/A has units 1/m, not m/s",
    ]
