"""The edges of the circuit, fluid and thermal domains: a circuit without stores as a static
(order-0) model through every command; an op-amp without feedback named as the cause; the
Shockley current kept as one term; each domain's words for its element quantities; a back
emf's term named by its motor."""

from __future__ import annotations

import pytest

from modelgen.elements.base import REGISTRY
from modelgen.errors import ModelgenError
from tests.check_helpers import grade, invalid, one
from tests.test_circuit_variables import circuit, error_of, from_text
from tests.test_kirchhoff import derived, lti, matrix, outputs

STATIC = {
    "resistive_inverting_amplifier": (
        ["v_out = -(R2/R1) v_in", "i_Ra = v_in/R1"],
        [["-R2/R1"], ["1/R1"]],
    ),
    "summing_amplifier": (["v_out = -(Rf/R1) v1 - (Rf/R2) v2"], [["-Rf/R1", "-Rf/R2"]]),
    "noninverting_amplifier": (["v_out = (R2/R1 + 1) v_in"], [["R2/R1 + 1"]]),
    "voltage_divider": (
        ["v_out = (R2/(R1 + R2)) v_in", "i_Ra = v_in/(R1 + R2)"],
        [["R2/(R1 + R2)"], ["1/(R1 + R2)"]],
    ),
}


# ----- the static model ------------------------------------------------------------------------
@pytest.mark.parametrize("name", sorted(STATIC))
def test_a_circuit_without_stores_is_a_static_model(name: str, run) -> None:  # type: ignore[no-untyped-def]
    equations, d = STATIC[name]
    model = derived(name)
    assert model.derivation.unknowns == ()
    assert model.state_space.states == ()
    c = model.classification
    assert (c.order, c.static, c.linear, c.time_invariant) == (0, True, True, True)
    assert c.summary() == "order 0 (static), linear, time-invariant (LTI)"
    assert matrix(model, "D") == d
    assert all(lti(model)[k].rows == 0 for k in "ABE")
    assert lti(model)["C"].cols == 0
    text = run("derive", name, "--plain").stdout
    section = text.split("Governing equations\n===================\n")[1].split("\n\n")[0]
    assert section.splitlines() == [
        "no differential equation: the model is static (order 0); its outputs are algebraic "
        "in the inputs:",
        *(f"    {e}" for e in equations),
    ]


def test_the_inverting_amplifier_report_says_static_plainly(run) -> None:  # type: ignore[no-untyped-def]
    text = run("derive", "resistive_inverting_amplifier", "--plain").stdout
    assert (
        "Step 1. Coordinates and sign conventions:\n  none: no energy store, so no coordinate (a static model)\n"
        in text
    )
    assert text.split("Classification (Lecture 2, §7)\n==============================\n")[1] == (
        "order: 0 (no derivative: a static (algebraic) model, with no state and no initial "
        "condition; the outputs follow from the inputs at every instant)\n"
        "initial conditions: none\n"
        "linear: every term is linear in v_in\n"
        "time-invariant: no coefficient depends explicitly on t (input signals such as v_in(t) "
        "do not make a model time-varying)\n"
        "verdict: order 0 (static), linear, time-invariant (LTI)\n\n"
        "State form (Lecture 2, §8)\n"
        "==========================\n"
        "x = [] (no state: the model is static, so there is no state equation)\n"
        "    y = -(R2/R1) v_in\n"
        "    i_in = v_in/R1\n"
        "LTI: y = D u   with u = [v_in]; y = [y, i_in]\n"
        "    A, B and C are empty (no state); D alone is the model\n"
        "    D = [ -R2/R1 ]\n"
        "        [ 1/R1   ]\n"
    )
    assert (
        "Note: no independent energy store is left: the model is static (order 0), with no "
        "state and no differential equation; each output follows algebraically from the "
        "inputs at every instant\n"
    ) in text


def test_the_static_gain_is_the_transfer_function(run) -> None:  # type: ignore[no-untyped-def]
    result = run("tf", "summing_amplifier", "--plain")
    assert result.exit_code == 0
    assert result.stdout == (
        "Transfer functions (zero initial conditions)\n"
        "============================================\n"
        "Y(s)/v1(s) = -Rf/R1   (input v1 to output y; a static gain: no poles, so the output "
        "follows at once)\n"
        "  poles: none\n"
        "  zeros: none\n"
        "  DC gain G(0): -Rf/R1\n"
        "\n"
        "Y(s)/v2(s) = -Rf/R2   (input v2 to output y; a static gain: no poles, so the output "
        "follows at once)\n"
        "  poles: none\n"
        "  zeros: none\n"
        "  DC gain G(0): -Rf/R2\n"
    )
    numbers = run("tf", "resistive_inverting_amplifier", "-p", "R1=1000", "-p", "R2=10000")
    assert numbers.stdout.splitlines()[2] == (
        "Y(s)/v_in(s) = -10   (input v_in to output y; a static gain: no poles, so the output "
        "follows at once)"
    )


def test_the_static_model_in_json_and_latex(run) -> None:  # type: ignore[no-untyped-def]
    import json

    data = json.loads(run("derive", "summing_amplifier", "--format", "json").stdout)
    assert data["equations"] == []
    assert data["classification"]["order"] == 0
    assert data["classification"]["summary"] == "order 0 (static), linear, time-invariant (LTI)"
    form = data["state_space"]
    assert (form["states"], form["A"], form["B"], form["C"]) == ([], [], [], [[]])
    assert form["D"] == [["-Rf/R1", "-Rf/R2"]]
    assert form["h"] == ["-(Rf/R1)*v1 - (Rf/R2)*v2"]
    assert run("latex", "summing_amplifier").stdout == (
        "% Governing equations\n"
        "\\begin{align}\n"
        "  v_{\\mathrm{out}} &= -\\frac{\\mathit{Rf}}{R_{1}} v_{1} - \\frac{\\mathit{Rf}}{R_{2}} v_{2}\n"
        "\\end{align}\n"
        "% State form: state vector, state and output equations\n"
        "% No state: the model is static (order 0), with no state equation\n"
        "\\begin{align}\n"
        "  y &= -\\frac{\\mathit{Rf}}{R_{1}} v_{1} - \\frac{\\mathit{Rf}}{R_{2}} v_{2}\n"
        "\\end{align}\n"
        "% LTI form and matrices\n"
        "\\begin{align*}\n"
        "  y &= \\mathbf{D} \\mathbf{u}\n"
        "\\end{align*}\n"
        "\\begin{gather*}\n"
        "  \\mathbf{u} = \\begin{bmatrix} v_{1} \\\\ v_{2} \\end{bmatrix} \\\\\n"
        "  \\mathbf{D} = \\begin{bmatrix}\n"
        "    -\\frac{\\mathit{Rf}}{R_{1}} & -\\frac{\\mathit{Rf}}{R_{2}}\n"
        "  \\end{bmatrix}\n"
        "\\end{gather*}\n"
    )


def test_error_a_static_model_has_no_equilibria(run) -> None:  # type: ignore[no-untyped-def]
    result = run("linearize", "voltage_divider", "--equilibria")
    assert result.exit_code == 2
    assert result.stderr == (
        "--equilibria:1:1: error: the model is static (order 0): it has no state, so no "
        "equilibrium to list; its outputs follow from the inputs at every instant (linearize "
        "--at gives their slopes D)\n"
    )
    linear = run("linearize", "voltage_divider", "--plain")
    assert linear.stdout.splitlines()[4:] == [
        "static model (no state): δy = D δu about the point",
        "    D = [ R2/(R1 + R2) ]",
        "        [ 1/(R1 + R2)  ]",
    ]


def test_a_static_model_simulates_as_its_outputs(run) -> None:  # type: ignore[no-untyped-def]
    pytest.importorskip("scipy")
    result = run(
        "simulate",
        "voltage_divider",
        "-p",
        "R1=1",
        "-p",
        "R2=3",
        "-i",
        "v_in=step(4, 0.5)",
        "--t",
        "1",
        "--samples",
        "3",
    )
    assert result.exit_code == 0
    assert result.stdout == "t,y,i\n0,0,0\n0.5,3,1\n1,3,1\n"


def test_check_the_static_model() -> None:
    name = "resistive_inverting_amplifier"
    assert one(name, "order", "0").verdict == "correct"
    assert one(name, "output", "y = -R2/R1*v_in").verdict == "correct"
    assert one(name, "D", "[[-R2/R1], [1/R1]]").verdict == "correct"
    right = one(name, "classification", "linear, time-invariant, static")
    assert right.verdict == "correct"
    wrong = one(name, "order", "1")
    assert [f.message for f in wrong.faults] == [
        "the model is of order 0, not 1: no derivative: a static (algebraic) model, with no "
        "state and no initial condition; the outputs follow from the inputs at every instant"
    ]
    with pytest.raises(ModelgenError) as raised:
        invalid(grade(name, ode=["v_out = -R2/R1*v_in"]))
    assert raised.value.message == (
        "the model is static (order 0): it has no differential equation to check; give its "
        'algebraic equations as outputs (--output "y = ...")'
    )


def test_an_ideal_op_amp_made_static_by_its_virtual_short_keeps_its_note() -> None:
    text = circuit(
        "element",
        "type: voltage_source, name: V1, value: u, between: [in, ground]",
        "type: resistor, name: Ra, R: R, between: [in, n]",
        "type: capacitor, name: C1, C: C, between: [n, ground]",
        "type: resistor, name: Rb, R: R, between: [n, out]",
        "type: opamp, name: U1, inputs: [ground, n], output: [out, ground]",
        extra="outputs: {y: {value: v_out}}\n",
    )
    model = from_text(text)
    assert model.classification.static
    assert outputs(model) == {"y": "-u"}
    notes = model.derivation.notes
    assert (notes[0], notes[1], notes[-1]) == (
        "the circuit stores energy in 0 inductors and 1 capacitor; 1 of them is dependent "
        "(below): its order is 0",
        "C1, U1 inputs form a loop of capacitors: KVL ties their voltages, so one capacitor "
        "charge is not independent and the order drops by one",
        "no independent energy store is left: the model is static (order 0), with no state "
        "and no differential equation; each output follows algebraically from the inputs at "
        "every instant",
    )


# ----- an op-amp without feedback --------------------------------------------------------------
OPEN_LOOP = (
    "type: voltage_source, name: V1, value: u, between: [in, ground]",
    "type: resistor, name: Ra, R: R1, between: [in, n]",
    "type: capacitor, name: C1, C: C, between: [n, ground]",
    "type: resistor, name: Rb, R: R2, between: [out, ground]",
    "type: opamp, name: U1, inputs: [ground, n], output: [out, ground]",
)
NO_FEEDBACK = (
    "circuit.yaml:{line}:5: error: op-amp U1 has no feedback: no element leads from its output "
    "(node out) back to its inverting input (node n), so its output cannot act on its inputs "
    "and the ideal op-amp's virtual short v+ = v- (e(ground) = e(n)) cannot hold with a "
    "finite output: the equations do not determine it; connect a feedback element (a "
    "resistor or capacitor) from out to n, or give the op-amp its open-loop gain A to model "
    "it without feedback"
)


@pytest.mark.parametrize("variables", ["element", "node"])
def test_error_an_op_amp_without_feedback_is_named(variables: str) -> None:
    text = circuit(variables, *OPEN_LOOP, extra="outputs: {y: {value: v_out}}\n")
    assert error_of(text) == NO_FEEDBACK.format(line=12)


def test_error_an_unloaded_op_amp_without_feedback_is_named() -> None:
    text = circuit("node", *OPEN_LOOP[:3], OPEN_LOOP[4], extra="outputs: {y: {value: v_out}}\n")
    assert error_of(text) == NO_FEEDBACK.format(line=11)


def test_feedback_through_a_second_op_amp_is_feedback() -> None:
    # U1 integrates, U2 inverts U1's output back into U1's inverting node: a loop of two stages.
    text = circuit(
        "node",
        "type: voltage_source, name: V1, value: u, between: [in, ground]",
        "type: resistor, name: Ra, R: R, between: [in, n]",
        "type: capacitor, name: C1, C: C, between: [n, a]",
        "type: opamp, name: U1, inputs: [ground, n], output: [a, ground]",
        "type: resistor, name: Rb, R: R1, between: [a, m]",
        "type: resistor, name: Rc, R: R1, between: [m, b]",
        "type: opamp, name: U2, inputs: [ground, m], output: [b, ground]",
        "type: resistor, name: Rd, R: R2, between: [b, n]",
        extra="outputs: {y: {value: v_b}}\n",
    )
    model = from_text(text)
    assert model.classification.order == 1


def test_a_finite_gain_op_amp_needs_no_feedback() -> None:
    finite = "type: opamp, name: U1, inputs: [ground, n], output: [out, ground], A: A"
    text = circuit("node", *OPEN_LOOP[:4], finite, extra="outputs: {y: {value: v_out}}\n")
    model = from_text(text)
    assert outputs(model) == {"y": "-A*x1"}
    assert model.classification.order == 1


# ----- words ------------------------------------------------------------------------------------
def test_the_diode_current_is_one_shockley_term(run) -> None:  # type: ignore[no-untyped-def]
    text = run("derive", "diode_rc_node", "--plain").stdout
    assert "    C v_b' + v_b/R - Is (exp((u - v_b)/VT) - 1) = 0\n" in text
    assert "    x1' = -x1/(C R) + (Is/C) (exp((u - x1)/VT) - 1)\n" in text
    assert "    i_d = Is (exp((u - x1)/VT) - 1)\n" in text


def test_a_diode_answer_in_the_shockley_form_is_right() -> None:
    result = one("diode_rc_node", "ode", "C*v_b' + v_b/R = Is*(exp((u - v_b)/VT) - 1)")
    assert result.verdict == "correct"


def _name_field(kind: str) -> str:
    return next(f.description for f in REGISTRY[kind].fields if f.name == "name")


@pytest.mark.parametrize(
    "kind", ["tank", "orifice", "laminar_resistance", "inertance", "pump", "pressure_source"]
)
def test_fluid_names_in_heads_and_flows(kind: str) -> None:
    if kind not in REGISTRY:
        pytest.skip(f"no element {kind}")
    assert _name_field(kind) == (
        "the element's name (T1, R1, P1, ...); outputs use its quantities h_T1 (the head "
        "h(n1) - h(n2) across it, a pressure over rho g: a tank's level) and q_T1 (the volume "
        "flow through it)"
    )


@pytest.mark.parametrize(
    "kind", ["thermal_capacitance", "thermal_resistance", "heat_source", "temperature_source"]
)
def test_thermal_names_in_temperatures_and_heat_flows(kind: str) -> None:
    assert _name_field(kind) == (
        "the element's name (C1, R1, Q1, ...); outputs use its quantities T_C1 (the "
        "temperature difference T(n1) - T(n2) across it: a capacitance's temperature above "
        "the ambient) and q_C1 (the heat flow through it)"
    )


def test_a_missing_back_emf_is_named_by_its_motor() -> None:
    answers = ["(m + J/r^2)*v' + b*v = (Kt/r)*i_La - F_d", "L*i_La' + R*i_La = V"]
    result = grade("dc_motor_node", ode=answers).results[1]
    assert result.verdict == "wrong"
    assert [f.message for f in result.faults] == [
        "the back emf of motor M (Ke) term (Ke/r) v is missing"
    ]


def test_error_an_output_named_as_the_node_voltage_it_means() -> None:
    text = circuit(
        "node",
        "type: voltage_source, name: V1, value: u, between: [in, ground]",
        "type: resistor, name: Ra, R: R1, between: [in, out]",
        "type: resistor, name: Rb, R: R2, between: [out, ground]",
        extra="outputs: {v_out: {value: v_out}}\n",
    )
    assert error_of(text) == (
        "circuit.yaml:6:26: error: output 'v_out' is defined as itself; to output the quantity "
        "v_out (a node voltage), give the output another name (y: {value: v_out})"
    )
