"""The homework example (models/homework/): its reports are exactly what `modelgen grade`
writes today (scripts/make_homework.py regenerates them), the autograder results follow the
schemas Gradescope and PrairieLearn document, and the LaTeX feedback compiles."""

from __future__ import annotations

import importlib.util
import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from tests.conftest import ROOT

_spec = importlib.util.spec_from_file_location(
    "make_homework", ROOT / "scripts" / "make_homework.py"
)
assert _spec and _spec.loader
make_homework = importlib.util.module_from_spec(_spec)
sys.modules["make_homework"] = make_homework
_spec.loader.exec_module(make_homework)
EXPECTED = ROOT / "models" / "homework" / "expected"
SUBMISSIONS = ROOT / "models" / "homework" / "submissions"
SCHEMAS = Path(__file__).parent / "schemas"
FIX = "run: python scripts/make_homework.py"


def _files(folder: Path) -> dict[str, bytes]:
    return {
        str(path.relative_to(folder)): path.read_bytes()
        for path in sorted(folder.rglob("*"))
        if path.is_file()
    }


@pytest.fixture(scope="module")
def regenerated(tmp_path_factory) -> dict[str, bytes]:
    # Inside the checkout, so the paths the reports print are the same relative paths.
    target = ROOT / "models" / "homework" / f".regenerated-{os.getpid()}"
    try:
        target.mkdir()
        make_homework.render(target)
        yield _files(target)
    finally:
        shutil.rmtree(target, ignore_errors=True)


def test_the_reports_are_current(regenerated) -> None:
    expected = _files(EXPECTED)
    assert sorted(regenerated) == sorted(expected), FIX
    for name, data in expected.items():
        assert regenerated[name] == data, f"{name} differs; {FIX}"


def test_at_least_20_submissions_in_both_layouts() -> None:
    files = [p for p in SUBMISSIONS.iterdir() if p.suffix == ".yaml"]
    folders = [p for p in SUBMISSIONS.iterdir() if p.is_dir()]
    assert len(files) + len(folders) >= 20 and len(files) >= 5 and len(folders) >= 5


def _schema(name: str):  # type: ignore[no-untyped-def]
    jsonschema = pytest.importorskip("jsonschema")
    schema = json.loads((SCHEMAS / name).read_text(encoding="utf-8"))
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


@pytest.mark.parametrize(
    "folder, schema",
    [
        ("gradescope", "gradescope_results.schema.json"),
        ("prairielearn", "prairielearn_results.schema.json"),
    ],
)
def test_autograder_results_follow_the_documented_schema(folder: str, schema: str) -> None:
    validator = _schema(schema)
    results = sorted((EXPECTED / folder).glob("*.json"))
    assert len(results) == 21
    for path in results:
        errors = [e.message for e in validator.iter_errors(json.loads(path.read_text()))]
        assert errors == [], path.name


def test_the_schemas_refuse_what_the_platforms_would() -> None:
    gradescope = _schema("gradescope_results.schema.json")
    assert not gradescope.is_valid({"tests": [{"name": "no score anywhere"}]})
    assert not gradescope.is_valid({"score": 1, "visibility": "sometimes"})
    prairielearn = _schema("prairielearn_results.schema.json")
    assert not prairielearn.is_valid({"gradable": True, "score": 1.5})
    assert not prairielearn.is_valid({"message": "a gradable result needs a score"})
    assert prairielearn.is_valid({"gradable": False, "format_errors": ["unreadable"]})


def test_an_unreadable_submission_is_not_gradable_on_prairielearn() -> None:
    data = json.loads((EXPECTED / "prairielearn" / "kurt_goedel.json").read_text())
    assert data == {
        "gradable": False,
        "message": "Your submission could not be read.",
        "format_errors": [
            "models/homework/submissions/kurt_goedel.yaml:5:8: error: invalid YAML: did not "
            "find expected ',' or ']'"
        ],
    }


def test_the_assignment_follows_its_schema() -> None:
    validator = _schema("../../docs/assignment.schema.json")
    from modelgen.spec.yamltree import read_tree

    def plain(node):  # type: ignore[no-untyped-def]
        if isinstance(node.value, dict):
            return {k: plain(v) for k, v in node.value.items()}
        if isinstance(node.value, list):
            return [plain(v) for v in node.value]
        return node.value

    data = plain(read_tree(str(ROOT / "models" / "homework" / "assignment.yaml")))
    assert [e.message for e in validator.iter_errors(data)] == []
    data["problems"]["hw1"]["items"]["odee"] = 2  # a misspelt item is free text without text
    assert not validator.is_valid(data)


@pytest.mark.skipif(shutil.which("pdflatex") is None, reason="pdflatex is not installed")
@pytest.mark.parametrize("student", ["claude_shannon", "edsger_dijkstra", "margaret_hamilton"])
def test_the_latex_feedback_compiles(tmp_path, student: str) -> None:
    source = tmp_path / f"{student}.tex"
    source.write_bytes((EXPECTED / "feedback" / f"{student}.tex").read_bytes())
    run = subprocess.run(
        ["pdflatex", "-interaction=nonstopmode", "-halt-on-error", "-no-shell-escape", source.name],
        cwd=tmp_path,
        check=False,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert run.returncode == 0, run.stdout[-2000:]
    assert (tmp_path / f"{student}.pdf").stat().st_size > 1000
