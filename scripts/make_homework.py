"""Regenerate the homework example's reports: models/homework/expected/ (the summary, the
Canvas and Moodle gradebooks, the JSON report, the Gradescope and PrairieLearn results and the
feedback files of every student), from a real run of `modelgen grade` on
models/homework/submissions against models/homework/assignment.yaml.

Run from anywhere: ``python scripts/make_homework.py``. The files are never edited by hand;
review the diff, then commit it. tests/test_grade_homework.py checks they are current.
"""

from __future__ import annotations

import os
import pathlib
import shutil
import sys
import tempfile

ROOT = pathlib.Path(__file__).resolve().parent.parent
HOMEWORK = "models/homework"
EXPECTED = ROOT / HOMEWORK / "expected"
# The reports: renderer name -> where it goes under expected/ (a folder: one file per student).
REPORTS = {
    "canvas": "gradebook.csv",
    "moodle": "moodle.csv",
    "json": "report.json",
    "gradescope": "gradescope",
    "prairielearn": "prairielearn",
    "markdown": "feedback",
    "latex": "feedback",
}


def arguments(target: str) -> list[str]:
    reports = [f"--report={name}={target}/{path}" for name, path in REPORTS.items()]
    return ["grade", f"{HOMEWORK}/assignment.yaml", f"{HOMEWORK}/submissions", "-j", "1", *reports]


def render(target: pathlib.Path) -> None:
    """Run the real command in-process from the checkout, writing every report into ``target``
    and the summary (standard output) to target/summary.txt."""
    from typer.testing import CliRunner

    from modelgen.cli import app

    previous = os.getcwd()
    os.chdir(ROOT)
    try:
        relative = os.path.relpath(target, ROOT)
        result = CliRunner().invoke(app, arguments(relative), env={"NO_COLOR": "1"})
    finally:
        os.chdir(previous)
    if result.exit_code != 1:  # the class has wrong answers: exit 1 is the right outcome
        raise RuntimeError(f"modelgen grade exited with {result.exit_code}:\n{result.output}")
    (target / "summary.txt").write_text(result.stdout, encoding="utf-8")


def main() -> int:
    sys.path.insert(0, str(ROOT))
    with tempfile.TemporaryDirectory(dir=ROOT / HOMEWORK) as scratch:
        render(pathlib.Path(scratch))
        if EXPECTED.exists():
            shutil.rmtree(EXPECTED)
        shutil.copytree(scratch, EXPECTED)
    print(f"wrote {EXPECTED.relative_to(ROOT)}/")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
