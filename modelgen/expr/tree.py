"""The expression syntax tree: frozen records with the source span of each node.

Nothing here knows sympy: ``build.py`` turns a tree into sympy objects against a namespace of
declared names, so parsing user text never executes anything.
"""

from __future__ import annotations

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
