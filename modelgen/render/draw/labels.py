"""Labels in a drawing from the spec's own names: Greek as Unicode for SVG and PNG, and the
LaTeX the write-up uses for TikZ (the spec's ``latex:`` names included)."""

from __future__ import annotations

import sympy

from modelgen.expr.printer import display_name, to_display
from modelgen.render.draw.scene import Piece
from modelgen.render.latex_printer import ModelLatexPrinter, latex_name
from modelgen.spec.model import Spec


class Namer:
    """Prints names and expressions of one spec as label pieces."""

    def __init__(self, spec: Spec) -> None:
        self.names = dict(spec.latex_names)
        self.order = spec.declaration_order()

    def name(self, name: str) -> Piece:
        return Piece(display_name(name), latex_name(name, self.names), math=True)

    def expr(self, expr: sympy.Expr) -> Piece:
        if isinstance(expr, sympy.Symbol):
            return self.name(expr.name)
        latex = ModelLatexPrinter(self.order, self.names).doprint(expr)
        return Piece(to_display(expr, self.order), latex, math=True)

    def short(self, expr: sympy.Expr | None, fallback: str) -> Piece:
        """The expression when it is short enough to label a symbol, else ``fallback``."""
        if expr is not None:
            piece = self.expr(expr)
            if len(piece.text) <= 14:
                return piece
        return Piece(fallback, fallback)
