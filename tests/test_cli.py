"""The command line: start-up, exit codes, formats, and the bundled-model commands."""

from __future__ import annotations

import json
import os
import subprocess
import sys

import pytest

from tests.conftest import ROOT, model_path


def test_help_does_not_import_sympy() -> None:
    code = (
        "import sys; sys.argv = ['modelgen', '--help']\n"
        "from modelgen.cli import app\n"
        "try:\n    app()\nexcept SystemExit:\n    pass\n"
        "print('sympy' in sys.modules)"
    )
    result = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, cwd=ROOT, check=True
    )
    assert result.stdout.strip().splitlines()[-1] == "False"
    assert "derive" in result.stdout


def test_python_dash_m(tmp_path) -> None:
    result = subprocess.run(
        [sys.executable, "-m", "modelgen", "--version"],
        capture_output=True,
        text=True,
        cwd=ROOT,
        check=False,
    )
    assert result.returncode == 0
    assert result.stdout.startswith("modelgen ")


# Every command: its usage line and the summary its help opens with (wrapped lines joined).
HELP = {
    "validate": (
        "{SPEC}",
        "Check a spec: its YAML, fields, names, expressions, and that it derives. "
        "Exit 2 with every error found.",
    ),
    "schema": (
        "",
        "Print the JSON Schema of the spec format (for yaml-language-server and editors).",
    ),
    "derive": (
        "{SPEC}",
        "Derive the model: summary, quantities, forces per body, ODEs, classification, state form.",
    ),
    "classify": (
        "{SPEC}",
        "Classify the model: order, initial conditions, linearity, smoothness, time variance.",
    ),
    "state": (
        "{SPEC}",
        "The first-order state form x' = f(x,u,d), y = h(x,u,d), and A, B, E, C, D, F if LTI.",
    ),
    "latex": (
        "{SPEC}",
        "LaTeX of the model: ODEs (align), state equations, and matrices (bmatrix) if LTI.",
    ),
    "draw": (
        "{SPEC}",
        "A figure of the system: masses, springs, dampers, discs, circuits, with its signals.",
    ),
    "units": (
        "{SPEC}",
        "Check units: every term of every equation must have the same dimension (exit 1 if not).",
    ),
    "linearize": (
        "{SPEC}",
        "Linearize a smooth model about an operating point, or list its equilibria.",
    ),
    "tf": (
        "{SPEC}",
        "Transfer functions G(s) of an LTI model: lowest terms, poles, zeros, DC gain, ωn, ζ.",
    ),
    "analog": (
        "[SPEC]",
        "Write the analogous spec in another domain (Table 3: m↔J↔L↔I, b↔b_θ↔R, k↔k_θ↔1/C).",
    ),
    "simulate": (
        "{SPEC}",
        "Simulate the response numerically (needs numpy, scipy, matplotlib: the sim extra).",
    ),
    "fit": (
        "{SPEC} {DATA.csv}",
        "Estimate parameters from measured data (exit 1 if not identifiable or not validated).",
    ),
    "check": ("{SPEC}", "Check answers against the model derived from SPEC, naming each fault."),
    "completion": (
        "{SHELL}",
        "Print the shell completion script (commands, options, spec files, bundled names).",
    ),
    "grade": (
        "{ASSIGNMENT} {SUBMISSIONS}",
        "Grade every submission against ASSIGNMENT: points per item, gradebooks, feedback.",
    ),
    "models": ("", "List the bundled models with a one-line description each."),
    "new": (
        "{name}",
        "Write a starter spec, copied from a bundled model, to NAME.yaml (or -o FILE).",
    ),
}


def test_help_covers_every_command(run) -> None:
    from modelgen.cli.groups import GROUPS

    listing = run("--help").stdout.split("-h, --help  Show this message and exit.\n")[1]
    commands = [line.split()[0] for line in listing.splitlines() if line.startswith("  ")]
    assert sorted(commands) == sorted(HELP)
    # In the workflow's order (derive ... | check ... | units ... | models ...), by the table.
    table = [name for _, rows in GROUPS for name, _ in rows if name in HELP]
    assert commands == table
    headings = [line for line in listing.splitlines() if line and not line.startswith(" ")]
    assert headings == [
        f"{heading}:" for heading, rows in GROUPS if {n for n, _ in rows} & set(HELP)
    ]
    # Each description fits the 80-column help on one line.
    assert all(len(line) <= 80 for line in listing.splitlines())


def test_a_command_outside_the_table_is_listed_last() -> None:
    from modelgen.cli.groups import ordered

    assert ordered(["new", "zeta", "derive"]) == [
        (
            "Derive the model",
            [("derive", "ODEs with their derivation, classification, state form")],
        ),
        ("Specs", [("new", "start a spec from a bundled model")]),
        ("Other", [("zeta", None)]),
    ]


@pytest.mark.parametrize("command", sorted(HELP))
def test_every_command_has_help(run, command: str) -> None:
    arguments, summary = HELP[command]
    result = run(command, "--help")
    assert result.exit_code == 0
    assert result.stderr == ""
    lines = result.stdout.splitlines()
    assert lines[0] == f"Usage: modelgen {command} [OPTIONS] {arguments}".rstrip()
    paragraph = lines[2 : lines.index("", 2)]
    assert " ".join(line.strip() for line in paragraph) == summary
    assert "  -h, --help" in result.stdout


def test_usage_error_exits_2(run) -> None:
    result = run("derive")
    assert result.exit_code == 2
    assert "Missing argument 'SPEC'" in result.stderr


def test_derive_plain_text(run) -> None:
    result = run("derive", model_path("mass_spring_damper"), "--plain")
    assert result.exit_code == 0
    lines = result.stdout.splitlines()
    at = lines.index("Governing equations")
    assert lines[at + 2] == "    m q'' + b q' + k q = u + d"
    assert "    x2' = -(k/m) x1 - (b/m) x2 + u/m + d/m" in lines
    assert "verdict: order 2, linear, time-invariant (LTI)" in lines


def test_derive_json_keys_and_determinism(run) -> None:
    first = run("derive", model_path("mass_spring_damper"), "--format", "json").stdout
    second = run("derive", model_path("mass_spring_damper"), "--format", "json").stdout
    assert first == second
    data = json.loads(first)
    assert list(data) == [
        "model",
        "quantities",
        "coordinates",
        "derivation",
        "equations",
        "classification",
        "state_space",
    ]
    assert data["equations"] == [
        {"unknown": "q", "lhs": "m*q'' + b*q' + k*q", "rhs": "u + d", "order": 2}
    ]
    assert data["state_space"]["A"] == [["0", "1"], ["-k/m", "-b/m"]]
    assert data["state_space"]["states"] == [
        {"name": "x1", "meaning": "q"},
        {"name": "x2", "meaning": "q'"},
    ]
    assert data["classification"]["lti"] is True


def test_json_is_identical_across_hash_seeds() -> None:
    outputs = set()
    for seed in ("0", "1", "12345"):
        env = {**os.environ, "PYTHONHASHSEED": seed}
        result = subprocess.run(
            [
                sys.executable,
                "-m",
                "modelgen",
                "derive",
                model_path("quarter_car"),
                "--format",
                "json",
            ],
            capture_output=True,
            text=True,
            cwd=ROOT,
            env=env,
            check=True,
        )
        outputs.add(result.stdout)
    assert len(outputs) == 1


def test_classify_and_state_parts(run) -> None:
    classify = run("classify", model_path("hw3_b"), "--format", "json")
    data = json.loads(classify.stdout)
    assert list(data) == ["model", "equations", "classification"]
    assert data["classification"]["linear"] is False
    state = run("state", model_path("hw3_b"), "--plain")
    assert "no A, B, C, D: the model is not linear time-invariant" in state.stdout


def test_output_file_is_written_atomically(run, tmp_path) -> None:
    target = tmp_path / "out.json"
    result = run("derive", model_path("rotational"), "-f", "json", "-o", str(target))
    assert result.exit_code == 0
    assert json.loads(target.read_text())["equations"][0]["rhs"] == "tau"
    assert [p.name for p in tmp_path.iterdir()] == ["out.json"]


def test_failed_run_leaves_existing_output_alone(run, tmp_path, write_spec) -> None:
    target = tmp_path / "out.json"
    target.write_text("keep me")
    bad = write_spec("name: x\nparameters: [\n")
    result = run("derive", bad, "-f", "json", "-o", str(target))
    assert result.exit_code == 2
    assert target.read_text() == "keep me"


def test_schema_lists_every_element(run) -> None:
    result = run("schema")
    schema = json.loads(result.stdout)
    titles = {v["title"] for v in schema["properties"]["elements"]["items"]["oneOf"]}
    assert sorted(titles) == [
        "angle_damper",
        "angle_spring",
        "body_torque",
        "capacitor",
        "cccs",
        "ccvs",
        "coulomb_friction",
        "current_source",
        "damper",
        "dashpot",
        "dc_motor",
        "flow_source",
        "force",
        "friction",
        "gear",
        "gravity",
        "heat_source",
        "ideal_gear",
        "inductor",
        "inertance",
        "inerter",
        "laminar_resistance",
        "lever",
        "motor",
        "mutual_inductance",
        "opamp",
        "orifice",
        "point_damper",
        "point_force",
        "point_spring",
        "pressure_source",
        "pulley",
        "pump",
        "rack_and_pinion",
        "resistor",
        "rigid_link",
        "rigid_rod",
        "rotational_damper",
        "solenoid",
        "spring",
        "tank",
        "temperature_source",
        "thermal_capacitance",
        "thermal_resistance",
        "torque",
        "torsional_spring",
        "transformer",
        "vccs",
        "vcvs",
        "voltage_source",
        "weight",
    ]
    assert schema["required"] == ["name"]


def test_models_lists_bundled(run) -> None:
    result = run("models")
    names = [line.split()[0] for line in result.stdout.splitlines()]
    bundled = sorted(p[:-5] for p in os.listdir(ROOT / "models") if p.endswith(".yaml"))
    assert names == bundled
    assert any(
        line.startswith("mass_spring_damper ") and "Eq. 8" in line
        for line in result.stdout.splitlines()
    )


def test_new_writes_a_starter(run, tmp_path) -> None:
    target = tmp_path / "my_model.yaml"
    result = run("new", "my_model", "--from", "rotational", "-o", str(target))
    assert result.exit_code == 0
    assert target.read_text().splitlines()[1] == "name: my_model"
    assert run("validate", str(target)).exit_code == 0
    again = run("new", "my_model", "--from", "rotational", "-o", str(target))
    assert again.exit_code == 2
    assert again.stderr == (
        f"--output: error: {target} exists; choose another name or remove it first\n"
    )


def test_new_unknown_model(run, tmp_path) -> None:
    result = run("new", "x", "--from", "rotationl", "-o", str(tmp_path / "x.yaml"))
    assert result.exit_code == 2
    names = ", ".join(sorted(p[:-5] for p in os.listdir(ROOT / "models") if p.endswith(".yaml")))
    assert result.stderr == (
        "rotationl: error: no such file, nor a bundled model; did you mean 'rotational'? "
        f"(bundled: {names})\n"
    )


@pytest.mark.parametrize(
    "name", sorted(p[:-5] for p in os.listdir(ROOT / "models") if p.endswith(".yaml"))
)
def test_every_bundled_model_derives(run, name: str) -> None:
    from modelgen.api import build
    from modelgen.render.equations import ModelPrinter

    result = run("derive", model_path(name), "--plain")
    assert result.exit_code == 0, result.stderr
    assert result.stderr == ""
    # The CLI prints the very equations the library derives, in display form.
    model = build(model_path(name))
    show = ModelPrinter(model, display=True)
    lines = result.stdout.splitlines()
    at = lines.index("Governing equations")
    printed = lines[at + 2 : lines.index("", at)]
    if model.classification.static:  # no ODE: the outputs' algebraic equations
        assert printed[1:] == [f"    {line}" for line in show.static_equations()]
        return
    assert printed == [f"    {' = '.join(show.ode(ode))}" for ode in model.odes]
