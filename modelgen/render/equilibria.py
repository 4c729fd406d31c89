"""The equilibria of `modelgen linearize --equilibria` as sections and JSON: each point, its
stability and eigenvalues, its A and B (E for the disturbances), and the periods of the angles."""

from __future__ import annotations

from typing import Any

import sympy
from sympy import default_sort_key as sort_key

from modelgen.analysis.equilibria import Equilibrium, EquilibriumSearch
from modelgen.analysis.linearize import floats_held
from modelgen.analysis.model import Model
from modelgen.analysis.numeric_roots import numeric_roots
from modelgen.analysis.stability import Eigenvalues, S
from modelgen.analysis.terms import Term, join_terms
from modelgen.expr.printer import SyntaxPrinter, to_text
from modelgen.render.analyses import linearization_json, root_text
from modelgen.render.document import Lines, Section
from modelgen.render.equations import matrix_block


def _printer(model: Model, display: bool) -> SyntaxPrinter:
    return SyntaxPrinter(model.order_names, display=display)


def _factored(value: sympy.Expr) -> sympy.Expr:
    """A coefficient factored, its floats held as symbols meanwhile (factor over floats writes
    17.76 (1.0 L + 0.0563063063063063 C R) for 17.76 L + C R)."""
    return floats_held(sympy.factor, value)


def eigenvalue_texts(found: Eigenvalues, show: SyntaxPrinter) -> list[str]:
    """0 (twice), ±j sqrt(k/m), the roots of M l s^3 + b l s^2 + g (M + m) s + b g."""
    texts = []
    for kind, value, multiplicity in found.items:
        if kind == "root":
            text = show.doprint(value)
        elif kind in ("pm", "pmj"):
            text = f"±{'j ' if kind == 'pmj' else ''}sqrt({show.doprint(value)})"
        elif kind == "charpoly":
            text = f"the {value} roots of det(sI - A)"
        else:
            assert isinstance(value, sympy.Poly)
            numeric = all(c.is_number for c in value.all_coeffs()) and value.has(sympy.Float)
            # A spec's decimals: the roots as decimals, as tf's poles are (repeated roots by
            # square-free factors: nroots alone leaves -1 ± 1e-12j for (s + 1)^2).
            roots = numeric_roots(value, 15) if numeric else None
            if roots is not None:
                text = ", ".join(root_text(r, show) for r in sorted(roots, key=sort_key))
            else:
                terms = [Term(_factored(c), S**k) for (k,), c in value.terms() if c != 0]
                text = f"the roots of {join_terms(terms, show)}"
        times = {1: "", 2: " (twice)"}.get(multiplicity, f" ({multiplicity} times)")
        texts.append(text + times)
    return texts


def _where(equilibrium: Equilibrium, show: SyntaxPrinter) -> str:
    return ", ".join(
        f"{show.doprint(k)} = {'any' if v is None else show.doprint(v)}"
        for k, v in equilibrium.states
    )


def _block(name: str, matrix: sympy.MatrixBase, show: SyntaxPrinter) -> list[str]:
    rows = [[show.doprint(matrix[i, j]) for j in range(matrix.cols)] for i in range(matrix.rows)]
    return ["   " + line for line in matrix_block(name, rows)]


def equilibria_sections(model: Model, search: EquilibriumSearch, given: str) -> list[Section]:
    show = _printer(model, True)
    form = model.state_space
    lines: list[str] = []
    if not search.found:
        # With points left undecided, none found is not the same as none there.
        undecided = search.note.startswith("undecided")
        lines.append(
            "no equilibrium found: see the note"
            if undecided
            else "no equilibrium: f(x, u0) = 0 has no solution"
        )
    for index, equilibrium in enumerate(search.found, 1):
        lines.append(f"{index}. {_where(equilibrium, show)}: {equilibrium.stability}")
        if equilibrium.eigenvalues is not None:
            lines.append(
                "   eigenvalues: " + ", ".join(eigenvalue_texts(equilibrium.eigenvalues, show))
            )
        matrices = equilibrium.linearization.matrices
        lines.extend(_block("A", matrices["A"], show))
        if form.inputs:
            lines.extend(_block("B", matrices["B"], show))
        if form.disturbances:
            lines.extend(_block("E", matrices["E"], show))
    if search.periodic and search.found:
        angles = ", ".join(show.doprint(q) for q in search.periodic)
        each = " each" if len(search.periodic) > 1 else ""
        lines.append(
            f"({angles}{each} repeat{'' if each else 's'} every 2π: each equilibrium stands for "
            f"its shifts by 2π n, n an integer)"
        )
    if search.note:
        lines.append(f"note: {search.note}")
    return [Section(f"Equilibria for {given}", (Lines(tuple(lines)),))]


def equilibria_json(model: Model, search: EquilibriumSearch) -> list[dict[str, Any]]:
    show = _printer(model, False)
    return [
        {
            "states": {k.name: None if v is None else to_text(v) for k, v in e.states},
            "stability": e.stability,
            "eigenvalues": [] if e.eigenvalues is None else eigenvalue_texts(e.eigenvalues, show),
            "linearization": linearization_json(model, e.linearization),
        }
        for e in search.found
    ]
