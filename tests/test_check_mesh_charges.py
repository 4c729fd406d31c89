"""A circuit written in element variables (variables: element) answered in mesh charges: check
derives the loop equations once more and grades the answer there, with the meshes numbered and
directed as the student chose, and says which of modelgen's loops each charge is."""

from __future__ import annotations

import functools
import tempfile
from pathlib import Path

from modelgen.api import build
from modelgen.check.checker import Checker
from modelgen.check.read.answers import from_options
from tests.check_helpers import grade

MODEL = "two_mesh_element_states"
FIRST = "R1 q1' + (q1 - q2)/C1 = v"
SECOND = "R2 q2' + q2/C2 + (q2 - q1)/C1 = 0"
LOOPS = "q1 the charge of loop 1 (V1, R1, C1), q2 that of loop 2 (C1, R2, C2)"
EQUIVALENT = "correct: equivalent to the model's equations, written in q1, q2"


def results(*odes: str) -> list[tuple[str, str]]:
    return [(r.verdict, r.message) for r in grade(MODEL, ode=list(odes)).results]


def test_the_mesh_equations_are_right() -> None:
    assert results(FIRST, SECOND) == [
        ("correct", f"{EQUIVALENT} (with {LOOPS})"),
        ("correct", f"{EQUIVALENT} (with {LOOPS})"),
    ]


def test_the_meshes_numbered_the_other_way() -> None:
    swapped = ("R1 q2' + (q2 - q1)/C1 = v", "R2 q1' + q1/C2 + (q1 - q2)/C1 = 0")
    said = "q1 the charge of loop 2 (C1, R2, C2), q2 that of loop 1 (V1, R1, C1)"
    assert results(*swapped) == [
        ("correct", f"{EQUIVALENT} (with {said})"),
        ("correct", f"{EQUIVALENT} (with {said})"),
    ]


def test_a_mesh_charge_in_the_opposite_direction() -> None:
    reversed_ = ("R1 q1' + (q1 + q2)/C1 = v", "R2 q2' + q2/C2 + (q2 + q1)/C1 = 0")
    said = (
        "q1 the charge of loop 1 (V1, R1, C1), q2 that of loop 2 (C1, R2, C2) in the opposite "
        "direction"
    )
    assert results(*reversed_) == [
        ("correct", f"{EQUIVALENT} (with {said})"),
        ("correct", f"{EQUIVALENT} (with {said})"),
    ]


def test_a_sign_error_in_one_mesh() -> None:
    graded = grade(MODEL, ode=[FIRST, "R2 q2' + q2/C2 + (q2 + q1)/C1 = 0"]).results
    assert (graded[0].verdict, graded[0].message) == (
        "correct",
        "correct: it holds on the model's solutions (Kirchhoff's voltage law around the "
        f"meshes, in q1, q2; with {LOOPS})",
    )
    assert graded[1].verdict == "wrong"
    assert [(f.kind, f.message) for f in graded[1].faults] == [
        ("read_as", f"read with {LOOPS}"),
        ("sign_error", "sign error on the capacitor C1 (C1) term: q1/C1 should be -q1/C1"),
    ]


def test_one_mesh_alone_lacks_the_other() -> None:
    graded = grade(MODEL, ode=[FIRST]).results
    assert [(r.verdict, r.message) for r in graded] == [
        (
            "correct",
            "correct: it holds on the model's solutions (Kirchhoff's voltage law around the "
            f"meshes, in q1, q2; with {LOOPS})",
        ),
        (
            "wrong",
            "an equation is missing: the model has 2 independent equations in q1, q2; yours have 1",
        ),
    ]


def test_mesh_charges_mixed_with_the_capacitor_voltages_are_undecided() -> None:
    message = (
        "undecided: your equations mix variables of two descriptions; write them in v_C1, v_C2"
    )
    assert results(FIRST, SECOND, "C2 v_C2' = q2'") == [("undecided", message)] * 3


def test_latex_mesh_equations() -> None:
    graded = grade(
        MODEL,
        latex=True,
        ode=[
            r"R_1 \dot q_1 + (q_1 - q_2)/C_1 = v",
            r"R_2 \dot q_2 + q_2/C_2 + (q_2 - q_1)/C_1 = 0",
        ],
    ).results
    shown = (
        "correct: equivalent to the model's equations, written in $q_{1}$, $q_{2}$ (with "
        "$q_{1}$ the charge of loop 1 (V1, R1, C1), $q_{2}$ that of loop 2 (C1, R2, C2))"
    )
    assert [(r.verdict, r.message) for r in graded] == [("correct", shown)] * 2


# Found by a trial on a textbook circuit: its meshes (V, R1, L and L, R2, C) are not the loops
# modelgen picks (V1, R1, L1 and V1, R1, R2, C1), and its first loop is written in its current
# i1 = q1' (q1 never enters): the student's q1 is modelgen's two loops together.
TWO_LOOP = """name: two_loop_rlc
description: source, R1 and L in loop 1; L, R2 and C in loop 2
domain: electrical
variables: element
parameters: {R1: {description: r1}, R2: {description: r2}, L: {description: l}, C: {description: c}}
inputs: {V: {description: source}}
elements:
  - {type: voltage_source, name: V1, value: V, between: [a, ground]}
  - {type: resistor, name: R1, R: R1, between: [a, b]}
  - {type: inductor, name: L1, L: L, between: [b, ground]}
  - {type: resistor, name: R2, R: R2, between: [b, c]}
  - {type: capacitor, name: C1, C: C, between: [c, ground]}
outputs: {y: {value: v_C1, description: capacitor voltage}}
"""
MIXED = (
    "q1 the charge of loop 1 (V1, R1, L1) plus that of loop 2 (V1, R1, R2, C1), q2 that of "
    "loop 2 (V1, R1, R2, C1)"
)


@functools.cache
def two_loop() -> Checker:
    path = Path(tempfile.mkdtemp()) / "two_loop.yaml"
    path.write_text(TWO_LOOP, encoding="utf-8")
    return Checker(build(str(path)))


def test_meshes_that_are_a_combination_of_modelgens_loops() -> None:
    odes = ["R1 q1' + L (q1'' - q2'') = V", "L (q2'' - q1'') + R2 q2' + q2/C = 0"]
    graded = two_loop().check(from_options({"ode": odes}, False)).results
    message = (
        "correct: Kirchhoff's laws in q1, q2 (order 3); not every combination of q1, q2 is "
        "dynamic, so the minimal order is 2: modelgen writes the model in v_C1, i_L1 (with "
        f"{MIXED})"
    )
    assert [(r.verdict, r.message) for r in graded] == [("correct", message)] * 2


def test_a_sign_error_is_diagnosed_in_the_students_meshes() -> None:
    odes = ["R1 q1' + L (q1'' + q2'') = V", "L (q2'' - q1'') + R2 q2' + q2/C = 0"]
    graded = two_loop().check(from_options({"ode": odes}, False)).results
    assert graded[0].verdict == "wrong"
    assert [(f.kind, f.message) for f in graded[0].faults] == [
        ("read_as", f"read with {MIXED}"),
        ("sign_error", "sign error on the q2'' term: L q2'' should be -L q2''"),
    ]
    assert (graded[1].verdict, graded[1].message) == (
        "correct",
        "correct: it holds on the model's solutions (Kirchhoff's voltage law around the "
        f"meshes, in q1, q2; with {MIXED})",
    )
