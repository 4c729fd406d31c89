"""Table 3 of Lecture 2, grown to five domains (the force-voltage analogy, effort for effort),
and what the analogue's builders share: the roles of parameters, the names in each domain, and
the source's ODEs under a renaming.
m ↔ J ↔ L ↔ I (inertance), b ↔ b_θ ↔ R ↔ R ↔ R, k ↔ k_θ ↔ 1/C ↔ 1/C ↔ 1/C,
q ↔ θ ↔ q_e ↔ V (volume) ↔ Q (heat), F ↔ τ ↔ v ↔ h (head) ↔ T (temperature).
The thermal domain has no inertance: nothing stores the momentum of a heat flow.
"""

from __future__ import annotations

import sympy

from modelgen.analysis.model import Model
from modelgen.analysis.terms import join_terms
from modelgen.elements.base import Element
from modelgen.errors import Location, ModelgenError
from modelgen.expr import symbols
from modelgen.expr.printer import SyntaxPrinter, to_text
from modelgen.spec.yamltree import article

DOMAINS = ("translational", "rotational", "electrical", "fluid", "thermal")
MECHANICAL = ("translational", "rotational")
NETWORKS = ("electrical", "fluid", "thermal")  # the domains of the circuit graph machinery
# Per role: the names (longest first), unit and description in each domain; None: no analogue.
ROLES: dict[str, dict[str, tuple[tuple[str, ...], str, str] | None]] = {
    "inertia": {
        "translational": (("m",), "kg", "mass"),
        "rotational": (("J",), "kg*m^2", "rotational inertia"),
        "electrical": (("L",), "H", "inductance"),
        "fluid": (("I",), "s^2/m^2", "fluid inertance (head units)"),
        "thermal": None,
    },
    "damping": {
        "translational": (("b", "c"), "N*s/m", "viscous damping coefficient"),
        "rotational": (("b_theta", "b", "c"), "N*m*s/rad", "rotational damping coefficient"),
        "electrical": (("R",), "ohm", "resistance"),
        "fluid": (("R",), "s/m^2", "fluid resistance (head units)"),
        "thermal": (("R",), "K/W", "thermal resistance"),
    },
    "stiffness": {
        "translational": (("k",), "N/m", "spring stiffness"),
        "rotational": (("k_theta", "k"), "N*m/rad", "torsional stiffness"),
        "electrical": (("C",), "F", "capacitance"),
        "fluid": (("C", "A"), "m^2", "fluid capacitance (a tank's cross-section, head units)"),
        "thermal": (("C",), "J/K", "thermal capacitance"),
    },
}
# The coordinate (displacement-like), its rate (flow-like), the coordinate's unit and word.
COORDINATE = {
    "translational": ("q", "v", "m", "displacement"),
    "rotational": ("theta", "omega", "rad", "angle"),
    "electrical": ("q_e", "i", "C", "charge"),
    "fluid": ("V", "q", "m^3", "volume"),
    "thermal": ("Q", "q", "J", "heat"),
}
# The effort: its unit and word, and the flow (the coordinate's rate): unit and word.
EFFORT = {
    "translational": ("N", "force"),
    "rotational": ("N*m", "torque"),
    "electrical": ("V", "voltage"),
    "fluid": ("m", "head"),
    "thermal": ("K", "temperature"),
}
FLOW = {
    "translational": ("m/s", "velocity"),
    "rotational": ("rad/s", "angular velocity"),
    "electrical": ("A", "current"),
    "fluid": ("m^3/s", "volume flow"),
    "thermal": ("W", "heat flow"),
}
# The momentum-like quantity (the integral of the effort) and its unit; None: no such store.
MOMENTUM = {
    "translational": ("p = m v", "N*s"),
    "rotational": ("J ω", "N*m*s"),
    "electrical": ("λ = L i", "Wb"),
    "fluid": ("Γ = I q", "m*s"),
    "thermal": None,
}
# A network's element and node quantities: effort and flow prefixes (v_R1, h_T1, T_Cb1).
PREFIXES = {"electrical": ("v", "i"), "fluid": ("h", "q"), "thermal": ("T", "q")}
ELEMENT_NAMES = {
    "translational": {"spring": "spring", "damper": "damper", "force": "force"},
    "rotational": {"spring": "torsional_spring", "damper": "rotational_damper", "force": "torque"},
}
# A network's element types by the branch letter of the circuit machinery, and the field of
# each value (None: the domain has no such element).
NETWORK_TYPES: dict[str, dict[str, tuple[str, str] | None]] = {
    "electrical": {
        "R": ("resistor", "R"),
        "L": ("inductor", "L"),
        "C": ("capacitor", "C"),
        "V": ("voltage_source", "value"),
        "I": ("current_source", "value"),
    },
    "fluid": {
        "R": ("laminar_resistance", "R"),
        "L": ("inertance", "I"),
        "C": ("tank", "C"),
        "V": ("pressure_source", "value"),
        "I": ("flow_source", "value"),
    },
    "thermal": {
        "R": ("thermal_resistance", "R"),
        "L": None,
        "C": ("thermal_capacitance", "C"),
        "V": ("temperature_source", "value"),
        "I": ("heat_source", "value"),
    },
}
_ROLE_FIELD = {
    ("spring", "k"): "stiffness",
    ("damper", "b"): "damping",
    ("inductor", "L"): "inertia",
    ("resistor", "R"): "damping",
    ("capacitor", "C"): "stiffness",
    ("tank", "C"): "stiffness",
    ("laminar_resistance", "R"): "damping",
    ("inertance", "I"): "inertia",
    ("thermal_capacitance", "C"): "stiffness",
    ("thermal_resistance", "R"): "damping",
}


def role_names(role: str, domain: str) -> tuple[tuple[str, ...], str, str]:
    """The names, unit and description of a role in a domain; the caller has refused a role
    the domain does not have (the thermal inertia)."""
    found = ROLES[role][domain]
    assert found is not None, (role, domain)
    return found


NO_THERMAL_INERTANCE = (
    "{what} has no thermal analogue in Table 3: the thermal domain has no inertance (nothing "
    "stores the momentum of a heat flow){why}"
)


class AnalogyError(ModelgenError):
    pass


def check_circuit(model: Model, domain: str = "electrical") -> None:
    """Only the series-loop elements of Table 3 have mechanical twins: linear R, L, C and
    effort sources (in a fluid or thermal network: its resistances, stores and effort sources)."""
    allowed = {kind[0] for letter, kind in NETWORK_TYPES[domain].items() if kind and letter != "I"}
    for element in model.spec.elements:
        kind = element_kind(element)
        if kind not in allowed or getattr(element, "law", None) is not None:
            raise AnalogyError(
                f"{article(element.type_name)} {element.type_name} has no mechanical analogue in "
                f"the force-voltage analogy of Table 3 (only {_SERIES_WORDS[domain]} do)",
                element.loc,
            )


_SERIES_WORDS = {
    "electrical": "linear R, L, C and voltage sources",
    "fluid": "linear laminar resistances, inertances, tanks and pressure sources",
    "thermal": "linear thermal resistances, thermal capacitances and temperature sources",
}


def parameter_roles(model: Model) -> dict[str, str]:
    """Which parameters play the roles of Table 3: inertias, dampers' b, springs' k."""
    roles: dict[str, str] = {}
    by_symbol = {p.symbol: p.name for p in model.spec.parameters}

    def claim(expr: sympy.Expr | None, role: str, where: Location) -> None:
        if expr is None:
            return
        # A parameter defined by others (R: 1/(h_c*A_w)) holds the role itself.
        whole = [by_symbol[expr]] if expr in by_symbol and not expr.is_Symbol else []
        for term in [] if whole else sympy.Add.make_args(expr):
            inside = sorted(
                {
                    by_symbol[a]
                    for a in term.free_symbols | term.atoms(sympy.Function)
                    if a in by_symbol
                }
            )
            if len(inside) > 1:
                raise AnalogyError(
                    f"the coefficient {to_text(expr)} is a product of parameters "
                    f"({', '.join(inside)}); Table 3 maps one parameter per role, and each would "
                    f"get the role's unit: declare one parameter whose value is {to_text(expr)}",
                    where,
                )
        for atom in whole or expr.free_symbols | expr.atoms(sympy.Function):
            name = atom if isinstance(atom, str) else by_symbol.get(atom)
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


def rename(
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


def expr_text(expr: sympy.Expr, mapping: dict[sympy.Basic, sympy.Expr]) -> str:
    return to_text(expr.xreplace(mapping))


def element_kind(element: Element) -> str:
    return str(getattr(type(element), "kind", element.type_name))


def in_coordinates(model: Model, expr: sympy.Expr) -> sympy.Expr:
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
