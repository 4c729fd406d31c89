"""Numeric edge values in parameters: float zeros (sympy >= 1.13 holds Float(0.0) != 0), a zero
in a denominator, repeated roots, subnormal and huge numbers. Each gives its real result or a
located error (the error cases are in tests/hostile/215-221)."""

from __future__ import annotations

import os
from pathlib import Path

import pytest
import sympy
from typer.testing import CliRunner

from modelgen.analysis.numeric_roots import numeric_roots
from modelgen.errors import ExprError
from modelgen.expr.build import build_expression
from modelgen.expr.namespace import Namespace

MODELS = Path(__file__).resolve().parent.parent / "models"
s = sympy.Symbol("s")


def cli(*args: str):  # type: ignore[no-untyped-def]
    from modelgen.cli import app

    plain = [] if args[0] == "simulate" else ["--plain"]
    return CliRunner().invoke(app, [*args, *plain], catch_exceptions=False)


def model(name: str) -> str:
    return os.fspath(MODELS / f"{name}.yaml")


def lines_with(text: str, start: str) -> list[str]:
    return [line.strip() for line in text.splitlines() if line.strip().startswith(start)]


def test_repeated_poles_are_found() -> None:
    """b1 = 0 leaves s (s + 1)^2 in the shaft's denominator: nroots did not converge on the
    double root (exit 3); each square-free factor is searched alone."""
    params = ["-p", "b1=0", "-p", "J1=1", "-p", "J2=1", "-p", "k=1", "-p", "c=1", "-p", "b2=1"]
    result = cli("tf", model("two_inertia_shaft"), *params)
    assert result.exit_code == 0, result.stderr
    assert result.stdout.splitlines()[2] == (
        "Y(s)/τ(s) = 1/(s^3 + 2 s^2 + s)   (input τ to output y)"
    )
    assert lines_with(result.stdout, "poles:")[0] == "poles: -1, -1, 0"


def test_float_coefficients_with_a_repeated_root() -> None:
    poly = sympy.Poly([sympy.Float(c) for c in (1.0, 4.0, 6.0, 4.0, 1.0)], s)
    roots = numeric_roots(poly, 15)
    assert roots is not None and [float(r) for r in roots] == [-1.0] * 4
    roots = numeric_roots(sympy.Poly(s**3 + 2 * s**2 + s, s), 15)
    assert roots is not None and [float(r) for r in roots] == [0.0, -1.0, -1.0]


def test_equilibria_with_float_values_and_a_double_eigenvalue() -> None:
    """1.0 for every R and C gives (s + 1)^2 with float coefficients: the stability search
    raised NoConvergence (exit 3), and nroots alone gave -1 - 2.7e-12j, -1 + 2.9e-13j."""
    values = [x for p in ("R1", "R2", "C1", "C2") for x in ("--set", f"{p}=1.0")]
    result = cli("linearize", model("sallen_key_lowpass"), "--equilibria", *values)
    assert result.exit_code == 0, result.stderr
    assert result.stdout.splitlines()[2:4] == [
        "1. v_Ca = 0, v_Cb = 0: asymptotically stable",
        "   eigenvalues: -1, -1",
    ]


def test_a_tiny_mass_keeps_its_slow_pole() -> None:
    """m = 1e-300: the exact roots (-1 ± sqrt(1 - 8 m))/(2 m) cancel in 300 digits; at double
    precision the slow pole printed as 8.10452e+177 instead of -2."""
    result = cli("tf", model("mass_spring_damper"), "-p", "m=1e-300", "-p", "b=1", "-p", "k=2")
    assert result.exit_code == 0, result.stderr
    assert lines_with(result.stdout, "poles:") == ["poles: -1e+300, -2"] * 2


def test_a_number_for_a_time_varying_length_simulates() -> None:
    """-p l=1 on the reeled pendulum left Derivative(1, t) in f (exit 3 in lambdify); a
    constant length makes it the plain pendulum with J = m l^2, the same samples."""
    common = ["-p", "b=1", "-p", "m=1", "-p", "g=1", "-p", "l=1", "--ic", "theta=0.1"]
    run = ["--t", "1", "--samples", "5"]
    reeled = cli("simulate", model("reeled_pendulum"), *common, *run)
    plain = cli("simulate", model("pendulum"), *common, "-p", "J=1", *run)
    assert reeled.exit_code == plain.exit_code == 0, reeled.stderr
    assert reeled.stdout == plain.stdout
    assert reeled.stdout.splitlines()[2] == (
        "0.25,0.0971393375531,-0.0218551183942,0.0971393375531"
    )


def test_equilibria_of_a_reeled_pendulum_without_gravity() -> None:
    """g = 0 makes A block-triangular; sympy's charpoly sorted its factors and raised
    TypeError on l'(t) (exit 3)."""
    result = cli("linearize", model("reeled_pendulum"), "--equilibria", "--set", "g=0.0")
    assert result.exit_code == 0, result.stderr
    assert result.stdout.splitlines()[2:4] == [
        "1. θ = any, θ' = 0: unknown (the sign of b + 2 l(t) m l'(t) decides it, and the "
        "parameters do not fix it)",
        "   eigenvalues: 0, the roots of s + (b + 2 m l(t) l'(t))/(m l(t)^2)",
    ]


@pytest.mark.parametrize(
    ("name", "setting", "governing"),
    [
        ("capacitor_loop", "C1=0.0", "R q1' + q1/C2 = v"),
        ("solenoid", "R=0", "i_L1' - (x' i_L1/(x + a)) - v x/(L0 a) = v/L0"),
    ],
)
def test_a_setting_that_divides_a_step_shows_no_zoo(
    name: str, setting: str, governing: str
) -> None:
    """C1 = 0 (R = 0) is a limiting case the eliminated equations hold, but the element rows
    of the derivation printed zoo (q1 - q2) and v_R1 zoo: they are shown as written."""
    result = cli("derive", model(name), "--set", setting)
    assert result.exit_code == 0, result.stderr
    assert "zoo" not in result.stdout and "nan" not in result.stdout
    assert governing in [line.strip() for line in result.stdout.splitlines()]


@pytest.mark.parametrize("text", ["1e-320", "-1e-320", "4.9e-324", "2.2e-308", "1e-160*1e-160"])
def test_subnormal_numbers_are_refused(text: str) -> None:
    with pytest.raises(ExprError, match="out of the range of floating-point numbers"):
        build_expression(text, Namespace({}))


@pytest.mark.parametrize("text", ["2.2250738585072014e-308", "1e308", "0.0", "-0.0", "0e0"])
def test_the_normal_range_and_zero_are_kept(text: str) -> None:
    value = build_expression(text, Namespace({}))
    assert value.is_Float and float(value) == float(text)


def test_a_float_zero_rate_is_at_the_kink() -> None:
    """q' = 0.0 at sgn(q'): the kink test compared the value with == 0 and called its sign
    unknown; it is the kink's own error (tests/hostile/219)."""
    zero = cli("linearize", model("coulomb_friction"), "--at", "q'=0")
    float_zero = cli("linearize", model("coulomb_friction"), "--at", "q'=0.0")
    assert zero.exit_code == float_zero.exit_code == 2
    assert float_zero.stderr == zero.stderr.replace("q' = 0, u", "q' = 0.0, u")


@pytest.mark.parametrize("zero", ["0", "0.0"])
def test_fit_with_a_zero_mass_is_a_located_error(zero: str) -> None:
    """m = 0 left zoo in A for lambdify (KeyError 'ComplexInfinity', exit 3)."""
    data = os.fspath(MODELS / "data" / "msd_step.csv")
    result = cli(
        "fit", model("mass_spring_damper"), data, "--ic", "q=0", "--ic", "q'=0", "-p", f"m={zero}"
    )
    assert (result.exit_code, result.stderr) == (
        2,
        "--param:1:1: error: the equation of x2' is undefined with these parameter values "
        "(m = 0): it divides by zero; give the parameters values that keep the model defined, "
        "or estimate them\n",
    )


@pytest.mark.parametrize("guess", ["1e-320", "inf"])
def test_fit_refuses_a_guess_past_a_double(guess: str) -> None:
    """1/m at m = 1e-320 overflowed in the matrix exponential (OverflowError, exit 3)."""
    data = os.fspath(MODELS / "data" / "msd_step.csv")
    result = cli("fit", model("mass_spring_damper"), data, "--guess", f"m={guess}")
    assert (result.exit_code, result.stderr) == (
        2,
        f"--guess:1:1: error: --guess: the guess of m must be a number of about 1e-308 to "
        f"1e308 (or 0), not '{guess}'\n",
    )


def test_a_float_past_a_double_prints_its_digits() -> None:
    """k/m at k = 1e308, m = 1e-300 is 1e608: printed as inf before."""
    from modelgen.expr.printer import float_text
    from modelgen.render.latex_printer import float_latex

    big, tiny = sympy.Float("1e608", 15), sympy.Float("-2.5e-400", 15)
    assert [float_text(big), float_text(tiny), float_text(sympy.Float(0.5))] == [
        "1.0e+608",
        "-2.5e-400",
        "0.5",
    ]
    assert float_latex(float_text(big)) == r"10 \cdot 10^{607}"
    result = cli("derive", model("mass_spring_damper"), "--set", "k=1e308", "--set", "m=1e-300")
    assert (
        "    x2' = -1.0e+608 x1 - 1e+300 b x2 + 1e+300 u + 1e+300 d" in result.stdout.splitlines()
    )
