"""Transfer functions: the MSD's G(s), ωn and ζ; agreement with C (sI - A)^-1 B + D; numeric
values; exports to sympy.physics.control and python-control."""

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest
import sympy
from typer.testing import CliRunner

from modelgen.analysis.control_export import (
    control_state_space,
    control_transfer_function,
    sympy_state_space,
    sympy_transfer_function,
)
from modelgen.analysis.transfer import TransferError, s, transfer_functions
from modelgen.api import build
from modelgen.expr import symbols

MODELS = Path(__file__).resolve().parent.parent / "models"
m, b, k = (symbols.parameter(n) for n in ("m", "b", "k"))


def model(name: str):  # type: ignore[no-untyped-def]
    return build(os.fspath(MODELS / f"{name}.yaml"))


def cli(*args: str):  # type: ignore[no-untyped-def]
    from modelgen.cli import app

    return CliRunner().invoke(app, list(args), catch_exceptions=False)


def state_space_transfer(found, row: int, col: int) -> sympy.Expr:  # type: ignore[no-untyped-def]
    """C (sI - A)^-1 B + D, entry (row, col), with B|E and D|F side by side."""
    form = found.state_space
    assert form.matrices is not None
    a = form.matrices["A"].dense()
    b_all = sympy.Matrix.hstack(form.matrices["B"].dense(), form.matrices["E"].dense())
    d_all = sympy.Matrix.hstack(form.matrices["D"].dense(), form.matrices["F"].dense())
    n = a.rows
    g = form.matrices["C"].dense() * (s * sympy.eye(n) - a).inv() * b_all + d_all
    return sympy.cancel(g[row, col])


def test_msd_transfer_function() -> None:
    to_u, to_d = transfer_functions(model("mass_spring_damper"))
    assert (to_u.output, to_u.signal.name, to_u.role) == ("y", "u", "input")
    assert (to_d.signal.name, to_d.role) == ("d", "disturbance")
    assert to_u.expr == 1 / (m * s**2 + b * s + k)
    assert to_u.dc_gain == 1 / k
    assert to_u.zeros == ()
    assert to_u.poles is not None and len(to_u.poles) == 2
    assert sympy.expand(sympy.prod(s - p for p in to_u.poles) * m) == sympy.expand(
        m * s**2 + b * s + k
    )
    assert to_u.natural_frequency == sympy.sqrt(k / m)
    assert sympy.simplify(to_u.damping_ratio - b / (2 * sympy.sqrt(k * m))) == 0


def test_msd_text_and_json() -> None:
    result = cli("tf", os.fspath(MODELS / "mass_spring_damper.yaml"), "--input", "u", "--plain")
    assert result.exit_code == 0
    assert (
        result.stdout
        == """\
Transfer functions (zero initial conditions)
============================================
Y(s)/U(s) = 1/(m s^2 + b s + k)   (input u to output y)
  poles: -b/(2 m) - sqrt(b^2 - 4 m k)/(2 m), sqrt(b^2 - 4 m k)/(2 m) - b/(2 m)
  zeros: none
  DC gain G(0): 1/k
  second order: ωn = sqrt(k/m), ζ = b/(2 sqrt(k m))
"""
    )
    data = json.loads(cli("tf", os.fspath(MODELS / "mass_spring_damper.yaml"), "-f", "json").stdout)
    assert [(g["from"], g["G"], g["wn"], g["zeta"], g["dc_gain"]) for g in data] == [
        ("u", "1/(m*s^2 + b*s + k)", "sqrt(k/m)", "b/(2*sqrt(k*m))", "1/k"),
        ("d", "1/(m*s^2 + b*s + k)", "sqrt(k/m)", "b/(2*sqrt(k*m))", "1/k"),
    ]


@pytest.mark.parametrize(
    "name",
    [
        "mass_spring_damper",
        "msd_velocity_output",
        "rotational",
        "cruise_control",
        "quarter_car",
        "two_inertia_shaft",
    ],
)
def test_agrees_with_the_state_space(name: str) -> None:
    found = model(name)
    transfers = transfer_functions(found)
    signals = [*found.state_space.inputs, *found.state_space.disturbances]
    outputs = list(found.state_space.outputs)
    for transfer in transfers:
        column = signals.index(transfer.signal)
        row = outputs.index(transfer.output)
        assert sympy.cancel(transfer.expr - state_space_transfer(found, row, column)) == 0


def test_velocity_output_has_a_zero_at_the_origin() -> None:
    (to_u, _) = transfer_functions(model("msd_velocity_output"))
    assert to_u.expr == s / (m * s**2 + b * s + k)
    assert to_u.zeros == (0,) and to_u.dc_gain == 0


def test_cruise_control_first_order() -> None:
    big_b = symbols.parameter("B")
    (to_u,) = transfer_functions(model("cruise_control"), inputs=["u"])
    assert to_u.expr == 1 / (m * s + big_b)
    assert to_u.poles == (-big_b / m,) and to_u.dc_gain == 1 / big_b
    assert to_u.natural_frequency is None


def test_integrator_has_no_dc_gain() -> None:
    to_tau = transfer_functions(model("two_inertia_shaft"), inputs=["tau"])[0]
    assert to_tau.dc_gain is None
    roots, rest = to_tau.factored_poles
    assert roots == (0,) and len(rest) == 1 and rest[0].degree() == 3


def test_lowest_terms() -> None:
    # Two bodies joined by a spring, forced and measured on the same body: no common factor
    # may survive, and the degree drops when one is cancelled.
    found = model("quarter_car")
    for transfer in transfer_functions(found):
        assert sympy.gcd(transfer.numerator, transfer.denominator).degree() == 0


def test_numeric_values() -> None:
    values = {m: sympy.Integer(1), k: sympy.Integer(4), b: sympy.Float(0.5)}
    (to_u,) = transfer_functions(model("mass_spring_damper"), ["u"], ["y"], values)
    # Integer coefficients with no common factor: 2/(2 s^2 + s + 8), not 1/(s^2 + s/2 + 4).
    assert (to_u.numerator, to_u.denominator) == (sympy.Poly(2, s), sympy.Poly(2 * s**2 + s + 8, s))
    assert to_u.natural_frequency == 2 and to_u.damping_ratio == sympy.Rational(1, 8)
    assert to_u.poles is not None
    assert [complex(p) for p in to_u.poles] == pytest.approx(
        [complex(-0.25, -1.984313483298443), complex(-0.25, 1.984313483298443)]
    )
    result = cli(
        "tf",
        os.fspath(MODELS / "mass_spring_damper.yaml"),
        "-i",
        "u",
        "-p",
        "m=1",
        "-p",
        "k=4",
        "-p",
        "b=0.5",
        "--plain",
    )
    assert "  poles: -0.25 - 1.98431j, -0.25 + 1.98431j\n" in result.stdout
    assert "  second order: ωn = 2, ζ = 1/8\n" in result.stdout


def test_set_undamped_limit() -> None:
    result = cli(
        "tf", os.fspath(MODELS / "mass_spring_damper.yaml"), "-i", "u", "--set", "b=0", "--plain"
    )
    assert "Y(s)/U(s) = 1/(m s^2 + k)" in result.stdout
    assert "  second order: ωn = sqrt(k/m), ζ = 0\n" in result.stdout


def test_error_not_lti() -> None:
    with pytest.raises(TransferError, match="no transfer function: the model is not LTI"):
        transfer_functions(model("pendulum"))
    result = cli("tf", os.fspath(MODELS / "pendulum.yaml"))
    assert result.exit_code == 2
    assert "linearize it first (modelgen linearize)" in result.stderr


def test_error_unknown_input() -> None:
    with pytest.raises(TransferError) as caught:
        transfer_functions(model("mass_spring_damper"), inputs=["w"])
    assert caught.value.render() == "error: unknown input 'w'; choose from u, d"
    result = cli("tf", os.fspath(MODELS / "mass_spring_damper.yaml"), "--input", "w")
    assert result.exit_code == 2
    assert result.stderr == "--input: error: unknown name 'w'; choose from u, d\n"


def test_sympy_control_objects() -> None:
    found = model("mass_spring_damper")
    system = sympy_state_space(found)
    assert sympy.Matrix([[0, 1], [-k / m, -b / m]]) == system.A
    assert sympy.Matrix([[0, 0], [1 / m, 1 / m]]) == system.B
    tf = sympy_transfer_function(transfer_functions(found)[0])
    assert tf.num == 1 and sympy.expand(tf.den - (m * s**2 + b * s + k)) == 0 and tf.var == s


def test_python_control_objects_match_the_symbolic_matrices() -> None:
    control = pytest.importorskip("control")
    import numpy

    found = model("mass_spring_damper")
    values = {"m": 1.0, "k": 4.0, "b": 0.5}
    system = control_state_space(found, values)
    numbers = {m: 1.0, k: 4.0, b: 0.5}
    assert found.state_space.matrices is not None
    symbolic_a = numpy.array(found.state_space.matrices["A"].dense().subs(numbers), dtype=float)
    assert numpy.allclose(system.A, symbolic_a)
    assert numpy.allclose(system.B, [[0, 0], [1, 1]])
    assert numpy.allclose(system.C, [[1, 0]]) and numpy.allclose(system.D, [[0, 0]])
    tf = control_transfer_function(found, values, "u", "y")
    assert isinstance(tf, control.TransferFunction)
    assert numpy.allclose(numpy.squeeze(tf.num), [2.0])
    assert numpy.allclose(numpy.squeeze(tf.den), [2.0, 1.0, 8.0])
    assert numpy.allclose(control.dcgain(tf), 0.25)


def test_error_python_control_needs_every_value() -> None:
    pytest.importorskip("control")
    from modelgen.errors import ModelgenError

    with pytest.raises(ModelgenError, match="no value for b, k"):
        control_state_space(model("mass_spring_damper"), {"m": 1.0})


def test_constant_forcing_is_left_out() -> None:
    result = cli("tf", os.fspath(MODELS / "hanging_mass.yaml"), "--plain")
    assert result.stdout.endswith(
        "the constant forcing (a weight) is left out: G(s) relates "
        "deviations from the equilibrium\n"
    )
    assert "Y(s)/U(s) = 1/(m s^2 + b s + k)" in result.stdout


def test_symbolic_denominators_are_cleared() -> None:
    """1/C / (L s^2 + R s + 1/C) is written 1 / (L C s^2 + R C s + 1), as a textbook does."""
    from modelgen.expr.printer import to_text

    (rlc,) = transfer_functions(
        build(os.fspath(Path(__file__).parent.parent / "models" / "rlc_series.yaml"))
    )
    assert to_text(rlc.numerator.as_expr()) == "1"
    assert rlc.denominator.all_coeffs() == [
        symbols.parameter("L") * symbols.parameter("C"),
        symbols.parameter("R") * symbols.parameter("C"),
        1,
    ]


def _msd_with_values(tmp_path) -> str:
    text = (MODELS / "mass_spring_damper.yaml").read_text("utf-8")
    for name, unit, value in (("mass", "kg", 1), ("viscous damping coefficient", "N*s/m", 2)):
        text = text.replace(
            f"{{description: {name}, unit: {unit}}}",
            f"{{description: {name}, unit: {unit}, value: {value}}}",
        )
    text = text.replace(
        "{description: spring stiffness, unit: N/m}",
        "{description: spring stiffness, unit: N/m, value: 4}",
    )
    path = tmp_path / "msd_values.yaml"
    path.write_text(text, "utf-8")
    return os.fspath(path)


def test_tf_uses_the_spec_values_unless_symbolic(tmp_path) -> None:
    spec = _msd_with_values(tmp_path)
    numeric = cli("tf", spec, "-i", "u", "--plain").stdout.splitlines()
    assert numeric[2] == "Y(s)/U(s) = 1/(s^2 + 2 s + 4)   (input u to output y)"
    assert numeric[6] == "  second order: ωn = 2, ζ = 1/2"
    symbolic = cli("tf", spec, "-i", "u", "--plain", "--symbolic").stdout.splitlines()
    assert symbolic[2] == "Y(s)/U(s) = 1/(m s^2 + b s + k)   (input u to output y)"
    # -p overrides a spec value, with or without --symbolic.
    assert cli("tf", spec, "-i", "u", "--plain", "-p", "k=1").stdout.splitlines()[6] == (
        "  second order: ωn = 1, ζ = 1"
    )
    # A parameter --set puts is not given its spec value.
    put = cli("tf", spec, "-i", "u", "--plain", "--set", "b=0").stdout.splitlines()
    assert put[2] == "Y(s)/U(s) = 1/(s^2 + 4)   (input u to output y)"


def test_critical_damping_simplifies_to_one() -> None:
    result = cli(
        "tf",
        os.fspath(MODELS / "mass_spring_damper.yaml"),
        "-i",
        "u",
        "--set",
        "b=2*sqrt(k*m)",
        "--plain",
    )
    assert result.stdout.splitlines()[6] == "  second order: ωn = sqrt(k/m), ζ = 1"


def test_set_a_root_of_parameters_critical_damping() -> None:
    # --set b=2*sqrt(k*m), the critical damping of docs/beyond.md, made tf exit 3: sqrt(k) is
    # no polynomial of the symbols, so it is a generator of the ring of its own.
    spec = os.fspath(MODELS / "mass_spring_damper.yaml")
    result = cli("tf", spec, "--set", "b=2*sqrt(k*m)", "--input", "u", "--plain")
    assert result.exit_code == 0, result.output
    assert "Y(s)/U(s) = 1/(m s^2 + 2 sqrt(m) sqrt(k) s + k)" in result.output
    assert "poles: -sqrt(k)/sqrt(m), -sqrt(k)/sqrt(m)" in result.output


SPEC_TRIG = """\
name: trig1d
domain: translational
parameters:
  m: mass
  k: spring
  alpha: {description: incline angle, unit: rad}
inputs:
  u: force
coordinates:
  q: {inertia: m}
elements:
  - {type: spring, k: k, between: [q, ground]}
  - {type: force, value: "VALUE", on: q}
outputs:
  y: q
"""


def test_function_of_a_parameter(tmp_path: Path) -> None:
    # cos(alpha) in an LTI model (a force along an incline) made tf exit 3, also with -p alpha=0.5.
    spec = tmp_path / "trig.yaml"
    spec.write_text(SPEC_TRIG.replace("VALUE", "u*cos(alpha)"))
    result = cli("tf", os.fspath(spec), "--plain")
    assert result.exit_code == 0, result.output
    assert "Y(s)/U(s) = cos(α)/(m s^2 + k)" in result.output
    assert "DC gain G(0): cos(α)/k" in result.output
    numeric = cli("tf", os.fspath(spec), "-p", "alpha=1/2", "-p", "m=1", "-p", "k=4", "--plain")
    assert numeric.exit_code == 0, numeric.output
    assert "Y(s)/U(s) = cos(1/2)/(s^2 + 4)" in numeric.output


def test_a_sum_over_the_denominator_keeps_its_parentheses(tmp_path: Path) -> None:
    # G = (alpha + k)/(m s^2 + k) was printed "alpha + k/(m s^2 + k)", in text and in JSON's G.
    spec = tmp_path / "sum.yaml"
    spec.write_text(SPEC_TRIG.replace("VALUE", "(k + alpha)*u"))
    text = cli("tf", os.fspath(spec), "--plain")
    assert "Y(s)/U(s) = (α + k)/(m s^2 + k)" in text.output
    found = json.loads(cli("tf", os.fspath(spec), "-f", "json").output)
    assert found[0]["G"] == "(alpha + k)/(m*s^2 + k)"


def test_rational_coefficients_and_direct_terms_are_cleared() -> None:
    """Row entries with a sum in a denominator (C1/(C1 + C2) of a capacitor loop, Rf/(A + 1) of
    a finite-gain op-amp) are cleared before the determinant: no crash, the textbook G."""
    loop, current = transfer_functions(model("capacitor_loop"))
    C1, C2, R = (symbols.parameter(n) for n in ("C1", "C2", "R"))
    assert sympy.cancel(loop.expr - 1 / (R * (C1 + C2) * s + 1)) == 0
    assert sympy.cancel(current.expr - C2 * s / (R * (C1 + C2) * s + 1)) == 0
    (amplifier,) = transfer_functions(model("inverting_amplifier"))
    A, Cf, Rf, Ri = (symbols.parameter(n) for n in ("A", "Cf", "Rf", "Ri"))
    expected = -Rf * A / (Ri * Rf * Cf * (1 + A) * s + Rf + Ri * (1 + A))
    assert sympy.cancel(amplifier.expr - expected) == 0
    # The ideal op-amp's limit A -> oo: -(Rf/Ri)/(Rf Cf s + 1).
    assert (
        sympy.cancel(sympy.limit(amplifier.expr, A, sympy.oo) + Rf / (Ri * (Rf * Cf * s + 1))) == 0
    )


def test_numeric_ladder_has_integer_coefficients(tmp_path) -> None:
    # A numeric ratio is written with integer coefficients sharing no factor: the scale the
    # cleared rows put in (1/125/(27 s^6 + ... + 1/125)) is divided out of both.
    from ladder import ladder_yaml

    path = tmp_path / "ladder.yaml"
    path.write_text(ladder_yaml(3, shared=True), "utf-8")
    values = ["-p", "R=2", "-p", "L=3", "-p", "C=5"]
    lines = cli("tf", os.fspath(path), *values, "--plain").stdout.splitlines()
    assert lines[2] == (
        "Y(s)/V(s) = 1/(3375 s^6 + 6750 s^5 + 5625 s^4 + 2500 s^3 + 590 s^2 + 60 s + 1)   "
        "(input v to output y)"
    )
    values = ["-p", "R=1", "-p", "L=0.5", "-p", "C=0.25"]
    (found,) = json.loads(cli("tf", os.fspath(path), *values, "-f", "json").stdout)
    # Monic where that needs no fraction (the form is unique: integers with no common factor).
    assert (found["numerator"], found["denominator"]) == (
        "512",
        "s^6 + 6*s^5 + 52*s^4 + 168*s^3 + 544*s^2 + 768*s + 512",
    )


def test_natural_frequency_of_a_reciprocal_is_one_over_a_root() -> None:
    lines = cli("tf", os.fspath(MODELS / "sallen_key_lowpass.yaml"), "--plain").stdout.splitlines()
    assert lines[6] == (
        "  second order: ωn = 1/sqrt(R1 R2 C1 C2), ζ = (R1 C2 + R2 C2)/(2 sqrt(R1 R2 C1 C2))"
    )
