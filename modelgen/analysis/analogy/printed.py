"""Table 3 of Lecture 2 grown to five domains, as rows to print (``modelgen analog --table``)."""

from __future__ import annotations

from modelgen.analysis.analogy.table import (
    COORDINATE,
    DOMAINS,
    EFFORT,
    FLOW,
    MOMENTUM,
    NETWORK_TYPES,
    NETWORKS,
    ROLES,
)


def table_rows() -> list[tuple[str, ...]]:
    """Table 3 in five domains: a header and one row per mathematical role, each cell a name
    and its unit ("none" where the domain has no such quantity)."""

    def cell(name: str | None, unit: str = "") -> str:
        return "none" if name is None else f"{name} [{unit}]" if unit else name

    def role(kind: str, domain: str, inverse: bool) -> str:
        found = ROLES[kind][domain]
        if found is None:
            return "none (no inertance)"
        name, unit = found[0][0], found[1]
        shown = {"b_theta": "b_θ", "k_theta": "k_θ"}.get(name, name)
        return (
            f"1/{shown} ({shown} [{unit}])" if inverse and domain in NETWORKS else cell(shown, unit)
        )

    greek = {"theta": "θ", "omega": "ω"}
    rows: list[tuple[str, ...]] = [("Mathematical role", *DOMAINS)]
    rows.append(("Coordinate", *(cell(greek.get(c[0], c[0]), c[2]) for c in COORDINATE.values())))
    rows.append(
        (
            "Its rate (the flow)",
            *(cell(greek.get(c[1], c[1]), FLOW[d][0]) for d, c in COORDINATE.items()),
        )
    )
    rows.append(("Input (the effort)", *(f"{_EFFORT_SYMBOL[d]} [{EFFORT[d][0]}]" for d in DOMAINS)))
    rows.append(
        (
            "Momentum-like (integral of the effort)",
            *("none" if m is None else f"{m[0]} [{m[1]}]" for m in MOMENTUM.values()),
        )
    )
    for label, kind in (
        ("Second-derivative coefficient (inertia)", "inertia"),
        ("First-derivative coefficient (dissipator)", "damping"),
        ("Coordinate coefficient (store)", "stiffness"),
    ):
        rows.append((label, *(role(kind, d, kind == "stiffness") for d in DOMAINS)))
    rows.append(("Effort source", "force", "torque", *(_source(d, "V") for d in NETWORKS)))
    rows.append(
        (
            "Flow source",
            "prescribed velocity",
            "prescribed angular velocity",
            *(_source(d, "I") for d in NETWORKS),
        )
    )
    return rows


TABLE_NOTES = (
    "Mechanical and network domains are mapped by the force-voltage analogy of Table 3 "
    "(force and torque to voltage, head, temperature; displacement to charge, volume, heat; "
    "k to 1/C).",
    "The networks (electrical, fluid, thermal) are mapped effort for effort and flow for flow, "
    "element for element, on the same graph.",
    "Fluid: head h in m (a pressure p over ρ g); a tank's capacitance is its cross-section A "
    "(A/(ρ g) in pressure units); an orifice is a nonlinear resistance a sqrt(2 g Δh).",
    "Thermal: no inertance (nothing stores the momentum of a heat flow): a mass, an inertia, an "
    "inductance or an inertance has no thermal analogue.",
)
_EFFORT_SYMBOL = {
    "translational": "F",
    "rotational": "τ",
    "electrical": "v",
    "fluid": "h",
    "thermal": "T",
}


def _source(domain: str, letter: str) -> str:
    kind = NETWORK_TYPES[domain][letter]
    assert kind is not None
    return kind[0]
