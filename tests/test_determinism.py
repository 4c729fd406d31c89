"""The same spec gives byte-identical text, LaTeX and JSON in every run, whatever PYTHONHASHSEED.

String hashing changes set and dict-of-set iteration order between interpreters, so each seed
runs in its own interpreter: one subprocess per seed renders every bundled model in all
formats through the Python API (``python tests/test_determinism.py --render``), and the
outputs are compared byte for byte.
"""

from __future__ import annotations

import difflib
import hashlib
import json
import os
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
MODELS = sorted((ROOT / "models").glob("*.yaml"))
SEEDS = ("0", "1", "2718281828")


def render_all() -> dict[str, dict[str, str]]:
    """Every bundled model in every output format (the CLI's renderers, no terminal)."""
    from modelgen.api import build
    from modelgen.render import json_output as json_render
    from modelgen.render import text as text_render
    from modelgen.render.document import plain
    from modelgen.render.latex_document import equations_latex, standalone_latex

    outputs: dict[str, dict[str, str]] = {}
    for path in MODELS:
        model = build(os.fspath(path))
        outputs[path.stem] = {
            "derive.txt": plain(text_render.derive_sections(model)),
            "classify.txt": plain(text_render.classify_sections(model)),
            "state.txt": plain(text_render.state_sections(model)),
            "derive.json": json_render.derive_json(model),
            "state.json": json_render.state_json(model),
            "equations.tex": equations_latex(model),
            "standalone.tex": standalone_latex(model),
        }
    return outputs


def run_seed(seed: str) -> dict[str, dict[str, str]]:
    done = subprocess.run(
        [sys.executable, __file__, "--render"],
        capture_output=True,
        check=False,
        timeout=300,
        cwd=ROOT,
        env={**os.environ, "PYTHONHASHSEED": seed},
    )
    assert done.returncode == 0, done.stderr.decode("utf-8", "replace")[-3000:]
    return json.loads(done.stdout.decode("utf-8"))


@pytest.fixture(scope="module")
def renders() -> dict[str, dict[str, dict[str, str]]]:
    with ThreadPoolExecutor(2) as pool:
        return dict(zip(SEEDS, pool.map(run_seed, SEEDS)))


def test_every_model_rendered(renders: dict[str, dict[str, dict[str, str]]]) -> None:
    for seed, outputs in renders.items():
        assert sorted(outputs) == [path.stem for path in MODELS], seed
        assert all(text for formats in outputs.values() for text in formats.values())


@pytest.mark.parametrize("model", [path.stem for path in MODELS])
def test_byte_identical_across_hash_seeds(
    model: str, renders: dict[str, dict[str, dict[str, str]]]
) -> None:
    first, *others = SEEDS
    reference = renders[first][model]
    for seed in others:
        for name, text in renders[seed][model].items():
            if text != reference[name]:
                diff = "\n".join(
                    list(
                        difflib.unified_diff(
                            reference[name].splitlines(),
                            text.splitlines(),
                            f"seed {first}",
                            f"seed {seed}",
                            lineterm="",
                        )
                    )[:40]
                )
                pytest.fail(
                    f"{model} {name} differs between PYTHONHASHSEED={first} and {seed}:\n{diff}"
                )


def test_same_interpreter_renders_twice_alike() -> None:
    """Within one run, rendering again (caches warm) changes nothing either."""
    from modelgen.api import build
    from modelgen.render.json_output import derive_json
    from modelgen.render.latex_document import standalone_latex

    path = os.fspath(ROOT / "models" / "quarter_car.yaml")
    first = [derive_json(build(path)), standalone_latex(build(path))]
    again = [derive_json(build(path)), standalone_latex(build(path))]
    assert [hashlib.sha256(t.encode()).hexdigest() for t in first] == [
        hashlib.sha256(t.encode()).hexdigest() for t in again
    ]


if __name__ == "__main__" and sys.argv[1:] == ["--render"]:
    sys.path.insert(0, os.fspath(ROOT))
    sys.stdout.write(json.dumps(render_all()))
