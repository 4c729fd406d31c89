"""Found by trying check as a student would on a textbook system outside models/ (Nise's two
masses with a damper between them): a term two elements share is named by the element its
coefficient belongs to, and states of the student's own that fit only an exotic scaling
(w = (M2/M1) x: a 1/M1 written for 1/M2) are wrong, not "correct for a different state choice"."""

from __future__ import annotations

import functools
import tempfile
from pathlib import Path

from modelgen.api import build
from modelgen.check.checker import Checker
from modelgen.check.read.answers import from_options

SPEC = """name: nise_two_mass
description: two masses, springs and dampers; a force on M2
domain: translational
parameters:
  M1: {description: mass 1}
  M2: {description: mass 2}
  K1: {description: wall spring}
  K2: {description: coupling spring}
  fv1: {description: wall damper}
  fv2: {description: coupling damper}
  fv3: {description: floor friction of M2}
inputs: {f: {description: force on M2}}
coordinates:
  x1: {description: position of M1, positive: right, inertia: M1}
  x2: {description: position of M2, positive: right, inertia: M2}
elements:
  - {type: spring, k: K1, between: [x1, ground], label: wall spring}
  - {type: damper, b: fv1, between: [x1, ground], label: wall damper}
  - {type: spring, k: K2, between: [x1, x2], label: coupling spring}
  - {type: damper, b: fv2, between: [x1, x2], label: coupling damper}
  - {type: damper, b: fv3, between: [x2, ground], label: floor friction}
  - {type: force, value: f, on: x2, label: applied force}
outputs: {y: x2}
"""
FIRST = "M1 x1'' + fv1 x1' + fv2 (x1' - x2') + K1 x1 + K2 (x1 - x2) = 0"
OPPOSES = "(the damping force opposes the velocity)"


@functools.cache
def checker() -> Checker:
    path = Path(tempfile.mkdtemp()) / "two_mass.yaml"
    path.write_text(SPEC, encoding="utf-8")
    return Checker(build(str(path)))


def results(**answers: object) -> list[tuple[str, str]]:
    graded = checker().check(from_options(answers, False))  # type: ignore[arg-type]
    return [(r.verdict, r.message) for r in graded.results]


def test_a_shared_monomial_is_named_by_its_coefficients_element() -> None:
    second = "M2 x2'' + (fv2 + fv3) x2' + K2 x2 + fv2 x1' - K2 x1 = f"
    assert results(ode=[FIRST, second]) == [
        ("correct", "correct: matches the model's equation"),
        (
            "wrong",
            "sign error on the coupling damper term: fv2 x1' on the left-hand side should be "
            f"-fv2 x1' {OPPOSES}",
        ),
    ]
    assert results(ode=[FIRST.replace("(x1' - x2')", "(x1' + x2')")])[0] == (
        "wrong",
        "sign error on the coupling damper term: fv2 x2' on the left-hand side should be "
        f"-fv2 x2' {OPPOSES}",
    )


def test_own_states_right_only_for_an_exotic_scaling_are_wrong() -> None:
    states = [
        "w1' = w2",
        "w2' = -((K1 + K2)/M1) w1 - ((fv1 + fv2)/M1) w2 + (K2/M1) w3 + (fv2/M1) w4",
        "w3' = w4",
        "w4' = (K2/M2) w1 + (fv2/M2) w2 - (K2/M2) w3 - ((fv2 + fv3)/M2) w4 + f/M1",
    ]
    assert results(state=states) == [
        ("correct", "correct"),
        ("correct", "correct"),
        ("correct", "correct"),
        ("wrong", "wrong coefficient on the input term (f): 1/M1 where 1/M2 is expected"),
    ]
