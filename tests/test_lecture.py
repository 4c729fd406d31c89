"""Lecture 2, equation by equation: each comes out of a bundled spec (an index of coverage;
the detailed checks live in test_newton.py and the circuit tests)."""

from __future__ import annotations

import pytest

from modelgen.api import build
from modelgen.render.equations import ModelPrinter
from tests.conftest import model_path


def show(name: str) -> tuple:
    model = build(model_path(name))
    return model, ModelPrinter(model, display=True)


@pytest.mark.parametrize(
    "where, name, equation",
    [
        ("Lecture 1 / §7", "hw3_a", "m x'' + b x' + k x = u"),
        ("Eq. (1)", "cruise_control", "m v' + B v = u + d"),
        ("Eq. (8)", "mass_spring_damper", "m q'' + b q' + k q = u + d"),
        ("Eq. (10)", "cubic_spring", "m q'' + b q' + k1 q + k3 q^3 = u + d"),
        ("Eq. (11)", "first_order", "T y' + y = K u"),
        ("§7 pendulum", "pendulum", "J θ'' + b θ' + m g l sin(θ) = u"),
        ("§7 time-varying", "time_varying_msd", "m(t) q'' + b(t) q' + k(t) q = u"),
        ("Eq. (15)", "rotational", "J θ'' + b_θ θ' + k_θ θ = τ"),
        ("§9 series RLC", "rlc_series", "L q_e'' + R q_e' + q_e/C = v"),
    ],
)
def test_equation(where: str, name: str, equation: str) -> None:
    model, printer = show(name)
    assert " = ".join(printer.ode(model.odes[0])) == equation, where


@pytest.mark.parametrize(
    "where, name, loads",
    [
        (
            "Eqs. (6)-(7), Fig. 3",
            "mass_spring_damper",
            [
                ("spring k", "-k q"),
                ("damper b", "-b q'"),
                ("control force u", "u"),
                ("disturbance force d", "d"),
            ],
        ),
        (
            "Table 2, rotational",
            "rotational",
            [
                ("torsional spring k_θ", "-k_θ θ"),
                ("rotational damper b_θ", "-b_θ θ'"),
                ("applied torque", "τ"),
            ],
        ),
        (
            "Eq. (9)",
            "cubic_spring",
            [
                ("cubic spring", "-k1 q - k3 q^3"),
                ("damper b", "-b q'"),
                ("control force u", "u"),
                ("disturbance force d", "d"),
            ],
        ),
        (
            "§6 Coulomb friction",
            "coulomb_friction",
            [
                ("spring k", "-k q"),
                ("Coulomb friction F0", "-F0 sgn(q')"),
                ("control force u", "u"),
                ("disturbance force d", "d"),
            ],
        ),
    ],
)
def test_constitutive_relations(where: str, name: str, loads: list[tuple[str, str]]) -> None:
    model, printer = show(name)
    (balance,) = model.derivation.balances
    assert [(f.label, printer.expr(f.value)) for f in balance.forces] == loads, where


def test_eq12_to_14_state_form() -> None:
    _model, printer = show("hw4_state_form")
    assert printer.state_equations() == ["x1' = x2", "x2' = -(k/m) x1 - (b/m) x2 + u/m"]


@pytest.mark.parametrize(
    "name, verdict",
    [
        ("hw3_a", "order 2, linear, time-invariant (LTI)"),
        ("hw3_b", "order 2, nonlinear (smooth), time-invariant"),
        ("hw3_c", "order 2, linear, time-varying"),
        ("hw3_d", "order 2, nonlinear (smooth), time-invariant"),
    ],
)
def test_homework_3(name: str, verdict: str) -> None:
    assert build(model_path(name)).classification.summary() == verdict


def test_table3_same_structure() -> None:
    """Translation, rotation and the series RLC share one structure (Table 3)."""
    rows = {}
    for name in ("hw4_state_form", "rotational", "rlc_series"):
        model, printer = show(name)
        rows[name] = [
            [printer.expr(v) for v in row]
            for row in model.state_space.matrices["A"].dense().tolist()
        ]
    assert rows["hw4_state_form"] == [["0", "1"], ["-k/m", "-b/m"]]
    assert rows["rotational"] == [["0", "1"], ["-k_θ/J", "-b_θ/J"]]
    assert rows["rlc_series"] == [["0", "1"], ["-1/(L C)", "-R/L"]]
