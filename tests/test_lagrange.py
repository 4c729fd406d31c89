"""Planar specs by Lagrange's equations, against sympy.physics.mechanics on the same systems
(LagrangesMethod, in the tests only) and against the textbook's inverted pendulum (Ogata)."""

from __future__ import annotations

import pathlib

import pytest
import sympy

from modelgen.analysis.linearize import linearize
from modelgen.analysis.model import analyse
from modelgen.expr import symbols
from modelgen.laws import derive
from modelgen.spec.load import load_spec

mechanics = pytest.importorskip("sympy.physics.mechanics")
MODELS = pathlib.Path(__file__).resolve().parent.parent / "models"


def model_of(name: str):  # type: ignore[no-untyped-def]
    return analyse(derive(load_spec(str(MODELS / f"{name}.yaml"))))


def p(name: str) -> sympy.Symbol:
    return symbols.parameter(name)


def peer_equations(coordinates, bodies, potential, forces, dissipation=0):  # type: ignore[no-untyped-def]
    """LagrangesMethod on point masses / rigid bodies given by position functions.

    ``bodies``: (mass, inertia, (x, y), angle) in the dynamicsymbols ``coordinates``;
    ``forces``: generalized forces as expressions; returns the residuals d/dt ∂L/∂q' - ∂L/∂q
    + ∂D/∂q' - Q in modelgen's plain symbols.
    """
    t = mechanics.dynamicsymbols._t
    frame = mechanics.ReferenceFrame("N")
    origin = mechanics.Point("O")
    origin.set_vel(frame, 0)
    particles = []
    for index, (mass, inertia, (x, y), angle) in enumerate(bodies):
        point = origin.locatenew(f"P{index}", x * frame.x + y * frame.y)
        point.set_vel(frame, point.pos_from(origin).dt(frame))
        if inertia == 0:
            particles.append(mechanics.Particle(f"B{index}", point, mass))
        else:
            body_frame = frame.orientnew(f"F{index}", "Axis", (angle, frame.z))
            body_frame.set_ang_vel(frame, sympy.diff(angle, t) * frame.z)
            central = mechanics.inertia(body_frame, 0, 0, inertia)
            particles.append(
                mechanics.RigidBody(f"B{index}", point, body_frame, mass, (central, point))
            )
    lagrangian = mechanics.Lagrangian(frame, *particles) - potential
    method = mechanics.LagrangesMethod(lagrangian, coordinates)
    equations = method.form_lagranges_equations()
    speeds = [sympy.diff(q, t) for q in coordinates]
    extra = sympy.Matrix([sympy.diff(dissipation, v) - force for v, force in zip(speeds, forces)])
    residuals = equations + extra
    plain = {}
    for q in coordinates:
        name = q.func.__name__
        plain[sympy.diff(q, t, 2)] = symbols.signal(name, 2)
        plain[sympy.diff(q, t)] = symbols.signal(name, 1)
        plain[q] = symbols.signal(name)
    return [sympy.expand(r.subs(plain)) for r in residuals]


def canonical_trig(expr: sympy.Expr) -> sympy.Expr:
    """One canonical form: sines and cosines of single angles (expand_trig), each sin^2
    reduced to 1 - cos^2, expanded."""
    expr = sympy.expand(sympy.expand_trig(expr))
    angles = sorted({f.args[0] for f in expr.atoms(sympy.sin, sympy.cos)}, key=str)
    for angle in angles:
        s, c = sympy.Dummy("s"), sympy.Dummy("c")
        polynomial = expr.xreplace({sympy.sin(angle): s, sympy.cos(angle): c})
        _, remainder = sympy.reduced(sympy.expand(polynomial), [s**2 + c**2 - 1], s, c)
        expr = sympy.expand(remainder.xreplace({s: sympy.sin(angle), c: sympy.cos(angle)}))
    return expr


def assert_same(ours, theirs) -> None:  # type: ignore[no-untyped-def]
    for mine, peer in zip(ours, theirs):
        assert canonical_trig(mine - peer) == 0, (mine, peer)


VALUES = {
    "M": 1.3,
    "m": 0.4,
    "l": 0.7,
    "b": 0.2,
    "g": 9.81,
    "m1": 0.9,
    "m2": 0.6,
    "l1": 1.1,
    "l2": 0.8,
    "k": 30.0,
    "L0": 0.5,
    "R": 0.05,
    "J_b": 0.0002,
    "m_beam": 0.3,
    "J": 0.02,
}


def assert_same_linearization(model, theirs, point) -> None:  # type: ignore[no-untyped-def]
    """Linearize the peer's equations (solved for q'' by sympy) at ``point`` and compare A, B
    with modelgen's, numerically at VALUES."""
    names = model.derivation.unknowns
    accelerations = [symbols.signal(n, 2) for n in names]
    values = {p(n): v for n, v in VALUES.items()}
    numeric = sympy.Matrix([r.xreplace(values) for r in theirs])
    mass = numeric.jacobian(accelerations)
    rest = numeric.xreplace(dict.fromkeys(accelerations, 0))
    solution = mass.LUsolve(-rest)
    solved = dict(zip(accelerations, solution))
    meanings = [s.meaning for s in model.state_space.states]
    f = []
    for meaning in meanings:
        base, order = symbols.split_derivative(meaning)
        f.append(symbols.signal(base, 1) if order == 0 else solved[symbols.signal(base, 2)])
    inputs = list(model.state_space.inputs)
    given = {symbols.signal(k): v for k, v in point.items()}
    at = {meaning: given.get(meaning, 0) for meaning in meanings}
    at.update(dict.fromkeys([*inputs, *model.state_space.disturbances], 0))
    peer_A = sympy.Matrix(f).jacobian(meanings).xreplace(at).xreplace(values)
    peer_B = (
        sympy.Matrix(f).jacobian(inputs).xreplace(at).xreplace(values)
        if inputs
        else sympy.zeros(len(f), 0)
    )
    linear = linearize(model, [f"{k}={v}" for k, v in point.items()])
    ours_A = linear.matrices["A"].xreplace(values)
    ours_B = linear.matrices["B"].xreplace(values)
    assert float((peer_A - ours_A).norm()) < 1e-9
    if inputs:
        assert float((peer_B - ours_B).norm()) < 1e-9


def test_cart_pendulum_equals_lagranges_method() -> None:
    x, theta = mechanics.dynamicsymbols("x theta")
    M, m, l, b, g = (p(n) for n in ("M", "m", "l", "b", "g"))
    F = symbols.signal("F")
    t = mechanics.dynamicsymbols._t
    theirs = peer_equations(
        [x, theta],
        [(M, 0, (x, 0), 0), (m, 0, (x + l * sympy.sin(theta), l * sympy.cos(theta)), 0)],
        m * g * l * sympy.cos(theta),
        [F, 0],
        dissipation=b * sympy.diff(x, t) ** 2 / 2,
    )
    model = model_of("cart_pendulum")
    assert_same(model.derivation.residuals, theirs)
    assert_same_linearization(model, theirs, {"theta": 0})
    assert_same_linearization(model, theirs, {"theta": sympy.pi})


def test_cart_pendulum_canonical_form_is_the_textbook_one() -> None:
    from modelgen.render.equations import ModelPrinter

    model = model_of("cart_pendulum")
    show = ModelPrinter(model, display=True)
    assert [" = ".join(show.ode(ode)) for ode in model.odes] == [
        "(M + m) x'' + m l cos(θ) θ'' + b x' - m l sin(θ) θ'^2 = F",
        "m l^2 θ'' + m l cos(θ) x'' - m g l sin(θ) = 0",
    ]


def test_cart_pendulum_upright_linearization_is_ogatas() -> None:
    """Ogata, Modern Control Engineering, the inverted pendulum on a cart (no friction):
    with x = [x, x', θ, θ'], A has -m g/M and (M + m) g/(M l), B = [0, 1/M, 0, -1/(M l)]."""
    M, m, l, b, g = (p(n) for n in ("M", "m", "l", "b", "g"))
    linear = linearize(model_of("cart_pendulum"))
    A = linear.matrices["A"].xreplace({b: 0})
    B = linear.matrices["B"]
    assert sympy.simplify(
        A
        - sympy.Matrix(
            [[0, 1, 0, 0], [0, 0, -m * g / M, 0], [0, 0, 0, 1], [0, 0, (M + m) * g / (M * l), 0]]
        )
    ) == sympy.zeros(4, 4)
    assert sympy.simplify(B - sympy.Matrix([0, 1 / M, 0, -1 / (M * l)])) == sympy.zeros(4, 1)
    assert linear.equilibrium


def test_crane_equals_lagranges_method() -> None:
    x, theta = mechanics.dynamicsymbols("x theta")
    M, m, l, b, g = (p(n) for n in ("M", "m", "l", "b", "g"))
    t = mechanics.dynamicsymbols._t
    theirs = peer_equations(
        [x, theta],
        [(M, 0, (x, 0), 0), (m, 0, (x + l * sympy.sin(theta), -l * sympy.cos(theta)), 0)],
        -m * g * l * sympy.cos(theta),
        [symbols.signal("F"), 0],
        dissipation=b * sympy.diff(x, t) ** 2 / 2,
    )
    model = model_of("crane")
    assert_same(model.derivation.residuals, theirs)
    assert_same_linearization(model, theirs, {"theta": 0})


def test_double_pendulum_equals_lagranges_method() -> None:
    q1, q2 = mechanics.dynamicsymbols("theta1 theta2")
    m1, m2, l1, l2, g = (p(n) for n in ("m1", "m2", "l1", "l2", "g"))
    y1, y2 = -l1 * sympy.cos(q1), -l1 * sympy.cos(q1) - l2 * sympy.cos(q2)
    theirs = peer_equations(
        [q1, q2],
        [
            (m1, 0, (l1 * sympy.sin(q1), y1), 0),
            (m2, 0, (l1 * sympy.sin(q1) + l2 * sympy.sin(q2), y2), 0),
        ],
        m1 * g * y1 + m2 * g * y2,
        [symbols.signal("u"), 0],
    )
    model = model_of("double_pendulum")
    assert_same(model.derivation.residuals, theirs)
    assert_same_linearization(model, theirs, {"theta1": 0, "theta2": 0})
    assert_same_linearization(model, theirs, {"theta1": sympy.pi, "theta2": sympy.pi})


def test_spring_pendulum_equals_lagranges_method() -> None:
    s, theta = mechanics.dynamicsymbols("s theta")
    m, g, k, L0 = (p(n) for n in ("m", "g", "k", "L0"))
    y = -(L0 + s) * sympy.cos(theta)
    theirs = peer_equations(
        [s, theta],
        [(m, 0, ((L0 + s) * sympy.sin(theta), y), 0)],
        m * g * y + k * s**2 / 2,
        [0, symbols.signal("d")],
    )
    model = model_of("spring_pendulum")
    assert_same(model.derivation.residuals, theirs)
    # the equilibrium: the spring stretched by m g/k, hanging straight down
    assert_same_linearization(model, theirs, {"s": 0.4 * 9.81 / 30.0})


def test_ball_beam_equals_lagranges_method() -> None:
    r, alpha = mechanics.dynamicsymbols("r alpha")
    m, g, R, J_b, m_beam, J = (p(n) for n in ("m", "g", "R", "J_b", "m_beam", "J"))
    theirs = peer_equations(
        [r, alpha],
        [
            (m_beam, J, (0, 0), alpha),
            (m, J_b, (r * sympy.cos(alpha), r * sympy.sin(alpha)), alpha - r / R),
        ],
        m * g * r * sympy.sin(alpha),
        [0, symbols.signal("tau")],
    )
    model = model_of("ball_beam")
    assert_same(model.derivation.residuals, theirs)
    assert_same_linearization(model, theirs, {})


def test_reeled_pendulum_equals_lagranges_method() -> None:
    """A cable of length l(t): the peer's equations have the 2 m l l' θ' term too."""
    theta = mechanics.dynamicsymbols("theta")
    m, g, b = (p(n) for n in ("m", "g", "b"))
    length = symbols.varying_parameter("l")
    t = mechanics.dynamicsymbols._t  # the peer's own time symbol, not modelgen's t
    cable = sympy.Function("l", positive=True)(t)
    theirs = peer_equations(
        [theta],
        [(m, 0, (cable * sympy.sin(theta), -cable * sympy.cos(theta)), 0)],
        -m * g * cable * sympy.cos(theta),
        [symbols.signal("u")],
        dissipation=b * sympy.diff(theta, t) ** 2 / 2,
    )
    to_ours = {sympy.diff(cable, t): sympy.diff(length, symbols.t), cable: length}
    theirs = [r.xreplace(to_ours) for r in theirs]
    (residual,) = model_of("reeled_pendulum").derivation.residuals
    assert_same([residual], theirs)
    rate = sympy.diff(length, symbols.t)
    assert 2 * m * length * rate * symbols.signal("theta", 1) in sympy.Add.make_args(residual)


BALANCE = """name: balance_system
parameters: {M: cart, m: pendulum, J: inertia, l: length, c: cart friction, gamma: pivot friction, g: gravity}
inputs: {F: force}
coordinates:
  p: {domain: translational}
  theta: {domain: rotational}
bodies:
  cart: {mass: M, position: [p, 0]}
  pendulum: {mass: m, inertia: J, position: ["p - l*sin(theta)", "l*cos(theta)"], angle: theta}
gravity: g
elements:
  - {type: damper, b: c, between: [p, ground]}
  - {type: rotational_damper, b: gamma, between: [theta, ground]}
  - {type: force, on: p, value: F}
"""


def test_balance_system_is_astrom_and_murrays(tmp_path) -> None:  # type: ignore[no-untyped-def]
    """Åström & Murray, Feedback Systems, Example 2.1 (Eqs. 2.9, and its linearization at
    the upright with μ = M_t J_t - m^2 l^2, M_t = M + m, J_t = J + m l^2)."""
    path = tmp_path / "balance.yaml"
    path.write_text(BALANCE)
    model = analyse(derive(load_spec(str(path))))
    M, m, J, l, c, gamma, g = (p(n) for n in ("M", "m", "J", "l", "c", "gamma", "g"))
    pp, th = symbols.signal("p"), symbols.signal("theta")
    d1 = symbols.signal
    expected = [
        (M + m) * d1("p", 2)
        - m * l * sympy.cos(th) * d1("theta", 2)
        + c * d1("p", 1)
        + m * l * sympy.sin(th) * d1("theta", 1) ** 2
        - symbols.signal("F"),
        (J + m * l**2) * d1("theta", 2)
        - m * l * sympy.cos(th) * d1("p", 2)
        + gamma * d1("theta", 1)
        - m * g * l * sympy.sin(th),
    ]
    assert_same(model.derivation.residuals, expected)
    assert pp not in model.derivation.residuals[0].free_symbols
    mu = (M + m) * (J + m * l**2) - m**2 * l**2
    A = sympy.Matrix(
        [
            [0, 1, 0, 0],
            [0, -c * (J + m * l**2) / mu, m**2 * l**2 * g / mu, -gamma * l * m / mu],
            [0, 0, 0, 1],
            [0, -c * l * m / mu, (M + m) * m * g * l / mu, -gamma * (M + m) / mu],
        ]
    )
    B = sympy.Matrix([0, (J + m * l**2) / mu, 0, l * m / mu])
    linear = linearize(model)
    assert sympy.simplify(linear.matrices["A"] - A) == sympy.zeros(4, 4)
    assert sympy.simplify(linear.matrices["B"] - B) == sympy.zeros(4, 1)
