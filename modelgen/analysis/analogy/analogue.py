"""Analogous systems (Lecture 2 §9, Table 3, the force-voltage analogy): the same structure in
another domain.

The analogue is a spec record (``SpecDocument``, written as YAML by ``spec.writer``) built from
the source's elements: a mechanical target gets the same elements under their rotational or
translational names; an electrical target gets the series-loop circuit when the circuit
elements are registered, otherwise its ODEs written out (``equations:``). A spring k becomes a
capacitor C = 1/k.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy

from modelgen.analysis.analogy.analogue_spec import analogue_document
from modelgen.analysis.analogy.table import (
    COORDINATE,
    DOMAINS,
    ROLES,
    AnalogyError,
    check_circuit,
    in_coordinates,
    parameter_roles,
    rename,
)
from modelgen.analysis.model import Model
from modelgen.errors import Location
from modelgen.expr import symbols
from modelgen.spec.writer import SpecDocument


@dataclass(frozen=True)
class Analogy:
    source: str
    target: str
    names: dict[str, str]  # source name -> analogue name (parameters, coordinates, rates)
    symbols: dict[sympy.Basic, sympy.Expr]  # source symbol -> its analogue (k -> 1/C)
    spec: SpecDocument  # the analogue, as a spec to write (spec.writer.spec_yaml)


class TargetError(AnalogyError):
    """A target domain the model has no analogue in (no location: the caller knows where the
    target was written)."""


def source_domain(model: Model) -> str:
    kinds = {type(e).domain for e in model.spec.elements}
    if kinds == {"electrical"}:
        return "electrical"
    domains = {c.domain for c in model.spec.coordinates}
    if kinds == {"mechanical"} and len(domains) == 1 and domains <= {"translational", "rotational"}:
        return domains.pop()
    what = (
        f"coordinates of the domains {', '.join(sorted(domains))}"
        if kinds
        else "no elements (it gives its equations directly)"
    )
    raise AnalogyError(
        "an analogue is made from a translational, rotational or series-circuit "
        f"model of elements (Table 3); this spec has {what}",
        Location(model.spec.file),
    )


def analog(model: Model, target: str) -> Analogy:
    if target not in DOMAINS:
        raise TargetError(f"the target domain must be one of {', '.join(DOMAINS)}, not '{target}'")
    source = source_domain(model)
    if source == target:
        raise TargetError(f"the model is already {target}; choose another domain")
    spec = model.spec
    if source == "electrical":
        check_circuit(model)
    roles = parameter_roles(model)
    names: dict[str, str] = {}
    mapping: dict[sympy.Basic, sympy.Expr] = {}
    taken = {p.name for p in spec.parameters if p.name not in roles}
    taken |= {q.name for q in (*spec.inputs, *spec.disturbances)} | {o.name for o in spec.outputs}
    for parameter in spec.parameters:
        role = roles.get(parameter.name)
        if role is None:
            if target == "electrical":
                raise AnalogyError(
                    f"parameter '{parameter.name}' has no electrical analogue in "
                    "Table 3 (only inertias, dampers and springs do)",
                    parameter.loc,
                )
            continue
        new = rename(parameter.name, ROLES[role][source][0], ROLES[role][target][0], taken)
        names[parameter.name] = new
        taken.add(new)
        symbol = (
            symbols.varying_parameter(new) if parameter.time_varying else symbols.parameter(new)
        )
        # k <-> 1/C: the stiffness is inverted whenever one side is the circuit.
        mapping[parameter.symbol] = (
            1 / symbol if role == "stiffness" and "electrical" in (source, target) else symbol
        )
    several = len(spec.coordinates) > 1
    rates = {m.rstrip("'"): r for r, m in model.derivation.meanings.items()}
    for index, coordinate in enumerate(spec.coordinates, 1):
        base, rate = COORDINATE[target][:2]
        suffix = str(index) if several else ""
        names[coordinate.name] = base + suffix
        if coordinate.velocity:
            names[coordinate.velocity] = rate + suffix
        shift = 0
        if coordinate.name in rates and target == "electrical":
            # Written in its rate (cruise control): the circuit's unknown is the current.
            names[coordinate.name] = names[rates[coordinate.name]] = rate + suffix
            shift = 1
        for order in range(shift, 10):
            mapping[symbols.signal(coordinate.name, order)] = symbols.signal(
                names[coordinate.name], order - shift
            )
    # A body written in its velocity (v = x'): its rate is the analogue coordinate's rate.
    for rate_name, meaning in model.derivation.meanings.items():
        base = meaning.rstrip("'")
        if base in names:
            for order in range(9):
                mapping[symbols.signal(rate_name, order)] = mapping[
                    symbols.signal(base, order + len(meaning) - len(base))
                ]
    document = analogue_document(model, source, target, names, mapping, roles)
    return Analogy(source, target, names, mapping, document)


def same_structure(source: Model, analogue: Model, analogy: Analogy) -> bool:
    """True when every governing equation of the analogue is the source's, term for term,
    under the analogy's renaming (k -> 1/C included)."""
    if len(source.derivation.residuals) != len(analogue.derivation.residuals):
        return False
    for mine, theirs in zip(source.derivation.residuals, analogue.derivation.residuals):
        left = in_coordinates(source, mine).xreplace(analogy.symbols)
        right = in_coordinates(analogue, theirs)
        if sympy.expand(left - right) != 0 and sympy.expand(left + right) != 0:
            return False
    return True
