"""What a circuit method hands to the Kirchhoff law: equations in its own unknowns, the steps,
and the element quantities (v_C1, i_L1, ...) in those unknowns."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass

import sympy

from modelgen.laws.circuit.system import Source, Store, Unknown
from modelgen.laws.derivation import Balance


@dataclass(frozen=True)
class CircuitPart:
    unknowns: tuple[Unknown, ...]
    residuals: tuple[sympy.Expr, ...]
    balances: tuple[Balance, ...]
    stores: tuple[Store, ...]
    sources: tuple[Source, ...]
    quantities: Mapping[str, sympy.Expr]  # element quantity name -> its value
    armature: Mapping[str, sympy.Expr]  # motor name -> armature current
    notes: tuple[str, ...] = ()


def combine(*combos: tuple[Mapping[str, sympy.Expr], sympy.Expr]) -> dict[str, sympy.Expr]:
    """sum of coefficient * combination, dropping zeros."""
    total: dict[str, sympy.Expr] = {}
    for combo, factor in combos:
        for name, coefficient in combo.items():
            total[name] = total.get(name, 0) + factor * coefficient
    return {name: c for name, c in total.items() if c != 0}


def rate_name(name: str, prefix_from: str, prefix_to: str) -> str:
    """q -> i, q_e -> i_e, q1 -> i1; phi_a -> v_a; anything else -> i_name."""
    if name == prefix_from:
        return prefix_to
    if name.startswith(prefix_from):
        return prefix_to + name[len(prefix_from) :]
    return f"{prefix_to}_{name}"


def free_name(candidates: list[str], taken: set[str]) -> str:
    for candidate in candidates:
        if candidate not in taken:
            return candidate
    base = candidates[0]
    index = 2
    while f"{base}_{index}" in taken:
        index += 1
    return f"{base}_{index}"
