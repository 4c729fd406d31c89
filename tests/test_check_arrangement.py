"""Issue 16, item 4 (the arrangement part): row swaps, column swaps, transposes, B and E mixed
up, a missing or an extra column are named as such."""

from __future__ import annotations

from tests.check_helpers import grade

MSD = "mass_spring_damper"


def verdicts(**answers: object) -> list[tuple[str, str, str]]:
    return [(r.label, r.verdict, r.message) for r in grade(MSD, **answers).results]


def test_rows_swapped() -> None:
    assert verdicts(A="[[-k/m, -b/m], [0, 1]]") == [("A", "wrong", "A: rows 1 and 2 are swapped")]


def test_columns_swapped_and_transposed() -> None:
    assert verdicts(C="[[0, 1]]") == [("C", "wrong", "C: columns 1 and 2 are swapped")]
    assert verdicts(A="[[0, -k/m], [1, -b/m]]") == [
        ("A", "wrong", "A is transposed: its rows are the model's columns")
    ]


def test_b_and_e_mixed_up() -> None:
    assert verdicts(B="[[0, 0], [1/m, 1/m]]") == [
        ("B", "wrong", "B holds E's column too: the disturbance terms go in E")
    ]
    assert verdicts(E="[[0], [1/m]]", B="[[0], [1/m]]")[0][1] == "correct"


def test_extra_and_missing_columns() -> None:
    assert verdicts(B="[[0, 1/m], [1/m, 0]]") == [
        ("B", "wrong", "B has an extra column 2 (u = [u], so it must be 2x1)")
    ]
    assert verdicts(D="[[0, 0]]") == [
        ("D", "wrong", "D holds F's column too: the disturbance terms go in F")
    ]
