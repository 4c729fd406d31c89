"""Lagrange's equations for a planar spec: d/dt(∂L/∂q') - ∂L/∂q + ∂D/∂q' = Q for each coordinate,
with L = T - V, and the mass-matrix form M(q) q'' + c(q, q') + g(q) = B u they gather into."""

from __future__ import annotations

import sympy

from modelgen.errors import SpecError
from modelgen.expr import symbols
from modelgen.expr.printer import to_display
from modelgen.laws.derivation import Derivation
from modelgen.laws.energy import HALF, Energies, Motion, energies
from modelgen.laws.energy_steps import LagrangeEquation, LagrangeSteps, MassMatrixForm
from modelgen.laws.monomials import expanded, expanded_sum
from modelgen.laws.partial import partial
from modelgen.spec.model import Spec

LAW = "Lagrange's equations"


def lagrange(spec: Spec) -> Derivation:
    if not spec.coordinates:
        raise SpecError("a spec with 'bodies' needs its generalized coordinates", None)
    found = energies(spec)
    motion = Motion(spec)
    V, D = found.V, found.D
    mass = found.mass_matrix
    rates = [symbols.signal(c.name, 1) for c in spec.coordinates]
    accelerations = [symbols.signal(c.name, 2) for c in spec.coordinates]
    positions = [symbols.signal(c.name) for c in spec.coordinates]
    n = len(positions)
    # T = ½ q'ᵀ M(q, t) q' + b(q, t)ᵀ q' + T0(q, t): its derivatives term by term from M, b and
    # T0, each entry small, never the whole energy.
    skip = frozenset(positions)
    # ∂M_jk/∂q_i once for every entry (M is symmetric: j <= k, mirrored), shared by d/dt M
    # and by ∂T/∂q, and the rate of M_jk from explicit time.
    slopes: list[list[dict[int, sympy.Expr]]] = [[{} for _ in range(n)] for _ in range(n)]
    own_rate = [[sympy.S.Zero] * n for _ in range(n)]
    for j in range(n):
        for k in range(j, n):
            entry = mass[j][k]
            used = entry.free_symbols
            slope = {i: partial(entry, q) for i, q in enumerate(positions) if q in used}
            slopes[j][k] = slopes[k][j] = slope
            own_rate[j][k] = own_rate[k][j] = motion.rate(entry, skip)
    equations = []
    residuals = []
    for index, coordinate in enumerate(spec.coordinates):
        q, q_dot = positions[index], rates[index]
        # d/dt ∂T/∂q' = Σ_j M_ij q_j'' + Σ_jk ∂M_ij/∂q_k q_k' q_j' + (∂M_ij/∂t) q_j' + d/dt b_i
        momentum_rate = expanded_sum(
            [
                *((mass[index][j], accelerations[j]) for j in range(n)),
                *(
                    (value, rates[k], rates[j])
                    for j in range(n)
                    for k, value in slopes[index][j].items()
                ),
                *((own_rate[index][j], rates[j]) for j in range(n)),
                (motion.rate(found.linear[index]),),
            ]
        )
        # ∂T/∂q = ½ Σ_jk ∂M_jk/∂q q_j' q_k' (each pair j < k twice: once without the ½)
        # + Σ_j ∂b_j/∂q q_j' + ∂T0/∂q
        kinetic_slope = expanded_sum(
            [
                *(
                    (HALF if j == k else sympy.S.One, slopes[j][k][index], rates[j], rates[k])
                    for j in range(n)
                    for k in range(j, n)
                    if index in slopes[j][k]
                ),
                *((partial(found.linear[j], q), rates[j]) for j in range(n)),
                (partial(found.constant, q),),
            ]
        )
        equation = LagrangeEquation(
            coordinate.name,
            momentum_rate,
            kinetic_slope,
            _signed(expanded(partial(V, q))),
            expanded(partial(D, q_dot)),
            expanded(sympy.Add(*(term.value for term in found.forces[index]))),
        )
        equations.append(equation)
        residual = (
            equation.momentum_rate
            - equation.kinetic_slope
            + equation.potential_slope
            + equation.dissipation_slope
            - equation.force
        )
        residuals.append(residual)  # a sum of expanded sums: already expanded
    for coordinate, residual in zip(spec.coordinates, residuals):
        if residual == 0:
            raise SpecError(
                f"coordinate '{coordinate.name}' has no equation: no body moves with it "
                "and no element acts on it",
                coordinate.loc,
            )
    steps = LagrangeSteps(found, tuple(equations), mass_matrix_form(spec, found, residuals))
    return Derivation(
        spec,
        LAW,
        tuple(c.name for c in spec.coordinates),
        tuple(residuals),
        outputs=tuple((o.name, o.expr) for o in spec.outputs),
        energy=steps,
        conventions={
            c.name: f"never negative (range: positive), so |{shown}| = {shown}"
            for c in spec.coordinates
            if c.range == "positive"
            for shown in (to_display(symbols.signal(c.name)),)
        },
    )


def mass_matrix_form(spec: Spec, found: Energies, residuals: list[sympy.Expr]) -> MassMatrixForm:
    accelerations = {symbols.signal(c.name, 2): sympy.S.Zero for c in spec.coordinates}
    velocities = {symbols.signal(c.name, k) for c in spec.coordinates for k in (1,)}
    signals = [
        symbols.signal(s.name, k) for s in (*spec.inputs, *spec.disturbances) for k in (0, 1, 2)
    ]
    present = set().union(*(r.free_symbols for r in residuals))
    inputs = tuple(s for s in signals if s in present)
    velocity, position, rest, columns = [], [], [], []
    for residual in residuals:
        kinds: dict[str, list[sympy.Expr]] = {"velocity": [], "position": [], "rest": []}
        row = dict.fromkeys(inputs, sympy.S.Zero)
        for term in sympy.Add.make_args(residual.xreplace(accelerations)):
            used = term.free_symbols
            driven = [s for s in inputs if s in used]
            if len(driven) == 1 and sympy.diff(term, driven[0], 2) == 0 and not (used & velocities):
                row[driven[0]] -= term / driven[0]
            elif driven:
                kinds["rest"].append(term)
            elif used & velocities:
                kinds["velocity"].append(term)
            else:
                kinds["position"].append(term)
        velocity.append(sympy.Add(*kinds["velocity"]))
        position.append(sympy.Add(*kinds["position"]))
        rest.append(sympy.Add(*kinds["rest"]))
        columns.append(tuple(row[s] for s in inputs))
    return MassMatrixForm(
        found.mass_matrix,
        tuple(velocity),
        tuple(position),
        inputs,
        tuple(columns),
        tuple(rest),
    )


def _signed(expr: sympy.Expr) -> sympy.Expr:
    """``expr`` with each product abs(a) sgn(a) written a (an identity for every real a): the
    slope of a spring's ½ k (|r| - L0)^2 from the pivot reads k r - k L0 sgn(r), not
    k abs(r) sgn(r) - k L0 sgn(r)."""

    def paired(term: sympy.Expr) -> bool:
        factors = term.args
        return any(isinstance(f, sympy.Abs) and sympy.sign(f.args[0]) in factors for f in factors)

    def plain(term: sympy.Expr) -> sympy.Expr:
        factors = list(term.args)
        for f in list(factors):
            if isinstance(f, sympy.Abs) and f in factors and sympy.sign(f.args[0]) in factors:
                factors.remove(f)
                factors.remove(sympy.sign(f.args[0]))
                factors.append(f.args[0])
        return sympy.Mul(*factors)

    if not expr.has(sympy.Abs):
        return expr
    return expanded(expr.replace(lambda e: e.is_Mul and paired(e), plain))
