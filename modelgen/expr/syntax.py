"""The plain expression syntax in one place: its tree, its limits and ``parse``.

The parts live apart (``tokens``: the tokenizer and its limits; ``tree``: the records;
``parser``: the Pratt parser, whose docstring holds the grammar); the rest of modelgen reads the
syntax through this module.
"""

from __future__ import annotations

from modelgen.expr.parser import Parser, parse
from modelgen.expr.tokens import (
    GREEK,
    MAX_DEPTH,
    MAX_DIGITS,
    MAX_LENGTH,
    MAX_TOKENS,
    Token,
    tokenize,
)
from modelgen.expr.tree import Binary, Call, Equation, Matrix, Name, Node, Num, Unary, nodes

__all__ = [
    "GREEK",
    "MAX_DEPTH",
    "MAX_DIGITS",
    "MAX_LENGTH",
    "MAX_TOKENS",
    "Binary",
    "Call",
    "Equation",
    "Matrix",
    "Name",
    "Node",
    "Num",
    "Parser",
    "Token",
    "Unary",
    "nodes",
    "parse",
    "tokenize",
]
