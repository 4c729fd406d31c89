"""Regenerate the golden outputs of every bundled model: tests/golden/<model>.txt, .json, .tex,
and the drawing .svg.

Run from anywhere: ``python scripts/regenerate_golden.py`` (or with model names to regenerate
only those). Golden files are never edited by hand; review the diff, then commit it.
"""

from __future__ import annotations

import os
import pathlib
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
MODELS = ROOT / "models"
GOLDEN = ROOT / "tests" / "golden"
# Golden suffix -> the command line that produces it (SPEC is the model's path).
FORMATS = {
    "txt": ["derive", "SPEC", "--plain"],
    "json": ["derive", "SPEC", "--format", "json"],
    "tex": ["latex", "SPEC", "--standalone"],
    "svg": ["draw", "SPEC", "--format", "svg"],
}


def bundled_models() -> list[str]:
    return sorted(path.stem for path in MODELS.glob("*.yaml"))


def command(model: str, suffix: str) -> list[str]:
    """The modelgen arguments for one golden file; the spec path is relative to the checkout,
    so that any path printed in the output does not depend on where the checkout lives."""
    spec = f"models/{model}.yaml"
    return [spec if arg == "SPEC" else arg for arg in FORMATS[suffix]]


def render(model: str, suffix: str) -> str:
    """Run the real command in-process (what `modelgen ARGS > FILE` writes) and return stdout."""
    from typer.testing import CliRunner

    from modelgen.cli import app

    previous = os.getcwd()
    os.chdir(ROOT)
    try:
        result = CliRunner().invoke(app, command(model, suffix), env={"NO_COLOR": "1"})
    finally:
        os.chdir(previous)
    if result.exit_code != 0:
        raise RuntimeError(
            f"modelgen {' '.join(command(model, suffix))} exited with "
            f"{result.exit_code}:\n{result.output}"
        )
    return result.stdout


def golden_path(model: str, suffix: str) -> pathlib.Path:
    return GOLDEN / f"{model}.{suffix}"


def main(argv: list[str]) -> int:
    models = argv or bundled_models()
    unknown = sorted(set(models) - set(bundled_models()))
    if unknown:
        sys.stderr.write(f"error: no bundled model {', '.join(unknown)} in {MODELS}\n")
        return 2
    GOLDEN.mkdir(parents=True, exist_ok=True)
    changed = 0
    for model in models:
        for suffix in FORMATS:
            path = golden_path(model, suffix)
            text = render(model, suffix)
            old = path.read_text(encoding="utf-8") if path.exists() else None
            if old != text:
                path.write_text(text, encoding="utf-8", newline="\n")
                changed += 1
                print(f"{'wrote' if old is None else 'updated'} {path.relative_to(ROOT)}")
    bundled = set(bundled_models())
    for stale in sorted(GOLDEN.glob("*.*")):
        if stale.suffix[1:] in FORMATS and stale.stem not in bundled:
            print(
                f"note: {stale.relative_to(ROOT)} has no bundled model; remove it if the "
                "model was deleted"
            )
    print(f"{changed} golden file(s) changed, {len(models) * len(FORMATS)} checked")
    return 0


if __name__ == "__main__":
    sys.path.insert(0, str(ROOT))
    raise SystemExit(main(sys.argv[1:]))
