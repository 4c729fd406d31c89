"""Issue 16, item 3: governing equations in any valid formulation of the same system (the
outputs' names, the mesh charges before modelgen reduced the order) are correct when they hold
on the model's solutions and determine them; a wrong one is named by its element."""

from __future__ import annotations

from pathlib import Path

from modelgen.api import build
from modelgen.check.checker import Checker
from modelgen.check.read.answers import from_options
from tests.check_helpers import grade

MESH = "two_mesh_rlc"
MESH_1 = "R1 q1' + (q1 - q2)/C = V"
MESH_2 = "L q2'' + R2 q2' + (q2 - q1)/C = 0"
PARALLEL = """name: parallel_rlc
domain: electrical
method: node
parameters: {R: resistance, L: inductance, C: capacitance}
inputs: {is: source current}
elements:
  - {type: current_source, name: I1, value: is, between: [ground, a]}
  - {type: resistor, name: R1, R: R, between: [a, ground]}
  - {type: inductor, name: L1, L: L, between: [a, ground]}
  - {type: capacitor, name: C1, C: C, between: [a, ground]}
outputs:
  v: {value: v_C1}
  iL: {value: i_L1}
"""


def verdicts(name: str, *odes: str) -> list[tuple[str, str]]:
    return [(r.verdict, r.message) for r in grade(name, ode=list(odes)).results]


def test_mesh_charges_where_modelgen_reduced_the_order() -> None:
    note = (
        "correct: Kirchhoff's laws in q1, q2 (order 3); not every combination of q1, q2 is "
        "dynamic, so the minimal order is 2: modelgen writes the model in q_C1, i2"
    )
    assert verdicts(MESH, MESH_1, MESH_2) == [("correct", note), ("correct", note)]
    scaled = verdicts(MESH, "C R1 q1' + q1 - q2 = C V", "-L q2'' - R2 q2' = (q2 - q1)/C")
    assert scaled == [("correct", note), ("correct", note)]


def test_mesh_charge_faults_name_the_element() -> None:
    holds = (
        "correct",
        "correct: it holds on the model's solutions (Kirchhoff's laws before reduction, in q1, q2)",
    )
    assert verdicts(MESH, MESH_1, "L q2'' + R1 q2' + (q2 - q1)/C = 0") == [
        holds,
        ("wrong", "wrong coefficient on the resistor R2 (R2) term (q2'): R1 where R2 is expected"),
    ]
    assert verdicts(MESH, MESH_1, "L q2'' - R2 q2' + (q2 - q1)/C = 0") == [
        holds,
        ("wrong", "sign error on the resistor R2 (R2) term: -R2 q2' should be R2 q2'"),
    ]
    assert verdicts(MESH, MESH_1, "L q2'' + (q2 - q1)/C = 0") == [
        holds,
        ("wrong", "the resistor R2 (R2) term R2 q2' is missing"),
    ]


def test_a_differentiated_equation_adds_dynamics() -> None:
    fault = (
        "your equations have order 4, the model's 2: an equation is differentiated or "
        "combined with another, which adds dynamics the model does not have"
    )
    assert verdicts(MESH, MESH_1, "L q2''' + R2 q2'' + (q2' - q1')/C = 0") == [
        ("wrong", fault),
        ("wrong", fault),
    ]


def test_a_missing_equation() -> None:
    results = grade(MESH, ode=[MESH_1]).results
    assert [(r.label, r.verdict, r.message) for r in results][1] == (
        "ode",
        "wrong",
        "an equation is missing: the model has 2 independent equations in q1, q2; yours have 1",
    )


def test_outputs_names_and_element_quantities(tmp_path: Path) -> None:
    spec = tmp_path / "parallel.yaml"
    spec.write_text(PARALLEL, encoding="utf-8")
    checker = Checker(build(str(spec)))
    odes = ["C v' + v/R + iL = is", "L iL' = v"]
    results = checker.check(from_options({"ode": odes})).results
    message = "correct: equivalent to the model's equations, written in iL, v"
    assert [(r.verdict, r.message) for r in results] == [("correct", message)] * 2
    results = checker.check(from_options({"ode": ["C v' + v/R - iL = is", odes[1]]})).results
    assert (results[0].verdict, results[0].message) == (
        "wrong",
        "sign error on the iL term: -iL should be iL",
    )


def test_an_output_of_a_mechanical_model() -> None:
    assert verdicts("mass_spring_damper", "m y'' + b y' + k y = u + d") == [
        ("correct", "correct: equivalent to the model's equations, written in y")
    ]
    assert verdicts("rlc_parallel", "C y' + y/R + i_out = i", "L i_out' = y")[0] == (
        "correct",
        "correct: equivalent to the model's equations, written in i_out, y",
    )


def test_the_motor_angle_behind_a_gearbox() -> None:
    # gear_train keeps the load angle θ2 (θ1 = n θ2); the input shaft's angle is as valid.
    ode = "(J1 + J2/n^2) theta1'' + (b1 + b2/n^2) theta1' + k/n^2 theta1 = tau"
    assert verdicts("gear_train", ode) == [
        ("correct", "correct: equivalent to the model's equations, written in θ1")
    ]
    assert verdicts("gear_train", "(J1 + J2/n^2) theta1'' + k/n^2 theta1 = tau") == [
        ("wrong", "the damping term ((b2 + b1 n^2)/n^2) θ1' is missing")
    ]
