"""Issue 16, items 2 and 6: feedback in the answer's notation (a LaTeX answer's faults quote
LaTeX from modelgen's printer, as $...$, in the terminal, the JSON and the gradebook), units in
the units the spec declares, elements by their labels; numbers that must stay symbols
(--symbols, the CLI's check: {numbers: symbols})."""

from __future__ import annotations

import json
from pathlib import Path

from modelgen.api import build
from modelgen.check.checker import Checker
from modelgen.check.gradebook.answer_latex import message_latex, safe_math
from modelgen.check.read.answers import from_options
from tests.check_helpers import grade, messages, one
from tests.conftest import ROOT, model_path

MSD = "mass_spring_damper"
PENDULUM_ODE = "J theta'' + b theta' + 9.81 m l sin(theta) = u"
NUMBER_FAULT = "9.81 is g: write g, as this homework asks for the parameters' names"


def faults(result) -> list[tuple[str, str]]:
    return [(f.kind, f.message) for f in result.faults]


# ----- item 6: LaTeX answers get LaTeX feedback -------------------------------------------------
def test_every_term_fault_of_a_latex_answer_quotes_latex() -> None:
    result = one(MSD, "ode", r"m\ddot q - b\dot q + 2kq + k\dot q = u")
    assert (result.verdict, result.latex) == ("wrong", True)
    assert faults(result) == [
        (
            "sign_error",
            r"sign error on the damping term: $-b \dot{q}$ on the left-hand side should be "
            r"$b \dot{q}$ (the damping force opposes the velocity)",
        ),
        ("extra_term", r"extra term $k \dot{q}$: the model has no such term"),
        (
            "wrong_coefficient",
            r"wrong coefficient on the spring term ($q$): $2 k$ where $k$ is expected",
        ),
        ("missing_term", "the disturbance term $d$ is missing"),
        (
            "units",
            r"dimensionally inconsistent: $k \dot{q}$ has units (N/m)*(m/s) (kg*m/s^3), "
            "not N (kg*m/s^2)",
        ),
    ]
    result = one("rotational", "ode", r"J\ddot\theta - b_\theta\dot\theta + k_\theta\theta = \tau")
    assert faults(result) == [
        (
            "sign_error",
            r"sign error on the damping term: $-b_{\theta} \dot{\theta}$ on the left-hand side "
            r"should be $b_{\theta} \dot{\theta}$ (the damping force opposes the velocity)",
        )
    ]
    result = one(MSD, "ode", r"m\ddot q + b q + kq = u + d")
    assert faults(result) == [
        ("missing_term", r"the damping term $b \dot{q}$ is missing"),
        ("extra_term", "extra term $b q$: the model has no such term"),
        (
            "units",
            "dimensionally inconsistent: $b q$ has units (N*s/m)*m (kg*m/s), not N (kg*m/s^2)",
        ),
    ]


def test_a_flipped_term_beside_an_extra_one_is_a_sign_error_and_an_extra_term() -> None:
    # Not "k - b where b is expected": the student wrote two terms in q', each its own fault.
    result = one(MSD, "ode", "m q'' - b q' + k q + k q' = u + d")
    assert faults(result) == [
        (
            "sign_error",
            "sign error on the damping term: -b q' on the left-hand side should be b q' (the "
            "damping force opposes the velocity)",
        ),
        ("extra_term", "extra term k q': the model has no such term"),
        (
            "units",
            "dimensionally inconsistent: k q' has units (N/m)*(m/s) (kg*m/s^3), not N (kg*m/s^2)",
        ),
    ]


def test_the_same_faults_of_a_text_answer_stay_text() -> None:
    result = one(MSD, "ode", "m q'' + b q + k q = u + d")
    assert (result.latex, messages(result)) == (
        False,
        [
            "the damping term b q' is missing",
            "extra term b q: the model has no such term",
            "dimensionally inconsistent: b q has units (N*s/m)*m (kg*m/s), not N (kg*m/s^2)",
        ],
    )


def test_time_dependence_in_latex() -> None:
    result = one("hw3_c", "ode", r"m\ddot x + b\dot x + k(t) x = u")
    assert messages(result) == [
        "$b$ varies with time here: $b(t)$",
        "$k$ is constant in this model; $k(t)$ makes the equation time-varying",
    ]


def test_the_element_by_its_label_in_latex() -> None:
    odes = [
        r"m_s \ddot x_s + b_s (\dot x_s - \dot x_u) + k_s (x_s - x_u) = u",
        r"m_u \ddot x_u + b_s (\dot x_u - \dot x_s) + k_s (x_u - x_s) - k_t y_r = -u",
    ]
    first, second = grade("quarter_car", ode=odes).results
    assert (first.verdict, first.message) == ("correct", "correct: matches the model's equation")
    assert faults(second) == [("missing_term", "the tire stiffness term $k_{t} x_{u}$ is missing")]


def test_units_in_the_units_the_spec_declares() -> None:
    result = one("rlc_series", "ode", r"L \ddot q_e + R \dot q_e + C q_e = v")
    assert messages(result) == [
        r"wrong coefficient on the capacitor C1 ($C$) term ($q_{e}$): $C$ where $\frac{1}{C}$ is "
        "expected",
        "dimensionally inconsistent: $C q_{e}$ has units F*C (s^5*A^3/(kg*m^2)), not V "
        "(kg*m^2/(s^3*A)): $C$ is in F (s^4*A^2/(kg*m^2)) where 1/F (kg*m^2/(s^4*A^2)) is needed",
    ]
    # An angle's rad does not name a momentum: b_theta theta is in N*m*s, the torque in N*m.
    result = one("rotational", "ode", "J theta'' + b_theta theta + k_theta theta = tau")
    assert messages(result)[-1] == (
        "dimensionally inconsistent: b_θ θ has units N*m*s (kg*m^2/s), not N*m (kg*m^2/s^2)"
    )


def test_a_submission_of_both_notations_gets_each_its_own() -> None:
    # \dot x_1 names the spec's state x1 (not a state x_1 of the student's): y = 2*x1 reads.
    graded = grade(
        MSD,
        state=[r"\dot x_1 = x_2", r"\dot x_2 = -\frac{k}{m} x_1 - \frac{b}{m} x_2 + \frac{u}{m}"],
        output=["y = 2*x1"],
        order="3",
    )
    assert [(r.label, r.latex, r.verdict, r.message) for r in graded.results] == [
        ("state 1", True, "correct", "correct"),
        ("state 2", True, "wrong", r"the disturbance term $\frac{1}{m} d$ is missing"),
        ("output", False, "wrong", "wrong coefficient on the term (x1): 2 where 1 is expected"),
        (
            "order",
            True,
            "wrong",
            r"the model is of order 2, not 3: the highest derivative is $\ddot{q}$: second "
            r"order, 2 initial conditions ($q(0)$, $\dot{q}(0)$)",
        ),
    ]
    # Words are LaTeX when a math answer is; a missing equation when one of its kind is.
    graded = grade(MSD, state=[r"\dot x_1 = x_2"], order="3", initial_conditions=r"q(0)")
    assert [(r.label, r.message) for r in graded.results if r.verdict == "wrong"] == [
        ("state x2'", r"the state equation for $\dot{x}_{2}$ is missing"),
        (
            "order",
            r"the model is of order 2, not 3: the highest derivative is $\ddot{q}$: second "
            r"order, 2 initial conditions ($q(0)$, $\dot{q}(0)$)",
        ),
        (
            "initial conditions",
            "q'(0) is missing: an order-2 model needs 2 initial conditions (q(0), q'(0))",
        ),
    ]


def test_json_output_quotes_latex(run) -> None:
    spec = str(ROOT / "models" / "rotational.yaml")
    result = run(
        "check", spec, "--ode", r"$J\ddot\theta + b_\theta\dot\theta = \tau$", "-f", "json"
    )
    assert result.exit_code == 1
    [answer] = json.loads(result.stdout)["answers"]
    assert answer["message"] == r"the spring term $k_{\theta} \theta$ is missing"
    assert answer["faults"] == [
        {"kind": "missing_term", "message": r"the spring term $k_{\theta} \theta$ is missing"}
    ]


def test_the_gradebook_typesets_the_printers_math_and_escapes_anything_else() -> None:
    message = r"the spring term $k_{\theta} \theta$ is missing"
    assert message_latex(message, True) == r"the spring term $k_{\theta} \theta$ is missing"
    # A text answer's message is text, whatever it holds.
    assert (
        message_latex("b_θ θ' is missing", False)
        == r"b\_\ensuremath{\theta} \ensuremath{\theta}' is missing"
    )
    assert safe_math(r"\frac{m^{2} g l^{3}}{J} \sin {\theta}")
    assert safe_math(r"\left(k_{s} + k_{t}\right) x_{u}")
    for hostile in (r"\input{/etc/passwd}", r"^^5cinput{x}", r"\def\x{y}", r"q}\write18{"):
        assert not safe_math(hostile), hostile
    assert message_latex(r"the $\input{/etc/passwd}$ term", True) == (
        r"the \texttt{\ensuremath{\backslash}input\{/etc/passwd\}} term"
    )
    # Unbalanced dollars (a label of the spec's holding one) leave the whole message text.
    assert message_latex(r"the $5 spring $k$ term", True) == (
        r"the \ensuremath{\$}5 spring \ensuremath{\$}k\ensuremath{\$} term"
    )


# ----- item 2: numbers for parameters -----------------------------------------------------------
def test_a_number_for_a_parameter_is_right_with_a_note(run) -> None:
    spec = str(ROOT / "models" / "pendulum.yaml")
    result = run("check", spec, "--ode", PENDULUM_ODE)
    assert result.exit_code == 0
    assert result.stdout.splitlines() == [
        f"ode: {PENDULUM_ODE}",
        "  correct: matches the model's equation (9.81 is g)",
        "score: 1/1 answer right",
    ]
    result = run("check", spec, "--ode", r"$J\ddot\theta + b\dot\theta + 9.81 m l \sin\theta = u$")
    assert (
        result.stdout.splitlines()[1] == "  correct: matches the model's equation ($9.81$ is $g$)"
    )


def test_symbols_flag_keeps_numbers_symbols(run) -> None:
    spec = str(ROOT / "models" / "pendulum.yaml")
    result = run("check", spec, "--symbols", "--ode", PENDULUM_ODE)
    assert result.exit_code == 1
    assert result.stdout.splitlines() == [
        f"ode: {PENDULUM_ODE}",
        "  wrong:",
        f"    - {NUMBER_FAULT}",
        "score: 0/1 answer right",
    ]
    latex = r"$J\ddot\theta + b\dot\theta + 9.81 m l \sin\theta = u$"
    result = run("check", spec, "--symbols", "--ode", latex)
    assert result.stdout.splitlines()[2] == (
        "    - $9.81$ is $g$: write $g$, as this homework asks for the parameters' names"
    )
    # The names themselves stay right, with or without the flag.
    result = run("check", spec, "--symbols", "--ode", "J theta'' + b theta' + m g l sin(theta) = u")
    assert (result.exit_code, result.stdout.splitlines()[1]) == (
        0,
        "  correct: matches the model's equation",
    )


def test_the_checkers_numbers_option_over_the_spec() -> None:
    answers = from_options({"ode": [PENDULUM_ODE]})
    [values] = Checker(build(model_path("pendulum"))).check(answers).results
    [symbols] = Checker(build(model_path("pendulum")), numbers="symbols").check(answers).results
    assert (values.verdict, symbols.verdict, faults(symbols)) == (
        "correct",
        "wrong",
        [("number_for_parameter", NUMBER_FAULT)],
    )


def test_grade_symbols_flag(run, tmp_path: Path) -> None:
    assignment = tmp_path / "quiz.yaml"
    assignment.write_text("title: Quiz\nproblems:\n  p: {spec: pendulum, items: {ode: 2}}\n")
    folder = tmp_path / "class"
    folder.mkdir()
    (folder / "ada.yaml").write_text(f'p: {{ode: "{PENDULUM_ODE}"}}\n', encoding="utf-8")

    def item(*more: str) -> tuple:
        result = run("grade", str(assignment), str(folder), "-f", "json", "-j", "1", *more)
        [student] = json.loads(result.stdout)["students"]
        [graded] = student["items"]
        return result.exit_code, graded["earned"], graded["status"], graded["results"][0]["message"]

    assert item() == (0, 2.0, "correct", "correct: matches the model's equation (9.81 is g)")
    assert item("--symbols") == (1, 0.0, "wrong", NUMBER_FAULT)


def test_mesh_charges_in_latex() -> None:
    first, second = grade(
        "two_mesh_rlc",
        ode=[
            r"$R_1\dot q_1 + \frac{q_1 - q_2}{C} = V$",
            r"$L\ddot q_2 + R_1\dot q_2 + \frac{q_2 - q_1}{C} = 0$",
        ],
    ).results
    assert (first.verdict, first.message) == (
        "correct",
        "correct: it holds on the model's solutions (Kirchhoff's laws before reduction, in "
        "$q_{1}$, $q_{2}$)",
    )
    assert faults(second) == [
        (
            "wrong_coefficient",
            r"wrong coefficient on the resistor R2 ($R_{2}$) term ($\dot{q}_{2}$): $R_{1}$ where "
            "$R_{2}$ is expected",
        )
    ]


def test_an_unknown_name_lists_the_names_to_type_in_text() -> None:
    [result] = grade("dc_motor", ode=[r"$L\dot i + R i = V - K_e \omega$"]).results
    assert result.verdict == "invalid"
    assert result.message == (
        "--ode:1:26: error: unknown name 'omega': the model's coordinates are i, w; its "
        "parameters and inputs are R, L, Ke, Kt, J, b, V, tl (its states are x1, x2)"
    )


def test_notes_on_how_an_answer_was_read_cost_nothing(run, tmp_path: Path) -> None:
    """'2 -0' read as two entries is a note: the wrong entry beside it keeps its partial credit;
    time_dependence is a fault kind an assignment may give credit for."""
    assignment = tmp_path / "quiz.yaml"
    assignment.write_text(
        "title: Quiz\npartial_credit: {wrong_entry: 0.5, time_dependence: 0.25}\nproblems:\n"
        "  p: {spec: mass_spring_damper, items: {C: 2, ode: 4}}\n",
        encoding="utf-8",
    )
    folder = tmp_path / "class"
    folder.mkdir()
    (folder / "ada.yaml").write_text(
        "p: {C: '[2 -0]', ode: \"m q'' + b(t) q' + k q = u + d\"}\n", encoding="utf-8"
    )
    result = run("grade", str(assignment), str(folder), "-f", "json", "-j", "1")
    [student] = json.loads(result.stdout)["students"]
    assert {i["item"]: (i["earned"], i["status"]) for i in student["items"]} == {
        "C": (1.0, "partial"),
        "ode": (1.0, "partial"),
    }
