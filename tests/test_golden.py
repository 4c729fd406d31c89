"""Golden outputs: every bundled model's text, JSON and LaTeX output equals its golden file, and
the generated docs are current. Regenerate with the scripts named in each failure message."""

from __future__ import annotations

import difflib
import importlib.util
import pathlib
import sys
from types import ModuleType

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent


def _script(name: str) -> ModuleType:
    spec = importlib.util.spec_from_file_location(name, ROOT / "scripts" / f"{name}.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


golden = _script("regenerate_golden")
CASES = [(model, suffix) for model in golden.bundled_models() for suffix in golden.FORMATS]
REGENERATE = "python scripts/regenerate_golden.py"


def _diff(expected: str, actual: str, name: str) -> str:
    lines = list(
        difflib.unified_diff(
            expected.splitlines(),
            actual.splitlines(),
            f"{name} (golden)",
            f"{name} (now)",
            lineterm="",
        )
    )
    shown = "\n".join(lines[:60])
    return shown + (f"\n... {len(lines) - 60} more diff lines" if len(lines) > 60 else "")


@pytest.mark.parametrize("model, suffix", CASES, ids=[f"{m}.{s}" for m, s in CASES])
def test_golden_output(model: str, suffix: str) -> None:
    path = golden.golden_path(model, suffix)
    name = str(path.relative_to(ROOT))
    if not path.exists():
        pytest.fail(
            f"{name} is missing for the bundled model models/{model}.yaml: run "
            f"'{REGENERATE} {model}', review the new file, and commit it",
            pytrace=False,
        )
    actual = golden.render(model, suffix)
    expected = path.read_text(encoding="utf-8")
    if actual != expected:
        pytest.fail(
            f"modelgen {' '.join(golden.command(model, suffix))} no longer matches "
            f"{name}. If the change is intended, run '{REGENERATE} {model}' and "
            f"commit the updated golden file.\n{_diff(expected, actual, name)}",
            pytrace=False,
        )


def test_cli_reference_covers_every_command_and_option() -> None:
    """docs/cli.md has a section for each command, naming each of its options."""
    import typer.main

    from modelgen.cli import app

    reference = (ROOT / "docs" / "cli.md").read_text(encoding="utf-8")
    sections = dict(part.split("\n", 1) for part in reference.split("\n## modelgen ")[1:])
    group = typer.main.get_command(app)
    commands = group.commands  # type: ignore[attr-defined]
    missing = [name for name in commands if name not in sections]
    assert not missing, f"docs/cli.md has no '## modelgen NAME' section for {missing}"
    for name, command in commands.items():
        options = [
            opt
            for param in command.params
            for opt in (*param.opts, *param.secondary_opts)
            if opt.startswith("-")
        ]
        undocumented = [
            opt
            for opt in options
            if f"`{opt}" not in sections[name] and f" {opt}" not in sections[name]
        ]
        assert not undocumented, f"docs/cli.md, modelgen {name}: document {undocumented}"


def test_tutorial_is_current() -> None:
    """docs/tutorial.md is what scripts/make_tutorial.py writes (commands run in-process here,
    for speed; the script runs them as subprocesses, with the same output)."""
    import os

    from typer.testing import CliRunner

    from modelgen.cli import app

    def run(args: list[str], cwd: pathlib.Path) -> str:
        previous = os.getcwd()
        os.chdir(cwd)
        try:
            result = CliRunner().invoke(app, args, env={"NO_COLOR": "1"})
        finally:
            os.chdir(previous)
        # As in the script: `check` and `grade` show wrong answers with exit code 1.
        allowed = (0, 1) if args[:1] in (["check"], ["grade"]) else (0,)
        assert result.exit_code in allowed, f"modelgen {' '.join(args)}: {result.output}"
        return result.stdout

    expected = _script("make_tutorial").tutorial(run)
    path = ROOT / "docs" / "tutorial.md"
    actual = path.read_text(encoding="utf-8") if path.exists() else ""
    if actual != expected:
        pytest.fail(
            "docs/tutorial.md is out of date: run 'python scripts/make_tutorial.py' and "
            f"commit it.\n{_diff(actual, expected, 'docs/tutorial.md')}",
            pytrace=False,
        )
