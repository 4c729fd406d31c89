"""The loop (mesh) method: one charge per fundamental loop of the normal tree, and Kirchhoff's
voltage law around each loop, element voltages written as drops along the loop's direction.

A loop runs along the element a declared coordinate names as its ``body`` (so q_e: {body: C1} is
the charge of C1), else through its first voltage source from - to + (its current leaves the
+ terminal), else along its link. A current source's loop has a known current and no equation.
"""

from __future__ import annotations

import sympy

from modelgen.elements.base import Force
from modelgen.elements.coupling import DcMotor
from modelgen.elements.electrical import CircuitElement, Resistor
from modelgen.elements.pathway import DELTA
from modelgen.errors import SpecError
from modelgen.expr import symbols
from modelgen.expr.printer import to_text
from modelgen.laws.circuit.graph import Branch, Circuit, Loop
from modelgen.laws.circuit.part import CircuitPart, free_name, rate_name
from modelgen.laws.circuit.system import Source, Store, Unknown, linear_combination
from modelgen.laws.derivation import Balance
from modelgen.spec.model import Coordinate

CHARGE = symbols.signal(DELTA, 0)  # a current law's variable: the voltage


def loop_part(
    circuit: Circuit, loops: list[Loop], coordinates: list[Coordinate], taken: set[str]
) -> CircuitPart:
    unknown_loops = [loop for loop in loops if loop.link.letter != "I"]
    for loop in unknown_loops:
        _check_current_laws(loop)
    source_loops = [loop for loop in loops if loop.link.letter == "I"]
    bound = _bind(unknown_loops, coordinates)
    taken = set(taken) | {c.name for c in coordinates}
    unknowns: list[Unknown] = []
    oriented: list[Loop] = []
    for number, loop in enumerate(unknown_loops, start=1):
        coordinate = bound.get(loop.number)
        loop = Loop(number, loop.link, loop.branches)
        loop = _orient(loop, coordinate)
        oriented.append(loop)
        origin = f"loop {number} ({loop.names()})"
        if coordinate is not None:
            name, loc = coordinate.name, coordinate.loc
            description = coordinate.description or f"charge of {origin}"
        else:
            name = free_name([f"q{number}", f"q_loop{number}"], taken)
            loc, description = loop.link.element.loc, f"charge of {origin}"
        taken.add(name)
        rate = coordinate.velocity if coordinate is not None and coordinate.velocity else ""
        unknowns.append(
            Unknown(
                name,
                "electrical",
                "charge",
                origin,
                loc,
                description,
                inertial=any(b.letter == "L" for b, _ in loop.branches),
                rate=rate or free_name([rate_name(name, "q", "i")], taken | {name}),
                rate_what="current",
                declared_rate=bool(rate),
            )
        )
    sources = []
    for loop in source_loops:
        name = free_name([f"q_{loop.link.name}", f"q_{loop.link.name}_source"], taken)
        taken.add(name)
        value = loop.link.element.value  # type: ignore[attr-defined]
        sources.append(
            (
                name,
                loop,
                Source(
                    name, value, "charge", f"current source {loop.link.name}", loop.link.element.loc
                ),
            )
        )
    combos: dict[int, dict[str, sympy.Expr]] = {}
    for unknown, loop in zip(unknowns, oriented):
        for branch, sign in loop.branches:
            combos.setdefault(branch.index, {})[unknown.name] = sympy.Integer(sign)
    for name, loop, _ in sources:
        for branch, sign in loop.branches:
            combos.setdefault(branch.index, {})[name] = sympy.Integer(sign)
    drops = {
        b.index: _drop(b, combos.get(b.index, {})) for b in circuit.branches if b.letter != "I"
    }
    residuals, balances = [], []
    for unknown, loop in zip(unknowns, oriented):
        ordered = sorted(loop.branches, key=lambda item: item[0].index)
        forces = tuple(
            Force(unknown.name, sign * drops[b.index], b.element.label, b.element.kind)
            for b, sign in ordered
        )
        residuals.append(sympy.Add(*(force.value for force in forces)))
        balances.append(
            Balance(
                unknown.name,
                f"loop {loop.number}",
                f"Kirchhoff's voltage law around {unknown.origin}: the voltage drops sum to zero",
                forces,
                sympy.S.Zero,
                "voltage",
            )
        )
    stores = tuple(Store(b.name, "C", combos.get(b.index, {})) for b in circuit.of("C"))
    quantities = _quantities(circuit, combos, drops, [loop for _, loop, _ in sources])
    armature = {b.name: linear_combination(combos.get(b.index, {}), 1) for b in circuit.of("M")}
    notes = tuple(
        f"the loop of current source {loop.link.name} ({loop.names()}) carries its "
        f"known current: its charge {name} ({name}' = {to_text(source.value)}) needs no "
        "KVL equation"
        for name, loop, source in sources
    )
    return CircuitPart(
        tuple(unknowns),
        tuple(residuals),
        tuple(balances),
        stores,
        tuple(source for _, _, source in sources),
        quantities,
        armature,
        notes,
    )


def _check_current_laws(loop: Loop) -> None:
    """KVL around a loop without an inductor holds no derivative of its current: a resistor's
    current law i = g(v) on it, even inverted to v = R(i), leaves that current inside R, which
    the loop method cannot solve for."""
    if any(b.letter == "L" for b, _ in loop.branches):
        return
    for branch, _ in loop.branches:
        element = branch.element
        if isinstance(element, Resistor) and element.current_law is not None:
            if sympy.diff(element.current_law, CHARGE, 2) == 0:
                continue  # a linear conductance
            raise SpecError(
                f"{element.label} lies on loop {loop.number} ({loop.names()}), which has no "
                "inductor: KVL there holds its current only inside the inverse of its law, "
                "which the loop method cannot solve for; use method: node, or variables: "
                "element or node",
                element.loc,
            )


def _bind(loops: list[Loop], coordinates: list[Coordinate]) -> dict[int, Coordinate]:
    """Declared loop charges: by the element their body names, else in loop order."""
    bound: dict[int, Coordinate] = {}
    free = []
    names = {branch.name for loop in loops for branch, _ in loop.branches}
    for coordinate in coordinates:
        if coordinate.body not in names:
            free.append(coordinate)
            continue
        passing = [
            loop for loop in loops if any(b.name == coordinate.body for b, _ in loop.branches)
        ]
        if len(passing) != 1 or passing[0].number in bound:
            where = ", ".join(f"loop {loops.index(p) + 1} ({p.names()})" for p in passing)
            raise SpecError(
                f"coordinate '{coordinate.name}' names {coordinate.body} as its loop, "
                f"but {coordinate.body} lies on {where or 'no loop'}; name an "
                "element only one loop passes through (its link)",
                coordinate.loc,
            )
        bound[passing[0].number] = coordinate
    rest = [loop for loop in loops if loop.number not in bound]
    if len(free) > len(rest):
        extra = free[len(rest)]
        raise SpecError(
            f"the circuit has {len(loops)} independent loop(s), so coordinate "
            f"'{extra.name}' is one loop charge too many",
            extra.loc,
        )
    for coordinate, loop in zip(free, rest):
        bound[loop.number] = coordinate
    return bound


def _orient(loop: Loop, coordinate: Coordinate | None) -> Loop:
    if coordinate is not None:
        for branch, sign in loop.branches:
            if branch.name == coordinate.body:
                return loop if sign > 0 else loop.flipped()
    sources = sorted((b.index, s) for b, s in loop.branches if b.letter == "V")
    if sources and sources[0][1] > 0:
        return loop.flipped()
    return loop


def _drop(branch: Branch, combo: dict[str, sympy.Expr]) -> sympy.Expr:
    """The voltage across a branch (n1 minus n2) in the loop charges."""
    element: CircuitElement = branch.element
    if isinstance(element, DcMotor):
        return element.back_emf()
    if branch.letter == "V":
        return element.value  # type: ignore[attr-defined]
    charge, current, rate = (linear_combination(combo, k) for k in range(3))
    return element.voltage(charge, current, rate)


def _quantities(
    circuit: Circuit,
    combos: dict[int, dict[str, sympy.Expr]],
    drops: dict[int, sympy.Expr],
    source_loops: list[Loop],
) -> dict[str, sympy.Expr]:
    values: dict[str, sympy.Expr] = {}
    for branch in circuit.branches:
        combo = combos.get(branch.index, {})
        element = branch.element
        if branch.letter != "I":
            values[f"i_{branch.name}"] = linear_combination(combo, 1)
        if branch.letter not in "VI":
            values[f"v_{branch.name}"] = drops[branch.index]
        if branch.letter == "C":
            values[f"q_{branch.name}"] = linear_combination(combo, 0)
        if isinstance(element, DcMotor):
            values[f"tau_{branch.name}"] = element.Kt * linear_combination(combo, 1)
    for loop in source_loops:
        # KVL around the source's own loop gives the voltage across it.
        values[f"v_{loop.link.name}"] = -sympy.Add(
            *(sign * drops[b.index] for b, sign in loop.branches[1:])
        )
    return values
