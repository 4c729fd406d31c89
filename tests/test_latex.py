"""LaTeX output: the notation, the exact equations of the mass-spring-damper, escaping of spec
text, and a real pdflatex compile of every bundled model's standalone document."""

from __future__ import annotations

import os
import pathlib
import shutil
import subprocess

import pytest
import sympy
from typer.testing import CliRunner

from modelgen.analysis.terms import split_terms, term_text
from modelgen.api import build
from modelgen.cli import app
from modelgen.expr import symbols
from modelgen.expr.printer import SyntaxPrinter
from modelgen.render.latex_document import equations_latex, reasons_latex, standalone_latex
from modelgen.render.latex_escape import _UNICODE_TEXT as UNICODE_TEXT
from modelgen.render.latex_printer import (
    LatexModel,
    ModelLatexPrinter,
    escape_text,
    latex_name,
    term_latex,
)

ROOT = pathlib.Path(__file__).resolve().parent.parent
MODELS = sorted((ROOT / "models").glob("*.yaml"))
MSD = str(ROOT / "models" / "mass_spring_damper.yaml")

MSD_EQUATIONS = r"""% Governing equations
\begin{align}
  m \ddot{q} + b \dot{q} + k q &= u + d
\end{align}
% State form: state vector, state and output equations
\begin{equation*}
  \mathbf{x} = \begin{bmatrix} x_{1} \\ x_{2} \end{bmatrix} = \begin{bmatrix} q \\ \dot{q} \end{bmatrix}
\end{equation*}
\begin{align}
  \dot{x}_{1} &= x_{2} \\
  \dot{x}_{2} &= -\frac{k}{m} x_{1} - \frac{b}{m} x_{2} + \frac{1}{m} u + \frac{1}{m} d \\
  y &= x_{1}
\end{align}
% LTI form and matrices
\begin{align*}
  \dot{\mathbf{x}} &= \mathbf{A} \mathbf{x} + \mathbf{B} u + \mathbf{E} d \\
  y &= \mathbf{C} \mathbf{x} + \mathbf{D} u + \mathbf{F} d
\end{align*}
\begin{gather*}
  \mathbf{A} = \begin{bmatrix}
    0 & 1 \\
    -\frac{k}{m} & -\frac{b}{m}
  \end{bmatrix}, \quad
  \mathbf{B} = \begin{bmatrix}
    0 \\
    \frac{1}{m}
  \end{bmatrix}, \quad
  \mathbf{E} = \begin{bmatrix}
    0 \\
    \frac{1}{m}
  \end{bmatrix} \\
  \mathbf{C} = \begin{bmatrix}
    1 & 0
  \end{bmatrix}, \quad
  \mathbf{D} = \begin{bmatrix}
    0
  \end{bmatrix}, \quad
  \mathbf{F} = \begin{bmatrix}
    0
  \end{bmatrix}
\end{gather*}
"""


@pytest.fixture(scope="module")
def msd() -> LatexModel:
    return LatexModel(build(MSD))


def test_mass_spring_damper_ode(msd: LatexModel) -> None:
    assert [msd.ode(ode) for ode in msd.model.odes] == [(r"m \ddot{q} + b \dot{q} + k q", "u + d")]


def test_mass_spring_damper_state_equations(msd: LatexModel) -> None:
    assert msd.state_equations() == [
        (r"\dot{x}_{1}", "x_{2}"),
        (r"\dot{x}_{2}", r"-\frac{k}{m} x_{1} - \frac{b}{m} x_{2} + \frac{1}{m} u + \frac{1}{m} d"),
    ]
    assert msd.output_equations() == [("y", "x_{1}")]


def test_mass_spring_damper_matrices(msd: LatexModel) -> None:
    matrices = msd.model.state_space.matrices
    assert matrices is not None
    assert msd.bmatrix(matrices["A"]) == (
        "\\begin{bmatrix}\n    0 & 1 \\\\\n    -\\frac{k}{m} & -\\frac{b}{m}\n  \\end{bmatrix}"
    )
    assert msd.bmatrix(matrices["B"]) == (
        "\\begin{bmatrix}\n    0 \\\\\n    \\frac{1}{m}\n  \\end{bmatrix}"
    )
    assert msd.bmatrix(matrices["C"]) == "\\begin{bmatrix}\n    1 & 0\n  \\end{bmatrix}"


def test_matrices_are_bold_and_the_vectors_stated() -> None:
    """The RLC's capacitance C is no matrix C: matrices print bold, and u = [v] is said."""
    text = equations_latex(build(str(ROOT / "models" / "rlc_series.yaml")))
    assert "  y &= \\mathbf{C} \\mathbf{x} + \\mathbf{D} u\n" in text
    assert "  u = \\begin{bmatrix} v \\end{bmatrix} \\\\\n" in text
    assert "  \\mathbf{C} = \\begin{bmatrix}\n    \\frac{1}{C} & 0\n  \\end{bmatrix}" in text


def test_latex_command_prints_the_equations() -> None:
    result = CliRunner().invoke(app, ["latex", MSD])
    assert result.exit_code == 0
    assert result.stdout == MSD_EQUATIONS == equations_latex(build(MSD))


def test_latex_command_writes_a_file(tmp_path: pathlib.Path) -> None:
    target = tmp_path / "msd.tex"
    result = CliRunner().invoke(app, ["latex", MSD, "--standalone", "-o", str(target)])
    assert result.exit_code == 0, result.output
    assert result.stdout == ""
    text = target.read_text(encoding="utf-8")
    assert text.startswith("\\documentclass[11pt]{article}\n\\usepackage{amsmath}\n")
    assert text.endswith("\\end{document}\n")
    for title in (
        "Model",
        "Assumptions",
        "Variables (Lecture 2, Table 1)",
        "Forces on each body",
        "Law applied",
        "Governing equations",
        "Classification (Lecture 2, \\ensuremath{\\S}7)",
        "State form (Lecture 2, \\ensuremath{\\S}8)",
    ):
        assert f"\\section{{{title}}}\n" in text
    assert "  m \\ddot{q} &= -k q - b \\dot{q} + u + d && \\text{(mass)}\n" in text
    assert "state & $x_{2}$ & $\\dot{q}$ (time derivative of $q$) &  \\\\\n" in text
    assert "parameter & $b$ & viscous damping coefficient & N*s/m \\\\\n" in text
    assert (
        "  \\item Linear: every term is linear in $q$, $\\dot{q}$, $\\ddot{q}$, $u$, $d$.\n" in text
    )
    assert "  \\item \\textbf{Initial conditions}: $q(0)$, $\\dot{q}(0)$.\n" in text


def test_error_latex_command_missing_spec(tmp_path: pathlib.Path) -> None:
    missing = tmp_path / "missing.yaml"
    result = CliRunner().invoke(app, ["latex", str(missing)])
    assert result.exit_code == 2
    assert result.stderr == f"{missing}: error: no such file\n"


def test_repr_latex_for_jupyter() -> None:
    assert build(MSD)._repr_latex_() == (
        r"$$\begin{aligned} m \ddot{q} + b \dot{q} + k q &= u + d \\ "
        r"\dot{x}_{1} &= x_{2} \\ "
        r"\dot{x}_{2} &= -\frac{k}{m} x_{1} - \frac{b}{m} x_{2} + \frac{1}{m} u + \frac{1}{m} d"
        r" \\ y &= x_{1} \end{aligned}$$"
    )


def test_classification_reasons_in_latex() -> None:
    model = build(str(ROOT / "models" / "coulomb_friction.yaml"))
    items = reasons_latex(model, LatexModel(model))
    assert items[:2] == [
        (
            r"\textbf{Order} 2: the highest derivative is $\ddot{q}$: second order, 2 initial "
            r"conditions ($q(0)$, $\dot{q}(0)$)."
        ),
        r"\textbf{Initial conditions}: $q(0)$, $\dot{q}(0)$.",
    ]
    assert r"Nonsmooth: $F_{0} \operatorname{sgn}(\dot{q})$ jumps at $\dot{q} = 0$." in items
    assert items[-1] == r"\textbf{Verdict}: order 2, nonlinear (nonsmooth), time-invariant."


@pytest.mark.parametrize(
    "name, tex",
    [
        ("q", "q"),
        ("q'", r"\dot{q}"),
        ("q''", r"\ddot{q}"),
        ("q'''", "q^{(3)}"),
        ("theta", r"\theta"),
        ("theta''", r"\ddot{\theta}"),
        ("b_theta", r"b_{\theta}"),
        ("k1", "k_{1}"),
        ("q_e", "q_{e}"),
        ("q_e'", r"\dot{q}_{e}"),
        ("x1'", r"\dot{x}_{1}"),
        ("theta2'", r"\dot{\theta}_{2}"),
        ("tau_l", r"\tau_{l}"),
        ("Omega", r"\Omega"),
        ("v_in", r"v_{\mathrm{in}}"),
        ("F0", "F_{0}"),
        ("Kp", r"\mathit{Kp}"),
        ("k_theta1", r"k_{\theta1}"),
        ("x_s''''", "x_{s}^{(4)}"),
        ("a}b", r"\text{a\}b}"),  # never from a validated spec, but escaped all the same
    ],
)
def test_names(name: str, tex: str) -> None:
    assert latex_name(name) == tex


def test_printer_notation() -> None:
    printer = ModelLatexPrinter({"m": 0, "g": 1, "l": 2, "theta": 3})
    theta, q1 = symbols.signal("theta"), symbols.signal("q", 1)
    m, g, l = (symbols.parameter(n) for n in "mgl")
    assert printer.doprint(g * l * m * sympy.sin(theta)) == r"m g l \sin {\theta}"
    assert printer.doprint(sympy.sign(q1)) == r"\operatorname{sgn}(\dot{q})"
    assert printer.doprint(symbols.varying_parameter("m")) == "m(t)"
    assert printer.doprint(-symbols.parameter("k") / m) == r"-\frac{k}{m}"
    assert printer.doprint(symbols.signal("q") ** 3) == "q^{3}"
    assert printer.doprint(sympy.Heaviside(q1)) == r"\operatorname{H}(\dot{q})"
    # Positional: 1.5 \cdot 10^{-5} would read back as a product of two rounded floats.
    assert printer.doprint(sympy.Float(1.5e-5) * m) == r"0.000015 m"
    assert printer.doprint(sympy.Rational(1, 2) * m) == r"\frac{m}{2}"
    assert printer.doprint(sympy.Rational(-1, 2)) == r"-\frac{1}{2}"
    assert printer.doprint(2 * sympy.pi * m) == r"2 m \pi"
    assert printer.doprint((q1 - theta) ** 3) == r"\left(\dot{q} - \theta\right)^{3}"
    assert printer.doprint(sympy.atan2(theta, q1)) == r"\operatorname{atan2}(\theta, \dot{q})"


@pytest.mark.parametrize("path", MODELS, ids=[p.stem for p in MODELS])
def test_terms_signed_as_the_text_output(path: pathlib.Path) -> None:
    """LaTeX and text split every term into sign, coefficient and monomial alike."""
    model = build(str(path))
    show = LatexModel(model)
    text = SyntaxPrinter(model.order_names, display=True)
    terms = [t for ode in model.odes for t in (*ode.lhs, *ode.rhs)]
    terms += [
        t
        for f in (*model.state_space.f, *model.state_space.h)
        for t in split_terms(f, show.state_order)
    ]
    assert [term_latex(t, show.printer)[0] for t in terms] == [term_text(t, text)[0] for t in terms]


@pytest.mark.parametrize("path", MODELS, ids=[p.stem for p in MODELS])
def test_matrix_entries_signed_as_the_text_output(path: pathlib.Path) -> None:
    model = build(str(path))
    show = LatexModel(model)
    text = SyntaxPrinter(model.order_names, display=True)
    entries = [
        value
        for matrix in (model.state_space.matrices or {}).values()
        for value in matrix.entries.values()
    ]
    assert [show.expr(e).startswith("-") for e in entries] == [
        text.doprint(e).startswith("-") for e in entries
    ]


def test_escape_text() -> None:
    assert escape_text(r"\input{/etc/passwd} $x$ & # % _ ~ ^^5c [a] <b>|") == (
        r"\ensuremath{\backslash}input\{/etc/passwd\} \ensuremath{\$}x\ensuremath{\$} \& \# "
        r"\% \_ \~{} \^{}\^{}5c {[}a{]} \ensuremath{<}b\ensuremath{>}\ensuremath{|}"
    )
    assert escape_text("line\nbreak\ttab\x00") == "line break tab "
    assert escape_text("θ é – 10°C ☃") == (
        r"\ensuremath{\theta} \'{e} \textendash{} 10\ensuremath{^{\circ}}C ?"
    )


def _pdflatex() -> str:
    found = shutil.which("pdflatex")
    if found is None:
        if os.environ.get("CI"):
            pytest.fail("pdflatex is not installed, and CI is set: install texlive-latex-base")
        pytest.skip("pdflatex is not installed (set CI to make this a failure)")
    return found


def compile_tex(tex: str, folder: pathlib.Path, *flags: str) -> subprocess.CompletedProcess[str]:
    """Run pdflatex as CI does: halt on the first error, no prompts, paranoid file access."""
    (folder / "model.tex").write_text(tex, encoding="utf-8")
    return subprocess.run(
        [
            _pdflatex(),
            "-halt-on-error",
            "-interaction=nonstopmode",
            "-recorder",
            *flags,
            "model.tex",
        ],
        cwd=folder,
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
        env={**os.environ, "openin_any": "p"},
    )


@pytest.mark.parametrize("path", MODELS, ids=[p.stem for p in MODELS])
def test_standalone_document_compiles(path: pathlib.Path, tmp_path: pathlib.Path) -> None:
    result = compile_tex(standalone_latex(build(str(path))), tmp_path)
    assert result.returncode == 0, result.stdout[-3000:]
    assert (tmp_path / "model.pdf").stat().st_size > 0


def test_equations_fragment_with_twelve_columns_compiles(tmp_path: pathlib.Path) -> None:
    """A 12-state matrix is printed in full; the fragment raises amsmath's 10-column limit
    itself, so that it compiles in a plain amsmath document."""
    bodies = range(1, 7)
    spec = tmp_path / "chain.yaml"
    spec.write_text(
        "\n".join(
            [
                "name: chain",
                "parameters:",
                "  m: {description: mass}",
                "  k: {description: spring}",
                "inputs:",
                "  u: {description: force}",
                "coordinates:",
                *(f"  x{i}: {{body: mass{i}, inertia: m}}" for i in bodies),
                "elements:",
                *(
                    f"  - {{type: spring, k: k, between: [x{i}, {f'x{i - 1}' if i > 1 else 'ground'}]}}"
                    for i in bodies
                ),
                "  - {type: force, value: u, on: x6}",
                "outputs:",
                "  y: x6",
                "",
            ]
        ),
        encoding="utf-8",
    )
    fragment = equations_latex(build(str(spec)))
    assert "\\setcounter{MaxMatrixCols}{12}\n" in fragment
    assert fragment.count(" & ") > 12 * 11
    document = (
        "\\documentclass{article}\n\\usepackage{amsmath}\n\\begin{document}\n"
        f"{fragment}\\end{{document}}\n"
    )
    result = compile_tex(document, tmp_path)
    assert result.returncode == 0, result.stdout[-3000:]


HOSTILE = r"""name: "evil\\input{secret.txt}"
description: "\\input{secret.txt} \\input{/etc/passwd} ^^5cinput{secret.txt} $x$ & # % _ ~ ^ { } ]["
objective: "\\csname input\\endcsname{secret.txt} \\catcode`\\^^5c=0"
boundary:
  includes: ["\\immediate\\write18{touch pwned-shell}", "a}b{c"]
  excludes: ["\\newwrite\\f\\immediate\\openout\\f=pwned-file.tex\\immediate\\closeout\\f"]
assumptions:
  - "[opt] \\input{secret.txt}"
  - "% comment \\endinput"
  - "line\nbreak \\\\ \\par \\end{document} θ é ☃"
  - "every character escape_text maps: CHARACTERS"
parameters:
  m: {description: "\\input{secret.txt}", unit: "\\write18{touch pwned-shell}"}
  b: {description: "$\\alpha$", unit: "^^5c"}
  k: {description: "}\\end{longtable}", unit: "&&"}
inputs:
  u: {description: "\\include{secret}", unit: "#1"}
coordinates:
  q: {body: "\\input{secret.txt}", inertia: m, description: "\\input{secret.txt}",
      positive: right}
elements:
  - {type: spring, k: k, between: [q, ground]}
  - {type: damper, b: b, between: [q, ground]}
  - {type: force, value: u, on: q, label: "^^5cinput{secret.txt}"}
outputs:
  y: {value: q, description: "\\input{secret.txt}"}
"""


def test_hostile_spec_compiles_and_reads_nothing(tmp_path: pathlib.Path) -> None:
    """Spec text cannot run TeX: the document compiles, opens no file the spec names, runs no
    shell command and writes no file, even with shell escape on (so that only the escaping
    stands in the way) and the secret readable (it sits in the working folder)."""
    spec = tmp_path / "hostile.yaml"
    spec.write_text(HOSTILE.replace("CHARACTERS", "".join(UNICODE_TEXT)), encoding="utf-8")
    (tmp_path / "secret.txt").write_text("TOP SECRET\n", encoding="utf-8")
    result = CliRunner().invoke(app, ["latex", str(spec), "--standalone"])
    assert result.exit_code == 0, result.output
    tex = result.stdout
    assert r"\ensuremath{\backslash}input\{secret.txt\}" in tex
    body = tex.split("\\begin{document}")[1]
    for command in (
        "input",
        "include",
        "write",
        "openout",
        "newwrite",
        "immediate",
        "csname",
        "catcode",
        "endinput",
        "par ",
        "end{document}\n\\",
    ):
        assert f"\\{command}" not in body
    assert "^^" not in tex and body.count("\\end{document}") == 1
    compiled = compile_tex(tex, tmp_path, "-shell-escape")
    assert compiled.returncode == 0, compiled.stdout[-3000:]
    opened = (tmp_path / "model.fls").read_text(encoding="utf-8")
    assert "secret" not in opened and "passwd" not in opened
    assert "TOP SECRET" not in (tmp_path / "model.log").read_text(encoding="utf-8")
    assert sorted(p.name for p in tmp_path.iterdir()) == [
        "hostile.yaml",
        "model.aux",
        "model.fls",
        "model.log",
        "model.pdf",
        "model.tex",
        "secret.txt",
    ]


LATEX_FIELD_SPEC = r"""name: sled
parameters:
  ms: {description: mass of the sled, unit: kg, latex: "m_{s}"}
  mu: {description: viscous friction coefficient, unit: N*s/m, latex: "\\mathit{mu}"}
inputs:
  u: {description: pull, unit: N}
coordinates:
  q: {body: sled, inertia: ms, positive: right, latex: "x"}
elements:
  - {type: damper, b: mu, between: [q, ground]}
  - {type: force, value: u, on: q}
outputs:
  y: {value: q}
"""


def test_a_spec_names_a_symbol_in_latex(write_spec) -> None:
    """mu stays Latin, ms is m_{s}, a coordinate q written x (its dots follow)."""
    text = equations_latex(build(write_spec(LATEX_FIELD_SPEC)))
    assert "  m_{s} \\ddot{x} + \\mathit{mu} \\dot{x} &= u\n" in text
    assert r"\begin{bmatrix} x \\ \dot{x} \end{bmatrix}" in text
    assert r"-\frac{\mathit{mu}}{m_{s}} x_{2} + \frac{1}{m_{s}} u" in text


@pytest.mark.parametrize(
    ("latex", "message"),
    [
        (
            r"\\input{/etc/passwd}",
            r"uses \input; a name's LaTeX may use Greek letters, accents and fonts",
        ),
        ("m_{s", "has an unclosed brace"),
        ("a$b", r"may not hold '$' (letters, digits, _ ^ { } and \commands)"),
    ],
)
def test_a_latex_field_is_safe_latex(run, write_spec, latex: str, message: str) -> None:
    path = write_spec(LATEX_FIELD_SPEC.replace('latex: "m_{s}"', f'latex: "{latex}"'))
    result = run("validate", path)
    assert (result.exit_code, result.stderr) == (
        2,
        f"{path}:3:56: error: the latex of 'ms' {message}\n",
    )
