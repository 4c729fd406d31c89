"""Analogous systems (Lecture 2 §9, Table 3 grown to five domains, the force-voltage analogy):
the same structure in another domain.

The analogue is a spec record (``SpecDocument``, written as YAML by ``spec.writer``) built from
the source's elements: a mechanical target gets the same elements under their rotational or
translational names; an electrical target gets the series-loop circuit when the circuit
elements are registered, otherwise its ODEs written out (``equations:``); a fluid or thermal
target of a mechanical model gets its ODEs in volume or heat. A spring k becomes a capacitance
C = 1/k. Between the networks (electrical, fluid, thermal) the graph is kept, element for
element (``network.py``); a fluid or thermal network reaches a mechanical domain through its
electrical analogue in loop charges.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import sympy

from modelgen.analysis.analogy.analogue_spec import analogue_document
from modelgen.analysis.analogy.definitions import absorb, made_of
from modelgen.analysis.analogy.network import network_document, signal_mapping
from modelgen.analysis.analogy.table import (
    COORDINATE,
    DOMAINS,
    MECHANICAL,
    NETWORKS,
    NO_THERMAL_INERTANCE,
    AnalogyError,
    check_circuit,
    in_coordinates,
    parameter_roles,
    rename,
    role_names,
)
from modelgen.analysis.model import Model
from modelgen.errors import Location
from modelgen.expr import symbols
from modelgen.expr.printer import to_text
from modelgen.spec.writer import SpecDocument, spec_yaml


@dataclass(frozen=True)
class Analogy:
    source: str
    target: str
    names: dict[str, str]  # source name -> analogue name (parameters, coordinates, rates)
    symbols: dict[sympy.Basic, sympy.Expr]  # source symbol -> its analogue (k -> 1/C)
    spec: SpecDocument  # the analogue, as a spec to write (spec.writer.spec_yaml)
    analogy: str = "force-voltage"  # which analogy: "force-voltage", or "effort-effort"
    compared: Model | None = None  # the source re-derived in the analogue's variables, if not it


class TargetError(AnalogyError):
    """A target domain the model has no analogue in (no location: the caller knows where the
    target was written)."""


def source_domain(model: Model) -> str:
    kinds = {type(e).domain for e in model.spec.elements}
    if len(kinds) == 1 and kinds <= set(NETWORKS):
        return kinds.pop()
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
        f"model of elements, or a fluid or thermal network (Table 3); this spec has {what}",
        Location(model.spec.file),
    )


def analog(model: Model, target: str) -> Analogy:
    if target not in DOMAINS:
        raise TargetError(f"the target domain must be one of {', '.join(DOMAINS)}, not '{target}'")
    source = source_domain(model)
    if source == target:
        raise TargetError(f"the model is already {target}; choose another domain")
    given = model
    if source == "electrical" and target in MECHANICAL:
        check_circuit(model)
        model = _in_charge_variables(model)
    if source in ("fluid", "thermal") and target in MECHANICAL:
        return _through_circuit(model, source, target)
    spec = model.spec
    roles = parameter_roles(model)
    if target == "thermal":
        _check_thermal(model, source, roles)
    network = source in NETWORKS and target in NETWORKS
    names: dict[str, str] = {}
    mapping: dict[sympy.Basic, sympy.Expr] = {}
    taken = {p.name for p in spec.parameters if p.name not in roles}
    taken |= {q.name for q in (*spec.inputs, *spec.disturbances)} | {o.name for o in spec.outputs}
    factors = made_of(model, roles)
    inside = {str(base) for powers in factors.values() for base in powers}
    for parameter in spec.parameters:
        role = roles.get(parameter.name)
        if role is None and parameter.name in inside:
            continue
        if role is None:
            if target in NETWORKS and not network:
                raise AnalogyError(
                    f"parameter '{parameter.name}' has no {target} analogue in "
                    "Table 3 (only inertias, dampers and springs do)",
                    parameter.loc,
                )
            continue
        source_names = role_names(role, source)[0]
        new = rename(parameter.name, source_names, role_names(role, target)[0], taken)
        names[parameter.name] = new
        taken.add(new)
        symbol = (
            symbols.varying_parameter(new) if parameter.time_varying else symbols.parameter(new)
        )
        # k <-> 1/C: the stiffness is inverted whenever one side is a network.
        inverted = role == "stiffness" and (source in MECHANICAL) != (target in MECHANICAL)
        mapping[parameter.symbol] = 1 / symbol if inverted else symbol
    absorb(model, factors, roles, mapping)
    if network:
        compared = _in_element_variables(model)
        mapping.update(signal_mapping(compared, source, target))
        document = network_document(compared, source, target, names, mapping, roles)
        return Analogy(
            source,
            target,
            names,
            mapping,
            document,
            "effort-effort",
            compared if compared is not model else None,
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
        if coordinate.name in rates and target in NETWORKS:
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
    charged = model if model is not given else None
    return Analogy(source, target, names, mapping, document, compared=charged)


def _check_thermal(model: Model, source: str, roles: dict[str, str]) -> None:
    """A mass, an inertia, an inductance or an inertance has no thermal twin."""
    why = ", so a second-order mechanical system has none" if source in MECHANICAL else ""
    for parameter in model.spec.parameters:
        if roles.get(parameter.name) == "inertia":
            raise AnalogyError(
                NO_THERMAL_INERTANCE.format(what=f"{ROLE_WORDS[source]} {parameter.name}", why=why),
                parameter.loc,
            )
    for coordinate in model.spec.coordinates:
        if coordinate.inertia is not None:
            what = f"the inertia {to_text(coordinate.inertia)} of {coordinate.name}"
            raise AnalogyError(NO_THERMAL_INERTANCE.format(what=what, why=why), coordinate.loc)


ROLE_WORDS = {
    "translational": "the mass",
    "rotational": "the inertia",
    "electrical": "the inductance",
    "fluid": "the inertance",
}


def _in_element_variables(model: Model) -> Model:
    """A circuit in loop charges re-derived in element variables (capacitor voltages and
    inductor currents): the fluid and thermal networks have no charge variables."""
    from modelgen.analysis.model import analyse
    from modelgen.laws import derive

    spec = model.spec
    if spec.variables in ("element", "node") or type(spec.elements[0]).domain != "electrical":
        return model
    return analyse(derive(replace(spec, variables="element", coordinates=())))


def _through_circuit(model: Model, source: str, target: str) -> Analogy:
    """A fluid or thermal network's mechanical analogue: its electrical analogue (the same
    graph) in loop charges, then that circuit's by the force-voltage analogy. The comparison is
    with the circuit in loop charges (the fluid and thermal networks have no charge variables)."""
    from modelgen.analysis.model import analyse
    from modelgen.laws import derive
    from modelgen.spec.load import load_spec_tree
    from modelgen.spec.yamltree import load_tree

    check_circuit(model, source)
    first = analog(model, "electrical")
    written = spec_yaml(replace(first.spec, variables=None))
    where = f"<the electrical analogue of {model.spec.name}>"
    circuit = analyse(derive(load_spec_tree(load_tree(written, where), where)))
    second = analog(circuit, target)
    names = {old: second.names.get(new, new) for old, new in first.names.items()}
    mapping = dict(second.symbols)
    by_name = {p.name: p.symbol for p in model.spec.parameters}
    for old in first.names:
        mapping[by_name[old]] = first.symbols[by_name[old]].xreplace(second.symbols)
    pairs = ", ".join(f"{old} -> {to_text(mapping[by_name[old]])}" for old in first.names)
    comments = (
        f"The {target} analogue of {model.spec.name} through its electrical analogue in loop "
        "charges (Lecture 2, Table 3: force-voltage analogy).",
        f"Written by 'modelgen analog'; {pairs}.",
    )
    back = {new: old for old, new in first.names.items()}
    parameters = []
    for name, values in second.spec.parameters:
        text: object = dict(values).get("description")
        for new, old in back.items():
            if isinstance(text, str) and text.endswith(f" is the analogue of {new}"):
                text = text[: -len(new)] + old
                break
        parameters.append((name, tuple((k, text if k == "description" else v) for k, v in values)))
    document = replace(
        second.spec,
        comments=comments,
        name=f"{model.spec.name}_{target}",
        description=f"{target.capitalize()} analogue of {model.spec.name}",
        assumptions=(
            f"the {target} analogue of {model.spec.name} under Lecture 2, Table 3, through its "
            "electrical analogue in loop charges",
            *second.spec.assumptions[1:],
        ),
        parameters=tuple(parameters),
    )
    return Analogy(source, target, names, mapping, document, compared=circuit)


def _in_charge_variables(model: Model) -> Model:
    """A circuit in element or node variables re-derived in loop charges, which Table 3 maps to
    displacements (a capacitor's voltage is a spring's force, not a displacement)."""
    from modelgen.analysis.model import analyse
    from modelgen.laws import derive

    if model.spec.variables in ("", "charge"):
        return model
    return analyse(derive(replace(model.spec, variables="", coordinates=())))


def same_structure(source: Model, analogue: Model, analogy: Analogy) -> bool:
    """True when every governing equation of the analogue is the source's, term for term,
    under the analogy's renaming (k -> 1/C included); a circuit in loop charges is compared
    in the element variables its fluid or thermal analogue is written in."""
    source = analogy.compared or source
    if len(source.derivation.residuals) != len(analogue.derivation.residuals):
        return False
    for mine, theirs in zip(source.derivation.residuals, analogue.derivation.residuals):
        left = in_coordinates(source, mine).xreplace(analogy.symbols)
        right = in_coordinates(analogue, theirs)
        if sympy.expand(left - right) != 0 and sympy.expand(left + right) != 0:
            return False
    return True
