"""The command matrix: every command, with its main options, over every bundled model (and,
marked slow, every spec of the hostile corpus), each in its own process and empty folder. None
may exit 3 (an internal error) or print a traceback, none may write anything but the file its
-o names, and the input must come out byte for byte. Plus hypothesis-generated valid specs
(random chains, ladders, nonlinear laws, time-varying parameters) through every command.

The runs reuse the hostile corpus's runner (one warm interpreter forks a child per run, under
500 MB and 5 s); each run has MODELGEN_TIME_LIMIT=4, so a slow one stops with its own located
message instead of being killed.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st
from test_hostile import CORPUS, MODELS, Case, Outcome, run_all

# (name, arguments, the file its -o writes): {path} is the spec's copy in the run's folder.
COMMANDS = (
    ("validate", "validate {path}", ""),
    ("derive", "derive {path}", ""),
    ("derive-json", "derive {path} -f json -o out.json", "out.json"),
    ("classify-json", "classify {path} -f json", ""),
    ("state", "state {path} --plain", ""),
    ("latex", "latex {path} -o out.tex", "out.tex"),
    ("latex-standalone", "latex {path} --standalone", ""),
    ("units", "units {path} -f json", ""),
    ("linearize", "linearize {path}", ""),
    ("equilibria", "linearize {path} --equilibria", ""),
    ("tf", "tf {path} -f json", ""),
    ("analog", "analog {path} --to electrical -o twin.yaml", "twin.yaml"),
    ("simulate", "simulate {path} --t 1 --samples 11 --csv out.csv", "out.csv"),
    ("check", "check {path} --order 2 --classification LTI --report r.json", "r.json"),
)
BUNDLED = sorted(MODELS.glob("*.yaml"))
HOSTILE = sorted(p for p in CORPUS.iterdir() if p.suffix == ".yaml")
ENV = ("MODELGEN_TIME_LIMIT=4",)


def cases(specs: list[Path]) -> list[Case]:
    return [
        Case(
            name=f"{spec.stem}--{name}",
            input_file=spec,
            args=args,
            exit_code=0,
            stderr="",
            env=ENV,
        )
        for spec in specs
        for name, args, _ in COMMANDS
    ]


def problems(outcomes: dict[str, Outcome]) -> list[str]:
    """What went wrong in each run (empty: the matrix holds)."""
    written = {name: output for name, _, output in COMMANDS}
    found = []
    for name, outcome in sorted(outcomes.items()):
        command = name.rpartition("--")[2]
        allowed = {"input.yaml", written[command]} - {""}
        if outcome.code is None:
            found.append(f"{name}: killed after 5 s")
        elif outcome.code not in (0, 1, 2):
            found.append(f"{name}: exit {outcome.code}: {outcome.stderr[-300:]}")
        if "Traceback" in outcome.stderr or "internal error" in outcome.stderr:
            found.append(f"{name}: {outcome.stderr[-300:]}")
        extra = set(outcome.folder_files) - allowed
        if extra:
            found.append(f"{name}: wrote {sorted(extra)}")
        if "input.yaml" in outcome.changed:
            found.append(f"{name}: changed its input")
    return found


# Defects the matrix found in code outside issue 13, still open: reported as an expected failure
# (the rest of the matrix must hold), and the test passes again once they are fixed.
KNOWN: dict[str, str] = {}


def test_every_command_on_every_bundled_model() -> None:
    outcomes = run_all(cases(BUNDLED))
    assert len(outcomes) == len(BUNDLED) * len(COMMANDS)
    found = problems(outcomes)
    known = [p for p in found if p.partition(":")[0] in KNOWN]
    assert [p for p in found if p not in known] == []
    if known:
        pytest.xfail("; ".join(sorted({KNOWN[p.partition(":")[0]] for p in known})))
    # The matrix means something: most runs succeed, and every command succeeds somewhere.
    for name, _, _ in COMMANDS:
        codes = [o.code for key, o in outcomes.items() if key.endswith(f"--{name}")]
        assert 0 in codes or name in ("simulate", "check"), (name, codes)


@pytest.mark.slow
def test_every_command_on_every_hostile_spec() -> None:
    outcomes = run_all(cases(HOSTILE))
    assert len(outcomes) == len(HOSTILE) * len(COMMANDS)
    assert problems(outcomes) == []


# ----- hypothesis: valid specs of random structure through every command -------------------
LAWS = ("k{i}*delta", "k{i}*delta + k{i}*delta^3", "k{i}*sin(delta)", "k{i}*delta*abs(delta)")


@st.composite
def chain_spec(draw: st.DrawFn) -> str:
    """A chain of 1-4 masses with springs (linear or not), dampers, a force, sometimes a
    time-varying mass or stiffness and a weight."""
    n = draw(st.integers(1, 4))
    varying = draw(st.booleans())
    lines = ["name: chain", "parameters:"]
    lines += [f"  m{i}: {{value: {draw(st.integers(1, 9))}}}" for i in range(1, n + 1)]
    lines += [f"  k{i}: {{value: {draw(st.integers(1, 9))}}}" for i in range(1, n + 2)]
    lines += [f"  b{i}: {{value: 0.{draw(st.integers(1, 9))}}}" for i in range(1, n + 1)]
    if varying:
        lines.append("  c: {value: 1 + 0.1*sin(t), time_varying: true}")
    lines += ["  g: {value: 9.81}", "inputs:", "  u: {unit: N}", "coordinates:"]
    lines += [f"  q{i}: {{body: body{i}, inertia: m{i}}}" for i in range(1, n + 1)]
    lines.append("elements:")
    ends = ["ground", *(f"q{i}" for i in range(1, n + 1))]
    for i in range(1, n + 1):
        law = draw(st.sampled_from(LAWS)).format(i=i)
        lines.append(f'  - {{type: spring, law: "{law}", between: [{ends[i]}, {ends[i - 1]}]}}')
        if draw(st.booleans()):
            damping = f"b{i}*c" if varying else f"b{i}"
            lines.append(f'  - {{type: damper, b: "{damping}", between: [{ends[i]}, ground]}}')
    if draw(st.booleans()):
        lines.append(f"  - {{type: weight, on: q{n}, g: g}}")
    lines += [f"  - {{type: force, value: u, on: q{draw(st.integers(1, n))}}}", "outputs:"]
    lines.append(f"  y: q{n}")
    return "\n".join(lines) + "\n"


@st.composite
def ladder_spec(draw: st.DrawFn) -> str:
    from ladder import ladder_yaml

    return ladder_yaml(
        draw(st.integers(1, 3)), draw(st.booleans()), draw(st.sampled_from(["loop", "node"]))
    )


def run_in_process(folder: Path, spec: Path) -> dict[str, tuple[int, str]]:
    """Every command on ``spec`` in this process (a generated spec is valid: no hostile input
    needs a process of its own), from inside ``folder``; the exit code and standard error."""
    from typer.testing import CliRunner

    from modelgen.cli import app

    runner = CliRunner()
    results = {}
    here = os.getcwd()
    os.chdir(folder)
    try:
        for name, args, _ in COMMANDS:
            line = args.replace("{path}", os.fspath(spec))
            result = runner.invoke(app, line.split(), env={"MODELGEN_TIME_LIMIT": "4"})
            results[name] = (result.exit_code, result.stderr)
    finally:
        os.chdir(here)
    return results


@settings(
    max_examples=10,
    deadline=None,
    phases=[Phase.explicit, Phase.reuse, Phase.generate],  # shrinking 14 commands takes minutes
    print_blob=True,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)
@given(st.one_of(chain_spec(), ladder_spec()))
def test_generated_specs_through_every_command(tmp_path_factory, spec: str) -> None:
    folder = tmp_path_factory.mktemp("generated")
    path = folder / "spec.yaml"
    path.write_text(spec, encoding="utf-8")
    results = run_in_process(folder, path)
    for name, (code, stderr) in results.items():
        assert code in (0, 1, 2) and "internal error" not in stderr, (name, code, stderr, spec)
    for name in ("validate", "derive", "derive-json", "state", "latex"):
        assert results[name][0] in (0, 1), (name, results[name], spec)
    assert path.read_text(encoding="utf-8") == spec
    written = {output for _, _, output in COMMANDS} - {""}
    assert set(os.listdir(folder)) <= {"spec.yaml", *written}


# ----- derive -f json reads back: every equation it writes parses to the model's own ---------
NONSMOOTH = (
    (MODELS / "mass_spring_damper.yaml")
    .read_text(encoding="utf-8")
    .replace(
        "value: u, on: q,", 'value: "u + heaviside(t - 1) + sign(q) + abs(q) + min(q, 1)", on: q,'
    )
)


@pytest.mark.parametrize("spec", [*(p.stem for p in BUNDLED), "nonsmooth"], ids=lambda name: name)
def test_derive_json_round_trips_through_the_parser(spec: str, tmp_path: Path) -> None:
    import json

    import sympy
    from typer.testing import CliRunner

    from modelgen.api import build
    from modelgen.cli import app
    from modelgen.expr import symbols
    from modelgen.expr.build import build_equation, build_expression
    from modelgen.expr.namespace import signal_entry

    path = MODELS / f"{spec}.yaml"
    if spec == "nonsmooth":
        path = tmp_path / "nonsmooth.yaml"
        path.write_text(NONSMOOTH, encoding="utf-8")
    result = CliRunner().invoke(app, ["derive", os.fspath(path), "-f", "json"])
    assert result.exit_code == 0, result.stderr
    data = json.loads(result.stdout)
    model = build(os.fspath(path))
    space = model.spec.namespace
    # A rate named in the spec (v of x) is the same signal as x' once read back.
    rates = {
        symbols.signal(name, k): symbols.signal(entry.base, entry.order + k)
        for name, entry in space.entries.items()
        if entry.base and entry.base != name
        for k in range(3)
    }
    for written, equation in zip(data["equations"], model.odes, strict=True):
        left, right = build_equation(f"{written['lhs']} = {written['rhs']}", space)
        expected = (equation.lhs_expr - equation.rhs_expr).xreplace(rates)
        assert sympy.expand(left - right - expected) == 0, written
    states = space.with_entries(
        {s.name: signal_entry("state", s.name, 1) for s in model.state_space.states}
    )
    for written, expected in zip(data["state_space"]["f"], model.state_space.f, strict=True):
        assert sympy.expand(build_expression(written, states) - expected) == 0, written
