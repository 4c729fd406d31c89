"""The node method: one flux linkage (the integral of the node voltage) per node, measured from
ground, and Kirchhoff's current law at each node, currents counted leaving it.

Flux linkages keep the equations differential (an inductor's current is its flux over L), as
loop charges do for capacitors; a node no inductor touches is then written in its voltage.
Voltage sources and motor armatures fix the voltage between their nodes: the nodes they join
form one supernode with a single unknown and one KCL, and their currents follow from KCL over
the nodes they feed.
"""

from __future__ import annotations

from collections import deque

import sympy

from modelgen.elements.base import Force
from modelgen.elements.coupling import DcMotor
from modelgen.errors import SpecError
from modelgen.expr.printer import to_text
from modelgen.laws.circuit.graph import GROUND, Branch, Circuit, UnionFind
from modelgen.laws.circuit.part import CircuitPart, combine, free_name, rate_name
from modelgen.laws.circuit.system import Source, Store, Unknown, linear_combination
from modelgen.laws.derivation import Balance


def node_part(circuit: Circuit, taken: set[str]) -> CircuitPart:
    _check_grounded(circuit)
    fixed = circuit.of("VM")
    adjacency: dict[str, list[tuple[str, Branch]]] = {}
    for branch in fixed:
        adjacency.setdefault(branch.n1, []).append((branch.n2, branch))
        adjacency.setdefault(branch.n2, []).append((branch.n1, branch))
    taken = set(taken)
    sources = []
    flux_of: dict[int, dict[str, sympy.Expr]] = {}
    for branch in fixed:
        if isinstance(branch.element, DcMotor):
            shaft = branch.element.shaft
            flux_of[branch.index] = {shaft: branch.element.Ke}
        else:
            name = free_name([f"phi_{branch.name}", f"lambda_{branch.name}"], taken)
            taken.add(name)
            flux_of[branch.index] = {name: sympy.S.One}
            sources.append(
                Source(
                    name,
                    branch.element.value,  # type: ignore[attr-defined]
                    "flux linkage",
                    f"voltage source {branch.name}",
                    branch.element.loc,
                )
            )
    offset: dict[str, dict[str, sympy.Expr]] = {}
    parent: dict[str, tuple[str, Branch] | None] = {}
    root_of: dict[str, str] = {}
    roots: list[str] = []
    for start in [GROUND, *circuit.nodes]:
        if start in parent or start not in circuit.nodes:
            continue
        parent[start], offset[start], root_of[start] = None, {}, start
        roots.append(start)
        queue = deque([start])
        while queue:
            node = queue.popleft()
            for neighbour, branch in adjacency.get(node, []):
                if neighbour in parent:
                    continue
                # e(n1) - e(n2) is the source's value: the + end sits above the - end.
                sign = 1 if branch.n1 == neighbour else -1
                offset[neighbour] = combine((offset[node], 1), (flux_of[branch.index], sign))
                parent[neighbour], root_of[neighbour] = (node, branch), start
                queue.append(neighbour)
    unknowns = []
    names: dict[str, str] = {}
    members: dict[str, list[str]] = {}
    for node in circuit.nodes:
        members.setdefault(root_of[node], []).append(node)
    for root in roots:
        if root == GROUND:
            continue
        name = free_name([f"phi_{root}", f"lambda_{root}", f"phi_node_{root}"], taken)
        taken.add(name)
        names[root] = name
        origin = _where(root, members[root], fixed, root_of)
        touching = [
            b for b in circuit.branches if (root_of[b.n1] == root) != (root_of[b.n2] == root)
        ]
        unknowns.append(
            Unknown(
                name,
                "electrical",
                "flux linkage",
                origin,
                touching[0].element.loc,
                f"flux linkage of {origin}, whose rate is the node voltage",
                inertial=any(b.letter == "C" for b in touching),
                rate=free_name([rate_name(name, "phi", "v"), f"e_{root}"], taken | {name}),
                rate_what="voltage",
            )
        )

    def flux(node: str) -> dict[str, sympy.Expr]:
        root = root_of[node]
        own = {names[root]: sympy.S.One} if root in names else {}
        return combine((own, 1), (offset[node], 1))

    combos = {b.index: combine((flux(b.n1), 1), (flux(b.n2), -1)) for b in circuit.branches}
    currents = {
        b.index: _current(b, combos[b.index]) for b in circuit.branches if b.letter not in "VM"
    }
    residuals, balances = [], []
    leaving: dict[str, list[tuple[Branch, int]]] = {root: [] for root in names}
    for branch in circuit.branches:
        if branch.letter in "VM":
            continue
        for node, sign in ((branch.n1, 1), (branch.n2, -1)):
            other = branch.n2 if sign == 1 else branch.n1
            if root_of[node] != root_of[other] and root_of[node] in names:
                leaving[root_of[node]].append((branch, sign))
    for unknown, root in zip(unknowns, names):
        forces = tuple(
            Force(unknown.name, sign * currents[b.index], b.element.label, b.element.kind)
            for b, sign in leaving[root]
        )
        residuals.append(sympy.Add(*(force.value for force in forces)))
        balances.append(
            Balance(
                unknown.name,
                unknown.origin,
                f"Kirchhoff's current law at {unknown.origin}: the currents leaving sum to zero",
                forces,
                sympy.S.Zero,
                "current",
            )
        )
    fixed_currents = {
        b.index: _fixed_current(b, parent, circuit, currents, adjacency) for b in fixed
    }
    quantities = _quantities(circuit, combos, currents, fixed_currents)
    armature = {b.name: fixed_currents[b.index] for b in circuit.of("M")}
    springs = tuple(Store(b.name, "L", combos[b.index]) for b in circuit.of("L"))
    notes = tuple(
        f"{s.origin} fixes the voltage across it: its flux linkage {s.name} "
        f"({s.name}' = {to_text(s.value)}) stands for that voltage's integral"
        for s in sources
    )
    return CircuitPart(
        tuple(unknowns),
        tuple(residuals),
        tuple(balances),
        springs,
        tuple(sources),
        quantities,
        armature,
        notes,
    )


def _check_grounded(circuit: Circuit) -> None:
    joined = UnionFind()
    for branch in circuit.branches:
        joined.union(branch.n1, branch.n2)
    for branch in circuit.branches:
        if GROUND not in circuit.nodes or joined.find(branch.n1) != joined.find(GROUND):
            raise SpecError(
                f"the node method measures node voltages from 'ground', but "
                f"{branch.name} is not connected to ground; name one node of "
                "each circuit 'ground'",
                branch.element.loc,
            )


def _where(root: str, members: list[str], fixed: list[Branch], root_of: dict[str, str]) -> str:
    if len(members) == 1:
        return f"node {root}"
    joining = [b.name for b in fixed if root_of[b.n1] == root]
    return f"supernode {', '.join(members)} (joined by {', '.join(joining)})"


def _current(branch: Branch, combo: dict[str, sympy.Expr]) -> sympy.Expr:
    if branch.letter == "I":
        return branch.element.value  # type: ignore[attr-defined]
    flux, voltage, rate = (linear_combination(combo, k) for k in range(3))
    return branch.element.current(flux, voltage, rate)


def _fixed_current(
    branch: Branch,
    parent: dict[str, tuple[str, Branch] | None],
    circuit: Circuit,
    currents: dict[int, sympy.Expr],
    adjacency: dict[str, list[tuple[str, Branch]]],
) -> sympy.Expr:
    """The current n1 -> n2 through a source or armature: KCL over the nodes it feeds (the side
    of the supernode tree beyond it)."""
    step = parent.get(branch.n1)
    child = branch.n1 if step is not None and step[1] is branch else branch.n2
    side = {child}
    queue = deque([child])
    while queue:
        node = queue.popleft()
        for neighbour, other in adjacency.get(node, []):
            if other is not branch and neighbour not in side:
                side.add(neighbour)
                queue.append(neighbour)
    out = sympy.Add(
        *(
            (1 if b.n1 in side else -1) * currents[b.index]
            for b in circuit.branches
            if b.letter not in "VM" and (b.n1 in side) != (b.n2 in side)
        )
    )
    return -out if child == branch.n1 else out


def _quantities(
    circuit: Circuit,
    combos: dict[int, dict[str, sympy.Expr]],
    currents: dict[int, sympy.Expr],
    fixed: dict[int, sympy.Expr],
) -> dict[str, sympy.Expr]:
    values: dict[str, sympy.Expr] = {}
    for branch in circuit.branches:
        voltage = linear_combination(combos[branch.index], 1)
        if branch.letter != "V":
            values[f"v_{branch.name}"] = voltage
        if branch.letter in "VM":
            values[f"i_{branch.name}"] = fixed[branch.index]
        elif branch.letter != "I":
            values[f"i_{branch.name}"] = currents[branch.index]
        if branch.letter == "C":
            values[f"q_{branch.name}"] = branch.element.charge_of(voltage)  # type: ignore[attr-defined]
        if isinstance(branch.element, DcMotor):
            values[f"tau_{branch.name}"] = branch.element.Kt * fixed[branch.index]
    return values
