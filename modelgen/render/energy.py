"""The energy method's steps as text, LaTeX rows and JSON: T, V, D and Q by source, each
coordinate's Lagrange equation term by term, the mass-matrix form, and what the state form
inverted (det M and where it is nonzero)."""

from __future__ import annotations

from collections.abc import Callable
from typing import Any

import sympy

from modelgen.analysis.inverse import Inversion
from modelgen.laws.energy_steps import LagrangeSteps
from modelgen.render.document import Lines, Table

Show = Callable[[sympy.Expr], str]
LAW_TEXT = "d/dt(∂L/∂q') - ∂L/∂q + ∂D/∂q' = Q, with L = T - V"


def energy_rows(steps: LagrangeSteps, show: Show) -> list[tuple[str, str, str]]:
    found = steps.energies
    rows = [("T", term.source, show(term.value)) for term in found.kinetic]
    rows += [("V", term.source, show(term.value)) for term in found.potential]
    rows += [("D", term.source, show(term.value)) for term in found.dissipation]
    for name, forces in zip(found.coordinates, found.forces):
        rows += [(f"Q_{name}", term.source, show(term.value)) for term in forces]
    return rows


def equation_parts(steps: LagrangeSteps, show: Show, name: Callable[[str], str]) -> list[str]:
    """For each coordinate q the four parts of its equation, one line each."""
    lines = []
    for equation in steps.equations:
        q = name(equation.coordinate)
        lines += [
            f"  {q}:",
            f"    d/dt(∂L/∂{q}') = {show(equation.momentum_rate)}",
            f"    ∂L/∂{q} = {show(sympy.expand(equation.kinetic_slope - equation.potential_slope))}",
            f"    ∂D/∂{q}' = {show(equation.dissipation_slope)}",
            f"    Q_{q} = {show(equation.force)}",
        ]
    return lines


def mass_matrix_lines(steps: LagrangeSteps, show: Show, name: Callable[[str], str]) -> list[str]:
    form = steps.form
    q = ", ".join(name(c) for c in steps.energies.coordinates)
    # Each label with its arguments, as the textbook writes them: a parameter M or g (the
    # cart's mass, gravity) is never printed applied to q, so M(q) = [M + m, ...] reads right.
    lines = [f"M(q) q'' + c(q, q') + g(q) = B(q) u, with q = [{q}]:"]
    lines += [f"  M(q) = {_rows(form.mass, show)}"]
    lines += [f"  c(q, q') = [{', '.join(show(v) for v in form.velocity)}]"]
    lines += [f"  g(q) = [{', '.join(show(v) for v in form.position)}]"]
    if form.inputs:
        signals = ", ".join(show(s) for s in form.inputs)
        lines += [f"  B(q) = {_rows(form.input_matrix, show)}  (u = [{signals}])"]
    if any(r != 0 for r in form.rest):
        lines += [f"  and on the left: [{', '.join(show(r) for r in form.rest)}]"]
    return lines


def _rows(rows: tuple[tuple[sympy.Expr, ...], ...], show: Show) -> str:
    return "[" + "; ".join(", ".join(show(v) for v in row) for row in rows) + "]"


def energy_blocks(
    steps: LagrangeSteps, show: Show, name: Callable[[str], str]
) -> list[Lines | Table]:
    found = steps.energies
    totals = (
        f"T = {show(found.T)}",
        f"V = {show(found.V)}",
        f"D = {show(found.D)}",
    )
    return [
        Lines(("Step 2. Energies: kinetic T, potential V, dissipation D; generalized forces Q",)),
        Table(("energy", "from", "value"), tuple(energy_rows(steps, show))),
        Lines(tuple(f"  {line}" for line in totals)),
        Lines((f"Step 3. Apply Lagrange's equations: {LAW_TEXT}",)),
        Lines(tuple(equation_parts(steps, show, name))),
        Lines(("Step 4. Gathered in mass-matrix form:",)),
        Lines(tuple(mass_matrix_lines(steps, show, name))),
    ]


def inversion_line(inversion: Inversion, show: Show) -> str:
    highest = ", ".join(show(h) for h in inversion.highest)
    where = (
        "nonzero for every state, so M(x) is invertible everywhere"
        if inversion.everywhere
        else "M(x) is inverted where det M(x) ≠ 0"
    )
    matrix = _rows(_tuples(inversion), show)
    return (
        f"{highest} solved from their coefficient matrix M(x) = {matrix}: "
        f"det M(x) = {show(inversion.determinant)}, {where}"
    )


def _tuples(inversion: Inversion) -> tuple[tuple[sympy.Expr, ...], ...]:
    m = inversion.mass
    return tuple(tuple(m[i, j] for j in range(m.cols)) for i in range(m.rows))


def energy_json(steps: LagrangeSteps, show: Show) -> dict[str, Any]:
    found = steps.energies
    form = steps.form
    return {
        "T": show(found.T),
        "V": show(found.V),
        "D": show(found.D),
        "terms": [{"energy": e, "from": s, "value": v} for e, s, v in energy_rows(steps, show)],
        "equations": [
            {
                "coordinate": eq.coordinate,
                "momentum_rate": show(eq.momentum_rate),
                "dL_dq": show(sympy.expand(eq.kinetic_slope - eq.potential_slope)),
                "dD_dqdot": show(eq.dissipation_slope),
                "Q": show(eq.force),
            }
            for eq in steps.equations
        ],
        "mass_matrix": [[show(v) for v in row] for row in form.mass],
        "velocity_terms": [show(v) for v in form.velocity],
        "position_terms": [show(v) for v in form.position],
        "inputs": [show(s) for s in form.inputs],
        "input_matrix": [[show(v) for v in row] for row in form.input_matrix],
    }


def inversion_json(inversion: Inversion, show: Show) -> dict[str, Any]:
    return {
        "highest": [show(h) for h in inversion.highest],
        "mass_matrix": [[show(v) for v in row] for row in _tuples(inversion)],
        "determinant": show(inversion.determinant),
        "invertible_everywhere": inversion.everywhere,
    }
