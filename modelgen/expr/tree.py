"""The expression syntax tree: frozen records with the source span of each node.

Nothing here knows sympy: ``build.py`` turns a tree into sympy objects against a namespace of
declared names, so parsing user text never executes anything.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass


@dataclass(frozen=True)
class Node:
    start: int
    end: int


@dataclass(frozen=True)
class Num(Node):
    text: str


@dataclass(frozen=True)
class Name(Node):
    name: str
    primes: int = 0  # time derivatives written q', q''


@dataclass(frozen=True)
class Call(Node):
    function: str
    args: tuple[Node, ...]


@dataclass(frozen=True)
class Unary(Node):
    op: str
    operand: Node


@dataclass(frozen=True)
class Binary(Node):
    op: str  # one of + - * / ^
    left: Node
    right: Node


@dataclass(frozen=True)
class Equation(Node):
    left: Node
    right: Node


@dataclass(frozen=True)
class Matrix(Node):
    rows: tuple[tuple[Node, ...], ...]
    # How spacing was read where it could be read two ways ([a -b] is two entries).
    readings: tuple[str, ...] = ()


def nodes(root: Node) -> Iterator[Node]:
    """Every node of the tree, each before its children (by a stack: no recursion limit)."""
    stack: list[Node] = [root]
    while stack:
        node = stack.pop()
        yield node
        if isinstance(node, Call):
            stack.extend(node.args)
        elif isinstance(node, (Binary, Equation)):
            stack.extend((node.left, node.right))
        elif isinstance(node, Unary):
            stack.append(node.operand)
        elif isinstance(node, Matrix):
            stack.extend(cell for row in node.rows for cell in row)
