"""Issue 16, item 2: a parameter defined by an expression may be answered by its definition;
a parameter with a numeric value by that number (correct with a note), unless the spec's
check: {numbers: symbols} asks for the names."""

from __future__ import annotations

from pathlib import Path

from modelgen.api import build
from modelgen.check.checker import Checker
from modelgen.check.read.answers import from_options
from tests.check_helpers import grade, one
from tests.conftest import model_path

PARAMETRIC = "parametric_spring"


def test_definition_expanded_or_not() -> None:
    result = grade(PARAMETRIC, ode=["m x'' + k0 (1 + e cos(w t)) x = 0"]).results[0]
    assert (result.verdict, result.message) == (
        "correct",
        "correct: matches the model's equation (k = k0 (e cos(w t) + 1))",
    )
    result = grade(PARAMETRIC, ode=["m x'' + k0 x + k0 e cos(w t) x = 0"]).results[0]
    assert result.verdict == "correct"
    assert one(PARAMETRIC, "ode", "m x'' + k(t) x = 0").message == (
        "correct: matches the model's equation"
    )


def test_wrong_definition_is_explained_in_its_terms() -> None:
    result = one(PARAMETRIC, "ode", "m x'' + k0 (1 + e sin(w t)) x = 0")
    assert (result.verdict, result.message) == (
        "wrong",
        "wrong coefficient on the pumped spring term (x): k0 e sin(w t) x where k0 e cos(w t) x "
        "is expected",
    )


def test_definition_in_state_equations() -> None:
    result = grade(PARAMETRIC, state=["x1' = x2", "x2' = -k0 (1 + e cos(w t)) x1/m"])
    assert [(r.verdict, r.message) for r in result.results] == [
        ("correct", "correct"),
        ("correct", "correct (k = k0 (e cos(w t) + 1))"),
    ]


def test_value_for_a_parameter() -> None:
    result = one("pendulum", "ode", "J theta'' + b theta' + 9.81 m l sin(theta) = u")
    assert (result.verdict, result.message) == (
        "correct",
        "correct: matches the model's equation (9.81 is g)",
    )
    result = grade("pendulum", state=["x1' = x2", "x2' = -9.81 m l/J sin(x1) - b/J x2 + u/J"])
    assert [(r.verdict, r.message) for r in result.results] == [
        ("correct", "correct"),
        ("correct", "correct (9.81 is g)"),
    ]


def test_value_in_an_answer_wrong_elsewhere_names_the_real_faults() -> None:
    # 9.81 for g is right; the faults are the dropped damping and input, not "981/100 where g
    # is expected" and a units fault.
    result = one("pendulum", "ode", "J theta'' + 9.81 m l sin(theta) = 0")
    assert [(f.kind, f.message) for f in result.faults] == [
        ("substituted", "read with 9.81 is g"),
        ("missing_term", "the damping term b θ' is missing"),
        ("missing_term", "the input term u is missing (on the right-hand side)"),
    ]


def test_a_different_number_is_wrong() -> None:
    result = one("pendulum", "ode", "J theta'' + b theta' + 9.8 m l sin(theta) = u")
    assert result.verdict == "wrong"
    # Wrong for that number, said so (not as a units fault: 9.8 has g's units as well).
    assert [(f.kind, f.message) for f in result.faults] == [
        ("wrong_coefficient", "9.8 differs from the spec's value of g, 9.81: write g")
    ]


def test_numbers_must_stay_symbols(tmp_path: Path) -> None:
    text = Path(model_path("pendulum")).read_text(encoding="utf-8")
    spec = tmp_path / "pendulum.yaml"
    spec.write_text(text + "check: {numbers: symbols}\n", encoding="utf-8")
    checker = Checker(build(str(spec)))
    answers = from_options({"ode": ["J theta'' + b theta' + 9.81 m l sin(theta) = u"]})
    [result] = checker.check(answers).results
    assert (result.verdict, result.message) == (
        "wrong",
        "9.81 is g: write g, as this homework asks for the parameters' names",
    )
    assert [f.kind for f in result.faults] == ["number_for_parameter"]
