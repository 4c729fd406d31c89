"""A SPEC is a file or a bundled model's name (a file wins); shell completion of commands,
options, spec files and bundled names (issue 20)."""

from __future__ import annotations

import os
import subprocess
import sys

from conftest import MODELS, ROOT

import modelgen
from modelgen import bundled
from modelgen.cli.specs import complete

NAMES = sorted(p.stem for p in MODELS.glob("*.yaml"))


def test_bundled_names_are_the_models_folder() -> None:
    assert bundled.model_names() == NAMES
    assert bundled.model_path("pendulum") == os.fspath(MODELS / "pendulum.yaml")
    assert bundled.model_path("pendulum.yaml") == os.fspath(MODELS / "pendulum.yaml")
    assert bundled.model_path("../models/pendulum") is None
    assert bundled.model_path("nope") is None


def test_derive_by_name_is_derive_by_path(run) -> None:
    by_name = run("derive", "pendulum", "--plain")
    assert by_name.exit_code == 0
    assert by_name.stdout == run("derive", os.fspath(MODELS / "pendulum.yaml"), "--plain").stdout


def test_a_file_wins_over_a_bundled_name(run, tmp_path, monkeypatch) -> None:
    monkeypatch.chdir(tmp_path)
    (tmp_path / "pendulum").write_text((MODELS / "rc_lowpass.yaml").read_text("utf-8"), "utf-8")
    assert (
        run("derive", "pendulum", "--plain").stdout == run("derive", "rc_lowpass", "--plain").stdout
    )


def test_an_unknown_name_lists_the_bundled_models(run) -> None:
    result = run("derive", "pendulm")
    assert result.exit_code == 2
    assert result.stderr == (
        f"pendulm: error: no such file, nor a bundled model; did you mean 'pendulum'? "
        f"(bundled: {', '.join(NAMES)})\n"
    )


def test_a_missing_file_is_reported_as_the_file(run, tmp_path) -> None:
    missing = os.fspath(tmp_path / "nofile.yaml")
    result = run("derive", missing)
    assert (result.exit_code, result.stderr) == (2, f"{missing}: error: no such file\n")


def test_new_from_a_name_or_a_file(run, tmp_path) -> None:
    by_name, by_file = tmp_path / "a.yaml", tmp_path / "b.yaml"
    assert run("new", "a", "--from", "pendulum", "-o", os.fspath(by_name)).exit_code == 0
    assert (
        run(
            "new", "a", "--from", os.fspath(MODELS / "pendulum.yaml"), "-o", os.fspath(by_file)
        ).exit_code
        == 0
    )
    assert by_name.read_text("utf-8") == by_file.read_text("utf-8")
    assert "name: a\n" in by_name.read_text("utf-8")


def test_completion_of_specs(tmp_path, monkeypatch) -> None:
    monkeypatch.chdir(tmp_path)
    (tmp_path / "models").mkdir()
    (tmp_path / "models" / "mine.yaml").write_text("name: mine\n", "utf-8")
    (tmp_path / "notes.txt").write_text("", "utf-8")
    (tmp_path / "pend.yml").write_text("", "utf-8")
    assert complete("pend") == ["pend.yml", "pendulum"]
    assert complete("mo") == ["models/"]
    assert complete("models/") == ["models/mine.yaml"]
    assert complete("rc_l") == ["rc_ladder_node", "rc_lowpass"]
    assert complete("rc_lo") == ["rc_lowpass"]


def _complete(shell: str, words: str) -> str:
    env = dict(os.environ, _MODELGEN_COMPLETE=f"complete_{shell}")
    if shell == "bash":
        env.update(COMP_WORDS=words, COMP_CWORD=str(len(words.split()) - 1))
    else:
        env.update(_TYPER_COMPLETE_ARGS=words, _TYPER_COMPLETE_FISH_ACTION="get-args")
    code = "from modelgen.cli import main; main()"
    result = subprocess.run(
        [sys.executable, "-c", code], env=env, cwd=ROOT, capture_output=True, text=True, check=False
    )
    return result.stdout


def test_completion_in_each_shell() -> None:
    assert _complete("bash", "modelgen der") == "derive\n"
    assert _complete("bash", "modelgen derive pend") == "pendulum\n"
    assert "--format\n--plain\n--set\n--output\n" in _complete("bash", "modelgen derive --")
    assert _complete("zsh", "modelgen derive pend") == "_arguments '*: :((\"pendulum\"))'\n"
    assert _complete("fish", "modelgen new x --from pend") == "pendulum\n"
    # A spec typed so far (not yet a name) does not stop the completion of what follows it.
    assert _complete("bash", "modelgen derive pend --f") == "--format\n"


def test_completion_scripts(run) -> None:
    for shell, marker in (
        ("bash", "complete -o default -F"),
        ("zsh", "#compdef modelgen"),
        ("fish", "complete --command modelgen"),
    ):
        result = run("completion", shell)
        assert result.exit_code == 0
        assert marker in result.stdout
        assert "_MODELGEN_COMPLETE" in result.stdout
    wrong = run("completion", "tcsh")
    assert (wrong.exit_code, wrong.stderr) == (
        2,
        "SHELL: error: no completion for the shell 'tcsh'; modelgen completes bash, zsh and fish\n",
    )


def test_help_does_not_import_sympy() -> None:
    code = "import sys; sys.argv = ['modelgen', '--help']\ntry:\n    from modelgen.cli import main; main()\nexcept SystemExit:\n    pass\nprint(sorted(m for m in ('sympy',) if m in sys.modules))"
    result = subprocess.run(
        [sys.executable, "-c", code], cwd=ROOT, capture_output=True, text=True, check=True
    )
    assert result.stdout.splitlines()[-1] == "[]"


def test_dir_lists_the_api() -> None:
    assert {"build", "derive", "load_spec", "model_of", "analyse", "__version__"} <= set(
        dir(modelgen)
    )


def test_a_name_beside_its_file_points_to_the_file(run, tmp_path, monkeypatch) -> None:
    monkeypatch.chdir(tmp_path)
    (tmp_path / "mine.yaml").write_text("name: mine\n", "utf-8")
    result = run("derive", "mine")
    assert result.exit_code == 2
    assert result.stderr == (
        "mine: error: no such file, nor a bundled model; did you mean the file 'mine.yaml'? "
        f"(bundled: {', '.join(NAMES)})\n"
    )
