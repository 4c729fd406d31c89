"""Answers in a textbook's own state names: a circuit's C v' + v/R + iL = is and L iL' = v
(Nise §3.5, Ogata §3-3), with the states named in the spec or by the student (--states)."""

from __future__ import annotations

from pathlib import Path

from modelgen.api import model_of
from modelgen.check.checker import Checker
from modelgen.check.read.answers import from_options
from modelgen.spec.load import load_spec

PARALLEL_RLC = """\
name: parallel_rlc
domain: electrical
variables: element
{states}parameters: {{R: {{unit: ohm}}, L: {{unit: H}}, C: {{unit: F}}}}
inputs: {{i_s: {{unit: A}}}}
elements:
  - {{type: current_source, name: I1, value: i_s, between: [ground, a]}}
  - {{type: resistor, name: R1, R: R, between: [a, ground]}}
  - {{type: inductor, name: L1, L: L, between: [a, ground]}}
  - {{type: capacitor, name: C1, C: C, between: [a, ground]}}
outputs:
  y: {{value: v_a}}
"""


def _grades(tmp_path: Path, declared: str, **answers: object) -> list[tuple[str, str, str]]:
    path = tmp_path / "parallel_rlc.yaml"
    path.write_text(PARALLEL_RLC.format(states=declared))
    model = model_of(load_spec(path))
    grade = Checker(model).check(from_options(answers))  # type: ignore[arg-type]
    return [(r.label, r.verdict, r.message) for r in grade.results]


def test_odes_in_the_spec_state_names(tmp_path: Path) -> None:
    odes = ["C v' + v/R + iL = i_s", "L iL' = v"]
    assert _grades(tmp_path, "states: [v, iL]\n", ode=odes) == [
        ("ode 1", "correct", "correct: matches the model's equation"),
        ("ode 2", "correct", "correct: the model's equation with its terms rearranged"),
    ]


def test_odes_in_the_student_state_names(tmp_path: Path) -> None:
    odes = ["C v' + v/R + iL = i_s", "L iL' = v"]
    grades = _grades(tmp_path, "", ode=odes, states="v=v_a, iL=i_L1")
    assert grades == [
        ("state definitions", "correct", "correct: the spec's choice of states"),
        ("ode 1", "correct", "correct: matches the model's equation"),
        ("ode 2", "correct", "correct: the model's equation with its terms rearranged"),
    ]


def test_a_wrong_sign_in_the_state_names_is_named_after_its_element(tmp_path: Path) -> None:
    path = tmp_path / "parallel_rlc.yaml"
    path.write_text(PARALLEL_RLC.format(states="states: [v, iL]\n"))
    grade = Checker(model_of(load_spec(path))).check(
        from_options({"ode": ["C v' + v/R - iL = i_s"]})
    )
    faults = [f.message for f in grade.results[0].faults]
    assert faults == [
        "sign error on the inductor L1 (L) term: -i_L1 on the left-hand side should be i_L1"
    ]


def test_a_state_for_a_rate_is_still_no_ode_variable() -> None:
    # x1 = q names q in an ODE; x2 = q' does not, so x1' = x2 given as an ODE is told where
    # state equations go; the default names x1, x2 name nothing in an ODE.
    from tests.check_helpers import one

    result = one("mass_spring_damper", "ode", "x1' = x2", states="x1=q, x2=q'")
    assert result.verdict == "invalid"
    assert result.message.startswith(
        "--ode:1:7: error: 'x2' is a state, not a variable of the governing equations"
    )
    result = one("mass_spring_damper", "ode", "x1' = x2")
    assert result.message.startswith("--ode:1:1: error: 'x1' is a state")
