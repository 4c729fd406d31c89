"""The result of applying a physical law: governing equations plus the steps that led to them."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import sympy

from modelgen.elements.base import Force
from modelgen.spec.model import Spec

if TYPE_CHECKING:
    from modelgen.laws.energy_steps import LagrangeSteps


@dataclass(frozen=True)
class Balance:
    """One application of the law: a body's free-body diagram (or a loop's voltages).

    The law reads ``inertia_term = sum(forces)``: m q'' = u + d - b q' - k q.
    """

    coordinate: str
    body: str
    law: str  # in words: "Newton's second law, sum of forces = m q''"
    forces: tuple[Force, ...]
    inertia_term: sympy.Expr
    quantity: str = "force"  # force, torque, voltage, current


@dataclass(frozen=True)
class Derivation:
    """Governing equations ``residual = 0``, one per unknown, with the steps kept.

    ``unknowns`` are the dependent variables (coordinates, or velocities/currents when the
    position or charge never enters); their derivatives are the symbols u, u', u'' of
    ``expr.symbols.signal``.
    """

    spec: Spec
    law: str
    unknowns: tuple[str, ...]
    residuals: tuple[sympy.Expr, ...]
    balances: tuple[Balance, ...] = ()
    outputs: tuple[tuple[str, sympy.Expr], ...] = ()
    notes: tuple[str, ...] = ()
    # Meaning of each unknown when it is not a declared coordinate (v = x', i = q_e').
    meanings: dict[str, str] = field(default_factory=dict)
    # Step 1's word on a coordinate whose sense opposes another's on its line.
    conventions: dict[str, str] = field(default_factory=dict)
    # The energy method's steps (T, V, D, Q, each equation's terms), for a planar spec.
    energy: LagrangeSteps | None = None
    # Circuits: each element and node quantity (v_C1, i_L1, v_a) and its rates, in the
    # unknowns, so that an answer may use them: name -> (value, value', value'').
    quantities: dict[str, tuple[sympy.Expr, ...]] = field(default_factory=dict)
