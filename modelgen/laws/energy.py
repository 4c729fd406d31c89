"""The energies of a planar spec: kinetic T, potential V and Rayleigh dissipation D, assembled
from its bodies and elements, and its generalized forces Q as virtual work.

Everything is in plain symbols q, q', q'' (``expr.symbols.signal``); time enters through t and
time-varying parameters l(t). The kinetic energy of each body is built as the quadratic form
½ q'ᵀ M_b q' + b_bᵀ q' + T0_b of its velocity Jacobian, each entry simplified on its own
(sin² + cos² = 1 in a few terms), never the whole energy.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import sympy

from modelgen.elements.base import MechanicalElement
from modelgen.elements.mechanical import Damper, Spring, Weight
from modelgen.elements.planar import EnergyLoad, Geometry, Pair, PlanarElement, Point
from modelgen.errors import SpecError
from modelgen.expr import symbols
from modelgen.expr.printer import to_display
from modelgen.laws import monomials
from modelgen.laws.partial import partial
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


def _tidy(expr: sympy.Expr) -> sympy.Expr:
    """One small energy coefficient simplified by two exact identities, paired term by term
    (trigsimp took 3.6 s of a 4-link chain): c sin(a)^2 + c cos(a)^2 = c, and
    c cos(a) cos(b) + c sin(a) sin(b) = c cos(a - b), c sin(a) cos(b) - c cos(a) sin(b) =
    c sin(a - b). l^2 m (sin² + cos²) -> l^2 m; m l1 l2 (cos θ1 cos θ2 + sin θ1 sin θ2) ->
    m l1 l2 cos(θ1 - θ2)."""
    expanded = monomials.expanded(expr)
    if not expanded.has(sympy.sin, sympy.cos):
        return expanded
    result = sympy.factor_terms(_paired(expanded))
    # What is left a polynomial (sin² + cos² gone): m (s + L0)^2, not m (s^2 + 2 L0 s + L0^2).
    return result if result.has(sympy.sin, sympy.cos) else sympy.factor(result)


def _trig_key(factors: list[sympy.Expr]) -> tuple[str, tuple[sympy.Expr, ...]] | None:
    """What pairs with what: ('cc', (a, b)) for cos(a) cos(b), ('ss', ...), ('sc', (a, b))
    for sin(a) cos(b), ('c2', (a,)) for cos(a)^2, ('s2', (a,))."""
    if len(factors) == 1 and factors[0].is_Pow and factors[0].exp == 2:
        base = factors[0].base
        return ("c2" if isinstance(base, sympy.cos) else "s2", (base.args[0],))
    if len(factors) != 2 or any(f.is_Pow for f in factors):
        return None
    first, second = factors
    if isinstance(first, sympy.cos) and isinstance(second, sympy.sin):
        first, second = second, first
    kinds = (type(first).__name__, type(second).__name__)
    a, b = first.args[0], second.args[0]
    if kinds == ("sin", "cos"):
        return ("sc", (a, b))
    ordered = tuple(sorted((a, b), key=sympy.default_sort_key))
    return ("cc" if kinds == ("cos", "cos") else "ss", ordered)


def _paired(expanded: sympy.Expr) -> sympy.Expr:
    groups: dict[tuple[str, tuple[sympy.Expr, ...]], list[sympy.Expr]] = {}
    rest: list[sympy.Expr] = []
    for term in sympy.Add.make_args(expanded):
        trig = [f for f in sympy.Mul.make_args(term) if f.has(sympy.sin, sympy.cos)]
        key = (
            _trig_key(trig)
            if all(
                isinstance(f, (sympy.sin, sympy.cos))
                or (f.is_Pow and isinstance(f.base, (sympy.sin, sympy.cos)))
                for f in trig
            )
            else None
        )
        if key is None:
            rest.append(term)
        else:
            coefficient = sympy.Mul(*(f for f in sympy.Mul.make_args(term) if f not in trig))
            groups.setdefault(key, []).append(coefficient)
    total = {key: sympy.Add(*parts) for key, parts in groups.items()}
    out = list(rest)
    done: set[tuple[str, tuple[sympy.Expr, ...]]] = set()
    for key, c in total.items():
        if key in done:
            continue
        kind, angles = key
        partner = {
            "c2": ("s2", angles),
            "s2": ("c2", angles),
            "cc": ("ss", angles),
            "ss": ("cc", angles),
            "sc": ("sc", angles[::-1]),
        }[kind]
        other = total.get(partner)
        done.add(key)
        if other is not None and partner not in done:
            if kind in ("c2", "s2") and other == c:
                out.append(c)
                done.add(partner)
                continue
            if kind in ("cc", "ss") and other == c:
                out.append(c * sympy.cos(angles[0] - angles[1]))
                done.add(partner)
                continue
            if kind == "sc" and other == -c:
                out.append(c * sympy.sin(angles[0] - angles[1]))
                done.add(partner)
                continue
        out.append(c * _trig_value(key))
    return sympy.Add(*out)


def _trig_value(key: tuple[str, tuple[sympy.Expr, ...]]) -> sympy.Expr:
    kind, angles = key
    if kind == "c2":
        return sympy.cos(angles[0]) ** 2
    if kind == "s2":
        return sympy.sin(angles[0]) ** 2
    if kind == "cc":
        return sympy.cos(angles[0]) * sympy.cos(angles[1])
    if kind == "ss":
        return sympy.sin(angles[0]) * sympy.sin(angles[1])
    return sympy.sin(angles[0]) * sympy.cos(angles[1])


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

    def entry(i: int, j: int) -> sympy.Expr:
        value = body.mass * sympy.Add(*(v[i] * v[j] for v in velocity))
        if spin is not None:
            value += body.inertia * spin[i] * spin[j]
        return _tidy(value)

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
            energy = _tidy(body.mass * spec.gravity.value * height)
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
        for load in _element_loads(element, geometry):
            if load.potential != 0:
                potential.append(EnergyTerm(load.label, load.potential))
            if load.dissipation != 0:
                dissipation.append(EnergyTerm(load.label, _tidy(load.dissipation)))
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
