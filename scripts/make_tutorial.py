"""Write docs/tutorial.md: Lecture 2's modelling workflow (§10) done with modelgen on two bundled
models, with the real output of every command pasted in, so the tutorial cannot drift.

``python scripts/make_tutorial.py`` runs each command as a subprocess (``python -m modelgen``,
output piped, so plain) and rewrites the file (and docs/fit_msd_step.png, the plot of the fit
it runs); ``--check`` only reports whether they are current.
"""

from __future__ import annotations

import os
import pathlib
import subprocess
import sys
import tempfile
from collections.abc import Callable

ROOT = pathlib.Path(__file__).resolve().parent.parent
TUTORIAL = ROOT / "docs" / "tutorial.md"
FIGURE = ROOT / "docs" / "fit_msd_step.png"  # the fit's plot, written by the tutorial's run
_figure: dict[str, bytes] = {}
Runner = Callable[[list[str], pathlib.Path], str]


def run_subprocess(args: list[str], cwd: pathlib.Path) -> str:
    """``modelgen ARGS`` run for real, as a user would, in ``cwd``."""
    result = subprocess.run(
        [sys.executable, "-m", "modelgen", *args],
        cwd=cwd,
        check=False,
        capture_output=True,
        text=True,
        timeout=300,
        env={**os.environ, "NO_COLOR": "1"},
    )
    # `check` and `grade` exit 1 for a wrong answer: that is the output the tutorial shows.
    wrong_answer = args[:1] in (["check"], ["grade"]) and result.returncode == 1
    if result.returncode != 0 and not wrong_answer:
        raise RuntimeError(
            f"modelgen {' '.join(args)} exited with {result.returncode}:\n{result.stderr}"
        )
    return result.stdout


def sections(report: str) -> dict[str, str]:
    """The plain derive report split at its section titles (a title over a line of '=')."""
    lines = report.splitlines()
    found: dict[str, str] = {}
    starts = [i for i in range(len(lines) - 1) if lines[i] and lines[i + 1] == "=" * len(lines[i])]
    for index, start in enumerate(starts):
        end = starts[index + 1] if index + 1 < len(starts) else len(lines)
        found[lines[start]] = "\n".join(lines[start:end]).rstrip() + "\n"
    return found


def block(text: str, language: str = "text") -> str:
    return f"```{language}\n{text.rstrip()}\n```\n"


def shell(command: str, output: str) -> str:
    """A command and its output, as they appear in a terminal."""
    return f"```console\n$ {command}\n{output.rstrip()}\n```\n"


def section_of(report: dict[str, str], prefix: str) -> str:
    return next(body for title, body in report.items() if title.startswith(prefix))


def drawn(run: Runner, scratch: pathlib.Path, model: str) -> str:
    """``modelgen draw MODEL -o MODEL.svg`` run for real; the figure must be the one
    docs/drawings/ shows (scripts/make_drawings.py writes those), so the tutorial's pictures
    are what the command draws."""
    output = run(["draw", model, "-o", f"{model}.svg"], scratch)
    figure = (scratch / f"{model}.svg").read_text(encoding="utf-8")
    shown = ROOT / "docs" / "drawings" / f"{model}.svg"
    if not shown.exists() or shown.read_text(encoding="utf-8") != figure:
        raise RuntimeError(f"{shown} is out of date: run python scripts/make_drawings.py first")
    return shell(f"modelgen draw {model} -o {model}.svg", output)


def see_your_system(run: Runner, scratch: pathlib.Path) -> str:
    return "\n".join(
        [
            "### See your system\n",
            (
                "Before deriving anything, look at what the spec describes: `modelgen draw` draws "
                "the system as the lecture's figures do, from the spec alone. A spring tied to the "
                "wrong body, a force pointing the wrong way or a coordinate counted the other way "
                "shows at a glance:\n"
            ),
            drawn(run, scratch, "mass_spring_damper"),
            "![the mass-spring-damper as modelgen draw makes it](drawings/mass_spring_damper.svg)\n",
            (
                "The wall is hatched on its far side, the spring and damper join it to the mass, "
                "the forces u and d point the way the spec declares them (along q, to the right), "
                "and the arrow over the mass is q's positive sense. A system that moves up and down "
                "is drawn upright, standing on its road or hanging from its ceiling, and one whose "
                "force is declared `direction: negative` has its arrow reversed; the quarter car's "
                "actuator pushes the body up and the wheel down:\n"
            ),
            drawn(run, scratch, "quarter_car"),
            "![the quarter car as modelgen draw makes it](drawings/quarter_car.svg)\n",
            (
                "`-o figure.tex` writes the same figure as a TikZ picture for a homework sheet "
                "(`--standalone` for a document of its own), `-o figure.png` a PNG (the `sim` "
                "extra), and `modelgen latex --standalone` puts the figure in its write-up. "
                "[`drawings.md`](drawings.md) shows every bundled model's figure.\n"
            ),
        ]
    )


def example_one(run: Runner, scratch: pathlib.Path) -> str:
    spec = "models/mass_spring_damper.yaml"
    derived = run(["derive", spec, "--plain"], ROOT)
    report = sections(derived)
    source = (ROOT / spec).read_text(encoding="utf-8")
    return "\n".join(
        [
            "## Example 1: the mass–spring–damper (Lecture 2, §5, Eq. 8)\n",
            (
                "A spec is a YAML file that records the modelling decisions of the workflow, one field "
                "per decision. This is the bundled one; `modelgen new NAME --from mass_spring_damper` "
                "copies it to start your own:\n"
            ),
            shell(
                "modelgen new my_msd --from mass_spring_damper",
                run(["new", "my_msd", "--from", "mass_spring_damper"], scratch),
            ),
            block(source, "yaml"),
            (
                "`modelgen validate` checks the spec before anything is derived: a misspelled name or "
                "a malformed expression is reported with its file, line and column.\n"
            ),
            shell(f"modelgen validate {spec}", run(["validate", spec], ROOT)),
            see_your_system(run, scratch),
            "### Steps 1 and 2: objective, system boundary and assumptions\n",
            (
                "The fields `objective`, `boundary` (what the model includes, what it leaves outside) "
                "and `assumptions` open the derivation, exactly as the lecture states them before "
                f"deriving anything. Every block below is a section of `modelgen derive {spec}`:\n"
            ),
            block(section_of(report, "Model")),
            "### Step 3: coordinates and sign conventions\n",
            (
                "Each coordinate names its body, its inertia and its positive direction. Forces are "
                "written along that direction, as the free-body diagram of Fig. 3 draws them. The "
                "Derivation section numbers its steps as the lecture's §5 example does:\n"
            ),
            block(section_of(report, "Derivation")),
            "### Step 4: inputs, disturbances, outputs, states and parameters\n",
            (
                "Every declared name takes one of the roles of the lecture's Table 1. The states are "
                "chosen by modelgen (x1 = q, x2 = q', as in Eq. 12); the output is what the sensor "
                "measures:\n"
            ),
            block(section_of(report, "Quantities")),
            "### Steps 5 and 6: apply the physical law, obtain and check the equation\n",
            (
                "Newton's second law sums the forces of Step 3 (the Derivation section above); moving "
                "the unknowns to the left gives the governing equation, Eq. (8). Check it as the "
                "lecture asks: every term is a force; the spring and damper terms carry a plus sign on "
                "the left, so they oppose motion; with b = k = 0 it reduces to m q'' = u + d.\n"
            ),
            block(section_of(report, "Governing")),
            (
                "`modelgen units` does the dimensional check term by term, from the units the spec "
                "declares:\n"
            ),
            shell(f"modelgen units {spec}", run(["units", spec], ROOT)),
            (
                "The classification (§7) gives the order, the initial conditions it needs, and each "
                "verdict with the term that decides it:\n"
            ),
            block(section_of(report, "Classification")),
            (
                "The first-order state form (§8, Eqs. 13 and 14) and, because the model is linear and "
                "time-invariant, its matrices:\n"
            ),
            block(section_of(report, "State form")),
            "### Step 7: validate, refine, write up\n",
            (
                "Refining a model means changing an assumption in the spec and deriving again: a "
                "cubic spring (`models/cubic_spring.yaml`, Eq. 10) or Coulomb friction "
                "(`models/coulomb_friction.yaml`) turn the same mass into a nonlinear model. For the "
                "write-up, `modelgen latex` prints the equations in LaTeX, in the same order as the "
                "text; `--standalone -o msd.tex` writes a complete document that compiles with "
                "`pdflatex msd.tex`:\n"
            ),
            shell(f"modelgen latex {spec}", run(["latex", spec], ROOT)),
            fit_section(run, scratch, spec),
            "### Checking homework\n",
            (
                "A student's answer is checked against the derived model: an equation is right up to "
                "a nonzero factor and rearrangement, in plain syntax or LaTeX, and a wrong one is "
                "told what is wrong. Homework 4's state equations, the first with a sign error on "
                "the input (exit code 1 when anything is wrong):\n"
            ),
            shell(
                'modelgen check models/hw4_state_form.yaml --state "x1\' = x2" '
                '--state "x2\' = -(k/m)*x1 - (b/m)*x2 - u/m"',
                run(
                    [
                        "check",
                        "models/hw4_state_form.yaml",
                        "--state",
                        "x1' = x2",
                        "--state",
                        "x2' = -(k/m)*x1 - (b/m)*x2 - u/m",
                    ],
                    ROOT,
                ),
            ),
            "and Eq. (8) in LaTeX, divided by m:\n",
            shell(
                f"modelgen check {spec} --ode '\\ddot{{q}} + \\frac{{b}}{{m}}\\dot{{q}} + "
                f"\\frac{{k}}{{m}}q = \\frac{{u + d}}{{m}}'",
                run(
                    [
                        "check",
                        spec,
                        "--ode",
                        "\\ddot{q} + \\frac{b}{m}\\dot{q} + \\frac{k}{m}q = \\frac{u + d}{m}",
                    ],
                    ROOT,
                ),
            ),
        ]
    )


def fit_section(run: Runner, scratch: pathlib.Path, spec: str) -> str:
    """Step 7 with data: fit m, b, k to a measured step response, validate on held-out data."""
    data, held_out = "models/data/msd_step.csv", "models/data/msd_step_validation.csv"
    flags = ["--ic", "q=0", "--ic", "q'=0", "--validate", held_out]
    plot = scratch / "fit.png"
    output = run(["fit", spec, data, *flags, "--plot", os.fspath(plot)], ROOT)
    if plot.exists():
        _figure["png"] = plot.read_bytes()
    head = (ROOT / data).read_text(encoding="utf-8").splitlines()[:8]
    return "\n".join(
        [
            "### Fit the model to lab data\n",
            (
                "Step 7 compares predicted and measured behaviour. `models/data/msd_step.csv` is a "
                "step response of the cart: a 5 N step of u at t = 0.5 s, the position y sampled "
                "every 10 ms. (It is synthetic, made by `scripts/make_fit_data.py` from known "
                "parameters with stated noise, so the fit can be checked.) The spec gives m, b "
                "and k no `value:`, so `modelgen fit` estimates all three, by least squares on the "
                "exact discretisation of the state form; the cart starts at rest (`--ic`), and a "
                "second experiment, not used in the fit, checks the model (`--validate`):\n"
            ),
            block("\n".join(head)),
            shell(
                f'modelgen fit {spec} {data} --ic q=0 --ic "q\'=0" --validate {held_out} '
                "--plot fit.png",
                output,
            ),
            (
                "Every estimate comes with its standard error and 95 % interval; the intervals "
                "hold the values the data was made from (m = 2 kg, b = 3 N s/m, k = 20 N/m). The "
                "residual is white (Ljung-Box p well above 0.01), and the held-out experiment is "
                "predicted to the noise. `fit.png` shows measured and predicted output with the "
                "residual beneath, for both experiments:\n"
            ),
            "![measured and predicted position of the cart, and the residuals](fit_msd_step.png)\n",
            (
                "`--write-values fitted.yaml` writes the spec with the estimates as `value:`s. A "
                "free response alone (no force applied) cannot tell the mass from the stiffness: "
                '`fit` says so, "only b/m and k/m can be estimated from this data; fix m or add '
                'a measured force u", and prints those two combinations with their intervals '
                "(`docs/fit.md`).\n"
            ),
        ]
    )


def example_two(run: Runner) -> str:
    spec = "models/pendulum.yaml"
    source = (ROOT / spec).read_text(encoding="utf-8")
    return "\n".join(
        [
            "## Example 2: the nonlinear pendulum (Lecture 2, §7)\n",
            (
                "The same workflow for a rotational body: the coordinate is the angle `theta` with "
                "inertia `J`, the loads are torques, and gravity enters through `sin(theta)`. The "
                "spec:\n"
            ),
            block(source, "yaml"),
            (
                "The whole derivation in one command. Read it against the workflow: Model (Steps 1 "
                "and 2), Quantities (Step 4), Derivation (Steps 3 and 5), Governing equations and "
                "Classification (Step 6). The sine makes the model nonlinear but smooth, and with "
                "constant parameters it stays time-invariant; it still has a first-order state form, "
                "but no A, B, C, D matrices:\n"
            ),
            shell(f"modelgen derive {spec}", run(["derive", spec], ROOT)),
            (
                "Step 7 asks where the model is used. Near the hanging equilibrium θ = 0 the sine is "
                "close to θ, and `modelgen linearize` gives the linear model that holds there:\n"
            ),
            shell(
                f"modelgen linearize {spec} --at theta=0",
                run(["linearize", spec, "--at", "theta=0"], ROOT),
            ),
            (
                "The JSON form carries the same results for scripts and grading; here the "
                "classification alone:\n"
            ),
            shell(
                f"modelgen classify {spec} --format json",
                run(["classify", spec, "--format", "json"], ROOT),
            ),
            (
                "And the LaTeX of the equations, with θ written `\\theta` and θ̇ written "
                "`\\dot{\\theta}`:\n"
            ),
            shell(f"modelgen latex {spec}", run(["latex", spec], ROOT)),
        ]
    )


def grading(run: Runner) -> str:
    assignment = "models/homework/assignment.yaml"
    folder = "models/homework/submissions"
    one = f"{folder}/claude_shannon.yaml"
    return "\n".join(
        [
            "## Grading a homework\n",
            (
                "`modelgen grade` grades a whole class against an assignment file written once: "
                "the problems, each with its spec, the items asked for, their points, and the "
                "partial credit a fault keeps (`docs/grading.md` describes it all). The lecture's "
                "homework 1-4, as the bundled example has it:\n"
            ),
            block((ROOT / assignment).read_text(encoding="utf-8"), "yaml"),
            (
                "A student hands in one file with every problem, or a folder with a file per "
                "problem (`ramanujan/hw1.yaml`, ...). This one has two answers that cannot be "
                "read; each is that item's error, and the rest is graded:\n"
            ),
            block((ROOT / one).read_text(encoding="utf-8"), "yaml"),
            (
                "The whole class, 21 submissions in both layouts: points per problem over the "
                "points possible (extra credit can pass them), the items left for the instructor "
                "(free text), and notes on what was not graded:\n"
            ),
            shell(
                f"modelgen grade {assignment} {folder}", run(["grade", assignment, folder], ROOT)
            ),
            (
                "Each student gets feedback (here as Markdown; `latex` writes a document that "
                "pdflatex compiles): every answer quoted, with what is wrong and the points:\n"
            ),
            shell(
                f"modelgen grade {assignment} {one} --submission -f markdown",
                run(["grade", assignment, one, "--submission", "-f", "markdown"], ROOT),
            ),
            (
                "The gradebook Canvas imports (Moodle's is `-f moodle`): one row per student, one "
                "column per item and the total, and the points possible. `--report "
                "canvas=grades.csv` writes it beside the summary; `--report gradescope=...` or "
                "`prairielearn=...` with `--submission` is an autograder's `results.json`:\n"
            ),
            shell(
                f"modelgen grade {assignment} {folder} -f canvas",
                run(["grade", assignment, folder, "-f", "canvas"], ROOT),
            ),
        ]
    )


def checked(run: Runner, text: str, args: list[str]) -> str:
    """One `modelgen check` run, shown as its command line and its output."""
    return shell(text, run(["check", *args], ROOT))


def other_forms(run: Runner) -> str:
    """Answers in the textbook's own variables, MATLAB matrices and fixed states (issue 16)."""
    mesh = "models/two_mesh_rlc.yaml"
    msd = "models/mass_spring_damper.yaml"
    pendulum = "models/pendulum.yaml"
    return "\n".join(
        [
            "## Checking answers written in other forms\n",
            (
                "An answer is right when it describes the model's behaviour, whatever variables "
                "or notation it uses; it is wrong when it does not, and then the fault is named.\n"
            ),
            "### Element variables and mesh charges\n",
            (
                "The governing equations may use the outputs' names and the mesh charges "
                "Kirchhoff's laws are written in, even where modelgen reduced the order. The two "
                "meshes of `two_mesh_rlc` share a capacitor, so the model needs only q_C1 and i2; "
                "the textbook's mesh charges are still right, with a note:\n"
            ),
            checked(
                run,
                f'modelgen check {mesh} --ode "R1 q1\' + (q1 - q2)/C = V" '
                "--ode \"L q2'' + R2 q2' + (q2 - q1)/C = 0\"",
                [
                    mesh,
                    "--ode",
                    "R1 q1' + (q1 - q2)/C = V",
                    "--ode",
                    "L q2'' + R2 q2' + (q2 - q1)/C = 0",
                ],
            ),
            "and a wrong term is named by its element:\n",
            checked(
                run,
                f'modelgen check {mesh} --ode "R1 q1\' + (q1 - q2)/C = V" '
                "--ode \"L q2'' + R1 q2' + (q2 - q1)/C = 0\"",
                [
                    mesh,
                    "--ode",
                    "R1 q1' + (q1 - q2)/C = V",
                    "--ode",
                    "L q2'' + R1 q2' + (q2 - q1)/C = 0",
                ],
            ),
            (
                "The parallel RLC's outputs are y = v_C1 and i_out = i_L1; its node equation and "
                "the inductor's law in them:\n"
            ),
            checked(
                run,
                'modelgen check models/rlc_parallel.yaml --ode "C y\' + y/R + i_out = i" '
                '--ode "L i_out\' = y"',
                [
                    "models/rlc_parallel.yaml",
                    "--ode",
                    "C y' + y/R + i_out = i",
                    "--ode",
                    "L i_out' = y",
                ],
            ),
            (
                "A spring or damper given a `name:` exports its stretch and force the same way: "
                "`quarter_car_named` names its suspension spring `s` and damper `d`, so delta_s, "
                "delta_d' and f_s = k_s delta_s, f_d = b_s delta_d' are outputs and answers:\n"
            ),
            checked(
                run,
                "modelgen check models/quarter_car_named.yaml "
                "--ode \"m_s x_s'' + f_s + f_d = u\" "
                '--ode "m_u x_u\'\' + k_t (x_u - y_r) = f_s + f_d - u" --output "travel = delta_s"',
                [
                    "models/quarter_car_named.yaml",
                    "--ode",
                    "m_s x_s'' + f_s + f_d = u",
                    "--ode",
                    "m_u x_u'' + k_t (x_u - y_r) = f_s + f_d - u",
                    "--output",
                    "travel = delta_s",
                ],
            ),
            "### MATLAB matrices\n",
            (
                "Inside brackets, whitespace separates entries and `;` separates rows, as in "
                "MATLAB and Octave; where a sign could start an entry or subtract, the answer "
                "says how it was read:\n"
            ),
            checked(
                run,
                f'modelgen check {msd} --A "[0 1; -k/m -b/m]" --B "[0; 1/m]" --C "[1 0]"',
                [msd, "--A", "[0 1; -k/m -b/m]", "--B", "[0; 1/m]", "--C", "[1 0]"],
            ),
            "Rows in the wrong order are named as such:\n",
            checked(
                run,
                f'modelgen check {msd} --A "[-k/m -b/m; 0 1]"',
                [msd, "--A", "[-k/m -b/m; 0 1]"],
            ),
            "### Fixed states\n",
            (
                "Any valid choice of states is right by default: with the momentum m q' as the "
                "second state, A and B differ from the spec's and are still correct. When the "
                "homework fixes the states, `--states fixed` (or `check: {states: fixed}` in the "
                "spec) grades them in the spec's states only:\n"
            ),
            checked(
                run,
                f'modelgen check {msd} --states "x1 = q, x2 = m*q\'" --A "[0 1/m; -k -b/m]" '
                '--B "[0; 1]"',
                [msd, "--states", "x1 = q, x2 = m*q'", "--A", "[0 1/m; -k -b/m]", "--B", "[0; 1]"],
            ),
            checked(
                run,
                f'modelgen check {msd} --states fixed --A "[0 1/m; -k -b/m]" --B "[0; 1]"',
                [msd, "--states", "fixed", "--A", "[0 1/m; -k -b/m]", "--B", "[0; 1]"],
            ),
            "### Time dependence\n",
            (
                "b(t) is not b: a constant parameter written with (t) makes the equation "
                "time-varying, and a time-varying one written without it makes it time-invariant "
                "(Homework 3):\n"
            ),
            checked(
                run,
                "modelgen check models/hw3_c.yaml --ode \"m x'' + b x' + k(t) x = u\"",
                ["models/hw3_c.yaml", "--ode", "m x'' + b x' + k(t) x = u"],
            ),
            "### Feedback in the answer's notation\n",
            (
                "Feedback on a LaTeX answer quotes its terms in LaTeX, each as `$...$` (a LaTeX "
                "gradebook typesets them), and units in the units the spec declares (C in F, so "
                "1/C in 1/F):\n"
            ),
            checked(
                run,
                "modelgen check models/rlc_series.yaml --ode "
                "'$L\\ddot q_e + R\\dot q_e + C q_e = v$'",
                ["models/rlc_series.yaml", "--ode", "$L\\ddot q_e + R\\dot q_e + C q_e = v$"],
            ),
            "### Numbers for parameters\n",
            (
                "A parameter with a numeric `value:` may be answered by the number; the answer is "
                "right, with a note. `--symbols` (or the spec's `check: {numbers: symbols}`) "
                "asks for the names:\n"
            ),
            checked(
                run,
                f"modelgen check {pendulum} --ode \"J theta'' + b theta' + 9.81 m l sin(theta) = u\"",
                [pendulum, "--ode", "J theta'' + b theta' + 9.81 m l sin(theta) = u"],
            ),
            checked(
                run,
                f"modelgen check {pendulum} --symbols --ode "
                "\"J theta'' + b theta' + 9.81 m l sin(theta) = u\"",
                [pendulum, "--symbols", "--ode", "J theta'' + b theta' + 9.81 m l sin(theta) = u"],
            ),
        ]
    )


def tutorial(run: Runner = run_subprocess) -> str:
    with tempfile.TemporaryDirectory(prefix="modelgen-tutorial-") as scratch:
        first = example_one(run, pathlib.Path(scratch))
    return "\n".join(
        [
            "# Tutorial: Lecture 2's modelling workflow with modelgen\n",
            (
                "Lecture 2 (§10) turns a physical system into a dynamic model in seven steps: define "
                "the objective and the system boundary; state the modelling assumptions; choose "
                "coordinates and sign conventions; identify inputs, disturbances, outputs, states and "
                "parameters; apply physical laws; obtain and check the differential equations; "
                "validate and refine. This tutorial does them with modelgen for two bundled models. "
                "`modelgen models` lists the others; `docs/cli.md` describes every command.\n"
            ),
            (
                "<!-- Generated by scripts/make_tutorial.py from real runs: do not edit by hand. "
                "Regenerate with `python scripts/make_tutorial.py`. -->\n"
            ),
            first,
            example_two(run),
            other_forms(run),
            grading(run),
        ]
    )


def main(argv: list[str]) -> int:
    text = tutorial()
    current = TUTORIAL.read_text(encoding="utf-8") if TUTORIAL.exists() else None
    figure = _figure.get("png", b"")
    old_figure = FIGURE.read_bytes() if FIGURE.exists() else b""
    if "--check" in argv:
        if current != text or figure != old_figure:
            sys.stderr.write(f"{TUTORIAL} is out of date: run python scripts/make_tutorial.py\n")
            return 1
        return 0
    if current != text:
        TUTORIAL.write_text(text, encoding="utf-8", newline="\n")
        print(f"wrote {TUTORIAL.relative_to(ROOT)}")
    if figure and figure != old_figure:
        FIGURE.write_bytes(figure)
        print(f"wrote {FIGURE.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
