"""Issue 16, item 4 (the syntax part): inside brackets whitespace separates entries and ';'
rows (MATLAB); [[..], [..]] and bmatrix as before; [a -b] says how it was read."""

from __future__ import annotations

import pytest

from modelgen.errors import ModelgenError
from modelgen.expr.syntax import parse
from tests.check_helpers import grade

MSD = "mass_spring_damper"


def cells(text: str) -> list[list[str]]:
    node = parse(text)
    return [[text[c.start : c.end] for c in row] for row in node.rows]  # type: ignore[attr-defined]


def test_spaces_separate_entries() -> None:
    assert cells("[0 0]") == [["0", "0"]]
    assert cells("[0 1; -k/m -b/m]") == [["0", "1"], ["-k/m", "-b/m"]]
    assert cells("[1, 2; 3, 4]") == [["1", "2"], ["3", "4"]]
    assert cells("[a - b]") == [["a - b"]]
    assert cells("[a-b]") == [["a-b"]]
    assert cells("[sin(w t) 2]") == [["sin(w t)", "2"]]
    assert cells("[[0, 1], [-k/m, -b/m]]") == [["0", "1"], ["-k/m", "-b/m"]]


def test_the_wrong_verdicts_on_spaced_matrices() -> None:
    results = grade(MSD, C="[1 0]", D="[0 0]").results
    assert [(r.label, r.verdict, r.message) for r in results] == [
        ("C", "correct", "correct"),
        ("D", "wrong", "D holds F's column too: the disturbance terms go in F"),
    ]


def test_matlab_matrices() -> None:
    results = grade(MSD, A="[0 1; -k/m -b/m]", B="[0; 1/m]", E="[0; 1/m]").results
    assert [(r.label, r.verdict, r.message) for r in results] == [
        ("A", "correct", "correct"),
        ("B", "correct", "correct"),
        ("E", "correct", "correct"),
    ]


def test_an_ambiguous_sign_says_how_it_was_read() -> None:
    [result] = grade(MSD, C="[1 -1]").results
    assert [f.message for f in result.faults] == [
        "C[1,2]: -1 where 0 is expected",
        "'1 -1' is read as two entries, 1 and -1; write 1 - 1 for a difference",
    ]


def test_error_rows_of_different_lengths() -> None:
    with pytest.raises(ModelgenError) as raised:
        grade(MSD, A="[0 1; -k/m-b/m]")
    assert raised.value.message == "matrix rows have different lengths"


def test_latex_matrices_keep_products() -> None:
    [result] = grade(
        MSD, A=r"\begin{bmatrix} 0 & 1 \\ -\frac{k}{m} & -\frac{b}{m} \end{bmatrix}"
    ).results
    assert result.verdict == "correct"
