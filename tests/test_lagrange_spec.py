"""The planar spec form: located errors for every bad field, the law picked by the form, and
the energy method's pieces (a spring between points, a force along a direction, time)."""

from __future__ import annotations

import sympy

from modelgen.expr import symbols
from modelgen.laws import derive
from modelgen.spec.load import load_spec

BASE = """name: t
parameters: {m: mass, l: length, g: {value: 9.81}, k: stiffness, L0: free length}
inputs: {F: force}
coordinates:
  x: {description: cart}
  theta: {description: angle}
"""


def errors(run, write_spec, text: str) -> list[str]:  # type: ignore[no-untyped-def]
    path = write_spec(BASE + text)
    result = run("derive", path, "--plain")
    assert result.exit_code == 2
    return [line.replace(path, "spec.yaml") for line in result.stderr.splitlines()]


def test_error_bad_bodies(run, write_spec) -> None:
    text = """bodies:
  cart: {mass: m, position: [x]}
  bob: {mass: m, position: ["x + l*sinn(theta)", "0"]}
  rod: {mass: m, inertia: m*l^2, position: [x, 0]}
  fixed: {mass: m, position: [0, 0]}
  heavy: {mass: -m, position: [x, 0]}
  spare: {mass: m, position: [x, 0], colour: red}
gravity: {value: g, direction: [1, 1]}
"""
    assert errors(run, write_spec, text) == [
        "spec.yaml:8:29: error: the position of 'cart' must be a list of two expressions [x, y]",
        "spec.yaml:9:36: error: unknown function 'sinn'; did you mean 'sin'?",
        "spec.yaml:10:8: error: body 'rod' has an inertia but no 'angle': give the angle it "
        "turns through (an expression of the coordinates), or leave the inertia out",
        "spec.yaml:11:30: error: body 'fixed' does not move with any coordinate (x, theta): "
        "write its position or angle in the coordinates, or leave the body out",
        "spec.yaml:12:17: error: the mass of 'heavy' is -m; it must be positive",
        "spec.yaml:13:38: error: unknown field 'colour' in body 'spare'; known fields: "
        "description, mass, inertia, position, angle",
        "spec.yaml:14:32: error: the direction of gravity must be a unit vector, such as [0, -1]",
    ]


def test_error_bad_planar_elements(run, write_spec) -> None:
    text = """bodies:
  cart: {mass: m, position: [x, 0]}
  bob: {mass: m, position: ["x + l*sin(theta)", "-l*cos(theta)"]}
elements:
  - {type: point_force, at: kart, value: F, direction: [2, 0]}
  - {type: point_spring, between: [bob, bob], k: k}
  - {type: body_torque, on: x, value: F}
  - {type: point_damper, between: [bob], b: k}
"""
    assert errors(run, write_spec, text) == [
        "spec.yaml:11:29: error: 'at' of a point_force: unknown body 'kart'; did you mean 'cart'?",
        "spec.yaml:11:56: error: 'direction' of a point_force must be a unit vector, such as [1, 0]",
        "spec.yaml:12:35: error: 'between' of a point_spring: both ends are the same point",
        "spec.yaml:13:29: error: 'on' of a body_torque: 'x' is a coordinate, not a body",
        "spec.yaml:14:35: error: 'between' of a point_damper must be a list of two points, "
        "such as [bob, ground]",
    ]


def test_error_one_dimensional_pieces_in_a_planar_spec(run, write_spec) -> None:
    text = """bodies:
  bob: {mass: m, position: ["x + l*sin(theta)", "-l*cos(theta)"]}
elements:
  - {type: weight, on: x, g: g, mass: m}
"""
    assert errors(run, write_spec, text) == [
        "spec.yaml:10:5: error: a weight element needs a 1-D body; in a spec with 'bodies' "
        "give 'gravity' instead (it acts on every body)",
    ]


def test_error_gravity_without_bodies(run, write_spec) -> None:
    text = "gravity: g\nelements:\n  - {type: force, on: x, value: F}\n"
    assert errors(run, write_spec, text) == [
        "spec.yaml:7:10: error: 'gravity' belongs to a planar spec (one with 'bodies'); in a "
        "1-D spec use a weight element",
    ]


def test_error_bodies_and_equations(run, write_spec) -> None:
    text = """bodies:
  bob: {mass: m, position: ["l*sin(theta)", "x"]}
equations: ["x'' = F", "theta'' = 0"]
"""
    assert errors(run, write_spec, text) == [
        "spec.yaml:9:12: error: give either bodies or equations, not both",
    ]


def test_error_planar_element_needs_bodies(run, write_spec) -> None:
    text = "elements:\n  - {type: point_force, at: cart, value: F, direction: [1, 0]}\n"
    assert errors(run, write_spec, text) == [
        "spec.yaml:8:29: error: 'at' of a point_force: unknown body 'cart' (declare it under "
        "'bodies')",
    ]


def equations(write_spec, text: str) -> list[sympy.Expr]:  # type: ignore[no-untyped-def]
    return list(derive(load_spec(write_spec(BASE + text))).residuals)


def q(name: str, order: int = 0) -> sympy.Symbol:
    return symbols.signal(name, order)


def test_spring_between_points_with_a_free_length(write_spec) -> None:
    """A bob on a spring of free length L0 to the origin, in polar coordinates x (radius)
    and theta: the spring's potential ½ k (x - L0)^2 (the distance is sqrt(x^2) = x > 0)."""
    text = """bodies:
  bob: {mass: m, position: ["x*sin(theta)", "-x*cos(theta)"]}
elements:
  - {type: point_spring, between: [bob, ground], k: k, length: L0}
"""
    m, k, L0 = (symbols.parameter(n) for n in ("m", "k", "L0"))
    first, second = equations(write_spec, text)
    x, theta = q("x"), q("theta")
    # sqrt(x^2) stays |x|: the radius x is not declared positive, and modelgen does not assume it.
    expected = m * q("x", 2) - m * x * q("theta", 1) ** 2 + k * (sympy.Abs(x) - L0) * sympy.sign(x)
    assert sympy.simplify(first - expected) == 0
    assert (
        sympy.expand(second - (m * x**2 * q("theta", 2) + 2 * m * x * q("x", 1) * q("theta", 1)))
        == 0
    )
    assert theta not in second.free_symbols


def test_force_along_a_turning_direction(write_spec) -> None:
    """A thrust F along the rod of a pendulum does no work on the angle, all on the cart."""
    text = """bodies:
  cart: {mass: m, position: [x, 0]}
  bob: {mass: m, position: ["x + l*sin(theta)", "-l*cos(theta)"]}
elements:
  - {type: point_force, at: bob, value: F, direction: ["sin(theta)", "-cos(theta)"]}
"""
    F = q("F")
    first, second = equations(write_spec, text)
    assert F * sympy.sin(q("theta")) in sympy.Add.make_args(-first)
    assert not second.has(F)


POLAR = """name: polar
parameters: {m: mass}
inputs: {F: radial force, tau: torque}
coordinates:
  r: radius
  theta: angle
equations:
  - "m*r'' - m*r*theta'^2 = F"
  - "m*r^2*theta'' + 2*m*r*r'*theta' = tau"
"""


def test_given_equations_with_a_coefficient_depending_on_the_state(run, write_spec) -> None:
    """The general path of the state form: m r^2 θ'' is divided by m x1^2, and the output says
    where that holds."""
    result = run("state", write_spec(POLAR), "--plain")
    assert result.exit_code == 0, result.output
    lines = result.stdout.splitlines()
    assert (
        "r'', θ'' solved from their coefficient matrix M(x) = [m, 0; 0, m x1^2]: "
        "det M(x) = m^2 x1^2, M(x) is inverted where det M(x) ≠ 0"
    ) in lines
    assert "    x4' = (τ/x1^2)/m - 2 (x2 x4/x1)" in lines
    assert "    x2' = x1 x4^2 + F/m" in lines


def test_bodies_and_gravity_need_no_elements(run, write_spec) -> None:
    # A bead on a wire turned at the rate w: the bodies and gravity are all its physics; the
    # spec was refused with "the spec has neither elements nor equations".
    path = write_spec(
        """name: bead_wire
parameters: {m: mass, g: gravity, w: rate}
coordinates:
  r: {description: distance along the wire, domain: translational}
bodies:
  bead: {mass: m, position: ["r*cos(w*t)", "r*sin(w*t)"]}
gravity: g
"""
    )
    result = run("derive", path, "--plain")
    assert result.exit_code == 0, result.stderr
    assert "    m r'' - m w^2 r = -m g sin(w t)\n" in result.stdout


RADIAL = """\
name: radial_spring_pendulum
parameters:
  m: {description: bob mass, unit: kg}
  k: {description: stiffness, unit: N/m}
  L0: {description: free length, unit: m}
  g: {description: gravity, unit: m/s^2}
coordinates:
  r: {description: spring length, domain: translational}
  theta: {description: angle from the downward vertical, domain: rotational}
bodies:
  bob: {mass: m, position: ["r*sin(theta)", "-r*cos(theta)"]}
gravity: g
elements:
  - {type: point_spring, k: k, between: [bob, ground], length: L0}
"""


def test_point_spring_from_the_pivot_reads_k_r(tmp_path) -> None:  # type: ignore[no-untyped-def]
    # The spring's length is |r|, its slope k (|r| - L0) sgn(r): abs(r) sgn(r) is r, and the
    # free length keeps its sgn(r) (the spring's direction flips through the pivot).
    path = tmp_path / "radial.yaml"
    path.write_text(RADIAL)
    residuals = derive(load_spec(str(path))).residuals
    m, k, L0, g = (symbols.parameter(n) for n in ("m", "k", "L0", "g"))
    r, th = symbols.signal("r"), symbols.signal("theta")
    r2, th1 = symbols.signal("r", 2), symbols.signal("theta", 1)
    expected = m * r2 - m * r * th1**2 + k * r - k * L0 * sympy.sign(r) - m * g * sympy.cos(th)
    assert sympy.expand(residuals[0] - expected) == 0
