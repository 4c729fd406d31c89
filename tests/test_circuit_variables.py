"""The circuit variables: the lecture's charges, the element variables (capacitor voltages and
inductor currents) and the node variables (node voltages and inductor currents) against hand
derivations; the three choices related by a printed similarity transformation; input rates
absorbed into shifted states; op-amps, controlled sources, coupled coils, the ideal transformer
and the solenoid; faults named after the element of the term."""

from __future__ import annotations

import dataclasses

import pytest
import sympy

from modelgen.api import model_of
from modelgen.errors import ModelgenError
from modelgen.expr import symbols
from modelgen.spec.load import load_spec, load_spec_tree
from modelgen.spec.yamltree import load_tree
from tests.check_helpers import one
from tests.conftest import model_path
from tests.test_kirchhoff import derived, equations, lti, matrix, outputs

LECTURE = ["capacitor_loop", "rc_lowpass", "rl_series", "rlc_parallel", "rlc_series", "two_mesh"]


def in_variables(name: str, variables: str, method: str = ""):  # type: ignore[no-untyped-def]
    """A bundled circuit in other variables (its declared loop charges left out)."""
    spec = load_spec(model_path(name))
    if variables != "charge":
        spec = dataclasses.replace(spec, coordinates=())
    return model_of(dataclasses.replace(spec, variables=variables, method=method))


def from_text(text: str):  # type: ignore[no-untyped-def]
    return model_of(load_spec_tree(load_tree(text, "circuit.yaml"), "circuit.yaml"))


def error_of(text: str) -> str:
    with pytest.raises(ModelgenError) as caught:
        from_text(text)
    return caught.value.render()


def circuit(variables: str, *elements: str, extra: str = "", domain: str = "electrical") -> str:
    lines = "\n".join(f"  - {{{e}}}" for e in elements)
    return (
        f"name: c\ndomain: {domain}\n"
        f"variables: {variables}\n"
        "parameters: {R: r, R1: r, R2: r, L1: l, L2: l, L: l, C: c, C1: c, C2: c, g: g, "
        "mu: m, A: a, n: n, M: m, L0: l, a: a, m: m, k: k}\n"
        f"inputs: {{u: u, i_s: i}}\n{extra}elements:\n{lines}\n"
    )


# Hand derivations. Element variables: C v_C' is the sum of the link currents through the
# capacitor's cutset, L i_L' the sum of the tree voltages around the inductor's loop. Node
# variables: KCL at each node with a capacitor, L i_L' = e_a - e_b.
VARIABLES = {
    ("rlc_series", "element"): ["C*v_C1' - i_L1 = 0", "L*i_L1' + R*i_L1 + v_C1 = v"],
    ("rlc_series", "node"): ["C*v_c' - i_L1 = 0", "L*i_L1' + R*i_L1 + v_c = v"],
    ("rl_series", "element"): ["L*i_L1' + R*i_L1 = v"],
    ("rl_series", "node"): ["L*i_L1' + R*i_L1 = v"],
    # The textbook's R C v_C' + v_C = v_in.
    ("rc_lowpass", "element"): ["R*C*v_C1' + v_C1 = v_in"],
    ("rc_lowpass", "node"): ["R*C*v_out' + v_out = v_in"],
    # C v' + v/R + i_L = i_s and L i_L' = v.
    ("rlc_parallel", "element"): ["C*v_C1' + v_C1/R + i_L1 = i", "L*i_L1' - v_C1 = 0"],
    ("rlc_parallel", "node"): ["C*v_a' + v_a/R + i_L1 = i", "L*i_L1' - v_a = 0"],
    ("two_mesh", "element"): [
        "C1*v_C1' + (1/R1 + 1/R2)*v_C1 - v_C2/R2 = v/R1",
        "R2*C2*v_C2' + v_C2 - v_C1 = 0",
    ],
    ("two_mesh", "node"): [
        "C1*v_b' + (1/R1 + 1/R2)*v_b - v_c/R2 = v/R1",
        "R2*C2*v_c' + v_c - v_b = 0",
    ],
    # C1 and C2 in parallel: one state, (C1 + C2) v' + v/R = v_in/R.
    ("capacitor_loop", "element"): ["(C1 + C2)*v_C1' + v_C1/R = v/R"],
    ("capacitor_loop", "node"): ["(C1 + C2)*v_b' + v_b/R = v/R"],
}


@pytest.mark.parametrize("name, variables", sorted(VARIABLES))
def test_lecture_circuits_in_element_and_node_variables(name: str, variables: str) -> None:
    assert equations(in_variables(name, variables)) == VARIABLES[(name, variables)]


BUNDLED = {
    "parallel_rlc_element_states": ["C*v_C1' + v_C1/R + i_L1 = i_s", "L*i_L1' - v_C1 = 0"],
    # KCL at each node of the ladder, times R.
    "rc_ladder_node": [
        "R*C*v_n1' + 2*v_n1 - v_n2 = v_s",
        "R*C*v_n2' + 2*v_n2 - v_n1 - v_n3 = 0",
        "R*C*v_n3' + v_n3 - v_n2 = 0",
    ],
    # KVL around each coil's loop with the mutual terms; KCL over the load capacitor.
    "transformer_coupled": [
        "C*v_Cl' + i_Ls = 0",
        "L1*i_Lp' + M*i_Ls' + R1*i_Lp = v",
        "L2*i_Ls' + M*i_Lp' + R2*i_Ls - v_Cl = 0",
    ],
    # The load sees n v through n^2 R1.
    "ideal_transformer": ["C*v_o' + (1/R2 + 1/(R1*n^2))*v_o = v/(R1*n)"],
    "opamp_integrator": ["C*v_out' = -u/R"],
    # v_n = v_C/(A + 1) with v_out = -A v_n: KCL at n gives (v_n - u)/Ri + v_C/Rf + Cf v_C' = 0.
    "inverting_amplifier": ["Ri*Cf*v_C1' + (1/(A + 1) + Ri/Rf)*v_C1 = u"],
    # The follower holds e(out) = e(b) = v_Cb, so v_Ca = e(a) - v_Cb.
    "sallen_key_lowpass": [
        "C1*v_Ca' + (1/R1 + 1/R2)*v_Ca + v_Cb/R1 = u/R1",
        "C2*v_Cb' - v_Ca/R2 = 0",
    ],
    # L(x) = L0/(1 + x/a): force (1/2) i^2 dL/dx = -L0 i^2/(2 a (1 + x/a)^2), and
    # L i' + (dL/dx) x' i = v - R i divided by L(x).
    "solenoid": [
        "m*x'' + b*x' + k*x + (L0/(2*a))*(i_L1^2/(x/a + 1)^2) = 0",
        "i_L1' - (x'*i_L1/(x + a)) + (R/L0)*i_L1 + (R/(L0*a))*i_L1*x - v*x/(L0*a) = v/L0",
    ],
}


@pytest.mark.parametrize("name", sorted(BUNDLED))
def test_bundled_models_in_their_variables(name: str) -> None:
    assert equations(derived(name)) == BUNDLED[name]


def test_bundled_matrices() -> None:
    model = derived("parallel_rlc_element_states")
    assert matrix(model, "A") == [["-1/(R*C)", "-1/C"], ["1/L", "0"]]
    assert matrix(model, "B") == [["1/C"], ["0"]]
    assert outputs(model) == {"v": "x1", "i_R": "x1/R"}
    sallen = derived("sallen_key_lowpass")
    assert matrix(sallen, "A") == [["-(1/R1 + 1/R2)/C1", "-1/(R1*C1)"], ["1/(R2*C2)", "0"]]
    integrator = derived("opamp_integrator")
    assert matrix(integrator, "A") == [["0"]]
    assert matrix(integrator, "B") == [["-1/(R*C)"]]
    assert outputs(integrator) == {"y": "x1", "i_o": "-u/R"}
    transformer = derived("ideal_transformer")
    assert outputs(transformer) == {"y": "x1", "i_p": "-x1/(R1*n) + v/R1"}


def sallen_key_transfer() -> sympy.Expr:
    s = sympy.Symbol("s")
    r1, r2, c1, c2 = (symbols.parameter(n) for n in ("R1", "R2", "C1", "C2"))
    return 1 / (r1 * r2 * c1 * c2 * s**2 + c2 * (r1 + r2) * s + 1)


def transfer(model) -> sympy.Matrix:  # type: ignore[no-untyped-def]
    s = sympy.Symbol("s")
    m = {k: v.dense() for k, v in lti(model).items()}
    n = m["A"].rows
    return sympy.simplify(m["C"] * (s * sympy.eye(n) - m["A"]).inv() * m["B"] + m["D"])


def test_sallen_key_transfer_function_in_both_variables() -> None:
    expected = sallen_key_transfer()
    element = derived("sallen_key_lowpass")
    spec = load_spec(model_path("sallen_key_lowpass"))
    node = model_of(dataclasses.replace(spec, variables="node"))
    for model in (element, node):
        assert sympy.simplify(transfer(model)[0] - expected) == 0


# ----- the three choices are similar realisations --------------------------------------------
def transformation(target, source) -> sympy.Matrix:  # type: ignore[no-untyped-def]
    """T with x_target = T x_source: each target state (an element or node quantity) written in
    the source model's states, read off the source derivation's quantities."""
    form = source.state_space
    meaning = [state.meaning for state in form.states]
    rows = []
    for state in target.state_space.states:
        name = state.meaning.name
        value = (
            symbols.signal(name)
            if name in source.derivation.unknowns
            else source.derivation.quantities[name][0]
        )
        value = sympy.expand(value)
        rows.append([value.coeff(m, 1) for m in meaning])
        assert sympy.expand(value - sum(c * m for c, m in zip(rows[-1], meaning))) == 0
    return sympy.Matrix(rows)


SIMILAR = {
    # x_element = T x_charge
    ("rlc_series", "element", "charge"): "Matrix([[1/C, 0], [0, 1]])",
    ("rlc_series", "node", "element"): "Matrix([[1, 0], [0, 1]])",
    ("rlc_parallel", "element", "charge"): "Matrix([[1/C, 0], [0, 1]])",
    ("two_mesh", "element", "charge"): "Matrix([[1/C1, -1/C1], [0, 1/C2]])",
    ("two_mesh", "node", "charge"): "Matrix([[1/C1, -1/C1], [0, 1/C2]])",
    ("capacitor_loop", "element", "charge"): "Matrix([[1/(C1 + C2)]])",
    ("rc_lowpass", "element", "charge"): "Matrix([[1/C]])",
}


@pytest.mark.parametrize("name, target, source", sorted(SIMILAR))
def test_variable_choices_are_similar(name: str, target: str, source: str) -> None:
    """A_t = T A_s T^-1, B_t = T B_s, C_t = C_s T^-1, D_t = D_s: the same system."""
    to = in_variables(name, target)
    of = in_variables(name, source)
    t = transformation(to, of)
    print(f"{name}: x_{target} = T x_{source}, T = {t}")
    assert str(t) == SIMILAR[(name, target, source)]
    a, b = ({k: v.dense() for k, v in lti(m).items()} for m in (to, of))
    inverse = t.inv()
    assert sympy.simplify(a["A"] - t * b["A"] * inverse) == sympy.zeros(*a["A"].shape)
    assert sympy.simplify(a["B"] - t * b["B"]) == sympy.zeros(*a["B"].shape)
    assert sympy.simplify(a["C"] - b["C"] * inverse) == sympy.zeros(*a["C"].shape)
    assert a["D"] == b["D"]


# ----- input rates absorbed into the states ---------------------------------------------------
CUTSET = (
    "type: current_source, name: I1, value: i_s, between: [ground, a]",
    "type: inductor, name: La, L: L1, between: [a, ground]",
    "type: inductor, name: Lb, L: L2, between: [a, b]",
    "type: resistor, name: R1, R: R, between: [b, ground]",
)
OUT = "outputs: {y: {value: v_b, description: output}}\n"


def test_input_rate_absorbed_into_a_shifted_state() -> None:
    """I1, La, Lb form a cutset: i_La = i_s - i_Lb, so L1 i_s' enters; z = i_Lb - L1 i_s/(L1 + L2)
    removes it, and y = R i_Lb gains the D term R L1/(L1 + L2)."""
    model = from_text(circuit("element", *CUTSET) + OUT)
    assert equations(model) == ["(L1 + L2)*z' + R*z = -(R*L1/(L1 + L2))*i_s"]
    assert matrix(model, "A") == [["-R/(L1 + L2)"]]
    # u = [u, i_s]: the circuit's spare input u, and i_s without its rate i_s'
    assert [str(u) for u in model.state_space.inputs] == ["u", "i_s"]
    assert matrix(model, "B") == [["0", "-R*L1/(L1 + L2)^2"]]
    assert matrix(model, "C") == [["R"]]
    assert matrix(model, "D") == [["0", "R*L1/(L1 + L2)"]]
    assert (
        "the equation of i_Lb holds the input rate i_s': the state z = i_Lb - L1*i_s/(L1 + L2) "
        "absorbs it (i_Lb = z + L1*i_s/(L1 + L2)), so z' holds no input rate and the outputs "
        "gain a direct (D) term"
    ) in model.derivation.notes
    s = sympy.Symbol("s")
    r, l1, l2 = (symbols.parameter(n) for n in ("R", "L1", "L2"))
    expected = r * l1 * s / ((l1 + l2) * s + r)  # the inductive current divider, times R
    node = from_text(circuit("node", *CUTSET) + OUT)
    for realisation in (model, node):
        assert sympy.simplify(transfer(realisation)[1] - expected) == 0
        assert [str(u) for u in realisation.state_space.inputs] == ["u", "i_s"]


# ----- op-amps, controlled sources, coupled coils ------------------------------------------------
def test_finite_gain_explained_against_the_ideal_op_amp() -> None:
    model = derived("inverting_amplifier")
    assert model.derivation.notes[-1] == (
        "op-amp U1 (A = A) has a finite gain: its output is A (e(+) - e(-)) rather than the "
        "virtual short e(+) = e(-) it tends to as A grows without bound; the order, 1, is the "
        "same as with an ideal op-amp"
    )


def test_finite_gain_keeps_a_state_the_virtual_short_fixes() -> None:
    text = circuit(
        "element",
        "type: voltage_source, name: V1, value: u, between: [in, ground]",
        "type: resistor, name: Ra, R: R, between: [in, n]",
        "type: capacitor, name: C1, C: C, between: [n, ground]",
        "type: resistor, name: Rb, R: R, between: [n, out]",
        "type: opamp, name: U1, inputs: [ground, n], output: [out, ground], A: A",
    )
    model = from_text(text)
    assert equations(model) == ["R*C*v_C1' + (A + 2)*v_C1 = u"]
    assert model.derivation.notes[-1].endswith(
        "with an ideal op-amp the circuit would have no differential equation"
    )


def test_controlled_sources_in_both_variables() -> None:
    elements = (
        "type: voltage_source, name: V1, value: u, between: [in, ground]",
        "type: resistor, name: Ra, R: R1, between: [in, a]",
        "type: capacitor, name: C1, C: C, between: [a, ground]",
        "type: vccs, name: G1, between: [b, ground], sense: [a, ground], gain: g",
        "type: resistor, name: Rb, R: R2, between: [b, ground]",
        "type: vcvs, name: E1, between: [c, ground], sense: [b, ground], gain: mu",
        "type: resistor, name: Rc, R: R2, between: [c, ground]",
        "type: cccs, name: F1, between: [ground, d], sense: Rc, gain: g",
        "type: resistor, name: Rd, R: R1, between: [d, ground]",
        "type: ccvs, name: H1, between: [e, ground], sense: Rd, gain: R",
        "type: resistor, name: Re, R: R, between: [e, ground]",
    )
    out = "outputs: {y: {value: v_c, description: c}, w: {value: v_e, description: e}}\n"
    for variables in ("element", "node"):
        model = from_text(circuit(variables, *elements) + out)
        # G1 draws g v_a out of b: v_b = -R2 g v_a, v_c = mu v_b; F1 feeds d with
        # g i_Rc = g v_c/R2, and H1 makes v_e = R i_Rd = R g v_c/R2 = -R g^2 mu v_a.
        assert outputs(model) == {"y": "-R2*g*mu*x1", "w": "-R*g^2*mu*x1"}


def test_coupling_coefficient_and_dots() -> None:
    base = (
        "type: voltage_source, name: V1, value: u, between: [in, ground]",
        "type: resistor, name: Ra, R: R1, between: [in, p]",
        "type: inductor, name: La, L: L1, between: [p, ground]",
        "type: inductor, name: Lb, L: L2, between: [s, ground]",
        "type: resistor, name: Rb, R: R2, between: [s, ground]",
    )
    same = from_text(
        circuit("element", *base, "type: mutual_inductance, name: K1, inductors: [La, Lb], k: k")
    )
    assert equations(same)[0] == "L1*i_La' + sqrt(L1)*sqrt(L2)*k*i_Lb' + R1*i_La = u"
    opposite = from_text(
        circuit(
            "node",
            *base,
            "type: mutual_inductance, name: K1, inductors: [La, Lb], M: M, dots: opposite",
        )
    )
    assert equations(opposite) == [
        "L1*i_La' - M*i_Lb' + R1*i_La = u",
        "L2*i_Lb' - M*i_La' + R2*i_Lb = 0",
    ]


def test_nonlinear_laws_in_both_variables() -> None:
    elements = (
        "type: voltage_source, name: V1, value: u, between: [in, ground]",
        "type: resistor, name: R1, law: \"R*delta' + a*delta'^3\", between: [in, m]",
        "type: inductor, name: L1, L: L, between: [m, n]",
        'type: capacitor, name: C1, law: "delta/C + k*delta^3", between: [n, ground]',
    )
    element = from_text(circuit("element", *elements))
    assert equations(element) == [
        "q_C1' - i_L1 = 0",
        "L*i_L1' + R*i_L1 + a*i_L1^3 + q_C1/C + k*q_C1^3 = u",
    ]
    node = from_text(circuit("node", *elements))
    assert equations(node) == [
        "q_C1' - i_L1 = 0",
        "L*i_L1' + q_C1/C + k*q_C1^3 + R*i_L1 + a*i_L1^3 = u",
    ]


def test_node_voltages_name_every_node_in_the_charge_variables() -> None:
    model = derived("rlc_series")
    spec = load_spec(model_path("rlc_series"))
    assert {"v_a", "v_b", "v_c"} <= set(model.derivation.quantities)
    assert str(model.derivation.quantities["v_c"][0]) == "q_e/C"
    assert spec.namespace.get("v_b").kind == "node voltage"  # type: ignore[union-attr]


# ----- check: element and node quantities, faults named after their element -----------------
def test_answers_in_element_quantities_for_charge_models() -> None:
    assert one("rlc_series", "ode", "L*i_L1' + R*i_L1 + v_C1 = v").verdict == "correct"
    assert one("rlc_parallel", "ode", "C*v_C1' + v_C1/R + i_L1 = i").verdict == "correct"
    answer = "C*v_a' + v_a/R + i_L1 = i_s"
    assert one("parallel_rlc_element_states", "ode", answer).verdict == "correct"


@pytest.mark.parametrize(
    "name",
    [
        "parallel_rlc_element_states",
        "rc_ladder_node",
        "solenoid",
        "dc_motor_element_states",
        "dc_motor_node",
        "diode_rc_node",
    ],
)
def test_each_dropped_term_is_named_after_its_element(name: str) -> None:
    """Drop each term of each governing equation in turn: the fault names the element whose
    balance holds it (or, where two elements' terms add up, their kind), never another one."""
    model = derived(name)
    for ode, balance_of in zip(model.odes, _balances(model)):
        for side in ("lhs", "rhs"):
            for index, term in enumerate(getattr(ode, side)):
                highest = symbols.signal(ode.unknown, ode.order)
                text = _without(model, ode, side, index)
                if text is None or term.monomial.has(highest):
                    continue
                result = one(name, "ode", text)
                missing = [f.message for f in result.faults if f.kind == "missing_term"]
                assert len(missing) == 1, (text, result.faults)
                named = missing[0].removeprefix("the ").split(" term")[0]
                named = "term" if named.startswith("term ") else named
                assert named in balance_of or named in ("inertia", "input", "term"), (
                    text,
                    missing[0],
                    balance_of,
                )


def _balances(model) -> list[set[str]]:  # type: ignore[no-untyped-def]
    """For each equation, the element names (and kinds) its own balance lists."""
    by_unknown: dict[str, set[str]] = {}
    for balance in model.derivation.balances:
        names = by_unknown.setdefault(balance.coordinate, set())
        for force in balance.forces:
            names |= {force.label, force.element.replace("_", " "), force.label.split(" (")[0]}
            if force.element == "node":  # a node a source or a motor's back emf holds
                node = force.label.removeprefix("node ")
                names |= {
                    e.label
                    for e in model.spec.elements
                    if e.kind in ("voltage_source", "dc_motor")
                    and set(e.between) == {node, "ground"}
                }
    # a coordinate a constraint eliminated (a motor's shaft) adds its balance to the kept one's
    for gone, values in model.derivation.quantities.items():
        if gone in by_unknown and len(values) > 1:
            for symbol in values[1].free_symbols:
                by_unknown.setdefault(symbol.name.rstrip("'"), set()).update(by_unknown[gone])
    return [by_unknown.get(ode.unknown, set()) for ode in model.odes]


def _without(model, ode, side: str, index: int) -> str | None:  # type: ignore[no-untyped-def]
    from modelgen.render.equations import ModelPrinter

    show = ModelPrinter(model, display=False)
    lhs = list(ode.lhs)
    rhs = list(ode.rhs)
    (lhs if side == "lhs" else rhs).pop(index)
    if not lhs:
        return None
    left = " + ".join(show.expr(t.value) for t in lhs)
    right = " + ".join(show.expr(t.value) for t in rhs) or "0"
    return f"{left} = {right}"


def test_sum_leading_coefficient_cancelled_in_the_state_form() -> None:
    text = (
        "name: g\nparameters: {R2: r, R3: r}\ninputs: {u: u}\ncoordinates: {x: x}\n"
        'equations: ["(1/R2 + 1/R3)*x\' + (1/R2 + 1/R3)*x = (1/R2 + 1/R3)*u"]\n'
    )
    model = from_text(text)
    assert matrix(model, "A") == [["-1"]]
    assert matrix(model, "B") == [["1"]]


# ----- errors ---------------------------------------------------------------------------------
def test_error_new_elements_need_element_or_node_variables() -> None:
    text = circuit(
        "charge",
        "type: voltage_source, name: V1, value: u, between: [in, ground]",
        "type: resistor, name: R1, R: R, between: [in, n]",
        "type: capacitor, name: C1, C: C, between: [n, out]",
        "type: opamp, name: U1, inputs: [ground, n], output: [out, ground]",
    )
    assert error_of(text) == (
        "circuit.yaml:10:5: error: op-amp U1 (ideal) needs 'variables: element' or "
        "'variables: node' (the charge variables write only R, L, C, sources and motors)"
    )


def test_error_unknown_variables() -> None:
    text = circuit("mesh", "type: resistor, name: R1, R: R, between: [a, ground]")
    assert error_of(text) == (
        "circuit.yaml:3:12: error: unknown variables 'mesh'; use 'charge', 'element' or 'node'"
    )


def test_error_mutual_inductance_of_a_resistor() -> None:
    text = circuit(
        "element",
        "type: voltage_source, name: V1, value: u, between: [in, ground]",
        "type: resistor, name: Ra, R: R1, between: [in, p]",
        "type: inductor, name: La, L: L1, between: [p, ground]",
        "type: mutual_inductance, name: K1, inductors: [La, Ra], M: M",
    )
    assert error_of(text) == (
        "circuit.yaml:10:5: error: mutual inductance K1 couples 'Ra', which is not an inductor "
        "of the circuit; name two inductors"
    )


def test_error_current_control_of_an_unknown_element() -> None:
    text = circuit(
        "node",
        "type: voltage_source, name: V1, value: u, between: [in, ground]",
        "type: resistor, name: Ra, R: R1, between: [in, p]",
        "type: capacitor, name: C1, C: C, between: [p, ground]",
        "type: cccs, name: F1, between: [ground, p], sense: Rx, gain: g",
    )
    assert error_of(text) == (
        "circuit.yaml:10:5: error: cccs F1 (g (i_Rx)) senses the current of 'Rx', which is "
        "not another element of the circuit (elements: V1, Ra, C1)"
    )


def test_error_loop_charge_declared_with_element_variables() -> None:
    spec = load_spec(model_path("rlc_series"))
    with pytest.raises(ModelgenError) as caught:
        model_of(dataclasses.replace(spec, variables="element"))
    assert caught.value.render().endswith(
        "error: coordinate 'q_e' is a loop charge, but 'variables: element' writes the circuit "
        "in capacitor voltages and inductor currents; leave the coordinate out (outputs name "
        "v_C1, i_L1, v_a, ...)"
    )


def test_error_solenoid_inductance_of_an_input() -> None:
    extra = "coordinates: {x: {inertia: m, description: x}}\n"
    text = circuit(
        "element",
        "type: voltage_source, name: V1, value: u, between: [in, ground]",
        "type: resistor, name: Ra, R: R, between: [in, c]",
        "type: solenoid, name: S1, L: L0*u, coordinate: x, between: [c, ground]",
        "type: spring, k: k, between: [x, ground]",
        extra=extra,
        domain="mixed",
    )
    assert error_of(text) == (
        "circuit.yaml:10:5: error: the inductance of solenoid S1 depends on 'u'; write it in "
        "parameters and its coordinate x only"
    )


def test_error_node_voltage_without_ground() -> None:
    text = circuit(
        "element",
        "type: voltage_source, name: V1, value: u, between: [a, b]",
        "type: resistor, name: R1, R: R, between: [a, c]",
        "type: capacitor, name: C1, C: C, between: [c, b]",
    )
    text += "outputs: {y: {value: v_c, description: c}}\n"
    assert error_of(text) == (
        "circuit.yaml:10:11: error: output 'y' uses v_c, the voltage of node c, but that part "
        "of the circuit has no 'ground' to measure it from; name one of its nodes 'ground'"
    )


def test_a_shifted_state_keeps_the_inductor_current_as_a_quantity() -> None:
    model = from_text(circuit("element", *CUTSET) + OUT)
    assert str(model.derivation.quantities["i_Lb"][0]) == "L1*i_s/(L1 + L2) + z"
    assert one_answer(model, "(L1 + L2)*i_Lb' + R*i_Lb = L1*i_s'") == "correct"


def one_answer(model, text: str) -> str:  # type: ignore[no-untyped-def]
    from modelgen.check.checker import Checker
    from modelgen.check.read.answers import from_options

    grade = Checker(model).check(from_options({"ode": [text]}, False))
    return grade.results[0].verdict


# ----- a thermal network through the same machinery ------------------------------------------
def test_thermal_network_in_element_and_node_variables() -> None:
    """C1 T1' = q_h - (T1 - T2)/R12 - (T1 - T_a)/R1, C2 T2' = (T1 - T2)/R12 - (T2 - T_a)/R2."""
    element = derived("thermal_two_capacity")
    assert equations(element) == [
        "C1*T_Cb1' + (1/R1 + 1/R12)*T_Cb1 - T_Cb2/R12 = q_h + T_a/R1",
        "C2*T_Cb2' + (1/R12 + 1/R2)*T_Cb2 - T_Cb1/R12 = T_a/R2",
    ]
    assert outputs(element) == {"y": "x2", "q_loss": "x1/R1 - T_a/R1"}
    spec = load_spec(model_path("thermal_two_capacity"))
    node = model_of(dataclasses.replace(spec, variables="node"))
    assert equations(node) == [
        "C1*T_b1' + (1/R1 + 1/R12)*T_b1 - T_b2/R12 = q_h + T_a/R1",
        "C2*T_b2' + (1/R12 + 1/R2)*T_b2 - T_b1/R12 = T_a/R2",
    ]
    assert element.derivation.law == (
        "the heat balance, Kirchhoff's current law of a thermal network (element variables: "
        "the capacitances' temperatures)"
    )
    assert element.derivation.notes[0] == (
        "the thermal network stores heat in 2 thermal capacitances: its order is 2"
    )


def test_error_electrical_element_in_a_thermal_network() -> None:
    text = circuit(
        "element",
        "type: heat_source, name: H, value: u, between: [ground, a]",
        "type: thermal_capacitance, name: Ct, C: C, between: [a, ground]",
        "type: resistor, name: R1, R: R, between: [a, ground]",
    )
    assert error_of(text) == (
        "circuit.yaml:7:5: error: no law combines elements of the domains electrical, thermal"
    )


# ----- a fluid (liquid-level) network --------------------------------------------------------
def test_two_tanks_with_orifices() -> None:
    """A1 h1' = q_in - a1 sqrt(2 g (h1 - h2)), A2 h2' = a1 sqrt(2 g (h1 - h2)) - a2 sqrt(2 g h2)."""
    model = derived("two_tank")
    assert equations(model) == [
        "A1*h_T1' + a1*sqrt(g)*sqrt(2)*sqrt(h_T1 - h_T2) = q_in",
        "A2*h_T2' - a1*sqrt(g)*sqrt(2)*sqrt(h_T1 - h_T2) + a2*sqrt(g)*sqrt(2)*sqrt(h_T2) = 0",
    ]
    assert model.derivation.notes[0] == "the fluid network stores liquid in 2 tanks: its order is 2"


def test_two_tanks_linearized_at_an_operating_level() -> None:
    """d/dh1 of -(a1 sqrt(2 g)/A1) sqrt(h1 - h2) at h1 - h2 = 1 is -a1 sqrt(2 g)/(2 A1)."""
    from modelgen.analysis.linearize import linearize

    result = linearize(derived("two_tank"), ["h_T1=2", "h_T2=1", "q_in=1"])
    a1, a2, big1, big2, g = (symbols.parameter(n) for n in ("a1", "a2", "A1", "A2", "g"))
    k = sympy.sqrt(2 * g)
    expected = sympy.Matrix(
        [
            [-a1 * k / (2 * big1), a1 * k / (2 * big1)],
            [a1 * k / (2 * big2), -(a1 + a2) * k / (2 * big2)],
        ]
    )
    assert sympy.simplify(sympy.Matrix(result.matrices["A"]) - expected) == sympy.zeros(2, 2)


def test_fluid_network_with_inertance_and_laminar_resistance() -> None:
    """A head drives a long pipe into a drained tank: A h' = q - h/R2, I q' = h_s - R q - h."""
    text = (
        "name: f\ndomain: fluid\nparameters: {A: a, I: i, R: r, R2: r}\ninputs: {h_s: h}\n"
        "elements:\n"
        "  - {type: pressure_source, name: S, value: h_s, between: [s, ground]}\n"
        "  - {type: inertance, name: P, I: I, between: [s, m]}\n"
        "  - {type: laminar_resistance, name: Rp, R: R, between: [m, t]}\n"
        "  - {type: tank, name: T, A: A, between: [t, ground]}\n"
        "  - {type: laminar_resistance, name: Ro, R: R2, between: [t, ground]}\n"
    )
    assert equations(from_text(text)) == ["A*h_T' + h_T/R2 - q_P = 0", "I*q_P' + R*q_P + h_T = h_s"]


def test_error_a_dimensionally_meaningless_analogue() -> None:
    """The pendulum's m g l sin(theta): sin needs a dimensionless argument, and the translational
    twin of the angle is a displacement in metres."""
    from modelgen.analysis.analogy.analogue import analog
    from modelgen.analysis.analogy.table import AnalogyError

    with pytest.raises(AnalogyError) as caught:
        analog(derived("pendulum"), "translational")
    assert caught.value.message == (
        "the term -g*l*m*sin(theta) has no translational analogue: sin(theta) needs a "
        "dimensionless argument, and the angle (rad) becomes a displacement (m); Table 3 maps "
        "linear elements, so the analogue would be dimensionally meaningless"
    )
