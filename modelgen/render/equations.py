"""Equations of a model as text: canonical ODEs, state equations, matrices, in either form."""

from __future__ import annotations

from collections.abc import Sequence

import sympy

from modelgen.analysis.canonical import ODE
from modelgen.analysis.model import Model
from modelgen.analysis.statespace import Matrix
from modelgen.analysis.terms import Term, join_terms, numer_denom, split_terms
from modelgen.expr.printer import SyntaxPrinter
from modelgen.render.grouping import grouped, grouped_sides
from modelgen.render.linear_terms import linear_term_text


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
        lhs, rhs = grouped_sides(ode.lhs, ode.rhs)
        return (
            join_terms(lhs, self.printer, linear_term_text),
            join_terms(rhs, self.printer, linear_term_text),
        )

    def ordered(self, expr: sympy.Expr) -> str:
        """An expression of the states and inputs, terms in state order (x1, x2, u, d)."""
        return join_terms(
            grouped(split_terms(expr, self.state_order)), self.printer, linear_term_text
        )

    def terms(self, terms: Sequence[Term]) -> str:
        return join_terms(grouped(terms), self.printer, linear_term_text)

    def state_equations(self) -> list[str]:
        form = self.model.state_space
        show = self.over_common_denominator if form.inversion is not None else self.terms
        return [
            f"{self.symbol(s.name + chr(39))} = {show(f)}"
            for s, f in zip(form.states, form.f_terms)
        ]

    def over_common_denominator(self, terms: Sequence[Term]) -> str:
        """x2' = (F - b x2 + m l sin(x3) x4^2)/(M + m sin(x3)^2): the terms of a row solved
        from M(x) over det M, written as one fraction when they share its denominator."""
        parts = [numer_denom(term.monomial) for term in terms]
        below = {denominator for _, denominator in parts}
        if len(below) != 1 or below == {sympy.S.One}:
            return self.terms(terms)
        (denominator,) = below
        above = [Term(term.coefficient, top) for term, (top, _) in zip(terms, parts)]
        text = self.expr(denominator)
        if denominator.is_Add or denominator.is_Mul:
            text = f"({text})"
        return f"({self.terms(above)})/{text}"

    def output_equations(self) -> list[str]:
        form = self.model.state_space
        return [f"{self.symbol(n)} = {self.terms(h)}" for n, h in zip(form.outputs, form.h_terms)]

    def static_equations(self) -> list[str]:
        """A static model's equations: each output's quantity (v_out) in the inputs."""
        form = self.model.state_space
        return [
            f"{self.expr(quantity)} = {self.terms(h)}"
            for quantity, h in zip(static_quantities(self.model), form.h_terms)
        ]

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


def static_quantities(model: Model) -> list[sympy.Expr]:
    """The left sides of a static model's equations: the quantity an output names (v_out for
    y: {value: v_out}), or the output itself when its value is an expression."""
    named = {output.name: output.expr for output in model.spec.outputs}
    found = []
    for name in model.state_space.outputs:
        value = named.get(name)
        found.append(value if isinstance(value, sympy.Symbol) else sympy.Symbol(name))
    return found
