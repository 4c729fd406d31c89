"""An N-section RLC ladder spec (series R and L, shunt C per section), for tests and benchmarks
of how the Kirchhoff law scales: ``ladder_yaml(100)`` is a valid spec file's text."""

from __future__ import annotations


def ladder_yaml(sections: int, shared: bool = False, method: str = "loop") -> str:
    """Section k runs n{k-1} -R{k}- m{k} -L{k}- n{k}, with C{k} from n{k} to ground; the source
    drives n0. ``shared`` gives every section the same R, L, C."""
    if sections < 1:
        raise ValueError("a ladder needs at least one section")
    lines = [
        f"name: rlc_ladder_{sections}",
        f'description: "{sections}-section RLC ladder (series R, L; shunt C)"',
        "domain: electrical",
        f"method: {method}",
        "parameters:",
    ]
    names = (
        ["R", "L", "C"] if shared else [f"{p}{k}" for k in range(1, sections + 1) for p in "RLC"]
    )
    lines += [f"  {name}: {{}}" for name in names]
    lines += [
        "inputs:",
        "  v: {description: source voltage, unit: V}",
        "elements:",
        "  - {type: voltage_source, name: V1, value: v, between: [n0, ground]}",
    ]
    for k in range(1, sections + 1):
        r, l, c = ("R", "L", "C") if shared else (f"R{k}", f"L{k}", f"C{k}")
        lines += [
            f"  - {{type: resistor, name: R{k}, R: {r}, between: [n{k - 1}, m{k}]}}",
            f"  - {{type: inductor, name: L{k}, L: {l}, between: [m{k}, n{k}]}}",
            f"  - {{type: capacitor, name: C{k}, C: {c}, between: [n{k}, ground]}}",
        ]
    lines += ["outputs:", f"  y: {{value: v_C{sections}, description: output voltage}}"]
    return "\n".join(lines) + "\n"
