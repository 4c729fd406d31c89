"""`modelgen grade`: assignments, scores, both layouts, exit codes, and robust batches."""

from __future__ import annotations

import csv
import io
import json
import os
import time
from pathlib import Path

import pytest

from modelgen.check import pool
from modelgen.check.assignment import read_assignment
from modelgen.check.checker import Checker
from modelgen.check.homework import Grader, grade_class
from modelgen.errors import ErrorList
from tests.check_helpers import checker
from tests.conftest import ROOT

HOMEWORK = ROOT / "models" / "homework"
RIGHT_HW1 = "J*theta'' + b_theta*theta' + k_theta*theta = tau"

ASSIGNMENT = """\
title: Quiz
partial_credit: {sign_error: 0.5}
problems:
  hw1:
    spec: rotational
    items:
      ode: 4
      order: 1
      initial_conditions: {points: 1, required: false}
      why: {text: "Why?", points: 2}
  hw4:
    spec: hw4_state_form
    fixed_states: true
    items:
      state: {points: 4, partial_credit: {wrong_coefficient: 0.25}}
"""


def write(folder: Path, name: str, text: str) -> Path:
    path = folder / name
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return path


@pytest.fixture
def quiz(tmp_path) -> Path:
    return write(tmp_path, "quiz.yaml", ASSIGNMENT)


def graded(run, assignment: Path, folder: Path, *more: str) -> dict:
    result = run("grade", str(assignment), str(folder), "-f", "json", "-j", "1", *more)
    assert result.exit_code in (0, 1), result.output
    return json.loads(result.stdout)


def items(student: dict) -> dict[str, tuple]:
    return {f"{i['problem']} {i['item']}": (i["earned"], i["status"]) for i in student["items"]}


# ----- the assignment file ------------------------------------------------------------------
def test_error_every_mistake_of_an_assignment_at_once(tmp_path) -> None:
    path = write(
        tmp_path,
        "a.yaml",
        "title: Broken\n"
        "partial_credit: {sign_eror: 0.5}\n"
        "problems:\n"
        "  hw1:\n"
        "    spec: rotationl\n"
        "    items:\n"
        "      odee: 2\n"
        "      order: {points: -1}\n"
        "      ode: {points: 2, partial_credit: {sign_error: 2}}\n"
        "  student:\n"
        "    spec: rotational\n"
        "    items: {ode: 1}\n"
        "  hw2:\n"
        "    spec: rotational\n"
        "    fixed_states: yes please\n"
        "    item: {ode: 1}\n",
    )
    with pytest.raises(ErrorList) as caught:
        read_assignment(str(path))
    assert caught.value.render().splitlines() == [
        f"{path}:2:18: error: unknown fault kind 'sign_eror' in the partial credit; did you "
        "mean 'sign_error'?",
        f"{path}:5:11: error: no spec 'rotationl': neither a file beside the assignment nor a "
        "bundled model; did you mean 'rotational'?",
        f"{path}:7:7: error: unknown item 'odee' in problem 'hw1'; did you mean 'ode'?",
        f"{path}:8:23: error: the points of item 'order' of problem 'hw1' must be 0 or more, "
        "not -1",
        f"{path}:9:53: error: the partial credit for 'sign_error' must be between 0 and 1, not 2",
        f"{path}:10:3: error: a problem cannot be called 'student'",
        f"{path}:14:5: error: problem 'hw2' needs items (ode: 2, order: 1, ...)",
        f"{path}:15:19: error: 'fixed_states' of problem 'hw2' must be true or false, not "
        "'yes please'",
        f"{path}:16:5: error: unknown key 'item' in problem 'hw2'; did you mean 'items'?",
    ]


def test_error_a_bad_assignment_exits_2(run, tmp_path) -> None:
    path = write(tmp_path, "a.yaml", "problems: {hw1: {spec: rotational}}\n")
    result = run("grade", str(path), str(tmp_path))
    assert result.exit_code == 2
    assert (
        result.stderr == f"{path}:1:17: error: problem 'hw1' needs items (ode: 2, order: 1, ...)\n"
    )


def test_a_spec_beside_the_assignment(tmp_path) -> None:
    (tmp_path / "my_rotor.yaml").write_bytes((ROOT / "models" / "rotational.yaml").read_bytes())
    path = write(tmp_path, "a.yaml", "problems: {p: {spec: my_rotor.yaml, items: {ode: 2}}}\n")
    [problem] = read_assignment(str(path)).problems
    assert problem.spec == str(tmp_path / "my_rotor.yaml")
    assert [(i.key, i.kind, i.points, i.required) for i in problem.items] == [
        ("ode", "ode", 2.0, True)
    ]


# ----- scores --------------------------------------------------------------------------------
def test_points_partial_credit_missing_and_extra_credit(run, quiz, tmp_path) -> None:
    folder = tmp_path / "class"
    write(
        folder,
        "ada.yaml",
        "student: Ada Lovelace\nid: ada@example.edu\n"
        f'hw1: {{ode: "{RIGHT_HW1}", order: 2, initial_conditions: "theta(0), theta\'(0)", '
        'why: "Newton"}\n'
        'hw4: {state: ["x1\' = x2", "x2\' = (u - b*x2 - k*x1)/m"]}\n',
    )
    # A sign error keeps half of the ODE's 4 points; a wrong coefficient a quarter of one state
    # equation's share; hw4's second equation missing; the optional item unanswered costs nothing.
    write(
        folder,
        "bob.yaml",
        "hw1: {ode: \"J*theta'' + b_theta*theta' - k_theta*theta = tau\", order: 2}\n"
        'hw4: {state: ["x1\' = 2*x2"]}\n',
    )
    data = graded(run, quiz, folder)
    ada, bob = data["students"]
    assert (ada["student"], ada["id"], ada["earned"], ada["possible"]) == (
        "Ada Lovelace",
        "ada@example.edu",
        10.0,
        9.0,
    )
    assert items(ada) == {
        "hw1 ode": (4.0, "correct"),
        "hw1 order": (1.0, "correct"),
        "hw1 initial_conditions": (1.0, "correct"),
        "hw1 why": (None, "manual"),
        "hw4 state": (4.0, "correct"),
    }
    assert (bob["student"], bob["earned"], bob["possible"]) == ("bob", 3.5, 9.0)
    assert items(bob) == {
        "hw1 ode": (2.0, "partial"),
        "hw1 order": (1.0, "correct"),
        "hw1 initial_conditions": (0.0, "missing"),
        "hw1 why": (0.0, "missing"),
        "hw4 state": (0.5, "partial"),
    }


def test_duplicates_once_definitions_not_items(run, quiz, tmp_path) -> None:
    folder = tmp_path / "class"
    write(
        folder,
        "cy.yaml",
        f'hw1: {{ode: ["{RIGHT_HW1}", "{RIGHT_HW1}"], order: 2}}\n'
        'hw4: {states: "x1 = q, x2 = q\'"}\n',
    )
    [cy] = graded(run, quiz, folder)["students"]
    assert items(cy)["hw1 ode"] == (4.0, "correct")
    assert items(cy)["hw4 state"] == (0.0, "missing")
    ode = next(i for i in cy["items"] if i["item"] == "ode")
    assert ode["note"] == f"ode (repeated): {RIGHT_HW1} (graded once)"
    assert [r["label"] for r in ode["results"]] == ["ode"]


def test_fixed_states_refuse_the_students_own(run, quiz, tmp_path) -> None:
    folder = tmp_path / "class"
    write(
        folder,
        "di.yaml",
        'hw4: {states: "x1 = q\', x2 = q", state: ["x1\' = (u - b*x1 - k*x2)/m", "x2\' = x1"]}\n',
    )
    [di] = graded(run, quiz, folder)["students"]
    state = next(i for i in di["items"] if i["item"] == "state")
    assert (state["earned"], state["status"]) == (0.0, "wrong")
    assert state["note"] == (
        "the states are fixed by the assignment: your state definitions are not used"
    )
    assert state["results"][0]["faults"][-1] == {
        "kind": "other_states",
        "message": "it would be right for the states x1 = q', x2 = q",
    }


def test_an_unreadable_item_is_its_own_error(run, quiz, tmp_path) -> None:
    folder = tmp_path / "class"
    path = write(
        folder,
        "ed.yaml",
        f'hw1: {{ode: "{RIGHT_HW1}", order: 2, initial_conditions: "x(0), theta\'(0)"}}\n'
        'hw4: {state: ["x1\' = x2", "x2\' = (u - b*x2 - k*x1)/m +"]}\n',
    )
    [ed] = graded(run, quiz, folder)["students"]
    assert items(ed) == {
        "hw1 ode": (4.0, "correct"),
        "hw1 order": (1.0, "correct"),
        "hw1 initial_conditions": (0.0, "unreadable"),
        "hw1 why": (0.0, "missing"),
        "hw4 state": (2.0, "partial"),
    }
    state = next(i for i in ed["items"] if i["item"] == "state")
    assert [(r["label"], r["verdict"], r["message"]) for r in state["results"]] == [
        ("state 1", "correct", "correct"),
        (
            "state 2",
            "invalid",
            f"{path}:2:55: error: expected an expression after '+'",
        ),
    ]


def test_both_layouts_and_names(run, quiz, tmp_path) -> None:
    folder = tmp_path / "class"
    write(folder, "flat.yaml", f'hw1: {{ode: "{RIGHT_HW1}"}}\n')
    write(folder, "folded/hw1.yaml", f'student: Fay\nid: fay7\node: "{RIGHT_HW1}"\norder: 2\n')
    write(folder, "folded/hw4.yaml", 'state: ["x1\' = x2", "x2\' = (u - b*x2 - k*x1)/m"]\n')
    write(folder, "folded/hw9.yaml", "order: 2\n")
    write(folder, "folded/readme.txt", "not read\n")
    result = run("grade", str(quiz), str(folder), "-j", "1", "--report", f"canvas={tmp_path}/g.csv")
    assert result.exit_code == 1
    rows = list(csv.reader(io.StringIO((tmp_path / "g.csv").read_text())))
    assert rows == [
        [
            "Student",
            "ID",
            "SIS User ID",
            "SIS Login ID",
            "Section",
            "hw1 ode",
            "hw1 order",
            "hw1 initial conditions",
            "hw1 why",
            "hw4 state",
            "Quiz (auto-graded total)",
        ],
        ["    Points Possible", "", "", "", "", "4", "1", "1", "2", "4", "9"],
        ["flat", "", "", "", "", "4", "0", "0", "0", "0", "4"],
        ["Fay", "", "", "fay7", "", "4", "1", "0", "0", "4", "9"],
    ]
    assert result.stdout.splitlines()[-2:] == [
        f"{folder / 'folded' / 'hw9.yaml'}: not graded: no problem 'hw9' in the assignment "
        "(its problems: hw1, hw4; name each file after its problem)",
        "no id: flat: Canvas matches these rows by name only, and the Moodle gradebook leaves "
        "them out (give each submission an id:)",
    ]
    assert result.stderr == ""  # no progress bar when not on a terminal


def test_exit_0_when_all_right_and_2_without_submissions(run, tmp_path) -> None:
    path = write(tmp_path, "a.yaml", "problems: {hw1: {spec: rotational, items: {ode: 1}}}\n")
    folder = tmp_path / "class"
    write(folder, "a.yaml", f'ode: "{RIGHT_HW1}"\n')  # one problem: answers at the top
    assert run("grade", str(path), str(folder)).exit_code == 0
    empty = tmp_path / "empty"
    empty.mkdir()
    result = run("grade", str(path), str(empty))
    assert result.exit_code == 2
    assert result.stderr == f"{empty}: error: no submissions (*.yaml files or folders)\n"


def test_error_bad_flags(run, quiz, tmp_path) -> None:
    result = run("grade", str(quiz), str(tmp_path), "-f", "excel")
    assert (result.exit_code, result.stderr) == (
        2,
        "--format: error: no such format 'excel'; the formats are text, canvas, moodle, json, "
        "gradescope, prairielearn, markdown, latex, feedback\n",
    )
    result = run("grade", str(quiz), str(tmp_path), "--report", "canvas")
    assert (result.exit_code, result.stderr) == (
        2,
        "--report: error: give NAME=PATH, NAME one of text, canvas, moodle, json, gradescope, "
        "prairielearn, markdown, latex, feedback; not 'canvas'\n",
    )
    result = run("grade", str(quiz), str(tmp_path), "--report", f"json={tmp_path}/x.json")
    assert result.stderr == (
        f"--report: error: json={tmp_path}/x.json would write over the input; write elsewhere\n"
    )
    spec = ROOT / "models" / "rotational.yaml"
    before = spec.read_bytes()
    result = run("grade", str(quiz), str(tmp_path / "none"), "--report", f"json={spec}")
    assert (result.exit_code, spec.read_bytes()) == (2, before)
    assert result.stderr == (
        f"--report: error: json={spec} would write over the input; write elsewhere\n"
    )


def test_one_submission_as_an_autograder(run, tmp_path) -> None:
    results = tmp_path / "results.json"
    result = run(
        "grade",
        "models/homework/assignment.yaml",
        "models/homework/submissions/claude_shannon.yaml",
        "--submission",
        "--report",
        f"gradescope={results}",
        "--report",
        f"prairielearn={tmp_path / 'pl.json'}",
    )
    assert result.exit_code == 1
    expected = HOMEWORK / "expected"
    assert results.read_text() == (expected / "gradescope" / "claude_shannon.json").read_text()
    pl = json.loads((tmp_path / "pl.json").read_text())
    assert pl["gradable"] is True and pl["score"] == round(16 / 19, 4)


# ----- robust batches ------------------------------------------------------------------------
def test_only_regular_files_are_read(run, quiz, tmp_path) -> None:
    folder = tmp_path / "class"
    write(folder, "ok.yaml", f'hw1: {{ode: "{RIGHT_HW1}"}}\n')
    outside = write(tmp_path, "elsewhere.yaml", f'hw1: {{ode: "{RIGHT_HW1}"}}\n')
    os.symlink(outside, folder / "link_out.yaml")
    os.symlink(folder / "ok.yaml", folder / "link_in.yaml")
    os.mkfifo(folder / "pipe.yaml")
    started = time.perf_counter()
    data = graded(run, quiz, folder)
    assert time.perf_counter() - started < 30  # the FIFO is never opened
    assert [s["student"] for s in data["students"]] == ["link_in", "ok"]
    assert data["notes"] == [
        f"{folder / 'link_out.yaml'}: skipped: a link that leads outside {folder}",
        f"{folder / 'pipe.yaml'}: skipped: a FIFO, not an answers file",
    ]


class _Stuck(Checker):
    """A checker that hangs on one file, as a pathological answer could."""

    def check(self, submission):  # type: ignore[no-untyped-def]
        if "stuck" in submission.source:
            time.sleep(60)
        return super().check(submission)


def _grader(stuck: bool = False, file_time_limit: float = 5.0) -> Grader:
    assignment = read_assignment(str(HOMEWORK / "assignment.yaml"))
    checkers = {
        p.name: checker(os.path.splitext(os.path.basename(p.spec))[0]) for p in assignment.problems
    }
    if stuck:
        checkers["hw1"] = _Stuck(checkers["hw1"].ref.model, time_limit=None)
    return Grader(assignment, checkers, file_time_limit=file_time_limit)


def test_a_file_past_its_time_limit_is_not_graded_the_rest_is(tmp_path) -> None:
    for name in ("a", "b", "stuck"):
        write(tmp_path, f"{name}.yaml", f'hw1: {{ode: "{RIGHT_HW1}"}}\n')
    started = time.perf_counter()
    grades = grade_class(_grader(stuck=True, file_time_limit=0.5), str(tmp_path), jobs=2)
    assert time.perf_counter() - started < 20
    by_name = {s.student: s for s in grades.students}
    assert by_name["a"].items[0].status == "correct"
    assert by_name["stuck"].notes == (
        f"{tmp_path / 'stuck.yaml'}: not graded: the file is too large to decide within 0.5 s "
        "(--file-time-limit)",
    )
    assert {i.status for i in by_name["stuck"].items} == {"not graded"}


def test_an_interrupted_run_keeps_what_was_graded(tmp_path) -> None:
    for index in range(6):
        write(tmp_path, f"s{index}.yaml", f'hw1: {{ode: "{RIGHT_HW1}"}}\n')

    def progress(done: int, total: int) -> None:
        if done == 2:
            raise KeyboardInterrupt

    for jobs in (1, 2):
        grades = grade_class(_grader(), str(tmp_path), jobs=jobs, progress=progress)
        assert grades.stopped == "interrupted"
        assert len(grades.students) == 6
        done = [s for s in grades.students if s.items[0].status == "correct"]
        assert len(done) >= 2
        rest = [s for s in grades.students if s not in done]
        assert rest and all(s.notes[-1].endswith(": interrupted") for s in rest)


def test_jobs_are_capped_at_the_cores() -> None:
    assert pool.worker_count(64, 1000) == pool.usable_cores()
    assert pool.worker_count(64, 3) == min(3, pool.usable_cores())
    assert pool.worker_count(1, 1000) == 1


def test_check_grades_the_rest_of_a_file_with_bad_keys(run, tmp_path) -> None:
    path = write(
        tmp_path,
        "a.yaml",
        f'latex: maybe\node: "{RIGHT_HW1}"\nexplanation: "torques"\norder: [2, 3]\n',
    )
    result = run("check", "models/rotational.yaml", "--answers", str(path))
    assert result.exit_code == 1
    assert result.stdout == (
        f"ode: {RIGHT_HW1}\n"
        "  correct: matches the model's equation\n"
        "order:\n"
        f"  invalid: {path}:4:8: error: 'order' takes one answer, not a list\n"
        "explanation: torques\n"
        f"  invalid: {path}:3:1: error: unknown answer 'explanation'; known keys: student, "
        "latex, linearized, states, at, ode, state, output, A, B, C, D, E, F, K, classification, "
        "order, initial_conditions, id\n"
        "latex: maybe\n"
        f"  invalid: {path}:1:8: error: 'latex' must be true or false\n"
        "score: 1/4 answers right\n"
    )


def test_the_share_a_verdict_earns() -> None:
    from modelgen.check.assignment import Item
    from modelgen.check.scoring import credit
    from modelgen.check.verdict import Fault, Result

    item = Item("ode", "ode", 4, True, (("missing_term", 0.25), ("sign_error", 0.5)), "ode")

    def result(verdict: str, *kinds: str) -> Result:
        return Result("ode", "ode", "...", verdict, "", tuple(Fault(k, k) for k in kinds))

    assert credit(result("correct"), item, False) == 1.0
    assert credit(result("wrong", "sign_error"), item, False) == 0.5
    assert credit(result("wrong", "sign_error", "missing_term"), item, False) == 0.25
    assert credit(result("wrong", "sign_error", "other_states", "anticipated"), item, False) == 0.5
    assert credit(result("wrong", "extra_term"), item, False) == 0.0
    assert credit(result("wrong"), item, False) == 0.0
    assert credit(result("wrong", "anticipated"), item, False) == 0.0
    assert credit(result("invalid", "unreadable"), item, False) == 0.0
    assert credit(result("undecided"), item, False) is None
    assert credit(result("different_states"), item, False) == 1.0
    assert credit(result("different_states"), item, True) == 0.0
