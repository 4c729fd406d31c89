"""The fields of a spec: which top-level keys exist, and what each declaration entry may hold.

This table is the single source of the JSON Schema (``schema.py``), the docs, and the checks
of unknown keys in ``load.py``.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class Key:
    name: str
    kind: str  # text, text_list, number_or_expression, bool, name, choice, ...
    description: str
    choices: tuple[str, ...] = ()
    example: Any = None


TOP_LEVEL: tuple[Key, ...] = (
    Key("version", "integer", "spec format version (1)", example=1),
    Key("name", "text", "the model's name (required)", example="mass_spring_damper"),
    Key("description", "text", "one line on what the model is", example="Lecture 2, Eq. (8)"),
    Key(
        "domain",
        "choice",
        "the physical domain",
        ("translational", "rotational", "electrical", "fluid", "thermal", "mixed", "generic"),
        "translational",
    ),
    Key("objective", "text", "what behaviour the model must predict (Lecture 2 §10, step 1)"),
    Key(
        "boundary",
        "boundary",
        "what is inside the model and what is left out",
        example={"includes": ["mass", "spring"], "excludes": ["actuator dynamics"]},
    ),
    Key(
        "assumptions",
        "text_list",
        "the modelling assumptions, in words",
        example=["linear spring", "viscous damper"],
    ),
    Key(
        "parameters",
        "declarations",
        "the parameters θ: physical constants",
        example={"m": {"description": "mass", "unit": "kg"}},
    ),
    Key(
        "inputs",
        "declarations",
        "control inputs u: what the controller manipulates",
        example={"u": {"description": "control force", "unit": "N"}},
    ),
    Key(
        "disturbances",
        "declarations",
        "disturbances d: inputs not commanded by the controller",
        example={"d": {"description": "disturbance force", "unit": "N"}},
    ),
    Key(
        "reference",
        "declarations",
        "references r: desired outputs; outside the plant",
        example={"r": {"description": "desired position", "tracks": "y"}},
    ),
    Key(
        "coordinates",
        "declarations",
        "generalized coordinates with their sign conventions",
        example={"q": {"body": "mass", "inertia": "m", "positive": "right"}},
    ),
    Key(
        "bodies",
        "bodies",
        "a planar spec's bodies: point masses or rigid bodies whose centre [x, y] and angle "
        "are expressions of the coordinates (modelgen then applies Lagrange's equations)",
        example={"bob": {"mass": "m", "position": ["x + l*sin(theta)", "-l*cos(theta)"]}},
    ),
    Key(
        "gravity",
        "gravity",
        "uniform gravity of a planar spec: its strength (pointing down, -y), or "
        "{value, direction} with a unit direction vector",
        example={"value": "g", "direction": [0, -1]},
    ),
    Key("elements", "elements", "the physical elements (springs, dampers, sources, ...)"),
    Key(
        "equations",
        "text_list",
        "ODEs written out directly instead of elements",
        example=["T*y' + y = K*u"],
    ),
    Key(
        "outputs",
        "outputs",
        "outputs y: measured or of interest, as expressions",
        example={"y": "q"},
    ),
    Key(
        "states",
        "states",
        "names for the state variables, in order (default x1, x2, ...)",
        example=["x1", "x2"],
    ),
    Key(
        "method", "choice", "circuit analysis method: loop (mesh) or node", ("loop", "node"), "loop"
    ),
    Key(
        "variables",
        "choice",
        "circuit variables: charge (loop charges or node flux linkages, the lecture's), "
        "element (capacitor voltages and inductor currents) or node (node voltages and "
        "inductor currents)",
        ("charge", "element", "node"),
        "charge",
    ),
    Key(
        "check",
        "check",
        "how `modelgen check` grades answers to this spec",
        example={"states": "fixed", "numbers": "symbols"},
    ),
    Key(
        "drawing",
        "drawing",
        "how `modelgen draw` lays the system out, where the spec cannot say (no effect on "
        "the equations)",
        example={"ground": "below"},
    ),
    Key(
        "mistakes",
        "mistakes",
        "anticipated wrong answers and the feedback `modelgen check` gives for each",
        example=[{"answer": "m*q'' + k*q = u + d", "feedback": "you left out the damper"}],
    ),
)

# The fields each kind of declaration entry may hold (an entry may also be a bare description).
# A declared name's LaTeX, when the default from its name is not what the course writes: mu
# stays Latin (\mathit{mu}), ms is m_{s}. Letters, digits, _ ^ { } ' and the commands of
# LATEX_COMMANDS only (checked by the loader): nothing that could run or read a file.
LATEX_HELP = "its LaTeX, when not the default from the name: m_{s}, \\mathit{mu}, \\hat{x}"
ENTRY_FIELDS: dict[str, tuple[Key, ...]] = {
    "parameters": (
        Key("description", "text", "what the parameter is"),
        Key("unit", "text", "its SI unit, e.g. N*s/m"),
        Key(
            "value",
            "number_or_expression",
            "a nominal number, or a definition in terms of "
            "other parameters and t (k0*(1 + e*cos(w*t)))",
        ),
        Key("time_varying", "bool", "true when the parameter changes with time: m(t)"),
        Key("positive", "bool", "false when the parameter may be zero or negative (default true)"),
        Key("latex", "text", LATEX_HELP),
    ),
    "inputs": (
        Key("description", "text", "what the input is"),
        Key("unit", "text", "its SI unit"),
        Key("latex", "text", LATEX_HELP),
    ),
    "disturbances": (
        Key("description", "text", "what the disturbance is"),
        Key("unit", "text", "its SI unit"),
        Key("latex", "text", LATEX_HELP),
    ),
    "reference": (
        Key("description", "text", "what the reference is"),
        Key("unit", "text", "its SI unit"),
        Key("tracks", "name", "the output it is the desired value of"),
        Key("latex", "text", LATEX_HELP),
    ),
    "coordinates": (
        Key("description", "text", "what the coordinate measures"),
        Key("body", "text", "the body (or loop) it belongs to"),
        Key(
            "inertia",
            "expression",
            "the body's mass or inertia (m, J, m(t)); it may depend on other coordinates "
            "(m*r^2), which makes the model nonlinear",
        ),
        Key(
            "momentum",
            "bool",
            "true: the law is d/dt(m q') = sum of forces (mass joining from rest); default "
            "false: m(t) q'' (the mass that leaves moves with the body)",
        ),
        Key(
            "positive",
            "text",
            "its positive direction: right, left, up, down, forward, backward, "
            "counterclockwise, clockwise, or +x / -x along a named axis (the law signs "
            "weights and stretches by it); a circuit coordinate's text is a caption",
        ),
        Key(
            "range",
            "choice",
            "positive: the coordinate is never zero or negative (a distance r from a pivot), "
            "so the laws take |r| = r; default any",
            ("any", "positive"),
        ),
        Key("unit", "text", "its unit (default m, rad or C by domain)"),
        Key(
            "velocity",
            "name",
            "a name for its rate (v, omega, i), used when the model is written in velocity",
        ),
        Key(
            "domain",
            "choice",
            "translational, rotational, electrical or generic",
            ("translational", "rotational", "electrical", "generic"),
        ),
        Key("latex", "text", LATEX_HELP),
    ),
}
BODY_FIELDS = (
    Key("description", "text", "what the body is"),
    Key("mass", "expression", "its mass (m, or m(t) when it changes with time)"),
    Key(
        "inertia",
        "expression",
        "its moment of inertia about the centre of mass (default 0: a point mass)",
    ),
    Key(
        "position",
        "vector",
        "the centre of mass [x, y], as expressions of the coordinates, parameters, inputs and t",
        example=["x + l*sin(theta)", "-l*cos(theta)"],
    ),
    Key("angle", "expression", "the body's angle, counterclockwise (needed with an inertia)"),
)
GRAVITY_FIELDS = (
    Key("value", "expression", "the gravitational acceleration (a parameter expression)"),
    Key("direction", "vector", "the unit vector gravity points along (default [0, -1])"),
)
OUTPUT_FIELDS = (
    Key("value", "expression", "the output as an expression"),
    Key("description", "text", "what is measured"),
    Key("unit", "text", "its unit"),
)
MISTAKE_KINDS = (
    "ode",
    "state",
    "output",
    "A",
    "B",
    "C",
    "D",
    "E",
    "F",
    "classification",
    "order",
    "initial_conditions",
)
MISTAKE_FIELDS = (
    Key("answer", "text", "the wrong answer, as a student would write it"),
    Key("feedback", "text", "what to tell a student who gives it"),
    Key(
        "kind",
        "choice",
        "which answer it is (default: an ODE if it has '=', else a classification)",
        MISTAKE_KINDS,
    ),
)
CHECK_FIELDS = (
    Key(
        "states",
        "choice",
        "fixed: answers must use the spec's states (x1 = q, x2 = q'); free (the default): any "
        "valid choice of states is correct",
        ("free", "fixed"),
    ),
    Key(
        "numbers",
        "choice",
        "symbols: a parameter's value written as a number (9.81 for g) is wrong; values (the "
        "default): it is correct, with a note",
        ("values", "symbols"),
    ),
)
# A vertical body on a spring to ground has the same law hanging from a ceiling or standing on
# a floor: only the drawing needs to know which.
DRAWING_FIELDS = (
    Key(
        "ground",
        "choice",
        "where the ground of a vertical 1-D system is drawn: above (the bodies hang from a "
        "ceiling, the default when they carry a weight) or below (they stand on it, on their "
        "springs)",
        ("above", "below"),
    ),
)
BOUNDARY_FIELDS = (
    Key("includes", "text_list", "what the model includes"),
    Key("excludes", "text_list", "what is outside the model"),
)
