"""check on the planar models: the cart-pendulum's equations in any arrangement, its state
form solved from M(q), its linearization at the upright point, and the faults named."""

from __future__ import annotations

SPEC = "models/cart_pendulum.yaml"
ODE1 = "(M + m)*x'' + m*l*cos(theta)*theta'' - m*l*sin(theta)*theta'^2 + b*x' = F"
ODE2 = "m*l^2*theta'' + m*l*cos(theta)*x'' - m*g*l*sin(theta) = 0"


def check(run, *args: str):  # type: ignore[no-untyped-def]
    result = run("check", SPEC, "--plain", *args)
    return result.exit_code, result.stdout


def test_canonical_equations_are_right(run) -> None:
    code, out = check(run, "--ode", ODE1, "--ode", ODE2)
    assert code == 0
    assert out.count("correct: matches the model's equation") == 2


def test_each_equation_solved_for_its_highest_derivative(run) -> None:
    code, out = check(
        run,
        "--ode",
        "x'' = (F - b*x' - m*l*cos(theta)*theta'' + m*l*sin(theta)*theta'^2)/(M + m)",
        "--ode",
        "theta'' = (g*sin(theta) - cos(theta)*x'')/l",
    )
    assert code == 0, out
    assert "equivalent: yours is the model's equation divided by M + m" in out
    assert "equivalent: yours is the model's equation divided by m l^2" in out


def test_state_form_solved_from_the_mass_matrix(run) -> None:
    code, out = check(
        run,
        "--state",
        "x1' = x2",
        "--state",
        "x2' = (F - b*x2 + m*l*sin(x3)*x4^2 - m*g*sin(x3)*cos(x3))/(M + m*sin(x3)^2)",
        "--state",
        "x3' = x4",
        "--state",
        "x4' = (-F*cos(x3) + b*x2*cos(x3) + (M + m)*g*sin(x3) - m*l*x4^2*sin(x3)*cos(x3))"
        "/(l*(M + m*sin(x3)^2))",
    )
    assert code == 0, out
    assert out.count("  correct") == 4


def test_upright_linearization(run) -> None:
    code, out = check(
        run,
        "--A",
        "[[0, 1, 0, 0], [0, -b/M, -m*g/M, 0], [0, 0, 0, 1], [0, b/(M*l), (M + m)*g/(M*l), 0]]",
        "--B",
        "[[0], [1/M], [0], [-1/(M*l)]]",
    )
    assert code == 0, out
    assert out.count("correct: the linearization at the equilibrium θ = 0") == 2


def test_hanging_linearization(run) -> None:
    code, out = check(
        run,
        "--A",
        "[[0, 1, 0, 0], [0, -b/M, -m*g/M, 0], [0, 0, 0, 1], [0, -b/(M*l), -(M + m)*g/(M*l), 0]]",
    )
    assert code == 0, out
    assert "correct: the linearization at the equilibrium θ = π" in out


def test_wrong_linearization_is_compared_with_the_upright_one(run) -> None:
    code, out = check(
        run,
        "--A",
        "[[0, 1, 0, 0], [0, -b/M, m*g/M, 0], [0, 0, 0, 1], [0, b/(M*l), (M + m)*g/(M*l), 0]]",
    )
    assert code == 1
    assert out.splitlines()[1:4] == [
        "  wrong:",
        "    - the model is nonlinear: compared with its linearization at the equilibrium θ = 0 "
        "(the nearest of its 2 equilibria)",
        "    - sign error in A[2,3]: m g/M where -m g/M is expected",
    ]


def test_missing_centripetal_term(run) -> None:
    code, out = check(run, "--ode", "(M + m)*x'' + m*l*cos(theta)*theta'' + b*x' = F")
    assert code == 1
    assert "    - the centripetal term -m l sin(θ) θ'^2 is missing" in out
    assert "    - the term -m l sin(θ) θ'^2 is missing" in out


def test_sign_of_gravity(run) -> None:
    code, out = check(run, "--ode", "m*l^2*theta'' + m*l*cos(theta)*x'' + m*g*l*sin(theta) = 0")
    assert code == 1
    assert (
        "    - sign error on the term: m g l sin(θ) on the left-hand side should be -m g l sin(θ)"
        in out
    )
    assert "    - the sign of gravity: measured from the upright" in out


def test_cos_for_sin(run) -> None:
    wrong = "(M + m)*x'' + m*l*sin(theta)*theta'' - m*l*sin(theta)*theta'^2 + b*x' = F"
    code, out = check(run, "--ode", wrong)
    assert code == 1
    assert "    - cos vs sin: the bob's horizontal position" in out
    assert "    - the term m l cos(θ) θ'' is missing" in out
    assert "    - extra term m l sin(θ) θ'': the model has no such term" in out
