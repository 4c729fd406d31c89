"""The words of each effort/flow domain the circuit machinery serves: what a circuit's voltage,
current, capacitor and sources are called in a thermal network (temperature, heat flow,
thermal capacitance, temperature and heat sources)."""

from __future__ import annotations

from typing import Any

ELECTRICAL = {
    "network": "circuit",
    "stores": "energy",
    "C": "capacitor",
    "R": "resistor",
    "L": "inductor",
    "V": "voltage source",
    "I": "current source",
    "effort": "voltage",
    "flow": "current",
    "kcl": "Kirchhoff's current law",
    "kvl": "KVL",
    "tie": "KVL ties their voltages, so one capacitor charge is not independent",
}
WORDS = {
    "electrical": ELECTRICAL,
    "thermal": {
        "network": "thermal network",
        "stores": "heat",
        "C": "thermal capacitance",
        "R": "thermal resistance",
        "L": "inductor",
        "V": "temperature source",
        "I": "heat source",
        "effort": "temperature",
        "flow": "heat flow",
        "kcl": "the heat balance",
        "kvl": "the temperature differences",
        "tie": "their temperatures are tied, so one stored heat is not independent",
    },
}


def effort(element: Any) -> str:
    """The prefix of an element's effort quantity: v_R1, T_R1."""
    return str(getattr(type(element), "effort", "v"))


def flow(element: Any) -> str:
    """The prefix of an element's flow quantity: i_R1, q_R1."""
    return str(getattr(type(element), "flow", "i"))


def words_of(element: Any) -> dict[str, str]:
    return WORDS.get(getattr(type(element), "domain", "electrical"), ELECTRICAL)


WORDS["fluid"] = {
    "network": "fluid network",
    "stores": "liquid",
    "C": "tank",
    "R": "resistance",
    "L": "inertance",
    "V": "pressure source",
    "I": "flow source",
    "effort": "head",
    "flow": "flow",
    "kcl": "the volume balance (continuity)",
    "kvl": "the head differences",
    "tie": "their levels are tied, so one stored volume is not independent",
}
FLUID_WHAT = {
    "capacitor voltage": "level",
    "inductor current": "pipe flow",
    "resistor voltage": "head difference",
    "source current": "source flow",
    "source voltage": "source head",
    "node voltage": "node head",
}

# What an unknown is, in the thermal domain's words (the electrical ones are the keys).
THERMAL_WHAT = {
    "capacitor voltage": "temperature",
    "resistor voltage": "temperature difference",
    "source current": "source heat flow",
    "source voltage": "source temperature",
    "node voltage": "node temperature",
}


def what_of(element: Any, what: str) -> str:
    domain = getattr(type(element), "domain", "electrical")
    table = {"thermal": THERMAL_WHAT, "fluid": FLUID_WHAT}.get(domain, {})
    return table.get(what, what)
