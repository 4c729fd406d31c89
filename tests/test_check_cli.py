"""`modelgen check`: exit codes, text and JSON output, answers files, hostile answers, and the
instructor's anticipated mistakes."""

from __future__ import annotations

import json
import time
from pathlib import Path

import pytest

from tests.conftest import model_path

MSD = model_path("mass_spring_damper")
RIGHT = "m*q'' + b*q' + k*q = u + d"


def test_exit_0_when_everything_is_right(run) -> None:
    result = run("check", MSD, "--ode", RIGHT, "--order", "2")
    assert result.exit_code == 0
    assert result.stdout == (
        "ode: m*q'' + b*q' + k*q = u + d\n"
        "  correct: matches the model's equation\n"
        "order: 2\n"
        "  correct: the highest derivative is q'': second order, 2 initial "
        "conditions (q(0), q'(0))\n"
        "score: 2/2 answers right\n"
    )


def test_exit_1_when_something_is_wrong(run) -> None:
    result = run(
        "check", MSD, "--ode", "m*q'' + k*q = u + d", "--classification", "linear, time-invariant"
    )
    assert result.exit_code == 1
    assert result.stdout == (
        "ode: m*q'' + k*q = u + d\n"
        "  wrong:\n"
        "    - the damping term b q' is missing\n"
        "classification: linear, time-invariant\n"
        "  correct: order 2, linear, time-invariant (LTI)\n"
        "score: 1/2 answers right\n"
    )


def test_a_malformed_answer_is_that_items_error_with_a_caret(run) -> None:
    # One bad flag does not stop the others: the readable ODE is graded, the run exits 1.
    result = run("check", MSD, "--ode", RIGHT, "--ode", "m*q'' + b*q' + k*x = u", "--order", "2")
    assert result.exit_code == 1
    assert result.stderr == ""
    assert result.stdout == (
        f"ode 1: {RIGHT}\n"
        "  correct: matches the model's equation\n"
        "ode 2: m*q'' + b*q' + k*x = u\n"
        "  invalid: --ode:2:18: error: unknown name 'x': the model's coordinate is q; its "
        "parameters and inputs are m, b, k, u, d (its states are x1, x2)\n"
        "      m*q'' + b*q' + k*x = u\n"
        "                       ^\n"
        "order: 2\n"
        "  correct: the highest derivative is q'': second order, 2 initial conditions "
        "(q(0), q'(0))\n"
        "score: 2/3 answers right\n"
    )


def test_json_report(run) -> None:
    result = run("check", MSD, "--ode", "m*q'' - b*q' + k*q = u + d", "--format", "json")
    assert result.exit_code == 1
    data = json.loads(result.stdout)
    assert data["verdict"] == "wrong" and data["passed"] == 0 and data["total"] == 1
    [answer] = data["answers"]
    assert answer["verdict"] == "wrong"
    assert answer["faults"] == [
        {
            "kind": "sign_error",
            "message": (
                "sign error on the damping term: -b q' on the left-hand side should be b q' (the "
                "damping force opposes the velocity)"
            ),
        }
    ]


def test_latex_answers_detected_or_forced(run) -> None:
    assert run("check", MSD, "--ode", r"m\ddot{q} + b\dot{q} + kq = u + d").exit_code == 0
    # Forced: juxtaposed letters are LaTeX products even without a backslash.
    assert run("check", MSD, "--latex", "--ode", "mq'' + bq' + kq = u + d").exit_code == 0


def test_answers_file(run, tmp_path) -> None:
    path = tmp_path / "alice.yaml"
    path.write_text(
        "student: Alice\n"
        "ode: \"m*q'' + b*q' + k*q = u + d\"\n"
        'state:\n  - "x1\' = x2"\n  - "x2\' = -k/m*x1 - b/m*x2 + (u + d)/m"\n'
        "A: [[0, 1], [-k/m, -b/m]]\n"
        "classification: LTI\n"
        "order: 2\n"
        'initial_conditions: ["q(0)", "q\'(0)"]\n',
        encoding="utf-8",
    )
    result = run("check", MSD, "--answers", str(path))
    assert result.exit_code == 0, result.stdout
    assert result.stdout.endswith("score: 7/7 answers right\n")


def test_answers_file_errors_are_located(run, tmp_path) -> None:
    path = tmp_path / "bob.yaml"
    path.write_text("ode: \"m*q'' + b*q' + k*q = u + dd\"\nordr: 2\n", encoding="utf-8")
    result = run("check", MSD, "--answers", str(path))
    assert result.exit_code == 1
    assert result.stdout == (
        "ode: m*q'' + b*q' + k*q = u + dd\n"
        f"  invalid: {path}:1:32: error: unknown name 'dd'; did you mean d*d?\n"
        "      m*q'' + b*q' + k*q = u + dd\n"
        "                               ^^\n"
        "ordr: 2\n"
        f"  invalid: {path}:2:1: error: unknown answer 'ordr'; did you mean 'order'?\n"
        "score: 0/2 answers right\n"
    )


def test_one_way_of_giving_answers(run, tmp_path) -> None:
    result = run("check", MSD, "--ode", RIGHT, "--answers", str(tmp_path / "a.yaml"))
    assert result.exit_code == 2
    assert result.stderr == (
        "error: give answers one way: options, --answers FILE, or --answers-dir DIR\n"
    )
    result = run("check", MSD)
    assert result.exit_code == 2
    assert result.stderr.startswith("error: no answer to check")


def test_report_needs_csv_or_json(run) -> None:
    result = run("check", MSD, "--ode", RIGHT, "--report", "out.txt")
    assert result.exit_code == 2
    assert result.stderr == (
        "--report: error: the report file must end in .csv or .json, not 'out.txt'\n"
    )


# (answer, the whole first line of the error): the flag, the column, what is wrong.
HOSTILE = [
    (
        "__import__('os').system('ls') = u",
        "--ode:1:1: error: '__import__' is not a valid name: names may not start with '__'",
    ),
    (
        'q = "x".join(u)',
        "--ode:1:5: error: unexpected '\"': strings are not part of an expression",
    ),
    ("lambda: q = u", "--ode:1:7: error: unexpected character ':'"),
    ("10^10^10*q = u", "--ode:1:4: error: exponent 10000000000 is too large (the limit is 100)"),
    (
        "((q^100)^100)^100 = u",
        "--ode:1:3: error: the powers here combine to exponent 10000 (the limit is 100)",
    ),
    (
        "(q + q' + u + d)^100 = u",
        "--ode:1:2: error: answer is too large to compare: it expands to more than 3000 terms",
    ),
    (
        "(q+1)^100*(q'+1)^100*(u+1)^100 = u",
        "--ode:1:2: error: answer is too large to compare: it expands to more than 3000 terms",
    ),
    (
        "(" * 10_000 + "q" + ")" * 10_000 + " = u",
        "--ode:1:1: error: expression is 20005 characters long; the limit is 20000",
    ),
    (
        "(" * 70 + "q" + ")" * 70 + " = u",
        "--ode:1:61: error: expression is nested more than 60 levels deep",
    ),
    (
        " + ".join(f"k*q^{i % 90 + 1}" for i in range(1200)) + " = u",
        "--ode:1:2964: error: expression has more than 2000 tokens; split it or simplify it",
    ),
    (r"\input{/etc/passwd} = u", "--ode:1:1: error: unknown LaTeX command '\\input'"),
    (
        r"\write18{rm -rf /} = u",
        "--ode:1:1: error: unknown LaTeX command '\\write'; did you mean 'right'?",
    ),
]


@pytest.mark.parametrize("answer, message", HOSTILE, ids=[str(i) for i in range(len(HOSTILE))])
def test_hostile_answers_are_rejected_fast(run, answer: str, message: str) -> None:
    started = time.perf_counter()
    result = run("check", MSD, "--ode", answer)
    # The answer is that item's error (exit 1), with the whole located line and a caret.
    assert result.exit_code == 1
    assert result.stderr == ""
    _, first, source, caret, score = result.stdout.splitlines()
    assert first == f"  invalid: {message}"
    assert score == "score: 0/1 answer right"
    # The answer (or the window of it around the fault) and a caret under the fault.
    column = int(message.split(":")[2])
    shown = source.strip()
    assert shown.strip(".") in answer
    assert caret.strip() and set(caret.strip()) == {"^"}
    if not shown.startswith("..."):  # a long answer is shown as a window around the fault
        assert caret.index("^") - source.index(shown) == column - 1
    assert time.perf_counter() - started < 5


def test_huge_answers_file_is_rejected(run, tmp_path) -> None:
    path = tmp_path / "huge.yaml"
    path.write_text('ode: "' + "q + " * 300_000 + 'q = u"\n', encoding="utf-8")
    started = time.perf_counter()
    result = run("check", MSD, "--answers", str(path))
    assert result.exit_code == 2
    assert result.stderr == (
        f"{path}: error: file is larger than 1000000 bytes, the limit for an answers file\n"
    )
    assert time.perf_counter() - started < 5


def test_runaway_numbers_do_not_stall(run) -> None:
    started = time.perf_counter()
    result = run("check", MSD, "--ode", "exp(exp(exp(exp(exp(q))))) + m*q'' = u")
    assert result.exit_code == 1
    assert time.perf_counter() - started < 5


MISTAKES = """
mistakes:
  - answer: "m*q'' + b*q' - k*q = u + d"
    feedback: "The spring pulls the mass back toward equilibrium: redraw the free-body diagram."
  - answer: "linear, time-varying"
    feedback: "Inputs that change with time do not make a model time-varying."
  - answer: "x2' = -k*x1 - b*x2 + u + d"
    feedback: "Divide by m: x2' is an acceleration."
  - answer: "1"
    kind: order
    feedback: "Count the derivatives of q."
"""


def test_anticipated_mistakes_give_the_instructors_feedback(run, tmp_path) -> None:
    spec = tmp_path / "msd.yaml"
    spec.write_text(Path(MSD).read_text(encoding="utf-8") + MISTAKES, encoding="utf-8")
    result = run(
        "check",
        str(spec),
        "--ode",
        "2*m*q'' + 2*b*q' - 2*k*q = 2*u + 2*d",
        "--classification",
        "time-varying linear",
        "--state",
        "x1' = x2",
        "--state",
        "x2' = -k*x1 - b*x2 + u + d",
        "--order",
        "first",
        "--format",
        "json",
    )
    data = json.loads(result.stdout)
    first = {a["label"]: a["faults"][0] for a in data["answers"] if a["faults"]}
    assert first == {
        "ode": {
            "kind": "anticipated",
            "message": "The spring pulls the mass back toward "
            "equilibrium: redraw the free-body diagram.",
        },
        "classification": {
            "kind": "anticipated",
            "message": "Inputs that change with time do not make a model time-varying.",
        },
        "state 2": {"kind": "anticipated", "message": "Divide by m: x2' is an acceleration."},
        "order": {"kind": "anticipated", "message": "Count the derivatives of q."},
    }
    ode = next(a for a in data["answers"] if a["label"] == "ode")
    assert ode["message"] == (
        "The spring pulls the mass back toward equilibrium: redraw the "
        "free-body diagram. sign error on the spring term: -2 k q on the "
        "left-hand side should be 2 k q (the spring force opposes the "
        "displacement)"
    )


def test_error_in_an_anticipated_mistake_points_into_the_spec(run, tmp_path) -> None:
    spec = tmp_path / "msd.yaml"
    text = Path(MSD).read_text(encoding="utf-8")
    spec.write_text(
        text + "mistakes:\n  - {answer: \"m*q'' = w\", feedback: no}\n", encoding="utf-8"
    )
    line = text.count("\n") + 2
    result = run("check", str(spec), "--ode", RIGHT)
    assert result.exit_code == 2
    assert result.stderr.splitlines()[0] == (
        f"{spec}:{line}:23: error: unknown name 'w'; declare it in the spec (parameters, "
        "inputs, disturbances or coordinates)"
    )


def test_error_bad_mistakes_section(run, tmp_path) -> None:
    spec = tmp_path / "msd.yaml"
    text = Path(MSD).read_text(encoding="utf-8")
    spec.write_text(text + "mistakes:\n  - {answer: \"m*q'' = u\", kind: odee}\n", encoding="utf-8")
    line = text.count("\n") + 2
    result = run("validate", str(spec))
    assert result.exit_code == 2
    assert result.stderr == (
        f"{spec}:{line}:5: error: a mistake needs 'feedback'\n"
        f"{spec}:{line}:33: error: unknown kind 'odee'; did you mean 'ode'?; use one of ode, "
        "state, output, A, B, C, D, E, F, classification, order, initial_conditions\n"
    )


def test_same_input_same_bytes_across_hash_seeds(tmp_path) -> None:
    import os
    import subprocess
    import sys

    from tests.conftest import ROOT

    args = [
        sys.executable,
        "-m",
        "modelgen",
        "check",
        MSD,
        "--format",
        "json",
        "--ode",
        "m*q'' - b*q' + k*q^3 = u",
        "--state",
        "x1' = -k/m*x2 - b/m*x1 + u/m + d/m",
        "--state",
        "x2' = x1",
        "--classification",
        "nonlinear, time-varying",
        "--initial-conditions",
        "q(0)",
    ]
    outputs = set()
    for seed in ("0", "1", "12345"):
        env = {**os.environ, "PYTHONHASHSEED": seed}
        done = subprocess.run(args, capture_output=True, cwd=ROOT, env=env, check=False)
        assert done.returncode == 1, done.stderr
        outputs.add(done.stdout)
    assert len(outputs) == 1


def test_bad_spec_or_folder_exits_2(run, tmp_path) -> None:
    result = run("check", str(tmp_path / "missing.yaml"), "--ode", RIGHT)
    assert result.exit_code == 2
    assert result.stderr == f"{tmp_path / 'missing.yaml'}: error: no such file\n"
    result = run("check", MSD, "--answers-dir", str(tmp_path / "nowhere"))
    assert result.exit_code == 2
    assert result.stderr == f"{tmp_path / 'nowhere'}: error: no such folder\n"
