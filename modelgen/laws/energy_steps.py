"""The records of an energy-method derivation: each coordinate's Lagrange equation by its parts,
the mass-matrix form they gather into, and the steps a derivation shows."""

from __future__ import annotations

from dataclasses import dataclass

import sympy

from modelgen.laws.energy import Energies


@dataclass(frozen=True)
class LagrangeEquation:
    """The terms of one coordinate's equation d/dt(∂T/∂q') - ∂T/∂q + ∂V/∂q + ∂D/∂q' = Q."""

    coordinate: str
    momentum_rate: sympy.Expr  # d/dt(∂L/∂q') = d/dt(∂T/∂q')
    kinetic_slope: sympy.Expr  # ∂T/∂q
    potential_slope: sympy.Expr  # ∂V/∂q
    dissipation_slope: sympy.Expr  # ∂D/∂q'
    force: sympy.Expr  # Q, the generalized force of the elements that do work


@dataclass(frozen=True)
class MassMatrixForm:
    """M(q) q'' + c(q, q', t) + g(q, t) = B u (+ E d): the equations gathered by kind of term.

    c holds every term with a velocity (Coriolis and centripetal C(q, q') q', damping,
    friction), g the terms of the position and time alone (gravity, springs). ``inputs`` are
    the signals of B's columns; ``rest`` is what does not read as B u (a signal inside a
    nonlinear term), kept on the left.
    """

    mass: tuple[tuple[sympy.Expr, ...], ...]
    velocity: tuple[sympy.Expr, ...]
    position: tuple[sympy.Expr, ...]
    inputs: tuple[sympy.Symbol, ...]
    input_matrix: tuple[tuple[sympy.Expr, ...], ...]
    rest: tuple[sympy.Expr, ...]


@dataclass(frozen=True)
class LagrangeSteps:
    """What the derivation shows of the energy method: T, V, D, Q, each equation's terms and
    the mass-matrix form."""

    energies: Energies
    equations: tuple[LagrangeEquation, ...]
    form: MassMatrixForm
