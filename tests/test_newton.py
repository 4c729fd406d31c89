"""Newton derivations of the lecture's models: exact equations, classification with reasons,
state form and matrices, as Lecture 2 writes them (Eqs. 1, 8, 10, 11, 13-15; homework 1-4)."""

from __future__ import annotations

import pytest

from modelgen.api import build
from modelgen.render.equations import ModelPrinter
from modelgen.render.reasons import printed_reasons
from tests.conftest import model_path


def time_invariant(signal: str = "u") -> str:
    return (
        f"time-invariant: no coefficient depends explicitly on t (input signals such as "
        f"{signal}(t) do not make a model time-varying)"
    )


TIME_INVARIANT = time_invariant()


def reasons_of(model) -> dict[str, str]:  # type: ignore[no-untyped-def]
    """The reasons in the syntax form, as the JSON output writes them."""
    return printed_reasons(model.classification, model.order_names, display=False)[1]


def render(name: str):
    model = build(model_path(name))
    show = ModelPrinter(model, display=False)
    return model, show


EQUATIONS = {
    "cruise_control": ["m*v' + B*v = u + d"],  # Eq. (1)
    "mass_spring_damper": ["m*q'' + b*q' + k*q = u + d"],  # Eq. (8)
    "cubic_spring": ["m*q'' + b*q' + k1*q + k3*q^3 = u + d"],  # Eq. (10)
    "coulomb_friction": ["m*q'' + F0*sign(q') + k*q = u + d"],  # §6
    "first_order": ["T*y' + y = K*u"],  # Eq. (11)
    "pendulum": ["J*theta'' + b*theta' + m*g*l*sin(theta) = u"],  # §7
    "time_varying_msd": ["m(t)*q'' + b(t)*q' + k(t)*q = u"],  # §7
    "rotational": ["J*theta'' + b_theta*theta' + k_theta*theta = tau"],  # Eq. (15), hw 1
    "msd_velocity_output": ["m*q'' + b*q' + k*q = u + d"],  # hw 2: the plant is unchanged
    "hw3_a": ["m*x'' + b*x' + k*x = u"],
    "hw3_b": ["m*x'' + b*x' + k*x^3 = u"],
    "hw3_c": ["m*x'' + b(t)*x' + k*x = u"],
    "hw3_d": ["J*theta'' + b_theta*theta' + m*g*l*sin(theta) = tau"],
    "hw4_state_form": ["m*q'' + b*q' + k*q = u"],
    "hanging_mass": ["m*z'' + b*z' + k*z = u - m*g"],
    # Hand derivation: m_s x_s'' = -k_s (x_s - x_u) - b_s (x_s' - x_u') + u, and
    # m_u x_u'' = k_s (x_s - x_u) + b_s (x_s' - x_u') - k_t (x_u - y_r) - u.
    "quarter_car": [
        "m_s*x_s'' + b_s*x_s' - b_s*x_u' + k_s*x_s - k_s*x_u = u",
        "m_u*x_u'' + b_s*x_u' - b_s*x_s' + (k_s + k_t)*x_u - k_s*x_s = -u + k_t*y_r",
    ],
    # J1 θ1'' = -k (θ1 - θ2) - c (θ1' - θ2') - b1 θ1' + τ ; J2 θ2'' = k (θ1 - θ2) + ... - τ_l
    "two_inertia_shaft": [
        "J1*theta1'' + (b1 + c)*theta1' - c*theta2' + k*theta1 - k*theta2 = tau",
        "J2*theta2'' + (b2 + c)*theta2' - c*theta1' + k*theta2 - k*theta1 = -tau_l",
    ],
}


@pytest.mark.parametrize("name", sorted(EQUATIONS))
def test_equations(name: str) -> None:
    model, show = render(name)
    assert [" = ".join(show.ode(ode)) for ode in model.odes] == EQUATIONS[name]


def test_display_form_of_eq8() -> None:
    model = build(model_path("mass_spring_damper"))
    show = ModelPrinter(model, display=True)
    assert " = ".join(show.ode(model.odes[0])) == "m q'' + b q' + k q = u + d"


# Homework 3 (a)-(d) and the lecture's other examples: verdict and the term that decides it.
CLASSIFICATION = {
    "hw3_a": (
        "order 2, linear, time-invariant (LTI)",
        "linear: every term is linear in x, x', x'', u",
        TIME_INVARIANT,
    ),
    "hw3_b": (
        "order 2, nonlinear (smooth), time-invariant",
        "nonlinear: k*x^3 is cubic in x",
        TIME_INVARIANT,
    ),
    "hw3_c": (
        "order 2, linear, time-varying",
        "linear: every term is linear in x, x', x'', u",
        "time-varying: b(t) depends explicitly on t",
    ),
    "hw3_d": (
        "order 2, nonlinear (smooth), time-invariant",
        "nonlinear: m*g*l*sin(theta) is nonlinear in theta",
        time_invariant("tau"),
    ),
    "cubic_spring": (
        "order 2, nonlinear (smooth), time-invariant",
        "nonlinear: k3*q^3 is cubic in q",
        TIME_INVARIANT,
    ),
    "coulomb_friction": (
        "order 2, nonlinear (nonsmooth), time-invariant",
        "nonlinear: F0*sign(q') is nonlinear and nonsmooth in q'",
        TIME_INVARIANT,
    ),
    "time_varying_msd": (
        "order 2, linear, time-varying",
        "linear: every term is linear in q, q', q'', u",
        "time-varying: m(t) depends explicitly on t; b(t) depends explicitly "
        "on t; k(t) depends explicitly on t",
    ),
    "first_order": (
        "order 1, linear, time-invariant (LTI)",
        "linear: every term is linear in y, y', u",
        TIME_INVARIANT,
    ),
    "cruise_control": (
        "order 1, linear, time-invariant (LTI)",
        "linear: every term is linear in v, v', u, d",
        TIME_INVARIANT,
    ),
    "hanging_mass": (
        "order 2, linear, time-invariant (LTI)",
        "linear: every term is linear in z, z', z'', u; -m*g is a constant forcing "
        "term (shift the coordinates to the equilibrium to remove it)",
        TIME_INVARIANT,
    ),
}


@pytest.mark.parametrize("name", sorted(CLASSIFICATION))
def test_classification(name: str) -> None:
    model, _ = render(name)
    summary, linearity, time = CLASSIFICATION[name]
    assert model.classification.summary() == summary
    assert reasons_of(model)["linearity"] == linearity
    assert reasons_of(model)["time"] == time


def test_smoothness_reasons() -> None:
    assert reasons_of(render("coulomb_friction")[0])["smoothness"] == (
        "nonsmooth: F0*sign(q') jumps at q' = 0"
    )
    assert reasons_of(render("cubic_spring")[0])["smoothness"] == (
        "smooth: every nonlinear term is differentiable"
    )


@pytest.mark.parametrize(
    "name, order, conditions",
    [
        ("first_order", 1, ["y(0)"]),
        ("mass_spring_damper", 2, ["q(0)", "q'(0)"]),
        ("cruise_control", 1, ["v(0)"]),
        ("quarter_car", 4, ["x_s(0)", "x_s'(0)", "x_u(0)", "x_u'(0)"]),
    ],
)
def test_order_and_initial_conditions(name: str, order: int, conditions: list[str]) -> None:
    model, _ = render(name)
    assert model.classification.order == order
    assert list(model.classification.initial_conditions) == conditions


def test_order_reason() -> None:
    model, _ = render("mass_spring_damper")
    assert reasons_of(model)["order"] == (
        "the highest derivative is q'': second order, 2 initial conditions (q(0), q'(0))"
    )


def test_state_form_eq13_14() -> None:
    """Homework 4: x1 = q, x2 = q' give x1' = x2, x2' = -(k/m) x1 - (b/m) x2 + (1/m) u."""
    model, show = render("hw4_state_form")
    assert [(s.name, s.meaning.name) for s in model.state_space.states] == [
        ("x1", "q"),
        ("x2", "q'"),
    ]
    assert show.state_equations() == ["x1' = x2", "x2' = -(k/m)*x1 - (b/m)*x2 + u/m"]
    assert show.output_equations() == ["y = x1"]
    matrices = model.state_space.matrices
    assert matrices is not None
    assert show.matrix_rows(matrices["A"]) == [["0", "1"], ["-k/m", "-b/m"]]
    assert show.matrix_rows(matrices["B"]) == [["0"], ["1/m"]]
    assert show.matrix_rows(matrices["C"]) == [["1", "0"]]
    assert show.matrix_rows(matrices["D"]) == [["0"]]


def test_velocity_output_changes_h_and_c_not_f() -> None:
    """Homework 2: measuring velocity changes the output equation, never the plant dynamics."""
    position, show_position = render("mass_spring_damper")
    velocity, show_velocity = render("msd_velocity_output")
    assert (
        show_velocity.state_equations()
        == show_position.state_equations()
        == ["x1' = x2", "x2' = -(k/m)*x1 - (b/m)*x2 + u/m + d/m"]
    )
    assert show_position.output_equations() == ["y = x1"]
    assert show_velocity.output_equations() == ["y = x2"]
    assert show_velocity.matrix_rows(velocity.state_space.matrices["C"]) == [["0", "1"]]
    assert position.state_space.matrices["A"] == velocity.state_space.matrices["A"]


def test_msd_disturbance_matrices() -> None:
    model, show = render("mass_spring_damper")
    matrices = model.state_space.matrices
    assert show.matrix_rows(matrices["E"]) == [["0"], ["1/m"]]
    assert show.matrix_rows(matrices["F"]) == [["0"]]
    assert [s.name for s in model.state_space.inputs] == ["u"]
    assert [s.name for s in model.state_space.disturbances] == ["d"]


def test_cruise_control_in_velocity() -> None:
    model, show = render("cruise_control")
    assert model.derivation.unknowns == ("v",)
    assert model.derivation.notes == (
        "x never enters the equations (no spring acts on it), so the model is written in the "
        "velocity v = x' and needs no position state",
    )
    assert show.matrix_rows(model.state_space.matrices["A"]) == [["-B/m"]]


def test_quarter_car_matrices_hand_derived() -> None:
    model, show = render("quarter_car")
    matrices = model.state_space.matrices
    assert show.matrix_rows(matrices["A"]) == [
        ["0", "1", "0", "0"],
        ["-k_s/m_s", "-b_s/m_s", "k_s/m_s", "b_s/m_s"],
        ["0", "0", "0", "1"],
        ["k_s/m_u", "b_s/m_u", "-(k_s + k_t)/m_u", "-b_s/m_u"],
    ]
    assert show.matrix_rows(matrices["B"]) == [["0"], ["1/m_s"], ["0"], ["-1/m_u"]]
    assert show.matrix_rows(matrices["E"]) == [["0"], ["0"], ["0"], ["k_t/m_u"]]
    # The body acceleration output feeds the actuator force straight through (D != 0).
    assert show.matrix_rows(matrices["C"]) == [
        ["-k_s/m_s", "-b_s/m_s", "k_s/m_s", "b_s/m_s"],
        ["1", "0", "-1", "0"],
    ]
    assert show.matrix_rows(matrices["D"]) == [["1/m_s"], ["0"]]


def test_two_inertias_matrices() -> None:
    model, show = render("two_inertia_shaft")
    assert show.matrix_rows(model.state_space.matrices["A"]) == [
        ["0", "1", "0", "0"],
        ["-k/J1", "-(b1 + c)/J1", "k/J1", "c/J1"],
        ["0", "0", "0", "1"],
        ["k/J2", "c/J2", "-k/J2", "-(b2 + c)/J2"],
    ]
    assert show.matrix_rows(model.state_space.matrices["E"]) == [["0"], ["0"], ["0"], ["-1/J2"]]


def test_nonlinear_state_form_has_no_matrices() -> None:
    model, show = render("pendulum")
    assert model.state_space.matrices is None
    assert show.state_equations() == ["x1' = x2", "x2' = -(m*g*l/J)*sin(x1) - (b/J)*x2 + u/J"]


def test_constant_forcing_is_reported() -> None:
    model, show = render("hanging_mass")
    assert [show.expr(k) for k in model.state_space.constant] == ["0", "-g"]
    assert show.state_equations()[1] == "x2' = -(k/m)*x1 - (b/m)*x2 + u/m - g"


def test_free_body_forces_of_fig3() -> None:
    model, show = render("mass_spring_damper")
    (balance,) = model.derivation.balances
    assert [(f.label, show.expr(f.value)) for f in balance.forces] == [
        ("spring k", "-k*q"),
        ("damper b", "-b*q'"),
        ("control force u", "u"),
        ("disturbance force d", "d"),
    ]
    assert balance.law == "Newton's second law: sum of forces = m q''"


def test_chain_scales_linearly(tmp_path) -> None:
    """A 30-body chain derives with the banded structure a hand derivation gives."""
    n = 30
    lines = ["name: chain", "parameters:"]
    lines += [f"  {p}{i}: x" for i in range(1, n + 1) for p in "mkb"]
    lines += ["inputs: {F: force}", "coordinates:"]
    lines += [f"  x{i}: {{inertia: m{i}}}" for i in range(1, n + 1)]
    lines.append("elements:")
    for i in range(1, n + 1):
        previous = "ground" if i == 1 else f"x{i - 1}"
        lines.append(f"  - {{type: spring, k: k{i}, between: [x{i}, {previous}]}}")
        lines.append(f"  - {{type: damper, b: b{i}, between: [x{i}, {previous}]}}")
    lines.append(f"  - {{type: force, value: F, on: x{n}}}")
    path = tmp_path / "chain.yaml"
    path.write_text("\n".join(lines) + "\n")
    model = build(str(path))
    show = ModelPrinter(model, display=False)
    assert " = ".join(show.ode(model.odes[4])) == (
        "m5*x5'' + (b5 + b6)*x5' - b5*x4' - b6*x6' + (k5 + k6)*x5 - k5*x4 - k6*x6 = 0"
    )
    a = model.state_space.matrices["A"]
    assert (a.rows, a.cols, len(a.entries)) == (2 * n, 2 * n, n + 6 * n - 4)
    assert show.expr(a.get(9, 8)) == "-(k5 + k6)/m5"
    assert " = ".join(show.ode(model.odes[-1])) == (
        f"m{n}*x{n}'' + b{n}*x{n}' - b{n}*x{n - 1}' + k{n}*x{n} - k{n}*x{n - 1} = F"
    )
