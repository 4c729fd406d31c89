"""Motors in the element and node variables, and nonlinear resistor and capacitor laws in every
method: the equations by hand, the methods agreeing with each other, and the refusals located
and naming the method that works."""

from __future__ import annotations

import dataclasses

import pytest
import sympy

from modelgen.spec.load import load_spec
from tests.conftest import model_path
from tests.test_circuit_variables import circuit, error_of, from_text
from tests.test_kirchhoff import derived, equations, matrix, outputs

MOTOR = (
    "type: voltage_source, name: Va, value: u, between: [a, ground]",
    "type: resistor, name: Ra, R: R, between: [a, b]",
    "type: inductor, name: La, L: L, between: [b, c]",
    "type: dc_motor, name: M, between: [c, ground], shaft: theta, Ke: k, Kt: k",
    "type: rotational_damper, b: a, between: [theta, ground]",
)
SHAFT = (
    "coordinates:\n  theta: {domain: rotational, body: rotor, inertia: m, velocity: w, "
    "description: angle}\n"
)


@pytest.mark.parametrize("variables", ["element", "node"])
def test_dc_motor_in_the_armature_current(variables: str) -> None:
    """L i' + R i + Ke w = V and J w' + b w = Kt i, as the charge variables give them."""
    model = from_text(circuit(variables, *MOTOR, extra=SHAFT, domain="mixed"))
    assert equations(model) == ["m*w' + a*w = k*i_La", "L*i_La' + R*i_La + k*w = u"]
    assert [str(s.meaning) for s in model.state_space.states] == ["w", "i_La"]


def test_bundled_motor_with_a_gear_in_element_variables() -> None:
    model = derived("dc_motor_element_states")
    assert equations(model) == [
        "(J_L + J_m*n^2)*w' + (b_L + b_m*n^2)*w = Kt*n*i_La",
        "L*i_La' + R*i_La + Ke*n*w = V",
    ]
    assert matrix(model, "A") == [
        ["-(b_L + b_m*n^2)/(J_L + J_m*n^2)", "Kt*n/(J_L + J_m*n^2)"],
        ["-Ke*n/L", "-R/L"],
    ]
    assert outputs(model) == {"y": "x1", "i_a": "x2", "torque": "Kt*x2"}
    steps = [b.law for b in model.derivation.balances]
    assert steps[-1] == (
        "Kirchhoff's voltage law around the loop of inductor La (Va, Ra, La, M): its voltage is "
        "the sum of the tree voltages around it"
    )


def test_bundled_motor_with_a_rack_in_node_variables() -> None:
    model = derived("dc_motor_node")
    assert equations(model) == [
        "(m + J/r^2)*v' + b*v = (Kt/r)*i_La - F_d",
        "L*i_La' + R*i_La + (Ke/r)*v = V",
    ]
    assert outputs(model) == {"y": "x1", "v_motor": "(Ke/r)*x1", "i_a": "x2"}
    laws = [b.law for b in model.derivation.balances]
    assert "Kirchhoff's current law at node c: the currents leaving sum to zero" in laws
    assert (
        "dc motor M stores no energy: KCL fixes its current without a derivative, so "
        "i_M = i_La is eliminated"
    ) in model.derivation.notes


def test_motor_across_a_capacitor_carries_its_voltage_in_the_speed() -> None:
    """No armature inductance and a capacitor across the motor: v_C = Ke w, one state."""
    elements = (
        "type: voltage_source, name: Va, value: u, between: [a, ground]",
        "type: resistor, name: Ra, R: R, between: [a, b]",
        "type: capacitor, name: C1, C: C, between: [b, ground]",
        "type: dc_motor, name: M, between: [b, ground], shaft: theta, Ke: k, Kt: k",
        "type: rotational_damper, b: a, between: [theta, ground]",
    )
    for variables in ("element", "node"):
        model = from_text(circuit(variables, *elements, extra=SHAFT, domain="mixed"))
        assert equations(model) == ["(m + C*k^2)*w' + (a + k^2/R)*w = (k/R)*u"]
        assert model.derivation.notes[-1] == (
            "the equations keep 0 states, not the 1 the stores count: a motor's back emf ties "
            "a capacitor voltage to its shaft's speed, whose state then carries it (above)"
        )


def plain(expr: sympy.Expr) -> sympy.Expr:
    """The expression in plain symbols (the model's carry assumptions), to compare with ours."""
    return expr.xreplace({s: sympy.Symbol(s.name) for s in expr.free_symbols})  # type: ignore[attr-defined]


# ----- nonlinear laws -----------------------------------------------------------------------
DIODE = (
    "type: voltage_source, name: V1, value: u, between: [a, ground]",
    'type: resistor, name: D1, current_law: "g*(exp(delta/n) - 1)", between: [a, b]',
    "type: capacitor, name: C1, C: C, between: [b, ground]",
    "type: resistor, name: R1, R: R, between: [b, ground]",
)


def _diode(variables: str, method: str = "") -> str:
    text = circuit(variables, *DIODE)
    return text.replace("variables: charge\n", f"method: {method}\n") if method else text


def test_diode_current_law_agrees_in_every_method() -> None:
    """C v' + v/R = g (exp((u - v)/n) - 1) by nodes, in node or element variables."""
    x = sympy.Symbol("x1")
    g, n, u, C, R = sympy.symbols("g n u C R")
    expected = g * (sympy.exp((u - x) / n) - 1) / C - x / (C * R)
    for text in (_diode("node"), _diode("element"), _diode("charge", "node")):
        model = from_text(text)
        (f,) = model.state_space.f
        assert sympy.expand(plain(f) - expected) == 0
    assert equations(from_text(_diode("charge", "node"))) == [
        "C*v_b' + v_b/R - g*(exp((u - v_b)/n) - 1) = 0"
    ]
    assert equations(from_text(_diode("element"))) == [
        "C*v_C1' + v_C1/R - g*(exp((u - v_C1)/n) - 1) = 0"
    ]


def test_diode_refused_by_the_loop_method_naming_the_node_method() -> None:
    assert error_of(_diode("charge", "loop")) == (
        "circuit.yaml:8:5: error: resistor D1 (i = g (exp(v/n) - 1)) lies on loop 1 (V1, D1, "
        "C1), which has no inductor: KVL there holds its current only inside the inverse of "
        "its law, which the loop method cannot solve for; use method: node, or variables: "
        "element or node"
    )


def test_diode_in_series_with_an_inductor_by_loops() -> None:
    """The loop method takes the current law inverted: L i' + n log(1 + i/g) = u."""
    text = circuit(
        "charge",
        "type: voltage_source, name: V1, value: u, between: [a, ground]",
        'type: resistor, name: D1, current_law: "g*(exp(delta/n) - 1)", between: [a, b]',
        "type: inductor, name: L1, L: L, between: [b, ground]",
    ).replace("variables: charge\n", "method: loop\n")
    assert equations(from_text(text)) == ["L*i1' + n*log((i1 + g)/g) = u"]


def test_nonlinear_capacitor_agrees_by_loops_and_nodes() -> None:
    """v = V0 (exp(q/Q0) - 1): the loop method in q, the node method in v_c with
    q = Q0 log(1 + v_c/V0) (the law's explicit inverse) and i = phi_L1/L."""
    text = circuit(
        "charge",
        "type: voltage_source, name: V1, value: u, between: [a, ground]",
        "type: resistor, name: R1, R: R, between: [a, b]",
        "type: inductor, name: L1, L: L, between: [b, c]",
        'type: capacitor, name: C1, law: "a*(exp(delta/k) - 1)", between: [c, ground]',
    )
    loop = from_text(text.replace("variables: charge\n", "method: loop\n"))
    node = from_text(text.replace("variables: charge\n", "method: node\n"))
    assert equations(loop) == ["L*q1'' + R*q1' + a*(exp(q1/k) - 1) = u"]
    assert equations(node) == [
        "phi_L1'/R + phi_L1/L + v_c/R = u/R",
        "k*(v_c'/(v_c + a)) - phi_L1/L = 0",
    ]
    # the node states mapped to the loop's: q = k log(1 + v/a), i = phi/L
    L, a, k = sympy.symbols("L a k")
    phi, v = sympy.symbols("phi v")

    def flow(model, first, second):  # type: ignore[no-untyped-def]
        at = {sympy.Symbol("x1"): first, sympy.Symbol("x2"): second}
        return [plain(f).xreplace(at) for f in model.state_space.f]

    charge, current = k * sympy.log(1 + v / a), phi / L
    f_loop = flow(loop, charge, current)
    f_node = flow(node, phi, v)
    assert sympy.simplify(sympy.diff(charge, v) * f_node[1] - f_loop[0]) == 0
    assert sympy.simplify(f_node[0] / L - f_loop[1]) == 0


def test_cubic_resistor_refused_by_nodes_naming_the_loop_method() -> None:
    text = circuit(
        "charge",
        "type: voltage_source, name: V1, value: u, between: [a, ground]",
        "type: resistor, name: R1, law: \"R*delta' + a*delta'^3\", between: [a, b]",
        "type: inductor, name: L1, L: L, between: [b, ground]",
    ).replace("variables: charge\n", "method: node\n")
    assert error_of(text) == (
        "circuit.yaml:8:5: error: resistor R1 is given by a law v = R(i) that has no single "
        "explicit inverse, which the node method needs for its current; use method: loop, or "
        "variables: element or node (which keep the law's current as an unknown)"
    )


def test_bundled_diode_model_in_node_and_element_variables() -> None:
    model = derived("diode_rc_node")
    assert equations(model) == ["C*v_b' + v_b/R - Is*(exp((u - v_b)/VT) - 1) = 0"]
    spec = load_spec(model_path("diode_rc_node"))
    element = derived_spec(dataclasses.replace(spec, variables="element"))
    assert [str(f) for f in element.state_space.f] == [str(f) for f in model.state_space.f]


def derived_spec(spec):  # type: ignore[no-untyped-def]
    from modelgen.api import model_of

    return model_of(spec)
