"""The mechanical side of a coupled model: Newton's law for each body (with the motor torques
on the rotors), and the kinematic constraints (gears, rack and pinion, lever) that eliminate a
coordinate by adding its balance, scaled by the ratio, to the coordinate it is tied to."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import replace

import sympy

from modelgen.elements.base import Force, MechanicalElement
from modelgen.elements.coupling import Constraint, DcMotor
from modelgen.elements.magnetic import Solenoid
from modelgen.errors import SpecError
from modelgen.expr import symbols
from modelgen.expr.printer import to_display, to_text
from modelgen.laws.circuit.system import System, Unknown, scaled
from modelgen.laws.derivation import Balance
from modelgen.laws.inertia import inertia_side, positions_of
from modelgen.laws.signs import element_loads, explained
from modelgen.laws.velocity import _rate_name
from modelgen.spec.direction import relative_sense
from modelgen.spec.model import Coordinate, Spec


def mechanical_part(
    spec: Spec, coordinates: list[Coordinate], armature: Mapping[str, sympy.Expr], taken: set[str]
) -> tuple[list[Unknown], list[sympy.Expr], list[Balance], list[str]]:
    inertias = {c.name: c.inertia for c in coordinates}
    by_body: dict[str, list[Force]] = {c.name: [] for c in coordinates}
    by_name = {c.name: c for c in coordinates}
    explain = explained(spec.elements, by_name)
    constrained = {
        end.name for e in spec.elements if isinstance(e, Constraint) for end in e.between
    }
    for element in spec.elements:
        if isinstance(element, DcMotor):
            if element.shaft not in by_body:
                raise SpecError(
                    f"the shaft of motor {element.name}, '{element.shaft}', is not "
                    "a mechanical coordinate",
                    element.loc,
                )
            torque = element.Kt * armature[element.name]
            by_body[element.shaft].append(
                Force(
                    element.shaft,
                    torque,
                    f"torque of motor {element.name} ({to_display(element.Kt)})",
                    element.kind,
                )
            )
        elif isinstance(element, Constraint):
            for force in element.loads(inertias):
                if force.on in by_body:
                    by_body[force.on].append(force)
        elif isinstance(element, Solenoid):
            if element.coordinate not in by_body:
                raise SpecError(
                    f"the coordinate of solenoid {element.name}, '{element.coordinate}', is "
                    "not a body coordinate",
                    element.loc,
                )
            by_body[element.coordinate].append(
                Force(
                    element.coordinate,
                    element.force(armature[element.name]),
                    f"magnetic force of solenoid {element.name} ((1/2) i^2 dL/d"
                    f"{element.coordinate})",
                    element.kind,
                )
            )
        elif isinstance(element, MechanicalElement):
            for force in element_loads(element, inertias, by_name, explain):
                if force.on not in by_body:
                    raise SpecError(
                        f"a {element.type_name} acts on '{force.on}', which is a "
                        "circuit coordinate, not a body",
                        element.loc,
                    )
                by_body[force.on].append(force)
    unknowns, residuals, balances = [], [], []
    notes: list[str] = []
    definitions = {p.symbol: p.definition for p in spec.parameters if p.definition is not None}
    taken = set(taken)
    positions = positions_of(coordinates)
    for coordinate in coordinates:
        forces = tuple(by_body[coordinate.name])
        inertia = coordinate.inertia
        if inertia is None and not forces and coordinate.name not in constrained:
            raise SpecError(
                f"coordinate '{coordinate.name}' has no inertia and no element acts "
                "on it: give the body an inertia or connect it",
                coordinate.loc,
            )
        rotational = coordinate.domain == "rotational"
        sigma = "sum of torques" if rotational else "sum of forces"
        inertia_term, law, note = inertia_side(coordinate, positions, sigma, definitions)
        if note:
            notes.append(note)
        balances.append(
            Balance(
                coordinate.name,
                coordinate.body,
                law,
                forces,
                inertia_term,
                "torque" if rotational else "force",
            )
        )
        residuals.append(inertia_term - sympy.Add(*(force.value for force in forces)))
        rate = coordinate.velocity or _rate_name(coordinate.name, coordinate.domain, taken)
        taken.add(rate)
        unknowns.append(
            Unknown(
                coordinate.name,
                "mechanical",
                "angle" if rotational else "position",
                coordinate.body or coordinate.name,
                coordinate.loc,
                coordinate.description,
                inertial=inertia is not None,
                rate=rate,
                rate_what="angular velocity" if rotational else "velocity",
                declared_rate=bool(coordinate.velocity),
            )
        )
    return unknowns, residuals, balances, notes


def constrain(
    system: System, constraints: list[Constraint], coordinates: Sequence[Coordinate] = ()
) -> System:
    """Eliminate one coordinate per constraint: x = c*y turns x's balance, times c, into part of
    y's (virtual work: the ideal constraint's internal force does no net work). A rigid link,
    a pulley and a two-armed lever read the ends' senses from the coordinates' directions."""
    tied: dict[str, tuple[sympy.Expr, str]] = {}
    by_name = {c.name: c for c in coordinates}

    def sense(a: str, b: str) -> int:
        if a not in by_name or b not in by_name:
            return 1
        return relative_sense(by_name[a].direction, by_name[b].direction)

    def resolve(name: str) -> tuple[sympy.Expr, str]:
        factor: sympy.Expr = sympy.S.One
        while name in tied:
            step, name = tied[name]
            factor *= step
        return factor, name

    for element in constraints:
        a, b, ratio = element.signed_relation(sense(*(end.name for end in element.between)))
        statement = f"{a} = {to_text(ratio * symbols.signal(b))}"
        kept = element.kept()
        gone, factor = (a, ratio) if kept == b else (b, 1 / ratio)
        for end in (a, b):
            if end not in system.names() and end not in tied:
                raise SpecError(
                    f"a {element.type_name} ties body coordinates; '{end}' is not one", element.loc
                )
        f_gone, root_gone = resolve(gone)
        f_kept, root_kept = resolve(kept)
        scale = sympy.simplify(factor * f_kept / f_gone)
        if root_gone == root_kept:
            if sympy.simplify(scale - 1) != 0:
                raise SpecError(
                    f"the {element.type_name} ({statement}) closes a loop of "
                    "constraints whose ratios disagree: the mechanism cannot move",
                    element.loc,
                )
            system = system.with_note(
                f"the {element.type_name} ({statement}) repeats "
                "what the other constraints already fix"
            )
            continue
        tied[root_gone] = (scale, root_kept)
        names = [u.name for u in system.unknowns]
        gone_index, kept_index = names.index(root_gone), names.index(root_kept)
        residuals = list(system.residuals)
        residuals[kept_index] = residuals[kept_index] + scale * residuals[gone_index]
        del residuals[gone_index]
        unknowns = [u for u in system.unknowns if u.name != root_gone]
        # A motor's armature flux Ke*theta (node method) follows the shaft it is tied to.
        stores = tuple(
            replace(store, combo=_retied(store.combo, root_gone, scale, root_kept))
            for store in system.stores
        )
        earlier = tuple(
            (name, ratio * scale, root_kept) if kept_name == root_gone else (name, ratio, kept_name)
            for name, ratio, kept_name in system.tied
        )
        system = replace(
            system,
            unknowns=tuple(unknowns),
            residuals=tuple(residuals),
            stores=stores,
            tied=(*earlier, (root_gone, scale, root_kept)),
        )
        system = system.substitute(scaled(root_gone, scale, root_kept))
        relation = to_text(scale * symbols.signal(root_kept))
        system = system.with_note(
            f"the {element.type_name.replace('_', ' ')} ({statement}) eliminates "
            f"{root_gone} = {relation}, and adds the balance of {root_gone}, times "
            f"{to_text(scale)}, to that of {root_kept} (the ideal constraint force does no net "
            "work)"
        )
        if element.kind in ("rigid_link", "pulley"):
            system = system.with_note(_moving_together(element, root_gone, root_kept, by_name))
    return system


def _moving_together(
    element: Constraint, gone: str, kept: str, coordinates: Mapping[str, Coordinate]
) -> str:
    """The rigid link's (pulley's) dependent store, said as for two capacitors in parallel."""
    masses = [coordinates[n].inertia for n in (kept, gone) if n in coordinates]
    present = [m for m in masses if m is not None]
    total = sympy.Add(*present)
    pulley = getattr(element, "inertia", None)
    radius = getattr(element, "radius", None)
    reflected = ""
    if pulley is not None and radius is not None:
        total += pulley / radius**2
        reflected = f" and the pulley's {to_text(pulley / radius**2)} reflected to the rope"
    what = "the rope makes them" if element.kind == "pulley" else "the link makes them"
    return (
        f"{what} one moving body: {kept} and {gone} carry one kinetic energy, not two (a "
        f"dependent store, as two capacitors in parallel are one), so their inertias add"
        f"{reflected}: {to_text(total)}"
    )


def _retied(
    combo: Mapping[str, sympy.Expr], gone: str, scale: sympy.Expr, kept: str
) -> dict[str, sympy.Expr]:
    result = {name: c for name, c in combo.items() if name != gone}
    if gone in combo:
        result[kept] = result.get(kept, 0) + scale * combo[gone]
    return {name: c for name, c in result.items() if c != 0}
