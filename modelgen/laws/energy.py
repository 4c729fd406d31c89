"""The energies of a planar spec: kinetic T, potential V and Rayleigh dissipation D, assembled
from its bodies and elements, and its generalized forces Q as virtual work.

Everything is in plain symbols q, q', q'' (``expr.symbols.signal``); time enters through t and
time-varying parameters l(t). The kinetic energy of each body is built as the quadratic form
½ q'ᵀ M_b q' + b_bᵀ q' + T0_b of its velocity Jacobian, each entry simplified on its own
(sin² + cos² = 1 in a few terms), never the whole energy.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass, replace

import sympy

from modelgen.elements.base import MechanicalElement
from modelgen.elements.mechanical import Damper, Spring, Weight
from modelgen.elements.planar import EnergyLoad, Geometry, Pair, PlanarElement, Point
from modelgen.errors import SpecError
from modelgen.expr import symbols
from modelgen.expr.printer import to_display
from modelgen.laws.monomials import expanded_sum
from modelgen.laws.partial import partial
from modelgen.laws.tidy import tidy, tidy_expanded
from modelgen.spec.model import Body, Spec

HALF = sympy.Rational(1, 2)


@dataclass(frozen=True)
class EnergyTerm:
    """One contribution to T, V or D, or one generalized force, with what it comes from."""

    source: str  # "cart", "gravity on bob", "spring k (bob–ground)"
    value: sympy.Expr


@dataclass(frozen=True)
class Energies:
    """T, V, D and Q of a planar spec, term by term (the derivation's steps)."""

    coordinates: tuple[str, ...]
    kinetic: tuple[EnergyTerm, ...]
    potential: tuple[EnergyTerm, ...]
    dissipation: tuple[EnergyTerm, ...]
    forces: tuple[tuple[EnergyTerm, ...], ...]  # Q of each coordinate, by source
    mass_matrix: tuple[tuple[sympy.Expr, ...], ...]  # of T = ½ q'ᵀ M q' + bᵀ q' + T0
    linear: tuple[sympy.Expr, ...] = ()  # b: from explicit time and prescribed motion
    constant: sympy.Expr = sympy.S.Zero  # T0

    @property
    def T(self) -> sympy.Expr:
        return sympy.Add(*(term.value for term in self.kinetic))

    @property
    def V(self) -> sympy.Expr:
        return sympy.Add(*(term.value for term in self.potential))

    @property
    def D(self) -> sympy.Expr:
        return sympy.Add(*(term.value for term in self.dissipation))


class Motion:
    """Total time derivatives in the plain symbols: d/dt f = Σ ∂f/∂s s⁽ᵏ⁺¹⁾ + ∂f/∂t over the
    coordinates and signals s (their derivatives up to the ones present) and t."""

    def __init__(self, spec: Spec) -> None:
        names = [c.name for c in spec.coordinates]
        names += [s.name for s in (*spec.inputs, *spec.disturbances)]
        self.names = frozenset(names)
        self.coordinates = [symbols.signal(c.name) for c in spec.coordinates]
        self.velocities = [symbols.signal(c.name, 1) for c in spec.coordinates]

    def rate(self, expr: sympy.Expr, skip: frozenset[sympy.Symbol] = frozenset()) -> sympy.Expr:
        total = sympy.diff(expr, symbols.t) if expr.has(symbols.t) else sympy.S.Zero
        for symbol in sorted(expr.free_symbols, key=lambda s: s.name):
            if not isinstance(symbol, sympy.Symbol) or symbol in skip:
                continue
            base, order = symbols.split_derivative(symbol)
            if base in self.names and symbol != symbols.t:
                total += sympy.diff(expr, symbol) * symbols.signal(base, order + 1)
        return total

    def velocity_parts(self, expr: sympy.Expr) -> tuple[list[sympy.Expr], sympy.Expr]:
        """d/dt expr = Σ_i parts[i] q_i' + rest: its Jacobian in the coordinates, and the rest
        (the rate from t and from the signals: a prescribed motion)."""
        parts = [partial(expr, q) for q in self.coordinates]
        rest = self.rate(expr, skip=frozenset(self.coordinates))
        return parts, sympy.expand(rest)


Kinetic = tuple[tuple[tuple[sympy.Expr, ...], ...], tuple[sympy.Expr, ...], sympy.Expr]


def kinetic(body: Body, motion: Motion) -> tuple[Kinetic, sympy.Expr]:
    """((M_b, b_b, T0_b), T_b): the body's kinetic energy ½ m v² + ½ J ω² as the quadratic
    form ½ q'ᵀ M_b q' + b_bᵀ q' + T0_b (b and T0 from explicit time and prescribed motion)."""
    n = len(motion.coordinates)

    def rates(expr: sympy.Expr) -> list[sympy.Expr]:
        # d/dt expr = Σ_i rates[i] q_i' + rates[n]
        parts, rest = motion.velocity_parts(expr)
        return [*parts, rest]

    velocity = [rates(component) for component in body.position]
    spin = rates(body.angle) if body.inertia != 0 else None
    rows = [(body.mass, *v) for v in velocity]
    if spin is not None:
        rows.append((body.inertia, *spin))

    def entry(i: int, j: int) -> sympy.Expr:
        # m v_i·v_j + J ω_i ω_j, expanded
        return tidy_expanded(expanded_sum([(row[0], row[i + 1], row[j + 1]) for row in rows]))

    q_dot = motion.velocities
    matrix = [[sympy.S.Zero] * n for _ in range(n)]
    for i in range(n):
        for j in range(i, n):
            matrix[i][j] = matrix[j][i] = entry(i, j)
    linear = tuple(entry(i, n) for i in range(n))
    constant = HALF * entry(n, n)
    terms = [HALF * matrix[i][i] * q_dot[i] ** 2 for i in range(n)]
    terms += [matrix[i][j] * q_dot[i] * q_dot[j] for i in range(n) for j in range(i + 1, n)]
    terms += [linear[i] * q_dot[i] for i in range(n)]
    terms.append(constant)
    return (tuple(tuple(row) for row in matrix), linear, constant), sympy.Add(*terms)


def energies(spec: Spec) -> Energies:
    motion = Motion(spec)
    names = tuple(c.name for c in spec.coordinates)
    n = len(names)
    bodies = {body.name: body for body in spec.bodies}
    kinetic_terms, potential, dissipation = [], [], []
    total = [[sympy.S.Zero] * n for _ in range(n)]
    linear = [sympy.S.Zero] * n
    constant = sympy.S.Zero
    for body in spec.bodies:
        (matrix, own_linear, own_constant), energy = kinetic(body, motion)
        kinetic_terms.append(EnergyTerm(body.name, energy))
        for i in range(n):
            linear[i] += own_linear[i]
            for j in range(n):
                total[i][j] += matrix[i][j]
        constant += own_constant
    if spec.gravity is not None:
        down = spec.gravity.direction
        for body in spec.bodies:
            height = -(down[0] * body.position[0] + down[1] * body.position[1])
            energy = tidy(body.mass * spec.gravity.value * height)
            if energy != 0:
                potential.append(EnergyTerm(f"gravity on {body.name}", energy))

    def where(point: Point) -> Pair:
        if point.body:
            return bodies[point.body].position
        assert point.position is not None
        return point.position

    geometry = Geometry(where, lambda name: bodies[name].angle, motion.rate)
    forces: list[list[EnergyTerm]] = [[] for _ in names]
    for element in spec.elements:
        for load in map(_on_positive(spec), _element_loads(element, geometry)):
            if load.potential != 0:
                potential.append(EnergyTerm(load.label, load.potential))
            if load.dissipation != 0:
                dissipation.append(EnergyTerm(load.label, tidy(load.dissipation)))
            for index, q in enumerate(motion.coordinates):
                share = sympy.Add(*(amount * sympy.diff(where_, q) for amount, where_ in load.work))
                if share != 0:
                    forces[index].append(EnergyTerm(load.label, share))
    return Energies(
        names,
        tuple(kinetic_terms),
        tuple(potential),
        tuple(dissipation),
        tuple(tuple(f) for f in forces),
        tuple(tuple(row) for row in total),
        tuple(linear),
        constant,
    )


def _on_positive(spec: Spec) -> Callable[[EnergyLoad], EnergyLoad]:
    """A load with |r| = r and sgn(r) = 1 for each coordinate declared ``range: positive``
    (a distance from a pivot): a spring along r then stores ½ k (r - L0)^2, and its force is
    k (r - L0), not k r - k L0 sgn(r)."""
    mapping: dict[sympy.Basic, sympy.Expr] = {}
    for coordinate in spec.coordinates:
        if coordinate.range == "positive":
            q = symbols.signal(coordinate.name)
            mapping[sympy.Abs(q)] = q
            mapping[sympy.sign(q)] = sympy.S.One
    if not mapping:
        return lambda load: load

    def plain(load: EnergyLoad) -> EnergyLoad:
        return replace(
            load,
            potential=load.potential.xreplace(mapping),
            dissipation=load.dissipation.xreplace(mapping),
            work=tuple((a.xreplace(mapping), w.xreplace(mapping)) for a, w in load.work),
        )

    return plain


def _element_loads(element: object, geometry: Geometry) -> Sequence[EnergyLoad]:
    """A planar element's loads; a 1-D element acts on its coordinates directly: a linear
    spring stores ½ k δ², a linear damper dissipates ½ b δ'², anything else (a force, a
    torque, friction, a law) does virtual work along the coordinate it acts on."""
    if isinstance(element, PlanarElement):
        return element.loads(geometry)
    if isinstance(element, Weight):
        raise SpecError(
            "a weight element needs a 1-D body; in a spec with 'bodies' give 'gravity' "
            "instead (it acts on every body)",
            element.loc,
        )
    if isinstance(element, Spring) and element.k is not None:
        first, second = element.between
        stretch = first.position(0) - second.position(0)
        label = element.label or f"{element.type_name.replace('_', ' ')} {to_display(element.k)}"
        return (EnergyLoad(label, element.kind, potential=HALF * element.k * stretch**2),)
    if isinstance(element, Damper) and element.b is not None:
        first, second = element.between
        rate = first.position(1) - second.position(1)
        label = element.label or f"{element.type_name.replace('_', ' ')} {to_display(element.b)}"
        return (EnergyLoad(label, element.kind, dissipation=HALF * element.b * rate**2),)
    if isinstance(element, MechanicalElement):
        return tuple(
            EnergyLoad(force.label, force.element, work=((force.value, symbols.signal(force.on)),))
            for force in element.forces({})
        )
    raise SpecError(
        f"a {getattr(element, 'type_name', 'element')} cannot act in a planar spec: use "
        "bodies, gravity and mechanical or planar elements",
        getattr(element, "loc", None),
    )
