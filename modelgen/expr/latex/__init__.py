"""A LaTeX front-end to the expression parser: LaTeX answers become plain-syntax tokens and trees.

``m\\ddot{q} + b\\dot{q} + kq = u + d`` is read into the same tokens the plain syntax gives
(``m * q'' + b * q' + k * q = u + d``), each token keeping its offset in the LaTeX source so an
error's caret points at what the student wrote; the Pratt parser of ``expr.parser`` then builds
the tree and ``build.py`` the sympy objects. Juxtaposed letters (``kq``, ``mgl``) are split into
the declared names they spell. Nothing is ever evaluated.

Modules: ``tokens`` (the raw tokenizer), ``commands`` (the vocabulary), ``cursor`` (lookahead and
output tokens), ``names``, ``constructs`` and ``reader`` (the grammar, one layer each).
"""

from __future__ import annotations

from collections.abc import Iterable

from modelgen.errors import ExprError
from modelgen.expr.latex.reader import LatexReader
from modelgen.expr.parser import Parser
from modelgen.expr.tokens import MAX_LENGTH, Token
from modelgen.expr.tree import Node

__all__ = ["LatexReader", "looks_like_latex", "parse_latex"]


def looks_like_latex(text: str) -> bool:
    """A backslash or a brace marks LaTeX; plain syntax never has either."""
    return any(ch in text for ch in "\\{}")


class _TokenParser(Parser):
    """The Pratt parser of syntax.py, run over tokens read from LaTeX."""

    SPACED_ENTRIES = False  # & and \\ separate a bmatrix's entries; a space is a product

    def __init__(self, source: str, tokens: list[Token]) -> None:
        super().__init__("")
        self.source = source
        self.tokens = tokens

    def _implicit_product(self, token: Token) -> bool:
        return False  # the reader has made every product explicit


def parse_latex(source: str, known: Iterable[str], form: str = "expression") -> Node:
    """Parse a LaTeX answer into a syntax tree; ``known`` are the declared names."""
    if len(source) > MAX_LENGTH:
        raise ExprError(
            f"expression is {len(source)} characters long; the limit is {MAX_LENGTH}", source, 0, 1
        )
    stripped = source.strip()
    if stripped.startswith("$") or stripped.endswith("$"):
        offset = source.index("$") if "$" in source else 0
        raise ExprError("remove the $ signs around the LaTeX", source, offset, offset + 1)
    tokens = LatexReader(source, known).read()
    return _TokenParser(source, tokens).parse(form)
