"""Analogous systems (Lecture 2 §9, Table 3, the force-voltage analogy): the same structure in
another domain. m ↔ J ↔ L, b ↔ b_θ ↔ R, k ↔ k_θ ↔ 1/C, q ↔ θ ↔ q_e, F ↔ τ ↔ v.

The analogue is written as a spec (YAML text) from the source's elements: a mechanical target
gets the same elements under their rotational or translational names; an electrical target
gets the series-loop circuit when the circuit elements are registered, otherwise its ODEs
written out (``equations:``). A spring k becomes a capacitor C = 1/k.
"""

from __future__ import annotations

import json
from dataclasses import dataclass

import sympy

from modelgen.analysis.model import Model
from modelgen.analysis.terms import join_terms
from modelgen.elements.base import Element
from modelgen.errors import Location, ModelgenError
from modelgen.expr import symbols
from modelgen.expr.printer import SyntaxPrinter, to_text

DOMAINS = ("translational", "rotational", "electrical")
# Per role: the names (longest first), unit and description in each domain.
ROLES: dict[str, dict[str, tuple[tuple[str, ...], str, str]]] = {
    "inertia": {
        "translational": (("m",), "kg", "mass"),
        "rotational": (("J",), "kg*m^2", "rotational inertia"),
        "electrical": (("L",), "H", "inductance"),
    },
    "damping": {
        "translational": (("b", "c"), "N*s/m", "viscous damping coefficient"),
        "rotational": (("b_theta", "b", "c"), "N*m*s/rad", "rotational damping coefficient"),
        "electrical": (("R",), "ohm", "resistance"),
    },
    "stiffness": {
        "translational": (("k",), "N/m", "spring stiffness"),
        "rotational": (("k_theta", "k"), "N*m/rad", "torsional stiffness"),
        "electrical": (("C",), "F", "capacitance"),
    },
}
COORDINATE = {
    "translational": ("q", "v", "m", "displacement"),
    "rotational": ("theta", "omega", "rad", "angle"),
    "electrical": ("q_e", "i", "C", "charge"),
}
EFFORT = {
    "translational": ("N", "force"),
    "rotational": ("N*m", "torque"),
    "electrical": ("V", "voltage"),
}
ELEMENT_NAMES = {
    "translational": {"spring": "spring", "damper": "damper", "force": "force"},
    "rotational": {"spring": "torsional_spring", "damper": "rotational_damper", "force": "torque"},
}
_ROLE_FIELD = {
    ("spring", "k"): "stiffness",
    ("damper", "b"): "damping",
    ("inductor", "L"): "inertia",
    ("resistor", "R"): "damping",
    ("capacitor", "C"): "stiffness",
}
_CIRCUIT_KINDS = ("resistor", "inductor", "capacitor", "voltage_source")


class AnalogyError(ModelgenError):
    pass


@dataclass(frozen=True)
class Analogy:
    source: str
    target: str
    names: dict[str, str]  # source name -> analogue name (parameters, coordinates, rates)
    symbols: dict[sympy.Basic, sympy.Expr]  # source symbol -> its analogue (k -> 1/C)
    yaml: str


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
        raise AnalogyError(
            f"--to must be one of {', '.join(DOMAINS)}, not '{target}'", Location("--to")
        )
    source = source_domain(model)
    if source == target:
        raise AnalogyError(
            f"the model is already {target}; choose another domain", Location("--to")
        )
    spec = model.spec
    if source == "electrical":
        _check_circuit(model)
    roles = _parameter_roles(model)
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
        new = _rename(parameter.name, ROLES[role][source][0], ROLES[role][target][0], taken)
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
    from modelgen.analysis.analogy.writer import write_spec

    text = write_spec(model, source, target, names, mapping, roles)
    return Analogy(source, target, names, mapping, text)


def _check_circuit(model: Model) -> None:
    """Only the series-loop elements of Table 3 have mechanical twins."""
    for element in model.spec.elements:
        kind = element_kind(element)
        if kind not in _CIRCUIT_KINDS or getattr(element, "law", None) is not None:
            raise AnalogyError(
                f"a {element.type_name} has no mechanical analogue in the "
                "force-voltage analogy of Table 3 (only linear R, L, C and "
                "voltage sources do)",
                element.loc,
            )


def _parameter_roles(model: Model) -> dict[str, str]:
    """Which parameters play the roles of Table 3: inertias, dampers' b, springs' k."""
    roles: dict[str, str] = {}
    by_symbol = {p.symbol: p.name for p in model.spec.parameters}

    def claim(expr: sympy.Expr | None, role: str, where: Location) -> None:
        if expr is None:
            return
        for atom in expr.free_symbols | expr.atoms(sympy.Function):
            name = by_symbol.get(atom)
            if name is None:
                continue
            if roles.setdefault(name, role) != role:
                raise AnalogyError(
                    f"parameter '{name}' plays two roles ({roles[name]} and "
                    f"{role}); the analogy maps each parameter to one",
                    where,
                )

    for coordinate in model.spec.coordinates:
        claim(coordinate.inertia, "inertia", coordinate.loc)
    for element in model.spec.elements:
        for (kind, field), role in _ROLE_FIELD.items():
            if getattr(type(element), "kind", "") == kind:
                claim(getattr(element, field, None), role, element.loc)
    return roles


def _rename(
    name: str, source_letters: tuple[str, ...], target_letters: tuple[str, ...], taken: set[str]
) -> str:
    """m1 -> J1, b_theta -> R, k_s -> k_theta_s; a clash or an unusual name keeps the old name
    as a suffix (M -> J_M)."""
    letter = target_letters[0]
    suffix = next(
        (
            name[len(s) :]
            for s in source_letters
            if name.startswith(s) and (len(name) == len(s) or not name[len(s)].isalpha())
        ),
        None,
    )
    candidate = letter + suffix if suffix is not None else f"{letter}_{name}"
    if candidate in taken:
        candidate = f"{letter}_{name}"
    while candidate in taken:
        candidate += "_"
    return candidate


def equations_text(
    model: Model, mapping: dict[sympy.Basic, sympy.Expr], unknowns: list[str]
) -> list[str]:
    """The source's ODEs under the analogy, in parseable syntax: L*q_e'' + R*q_e' + q_e/C = u."""
    from modelgen.analysis.canonical import canonical
    from modelgen.analysis.variables import Variables

    variables = model.variables
    renamed = Variables(tuple(unknowns), variables.inputs, variables.disturbances, variables.orders)
    printer = SyntaxPrinter(display=False)
    lines = []
    for index, residual in enumerate(model.derivation.residuals):
        ode = canonical(residual.xreplace(mapping), index, renamed)
        lines.append(f"{join_terms(ode.lhs, printer)} = {join_terms(ode.rhs, printer)}")
    return lines


def quoted(text: str) -> str:
    """A YAML double-quoted scalar (JSON's string syntax is valid YAML)."""
    return json.dumps(text, ensure_ascii=False)


def expr_text(expr: sympy.Expr, mapping: dict[sympy.Basic, sympy.Expr]) -> str:
    return to_text(expr.xreplace(mapping))


def element_kind(element: Element) -> str:
    return str(getattr(type(element), "kind", element.type_name))


def _in_coordinates(model: Model, expr: sympy.Expr) -> sympy.Expr:
    """Rates written for a body (v, ω) back as derivatives of its coordinate (x', θ')."""
    mapping = {}
    for rate, meaning in model.derivation.meanings.items():
        base = meaning.rstrip("'")
        if base == rate:
            continue
        for order in range(9):
            mapping[symbols.signal(rate, order)] = symbols.signal(
                base, order + len(meaning) - len(base)
            )
    return expr.xreplace(mapping) if mapping else expr


def same_structure(source: Model, analogue: Model, analogy: Analogy) -> bool:
    """True when every governing equation of the analogue is the source's, term for term,
    under the analogy's renaming (k -> 1/C included)."""
    if len(source.derivation.residuals) != len(analogue.derivation.residuals):
        return False
    for mine, theirs in zip(source.derivation.residuals, analogue.derivation.residuals):
        left = _in_coordinates(source, mine).xreplace(analogy.symbols)
        right = _in_coordinates(analogue, theirs)
        if sympy.expand(left - right) != 0 and sympy.expand(left + right) != 0:
            return False
    return True
