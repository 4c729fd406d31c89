"""Equations of a model as text: canonical ODEs, state equations, matrices, in either form."""

from __future__ import annotations

from collections.abc import Sequence

import sympy

from modelgen.analysis.canonical import ODE
from modelgen.analysis.model import Model
from modelgen.analysis.statespace import Matrix
from modelgen.analysis.terms import Term, join_terms, split_terms
from modelgen.expr.printer import SyntaxPrinter


class ModelPrinter:
    """Prints a model's expressions in syntax form (parseable) or display form (textbook)."""

    def __init__(self, model: Model, display: bool) -> None:
        self.model = model
        self.printer = SyntaxPrinter(model.order_names, display=display)
        self.display = display
        self.state_order = model.state_space.rank

    def expr(self, expr: sympy.Expr) -> str:
        return self.printer.doprint(expr)

    def symbol(self, name: str) -> str:
        return self.printer.doprint(sympy.Symbol(name))

    def ode(self, ode: ODE) -> tuple[str, str]:
        return join_terms(ode.lhs, self.printer), join_terms(ode.rhs, self.printer)

    def ordered(self, expr: sympy.Expr) -> str:
        """An expression of the states and inputs, terms in state order (x1, x2, u, d)."""
        return join_terms(split_terms(expr, self.state_order), self.printer)

    def terms(self, terms: Sequence[Term]) -> str:
        return join_terms(terms, self.printer)

    def state_equations(self) -> list[str]:
        form = self.model.state_space
        return [
            f"{self.symbol(s.name + chr(39))} = {self.terms(f)}"
            for s, f in zip(form.states, form.f_terms)
        ]

    def output_equations(self) -> list[str]:
        form = self.model.state_space
        return [f"{self.symbol(n)} = {self.terms(h)}" for n, h in zip(form.outputs, form.h_terms)]

    def matrix_rows(self, matrix: Matrix) -> list[list[str]]:
        return [
            [self.expr(matrix.get(i, j)) for j in range(matrix.cols)] for i in range(matrix.rows)
        ]


def matrix_block(name: str, rows: Sequence[Sequence[str]]) -> list[str]:
    """A = [ 0     1    ]
    [ -k/m  -b/m ]"""
    if not rows or not rows[0]:
        return [f"{name} = [] (empty)"]
    widths = [max(len(row[j]) for row in rows) for j in range(len(rows[0]))]
    lead = f"{name} = "
    lines = []
    for index, row in enumerate(rows):
        cells = "  ".join(cell.ljust(width) for cell, width in zip(row, widths))
        lines.append((lead if index == 0 else " " * len(lead)) + f"[ {cells} ]")
    return lines
