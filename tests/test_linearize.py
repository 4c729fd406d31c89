"""Linearization and equilibria: the pendulum about θ = 0 and θ = π, nonsmooth models, and the
operating-point syntax; --set limiting cases."""

from __future__ import annotations

import math
import os
from pathlib import Path

import pytest
import sympy
from typer.testing import CliRunner

from modelgen.analysis.equilibria import equilibria
from modelgen.analysis.linearize import LinearizeError, linear_odes, linearize
from modelgen.analysis.model import analyse
from modelgen.analysis.stability import stability
from modelgen.analysis.substitute import apply_settings, settings_map
from modelgen.analysis.terms import join_terms
from modelgen.api import build
from modelgen.errors import ModelgenError
from modelgen.expr import symbols
from modelgen.expr.printer import SyntaxPrinter
from modelgen.laws import derive
from modelgen.laws.derivation import Derivation
from modelgen.spec.load import load_spec

MODELS = Path(__file__).resolve().parent.parent / "models"
J, b, m, g, l = (symbols.parameter(n) for n in ("J", "b", "m", "g", "l"))
theta, theta_rate, u = symbols.signal("theta"), symbols.signal("theta", 1), symbols.signal("u")


def model(name: str):  # type: ignore[no-untyped-def]
    return build(os.fspath(MODELS / f"{name}.yaml"))


def cli(*args: str):  # type: ignore[no-untyped-def]
    from modelgen.cli import app

    return CliRunner().invoke(app, list(args), catch_exceptions=False)


def no_leftovers(matrix: sympy.MatrixBase) -> bool:
    """No Derivative objects, no time, no state or signal symbols left in a linear matrix."""
    return all(
        not entry.has(sympy.Derivative)
        and not entry.has(symbols.t)
        and not any(
            "'" in s.name or s.name in ("theta", "x1", "x2", "u") for s in entry.free_symbols
        )
        for entry in matrix
    )


def test_pendulum_at_zero() -> None:
    pendulum = model("pendulum")
    linear = linearize(pendulum, ["theta=0"])
    assert linear.matrices["A"] == sympy.Matrix([[0, 1], [-m * g * l / J, -b / J]])
    assert linear.matrices["B"] == sympy.Matrix([[0], [1 / J]])
    assert linear.matrices["C"] == sympy.Matrix([[1, 0]])
    assert linear.matrices["D"] == sympy.Matrix([[0]])
    assert linear.equilibrium
    assert linear.defaulted == (theta_rate, u)
    assert all(no_leftovers(matrix) for matrix in linear.matrices.values())


def test_pendulum_at_pi() -> None:
    pendulum = model("pendulum")
    linear = linearize(pendulum, ["theta=pi", "u=0"])
    assert linear.matrices["A"] == sympy.Matrix([[0, 1], [m * g * l / J, -b / J]])
    assert linear.matrices["B"] == sympy.Matrix([[0], [1 / J]])
    assert linear.equilibrium and all(no_leftovers(mx) for mx in linear.matrices.values())
    printer = SyntaxPrinter(pendulum.order_names, display=True)
    (ode,) = linear_odes(pendulum, linear)
    assert f"{join_terms(ode.lhs, printer)} = {join_terms(ode.rhs, printer)}" == (
        "J δθ'' + b δθ' - m g l δθ = δu"
    )


def test_one_at_with_commas_as_check_takes_it() -> None:
    # "theta=pi, u=0" (check --at's form) is the two assignments; a comma inside a call is not
    # a separator, and a trailing comma ends the list.
    pendulum = model("pendulum")
    both = linearize(pendulum, ["theta=pi, u=0"])
    assert both.matrices == linearize(pendulum, ["theta=pi", "u=0"]).matrices
    assert both.point == linearize(pendulum, ["theta=pi", "u=0"]).point
    inside = linearize(pendulum, ["theta=atan2(1, 1),"])
    assert inside.point == linearize(pendulum, ["theta=pi/4"]).point


def test_not_an_equilibrium() -> None:
    linear = linearize(model("pendulum"), ["theta=pi/2"])
    assert not linear.equilibrium
    assert linear.f0 == (0, -m * g * l / J)
    assert linear.matrices["A"] == sympy.Matrix([[0, 1], [0, -b / J]])


def test_holding_torque_makes_an_equilibrium() -> None:
    linear = linearize(model("pendulum"), ["theta=pi/2", "u=m*g*l"])
    assert linear.equilibrium


def test_pendulum_equilibria() -> None:
    found = equilibria(model("pendulum"), ["u=0"])
    assert [e.states for e in found] == [
        ((theta, 0), (theta_rate, 0)),
        ((theta, sympy.pi), (theta_rate, 0)),
    ]
    assert found[0].stability == "asymptotically stable"
    assert found[1].stability == (
        "unstable (an eigenvalue has a positive real part: unstable also for the nonlinear model)"
    )
    assert found[1].linearization.matrices["A"] == sympy.Matrix([[0, 1], [m * g * l / J, -b / J]])


def test_msd_equilibrium_under_a_constant_force() -> None:
    (found,) = equilibria(model("mass_spring_damper"), ["u=2", "d=1"])
    k = symbols.parameter("k")
    assert found.states == ((symbols.signal("q"), 3 / k), (symbols.signal("q", 1), 0))
    assert found.stability == "asymptotically stable"


def test_hanging_mass_equilibrium_is_the_static_sag() -> None:
    hanging = model("hanging_mass")
    (found,) = equilibria(hanging, [])
    position = found.states[0][1]
    assert position is not None and position != 0 and position.has(symbols.parameter("g"))


def test_stability_of_small_systems() -> None:
    a, c = sympy.symbols("a c", positive=True)
    # an undamped oscillator: ±j sqrt(a) on the axis, which the linearization does not decide
    assert stability(sympy.ImmutableMatrix([[0, 1], [-a, 0]])) == (
        "marginal (eigenvalues on the imaginary axis, none to the right): the linearization "
        "does not decide the stability of the nonlinear model"
    )
    assert stability(sympy.ImmutableMatrix([[0, 1], [0, -a]])) == (
        "marginal (an eigenvalue 0, none to the right): the linearization does not decide the "
        "stability of the nonlinear model"
    )
    assert stability(sympy.ImmutableMatrix([[-a]])) == "asymptotically stable"
    assert stability(sympy.ImmutableMatrix([[a]])).startswith("unstable")
    assert stability(sympy.ImmutableMatrix([[0, 1, 0], [0, 0, 1], [-1, -3, -3]])) == (
        "asymptotically stable"
    )
    assert stability(sympy.ImmutableMatrix([[0, 1], [-a, c - a]])).startswith("unknown")


def test_error_coulomb_friction_kink() -> None:
    friction = model("coulomb_friction")
    with pytest.raises(LinearizeError) as caught:
        linearize(friction, [])
    message = caught.value.message
    lines = (MODELS / "coulomb_friction.yaml").read_text().splitlines()
    line = next(i for i, text in enumerate(lines, 1) if "type: coulomb_friction" in text)
    assert caught.value.location is not None and caught.value.location.line == line
    assert (
        "has a kink or jump where q' = 0, and q' = 0 at this point, so it has no "
        "derivative there (a nonsmooth model, Lecture 2 §6)" in message
    )
    assert message.startswith("cannot linearize at q = 0, q' = 0")


def test_coulomb_friction_while_sliding_is_smooth() -> None:
    linear = linearize(model("coulomb_friction"), ["q'=1"])
    assert any("is smooth near the point (q' > 0)" in note for note in linear.notes)
    assert all(no_leftovers(mx) for mx in linear.matrices.values())


def test_error_equilibria_of_a_nonsmooth_model() -> None:
    with pytest.raises(LinearizeError, match="the model is nonsmooth"):
        equilibria(model("coulomb_friction"), [])


@pytest.mark.parametrize(
    ("at", "message"),
    [
        (
            ["x=0"],
            "--at: error: unknown name 'x'; did you mean 'x2'?; --at takes one of "
            "theta, theta', u, x1, x2\n    x=0\n    ^",
        ),
        (
            ["theta''=0"],
            "--at: error: 'theta''' cannot be set here; --at takes one of theta, "
            "theta', u, x1, x2\n    theta''=0\n    ^^^^^^^",
        ),
        (["theta"], "--at: error: --at takes NAME=VALUE, not 'theta'"),
        (
            ["theta=u"],
            "--at: error: 'u' is an input; a value here may use parameters, numbers, "
            "pi and t only\n    theta=u\n          ^",
        ),
        (["theta=0", "x1=1"], "--at: error: --at gives 'x1' twice\n    x1=1\n    ^^"),
        (["theta+1=0"], "--at: error: the left side must be a name\n    theta+1=0\n    ^^^^^^^"),
    ],
)
def test_error_operating_point(at: list[str], message: str) -> None:
    # A flag has no line and column: the error names the flag, then shows the value with a
    # caret under the place.
    with pytest.raises(ModelgenError) as caught:
        linearize(model("pendulum"), at, "--at")
    assert caught.value.render() == message


def settled(derivation: Derivation, texts: list[str]) -> Derivation:
    """The derivation with ``--set`` texts read and put in, as the CLI does."""
    return apply_settings(derivation, settings_map(derivation.spec, texts, "--set"))


def test_set_limiting_case_undamped() -> None:
    derivation = settled(derive(load_spec(os.fspath(MODELS / "mass_spring_damper.yaml"))), ["b=0"])
    undamped = analyse(derivation)
    printer = SyntaxPrinter(undamped.order_names, display=False)
    (ode,) = undamped.odes
    assert f"{join_terms(ode.lhs, printer)} = {join_terms(ode.rhs, printer)}" == (
        "m*q'' + k*q = u + d"
    )
    assert derivation.notes[-1] == "limiting case: b = 0 (set before deriving)"
    assert [f.label for f in derivation.balances[0].forces if f.element == "damper"] == []


def test_set_expression_of_other_parameters() -> None:
    spec = load_spec(os.fspath(MODELS / "mass_spring_damper.yaml"))
    critical = analyse(settled(derive(spec), ["b=2*sqrt(k*m)"]))
    k, mass = symbols.parameter("k"), symbols.parameter("m")
    assert critical.state_space.matrices is not None
    assert critical.state_space.matrices["A"].get(1, 1) == -2 * sympy.sqrt(k * mass) / mass


@pytest.mark.parametrize(
    ("setting", "message"),
    [
        ("x=0", "--set: error: unknown parameter 'x'\n    x=0\n    ^"),
        ("u=0", "--set: error: 'u' is an input, not a parameter\n    u=0\n    ^"),
        ("b", "--set: error: --set takes NAME=VALUE (b=0, k=4*m), not 'b'"),
        (
            "b=q",
            "--set: error: 'q' is a coordinate; a value here may use parameters, numbers, "
            "pi and t only\n    b=q\n      ^",
        ),
        ("b=1/0", "--set: error: division by zero\n    b=1/0\n        ^"),
        ("b=b+1", "--set: error: the value of 'b' may not use 'b' itself\n    b=b+1\n      ^^^"),
    ],
)
def test_error_set(setting: str, message: str) -> None:
    spec = load_spec(os.fspath(MODELS / "mass_spring_damper.yaml"))
    with pytest.raises(ModelgenError) as caught:
        settled(derive(spec), [setting])
    assert caught.value.render() == message


def test_cli_linearize() -> None:
    result = cli("linearize", os.fspath(MODELS / "pendulum.yaml"), "--at", "theta=pi", "--plain")
    assert result.exit_code == 0
    assert "    J δθ'' + b δθ' - m g l δθ = δu\n" in result.stdout
    assert "    A = [ 0        1    ]\n        [ m g l/J  -b/J ]\n" in result.stdout
    listed = cli(
        "linearize", os.fspath(MODELS / "pendulum.yaml"), "--equilibrium", "u=0", "--plain"
    )
    assert listed.stdout.startswith(
        "Equilibria for u=0\n==================\n1. θ = 0, θ' = 0: asymptotically stable\n"
    )
    assert "2. θ = π, θ' = 0: unstable" in listed.stdout
    kink = cli("linearize", os.fspath(MODELS / "coulomb_friction.yaml"))
    assert kink.exit_code == 2 and "has a kink or jump" in kink.stderr


def test_cli_linearize_json() -> None:
    import json

    result = cli(
        "linearize", os.fspath(MODELS / "pendulum.yaml"), "--at", "theta=pi", "--format", "json"
    )
    data = json.loads(result.stdout)
    assert data["matrices"]["A"] == [["0", "1"], ["m*g*l/J", "-b/J"]]
    assert data["point"] == {"theta": "pi", "theta'": "0", "u": "0"}
    assert data["equilibrium"] is True


TORSIONAL = (
    (MODELS / "pendulum.yaml")
    .read_text(encoding="utf-8")
    .replace(
        "  - {type: torque, value: u, on: theta, label: applied torque u}\n",
        "  - {type: torque, value: u, on: theta, label: applied torque u}\n"
        "  - {type: torsional_spring, k: k_theta, between: [theta, ground]}\n",
    )
    .replace("  l: {", "  k_theta: {description: torsional stiffness, unit: N*m/rad}\n  l: {")
)


def test_equilibria_without_a_closed_form_are_searched(tmp_path: Path) -> None:
    """J θ'' + b θ' + m g l sin θ + k_θ θ = 0 has no closed-form roots: θ = 0 always, and with
    m g l = 9.81, k_θ = 2 the roots of sin θ = -2 θ / 9.81, found numerically and checked."""
    path = tmp_path / "torsional.yaml"
    path.write_text(TORSIONAL, encoding="utf-8")
    sets = [f"--set={v}" for v in ("J=1", "b=0.1", "m=1", "l=1", "k_theta=2")]
    result = cli("linearize", os.fspath(path), "--equilibria", *sets)
    assert result.exit_code == 0, result.stderr
    lines = [line for line in result.stdout.splitlines() if line[:1].isdigit()]
    angles = [float(line.split("θ = ")[1].split(",")[0]) for line in lines]
    assert angles == sorted(angles) and len(angles) == 5 and angles[2] == 0
    for angle in angles:
        assert abs(9.81 * math.sin(angle) + 2 * angle) < 1e-9
    assert angles[3] == pytest.approx(4.15027863712) and angles[4] == pytest.approx(4.85512122513)
    assert [line.split(": ", 1)[1].split(" ")[0] for line in lines] == [
        "asymptotically",
        "unstable",
        "asymptotically",
        "unstable",
        "asymptotically",
    ]
    assert result.stdout.splitlines()[-1] == (
        "note: undecided: no closed form for 2 θ + g sin(θ) = 0; listed are the equilibria "
        "solved in closed form, the obvious ones and the roots found by Newton's method from 41 "
        "starting points in [-10, 10] for θ, with g = 9.81; the list may be incomplete"
    )
    assert "angles repeat every 2π" not in result.stdout  # k_θ θ is not periodic


def test_equilibria_without_numbers_report_the_origin(tmp_path: Path, monkeypatch) -> None:
    from modelgen.analysis import equilibria as lin

    monkeypatch.setattr(lin, "SOLVE_SECONDS", 0.5)
    path = tmp_path / "torsional.yaml"
    path.write_text(TORSIONAL, encoding="utf-8")
    search = lin.equilibria_search(build(os.fspath(path)))
    assert [[str(v) for _, v in e.states] for e in search.found] == [["0", "0"]]
    assert search.found[0].stability == "asymptotically stable"
    # J is not in the equations at rest (J θ'' = 0 there): only k_θ, l, m need numbers.
    assert search.note in (
        "undecided: no closed form for k_θ θ + m g l sin(θ) = 0; listed are the equilibria "
        "solved in closed form and the obvious ones (no numeric search: k_θ, l, m have no "
        "number); the list may be incomplete",
        "undecided: solving for the equilibria took longer than 0.5 s; listed are the "
        "equilibria solved in closed form and the obvious ones (no numeric search: k_θ, l, m "
        "have no number); the list may be incomplete",
    )


def test_equilibria_keep_the_runs_time_limit(tmp_path: Path) -> None:
    """The solve nests in MODELGEN_TIME_LIMIT: it no longer resets the run's timer."""
    import subprocess
    import sys
    import time

    path = tmp_path / "torsional.yaml"
    path.write_text(TORSIONAL, encoding="utf-8")
    started = time.monotonic()
    done = subprocess.run(
        [sys.executable, "-m", "modelgen", "linearize", os.fspath(path), "--equilibria"],
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
        env={**os.environ, "MODELGEN_TIME_LIMIT": "4"},
    )
    assert time.monotonic() - started < 8
    assert done.returncode in (0, 2), done.stderr
    if done.returncode == 0:
        assert "the list may be incomplete" in done.stdout
    else:
        assert done.stderr.startswith(f"{path}:1:1: error: ")
