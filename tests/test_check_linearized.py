"""Issue 16, item 8: linearizations at an operating point (--at, or an answers file's
linearized: {at: ..., A: ...}), the constant forcing K, and affine state shifts."""

from __future__ import annotations

from pathlib import Path

import pytest

from modelgen.check.read.answers import read_answers
from modelgen.errors import ModelgenError
from tests.check_helpers import checker, grade, invalid

AT_ZERO = "linearized at θ = 0, θ' = 0, u = 0"


def verdicts(name: str, **answers: object) -> list[tuple[str, str, str]]:
    return [(r.label, r.verdict, r.message) for r in grade(name, **answers).results]


def test_linearization_from_flags() -> None:
    assert verdicts("pendulum", at="theta=0", A="[[0, 1], [-m*g*l/J, -b/J]]", B="[0, 1/J]") == [
        ("A", "correct", f"correct ({AT_ZERO})"),
        ("B", "correct", f"correct (read as a column) ({AT_ZERO})"),
    ]
    assert verdicts("pendulum", at="theta=pi", A="[[0, 1], [-m*g*l/J, -b/J]]") == [
        (
            "A",
            "wrong",
            "compared with the linearization at the equilibrium θ = π, θ' = 0, u = 0; "
            "sign error in A[2,1]: -m g l/J where m g l/J is expected",
        ),
    ]


def test_linearization_in_an_answers_file(tmp_path: Path) -> None:
    answers = tmp_path / "answers.yaml"
    answers.write_text(
        "linearized:\n  at: {theta: 0}\n  A: [[0, 1], [-m*g*l/J, -b/J]]\n  B: [0, 1/J]\n",
        encoding="utf-8",
    )
    results = checker("pendulum").check(read_answers(str(answers))).results
    assert [(r.label, r.verdict) for r in results] == [("A", "correct"), ("B", "correct")]


def test_error_linearization_needs_a_point(tmp_path: Path) -> None:
    answers = tmp_path / "answers.yaml"
    answers.write_text("linearized:\n  A: [[0, 1], [0, 0]]\n  Q: 1\n", encoding="utf-8")
    # Graded per item: the unreadable 'linearized' is that item's error (its first).
    read = read_answers(str(answers))
    assert [u.error for u in read.unreadable] == [
        f"{answers}:2:3: error: 'linearized' needs 'at', the operating point",
    ]


def test_error_unknown_name_in_the_point() -> None:
    with pytest.raises(ModelgenError) as raised:
        invalid(grade("pendulum", at="thet=0", A="[[0, 1], [0, 0]]"))
    assert raised.value.message == (
        "unknown name 'thet'; did you mean 'theta'?; --at takes one of theta, theta', u, x1, x2"
    )


def test_constant_forcing_and_a_shifted_state() -> None:
    assert verdicts("hanging_mass", K="[0, -g]") == [("K", "correct", "correct (read as a column)")]
    assert verdicts("hanging_mass", K="[0, 0]") == [
        ("K", "wrong", "K[2,1]: 0 where -g is expected")
    ]
    # x1 = z + m g/k, the deviation from the static equilibrium: no constant forcing is left.
    shifted = verdicts(
        "hanging_mass", states="x1 = z + m*g/k, x2 = z'", A="[[0, 1], [-k/m, -b/m]]", K="[0, 0]"
    )
    assert shifted[1:] == [
        ("A", "different_states", "correct for your states"),
        ("K", "different_states", "correct for your states (read as a column)"),
    ]
