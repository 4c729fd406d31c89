"""The docs show the code as it is: schema file, element reference, README example output."""

from __future__ import annotations

import importlib.util
import os
import re
import sys

from tests.conftest import ROOT

_spec = importlib.util.spec_from_file_location("make_docs", ROOT / "scripts" / "make_docs.py")
assert _spec is not None and _spec.loader is not None
make_docs = importlib.util.module_from_spec(_spec)
sys.modules["make_docs"] = make_docs
_spec.loader.exec_module(make_docs)
FIX = "run: python scripts/make_docs.py"


def test_assignment_schema_file_is_current() -> None:
    current = (ROOT / "docs" / "assignment.schema.json").read_text(encoding="utf-8")
    assert current == make_docs.assignment_schema_text(), FIX


def test_schema_file_is_current() -> None:
    assert (ROOT / "docs" / "spec.schema.json").read_text() == make_docs.schema_text(), FIX


def test_element_reference_is_current() -> None:
    current = (ROOT / "docs" / "spec.md").read_text()
    assert make_docs.spec_doc(current) == current, FIX


def test_readme_output_is_the_real_one(monkeypatch) -> None:
    monkeypatch.chdir(ROOT)
    current = (ROOT / "README.md").read_text()
    assert make_docs.readme(current) == current, FIX
    assert "    m q'' + b q' + k q = u + d" in current


def test_readme_starts_with_two_setup_commands() -> None:
    text = (ROOT / "README.md").read_text()
    block = re.search(r"```sh\n(.*?)```", text, re.S)
    assert block is not None and text.index("```sh") < text.index("\n\n", 12) + 2
    commands = block.group(1).strip().splitlines()
    assert len(commands) == 2
    assert commands[0].endswith("modelgen derive models/mass_spring_damper.yaml")
    ci = (ROOT / ".ci" / "run").read_text()
    # The same steps in the same order; .ci/run may run checks (lint-imports) between them.
    steps = [step.strip() for step in commands[1].split("&&")]
    places = [ci.find(step) for step in steps]
    assert -1 not in places and places == sorted(places), (
        ".ci/run must run the README's test command"
    )


def test_every_registered_element_is_documented() -> None:
    from modelgen.elements import element_types

    text = (ROOT / "docs" / "spec.md").read_text()
    for name in element_types():
        assert f"`{name}`" in text


def test_bundled_models_are_listed_in_readme() -> None:
    text = (ROOT / "README.md").read_text()
    for file in os.listdir(ROOT / "models"):
        if file.endswith(".yaml"):
            assert f"`{file[:-5]}`" in text, file


def test_architecture_page_is_current() -> None:
    spec = importlib.util.spec_from_file_location(
        "make_architecture", ROOT / "scripts" / "make_architecture.py"
    )
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    current = (ROOT / "docs" / "architecture.md").read_text(encoding="utf-8")
    assert module.page() == current, "run: python scripts/make_architecture.py"


def test_cli_md_is_generated_from_the_app() -> None:
    import subprocess
    import sys

    result = subprocess.run(
        [sys.executable, "scripts/make_cli_docs.py", "--check"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=False,
    )
    assert (result.returncode, result.stdout) == (0, "")


def test_readme_names_every_extra_after_the_setup_commands() -> None:
    import tomllib

    extras = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"][
        "optional-dependencies"
    ]
    text = (ROOT / "README.md").read_text()
    table = text[text.index("Extras, installed as") : text.index("A plain `pip install .`")]
    assert text.index("Extras, installed as") < text.index("\n## ")
    names = re.findall(r"^\| `(\w+)` \|", table, re.M)
    assert sorted(names) == sorted(extras)


def test_drawings_in_docs_are_current() -> None:
    """docs/drawings/ holds every bundled model's figure as modelgen draw makes it."""
    import subprocess
    import sys

    result = subprocess.run(
        [sys.executable, "scripts/make_drawings.py", "--check"],
        cwd=ROOT,
        capture_output=True,
        text=True,
        check=False,
    )
    assert (result.returncode, result.stdout) == (0, "")
    assert sorted(p.stem for p in (ROOT / "docs" / "drawings").glob("*.svg")) == sorted(
        p.stem for p in (ROOT / "models").glob("*.yaml")
    )
