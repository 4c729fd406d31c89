"""The circuit as a graph: branches between nodes, the checks every circuit must pass, and the
normal spanning tree whose fundamental loops (and cutsets) the loop method and the order count use.

The tree takes branches in the order voltage source, capacitor, resistor, motor, inductor,
current source (a "normal tree"): then a capacitor left out of the tree closes a loop of
capacitors and voltage sources only, and an inductor forced into the tree lies on a cutset of
inductors and current sources only — exactly the configurations that lower the order.
"""

from __future__ import annotations

from collections import deque
from collections.abc import Mapping
from dataclasses import dataclass

from modelgen.elements.controlled import ControlledSource, Opamp, Port
from modelgen.elements.electrical import CircuitElement
from modelgen.elements.magnetic import Transformer
from modelgen.errors import SpecError
from modelgen.spec.model import Spec

GROUND = "ground"
# E: a voltage fixed by the circuit (controlled source, transformer secondary, op-amp output of
# finite gain); N: an ideal op-amp's inputs (nullator); F: a current fixed by the circuit; O: an
# ideal op-amp's output (norator).
PRIORITY = {"V": 0, "E": 0, "N": 0, "C": 1, "R": 2, "M": 3, "L": 4, "I": 5, "F": 5, "O": 6}
NAMES = {
    "E": "controlled voltage source",
    "N": "op-amp input",
    "F": "controlled current source",
    "O": "op-amp output",
    "V": "voltage source",
    "C": "capacitor",
    "R": "resistor",
    "M": "motor",
    "L": "inductor",
    "I": "current source",
}


@dataclass(frozen=True)
class Branch:
    """One two-terminal branch: an element, or one port of an op-amp or transformer."""

    index: int
    element: CircuitElement
    port: Port | None = None

    @property
    def name(self) -> str:
        return self.port.name if self.port else self.element.name

    @property
    def letter(self) -> str:
        return self.port.letter if self.port else self.element.letter

    @property
    def n1(self) -> str:
        return self.port.n1 if self.port else self.element.between[0]

    @property
    def n2(self) -> str:
        return self.port.n2 if self.port else self.element.between[1]


@dataclass(frozen=True)
class Loop:
    """A fundamental loop: its link and every branch on it with +1 where the loop runs n1 -> n2."""

    number: int
    link: Branch
    branches: tuple[tuple[Branch, int], ...]

    def names(self) -> str:
        return ", ".join(
            branch.name for branch, _ in sorted(self.branches, key=lambda item: item[0].index)
        )

    def flipped(self) -> Loop:
        return Loop(self.number, self.link, tuple((b, -s) for b, s in self.branches))


class UnionFind:
    def __init__(self) -> None:
        self.parent: dict[str, str] = {}

    def find(self, node: str) -> str:
        self.parent.setdefault(node, node)
        root = node
        while self.parent[root] != root:
            root = self.parent[root]
        while self.parent[node] != root:  # path compression keeps long ladders linear
            self.parent[node], node = root, self.parent[node]
        return root

    def union(self, a: str, b: str) -> bool:
        ra, rb = self.find(a), self.find(b)
        if ra == rb:
            return False
        self.parent[rb] = ra
        return True


@dataclass(frozen=True)
class Circuit:
    branches: tuple[Branch, ...]
    nodes: tuple[str, ...]  # in order of first mention

    def of(self, letters: str) -> list[Branch]:
        return [b for b in self.branches if b.letter in letters]


def circuit_of(spec: Spec) -> Circuit | None:
    """The circuit branches of a spec (None when it has none), after the checks every circuit
    must pass: unique names, no floating node, no loop of voltage sources, no cutset of current
    sources."""
    elements = [e for e in spec.elements if isinstance(e, CircuitElement)]
    if not elements:
        return None
    pieces: list[tuple[CircuitElement, Port | None]] = []
    for element in elements:
        ports = (
            element.ports() if isinstance(element, (ControlledSource, Opamp, Transformer)) else ()
        )
        pieces.extend([(element, port) for port in ports] or [(element, None)])
    branches = tuple(Branch(i, e, p) for i, (e, p) in enumerate(pieces))
    seen: dict[str, Branch] = {}
    degree: dict[str, list[Branch]] = {}
    for branch in branches:
        first = seen.setdefault(branch.name, branch)
        if first is not branch and first.element is not branch.element:
            raise SpecError(
                f"element name '{branch.name}' is used twice (first at line "
                f"{first.element.loc.line}); circuit elements need unique names",
                branch.element.loc,
            )
        for node in (branch.n1, branch.n2):
            degree.setdefault(node, []).append(branch)
    for node, touching in degree.items():
        if len(touching) == 1:
            branch = touching[0]
            if branch.letter == "O" and isinstance(branch.element, Opamp):
                raise SpecError(branch.element.without_feedback(), branch.element.loc)
            raise SpecError(
                f"node '{node}' of {NAMES[branch.letter]} {branch.name} connects to "
                "nothing else: it is floating (every node needs two or more "
                "elements)",
                branch.element.loc,
            )
    circuit = Circuit(branches, tuple(degree))
    _check_voltage_loops(circuit)
    _check_current_cutsets(circuit)
    return circuit


def _check_voltage_loops(circuit: Circuit) -> None:
    forest = UnionFind()
    adjacency: dict[str, list[tuple[str, Branch]]] = {}
    for branch in circuit.of("VM"):
        if not forest.union(branch.n1, branch.n2):
            path = _path(adjacency, branch.n2, branch.n1) or []
            names = ", ".join([*(b.name for b in path), branch.name])
            raise SpecError(
                f"voltage sources and motor armatures {names} form a loop: KVL "
                "fixes the sum of their voltages, so they contradict each other or "
                "fix a motor's speed; put a resistor or inductor in the loop",
                branch.element.loc,
            )
        adjacency.setdefault(branch.n1, []).append((branch.n2, branch))
        adjacency.setdefault(branch.n2, []).append((branch.n1, branch))


def _path(
    adjacency: dict[str, list[tuple[str, Branch]]], start: str, goal: str
) -> list[Branch] | None:
    previous: dict[str, tuple[str, Branch] | None] = {start: None}
    queue = deque([start])
    while queue:
        node = queue.popleft()
        if node == goal:
            path = []
            step = previous[node]
            while step is not None:
                path.append(step[1])
                step = previous[step[0]]
            return path[::-1]
        for neighbour, branch in adjacency.get(node, []):
            if neighbour not in previous:
                previous[neighbour] = (node, branch)
                queue.append(neighbour)
    return None


def _check_current_cutsets(circuit: Circuit) -> None:
    others = UnionFind()
    for branch in circuit.branches:
        if branch.letter != "I":
            others.union(branch.n1, branch.n2)
    for branch in circuit.of("I"):
        side = others.find(branch.n1)
        if side != others.find(branch.n2):
            cut = [
                b.name
                for b in circuit.of("I")
                if (others.find(b.n1) == side) != (others.find(b.n2) == side)
            ]
            nodes = [n for n in circuit.nodes if others.find(n) == side]
            raise SpecError(
                f"current sources {', '.join(cut)} form a cutset (around nodes "
                f"{', '.join(nodes)}): KCL forces their currents to sum to zero; "
                "connect a resistor across one of them",
                branch.element.loc,
            )


@dataclass(frozen=True)
class Tree:
    """A spanning forest: each node's parent node and the branch to it."""

    parent: dict[str, tuple[str, Branch] | None]
    depth: dict[str, int]
    branches: frozenset[int]

    def path(self, start: str, goal: str) -> list[tuple[Branch, int]]:
        """The tree branches from start to goal, +1 where the path runs a branch n1 -> n2."""
        up: list[tuple[Branch, int]] = []
        down: list[tuple[Branch, int]] = []
        a, b = start, goal
        while a != b:
            if self.depth[a] >= self.depth[b]:
                step = self.parent[a]
                assert step is not None
                up.append((step[1], 1 if step[1].n1 == a else -1))
                a = step[0]
            else:
                step = self.parent[b]
                assert step is not None
                down.append((step[1], 1 if step[1].n2 == b else -1))
                b = step[0]
        return up + down[::-1]


def normal_tree(circuit: Circuit, shift: Mapping[int, float] | None = None) -> Tree:
    """``shift``: moves a branch in the order (a resistor given by a law v = R(i) before the
    other resistors, its law then being explicit; a transformer winding after the capacitors,
    so that a capacitor across it keeps its state)."""
    shift = shift or {}
    forest = UnionFind()
    chosen = [
        b
        for b in sorted(
            circuit.branches,
            key=lambda b: (PRIORITY[b.letter] + shift.get(b.index, 0), b.index),
        )
        if forest.union(b.n1, b.n2)
    ]
    adjacency: dict[str, list[tuple[str, Branch]]] = {}
    for branch in sorted(chosen, key=lambda b: b.index):
        adjacency.setdefault(branch.n1, []).append((branch.n2, branch))
        adjacency.setdefault(branch.n2, []).append((branch.n1, branch))
    parent: dict[str, tuple[str, Branch] | None] = {}
    depth: dict[str, int] = {}
    roots = ([GROUND] if GROUND in circuit.nodes else []) + list(circuit.nodes)
    for root in roots:
        if root in parent:
            continue
        parent[root], depth[root] = None, 0
        queue = deque([root])
        while queue:
            node = queue.popleft()
            for neighbour, branch in adjacency.get(node, []):
                if neighbour not in parent:
                    parent[neighbour], depth[neighbour] = (node, branch), depth[node] + 1
                    queue.append(neighbour)
    return Tree(parent, depth, frozenset(b.index for b in chosen))


def fundamental_loops(circuit: Circuit, tree: Tree) -> list[Loop]:
    """One loop per link, numbered in element order, running along its link n1 -> n2."""
    loops: list[Loop] = []
    for branch in circuit.branches:
        if branch.index not in tree.branches:
            path = tree.path(branch.n2, branch.n1)
            loops.append(Loop(len(loops) + 1, branch, ((branch, 1), *path)))
    return loops


def check_bridges(circuit: Circuit, loops: list[Loop]) -> None:
    """A branch no loop passes through carries no current by KCL: almost surely a wiring slip."""
    looped = {branch.index for loop in loops for branch, _ in loop.branches}
    for branch in circuit.branches:
        if branch.index not in looped and branch.letter != "N":
            raise SpecError(
                f"no loop passes through {NAMES[branch.letter]} {branch.name}, so it "
                "carries no current (KCL); close a loop through it or remove it",
                branch.element.loc,
            )
