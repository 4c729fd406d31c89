"""The inertia side of a body's balance, and what the derivation says about its form.

The lecture's law is m q'' = sum of forces, also when m varies: the mass that leaves moves with
the body's velocity and carries its momentum away. A body picking mass up from rest obeys the
momentum form d/dt(m q') = sum of forces instead (``momentum: true``). An inertia that varies
because the geometry varies (m r^2 with a coordinate r) needs the energy method, which keeps
the 2 m r r' theta' term that a 1-D balance leaves out; so does a body that both translates
and swings, which 1-D balances write as two groups nothing joins.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import sympy

from modelgen.errors import SpecError
from modelgen.expr import fast, symbols
from modelgen.expr.printer import to_display
from modelgen.spec.model import Coordinate


def positions_of(coordinates: Sequence[Coordinate]) -> dict[sympy.Basic, str]:
    """Each coordinate's position symbol and its name (built once per derivation)."""
    return {symbols.signal(c.name): c.name for c in coordinates}


def _rate(
    inertia: sympy.Expr,
    positions: Mapping[sympy.Basic, str],
    definitions: Mapping[sympy.Expr, sympy.Expr] | None = None,
) -> sympy.Expr:
    """dm/dt: its explicit time dependence (through the definitions of time-varying
    parameters, m(t) = m0 + mu t) plus its dependence through the coordinates."""
    total = sympy.diff(inertia.xreplace(dict(definitions or {})), symbols.t)
    for position in sorted(inertia.free_symbols & set(positions), key=str):
        total += sympy.diff(inertia, position) * symbols.signal(positions[position], 1)
    return total


def inertia_side(
    coordinate: Coordinate,
    positions: Mapping[sympy.Basic, str],
    sigma: str,
    definitions: Mapping[sympy.Expr, sympy.Expr],
) -> tuple[sympy.Expr, str, str]:
    """(the inertia term, the law in words, a note on its form or '') of one body.

    ``definitions`` are the time-varying parameters' definitions (m(t) = m0 + mu t): the
    momentum form needs the rate of the inertia.
    """
    inertia = coordinate.inertia
    if inertia is None:
        return sympy.S.Zero, f"massless point: {sigma} = 0", ""
    name = coordinate.name
    acceleration = symbols.signal(name, 2)
    velocity = symbols.signal(name, 1)
    geometric = sorted(positions[s] for s in inertia.free_symbols if s in positions)
    varying = inertia.has(symbols.t)
    if coordinate.momentum:
        rate = _rate(inertia, positions, definitions)
        if rate.has(sympy.Derivative):
            raise SpecError(
                f"momentum: true on '{name}' needs the rate of its inertia "
                f"{to_display(inertia)}: give the time-varying parameter a value that says "
                "how it varies (m: {value: m0 + mu*t})",
                coordinate.loc,
            )
        term = inertia * acceleration + rate * velocity
        momentum = to_display(inertia * velocity)
        law = f"Newton's second law in momentum form: {sigma} = d/dt({momentum})"
        note = (
            f"{name} declares momentum: true, so its law is d/dt({momentum}) = {sigma}: the "
            "mass it gains starts from rest"
        )
        return term, law, note
    term = fast.mul((inertia, acceleration))
    law = f"Newton's second law: {sigma} = {to_display(term)}"
    if geometric:
        return (
            term,
            law,
            (
                f"the inertia {to_display(inertia)} of {name} depends on the coordinate"
                f"{'s' if len(geometric) > 1 else ''} {', '.join(geometric)}: a 1-D balance "
                f"writes {to_display(term)} and leaves out the {to_display(_rate(inertia, positions) * velocity)} "
                "of d/dt of the momentum; a geometry that changes needs the energy method "
                "(Lagrange's equations)"
            ),
        )
    if varying:
        return (
            term,
            law,
            (
                f"the inertia {to_display(inertia)} of {name} varies with time: the law is "
                f"written {to_display(term)}, the lecture's form (the mass that leaves moves with "
                f"the body's velocity); declare momentum: true on {name} for "
                f"d/dt({to_display(inertia * velocity)}) = {sigma} (mass picked up from rest)"
            ),
        )
    return term, law, ""


def uncoupled_note(coordinates: Sequence[Coordinate], residuals: Sequence[sympy.Expr]) -> str:
    """A word when translations and rotations fall into groups no equation joins (a cart and
    a pendulum written as 1-D bodies): their coupling m l cos(theta) theta'' is missing."""
    kinds = {c.name: c.domain for c in coordinates}
    if not {"translational", "rotational"} <= set(kinds.values()):
        return ""
    group = {name: name for name in kinds}

    def root(name: str) -> str:
        while group[name] != name:
            name = group[name]
        return name

    for residual in residuals:
        present = sorted(
            {
                symbols.split_derivative(s)[0]
                for s in residual.free_symbols
                if isinstance(s, sympy.Symbol)
            }
            & set(kinds)
        )
        for other in present[1:]:
            group[root(other)] = root(present[0])
    groups: dict[str, list[str]] = {}
    for name in kinds:
        groups.setdefault(root(name), []).append(name)
    mixed = [g for g in groups.values() if len({kinds[n] for n in g}) > 1]
    if len(groups) < 2 or mixed:
        return ""
    listed = " and ".join("{" + ", ".join(g) + "}" for g in groups.values())
    return (
        f"the equations fall into groups that nothing joins, {listed}: if a body both "
        "translates and swings (a cart with a pendulum), 1-D balances miss the coupling "
        "(m l cos(theta) theta''); write it with the energy method (Lagrange's equations)"
    )
