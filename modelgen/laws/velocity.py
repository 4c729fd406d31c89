"""Write a body in its velocity when its position never enters the model (cruise control)."""

from __future__ import annotations

from dataclasses import replace

from modelgen.expr import fast, symbols
from modelgen.expr.namespace import RESERVED
from modelgen.expr.printer import to_display
from modelgen.laws.derivation import Derivation

_DEFAULT_RATE = {"translational": "v", "rotational": "omega", "electrical": "i"}


def in_velocity(derivation: Derivation) -> Derivation:
    """Replace q', q'' by v, v' for each unknown q whose position appears nowhere."""
    spec = derivation.spec
    taken = set(spec.namespace.names()) | set(RESERVED)
    expressions = [*derivation.residuals, *(expr for _, expr in derivation.outputs)]
    present = set().union(*(fast.free_symbols(expr) for expr in expressions))
    unknowns = list(derivation.unknowns)
    mapping = {}
    meanings = dict(derivation.meanings)
    notes = list(derivation.notes)
    for index, name in enumerate(derivation.unknowns):
        position = symbols.signal(name)
        if position in present:
            continue
        coordinate = spec.coordinate(name)
        rate = coordinate.velocity or _rate_name(name, coordinate.domain, taken)
        taken.add(rate)
        for order in range(1, 10):
            mapping[symbols.signal(name, order)] = symbols.signal(rate, order - 1)
        unknowns[index] = rate
        meanings[rate] = f"{name}'"
        what = {"rotational": "angle", "electrical": "charge"}.get(coordinate.domain, "position")
        notes.append(
            f"{name} never enters the equations (no spring acts on it), so the model is "
            f"written in the {'rate' if what != 'position' else 'velocity'} "
            f"{rate} = {name}' and needs no {what} state"
        )
    if not mapping:
        return derivation
    renamed = dict(zip(derivation.unknowns, unknowns))
    balances = tuple(
        replace(
            balance,
            inertia_term=balance.inertia_term.xreplace(mapping),
            law=balance.law.replace(
                to_display(balance.inertia_term), to_display(balance.inertia_term.xreplace(mapping))
            ),
            coordinate=renamed[balance.coordinate],
            forces=tuple(
                replace(force, value=force.value.xreplace(mapping)) for force in balance.forces
            ),
        )
        for balance in derivation.balances
    )
    return replace(
        derivation,
        unknowns=tuple(unknowns),
        balances=balances,
        residuals=tuple(r.xreplace(mapping) for r in derivation.residuals),
        outputs=tuple((n, e.xreplace(mapping)) for n, e in derivation.outputs),
        meanings=meanings,
        notes=tuple(notes),
    )


def _rate_name(name: str, domain: str, taken: set[str]) -> str:
    base = _DEFAULT_RATE.get(domain, "v")
    for candidate in (base, f"{base}_{name}", f"{name}_dot"):
        if candidate not in taken:
            return candidate
    return f"{name}_rate"
