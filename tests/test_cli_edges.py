"""Output at the command line's edges: decimals printed as the short decimal in text, JSON and
LaTeX, and a linearization about a point with each entry in lowest terms."""

from __future__ import annotations

import json
import os
from pathlib import Path

import sympy

from modelgen.expr.printer import short_float, to_text
from modelgen.render.latex_printer import float_latex

ROOT = Path(__file__).resolve().parent.parent
MODELS = ROOT / "models"

FLOATY = """\
name: floaty
description: "A mass on a spring whose stiffness is a sum of decimals"
parameters:
  m: {value: 1.5, unit: kg}
inputs:
  u: {unit: N}
coordinates:
  q: {body: mass, inertia: m, unit: m}
elements:
  - {type: spring, k: 0.1 + 0.2, between: [q, ground]}
  - {type: force, value: u, on: q}
outputs:
  y: {value: q}
"""


def test_a_float_prints_as_its_short_decimal() -> None:
    # 0.3 - 0.273 is 0.026999999999999996 in floats: it prints as 0.027, as a user writes it.
    assert short_float(0.3 - 0.273) == "0.027"
    assert short_float(17.76) == "17.76"
    assert short_float(1 / 3) == "0.333333333333333"
    assert short_float(1e-05) == "1e-05"
    assert short_float(6.62607015e-34) == "6.62607015e-34"
    assert to_text(sympy.Float(0.1 + 0.2) * sympy.Symbol("q")) == "0.3*q"
    assert float_latex(0.1 + 0.2) == "0.3"
    assert float_latex(1.5e-5 + 1e-21) == "0.000015"


def test_decimals_print_short_in_text_json_and_latex(run, tmp_path: Path) -> None:
    spec = tmp_path / "floaty.yaml"
    spec.write_text(FLOATY, encoding="utf-8")
    text = run("derive", os.fspath(spec), "--plain").stdout
    assert "    m q'' + 0.3 q = u\n" in text
    assert "0.30000000000000004" not in text
    data = json.loads(run("derive", os.fspath(spec), "-f", "json").stdout)
    assert data["equations"][0]["lhs"] == "m*q'' + 0.3*q"
    latex = run("latex", os.fspath(spec)).stdout
    assert "  m \\ddot{q} + 0.3 q &= u" in latex
    assert "0.30000000000000004" not in json.dumps(data) + latex


def test_linearize_at_a_point_gives_each_entry_in_lowest_terms(run) -> None:
    result = run("linearize", os.fspath(MODELS / "ball_beam.yaml"), "--at", "x1=1", "--plain")
    assert result.exit_code == 0, result.stderr
    lines = result.stdout.splitlines()
    row = next(line for line in lines if line.strip().startswith("[ (m^3 g R^3 J_b"))
    # a/D - b/D^2 as one fraction over D^2, not two terms (nor D^2 expanded).
    assert row.split("  0  ")[0].strip() == (
        "[ (m^3 g R^3 J_b + m^2 g R J_b^2 - m^2 g R^3 J_b^2 - m^2 g R^3 J_b J - m g R J_b^2 J)"
        "/(J_b J + m J_b + m^2 R^2 + m R^2 J + m R^2 J_b)^2"
    )


TUNNEL_DIODE = """\
name: tunnel_diode
description: "Tunnel-diode circuit (Khalil, Nonlinear Systems, Example 2.1)"
domain: electrical
variables: node
parameters:
  C: {value: 2, unit: F}
  L: {value: 5, unit: H}
  R: {value: 1.5, unit: ohm}
  E: {value: 1.2, unit: V}
inputs:
  u: {unit: V}
elements:
  - {type: voltage_source, name: V1, value: E + u, between: [a, ground]}
  - {type: resistor, name: R1, R: R, between: [a, m]}
  - {type: inductor, name: L1, L: L, between: [m, b]}
  - {type: capacitor, name: C1, C: C, between: [b, ground]}
  - type: resistor
    name: D1
    current_law: "17.76*delta - 103.79*delta^2 + 229.62*delta^3 - 226.31*delta^4 + 83.72*delta^5"
    between: [b, ground]
outputs:
  y: {value: v_b}
"""


def test_tunnel_diode_equilibria_solved_in_floats(run, tmp_path: Path) -> None:
    # The spec's decimals make the rest equations' roots floats: f there is zero but for
    # rounding, so the three equilibria are listed (Khalil's Q1, Q2, Q3), with the
    # eigenvalues as decimals, not 'no equilibrium' nor 'the roots of 1.0 s^2 + ...'.
    spec = tmp_path / "tunnel.yaml"
    spec.write_text(TUNNEL_DIODE, encoding="utf-8")
    values = ["--set", "C=2", "--set", "L=5", "--set", "R=1.5", "--set", "E=1.2"]
    result = run("linearize", os.fspath(spec), *values, "--equilibria", "--plain")
    assert result.exit_code == 0, result.stderr
    found = [line for line in result.stdout.splitlines() if line[:2] in ("1.", "2.", "3.")]
    assert found == [
        "1. v_b = 0.0626359592097212, i_L1 = 0.758242693860186: asymptotically stable",
        "2. v_b = 0.285368724130036, i_L1 = 0.60975418391331: unstable (an eigenvalue has a "
        "positive real part: unstable also for the nonlinear model)",
        "3. v_b = 0.88442958887029, i_L1 = 0.210380274086485: asymptotically stable",
    ]
    eigen = [line.strip() for line in result.stdout.splitlines() if "eigenvalues" in line]
    assert eigen == [
        "eigenvalues: -3.59192, -0.330377",
        "eigenvalues: -0.251734, 1.77185",
        "eigenvalues: -1.34096, -0.396065",
    ]
    # Symbolic C, L, R: the origin's eigenvalues without float artefacts (1.0 L, 0.0563...).
    result = run("linearize", os.fspath(spec), "--set", "E=0", "--equilibria", "--plain")
    assert (
        "   eigenvalues: the roots of s^2 + ((17.76 L + C R)/(C L)) s + (17.76 R + 1)/(C L)\n"
        in (result.stdout)
    )


def test_mass_matrix_labels_cannot_read_as_parameters(run) -> None:
    # The cart-pendulum has a parameter M (the cart's mass) and g: the labels carry their
    # arguments, M(q) = [M + m, ...], g(q) = [...], as no parameter is ever printed applied to q.
    result = run("derive", os.fspath(MODELS / "cart_pendulum.yaml"), "--plain")
    lines = result.stdout.splitlines()
    start = lines.index("Step 4. Gathered in mass-matrix form:")
    assert lines[start + 1 : start + 6] == [
        "M(q) q'' + c(q, q') + g(q) = B(q) u, with q = [x, θ]:",
        "  M(q) = [M + m, m l cos(θ); m l cos(θ), m l^2]",
        "  c(q, q') = [b x' - m l θ'^2 sin(θ), 0]",
        "  g(q) = [0, -m g l sin(θ)]",
        "  B(q) = [1; 0]  (u = [F])",
    ]
    assert (
        "x'', θ'' solved from their coefficient matrix M(x) = [M + m, m l cos(x3); m l cos(x3), "
        "m l^2]: det M(x) = m l^2 (M + m sin(x3)^2), nonzero for every state, so M(x) is "
        "invertible everywhere"
    ) in lines


def test_an_equilibrium_under_a_condition_names_it(run) -> None:
    # sin θ = b/(m g l) has roots only when b <= m g l: symbols leave that open, so the point
    # stays undecided, and the note says which roots and under which condition.
    result = run(
        "linearize", os.fspath(MODELS / "pendulum.yaml"), "--equilibrium", "u=b", "--plain"
    )
    assert result.exit_code == 0, result.stderr
    assert result.stdout.splitlines()[2:] == [
        "no equilibrium found: see the note",
        "note: undecided: sin(θ) = b/(m g l) has the roots θ = asin(b/(m g l)) and "
        "θ = π - asin(b/(m g l)) only when b <= m g l, which these parameters leave open; listed "
        "are the equilibria solved in closed form and the obvious ones (no numeric search: b, l, "
        "m have no number); the list may be incomplete",
    ]


def test_a_cosine_condition_with_a_signed_ratio() -> None:
    from modelgen.analysis.rest import _trig_condition
    from modelgen.expr.printer import to_display

    q = sympy.Symbol("q")
    k, c, m = sympy.symbols("k c m", positive=True)
    u = sympy.Symbol("u", real=True)
    found = _trig_condition(k * sympy.cos(q) - u * c / m, q, to_display)
    assert found == (
        "cos(q) = c u/(k m) has the roots q = acos(c u/(k m)) and q = -acos(c u/(k m)) only when "
        "|c u| <= k m, which these parameters leave open"
    )
    assert _trig_condition(k * sympy.sin(q) ** 2 - u, q, to_display) is None


SHAFT = """\
name: flexible_drive
description: "Motor and load on a flexible shaft with viscous friction"
domain: rotational
parameters:
  J1: {value: 0.01, unit: kg*m^2}
  J2: {value: 0.05, unit: kg*m^2}
  k: {value: 12.5, unit: N*m/rad}
  b1: {value: 0.002, unit: N*m*s/rad}
  b2: {value: 0.015, unit: N*m*s/rad}
inputs:
  T: {description: motor torque, unit: N*m}
coordinates:
  th1: {body: motor, inertia: J1, unit: rad}
  th2: {body: load, inertia: J2, unit: rad}
elements:
  - {type: torsional_spring, k: k, between: [th1, th2]}
  - {type: rotational_damper, b: b1, between: [th1, ground]}
  - {type: rotational_damper, b: b2, between: [th2, ground]}
  - {type: torque, value: T, on: th1}
outputs:
  w2: {value: "th2'", description: load speed}
"""


def test_latex_refuses_to_write_source_into_a_pdf(run, tmp_path: Path) -> None:
    spec = tmp_path / "shaft.yaml"
    spec.write_text(SHAFT, encoding="utf-8")
    result = run("latex", os.fspath(spec), "-o", os.fspath(tmp_path / "shaft.PDF"))
    assert (result.exit_code, result.stderr) == (
        2,
        "--output: error: latex writes LaTeX source, not a PDF: give a .tex file (with "
        "--standalone pdflatex compiles it)\n",
    )
    assert sorted(p.name for p in tmp_path.iterdir()) == ["shaft.yaml"]


def test_draw_notes_each_coordinate_once(run, tmp_path: Path) -> None:
    spec = tmp_path / "shaft.yaml"
    spec.write_text(SHAFT, encoding="utf-8")
    result = run("draw", os.fspath(spec), "-f", "tex")
    assert result.exit_code == 0
    assert result.stderr == (
        "note: 'th1' declares no positive direction: drawn away from the ground\n"
        "note: 'th2' declares no positive direction: drawn away from the ground\n"
    )
    # A numeric ratio with integer coefficients: the spec's decimals scaled out.
    lines = run("tf", os.fspath(spec), "--plain").stdout.splitlines()
    assert lines[2] == (
        "w2(s)/T(s) = 1250000/(50 s^3 + 25 s^2 + 75003 s + 21250)   (input T to output w2)"
    )


def test_fit_data_file_errors_name_the_file_as_a_whole(run, tmp_path: Path, monkeypatch) -> None:
    monkeypatch.chdir(tmp_path)
    spec = os.fspath(MODELS / "mass_spring_damper.yaml")
    result = run("fit", spec, "")
    assert (result.exit_code, result.stderr) == (
        2,
        "DATA: error: the data file's name is empty; give a CSV file\n",
    )
    result = run("fit", spec, "nodata.csv")
    assert (result.exit_code, result.stderr) == (
        2,
        "nodata.csv: error: cannot read the data file: no such file or directory\n",
    )
