"""The package as a user installs it: build the wheel and sdist, check them with twine, install
the wheel (not editable) into a fresh venv and run the bundled-name commands outside the
checkout, where only the package data can supply the models (issue 20)."""

from __future__ import annotations

import os
import subprocess
import sys
import tarfile
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
pytestmark = pytest.mark.slow


def _run(args: list[str], cwd: Path) -> subprocess.CompletedProcess[str]:
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "VIRTUAL_ENV")}
    return subprocess.run(args, cwd=cwd, env=env, capture_output=True, text=True, check=False)


@pytest.fixture(scope="module")
def dist(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("dist")
    built = _run([sys.executable, "-m", "build", "--outdir", str(out), str(ROOT)], out)
    assert built.returncode == 0, built.stderr[-3000:]
    return out


def _bundled(folder: str) -> list[str]:
    return sorted(p.name for p in (ROOT / folder).iterdir() if p.is_file())


def test_wheel_and_sdist_hold_the_bundled_files(dist: Path) -> None:
    (wheel,) = dist.glob("*.whl")
    (sdist,) = dist.glob("*.tar.gz")
    with zipfile.ZipFile(wheel) as archive:
        names = set(archive.namelist())
        metadata = archive.read("modelgen-0.1.0.dist-info/METADATA").decode()
    for folder in ("models", "docs"):
        assert {f"modelgen/{folder}/{name}" for name in _bundled(folder)} <= names
    assert "modelgen/py.typed" in names
    assert "modelgen/docs/drawings/mass_spring_damper.svg" in names
    assert "License-Expression: MIT\n" in metadata
    assert "License-File: LICENSE\n" in metadata
    assert "modelgen-0.1.0.dist-info/licenses/LICENSE" in names
    with tarfile.open(sdist) as archive:
        members = set(archive.getnames())
    top = sdist.name[: -len(".tar.gz")]
    for folder in ("models", "docs"):
        assert {f"{top}/{folder}/{name}" for name in _bundled(folder)} <= members
    assert f"{top}/tests/test_packaging.py" in members
    assert f"{top}/LICENSE" in members
    assert f"{top}/tests/golden/pendulum.txt" in members
    checked = _run(
        [sys.executable, "-m", "twine", "check", "--strict", *map(str, (wheel, sdist))], dist
    )
    assert checked.returncode == 0, checked.stdout + checked.stderr


def test_installed_wheel_runs_every_bundled_command(dist: Path, tmp_path: Path) -> None:
    (wheel,) = dist.glob("*.whl")
    venv = tmp_path / "venv"
    assert _run([sys.executable, "-m", "venv", str(venv)], tmp_path).returncode == 0
    installed = _run([str(venv / "bin" / "pip"), "install", "-q", str(wheel)], tmp_path)
    assert installed.returncode == 0, installed.stderr[-3000:]
    work = tmp_path / "work"  # outside the checkout: no models/ beside it
    work.mkdir()
    modelgen = str(venv / "bin" / "modelgen")

    listing = _run([modelgen, "models"], work)
    assert listing.returncode == 0, listing.stderr
    names = [line.split()[0] for line in listing.stdout.splitlines()]
    assert names == sorted(p.stem for p in (ROOT / "models").glob("*.yaml"))

    derived = _run([modelgen, "derive", "pendulum", "--plain"], work)
    assert derived.returncode == 0, derived.stderr
    assert derived.stdout == (ROOT / "tests" / "golden" / "pendulum.txt").read_text("utf-8")

    made = _run([modelgen, "new", "my_pendulum", "--from", "pendulum"], work)
    assert (made.returncode, made.stderr) == (0, ""), made.stderr
    assert made.stdout == (
        "wrote my_pendulum.yaml (from pendulum); edit it, then run "
        "'modelgen derive my_pendulum.yaml'\n"
    )
    assert _run([modelgen, "validate", "my_pendulum.yaml"], work).returncode == 0

    docs = _run(
        [str(venv / "bin" / "python"), "-c", "import modelgen.bundled as b; print(b.docs_dir())"],
        work,
    )
    assert sorted(os.listdir(docs.stdout.strip())) == sorted(os.listdir(ROOT / "docs"))

    drawn = _run([modelgen, "draw", "quarter_car", "--format", "svg"], work)
    assert drawn.returncode == 0, drawn.stderr
    assert drawn.stdout == (ROOT / "tests" / "golden" / "quarter_car.svg").read_text("utf-8")
