"""Batch grading of a folder of submissions: isolation, reports, the hard time limit, speed."""

from __future__ import annotations

import csv
import io
import json
import os
import random
import time

from modelgen.check.checker import Checker
from modelgen.check.grade import grade_folder
from modelgen.check.verdict import Grade
from tests.check_helpers import checker
from tests.conftest import model_path

MSD = model_path("mass_spring_damper")
ODES = [
    "m*q'' + b*q' + k*q = u + d",
    "m*q'' + k*q = u + d",
    "m*q'' - b*q' + k*q = u + d",
    "q'' + b/m*q' + k/m*q = (u + d)/m",
    "m*q'' + b*q' + k*q = u",
]
LATEX_ODE = r"m\ddot{q} + b\dot{q} + kq = u + d"
STATES = [
    "x2' = -k/m*x1 - b/m*x2 + u/m + d/m",
    "x2' = -k/m*x1 + b/m*x2 + u/m + d/m",
    "x2' = -k*x1 - b*x2 + u + d",
]
CLASSES = ["linear, time-invariant", "LTI", "nonlinear, time-invariant", "linear, time-varying"]


def write_submissions(folder, count: int, seed: int = 7) -> None:  # type: ignore[no-untyped-def]
    """Generated submissions of five answers each, with scaled variants so few repeat."""
    rng = random.Random(seed)
    for index in range(count):
        ode = rng.choice(ODES)
        if rng.random() < 0.5:
            left, right = ode.split("=")
            factor = rng.randint(2, 9)
            ode = f"{factor}*({left}) = {factor}*({right})"
        lines = [
            f"student: s{index}",
            f'ode: "{ode}"' if rng.random() < 0.9 else f"ode: '{LATEX_ODE}'",
            "state:",
            '  - "x1\' = x2"',
            f'  - "{rng.choice(STATES)}"',
            f"classification: {rng.choice(CLASSES)}",
            f"order: {rng.choice([2, 2, 1])}",
        ]
        (folder / f"s{index:03d}.yaml").write_text("\n".join(lines) + "\n", encoding="utf-8")


def test_batch_isolates_bad_files_and_reports(tmp_path, run) -> None:
    folder = tmp_path / "answers"
    folder.mkdir()
    write_submissions(folder, 20)
    (folder / "broken.yaml").write_text("ode: [unclosed\n", encoding="utf-8")
    (folder / "hostile.yaml").write_text('ode: "(q + q\' + u + d)^100 = u"\n', encoding="utf-8")
    (folder / "empty.yaml").write_text("", encoding="utf-8")
    (folder / "right.yaml").write_text(
        "ode: \"m*q'' + b*q' + k*q = u + d\"\norder: 2\n", encoding="utf-8"
    )
    (folder / "notes.txt").write_text("not an answers file\n", encoding="utf-8")
    calls: list[tuple[int, int]] = []
    batch = grade_folder(
        checker("mass_spring_damper"),
        MSD,
        str(folder),
        jobs=2,
        progress=lambda done, total: calls.append((done, total)),
    )
    names = [os.path.basename(g.source) for g in batch.grades]
    assert names == sorted(names) and len(names) == 24 and "notes.txt" not in names
    by_name = {os.path.basename(g.source): g for g in batch.grades}
    assert by_name["broken.yaml"].error.startswith(
        f"{folder / 'broken.yaml'}:2:1: error: invalid YAML"
    )
    assert by_name["hostile.yaml"].error == (
        f"{folder / 'hostile.yaml'}:1:8: error: answer is too large to compare: it expands to "
        "more than 3000 terms"
    )
    assert by_name["empty.yaml"].error == (
        f"{folder / 'empty.yaml'}:1:1: error: the answers file is empty"
    )
    assert by_name["right.yaml"].all_right
    assert calls[-1] == (24, 24)
    assert not batch.all_right

    report = tmp_path / "grades.csv"
    result = run("check", MSD, "--answers-dir", str(folder), "--report", str(report))
    assert result.exit_code == 1
    rows = list(csv.reader(io.StringIO(report.read_text(encoding="utf-8"))))
    assert rows[0] == [
        "file",
        "student",
        "ode",
        "state 1",
        "state 2",
        "classification",
        "order",
        "passed",
        "total",
        "score",
        "error",
    ]
    right = next(r for r in rows if r[0].endswith("right.yaml"))
    assert right == [
        str(folder / "right.yaml"),
        "",
        "correct",
        "",
        "",
        "",
        "correct",
        "2",
        "2",
        "1.0000",
        "",
    ]
    assert result.stdout.splitlines()[0].split() == [
        "file",
        "student",
        "ode",
        "state",
        "1",
        "state",
        "2",
        "classification",
        "order",
        "score",
    ]
    assert (
        "24 submissions: 2 all right; 58/102 answers right; 3 could not be graded" in result.stdout
    )

    report = tmp_path / "grades.json"
    assert (
        run(
            "check", MSD, "--answers-dir", str(folder), "--report", str(report), "--format", "json"
        ).exit_code
        == 1
    )
    data = json.loads(report.read_text(encoding="utf-8"))
    assert data["summary"]["submissions"] == 24 and data["summary"]["errors"] == 3
    assert (
        json.loads(
            run("check", MSD, "--answers-dir", str(folder), "--format", "json", "-j", "1").stdout
        )
        == data
    )


def test_all_right_batch_exits_0(tmp_path, run) -> None:
    for index in range(3):
        (tmp_path / f"{index}.yaml").write_text(
            "ode: \"m*q'' + b*q' + k*q = u + d\"\n", encoding="utf-8"
        )
    result = run("check", MSD, "--answers-dir", str(tmp_path))
    assert result.exit_code == 0
    assert result.stdout.endswith("3 submissions: 3 all right; 3/3 answers right\n")


def test_per_answer_time_limit(tmp_path) -> None:
    (tmp_path / "a.yaml").write_text("ode: \"m*q'' + b*q' + k*q = u + d\"\n", encoding="utf-8")
    tight = Checker(checker("mass_spring_damper").ref.model, time_limit=1e-6)
    batch = grade_folder(tight, MSD, str(tmp_path), jobs=1)
    assert batch.grades[0].error == (
        f"{tmp_path / 'a.yaml'}:1:7: error: answer is too large to decide within 1e-06 s"
    )


class _Stuck(Checker):
    """A checker that hangs on one file, as a pathological answer could."""

    def check(self, submission):  # type: ignore[no-untyped-def]
        if submission.source.endswith("stuck.yaml"):
            time.sleep(60)
        return super().check(submission)


def test_hard_limit_kills_a_stuck_worker_and_goes_on(tmp_path) -> None:
    for name in ("a", "b", "c", "stuck"):
        (tmp_path / f"{name}.yaml").write_text("order: 2\n", encoding="utf-8")
    stuck = _Stuck(checker("mass_spring_damper").ref.model, time_limit=None)
    started = time.perf_counter()
    batch = grade_folder(stuck, MSD, str(tmp_path), jobs=2, hard_limit=1.0)
    assert time.perf_counter() - started < 20
    errors = {os.path.basename(g.source): g.error for g in batch.grades}
    assert errors == {
        "a.yaml": "",
        "b.yaml": "",
        "c.yaml": "",
        "stuck.yaml": "too large to grade within 1 s",
    }


def test_500_submissions_of_5_answers_on_2_cores(tmp_path) -> None:
    write_submissions(tmp_path, 500)
    started = time.perf_counter()
    batch = grade_folder(checker("mass_spring_damper"), MSD, str(tmp_path), jobs=2)
    seconds = time.perf_counter() - started
    assert len(batch.grades) == 500
    assert sum(g.total for g in batch.grades) == 2500
    assert not any(g.error for g in batch.grades)
    assert seconds < 60, seconds


def test_grade_records_are_plain(tmp_path) -> None:
    grade = Grade("x.yaml", error="boom")
    assert not grade.all_right and grade.score == 0.0


def test_batch_stops_before_the_runs_limit_and_says_what_it_missed(tmp_path) -> None:
    """The run's deadline holds over a batch: files not reached are rows of their own, not a
    run killed with its results lost."""
    from modelgen import limits
    from modelgen.check.grade import NOT_GRADED

    for name in ("a", "b", "c", "stuck"):
        (tmp_path / f"{name}.yaml").write_text("order: 2\n", encoding="utf-8")
    stuck = _Stuck(checker("mass_spring_damper").ref.model, time_limit=None)
    started = time.perf_counter()
    with limits.time_limit(3.0, limits._RUN):
        batch = grade_folder(stuck, MSD, str(tmp_path), jobs=2)
    assert time.perf_counter() - started < 3.0
    errors = {os.path.basename(g.source): g.error for g in batch.grades}
    assert errors["stuck.yaml"] == NOT_GRADED
    assert all(errors[name] in ("", NOT_GRADED) for name in ("a.yaml", "b.yaml", "c.yaml"))
    assert NOT_GRADED == "not graded: the run's time limit (MODELGEN_TIME_LIMIT) ran out first"


def test_jobs_are_capped_at_the_cores(tmp_path) -> None:
    from modelgen.check.grade import cores

    for index in range(3):
        (tmp_path / f"{index}.yaml").write_text("order: 2\n", encoding="utf-8")
    batch = grade_folder(checker("mass_spring_damper"), MSD, str(tmp_path), jobs=3000)
    assert batch.jobs == min(3, cores()) and len(batch.grades) == 3
