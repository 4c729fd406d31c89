"""Simulation: the MSD's step and impulse responses against their closed forms (to 1e-6),
initial conditions, a base-excitation jump, CSV and plots, and the missing-extra message."""

from __future__ import annotations

import math
import os
import sys
from pathlib import Path

import pytest
import sympy
from typer.testing import CliRunner

from modelgen.api import build
from modelgen.errors import ModelgenError
from modelgen.expr import symbols

try:
    import scipy  # noqa: F401
except ImportError:  # pragma: no cover - exercised only without the sim extra
    if not os.environ.get("CI"):
        pytest.skip(
            "the sim extra (numpy, scipy, matplotlib) is not installed", allow_module_level=True
        )

from modelgen.analysis.simulate.response import MissingValues, simulate
from modelgen.cli.flags import simulate_flags

MODELS = Path(__file__).resolve().parent.parent / "models"
MSD = os.fspath(MODELS / "mass_spring_damper.yaml")
VALUES = ["m=1", "k=4", "b=0.5"]
ZETA, WN = 0.5 / (2 * math.sqrt(4.0)), 2.0
WD = WN * math.sqrt(1 - ZETA**2)


def cli(*args: str):  # type: ignore[no-untyped-def]
    from modelgen.cli import app

    return CliRunner().invoke(app, list(args), catch_exceptions=False)


def step_response(t: float) -> float:
    """q(t) of m q'' + b q' + k q = 1 from rest: (1/k)(1 - e^(-ζωn t)(cos ωd t + ...))."""
    decay = math.exp(-ZETA * WN * t)
    return (1 - decay * (math.cos(WD * t) + ZETA * WN / WD * math.sin(WD * t))) / 4.0


def test_msd_step_matches_the_closed_form() -> None:
    result = simulate_flags(build(MSD), VALUES, ["u=step"], t_end=10, samples=1001)
    assert result.columns == ("t", "q", "q'", "y")
    assert len(result.rows) == 1001 and result.rows[-1][0] == 10.0
    error = max(abs(q - step_response(t)) for t, q in zip(result.column("t"), result.column("q")))
    assert error < 1e-6
    assert result.column("y") == result.column("q")


def test_msd_impulse_matches_the_closed_form() -> None:
    result = simulate_flags(build(MSD), VALUES, ["u=impulse"], t_end=10, samples=501)
    expected = [math.exp(-ZETA * WN * t) * math.sin(WD * t) / WD for t in result.column("t")]
    assert max(abs(q - e) for q, e in zip(result.column("q"), expected)) < 1e-6
    assert result.rows[0][2] == pytest.approx(1.0)  # q'(0+) = area/m
    assert result.notes == ("the impulse in u at t = 0 makes the states jump",)


def test_delayed_step_and_initial_condition() -> None:
    result = simulate_flags(build(MSD), VALUES, ["u=step(2, 1)"], ["q=0.5"], t_end=6, samples=601)
    free = [
        0.5 * math.exp(-ZETA * WN * t) * (math.cos(WD * t) + ZETA * WN / WD * math.sin(WD * t))
        for t in result.column("t")
    ]
    forced = [2 * step_response(t - 1) if t >= 1 else 0.0 for t in result.column("t")]
    error = max(abs(q - f - g) for q, f, g in zip(result.column("q"), free, forced))
    assert error < 1e-6


def test_sine_and_expression_inputs_agree() -> None:
    model = build(MSD)
    sine = simulate_flags(model, VALUES, ["u=sine(1, 2)"], t_end=5, samples=101)
    written = simulate_flags(model, VALUES, ["u=sin(2*t)"], t_end=5, samples=101)
    assert max(abs(a - b) for a, b in zip(sine.column("q"), written.column("q"))) < 1e-9


BASE = """\
name: base_damper
domain: translational
parameters: {m: {unit: kg}, b: {unit: N*s/m}}
inputs: {y: {unit: m, description: base position}}
coordinates: {x: {body: mass, inertia: m}}
elements: [{type: damper, b: b, between: [x, y]}]
outputs: {z: x}
"""


def test_step_of_a_moving_base_jumps_the_velocity(tmp_path: Path) -> None:
    path = tmp_path / "base.yaml"
    path.write_text(BASE, encoding="utf-8")
    result = simulate_flags(
        build(os.fspath(path)), ["m=2", "b=4"], ["y=step"], t_end=3, samples=301
    )
    # m x'' = -b (x' - y'): the step in y is an impulse b of force, x'(0+) = b/m.
    expected = [1 - math.exp(-2 * t) for t in result.column("t")]
    assert max(abs(x - e) for x, e in zip(result.column("x"), expected)) < 1e-6
    assert result.column("x'")[0] == pytest.approx(2.0)


def test_pendulum_swings_about_its_stable_equilibrium() -> None:
    pendulum = os.fspath(MODELS / "pendulum.yaml")
    result = simulate_flags(
        build(pendulum),
        ["J=1", "b=0", "m=1", "l=1", "g=1"],
        [],
        ["theta=0.01"],
        t_end=2 * math.pi,
        samples=201,
    )
    # Small swings have period 2π sqrt(J/(m g l)) = 2π.
    assert result.column("theta")[-1] == pytest.approx(0.01, abs=1e-6)


def test_csv_text() -> None:
    result = simulate_flags(build(MSD), VALUES, ["u=step"], t_end=1, samples=3)
    lines = result.csv().splitlines()
    assert lines[0] == "t,q,q',y"
    assert lines[1] == "0,0,0,0"
    assert len(lines) == 4 and lines[3].startswith("1,")


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"params": ["m=1"]}, "no value for b, k: give each with --param (e.g. --param b=1)"),
        (
            {"params": VALUES, "inputs": ["w=step"]},
            ("'w' is not an input or disturbance of this model; choose from u, d"),
        ),
        (
            {"params": VALUES, "inputs": ["u=step(1, 2, 3)"]},
            ("step takes at most 2 arguments (amplitude, start)"),
        ),
        (
            {"params": VALUES, "inputs": ["u=q"]},
            ("'q' is a coordinate; a value here may use parameters, numbers, pi and t only"),
        ),
        (
            {"params": VALUES, "method": "Euler"},
            ("unknown method 'Euler'; use one of LSODA, RK45, DOP853, Radau, BDF"),
        ),
        ({"params": VALUES, "t_end": -1.0}, "--t must be a positive end time, not -1.0"),
        (
            {"params": VALUES, "initial": ["u=1"]},
            ("'u' cannot be set here; --ic takes one of q, q', x1, x2"),
        ),
    ],
)
def test_error_simulate(kwargs: dict, message: str) -> None:  # type: ignore[type-arg]
    with pytest.raises(ModelgenError) as caught:
        simulate_flags(build(MSD), **kwargs)
    assert caught.value.message == message


def test_core_takes_mappings_and_names_quantities() -> None:
    model = build(MSD)
    m, k, b = (symbols.parameter(n) for n in ("m", "k", "b"))
    values = {m: sympy.Integer(1), k: sympy.Integer(4), b: sympy.Rational(1, 2)}
    free = simulate(model, values, initial={symbols.signal("q"): sympy.Float(0.5)}, t_end=1)
    assert free.column("q")[0] == 0.5
    with pytest.raises(MissingValues) as caught:
        simulate(model, {m: sympy.Integer(1)})
    assert caught.value.names == ("b", "k")
    assert caught.value.message == "no value for b, k: give each parameter a number"
    with pytest.raises(ModelgenError) as caught:
        simulate(model, values, t_end=-1.0)
    assert caught.value.render() == "error: the end time must be positive (below 1e12 s), not -1.0"


def test_cli_simulate_writes_csv_and_plots(tmp_path: Path) -> None:
    pytest.importorskip("matplotlib")
    png, svg, csv = (os.fspath(tmp_path / name) for name in ("r.png", "r.svg", "r.csv"))
    args = [
        "simulate",
        MSD,
        "--param",
        "m=1",
        "--param",
        "k=4",
        "--param",
        "b=0.5",
        "--input",
        "u=step",
        "--t",
        "10",
    ]
    result = cli(*args, "--plot", png, "--csv", csv)
    assert result.exit_code == 0, result.stderr
    assert Path(png).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert Path(csv).read_text().startswith("t,q,q',y\n0,0,0,0\n0.02,")
    first = Path(png).read_bytes()
    assert cli(*args, "--plot", png).exit_code == 0
    assert Path(png).read_bytes() == first  # reproducible
    assert cli(*args, "--plot", svg).exit_code == 0
    assert Path(svg).read_text().lstrip().startswith("<?xml")
    printed = cli(*args, "--samples", "3")
    assert printed.stdout.splitlines()[0] == "t,q,q',y"
    bad = cli(*args, "--plot", os.fspath(tmp_path / "r.jpg"))
    assert bad.exit_code == 2 and "--plot writes .png or .svg files, not 'r.jpg'" in bad.stderr


def test_error_missing_extra(monkeypatch: pytest.MonkeyPatch) -> None:
    from modelgen.analysis.simulate import response as module

    monkeypatch.setitem(sys.modules, "scipy", None)
    with pytest.raises(ModelgenError) as caught:
        module.require_sim()
    assert caught.value.message == (
        "simulation needs numpy and scipy: install modelgen[sim] (pip install 'modelgen[sim]')"
    )
    monkeypatch.setitem(sys.modules, "matplotlib", None)
    from modelgen.render.plot import plot_response

    with pytest.raises(ModelgenError, match="plotting needs matplotlib"):
        plot_response(("t", "y"), ((0.0, 0.0),), "out.png", ["y"], "title")
