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
        (
            {"params": VALUES, "t_end": -1.0},
            "--t must be a positive end time (1e-12 s to below 1e12 s), not -1.0",
        ),
        (  # the solver's steps underflowed and it never finished
            {"params": VALUES, "t_end": 1e-200},
            "--t must be a positive end time (1e-12 s to below 1e12 s), not 1e-200",
        ),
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
    assert (
        caught.value.render()
        == "error: the end time must be from 1e-12 s to below 1e12 s, not -1.0"
    )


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


def test_plot_axes_are_labelled_with_units() -> None:
    from modelgen.analysis.units.consistency import quantity_units
    from modelgen.api import build
    from modelgen.render.plot import curve_label, y_label

    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    units = quantity_units(build(os.path.join(root, "models", "rlc_series.yaml")))
    assert units == {"x1": "C", "x2": "A", "y": "V"}
    assert (curve_label("x2", units), y_label(["y"], units)) == ("x2 [A]", "y [V]")
    assert y_label(["x1", "x2"], units) == "value (units in the legend)"
    assert y_label(["x1", "x2"], {"x1": "m", "x2": "m"}) == "x1, x2 [m]"
    assert curve_label("theta", {}) == "θ"


TANK = """name: tank
description: a draining tank, A h' = q_in - a sqrt(2 g h)
parameters:
  A: {value: 1}
  a: {value: 0.1}
  g: {value: 9.81}
inputs:
  q_in: {unit: m^3/s}
coordinates:
  h: {description: level, unit: m}
equations:
  - "A*h' = q_in - a*sqrt(2*g*h)"
outputs:
  y: h
"""


def test_leaving_the_domain_stops_with_the_samples_up_to_there(tmp_path: Path) -> None:
    """Torricelli's tank from h = 1 m: sqrt(h) = 1 - c t, c = a sqrt(2 g) / (2 A), so it is empty
    at T = 1/c = 4.515 s; past that the level the solver tries is negative under the sqrt."""
    path = tmp_path / "tank.yaml"
    path.write_text(TANK, encoding="utf-8")
    result = cli("simulate", os.fspath(path), "--ic", "h=1", "--t", "20", "--samples", "41")
    assert result.exit_code == 1
    c = 0.1 * math.sqrt(2 * 9.81) / 2
    rows = [list(map(float, line.split(","))) for line in result.stdout.splitlines()[1:]]
    assert rows and all(t < 1 / c + 0.5 for t, *_ in rows)
    for t, h, y in rows:
        if t < 4:
            assert h == pytest.approx((1 - c * t) ** 2, abs=1e-6) and y == h
    head, _, rest = result.stderr.partition(": error: the state left the model's domain at t = ")
    assert head == os.fspath(path) + ":1:1"
    when, _, where = rest.partition(": ")
    assert 1 / c <= float(when) < 1 / c + 0.5
    assert where.startswith("h = -") and where.endswith(" under sqrt\n")
    assert "lambdify" not in result.stderr and "Warning" not in result.stderr


def test_an_input_that_overflows_stops_at_its_time() -> None:
    """exp(exp(t)) passes the largest float where exp(t) > 709.78, at t = ln(709.78) = 6.565."""
    result = cli("simulate", MSD, *(f"-p{v}" for v in VALUES), "-i", "u=exp(exp(t))")
    assert result.exit_code == 1
    prefix = "--input: error: the input u has no finite value at t = "
    assert result.stderr.startswith(prefix)
    assert math.log(709.78) <= float(result.stderr[len(prefix) :]) < 6.6
    last = float(result.stdout.splitlines()[-1].split(",")[0])
    assert 6.5 <= last < 6.6  # every sample up to there is written


@pytest.mark.parametrize("zero", ["0", "0.0", "-0.0"])
def test_a_zero_mass_is_refused(zero: str) -> None:
    """A float zero is named too (sympy >= 1.13 holds Float(0.0) != 0)."""
    result = cli("simulate", MSD, "-p", f"m={zero}", "-p", "b=1", "-p", "k=1")
    assert (result.exit_code, result.stdout) == (2, "")
    assert result.stderr == (
        "--param: error: the equation of x2' is undefined with these parameter values "
        "(m = 0): it divides by zero; give the parameters values that keep the model defined, "
        "or derive the limiting case with --set m=0 (a zero mass, inertia, inductance or "
        "capacitance removes a derivative: the order drops)\n"
    )


def test_coulomb_friction_step_runs() -> None:
    """sgn(q') in f, DiracDelta(q') in its Jacobian: a unit step on m = k = 1 with Coulomb
    friction F0 = 0.1. Each half swing is a cosine about u - F0 sgn(q') = 0.9 or 1.1, so from
    rest at 0 the body reaches 1.8 at t = pi and turns back at 0.4 at t = 2 pi."""
    model = os.fspath(MODELS / "coulomb_friction.yaml")
    result = cli("simulate", model, "-p", "m=1", "-p", "k=1", "-p", "F0=0.1", "-i", "u=step")
    assert result.exit_code == 0, result.stderr
    rows = [list(map(float, line.split(","))) for line in result.stdout.splitlines()[1:]]
    assert all(math.isfinite(v) for row in rows for v in row)
    assert max(q for t, q, *_ in rows if t < 5) == pytest.approx(1.8, abs=1e-3)
    assert min(q for t, q, *_ in rows if 4 < t < 8) == pytest.approx(0.4, abs=1e-3)
