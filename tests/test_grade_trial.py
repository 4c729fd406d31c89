"""An instructor's homework on four systems that are not bundled models (tests/grade_trial/: a
quarter-car on a road profile, a series RLC circuit in its capacitor voltage and inductor
current, a geared motor shaft, a tank with a laminar outlet), graded for a class of 29: right
answers in many equivalent forms, the typical mistakes, and files that cannot be read. Every
gradebook row below was checked by hand against the answers."""

from __future__ import annotations

import csv
import hashlib
import io
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import ROOT

TRIAL = ROOT / "tests" / "grade_trial"
# Files that cannot be read, written here (not committed): each must give one located line.
BAD_FILES = {
    "mo_diallo.yaml": b"",
    "ned_hale.yaml": b"student: Ned Hale\nid: nhale\np1:\n  ode: [\"M*z_b'' = 0\",\n  order: 4\n",
    "oliver_nagy.yaml": "student: Olivér Nagy\nid: onagy\np4: {order: 1}\n".encode("latin-1"),
    "bo_yang.yaml": b"- p1\n- p2\n",
}
BAD_LINES = [
    "submissions/bo_yang.yaml:1:1: error: an answers file is a mapping (hw1: ..., or ode: ...),"
    " not a list",
    "submissions/mo_diallo.yaml:1:1: error: the answers file is empty",
    "submissions/ned_hale.yaml:6:1: error: invalid YAML: did not find expected ',' or ']'",
    "submissions/oliver_nagy.yaml:1:14: error: invalid UTF-8 (byte 0xe9); save the file as UTF-8",
]
REPORTS = ("canvas=out/canvas.csv", "moodle=out/moodle.csv", "json=out/report.json")

# Per student: the SIS Login ID, then the points of p1..p4's items (ode, order, classification,
# state, A, B, C, D each) and the total. A blank cell: a file that could not be graded.
ROWS = {
    "Ada Park": "apark|4,1,1,4,2,1,1,1|2,1,1,2,1,1,1,1|3,1,1,2,2,1,1,1|2,1,1,1,1,1,1,1|46",
    # scaled, rearranged, MATLAB matrices, words for the order
    "Ben Okafor": "bokafor|4,1,1,4,2,1,1,1|2,1,1,2,1,1,1,1|3,1,1,2,2,1,1,1|2,1,1,1,1,1,1,1|46",
    "bo_yang": "|,,,,,,,|,,,,,,,|,,,,,,,|,,,,,,,|",
    # LaTeX: \ddot, \frac{d}{dt}, bmatrix and pmatrix, \tag, \boxed, $...$ and \[ \]
    "Chen Wei": "cwei|4,1,1,4,2,1,1,1|2,1,1,2,1,1,1,1|3,1,1,2,2,1,1,1|2,1,1,1,1,1,1,1|46",
    # 'odes:' misspelt: the ode is missing, with the note
    "Cy Ames": "cames|0,0,0,0,0,0,0,0|0,0,0,0,0,0,0,0|0,0,0,0,0,0,0,0|0,1,0,0,0,0,0,0|1",
    # Leibniz notation, plain and LaTeX; bare vectors for B and C
    "Dara Nguyen": "dnguyen|4,1,1,4,2,1,1,1|2,1,1,2,1,1,1,1|3,1,1,2,2,1,1,1|2,1,1,1,1,1,1,1|46",
    # C measuring another state, D = 1, C without the gear ratio
    "Dee Fox": "dfox|0,0,0,0,0,0,0,0|0,0,0,0,0,0,0,0|0,0,0,0,0,0,0,0|0,0,0,0,0,0,0,0|0",
    # other states: free in p1, p2, p4 (full credit); fixed in p3, where they are not used
    "Eli Santos": (
        "esantos|4,1,1,4,2,1,1,1|2,1,1,2,1,1,1,1|3,1,1,1.5,2,0,0,1|2,1,1,1,1,1,1,1|43.5"
    ),
    # spring and resistor signs: sign_error keeps 0.5
    "Fay Adams": "fadams|3,1,1,3.5,1,1,1,1|1.5,1,1,0,0,0,0,0|0,0,0,0,0,0,0,0|1,1,1,0.5,0.5,1,1,1|23",
    # missing damper, tyre input, resistor, bearing and outlet terms: missing_term keeps 0.25
    "Gus Lind": (
        "glind|2.5,1,1,3.25,0,0,0,0|1.25,0,0,1.25,0,0,0,0|0.75,0,0,0,0,0,0,0|0.5,1,1,0,0,0,0,0|13.5"
    ),
    # c(t) and R(t) for constants: time_dependence keeps 0.5; classifications wrong
    "Hana Mori": "hmori|2,1,0,0,0,0,0,0|1.5,0,0,0,0,0,0,0|0,0,0,0,0,0,0,0|2,0,1,0,0,0,0,0|7.5",
    # orders 2, 1, 2 and 0 for 4, 2, 2 and 1
    "Ivan Petrov": "ipetrov|0,0,1,0,0,0,0,0|0,0,1,0,0,0,0,0|0,1,1,0,0,0,0,0|0,0,1,0,0,0,0,0|5",
    # A's rows swapped (swapped keeps 0.5 in p2's A only), B permuted, A transposed
    "Jo Kim": "jkim|0,0,0,0,0,0,0,0|0,0,0,0,0.5,0,0,0|0,0,0,0,0,0,0,0|0,0,0,0,0,0,0,0|0.5",
    # matrices of the wrong shape
    "Kai Berg": "kberg|0,0,0,0,0,0,0,0|0,0,0,0,0,0,0,0|0,0,0,0,0,0,0,0|0,0,0,0,0,0,0,0|0",
    # typos: unknown names, an unmatched ')', an unclosed matrix; ** is read as a power
    "Lea Roux": "lroux|0,1,1,0,0,0,0,0|1,1,0,2,0,0,0,0|3,1,0,0,0,0,0,0|0,1,0,0,0,0,0,0|11",
    "mo_diallo": "|,,,,,,,|,,,,,,,|,,,,,,,|,,,,,,,|",
    "ned_hale": "|,,,,,,,|,,,,,,,|,,,,,,,|,,,,,,,|",
    "oliver_nagy": "|,,,,,,,|,,,,,,,|,,,,,,,|,,,,,,,|",
    # the same id twice (a resubmission): both rows kept, and a note says so
    "Pat Quinn": "pquinn|0,0,0,0,0,0,0,0|0,0,0,0,0,0,0,0|0,0,0,0,0,0,0,0|2,1,0,0,0,0,0,0|3",
    "Pat Quinn ": "pquinn|0,0,0,0,0,0,0,0|0,0,0,0,0,0,0,0|0,0,0,0,0,0,0,0|2,1,1,0,0,0,0,0|4",
    # an answer to p5, which the assignment does not have
    "Quinn Ross": "qross|0,0,0,0,0,0,0,0|0,0,0,0,0,0,0,0|0,0,0,0,0,0,0,0|2,1,1,0,0,0,0,0|4",
    # a folder, a file per problem: p3.yaml empty, p5.yaml no problem
    "Rosa Diaz": "rdiaz|4,1,1,0,0,0,0,0|2,1,0,0,0,0,0,0|,,,,,,,|0,0,0,0,0,0,0,0|9",
    # the gear ratio forgotten: wrong_coefficient keeps 0.5
    "Sam Cole": "scole|0,0,0,0,0,0,0,0|0,0,0,0,0,0,0,0|1.5,1,1,1.5,0,0,0,1|0,0,0,0,0,0,0,0|6",
    # R for 1/R: a wrong coefficient of the wrong units keeps nothing
    "Tess Wong": "twong|0,0,0,0,0,0,0,0|0,0,0,0,0,0,0,0|0,0,0,0,0,0,0,0|0,1,1,0,0,1,0,1|4",
    # the ODE in the load angle (the coordinate the gear eliminates)
    "Vic Tran": "vtran|0,0,0,0,0,0,0,0|0,0,0,0,0,0,0,0|3,1,1,0,0,0,0,0|0,0,0,0,0,0,0,0|5",
    # orders and classifications in words ("4th", "The system is linear and time invariant.")
    "Wen Li": "wli|0,1,1,0,0,0,1,1|0,1,1,0,0,0,0,0|0,0,1,0,0,0,0,0|0,1,1,0,0,0,0,0|9",
    # nonsense: wrong words, an order of 2.5 or -2, empty answers
    "Xan Bell": "xbell|0,0,0,0,0,0,0,0|0,0,0,0,0,0,0,0|0,0,0,0,0,0,0,0|0,0,0,0,0,0,0,0|0",
    "Yara Haddad": "yhaddad|0,0,0,0,0,0,0,0|0,0,0,0,0,0,0,0|3,0,0,0,0,0,0,0|2,0,0,0,0,0,0,0|5",
    # no student: and no id:; each answer given twice, graded once
    "zed": "|0,0,0,0,0,0,0,0|0,0,0,0,0,0,0,0|0,0,0,0,0,0,0,0|2,0,0,1,0,0,0,0|3",
}


def _digests(folder: Path) -> dict[str, str]:
    return {
        str(p.relative_to(folder)): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(folder.rglob("*"))
        if p.is_file()
    }


def _copy_class(target: Path) -> Path:
    shutil.copytree(TRIAL, target)
    for name, data in BAD_FILES.items():
        (target / "submissions" / name).write_bytes(data)
    (target / "out").mkdir()
    return target


@pytest.fixture(scope="module")
def graded(tmp_path_factory) -> dict:
    """The class graded once, as the CLI does it, from inside the homework's folder."""
    from typer.testing import CliRunner

    from modelgen.cli import app

    folder = _copy_class(tmp_path_factory.mktemp("trial") / "hw")
    before = _digests(folder)
    cwd = os.getcwd()
    os.chdir(folder)
    try:
        args = ["grade", "assignment.yaml", "submissions", "-j", "2"]
        for report in REPORTS:
            args += ["--report", report]
        result = CliRunner().invoke(app, args, catch_exceptions=False)
    finally:
        os.chdir(cwd)
    return {
        "result": result,
        "folder": folder,
        "before": before,
        "canvas": (folder / "out" / "canvas.csv").read_text(encoding="utf-8"),
        "moodle": (folder / "out" / "moodle.csv").read_text(encoding="utf-8"),
        "json": json.loads((folder / "out" / "report.json").read_text(encoding="utf-8")),
    }


def _row(expected: str, name: str) -> list[str]:
    login, *problems, total = expected.split("|")
    return [name.strip(), "", "", login, "", *",".join(problems).split(","), total]


def test_the_canvas_gradebook_holds_every_row_as_checked_by_hand(graded) -> None:
    rows = list(csv.reader(io.StringIO(graded["canvas"])))
    items = ("ode", "order", "classification", "state", "A", "B", "C", "D")
    assert rows[0] == [
        "Student",
        "ID",
        "SIS User ID",
        "SIS Login ID",
        "Section",
        *(f"{p} {i}" for p in ("p1", "p2", "p3", "p4") for i in items),
        "Homework 5 (auto-graded total)",
    ]
    assert rows[1] == [
        "    Points Possible",
        "",
        "",
        "",
        "",
        *_row("|4,1,1,4,2,1,1,1|2,1,1,2,1,1,1,1|3,1,1,2,2,1,1,1|2,1,1,1,1,1,1,1|46", "")[5:],
    ]
    assert rows[2:] == [_row(cells, name) for name, cells in ROWS.items()]
    assert graded["result"].exit_code == 1


def test_partial_credit_adds_up(graded) -> None:
    for student in graded["json"]["students"]:
        earned = [i["earned"] or 0.0 for i in student["items"]]
        assert round(sum(earned), 4) == student["earned"], student["student"]
        for item in student["items"]:
            assert 0 <= (item["earned"] or 0.0) <= item["points"]
            if item["status"] == "correct":
                assert item["earned"] == item["points"]


def test_moodle_leaves_out_the_rows_it_cannot_match(graded) -> None:
    rows = list(csv.reader(io.StringIO(graded["moodle"])))
    assert rows[0][:2] == ["Full name", "ID number"] and rows[0][-1] == "Feedback"
    # Moodle's import stops at an identifier it cannot find, and gives a blank one the user of
    # the row before: the rows without an id are not in the file.
    assert [(r[0], r[1]) for r in rows[1:]] == [
        (name.strip(), cells.split("|")[0]) for name, cells in ROWS.items() if cells[0] != "|"
    ]
    feedback = {r[0]: r[-1] for r in rows[1:]}
    assert feedback["Ada Park"] == "all correct"
    assert feedback["Rosa Diaz"] == (
        "p1 state: missing | p1 A: missing | p1 B: missing | p1 C: missing | p1 D: missing | "
        "p2 classification: missing | p2 state: missing | p2 A: missing | p2 B: missing | "
        "p2 C: missing | p2 D: missing | p3: not graded (submissions/rosa_diaz/p3.yaml:1:1: "
        "error: the answers file is empty) | p4: not answered"
    )
    assert feedback["Ivan Petrov"] == (
        "p1 ode: missing | p1 order: wrong (the model is of order 4, not 2: highest derivatives "
        "z_b'', z_w'': 4 first-order states, 4 initial conditions (z_b(0), z_b'(0), z_w(0), "
        "z_w'(0))) | p1 state: missing | p1 A: missing | p1 B: missing | p1 C: missing | "
        "p1 D: missing | p2 ode: missing | p2 order: wrong (the model is of order 2, not 1: "
        "highest derivatives v_C', i_L': 2 first-order states, 2 initial conditions (v_C(0), "
        "i_L(0))) | p2 state: missing | p2 A: missing | p2 B: missing | p2 C: missing | "
        "p2 D: missing | p3 ode: missing | p3 state: missing | p3 A: missing | p3 B: missing | "
        "p3 C: missing | p3 D: missing | p4 ode: missing | p4 order: wrong (the model is of "
        "order 1, not 0: the highest derivative is h_T1': first order, 1 initial condition "
        "(h_T1(0))) | p4 state: missing | p4 A: missing | p4 B: missing | p4 C: missing | "
        "p4 D: missing"
    )


def _faults(graded: dict, student: str, problem: str, item: str) -> list[str]:
    found = next(s for s in graded["json"]["students"] if s["student"] == student)
    own = next(i for i in found["items"] if i["problem"] == problem and i["item"] == item)
    return [f["message"] for r in own["results"] for f in r["faults"]]


@pytest.mark.parametrize(
    "student, problem, item, messages",
    [
        (
            "Fay Adams",
            "p1",
            "ode",
            [
                "sign error on the suspension spring term: -k z_b on the left-hand side should "
                "be k z_b (the spring force opposes the displacement)",
                "sign error on the suspension spring term: k z_w on the left-hand side should "
                "be -k z_w (the spring force opposes the displacement)",
            ],
        ),
        ("Fay Adams", "p4", "A", ["sign error in A[1,1]: 1/(A R) where -1/(A R) is expected"]),
        (
            "Gus Lind",
            "p1",
            "ode",
            [
                "the suspension damper term -c z_b' is missing",
                "the suspension damper term c z_w' is missing",
            ],
        ),
        ("Gus Lind", "p1", "state", ["the tyre term (k_t/m) r is missing"]),
        ("Gus Lind", "p3", "ode", ["the motor bearing term B_m θ_m' is missing"]),
        ("Gus Lind", "p1", "B", ["B[4,1]: 0 where k_t/m is expected"]),
        (
            "Hana Mori",
            "p1",
            "ode",
            ["c is constant in this model; c(t) makes the equation time-varying"] * 2,
        ),
        (
            "Hana Mori",
            "p2",
            "classification",
            [
                "the model is linear, not nonlinear: every term is linear in v_C, v_C', i_L, "
                "i_L', v_s"
            ],
        ),
        ("Jo Kim", "p1", "A", ["A: rows 2 and 4 are swapped"]),
        ("Jo Kim", "p1", "B", ["B: rows 2 and 4 are swapped"]),
        ("Jo Kim", "p3", "A", ["A is transposed: its rows are the model's columns"]),
        ("Kai Berg", "p1", "B", ["B has the shape 1x4; it must be 4x1 (a column per input)"]),
        ("Kai Berg", "p2", "A", ["A has an extra column 3 (it must be 2x2)"]),
        ("Dee Fox", "p1", "C", ["C: columns 1 and 3 are swapped"]),
        ("Dee Fox", "p3", "C", ["C[1,1]: N where 1/N is expected"]),
        (
            "Sam Cole",
            "p3",
            "ode",
            [
                "wrong coefficient on the inertia term (θ_m''): J_L θ_m'' where (J_L/N^2) θ_m'' "
                "is expected",
                "wrong coefficient on the term (θ_m): K_L where K_L/N^2 is expected",
            ],
        ),
        ("Sam Cole", "p3", "C", ["C[1,1]: 1 where 1/N is expected"]),
        ("Tess Wong", "p4", "C", ["C[1,1]: 1 where 1/R is expected"]),
    ],
)
def test_each_fault_is_named(graded, student, problem, item, messages) -> None:
    assert _faults(graded, student, problem, item) == messages


def test_unreadable_answers_are_located(graded) -> None:
    lea = next(s for s in graded["json"]["students"] if s["student"] == "Lea Roux")
    invalid = [
        r["message"] for i in lea["items"] for r in i["results"] if r["verdict"] == "invalid"
    ]
    # Its suggestion is a known defect (tests/test_grade_trial_verdicts.py: z_w, not z_b).
    assert invalid[0].startswith("submissions/lea_roux.yaml:5:10: error: unknown name 'z_B';")
    assert invalid[1:] == [
        "submissions/lea_roux.yaml:6:52: error: unknown name 'kt'; did you mean 'k_t'?",
        "submissions/lea_roux.yaml:12:34: error: unmatched ')'",
        "submissions/lea_roux.yaml:17:30: error: expected ']' to close the matrix, found end of "
        "input",
        "submissions/lea_roux.yaml:22:11: error: unknown name 'h': the model's coordinate is "
        "h_T1; its parameters and inputs are A, R, q_in (its states are x1)",
    ]


def test_bad_files_give_one_located_line_each_and_the_class_is_graded(graded) -> None:
    lines = graded["result"].stdout.splitlines()
    assert lines[-9:] == [
        "submissions/rosa_diaz/p5.yaml: not graded: no problem 'p5' in the assignment (its "
        "problems: p1, p2, p3, p4; name each file after its problem)",
        *BAD_LINES,
        "submissions/quinn_ross.yaml:7:1: not graded: no problem 'p5' in the assignment (its "
        "problems: p1, p2, p3, p4)",
        "submissions/rosa_diaz/p3.yaml:1:1: error: the answers file is empty",
        "no id: bo_yang, mo_diallo, ned_hale, oliver_nagy, zed: Canvas matches these rows by "
        "name only, and the Moodle gradebook leaves them out (give each submission an id:)",
        "the id 'pquinn' is given by 2 submissions (pat_quinn, pat_quinn_resubmitted): a "
        "gradebook holds one row per student and its import keeps only one of them; remove the "
        "others",
    ]
    assert lines[-10] == "29 students; mean score 25.6 % of the points possible; 4 all right"


def test_no_input_is_written(graded) -> None:
    after = _digests(graded["folder"])
    assert {k: v for k, v in after.items() if not k.startswith("out/")} == graded["before"]


def test_a_file_error_is_said_once_in_the_feedback(run, tmp_path) -> None:
    folder = _copy_class(tmp_path / "hw")
    cwd = os.getcwd()
    os.chdir(folder)
    try:
        result = run(
            "grade",
            "assignment.yaml",
            "submissions/mo_diallo.yaml",
            "--submission",
            "-f",
            "feedback",
        )
    finally:
        os.chdir(cwd)
    assert result.exit_code == 1
    lines = result.stdout.splitlines()
    assert lines[:6] == [
        "Homework 5: mo_diallo",
        "0 of 46 points checked automatically.",
        "",
        "Notes:",
        "  - submissions/mo_diallo.yaml:1:1: error: the answers file is empty",
        "",
    ]
    assert lines[7:9] == [
        "  ode: – / 4 points (not graded)",
        "    Not graded (see the note above).",
    ]
    assert result.stdout.count("the answers file is empty") == 1


@pytest.mark.slow
def test_byte_identical_across_runs_jobs_and_hash_seeds(tmp_path) -> None:
    folder = _copy_class(tmp_path / "hw")
    outputs = []
    for seed, jobs in (("0", "1"), ("1", "2"), ("4242", "2")):
        out = folder / "out"
        shutil.rmtree(out)
        out.mkdir()
        env = {**os.environ, "PYTHONHASHSEED": seed}
        args = [
            "grade",
            "assignment.yaml",
            "submissions",
            "-j",
            jobs,
            "--report",
            "markdown=out/md",
        ]
        for report in REPORTS:
            args += ["--report", report]
        done = subprocess.run(
            [sys.executable, "-m", "modelgen", *args],
            cwd=folder,
            env=env,
            capture_output=True,
            check=False,
        )
        assert done.returncode == 1, done.stderr
        outputs.append((done.stdout, done.stderr, _digests(out)))
    assert outputs[0] == outputs[1] == outputs[2]


def _in(folder: Path, run, *args: str):  # type: ignore[no-untyped-def]
    cwd = os.getcwd()
    os.chdir(folder)
    try:
        return run("grade", "assignment.yaml", *args)
    finally:
        os.chdir(cwd)


def test_a_gradebook_on_standard_output_says_what_an_lms_cannot_match(run, tmp_path) -> None:
    folder = _copy_class(tmp_path / "hw")
    for name in os.listdir(folder / "submissions"):
        if name not in ("zed.yaml", "pat_quinn.yaml", "pat_quinn_resubmitted.yaml"):
            path = folder / "submissions" / name
            shutil.rmtree(path) if path.is_dir() else path.unlink()
    result = _in(folder, run, "submissions", "-f", "moodle", "-j", "1")
    assert result.exit_code == 1
    assert [r[:2] for r in csv.reader(io.StringIO(result.stdout))] == [
        ["Full name", "ID number"],
        ["Pat Quinn", "pquinn"],
        ["Pat Quinn", "pquinn"],
    ]
    assert result.stderr.splitlines() == [
        "note: no id: zed: Canvas matches these rows by name only, and the Moodle gradebook "
        "leaves them out (give each submission an id:)",
        "note: the id 'pquinn' is given by 2 submissions (pat_quinn, pat_quinn_resubmitted): a "
        "gradebook holds one row per student and its import keeps only one of them; remove the "
        "others",
    ]


def test_no_submissions_is_an_error_without_an_empty_table(run, tmp_path) -> None:
    folder = _copy_class(tmp_path / "hw")
    (folder / "none").mkdir()
    result = _in(folder, run, "none")
    assert (result.exit_code, result.stdout) == (2, "")
    assert result.stderr == "none: error: no submissions (*.yaml files or folders)\n"


def test_a_report_folder_that_cannot_be_made_is_an_error(run, tmp_path) -> None:
    folder = _copy_class(tmp_path / "hw")
    (folder / "out" / "dangling").symlink_to(tmp_path / "nowhere" / "feedback")
    (folder / "one").mkdir()
    shutil.copy(folder / "submissions" / "zed.yaml", folder / "one")
    result = _in(folder, run, "one", "--report", "markdown=out/dangling")
    assert result.exit_code == 2
    assert result.stderr == (
        "--report: error: markdown=out/dangling: cannot make the folder (File exists); give a "
        "folder that can be written\n"
    )


def test_identities_a_gradebook_cannot_use_are_noted_and_formulas_quoted(run, tmp_path) -> None:
    folder = _copy_class(tmp_path / "hw")
    odd = folder / "odd"
    odd.mkdir()
    order = "p4: {order: 1}\n"
    (odd / "a.yaml").write_text('student: "=HYPERLINK(1)"\nid: "+1 555"\n' + order)
    (odd / "b.yaml").write_text("student: [Ann, Lee]\nid: {x: 1}\n" + order)
    (odd / "c.yaml").write_text('student: "Lee, Ann \\"AL\\""\nid: 00123\n' + order)
    (odd / "d.yaml").write_text('student:\nid: ""\n' + order)
    result = _in(folder, run, "odd", "-f", "canvas", "-j", "1")
    assert result.exit_code == 1
    rows = list(csv.reader(io.StringIO(result.stdout)))[2:]
    assert [[*r[:5], r[-1]] for r in rows] == [
        ["'=HYPERLINK(1)", "", "", "'+1 555", "", "1"],
        ["b", "", "", "", "", "1"],
        ['Lee, Ann "AL"', "", "", "00123", "", "1"],
        ["d", "", "", "", "", "1"],
    ]
    assert '\n"Lee, Ann ""AL""",,,00123,,' in result.stdout
    summary = _in(folder, run, "odd", "-j", "1").stdout.splitlines()
    assert summary[-5:] == [
        "odd/b.yaml:1:10: 'student' must be text (a name), not a list; not used",
        "odd/b.yaml:2:5: 'id' must be text (a login, an e-mail or an SIS id), not a mapping; not "
        "used",
        "odd/d.yaml:1:9: 'student' must be text (a name), not empty; not used",
        "odd/d.yaml:2:5: 'id' must be text (a login, an e-mail or an SIS id), not empty; not used",
        "no id: b, d: Canvas matches these rows by name only, and the Moodle gradebook leaves "
        "them out (give each submission an id:)",
    ]


@pytest.mark.parametrize(
    "name, schema",
    [
        ("gradescope", "gradescope_results.schema.json"),
        ("prairielearn", "prairielearn_results.schema.json"),
    ],
)
def test_the_autograder_results_of_the_class_follow_their_schemas(
    run, tmp_path, name: str, schema: str
) -> None:
    jsonschema = pytest.importorskip("jsonschema")
    validator = jsonschema.Draft202012Validator(
        json.loads((ROOT / "tests" / "schemas" / schema).read_text(encoding="utf-8"))
    )
    folder = _copy_class(tmp_path / "hw")
    result = _in(folder, run, "submissions", "-j", "2", "--report", f"{name}=out/{name}")
    assert result.exit_code == 1
    files = sorted((folder / "out" / name).glob("*.json"))
    assert len(files) == 29
    for path in files:
        errors = [e.message for e in validator.iter_errors(json.loads(path.read_text()))]
        assert errors == [], path.name
    mo = json.loads((folder / "out" / name / "mo_diallo.json").read_text())
    if name == "prairielearn":
        assert mo == {
            "gradable": False,
            "message": "Your submission could not be read.",
            "format_errors": ["submissions/mo_diallo.yaml:1:1: error: the answers file is empty"],
        }
    else:
        assert mo["output"] == (
            "mo_diallo: 0 of 46 points checked automatically.\n"
            "submissions/mo_diallo.yaml:1:1: error: the answers file is empty"
        )
        assert {t["output"] for t in mo["tests"]} == {"Not graded (see the note above)."}


def test_thirds_add_up_to_the_total_shown(run, tmp_path) -> None:
    # Two right equations and a wrong third earn 2/3 of each item; the gradebook's cells and
    # its total are in hundredths, and the total is the sum of the cells.
    folder = _copy_class(tmp_path / "hw")
    (folder / "thirds").mkdir()
    (folder / "thirds" / "extra.yaml").write_text(
        "id: extra\np2:\n"
        '  ode: ["C*v_C\' = i_L", "L*i_L\' + R*i_L + v_C = v_s", "v_C = v_s"]\n'
        '  state: ["x1\' = x2/C", "x2\' = (v_s - x1 - R*x2)/L", "x1\' = x2"]\n'
    )
    result = _in(folder, run, "thirds", "-f", "canvas", "-j", "1")
    row = list(csv.reader(io.StringIO(result.stdout)))[2]
    assert row[4 + 9 : 4 + 17] == ["1.33", "0", "0", "1.33", "0", "0", "0", "0"]
    assert row[-1] == "2.66"


def test_what_is_said_of_the_states_goes_with_the_state_items(graded) -> None:
    eli = next(s for s in graded["json"]["students"] if s["student"] == "Eli Santos")
    items = {(i["problem"], i["item"]): i for i in eli["items"]}
    assert items["p3", "state"]["note"] == (
        "the states are fixed by the assignment: your state definitions are not used"
    )
    assert items["p3", "ode"]["note"] == ""
    [definitions, *equations] = items["p1", "state"]["results"]
    assert (definitions["label"], definitions["message"]) == (
        "state definitions",
        "a valid choice of states, different from the spec's (x1 = z_b, x2 = z_b', x3 = z_w, "
        "x4 = z_w')",
    )
    assert [r["verdict"] for r in equations] == ["different_states"] * 4
    assert [r["label"] for r in items["p1", "ode"]["results"]] == ["ode 1", "ode 2"]
