"""Massless points: their balances solved (springs in series, a force at a free end, massless
gears between compliant shafts) or kept first order (the Maxwell element), with the notes that
explain the order, and a located error where nothing holds the point."""

from __future__ import annotations

import pytest

from modelgen.analysis.model import Model, analyse
from modelgen.errors import ModelgenError
from modelgen.laws import derive
from modelgen.render.equations import ModelPrinter
from modelgen.spec import yamltree
from modelgen.spec.load import load_spec_tree


def model_of(text: str) -> Model:
    return analyse(derive(load_spec_tree(yamltree.load_tree(text, "s.yaml"), "s.yaml")))


def equations(model: Model) -> list[str]:
    show = ModelPrinter(model, display=False)
    return [" = ".join(show.ode(ode)) for ode in model.odes]


def junction(elements: str, extra: str = "") -> str:
    return (
        "name: j\ndomain: translational\n"
        "parameters: {m: mass, k: k, k1: k1, k2: k2, b: b}\ninputs: {u: force}\n"
        "coordinates:\n  x1: {body: mass, inertia: m, positive: right}\n"
        "  x2: {body: junction, positive: right}\n"
        f"elements:\n{elements}outputs: {{y: x1{extra}}}\n"
    )


SERIES = junction(
    "  - {type: spring, k: k1, between: [x1, x2]}\n"
    "  - {type: spring, k: k2, between: [x2, ground]}\n"
    "  - {type: force, value: u, on: x1}\n"
)
MAXWELL = junction(
    "  - {type: spring, k: k, between: [x1, x2]}\n"
    "  - {type: damper, b: b, between: [x2, ground]}\n"
    "  - {type: force, value: u, on: x1}\n"
)
FREE_END = junction(
    "  - {type: damper, b: b, between: [x1, ground]}\n"
    "  - {type: spring, k: k, between: [x2, x1]}\n"
    "  - {type: force, value: u, on: x2}\n",
    ", s: x2",
)


def test_springs_in_series() -> None:
    model = model_of(SERIES)
    assert equations(model) == ["m*x1'' + (k1*k2/(k1 + k2))*x1 = u"]
    assert model.classification.order == 2
    assert model.derivation.notes == (
        "x2 (junction) is a massless point: its force balance has no derivative of x2, so it "
        "fixes x2 = k1*x1/(k1 + k2), which is eliminated",
        "the springs k1 and k2 meet at the massless point x2: in series they act as one "
        "spring k1*k2/(k1 + k2) between x1 and ground (1/k = 1/k1 + 1/k2)",
    )


def test_maxwell_element_is_first_order_in_the_junction() -> None:
    model = model_of(MAXWELL)
    assert equations(model) == ["m*x1'' + k*x1 - k*x2 = u", "b*x2' + k*x2 - k*x1 = 0"]
    assert model.classification.order == 3
    assert [s.meaning.name for s in model.state_space.states] == ["x1", "x1'", "x2"]
    assert model.derivation.notes == (
        "x2 is a massless point: with no inertia its balance is first order in x2 (a damper "
        "acts on it), so it adds one state, x2, not two; the order is one less than if it "
        "had a mass",
    )


def test_force_at_a_massless_free_end_acts_through_the_spring() -> None:
    model = model_of(FREE_END)
    assert equations(model) == ["m*x1'' + b*x1' = u"]
    assert [str(e) for _, e in model.derivation.outputs] == ["x1", "x1 + u/k"]


def test_compliant_gears() -> None:
    text = (
        "name: g\ndomain: rotational\nparameters: {J1: J1, J2: J2, k1: k1, k2: k2, n: n, b2: b2}\n"
        "inputs: {tau: torque}\ncoordinates:\n"
        "  theta1: {body: motor, inertia: J1, positive: counterclockwise}\n"
        "  theta_a: {body: gear 1, positive: counterclockwise}\n"
        "  theta_b: {body: gear 2, positive: clockwise}\n"
        "  theta2: {body: load, inertia: J2, positive: clockwise}\n"
        "elements:\n"
        "  - {type: torsional_spring, k: k1, between: [theta1, theta_a]}\n"
        "  - {type: gear, ratio: n, between: [theta_a, theta_b]}\n"
        "  - {type: torsional_spring, k: k2, between: [theta_b, theta2]}\n"
        "  - {type: rotational_damper, b: b2, between: [theta2, ground]}\n"
        "  - {type: torque, value: tau, on: theta1}\n"
        "outputs: {y: theta2}\n"
    )
    model = model_of(text)
    assert equations(model) == [
        "J1*theta1'' + (k1*k2/(k2 + k1*n^2))*theta1 - (k1*k2*n/(k2 + k1*n^2))*theta2 = tau",
        "J2*theta2'' + b2*theta2' + (k1*k2*n^2/(k2 + k1*n^2))*theta2"
        " - (k1*k2*n/(k2 + k1*n^2))*theta1 = 0",
    ]
    assert model.derivation.notes[2] == (
        "the massless gears theta_a, theta_b pass the shaft k2 to theta_a's side as k2/n^2, "
        "in series with k1: one spring k1*k2/(k2 + k1*n^2) between theta1 and n*theta2"
    )
    assert model.derivation.notes[1] == (
        "theta_a (gear 1) is a massless point: its torque balance has no derivative of "
        "theta_a, so it fixes theta_a = k1*n^2*theta1/(k2 + k1*n^2) + "
        "k2*n*theta2/(k2 + k1*n^2), which is eliminated"
    )


def test_error_massless_point_held_by_nothing() -> None:
    text = junction(
        "  - {type: spring, k: k, between: [x1, ground]}\n  - {type: force, value: u, on: x2}\n"
    )
    with pytest.raises(ModelgenError) as caught:
        model_of(text)
    assert caught.value.render() == (
        "s.yaml:7:3: error: 'x2' is a massless point (junction) whose balance does not "
        "involve x2: nothing holds it, so no motion of it balances the loads on it; give it "
        "an inertia, or connect it with a spring or damper"
    )


def test_error_nonlinear_massless_balance() -> None:
    text = junction(
        "  - {type: spring, law: 'k*delta^3', between: [x1, x2]}\n"
        "  - {type: spring, k: k2, between: [x2, ground]}\n"
        "  - {type: force, value: u, on: x1}\n"
    )
    with pytest.raises(ModelgenError) as caught:
        model_of(text)
    assert caught.value.render() == (
        "s.yaml:7:3: error: the balance of the massless point 'x2' (junction) fixes it "
        "without a derivative, through a nonlinear law: modelgen cannot solve for it; use "
        "linear springs there, or give the point an inertia or a damper"
    )


# ----- inertia: momentum form, inertia depending on a coordinate ------------------------------
CART = """name: cart
domain: translational
parameters:
  m0: empty mass
  mu: loading rate
  m: {description: mass, value: "m0 + mu*t"}
  b: damping
inputs: {u: force}
coordinates:
  x: {body: cart, inertia: m, positive: right, momentum: true}
elements:
  - {type: damper, b: b, between: [x, ground]}
  - {type: force, value: u, on: x}
outputs: {y: "x'"}
"""


def test_momentum_form_of_a_cart_loaded_from_rest() -> None:
    model = model_of(CART)
    assert equations(model) == ["m(t)*v' + (b + mu)*v = u"]
    balance = model.derivation.balances[0]
    assert balance.law == "Newton's second law in momentum form: sum of forces = d/dt(m(t) x')"
    assert model.derivation.notes[0] == (
        "x declares momentum: true, so its law is d/dt(m(t) x') = sum of forces: the mass it "
        "gains starts from rest"
    )


def test_error_momentum_needs_the_rate_of_the_inertia() -> None:
    text = CART.replace('m: {description: mass, value: "m0 + mu*t"}', "m: {time_varying: true}")
    with pytest.raises(ModelgenError) as caught:
        model_of(text)
    assert caught.value.render() == (
        "s.yaml:10:3: error: momentum: true on 'x' needs the rate of its inertia m(t): give "
        "the time-varying parameter a value that says how it varies (m: {value: m0 + mu*t})"
    )


def test_inertia_depending_on_a_coordinate_is_named() -> None:
    from modelgen.laws import derive as derive_only

    text = (
        "name: r\ndomain: rotational\nparameters: {m: mass, k: k}\n"
        "inputs: {tau: torque}\ncoordinates:\n"
        "  theta: {body: rod, inertia: 'm*r^2', positive: counterclockwise}\n"
        "  r: {body: bead, inertia: m, domain: translational, positive: +s}\n"
        "elements:\n  - {type: torque, value: tau, on: theta}\n"
        "  - {type: spring, k: k, between: [r, ground]}\n"
        "outputs: {y: theta}\n"
    )
    derivation = derive_only(load_spec_tree(yamltree.load_tree(text, "s.yaml"), "s.yaml"))
    assert derivation.notes[0] == (
        "the inertia m r^2 of theta depends on the coordinate r: a 1-D balance writes "
        "m r^2 \u03b8'' and leaves out the 2 m r r' \u03b8' of d/dt of the momentum; a geometry "
        "that changes needs the energy method (Lagrange's equations)"
    )


def test_cart_and_pendulum_as_1d_bodies_are_said_to_be_uncoupled() -> None:
    text = (
        "name: cp\nparameters: {M: M, m: m, l: l, g: g, J: J}\ninputs: {u: force}\n"
        "coordinates:\n  x: {body: cart, inertia: M + m, domain: translational}\n"
        "  theta: {body: pendulum, inertia: J, domain: rotational}\n"
        "elements:\n  - {type: force, value: u, on: x}\n"
        "  - {type: torque, value: '-m*g*l*sin(theta)', on: theta}\n"
        "outputs: {y: x}\n"
    )
    model = model_of(text)
    assert model.derivation.notes == (
        "the equations fall into groups that nothing joins, {x} and {theta}: if a body both "
        "translates and swings (a cart with a pendulum), 1-D balances miss the coupling "
        "(m l cos(theta) theta''); write it with the energy method (Lagrange's equations)",
    )


def test_inertia_depending_on_a_coordinate_solves_through_det_m() -> None:
    """m r^2 theta'' = tau: nonlinear (that term), and the state form divides by m r^2 where
    det M = m^2 r^2 is nonzero."""
    from modelgen.render.reasons import printed_reasons

    text = (
        "name: r\ndomain: rotational\nparameters: {m: mass, k: k}\n"
        "inputs: {tau: torque, F: force}\ncoordinates:\n"
        "  theta: {body: rod, inertia: 'm*r^2', positive: counterclockwise}\n"
        "  r: {body: bead, inertia: m, domain: translational, positive: +s}\n"
        "elements:\n  - {type: torque, value: tau, on: theta}\n"
        "  - {type: spring, k: k, between: [r, ground]}\n"
        "  - {type: force, value: F, on: r}\n"
        "outputs: {y: theta}\n"
    )
    model = model_of(text)
    assert equations(model) == ["m*r^2*theta'' = tau", "m*r'' + k*r = F"]
    reasons = printed_reasons(model.classification, model.order_names, display=False)[1]
    assert reasons["linearity"] == "nonlinear: m*theta''*r^2 is a product of theta'' and r^2"
    assert [str(f) for f in model.state_space.f] == ["x2", "tau/(m*x3**2)", "x4", "F/m - k*x3/m"]
    inversion = model.state_space.inversion
    assert inversion is not None
    assert str(inversion.determinant) == "m**2*x3**2"
    assert not inversion.everywhere  # det M = 0 at r = 0: the solve holds where r != 0
