"""Newton's second law: for each body, the sum of forces (torques) equals m q'' (J θ'')."""

from __future__ import annotations

import sympy

from modelgen.elements.base import Force, MechanicalElement
from modelgen.errors import SpecError
from modelgen.expr import fast
from modelgen.laws.derivation import Balance, Derivation
from modelgen.laws.inertia import inertia_side, positions_of, uncoupled_note
from modelgen.laws.signs import element_loads, explained, line_conventions
from modelgen.laws.velocity import in_velocity
from modelgen.spec.model import Spec


def newton(spec: Spec) -> Derivation:
    inertias = {c.name: c.inertia for c in spec.coordinates}
    by_body: dict[str, list[Force]] = {c.name: [] for c in spec.coordinates}
    by_name = {c.name: c for c in spec.coordinates}
    explain = explained(spec.elements, by_name)
    for element in spec.elements:
        assert isinstance(element, MechanicalElement)
        for force in element_loads(element, inertias, by_name, explain):
            by_body[force.on].append(force)
    balances = []
    residuals = []
    notes = []
    definitions = {p.symbol: p.definition for p in spec.parameters if p.definition is not None}
    positions = positions_of(spec.coordinates)
    for coordinate in spec.coordinates:
        forces = tuple(by_body[coordinate.name])
        inertia = coordinate.inertia
        if inertia is None and not forces:
            raise SpecError(
                f"coordinate '{coordinate.name}' has no inertia and no element acts "
                "on it: give the body an inertia or connect it",
                coordinate.loc,
            )
        rotational = coordinate.domain == "rotational"
        quantity = "torque" if rotational else "force"
        sigma = "sum of torques" if rotational else "sum of forces"
        inertia_term, law, note = inertia_side(coordinate, positions, sigma, definitions)
        if note:
            notes.append(note)
        balances.append(
            Balance(coordinate.name, coordinate.body, law, forces, inertia_term, quantity)
        )
        residuals.append(_residual(inertia_term, [force.value for force in forces]))
    uncoupled = uncoupled_note(spec.coordinates, residuals)
    if uncoupled:
        notes.append(uncoupled)
    derivation = Derivation(
        spec,
        "Newton's second law",
        tuple(c.name for c in spec.coordinates),
        tuple(residuals),
        tuple(balances),
        tuple((o.name, o.expr) for o in spec.outputs),
        tuple(notes),
        conventions=line_conventions(spec.elements, spec.coordinates),
    )
    return in_velocity(derivation)


def _residual(inertia_term: sympy.Expr, forces: list[sympy.Expr]) -> sympy.Expr:
    """inertia_term - (the sum of the forces): one sum of the negated loads when none of them
    combine (k2 (x2 - x1) and b2 (x2' - x1') of a chain), else sympy's own evaluation."""
    terms = [inertia_term, *(term for force in forces for term in fast.negated_terms(force))]
    built = fast.try_add(terms)
    return inertia_term - sympy.Add(*forces) if built is None else built
