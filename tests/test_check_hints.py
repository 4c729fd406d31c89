"""Issue 16, item 5: a state-choice hint only for a different, valid, simple choice; never
for the spec's own states, never when the homework fixed the states."""

from __future__ import annotations

from pathlib import Path

from modelgen.api import build
from modelgen.check.checker import Checker
from modelgen.check.read.answers import from_options
from tests.check_helpers import grade
from tests.conftest import model_path

MSD = "mass_spring_damper"


def verdicts(answers: dict[str, object], name: str = MSD) -> list[tuple[str, str, str]]:
    return [(r.label, r.verdict, r.message) for r in grade(name, **answers).results]


def test_no_hint_for_a_forgotten_one_over_m() -> None:
    # z = m x leaves A as it is: only B differs, which is the mistake, not a choice of states.
    assert verdicts({"A": "[[0, 1], [-k/m, -b/m]]", "B": "[[0], [1]]"}) == [
        ("A", "correct", "correct"),
        ("B", "wrong", "B[2,1]: 1 where 1/m is expected"),
    ]


def test_no_hint_for_states_a_first_course_does_not_use() -> None:
    assert verdicts({"A": "[[-b/m, 1], [-k/m, 0]]", "B": "[[1/m], [0]]"}) == [
        ("A", "wrong", "A[1,1]: -b/m where 0 is expected; A[2,2]: 0 where -b/m is expected"),
        ("B", "wrong", "B: rows 1 and 2 are swapped"),
    ]


def test_hint_for_a_simple_other_choice() -> None:
    hint = "it would be right for the states x1 = q, x2 = m q'"
    assert verdicts({"A": "[[0, 1/m], [-k, -b/m]]", "B": "[[0], [1]]"}) == [
        (
            "A",
            "wrong",
            f"A[1,2]: 1/m where 1 is expected; A[2,1]: -k where -k/m is expected; {hint}",
        ),
        ("B", "wrong", f"B[2,1]: 1 where 1/m is expected; {hint}"),
    ]


def test_states_fixed_flag_gives_no_hint() -> None:
    assert verdicts({"states": "fixed", "A": "[[0, 1/m], [-k, -b/m]]", "B": "[[0], [1]]"}) == [
        ("A", "wrong", "A[1,2]: 1/m where 1 is expected; A[2,1]: -k where -k/m is expected"),
        ("B", "wrong", "B[2,1]: 1 where 1/m is expected"),
    ]
    assert verdicts({"states": "fixed", "A": "[[0, 1], [-k/m, -b/m]]"}) == [
        ("A", "correct", "correct"),
    ]


def test_spec_fixes_the_states(tmp_path: Path) -> None:
    text = Path(model_path(MSD)).read_text(encoding="utf-8")
    spec = tmp_path / "msd.yaml"
    spec.write_text(text + "check: {states: fixed}\n", encoding="utf-8")
    answers = from_options(
        {"states": "x1 = q, x2 = m*q'", "A": "[[0, 1/m], [-k, -b/m]]", "B": "[[0], [1]]"}
    )
    results = Checker(build(str(spec))).check(answers).results
    fixed = "this homework fixes the states: use x1 = q, x2 = q'"
    assert [(r.label, r.verdict, r.message) for r in results] == [
        ("state definitions", "wrong", fixed),
        ("A", "wrong", fixed),
        ("B", "wrong", fixed),
    ]
    assert {f.kind for r in results for f in r.faults} == {"fixed_states"}
