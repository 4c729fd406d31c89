"""Kirchhoff derivations of circuits against hand derivations: exact equations in both methods,
the order with its reduction explained, classification, state matrices, element quantities,
the analogy of Lecture 2 Table 3, a 100-section ladder, and every bad circuit as an error."""

from __future__ import annotations

import dataclasses
import time

import pytest
import sympy
from ladder import ladder_yaml

from modelgen.api import build, model_of
from modelgen.errors import ModelgenError
from modelgen.expr import symbols
from modelgen.render.equations import ModelPrinter
from modelgen.render.json_output import model_dict
from modelgen.spec.load import load_spec, load_spec_tree
from modelgen.spec.yamltree import load_tree
from tests.conftest import model_path


def derived(name: str, method: str = ""):  # type: ignore[no-untyped-def]
    spec = load_spec(model_path(name))
    return model_of(dataclasses.replace(spec, method=method) if method else spec)


def from_text(text: str, method: str = ""):  # type: ignore[no-untyped-def]
    spec = load_spec_tree(load_tree(text, "circuit.yaml"), "circuit.yaml")
    return model_of(dataclasses.replace(spec, method=method) if method else spec)


def equations(model) -> list[str]:  # type: ignore[no-untyped-def]
    show = ModelPrinter(model, display=False)
    return [" = ".join(show.ode(ode)) for ode in model.odes]


def matrix(model, name: str) -> list[list[str]]:  # type: ignore[no-untyped-def]
    return ModelPrinter(model, display=False).matrix_rows(lti(model)[name])


def lti(model):  # type: ignore[no-untyped-def]
    matrices = model.state_space.matrices
    assert matrices is not None, "the model is not LTI"
    return matrices


def outputs(model) -> dict[str, str]:  # type: ignore[no-untyped-def]
    show = ModelPrinter(model, display=False)
    return {n: show.ordered(h) for n, h in zip(model.state_space.outputs, model.state_space.h)}


def transfer(model) -> sympy.Matrix:  # type: ignore[no-untyped-def]
    """C (sI - A)^-1 B + D, to compare the two methods' dynamics (small models only)."""
    s = sympy.Symbol("s")
    m = {k: v.dense() for k, v in lti(model).items()}
    n = m["A"].rows
    return sympy.simplify(m["C"] * (s * sympy.eye(n) - m["A"]).inv() * m["B"] + m["D"])


# Hand derivations. Loop method: KVL around each mesh in its charge (or current, when no
# capacitor charge depends on it). Node method: KCL at each node in its flux linkage phi (or
# voltage v = phi', when no inductor touches it).
EQUATIONS = {
    # Lecture 2 §9: L q_e'' + R q_e' + q_e/C = v.
    ("rlc_series", "loop"): ["L*q_e'' + R*q_e' + q_e/C = v"],
    # KCL at b: (e_b - v)/R + phi_L1/L = 0 with e_b = phi_L1' + v_c; at c: C v_c' = i_L.
    ("rlc_series", "node"): ["phi_L1'/R + phi_L1/L + v_c/R = v/R", "C*v_c' - phi_L1/L = 0"],
    ("rl_series", "loop"): ["L*i' + R*i = v"],
    ("rl_series", "node"): ["phi_b'/R + phi_b/L = v/R"],
    ("rc_lowpass", "loop"): ["R*q' + q/C = v_in"],
    ("rc_lowpass", "node"): ["C*v_out' + v_out/R = v_in/R"],
    # The dual of the series RLC: C phi'' + phi'/R + phi/L = i.
    ("rlc_parallel", "node"): ["C*phi_a'' + phi_a'/R + phi_a/L = i"],
    # Loops R1-C1 and L1-C1 with the source's charge q_I1: q_C1 = q_I1 - q1 - q2, so
    # R q1' = q_C1/C gives R q_C1' + q_C1/C + R i2 = R i, and L i2' = q_C1/C.
    ("rlc_parallel", "loop"): ["R*q_C1' + q_C1/C + R*i2 = R*i", "L*i2' - q_C1/C = 0"],
    # Shared C1 carries q1 - q2.
    ("two_mesh", "loop"): ["R1*q1' + q1/C1 - q2/C1 = v", "R2*q2' + (1/C1 + 1/C2)*q2 - q1/C1 = 0"],
    ("two_mesh", "node"): [
        "C1*v_b' + (1/R1 + 1/R2)*v_b - v_c/R2 = v/R1",
        "C2*v_c' + v_c/R2 - v_b/R2 = 0",
    ],
    # KVL around C1-C2: q2/C2 = (q1 - q2)/C1, so q2 = C2 q1/(C1 + C2).
    ("capacitor_loop", "loop"): ["R*q1' + q1/(C1 + C2) = v"],
    ("capacitor_loop", "node"): ["(C1 + C2)*v_b' + v_b/R = v/R"],
}


@pytest.mark.parametrize("name, method", sorted(EQUATIONS))
def test_bundled_circuit_equations(name: str, method: str) -> None:
    assert equations(derived(name, method)) == EQUATIONS[(name, method)]


ORDERS = {
    "rlc_series": 2,
    "rl_series": 1,
    "rc_lowpass": 1,
    "rlc_parallel": 2,
    "two_mesh": 2,
    "capacitor_loop": 1,
}


@pytest.mark.parametrize("name", sorted(ORDERS))
def test_both_methods_give_the_same_order_and_dynamics(name: str) -> None:
    loop, node = derived(name, "loop"), derived(name, "node")
    assert loop.classification.order == node.classification.order == ORDERS[name]
    assert loop.classification.lti and node.classification.lti
    difference = transfer(loop) - transfer(node)
    assert sympy.simplify(difference) == sympy.zeros(*difference.shape)


def test_series_rlc_matrices_and_json() -> None:
    model = derived("rlc_series")
    assert model.derivation.law == "Kirchhoff's voltage law (loop method)"
    assert matrix(model, "A") == [["0", "1"], ["-1/(L*C)", "-R/L"]]
    assert matrix(model, "B") == [["0"], ["1/L"]]
    assert matrix(model, "C") == [["1/C", "0"]]
    assert matrix(model, "D") == [["0"]]
    data = model_dict(model)
    assert data["equations"] == [
        {"unknown": "q_e", "lhs": "L*q_e'' + R*q_e' + q_e/C", "rhs": "v", "order": 2}
    ]
    assert data["coordinates"][0]["domain"] == "electrical"
    assert model.classification.summary() == "order 2, linear, time-invariant (LTI)"


def test_series_rlc_steps_are_kvl_around_the_loop() -> None:
    (balance,) = derived("rlc_series").derivation.balances
    show = ModelPrinter(derived("rlc_series"), display=False)
    assert balance.law == (
        "Kirchhoff's voltage law around loop 1 (V1, R1, L1, C1): the voltage drops sum to zero"
    )
    assert balance.quantity == "voltage" and balance.body == "loop 1"
    assert [(f.label, show.expr(f.value)) for f in balance.forces] == [
        ("voltage source V1 (v)", "-v"),
        ("resistor R1 (R)", "R*q_e'"),
        ("inductor L1 (L)", "L*q_e''"),
        ("capacitor C1 (C)", "q_e/C"),
    ]


def test_node_method_steps_are_kcl_at_the_node() -> None:
    model = derived("rlc_parallel")
    (balance,) = model.derivation.balances
    show = ModelPrinter(model, display=False)
    assert balance.law == "Kirchhoff's current law at node a: the currents leaving sum to zero"
    assert balance.quantity == "current"
    assert [show.expr(f.value) for f in balance.forces] == [
        "-i",
        "phi_a'/R",
        "phi_a/L",
        "C*phi_a''",
    ]


def test_two_mesh_matrices() -> None:
    model = derived("two_mesh")
    assert matrix(model, "A") == [["-1/(R1*C1)", "1/(R1*C1)"], ["1/(R2*C1)", "-(1/C1 + 1/C2)/R2"]]
    assert matrix(model, "B") == [["1/R1"], ["0"]]
    assert matrix(model, "C") == [["0", "1/C2"]]


def test_capacitor_loop_lowers_the_order_and_says_why() -> None:
    model = derived("capacitor_loop")
    assert model.classification.order == 1
    assert model.derivation.notes[:3] == (
        (
            "the circuit stores energy in 0 inductors and 2 capacitors; 1 of them is dependent "
            "(below): its order is 1"
        ),
        (
            "C1, C2 form a loop of capacitors: KVL ties their voltages, so one capacitor charge is "
            "not independent and the order drops by one"
        ),
        (
            "KVL around loop 2 (C1, C2) ties the capacitor charges without a derivative, so "
            "q2 = C2*q1/(C1 + C2) is eliminated"
        ),
    )
    # i_C2 = C2 v' with v = q1/(C1 + C2) and R q1' = v_in - v.
    assert outputs(model) == {
        "y": "x1/(C1 + C2)",
        "i_2": "-(C2/(R*(C1 + C2)^2))*x1 + (C2/(R*(C1 + C2)))*v",
    }


def test_rl_loop_without_capacitor_is_written_in_its_current() -> None:
    model = derived("rl_series")
    assert model.derivation.unknowns == ("i",)
    assert model.derivation.meanings == {"i": "q'"}
    assert (
        "no capacitor charge depends on q (loop 1 (V1, R1, L1)), so it is written in its "
        "current i = q' and needs no charge state"
    ) in model.derivation.notes


def test_table3_analogy_series_rlc_and_mass_spring_damper() -> None:
    rlc, msd = derived("rlc_series"), build(model_path("mass_spring_damper"))
    m, b, k, L, R, C = (symbols.parameter(n) for n in ("m", "b", "k", "L", "R", "C"))
    analogue = lti(msd)["A"].dense().xreplace({m: L, b: R, k: 1 / C})
    assert lti(rlc)["A"].dense() == analogue
    assert lti(msd)["B"].dense()[:, 0].xreplace({m: L}) == lti(rlc)["B"].dense()
    assert rlc.classification.summary() == msd.classification.summary()


CIRCUIT = """name: circuit
domain: electrical
parameters: {R: {}, R1: {}, R2: {}, L: {}, L1: {}, L2: {}, C: {}, C1: {}, C2: {}, R0: {}, R3: {}}
inputs: {v: {}, i: {}}
elements:
"""


def circuit(*elements: str, outputs_text: str = "") -> str:
    return CIRCUIT + "".join(f"  - {{{e}}}\n" for e in elements) + outputs_text


V1 = "type: voltage_source, name: V1, value: v, between: [a, ground]"
I1 = "type: current_source, name: I1, value: i, between: [ground, a]"


def test_inductors_in_series_form_a_cutset() -> None:
    text = circuit(
        V1,
        "type: resistor, name: R1, R: R, between: [a, b]",
        "type: inductor, name: L1, L: L1, between: [b, c]",
        "type: inductor, name: L2, L: L2, between: [c, ground]",
        outputs_text="outputs: {y: i_L2}\n",
    )
    loop, node = from_text(text, "loop"), from_text(text, "node")
    assert equations(loop) == ["(L1 + L2)*i1' + R*i1 = v"]
    assert equations(node) == ["phi_b'/R + phi_b/(L1 + L2) = v/R"]
    assert loop.classification.order == node.classification.order == 1
    assert (
        "L1, L2 form a cutset of inductors: KCL ties their currents, so one inductor "
        "current is not independent and the order drops by one"
    ) in loop.derivation.notes
    assert (
        "KCL at node c ties the inductor fluxes without a derivative, so "
        "phi_c = L2*phi_b/(L1 + L2) is eliminated"
    ) in node.derivation.notes
    assert outputs(node) == {"y": "x1/(L1 + L2)"}


def test_inductor_in_series_with_a_current_source_carries_no_state() -> None:
    text = circuit(
        I1,
        "type: inductor, name: L1, L: L1, between: [a, b]",
        "type: resistor, name: R1, R: R, between: [b, ground]",
        "type: capacitor, name: C1, C: C, between: [b, ground]",
        outputs_text="outputs: {y: v_L1, z: v_I1}\n",
    )
    loop, node = from_text(text, "loop"), from_text(text, "node")
    assert equations(loop) == ["R*q_C1' + q_C1/C = R*i"]
    assert equations(node) == ["C*v_b' + v_b/R = i"]
    assert loop.classification.order == node.classification.order == 1
    assert (
        "I1, L1 form a cutset of inductors and current sources: KCL ties their currents, so "
        "one inductor current is not independent and the order drops by one"
    ) in loop.derivation.notes
    # v_L1 = L1 i'; the source's voltage is minus the drops around its loop.
    assert outputs(loop) == {"y": "L1*i'", "z": "-x1/C - L1*i'"}
    assert outputs(node) == {"y": "L1*i'", "z": "-x1 - L1*i'"}


def test_capacitor_across_a_voltage_source_is_fixed_by_it() -> None:
    text = circuit(
        V1,
        "type: capacitor, name: C1, C: C1, between: [a, ground]",
        "type: resistor, name: R1, R: R, between: [a, b]",
        "type: capacitor, name: C2, C: C2, between: [b, ground]",
        outputs_text="outputs: {y: i_C1, z: i_V1}\n",
    )
    loop, node = from_text(text, "loop"), from_text(text, "node")
    assert equations(loop) == ["R*q2' + q2/C2 = v"]
    assert equations(node) == ["C2*v_b' + v_b/R = v/R"]
    assert (
        "V1, C1 form a loop of capacitors and voltage sources: KVL ties their voltages, so "
        "one capacitor charge is not independent and the order drops by one"
    ) in loop.derivation.notes
    assert (
        "KVL around loop 1 (V1, C1) ties the capacitor charges without a derivative, so "
        "q1 = C1*v is eliminated"
    ) in loop.derivation.notes
    # i_V1 (passive sign) = -(C1 v' + (v - v_C2)/R).
    assert outputs(loop) == {"y": "C1*v'", "z": "x1/(R*C2) - v/R - C1*v'"}
    assert outputs(node) == {"y": "C1*v'", "z": "x1/R - v/R - C1*v'"}


def test_mesh_without_inductor_sharing_a_capacitor_has_no_spurious_state() -> None:
    # Mesh charges q1 (V1, R1, C1) and q2 (C1, R2, L1) would give three states; only
    # q_C1 = q1 - q2 and the inductor current are independent.
    text = circuit(
        V1,
        "type: resistor, name: R1, R: R1, between: [a, b]",
        "type: capacitor, name: C1, C: C, between: [b, ground]",
        "type: resistor, name: R2, R: R2, between: [b, c]",
        "type: inductor, name: L1, L: L, between: [c, ground]",
        outputs_text="outputs: {y: v_C1}\n",
    )
    loop, node = from_text(text, "loop"), from_text(text, "node")
    assert equations(loop) == ["R1*q_C1' + q_C1/C + R1*i2 = v", "L*i2' + R2*i2 - q_C1/C = 0"]
    assert equations(node) == [
        "C*v_b' + v_b/R1 + phi_c/L = v/R1",
        "phi_c'/R2 + phi_c/L - v_b/R2 = 0",
    ]
    assert loop.classification.order == node.classification.order == 2
    assert (
        "the charges enter the equations only through the capacitor charges, so "
        "q_C1 = q1 - q2 (charge of capacitor C1) replaces q1; q2 then enters only through "
        "a rate, with no spurious state"
    ) in loop.derivation.notes
    difference = transfer(loop) - transfer(node)
    assert sympy.simplify(difference) == sympy.zeros(*difference.shape)


def test_resistive_loop_current_is_eliminated() -> None:
    text = circuit(
        V1,
        "type: resistor, name: R1, R: R1, between: [a, b]",
        "type: capacitor, name: C1, C: C, between: [b, ground]",
        "type: resistor, name: R2, R: R2, between: [b, ground]",
        outputs_text="outputs: {y: i_R2}\n",
    )
    model = from_text(text)
    assert equations(model) == ["R1*q_C1' + (1/C + R1/(R2*C))*q_C1 = v"]
    assert (
        "loop 2 (C1, R2) has no inductor: KVL fixes its current without a derivative, so "
        "i2 = q_C1/(C*R2) is eliminated"
    ) in model.derivation.notes
    assert outputs(model) == {"y": "x1/(R2*C)"}


def test_current_source_into_a_series_capacitor() -> None:
    text = circuit(
        I1,
        "type: capacitor, name: C1, C: C, between: [a, b]",
        "type: resistor, name: R1, R: R, between: [b, ground]",
        outputs_text="outputs: {y: v_C1}\n",
    )
    loop, node = from_text(text, "loop"), from_text(text, "node")
    # The capacitor's charge is the source's: q_I1' = i, v_C1 = q_I1/C.
    assert equations(loop) == ["q_I1' = i"]
    assert outputs(loop) == {"y": "x1/C"}
    # Node a meets only C1 and I1: KCL at a and b together leave v_b = R i.
    assert equations(node) == ["C*v_a' = R*C*i' + i"]
    assert outputs(node) == {"y": "x1 - R*i"}
    assert loop.classification.order == node.classification.order == 1


def test_element_quantities_in_outputs() -> None:
    text = circuit(
        V1,
        "type: resistor, name: R1, R: R, between: [a, b]",
        "type: inductor, name: L1, L: L, between: [b, c]",
        "type: capacitor, name: C1, C: C, between: [c, ground]",
        outputs_text="outputs: {vc: v_C1, q: q_C1, il: i_L1, vr: v_R1, vl: v_L1, "
        "iv: i_V1, ic: i_C1, dv: v_C1'}\n",
    )
    loop, node = from_text(text, "loop"), from_text(text, "node")
    assert outputs(loop) == {
        "vc": "x1/C",
        "q": "x1",
        "il": "x2",
        "vr": "R*x2",
        "vl": "-x1/C - R*x2 + v",
        "iv": "-x2",
        "ic": "x2",
        "dv": "x2/C",
    }
    assert outputs(node) == {
        "vc": "x2",
        "q": "C*x2",
        "il": "x1/L",
        "vr": "(R/L)*x1",
        "vl": "-(R/L)*x1 - x2 + v",
        "iv": "-x1/L",
        "ic": "x1/L",
        "dv": "x1/(L*C)",
    }


def test_nonlinear_and_time_varying_resistors() -> None:
    nonlinear = circuit(
        V1,
        "type: resistor, name: R1, law: \"R0*delta' + R3*delta'^3\", between: [a, b]",
        "type: inductor, name: L1, L: L, between: [b, c]",
        "type: capacitor, name: C1, C: C, between: [c, ground]",
        outputs_text="outputs: {y: v_R1}\n",
    )
    model = from_text(nonlinear)
    assert equations(model) == ["L*q1'' + R0*q1' + R3*q1'^3 + q1/C = v"]
    assert model.classification.summary() == "order 2, nonlinear (smooth), time-invariant"
    assert outputs(model) == {"y": "R0*x2 + R3*x2^3"}
    varying = circuit(
        V1,
        "type: resistor, name: R1, R: R, between: [a, b]",
        "type: capacitor, name: C1, C: C, between: [b, ground]",
    ).replace("R: {}", "R: {time_varying: true}")
    model = from_text(varying)
    assert equations(model) == ["R(t)*q1' + q1/C = v"]
    assert not model.classification.time_invariant


def test_ladder_equations_match_the_mesh_and_node_analysis() -> None:
    spec = load_spec_tree(load_tree(ladder_yaml(3), "ladder.yaml"), "ladder.yaml")
    assert equations(model_of(spec)) == [
        "L1*q1'' + R1*q1' + q1/C1 - q2/C1 = v",
        "L2*q2'' + R2*q2' + (1/C1 + 1/C2)*q2 - q1/C1 - q3/C2 = 0",
        "L3*q3'' + R3*q3' + (1/C2 + 1/C3)*q3 - q2/C2 = 0",
    ]
    node = model_of(dataclasses.replace(spec, method="node"))
    assert equations(node) == [
        "phi_L1'/R1 + phi_L1/L1 + v_n1/R1 = v/R1",
        "C1*v_n1' - phi_L1/L1 + phi_L2/L2 = 0",
        "phi_L2'/R2 + phi_L2/L2 - v_n1/R2 + v_n2/R2 = 0",
        "C2*v_n2' - phi_L2/L2 + phi_L3/L3 = 0",
        "phi_L3'/R3 + phi_L3/L3 - v_n2/R3 + v_n3/R3 = 0",
        "C3*v_n3' - phi_L3/L3 = 0",
    ]


@pytest.mark.parametrize("method, sections", [("loop", 100), ("node", 100)])
def test_hundred_section_ladder_derives_in_seconds(method: str, sections: int) -> None:
    start = time.perf_counter()
    spec = load_spec_tree(load_tree(ladder_yaml(sections, method=method), "l.yaml"), "l.yaml")
    model = model_of(spec)
    elapsed = time.perf_counter() - start
    matrices = lti(model)
    assert model.classification.order == 2 * sections
    assert (matrices["A"].rows, len(matrices["A"].entries)) == (200, 498)
    assert len(matrices["B"].entries) == 1 and len(matrices["C"].entries) == 1
    assert elapsed < 30, f"{sections}-section ladder took {elapsed:.1f} s"


def test_same_circuit_derives_to_byte_identical_json() -> None:
    from modelgen.render.json_output import derive_json

    assert derive_json(derived("two_mesh", "node")) == derive_json(derived("two_mesh", "node"))


# ----- errors: located SpecErrors, never a traceback ----------------------------------------
def error_of(text: str, method: str = "") -> str:
    with pytest.raises(ModelgenError) as caught:
        from_text(text, method)
    return caught.value.render()


def test_error_floating_node() -> None:
    text = circuit(
        V1,
        "type: resistor, name: R1, R: R, between: [a, b]",
        "type: capacitor, name: C1, C: C, between: [a, ground]",
    )
    assert error_of(text) == (
        "circuit.yaml:7:5: error: node 'b' of resistor R1 connects to "
        "nothing else: it is floating (every node needs two or more "
        "elements)"
    )


def test_error_loop_of_voltage_sources() -> None:
    text = circuit(
        V1,
        "type: voltage_source, name: V2, value: v, between: [a, ground]",
        "type: resistor, name: R1, R: R, between: [a, ground]",
    )
    assert error_of(text, "node") == (
        "circuit.yaml:7:5: error: voltage sources and motor armatures V1, V2 form a loop: KVL "
        "fixes the sum of their voltages, so they contradict each other or fix a motor's speed; "
        "put a resistor or inductor in the loop"
    )


def test_error_cutset_of_current_sources() -> None:
    text = circuit(
        I1,
        "type: current_source, name: I2, value: i, between: [a, b]",
        "type: resistor, name: R1, R: R, between: [b, ground]",
        "type: capacitor, name: C1, C: C, between: [b, ground]",
    )
    assert error_of(text) == (
        "circuit.yaml:6:5: error: current sources I1, I2 form a cutset (around nodes ground, "
        "b): KCL forces their currents to sum to zero; connect a resistor across one of them"
    )


def test_error_branch_no_loop_passes_through() -> None:
    text = circuit(
        V1,
        "type: resistor, name: R1, R: R, between: [a, ground]",
        "type: resistor, name: R2, R: R, between: [a, b]",
        "type: capacitor, name: C1, C: C, between: [b, c]",
        "type: inductor, name: L1, L: L, between: [b, c]",
    )
    assert error_of(text) == (
        "circuit.yaml:8:5: error: no loop passes through resistor R2, so "
        "it carries no current (KCL); close a loop through it or remove it"
    )


def test_error_node_method_needs_ground() -> None:
    text = circuit(
        "type: voltage_source, name: V1, value: v, between: [a, b]",
        "type: resistor, name: R1, R: R, between: [a, c]",
        "type: capacitor, name: C1, C: C, between: [c, b]",
    )
    assert equations(from_text(text)) == ["R*q1' + q1/C = v"]
    assert error_of(text, "node") == (
        "circuit.yaml:6:5: error: the node method measures node voltages from 'ground', but V1 "
        "is not connected to ground; name one node of each circuit 'ground'"
    )


def test_error_nonlinear_resistor_in_the_node_method() -> None:
    text = circuit(
        V1,
        "type: resistor, name: R1, law: \"R0*delta' + R3*delta'^3\", between: [a, b]",
        "type: capacitor, name: C1, C: C, between: [b, ground]",
    )
    assert error_of(text, "node") == (
        "circuit.yaml:7:5: error: resistor R1 is given by a law v = R(i) that has no single "
        "explicit inverse, which the node method needs for its current; use method: loop, or "
        "variables: element or node (which keep the law's current as an unknown)"
    )


def test_error_nonlinear_resistor_fixed_algebraically() -> None:
    text = circuit(
        V1,
        "type: resistor, name: R1, R: R1, between: [a, b]",
        "type: capacitor, name: C1, C: C, between: [b, ground]",
        "type: resistor, name: R2, law: \"R0*delta' + R3*delta'^3\", between: [b, ground]",
    )
    assert error_of(text) == (
        "circuit.yaml:9:5: error: loop 2 (C1, R2) fixes the current i2 without a derivative, "
        "through a nonlinear law: modelgen cannot solve for it; use linear elements there, or "
        "add an inductor (loop method) or a capacitor (node method) to it"
    )


def test_error_law_in_the_wrong_variable() -> None:
    text = circuit(
        V1,
        "type: resistor, name: R1, law: R0*delta, between: [a, b]",
        "type: capacitor, name: C1, C: C, between: [b, ground]",
    )
    assert error_of(text) == (
        "circuit.yaml:7:5: error: the law of resistor R1 is a function "
        "of delta' only (the current), not of delta"
    )


def test_error_invalid_element_name() -> None:
    text = circuit(V1, "type: resistor, name: 1R, R: R, between: [a, ground]")
    assert error_of(text) == (
        "circuit.yaml:7:5: error: '1R' is not a valid element name: use "
        "letters, digits and '_', starting with a letter (R1, L_arm)"
    )


def test_error_circuit_without_energy_store() -> None:
    text = circuit(V1, "type: resistor, name: R1, R: R, between: [a, ground]")
    assert error_of(text) == (
        "circuit.yaml:6:5: error: the circuit stores no energy (no capacitor or inductor, or "
        "none that is independent): every current follows algebraically from the sources, so "
        "there is no differential equation; name the voltages or currents you want under "
        "'outputs' (y: {value: v_out}) to get its algebraic model"
    )


def test_error_more_loop_charges_than_loops() -> None:
    text = circuit(
        V1,
        "type: resistor, name: R1, R: R, between: [a, b]",
        "type: capacitor, name: C1, C: C, between: [b, ground]",
    ).replace("elements:", "coordinates: {q: {}, p: {}}\nelements:")
    assert error_of(text) == (
        "circuit.yaml:5:22: error: the circuit has 1 independent loop(s), "
        "so coordinate 'p' is one loop charge too many"
    )


def test_error_loop_charge_named_by_a_shared_element() -> None:
    text = circuit(
        V1,
        "type: resistor, name: R1, R: R1, between: [a, b]",
        "type: capacitor, name: C1, C: C, between: [b, ground]",
        "type: resistor, name: R2, R: R2, between: [b, ground]",
    ).replace("elements:", "coordinates: {q: {body: C1}}\nelements:")
    assert error_of(text) == (
        "circuit.yaml:5:15: error: coordinate 'q' names C1 as its loop, but C1 lies on loop 1 "
        "(V1, R1, C1), loop 2 (C1, R2); name an element only one loop passes through (its "
        "link)"
    )


def test_error_exit_code_and_message_at_the_cli(run, write_spec) -> None:  # type: ignore[no-untyped-def]
    path = write_spec(
        circuit(
            V1,
            "type: resistor, name: R1, R: R, between: [a, b]",
            "type: capacitor, name: C1, C: C, between: [a, ground]",
        )
    )
    result = run("derive", path)
    assert result.exit_code == 2
    assert result.stdout == ""
    assert result.stderr == (
        f"{path}:7:5: error: node 'b' of resistor R1 connects to nothing else: it is floating "
        "(every node needs two or more elements)\n"
    )


def test_error_loop_charge_with_an_inertia() -> None:
    text = circuit(
        V1,
        "type: resistor, name: R1, R: R, between: [a, b]",
        "type: capacitor, name: C1, C: C, between: [b, ground]",
    ).replace("elements:", "coordinates: {q: {inertia: L}}\nelements:")
    assert error_of(text) == (
        "circuit.yaml:5:15: error: coordinate 'q' is a circuit coordinate: its inertia comes "
        "from the inductors (capacitors in the node method); leave 'inertia' out"
    )


def test_error_node_method_output_uses_a_loop_charge() -> None:
    text = circuit(
        V1,
        "type: resistor, name: R1, R: R, between: [a, b]",
        "type: capacitor, name: C1, C: C, between: [b, ground]",
        outputs_text="outputs: {y: q}\n",
    ).replace("elements:", "coordinates: {q: {body: C1}}\nelements:")
    assert equations(from_text(text)) == ["R*q' + q/C = v"]
    assert error_of(text, "node") == (
        "circuit.yaml:10:11: error: output 'y' uses the loop charge 'q', which the node method "
        "does not use; name an element quantity instead (v_C1, i_L1, ...)"
    )
    assert from_text(text.replace("{y: q}", "{y: q_C1}"), "node").derivation.notes[1] == (
        "the node method writes the circuit in node flux linkages and voltages; the declared "
        "loop charge q is not used"
    )
