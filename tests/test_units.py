"""Units: the unit parser, the dimension of expressions, and the verdict on every bundled model
and on deliberately broken ones."""

from __future__ import annotations

import os
from pathlib import Path

import pytest
import sympy
from typer.testing import CliRunner

from modelgen.analysis.units.consistency import check_equation, check_units
from modelgen.analysis.units.dimension import Dimension, UnitError, parse_unit
from modelgen.analysis.units.dimension_of import DimensionConflict, Dimensions
from modelgen.api import build
from modelgen.errors import ErrorList
from modelgen.expr import symbols

MODELS = Path(__file__).resolve().parent.parent / "models"
BUNDLED = sorted(p.stem for p in MODELS.glob("*.yaml"))


def dim(kg: int = 0, m: int = 0, s: int = 0, a: int = 0, k: int = 0) -> Dimension:
    from fractions import Fraction

    return Dimension(tuple(Fraction(e) for e in (kg, m, s, a, k)))


def cli(*args: str):  # type: ignore[no-untyped-def]
    from modelgen.cli import app

    return CliRunner().invoke(app, list(args), catch_exceptions=False)


def write(tmp_path: Path, text: str, name: str = "spec.yaml") -> str:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return os.fspath(path)


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("kg", dim(kg=1)),
        ("N", dim(kg=1, m=1, s=-2)),
        ("N*s/m", dim(kg=1, s=-1)),
        ("N*m/rad", dim(kg=1, m=2, s=-2)),
        ("ohm", dim(kg=1, m=2, s=-3, a=-2)),
        ("H", dim(kg=1, m=2, s=-2, a=-2)),
        ("F", dim(kg=-1, m=-2, s=4, a=2)),
        ("V", dim(kg=1, m=2, s=-3, a=-1)),
        ("A", dim(a=1)),
        ("C", dim(s=1, a=1)),
        ("m/s^2", dim(m=1, s=-2)),
        ("kg*m^2", dim(kg=1, m=2)),
        ("N m", dim(kg=1, m=2, s=-2)),
        ("kg·m²", dim(kg=1, m=2)),
        ("s⁻¹", dim(s=-1)),
        ("N/(m*s)", dim(kg=1, s=-3)),
        ("kg/m/s", dim(kg=1, m=-1, s=-1)),
        ("m**2", dim(m=2)),
        ("m^-1", dim(m=-1)),
        ("kohm", dim(kg=1, m=2, s=-3, a=-2)),
        ("uF", dim(kg=-1, m=-2, s=4, a=2)),
        ("mm", dim(m=1)),
        ("Ω", dim(kg=1, m=2, s=-3, a=-2)),
        ("rad", dim()),
        ("rad/s", dim(s=-1)),
        ("1", dim()),
        ("N*m*s/rad", dim(kg=1, m=2, s=-1)),
    ],
)
def test_parse_unit(text: str, expected: Dimension) -> None:
    assert parse_unit(text) == expected


def test_fractional_exponent() -> None:
    from fractions import Fraction

    assert parse_unit("m^(1/2)").exponents[1] == Fraction(1, 2)


def test_decimal_exponent() -> None:
    # An orifice's K in q = K sqrt(h) is m^2.5/s (Ogata): the decimal is read as m^(5/2);
    # a space or a factor after the point is still a product (m^2.s is m^2 s).
    assert parse_unit("m^2.5/s") == parse_unit("m^(5/2)/s")
    assert parse_unit("m^-0.5") == parse_unit("m^(-1/2)")
    assert parse_unit("m^2.s") == parse_unit("m^2*s")
    with pytest.raises(UnitError) as caught:
        parse_unit("m^2 . 5")
    assert caught.value.message == "a number (5) is not a unit; write 1 for dimensionless"


@pytest.mark.parametrize(
    ("text", "message", "offset"),
    [
        ("Ns/m", "unknown unit 'Ns'; did you mean N*s?", 0),
        ("Nm", "unknown unit 'Nm'; did you mean N*m?", 0),
        ("Ohms", "unknown unit 'Ohms'; did you mean ohm?", 0),
        ("KG", "unknown unit 'KG'; did you mean kg?", 0),
        ("nwton", "unknown unit 'nwton'; did you mean newton?", 0),
        ("N*", "unit ends early", 2),
        ("(m", "expected ')'", 0),
        ("m)", "unmatched ')'", 1),
        ("2", "a number (2) is not a unit; write 1 for dimensionless", 0),
        (
            "m^x",
            (
                "an exponent must be a whole number (m^2, s^-1), a decimal (m^2.5) or a "
                "fraction in parentheses (m^(1/2))"
            ),
            2,
        ),
        ("", "empty unit", 0),
        ("kg$", "unexpected character '$'", 2),
    ],
)
def test_error_parse_unit(text: str, message: str, offset: int) -> None:
    with pytest.raises(UnitError) as caught:
        parse_unit(text)
    assert caught.value.message == message
    assert caught.value.offset == offset


def test_dimension_text() -> None:
    assert str(parse_unit("N")) == "N (kg*m/s^2)"
    assert str(parse_unit("N*s/m")) == "N*s/m (kg/s)"
    assert str(parse_unit("ohm")) == "ohm (kg*m^2/(s^3*A^2))"
    assert str(parse_unit("m")) == "m"
    assert str(parse_unit("rad")) == "1 (dimensionless)"


def test_expression_dimensions() -> None:
    q, m, k = symbols.signal("q"), symbols.parameter("m"), symbols.parameter("k")
    finder = Dimensions({q: dim(m=1), m: dim(kg=1), k: parse_unit("N/m")})
    assert finder.of(k * q) == parse_unit("N")
    assert finder.of(sympy.sqrt(k / m)) == dim(s=-1)
    assert finder.of(sympy.exp(-symbols.t * sympy.sqrt(k / m))) == dim()
    assert finder.of(sympy.Abs(q)) == dim(m=1)
    assert finder.of(symbols.signal("w")) is None
    with pytest.raises(
        DimensionConflict,
        match=r"sin\(q\) needs a dimensionless argument, "
        r"but q is m",
    ):
        finder.of(sympy.sin(q))
    with pytest.raises(DimensionConflict, match="combines"):
        finder.of(q + m)


@pytest.mark.parametrize("name", BUNDLED)
def test_bundled_models_are_consistent(name: str) -> None:
    report = check_units(build(os.fspath(MODELS / f"{name}.yaml")))
    assert report.consistent, report.verdict()
    assert report.verdict().startswith("units: consistent")


def test_msd_verdict_and_dimensions() -> None:
    report = check_units(build(os.fspath(MODELS / "mass_spring_damper.yaml")))
    assert report.verdict() == "units: consistent"
    ode, output = report.equations
    assert ode.text == "m q'' + b q' + k q = u + d"
    assert ode.dimension == parse_unit("N")
    assert output.text == "y = q" and output.dimension == parse_unit("m")


def test_pendulum_rad_is_dimensionless() -> None:
    report = check_units(build(os.fspath(MODELS / "pendulum.yaml")))
    assert report.verdict() == "units: consistent"
    assert report.equations[0].dimension == parse_unit("N*m")


BROKEN = """\
name: broken
domain: translational
parameters:
  m: {unit: kg}
  b: {unit: N*s/m}
  k: {unit: N*s/m}
inputs:
  u: {unit: N}
coordinates:
  q: {body: mass, inertia: m}
elements:
  - {type: spring, k: k, between: [q, ground]}
  - {type: damper, b: b, between: [q, ground]}
  - {type: force, value: u, on: q}
outputs:
  y: q + q'
"""


def test_error_inconsistent_stiffness(tmp_path: Path) -> None:
    report = check_units(build(write(tmp_path, BROKEN)))
    assert not report.consistent
    assert report.verdict() == (
        "units: inconsistent: in m q'' + b q' + k q = u, the term k q "
        "is kg*m/s but m q'' is N (kg*m/s^2)"
    )
    assert report.equations[1].offending == (("q'", dim(m=1, s=-1)),)


def test_error_transcendental_argument(tmp_path: Path) -> None:
    spec = write(
        tmp_path,
        """\
name: trig
domain: translational
parameters: {m: {unit: kg}, F: {unit: N}}
coordinates: {q: {body: mass, inertia: m}}
elements: [{type: force, value: F*sin(q), on: q}]
""",
    )
    assert check_units(build(spec)).verdict() == (
        "units: inconsistent: in m q'' - F sin(q) = 0: sin(q) needs a dimensionless argument, "
        "but q is m"
    )


def test_error_unknown_unit_is_located(tmp_path: Path) -> None:
    spec = write(
        tmp_path,
        BROKEN.replace("b: {unit: N*s/m}", "b: {unit: Ns/m}").replace(
            "k: {unit: N*s/m}", "k: {unit: N/mm^x}"
        ),
    )
    with pytest.raises(ErrorList) as caught:
        check_units(build(spec))
    assert caught.value.render() == (
        f"{spec}:5:3: error: the unit 'Ns/m' of parameter 'b': unknown unit 'Ns'; did you "
        "mean N*s?\n"
        f"{spec}:6:3: error: the unit 'N/mm^x' of parameter 'k': an exponent must be a whole "
        "number (m^2, s^-1), a decimal (m^2.5) or a fraction in parentheses (m^(1/2))"
    )


def test_missing_units_are_listed_and_inferred(tmp_path: Path) -> None:
    spec = write(
        tmp_path,
        BROKEN.replace("  b: {unit: N*s/m}\n", "  b: damping\n")
        .replace("k: {unit: N*s/m}", "k: {unit: N/m}")
        .replace("q + q'", "q"),
    )
    report = check_units(build(spec))
    assert report.verdict() == "units: consistent where declared; no unit for b"
    assert report.inferred == (("b", parse_unit("N*s/m")),)


def test_definition_must_match_its_unit(tmp_path: Path) -> None:
    spec = write(tmp_path, BROKEN.replace("k: {unit: N*s/m}", "k: {unit: N/m, value: m*b}"))
    report = check_units(build(spec))
    assert report.problems == ("the value of 'k' is kg^2/s, but its unit N/m is N/m (kg/s^2)",)
    assert not report.consistent


def test_check_equation_for_an_answer() -> None:
    model = build(os.fspath(MODELS / "mass_spring_damper.yaml"))
    m, k = symbols.parameter("m"), symbols.parameter("k")
    q = symbols.signal
    verdict = check_equation(model, m * q("q", 2) + k * q("q", 1), q("u"))
    assert verdict.dimension == parse_unit("N") and verdict.reference == "m q''"
    assert verdict.offending == (("k q'", dim(kg=1, m=1, s=-3)),)


def test_cli_units(tmp_path: Path) -> None:
    result = cli("units", os.fspath(MODELS / "mass_spring_damper.yaml"), "--plain")
    assert result.exit_code == 0
    assert (
        result.stdout
        == """\
Units (Lecture 2, §10: check units)
===================================
declared: m [kg], b [N*s/m], k [N/m], u [N], d [N], q [m]
equation                    dimension
--------------------------  -----------------------
m q'' + b q' + k q = u + d  every term N (kg*m/s^2)
y = q                       every term m
units: consistent
"""
    )
    broken = cli("units", write(tmp_path, BROKEN), "--plain")
    assert broken.exit_code == 1
    assert broken.stdout.endswith(
        "units: inconsistent: in m q'' + b q' + k q = u, the term "
        "k q is kg*m/s but m q'' is N (kg*m/s^2)\n"
    )
    bad = cli("units", write(tmp_path, BROKEN.replace("kg", "kgg"), "bad.yaml"))
    assert bad.exit_code == 2
    assert "bad.yaml:4:3: error: the unit 'kgg' of parameter 'm': unknown unit 'kgg'" in (
        bad.stderr
    )


def test_cli_units_json_and_set(tmp_path: Path) -> None:
    import json

    result = cli(
        "units", os.fspath(MODELS / "mass_spring_damper.yaml"), "--set", "b=0", "--format", "json"
    )
    data = json.loads(result.stdout)
    assert data["consistent"] is True
    assert data["equations"][0] == {
        "equation": "m q'' + k q = u + d",
        "dimension": "kg*m/s^2",
        "offending": [],
        "unchecked": [],
        "conflicts": [],
    }
