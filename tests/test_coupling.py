"""Coupled models against hand derivations: the armature-controlled DC motor in both methods,
gear trains, rack and pinion and lever reduced to the chosen coordinate, and their errors."""

from __future__ import annotations

import dataclasses

import pytest
import sympy

from modelgen.api import model_of
from modelgen.errors import ModelgenError
from modelgen.expr import symbols
from modelgen.render.equations import ModelPrinter
from modelgen.spec.load import load_spec, load_spec_tree
from modelgen.spec.yamltree import load_tree
from tests.conftest import model_path


def derived(name: str, method: str = ""):  # type: ignore[no-untyped-def]
    spec = load_spec(model_path(name))
    return model_of(dataclasses.replace(spec, method=method) if method else spec)


def from_text(text: str, method: str = ""):  # type: ignore[no-untyped-def]
    spec = load_spec_tree(load_tree(text, "coupled.yaml"), "coupled.yaml")
    return model_of(dataclasses.replace(spec, method=method) if method else spec)


def equations(model) -> list[str]:  # type: ignore[no-untyped-def]
    show = ModelPrinter(model, display=False)
    return [" = ".join(show.ode(ode)) for ode in model.odes]


def matrix(model, name: str) -> list[list[str]]:  # type: ignore[no-untyped-def]
    return ModelPrinter(model, display=False).matrix_rows(model.state_space.matrices[name])


def error_of(text: str, method: str = "") -> str:
    with pytest.raises(ModelgenError) as caught:
        from_text(text, method)
    return caught.value.render()


def test_dc_motor_loop_method() -> None:
    model = derived("dc_motor")
    # Armature loop: L i' + R i + Ke w = V; rotor: J w' = Kt i - b w - tl.
    assert equations(model) == ["L*i' + R*i + Ke*w = V", "J*w' + b*w = Kt*i - tl"]
    i, w, tl = (symbols.signal(n) for n in ("i", "w", "tl"))
    J, b, Kt = (symbols.parameter(n) for n in ("J", "b", "Kt"))
    rotor = J * symbols.signal("w", 1) + b * w - (Kt * i - tl)
    assert sympy.expand(model.derivation.residuals[1] - rotor) == 0
    assert model.derivation.law == "Kirchhoff's voltage law (loop method) and Newton's second law"
    assert model.classification.summary() == "order 2, linear, time-invariant (LTI)"
    assert matrix(model, "A") == [["-R/L", "-Ke/L"], ["Kt/J", "-b/J"]]
    assert matrix(model, "B") == [["1/L"], ["0"]]
    assert matrix(model, "E") == [["0"], ["-1/J"]]
    assert matrix(model, "C") == [["0", "1"], ["1", "0"]]


def test_dc_motor_steps() -> None:
    model = derived("dc_motor")
    show = ModelPrinter(model, display=False)
    loop, rotor = model.derivation.balances
    assert [(f.label, show.expr(f.value)) for f in loop.forces] == [
        ("voltage source Va (V)", "-V"),
        ("resistor Ra (R)", "R*i"),
        ("inductor La (L)", "L*i'"),
        ("back emf of motor M (Ke)", "Ke*w"),
    ]
    assert [(f.label, show.expr(f.value)) for f in rotor.forces] == [
        ("torque of motor M (Kt)", "Kt*i"),
        ("rotational damper b", "-b*w"),
        ("load torque tl", "-tl"),
    ]
    assert (rotor.quantity, show.expr(rotor.inertia_term)) == ("torque", "J*w'")


def test_dc_motor_node_method() -> None:
    model = derived("dc_motor", "node")
    # KCL at b with the armature flux Ke*theta: phi_La = phi_b - Ke*theta is L times the
    # armature current, so this is the loop equation divided by R.
    assert equations(model) == [
        "phi_La'/R + phi_La/L + (Ke/R)*w = V/R",
        "J*w' + b*w = (Kt/L)*phi_La - tl",
    ]
    assert model.classification.order == 2
    assert ModelPrinter(model, display=False).ordered(model.state_space.h[1]) == "x1/L"


def test_gear_train_reflects_the_input_shaft() -> None:
    model = derived("gear_train")
    # theta1 = n theta2: n (J1 n theta2'' + b1 n theta2' - tau) + J2 theta2'' + b2 theta2'
    # + k theta2 = 0.
    assert equations(model) == ["(J2 + J1*n^2)*theta2'' + (b2 + b1*n^2)*theta2' + k*theta2 = n*tau"]
    assert model.derivation.law == "Newton's second law with kinematic constraints"
    assert model.derivation.notes == (
        (
            "the gear (theta1 = n*theta2) eliminates theta1 = n*theta2, and adds the balance of "
            "theta1, times n, to that of theta2 (the ideal constraint force does no net work)"
        ),
    )
    assert matrix(model, "B") == [["0"], ["n/(J2 + J1*n^2)"]]


GEAR = """name: gears
domain: rotational
parameters: {J1: {}, J2: {}, b2: {}, n: {}, p: {}}
inputs: {tau: {}}
coordinates:
  theta1: {inertia: J1}
  theta2: {inertia: J2}
elements:
  - {type: torque, value: tau, on: theta1}
  - {type: rotational_damper, b: b2, between: [theta2, ground]}
"""


def test_gear_keeps_the_first_shaft_by_default() -> None:
    model = from_text(GEAR + "  - {type: gear, ratio: n, between: [theta1, theta2]}\n")
    # theta2 = theta1/n: its balance divided by n joins theta1's; no spring, so in omega.
    assert equations(model) == ["(J1 + J2/n^2)*omega' + (b2/n^2)*omega = tau"]
    assert model.derivation.notes == (
        (
            "the gear (theta1 = n*theta2) eliminates theta2 = theta1/n, and adds the balance of "
            "theta2, times 1/n, to that of theta1 (the ideal constraint force does no net work)"
        ),
        (
            "theta1 never enters the equations (no spring acts on it), so the model is written in "
            "the rate omega = theta1' and needs no angle state"
        ),
    )


def test_gear_loop_with_consistent_ratios_is_noted() -> None:
    model = from_text(
        GEAR + "  - {type: gear, ratio: n, between: [theta1, theta2]}\n"
        "  - {type: gear, ratio: 1/n, between: [theta2, theta1]}\n"
    )
    assert model.classification.order == 1
    assert (
        "the gear (theta2 = theta1/n) repeats what the other constraints already fix"
        in model.derivation.notes
    )


def test_error_gear_loop_whose_ratios_disagree() -> None:
    text = GEAR + (
        "  - {type: gear, ratio: n, between: [theta1, theta2]}\n"
        "  - {type: gear, ratio: p, between: [theta2, theta1]}\n"
    )
    assert error_of(text) == (
        "coupled.yaml:12:5: error: the gear (theta2 = p*theta1) closes a "
        "loop of constraints whose ratios disagree: the mechanism cannot "
        "move"
    )


def test_error_gear_to_ground() -> None:
    text = GEAR + "  - {type: gear, ratio: n, between: [theta1, ground]}\n"
    assert error_of(text) == (
        "coupled.yaml:11:5: error: a gear ties two coordinates; 'ground' is not one"
    )


def test_error_gear_keep_is_not_an_end() -> None:
    text = (
        GEAR.replace("theta2: {inertia: J2}", "theta2: {inertia: J2}\n  theta3: {inertia: J2}")
        + "  - {type: gear, ratio: n, between: [theta1, theta2], keep: theta3}\n"
    )
    assert error_of(text) == (
        "coupled.yaml:12:5: error: 'keep' of a gear must be one of its "
        "ends, theta1 or theta2, not 'theta3'"
    )


def test_error_gear_ratio_varies_in_time() -> None:
    text = GEAR.replace("n: {}", "n: {time_varying: true}") + (
        "  - {type: gear, ratio: n, between: [theta1, theta2]}\n"
    )
    assert error_of(text) == "coupled.yaml:11:5: error: the ratio of a gear must be constant"


DRIVE = """name: drive
domain: mixed
parameters: {R: {}, L: {}, Ke: {}, Kt: {}, Jm: {}, n: {}, r: {}, m: {}, b: {}}
inputs: {V: {}}
disturbances: {F: {}}
coordinates:
  q: {domain: electrical, velocity: i}
  theta_m: {domain: rotational, inertia: Jm}
  theta_p: {domain: rotational}
  x: {domain: translational, inertia: m, velocity: v}
elements:
  - {type: voltage_source, name: Va, value: V, between: [a, ground]}
  - {type: resistor, name: Ra, R: R, between: [a, b]}
  - {type: inductor, name: La, L: L, between: [b, c]}
  - {type: dc_motor, name: M, between: [c, ground], shaft: theta_m, Ke: Ke, Kt: Kt}
  - {type: gear, ratio: n, between: [theta_m, theta_p]}
  - {type: rack_and_pinion, radius: r, between: [theta_p, x], keep: x}
  - {type: damper, b: b, between: [x, ground]}
  - {type: force, value: F, on: x, direction: negative}
outputs: {y: v, torque: tau_M}
"""


def test_motor_gear_and_rack_reduce_to_the_rack_coordinate() -> None:
    # theta_m = n theta_p = n x / r: back emf Ke n v / r, force Kt n i / r, and the motor's
    # inertia reflected to the rack as Jm n^2 / r^2.
    loop, node = from_text(DRIVE, "loop"), from_text(DRIVE, "node")
    assert equations(loop) == [
        "L*i' + R*i + (Ke*n/r)*v = V",
        "(m + Jm*n^2/r^2)*v' + b*v = (Kt*n/r)*i - F",
    ]
    assert equations(node) == [
        "phi_La'/R + phi_La/L + (Ke*n/(R*r))*v = V/R",
        "(m + Jm*n^2/r^2)*v' + b*v = (Kt*n/(L*r))*phi_La - F",
    ]
    assert loop.classification.order == node.classification.order == 2
    show = ModelPrinter(loop, display=False)
    assert show.ordered(loop.state_space.h[1]) == "Kt*x1"


def test_lever_ties_translation_to_rotation() -> None:
    text = """name: lever
domain: mixed
parameters: {J: {}, l: {}, k: {}, m: {}}
inputs: {u: {}}
coordinates:
  theta: {domain: rotational, inertia: J}
  x: {domain: translational, inertia: m}
elements:
  - {type: torque, value: u, on: theta}
  - {type: lever, arm: l, between: [theta, x]}
  - {type: spring, k: k, between: [x, ground]}
outputs: {y: x}
"""
    model = from_text(text)
    # x = l theta: J theta'' - u + l (m l theta'' + k l theta) = 0.
    assert equations(model) == ["(J + l^2*m)*theta'' + l^2*k*theta = u"]
    assert ModelPrinter(model, display=False).ordered(model.state_space.h[0]) == "l*x1"


def test_motor_across_a_capacitor_ties_its_charge_to_the_speed() -> None:
    text = """name: motor
domain: mixed
parameters: {R: {}, Ke: {}, Kt: {}, J: {}, C: {}}
inputs: {V: {}}
coordinates:
  theta: {domain: rotational, inertia: J, velocity: w}
elements:
  - {type: voltage_source, name: Va, value: V, between: [a, ground]}
  - {type: resistor, name: Ra, R: R, between: [a, b]}
  - {type: capacitor, name: C1, C: C, between: [b, ground]}
  - {type: dc_motor, name: M, between: [b, ground], shaft: theta, Ke: Ke, Kt: Kt}
outputs: {y: w}
"""
    loop, node = from_text(text, "loop"), from_text(text, "node")
    # v_C1 = Ke w, so the capacitor adds Ke Kt C to the rotor's inertia.
    assert equations(node) == ["(J + Ke*Kt*C)*w' + (Ke*Kt/R)*w = (Kt/R)*V"]
    assert equations(loop) == ["(R*Ke*C + R*J/Kt)*w' + Ke*w = V"]
    assert loop.classification.order == node.classification.order == 1


def test_error_motor_shaft_is_not_a_body() -> None:
    text = DRIVE.replace("shaft: theta_m", "shaft: q")
    assert error_of(text) == (
        "coupled.yaml:15:5: error: the shaft of motor M, 'q', is not a mechanical coordinate"
    )


def test_error_body_element_on_a_circuit_coordinate() -> None:
    text = DRIVE.replace(
        "{type: damper, b: b, between: [x, ground]}", "{type: damper, b: b, between: [q, ground]}"
    )
    assert error_of(text) == (
        "coupled.yaml:18:5: error: a damper acts on 'q', which is a circuit coordinate, not a body"
    )
