"""Issue 18: `linearize --equilibria` from the equations at rest, coordinate by coordinate (the
cart-pendulum, the spring pendulum, the two-link arm), real roots only, each equilibrium with
its A, B and stability; and `check --A` finding the equilibrium an answer was linearized about."""

from __future__ import annotations

import os
from pathlib import Path

import sympy

from modelgen.analysis.equilibria import equilibria, equilibria_search
from modelgen.analysis.stability import stability
from modelgen.api import build
from modelgen.expr import symbols

MODELS = Path(__file__).resolve().parent.parent / "models"
MARGINAL_AXIS = (
    "marginal (eigenvalues on the imaginary axis, none to the right): the linearization does "
    "not decide the stability of the nonlinear model"
)
MARGINAL_ZERO = (
    "marginal (an eigenvalue 0, none to the right): the linearization does not decide the "
    "stability of the nonlinear model"
)
UNSTABLE = (
    "unstable (an eigenvalue has a positive real part: unstable also for the nonlinear model)"
)


def model(name: str):  # type: ignore[no-untyped-def]
    return build(os.fspath(MODELS / f"{name}.yaml"))


def p(name: str) -> sympy.Symbol:
    return symbols.parameter(name)


def q(name: str, order: int = 0) -> sympy.Symbol:
    return symbols.signal(name, order)


def same(ours: sympy.MatrixBase, theirs: sympy.MatrixBase) -> bool:
    return sympy.simplify(sympy.Matrix(ours) - sympy.Matrix(theirs)) == sympy.zeros(*ours.shape)


def test_cart_pendulum_upright_and_hanging() -> None:
    """Ogata (Modern Control Engineering, §3-5) and Åström & Murray (Example 2.1): upright,
    A has -m g/M and (M + m) g/(M l), B = [0, 1/M, 0, -1/(M l)]; here with cart friction b.
    The cart rests anywhere (x is in no equation at rest), so both have the eigenvalue 0."""
    M, m, l, b, g = (p(n) for n in ("M", "m", "l", "b", "g"))
    search = equilibria_search(model("cart_pendulum"))
    assert search.note == "" and search.periodic == (q("theta"),)
    upright, hanging = search.found
    assert upright.states == ((q("x"), None), (q("x", 1), 0), (q("theta"), 0), (q("theta", 1), 0))
    assert hanging.states == (
        (q("x"), None),
        (q("x", 1), 0),
        (q("theta"), sympy.pi),
        (q("theta", 1), 0),
    )
    textbook_a = sympy.Matrix(
        [
            [0, 1, 0, 0],
            [0, -b / M, -m * g / M, 0],
            [0, 0, 0, 1],
            [0, b / (M * l), (M + m) * g / (M * l), 0],
        ]
    )
    textbook_b = sympy.Matrix([0, 1 / M, 0, -1 / (M * l)])
    assert same(upright.linearization.matrices["A"], textbook_a)
    assert same(upright.linearization.matrices["B"], textbook_b)
    # Ogata's frictionless A exactly, b = 0
    assert same(
        upright.linearization.matrices["A"].xreplace({b: 0}),
        sympy.Matrix(
            [[0, 1, 0, 0], [0, 0, -m * g / M, 0], [0, 0, 0, 1], [0, 0, (M + m) * g / (M * l), 0]]
        ),
    )
    # hanging (cos θ = -1): gravity restores the bob, and the cart's push on it turns sign
    assert same(
        hanging.linearization.matrices["A"],
        sympy.Matrix(
            [
                [0, 1, 0, 0],
                [0, -b / M, -m * g / M, 0],
                [0, 0, 0, 1],
                [0, -b / (M * l), -(M + m) * g / (M * l), 0],
            ]
        ),
    )
    assert same(hanging.linearization.matrices["B"], sympy.Matrix([0, 1 / M, 0, 1 / (M * l)]))
    assert upright.stability == UNSTABLE
    assert hanging.stability == MARGINAL_ZERO


def test_cart_pendulum_cli_text(run) -> None:
    result = run("linearize", os.fspath(MODELS / "cart_pendulum.yaml"), "--equilibria", "--plain")
    assert result.exit_code == 0, result.stderr
    assert result.stdout == (
        "Equilibria for every input 0\n"
        "============================\n"
        f"1. x = any, x' = 0, θ = 0, θ' = 0: {UNSTABLE}\n"
        "   eigenvalues: 0, the roots of M l s^3 + l b s^2 - g (M + m) s - g b\n"
        "   A = [ 0  1        0                0 ]\n"
        "       [ 0  -b/M     -m g/M           0 ]\n"
        "       [ 0  0        0                1 ]\n"
        "       [ 0  b/(M l)  g (M + m)/(M l)  0 ]\n"
        "   B = [ 0        ]\n"
        "       [ 1/M      ]\n"
        "       [ 0        ]\n"
        "       [ -1/(M l) ]\n"
        f"2. x = any, x' = 0, θ = π, θ' = 0: {MARGINAL_ZERO}\n"
        "   eigenvalues: 0, the roots of M l s^3 + l b s^2 + g (M + m) s + g b\n"
        "   A = [ 0  1         0                 0 ]\n"
        "       [ 0  -b/M      -m g/M            0 ]\n"
        "       [ 0  0         0                 1 ]\n"
        "       [ 0  -b/(M l)  -g (M + m)/(M l)  0 ]\n"
        "   B = [ 0       ]\n"
        "       [ 1/M     ]\n"
        "       [ 0       ]\n"
        "       [ 1/(M l) ]\n"
        "(θ repeats every 2π: each equilibrium stands for its shifts by 2π n, n an integer)\n"
    )


def test_spring_pendulum() -> None:
    """k s = m g cos θ and m g (L0 + s) sin θ = 0: hanging, stretched by m g/k; above the
    pivot, compressed by m g/k; s = -L0 (the bob at the pivot) makes det M = 0: left out."""
    m, g, k, L0 = (p(n) for n in ("m", "g", "k", "L0"))
    search = equilibria_search(model("spring_pendulum"))
    hanging, above = search.found
    assert hanging.states == (
        (q("s"), g * m / k),
        (q("s", 1), 0),
        (q("theta"), 0),
        (q("theta", 1), 0),
    )
    assert above.states == (
        (q("s"), -g * m / k),
        (q("s", 1), 0),
        (q("theta"), sympy.pi),
        (q("theta", 1), 0),
    )
    length = L0 + m * g / k  # the spring's length at rest, hanging
    assert same(
        hanging.linearization.matrices["A"],
        sympy.Matrix([[0, 1, 0, 0], [-k / m, 0, 0, 0], [0, 0, 0, 1], [0, 0, -g / length, 0]]),
    )
    assert same(hanging.linearization.matrices["E"], sympy.Matrix([0, 0, 0, 1 / (m * length**2)]))
    assert hanging.stability == MARGINAL_AXIS  # no damping: ±j sqrt(k/m), ±j sqrt(g/length)
    assert same(
        above.linearization.matrices["A"],
        sympy.Matrix(
            [[0, 1, 0, 0], [-k / m, 0, 0, 0], [0, 0, 0, 1], [0, 0, g / (L0 - m * g / k), 0]]
        ),
    )
    assert above.stability == (
        "unknown (the sign of g m - L0 k decides it, and the parameters do not fix it)"
    )
    assert search.note == (
        "left out, no equilibrium: s = -L0: det M(q) = m^2 (s + L0)^2 is 0 there, so the state "
        "form is undefined"
    )


def spong(q1: sympy.Expr, q2: sympy.Expr) -> tuple[sympy.Matrix, sympy.Matrix]:
    """Spong, Hutchinson & Vidyasagar, Robot Modeling and Control, §7.4.2: M(q) and g(q)."""
    m1, m2, l1, lc1, lc2, I1, I2, g = (
        p(n) for n in ("m1", "m2", "l1", "lc1", "lc2", "I1", "I2", "g")
    )
    c2 = sympy.cos(q2)
    d11 = m1 * lc1**2 + m2 * (l1**2 + lc2**2 + 2 * l1 * lc2 * c2) + I1 + I2
    d12 = m2 * (lc2**2 + l1 * lc2 * c2) + I2
    d22 = m2 * lc2**2 + I2
    gravity = sympy.Matrix(
        [
            (m1 * lc1 + m2 * l1) * g * sympy.cos(q1) + m2 * lc2 * g * sympy.cos(q1 + q2),
            m2 * lc2 * g * sympy.cos(q1 + q2),
        ]
    )
    return sympy.Matrix([[d11, d12], [d12, d22]]), gravity


def test_two_link_arm() -> None:
    """cos q1 = 0 and cos(q1 + q2) = 0: four equilibria in a period; each A and B against
    Spong's M and g: A = [[0, I], [-M⁻¹ ∂g/∂q, 0]], B = [[0], [M⁻¹]] (in x1..x4 = q1, q1', q2,
    q2'). Hanging straight down is marginal (no joint friction), the other three unstable."""
    search = equilibria_search(model("two_link_arm"))
    half = sympy.pi / 2
    assert [(e.states[0][1], e.states[2][1]) for e in search.found] == [
        (-half, 0),
        (-half, sympy.pi),
        (half, 0),
        (half, sympy.pi),
    ]
    assert [e.stability for e in search.found] == [MARGINAL_AXIS, UNSTABLE, UNSTABLE, UNSTABLE]
    assert search.note == "" and search.periodic == (q("q1"), q("q2"))
    a, b = sympy.symbols("a b")
    for equilibrium in search.found:
        at = {a: equilibrium.states[0][1], b: equilibrium.states[2][1]}
        mass, gravity = spong(a, b)
        stiffness = gravity.jacobian([a, b]).xreplace(at)
        inverse = mass.xreplace(at).inv()
        x = -inverse * stiffness
        expected_a = sympy.Matrix(
            [
                [0, 1, 0, 0],
                [x[0, 0], 0, x[0, 1], 0],
                [0, 0, 0, 1],
                [x[1, 0], 0, x[1, 1], 0],
            ]
        )
        expected_b = sympy.Matrix([[0, 0], inverse.row(0), [0, 0], inverse.row(1)])
        assert same(equilibrium.linearization.matrices["A"], expected_a)
        assert same(equilibrium.linearization.matrices["B"], expected_b)


def test_no_complex_root_is_listed(run) -> None:
    """k1 q + k3 q^3 = 0 has q = ±j sqrt(k1/k3) besides 0; sin θ = 2 has no real root."""
    (found,) = equilibria(model("cubic_spring"))
    assert found.states == ((q("q"), 0), (q("q", 1), 0))
    result = run(
        "linearize", os.fspath(MODELS / "pendulum.yaml"), "--equilibrium", "u=2*m*g*l", "--plain"
    )
    assert result.stdout == (
        "Equilibria for u=2*m*g*l\n"
        "========================\n"
        "no equilibrium: f(x, u0) = 0 has no solution\n"
    )
    half = equilibria(model("pendulum"), ["u=m*g*l/2"])
    assert [e.states[0][1] for e in half] == [sympy.pi / 6, 5 * sympy.pi / 6]


def test_a_root_real_only_for_some_parameters_is_undecided() -> None:
    search = equilibria_search(model("pendulum"), ["u=b"])
    assert search.found == ()
    assert search.note == (
        "undecided: sin(θ) = b/(m g l) has the roots θ = asin(b/(m g l)) and "
        "θ = π - asin(b/(m g l)) only when b <= m g l, which these parameters leave open; "
        "listed are the equilibria solved in closed form and the obvious ones (no numeric search: b, l, m have no number); the "
        "list may be incomplete"
    )


def test_stability_decided_by_routh_hurwitz_and_numbers() -> None:
    s1, s2 = sympy.symbols("c d", positive=True)
    # (s + 1)(s^2 + s + 1) and s^3 + s^2 + s + 2 (Routh: 1*1 < 2, two roots right)
    assert stability(sympy.Matrix([[0, 1, 0], [0, 0, 1], [-1, -2, -2]])) == "asymptotically stable"
    assert stability(sympy.Matrix([[0, 1, 0], [0, 0, 1], [-2, -1, -1]])) == UNSTABLE
    assert stability(sympy.Matrix([[-s1, 0], [0, s2]])) == UNSTABLE
    assert stability(sympy.Matrix([[-s1, 1], [0, -s2]])) == "asymptotically stable"


def test_check_finds_the_arm_upright(run, tmp_path: Path) -> None:
    """An A linearized about q1 = π/2, q2 = 0 (straight up: cos q1 = 0, not an angle 0 or π) is
    found among the arm's equilibria; an answers file's `at:` names the point itself."""
    (upright,) = [
        e
        for e in equilibria(model("two_link_arm"))
        if e.states[0][1] == sympy.pi / 2 and e.states[2][1] == 0
    ]
    from modelgen.expr.printer import to_text

    a = upright.linearization.matrices["A"]
    text = (
        "[" + ", ".join("[" + ", ".join(to_text(v) for v in a.row(i)) + "]" for i in range(4)) + "]"
    )
    spec = os.fspath(MODELS / "two_link_arm.yaml")
    result = run("check", spec, "--plain", "--A", text)
    assert result.exit_code == 0, result.stdout
    assert "correct: the linearization at the equilibrium q1 = π/2, q2 = 0" in result.stdout
    answers = tmp_path / "answers.yaml"
    answers.write_text(f"linearized:\n  at: {{q1: pi/2}}\n  A: '{text}'\n", encoding="utf-8")
    result = run("check", spec, "--plain", "--answers", os.fspath(answers))
    assert result.exit_code == 0, result.stdout
    assert "correct (linearized at q1 = π/2, q1' = 0, q2 = 0, q2' = 0, τ1 = 0, τ2 = 0)" in (
        result.stdout
    )
    wrong = text.replace("[0, 1, 0, 0]", "[0, -1, 0, 0]", 1)
    result = run("check", spec, "--plain", "--A", wrong)
    assert result.exit_code == 1
    assert (
        "    - the model is nonlinear: compared with its linearization at the equilibrium "
        "q1 = π/2, q2 = 0 (the nearest of its 4 equilibria)"
    ) in result.stdout


SPRING_CART = """\
name: spring_cart_pendulum
description: "A pendulum hanging from a cart that a spring ties to a wall"
domain: mixed
parameters:
  M: {description: cart mass, unit: kg}
  m: {description: bob mass, unit: kg}
  k: {description: spring stiffness, unit: N/m}
  c: {description: hinge damping, unit: N*m*s/rad}
  l: {description: rod length, unit: m}
  g: {description: gravity, unit: m/s^2, value: 9.81}
inputs:
  F: {description: force on the cart, unit: N}
coordinates:
  x: {description: cart position from the spring's rest, positive: right, domain: translational}
  phi: {description: rod angle from the downward vertical, positive: counterclockwise, domain: rotational}
bodies:
  cart: {mass: M, position: [x, 0]}
  bob: {mass: m, position: ["x + l*sin(phi)", "-l*cos(phi)"]}
gravity: g
elements:
  - {type: spring, k: k, between: [x, ground]}
  - {type: rotational_damper, b: c, between: [phi, ground]}
  - {type: point_force, at: cart, value: F, direction: [1, 0]}
outputs:
  y: x
"""


def test_cart_pendulum_on_a_spring(tmp_path: Path) -> None:
    """k x = F and m g l sin φ = 0: the spring holds the cart at F/k. Hanging, the hinge's
    damping reaches every mode (Routh-Hurwitz on a quartic: stable); upright, unstable."""
    M, m, k, c, l, g = (p(n) for n in ("M", "m", "k", "c", "l", "g"))
    spec = tmp_path / "spring_cart.yaml"
    spec.write_text(SPRING_CART, encoding="utf-8")
    hanging, upright = equilibria(build(os.fspath(spec)), ["F=2"])
    assert hanging.states == ((q("x"), 2 / k), (q("x", 1), 0), (q("phi"), 0), (q("phi", 1), 0))
    assert upright.states[0] == (q("x"), 2 / k) and upright.states[2] == (q("phi"), sympy.pi)
    assert hanging.stability == "asymptotically stable"
    assert upright.stability == UNSTABLE
    assert same(
        hanging.linearization.matrices["A"],
        sympy.Matrix(
            [
                [0, 1, 0, 0],
                [-k / M, 0, m * g / M, c / (M * l)],
                [0, 0, 0, 1],
                [k / (M * l), 0, -g * (M + m) / (M * l), -c * (M + m) / (M * m * l**2)],
            ]
        ),
    )


def test_check_reads_a_flat_b_of_a_planar_model(run) -> None:
    result = run(
        "check", os.fspath(MODELS / "cart_pendulum.yaml"), "--plain", "--B", "[0, 1/M, 0, -1/(M*l)]"
    )
    assert result.exit_code == 0, result.stdout
    assert "  correct (read as a column): the linearization at the equilibrium θ = 0\n" in (
        result.stdout
    )
