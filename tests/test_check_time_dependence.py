"""Issue 16, item 1: time dependence is part of the answer, in ODEs, state equations and
matrices (b(t) on a constant parameter, b without (t) on a time-varying one)."""

from __future__ import annotations

from tests.check_helpers import grade, one

MSD = "mass_spring_damper"


def test_error_constant_parameter_written_with_t() -> None:
    result = one(MSD, "ode", "m q'' + b(t) q' + k q = u + d")
    assert (result.verdict, result.message) == (
        "wrong",
        "b is constant in this model; b(t) makes the equation time-varying",
    )
    assert [f.kind for f in result.faults] == ["time_dependence"]


def test_error_varying_parameter_without_t_and_constant_with_it() -> None:
    result = one("hw3_c", "ode", "m x'' + b x' + k(t) x = u")
    assert (result.verdict, result.message) == (
        "wrong",
        "b varies with time here: b(t); k is constant in this model; k(t) makes the "
        "equation time-varying",
    )


def test_error_varying_parameter_lost() -> None:
    result = one("hw3_c", "ode", "m x'' + b x' + k x = u")
    assert (result.verdict, result.message) == ("wrong", "b varies with time here: b(t)")


def test_time_dependence_with_other_faults() -> None:
    result = one(MSD, "ode", "m(t) q'' + b q' + k q = u")
    assert (result.verdict, result.message) == (
        "wrong",
        "m is constant in this model; m(t) makes the equation time-varying; the disturbance "
        "term d is missing",
    )


def test_right_time_dependence_is_correct() -> None:
    assert one("hw3_c", "ode", "m x'' + b(t) x' + k x = u(t)").verdict == "correct"
    assert one(MSD, "ode", "m q'' + b q' + k q(t) = u(t) + d(t)").verdict == "correct"


def test_state_equations_and_matrices() -> None:
    result = grade(MSD, state=["x1' = x2", "x2' = -k/m*x1 - b(t)/m*x2 + u/m + d/m"])
    assert [(r.verdict, r.message) for r in result.results] == [
        ("correct", "correct"),
        ("wrong", "b is constant in this model; b(t) makes the equation time-varying"),
    ]
    result = grade(MSD, A="[[0, 1], [-k/m, -b(t)/m]]")
    assert [(r.verdict, r.message) for r in result.results] == [
        ("wrong", "b is constant in this model; b(t) makes the equation time-varying"),
    ]
    result = grade("hw3_c", state=["x1' = x2", "x2' = -k/m*x1 - b/m*x2 + u/m"])
    assert [(r.verdict, r.message) for r in result.results][1] == (
        "wrong",
        "b varies with time here: b(t)",
    )


def test_latex_answer() -> None:
    result = one(MSD, "ode", r"m\ddot{q} + b(t)\dot{q} + kq = u + d")
    assert (result.verdict, result.message) == (
        "wrong",
        "$b$ is constant in this model; $b(t)$ makes the equation time-varying",
    )
    assert one("hw3_c", "ode", r"m\ddot{x}(t) + b(t)\dot{x}(t) + kx(t) = u(t)").verdict == (
        "correct"
    )
    result = grade(MSD, latex=True, states="x_1(t) = q(t), x_2(t) = \\dot{q}(t)")
    assert result.results[0].message == "correct: the spec's choice of states"
