"""The validated spec: frozen records of everything a user declared, each with its location."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Literal

import sympy

from modelgen.errors import Location
from modelgen.expr.namespace import Namespace
from modelgen.spec.direction import Direction

if TYPE_CHECKING:
    from modelgen.elements.base import Element

DOMAINS = ("translational", "rotational", "electrical", "fluid", "thermal", "mixed", "generic")
Domain = Literal[
    "translational", "rotational", "electrical", "fluid", "thermal", "mixed", "generic"
]
# The roles of the lecture's Table 1 a declared name plays.
Role = Literal["parameter", "input", "disturbance", "reference", "coordinate"]
ROLES = ("parameter", "input", "disturbance", "reference", "coordinate", "output")


@dataclass(frozen=True)
class Quantity:
    """A declared name in one of the roles of the lecture's Table 1."""

    name: str
    role: Role
    description: str = ""
    unit: str = ""
    loc: Location = field(default=Location("<spec>"), compare=False)


@dataclass(frozen=True)
class Parameter(Quantity):
    symbol: sympy.Expr = sympy.S.Zero  # k, or k(t) when it varies with time
    positive: bool = True
    time_varying: bool = False
    value: float | None = None  # a nominal number, for simulation and numeric checks
    definition: sympy.Expr | None = None  # k(t) = k0*(1 + e*cos(w*t)), when given


@dataclass(frozen=True)
class Signal(Quantity):
    """An input, disturbance or reference: a function of time from outside the plant."""

    tracks: str = ""  # a reference: the output it is the desired value of


@dataclass(frozen=True)
class Coordinate(Quantity):
    """A generalized coordinate: a body's displacement or angle, or a dependent variable."""

    body: str = ""
    positive: str = ""  # the sign convention, as written (right, up, counterclockwise)
    direction: Direction | None = None  # what ``positive`` names; None for circuit text
    inertia: sympy.Expr | None = None
    momentum: bool = False  # d/dt(m q') = sum of forces, instead of m q''
    velocity: str = ""  # the name of its rate (v, omega, i), used when modelled in velocity
    domain: Domain = "generic"
    range: str = "any"  # "positive": never zero or negative (a distance), so |r| = r


@dataclass(frozen=True)
class Output:
    name: str
    expr: sympy.Expr
    text: str
    description: str = ""
    loc: Location = field(default=Location("<spec>"), compare=False)


@dataclass(frozen=True)
class GivenEquation:
    """An ODE the spec writes out directly, as ``lhs = rhs``."""

    lhs: sympy.Expr
    rhs: sympy.Expr
    text: str
    loc: Location = field(default=Location("<spec>"), compare=False)


@dataclass(frozen=True)
class Mistake:
    """An anticipated wrong answer and the instructor's feedback for it (used by check)."""

    answer: str
    feedback: str
    kind: str = ""  # ode, state, A, classification, ...; "" = inferred from the answer
    loc: Location = field(default=Location("<spec>"), compare=False)  # where answer starts


@dataclass(frozen=True)
class Body:
    """A body of a planar spec: a point mass, or a rigid body with an inertia about its centre.

    ``position`` is the centre's (x, y) and ``angle`` the body's rotation, both expressions of
    the coordinates (and of parameters, inputs and t); the Lagrange law differentiates them.
    """

    name: str
    mass: sympy.Expr
    position: tuple[sympy.Expr, sympy.Expr]
    inertia: sympy.Expr = sympy.S.Zero  # about the centre of mass; 0 for a point mass
    angle: sympy.Expr = sympy.S.Zero
    description: str = ""
    loc: Location = field(default=Location("<spec>"), compare=False)


@dataclass(frozen=True)
class Gravity:
    """Uniform gravity of strength ``value`` along the unit vector ``direction`` (down: (0, -1))."""

    value: sympy.Expr
    direction: tuple[sympy.Expr, sympy.Expr] = (sympy.S.Zero, sympy.S.NegativeOne)
    loc: Location = field(default=Location("<spec>"), compare=False)


@dataclass(frozen=True)
class Spec:
    name: str
    file: str
    description: str = ""
    domain: Domain = "generic"
    objective: str = ""
    includes: tuple[str, ...] = ()
    excludes: tuple[str, ...] = ()
    assumptions: tuple[str, ...] = ()
    parameters: tuple[Parameter, ...] = ()
    inputs: tuple[Signal, ...] = ()
    disturbances: tuple[Signal, ...] = ()
    references: tuple[Signal, ...] = ()
    coordinates: tuple[Coordinate, ...] = ()
    elements: tuple[Element, ...] = ()
    equations: tuple[GivenEquation, ...] = ()
    outputs: tuple[Output, ...] = ()
    state_names: tuple[str, ...] = ()
    method: str = ""  # circuits: "loop" or "node"
    variables: str = ""  # circuits: "charge" (default), "element" or "node"
    mistakes: tuple[Mistake, ...] = ()
    # How check grades: "fixed" states (only the spec's), "symbols" (no numbers for parameters).
    check_states: str = "free"
    check_numbers: str = "values"
    drawing_ground: str = ""  # modelgen draw: "above" or "below" ("" lets the layout choose)
    bodies: tuple[Body, ...] = ()  # a planar spec: its bodies move in the plane
    gravity: Gravity | None = None
    namespace: Namespace = field(default_factory=Namespace, compare=False)
    # (name, LaTeX) of each declaration with a latex field: mu stays \mathit{mu}, ms is m_{s}.
    latex_names: tuple[tuple[str, str], ...] = ()

    @property
    def form(self) -> str:
        """How the spec describes its system, which picks the law: "equations" (given ODEs),
        "planar" (bodies in the plane: Lagrange's equations) or "elements" (1-D elements)."""
        if self.equations:
            return "equations"
        if self.bodies:
            return "planar"
        return "elements"

    def coordinate(self, name: str) -> Coordinate:
        return next(c for c in self.coordinates if c.name == name)

    def declaration_order(self) -> dict[str, int]:
        """Every declared name with its position, so printed products follow the spec."""
        names = [p.name for p in self.parameters]
        names += [c.name for c in self.coordinates] + [c.velocity for c in self.coordinates]
        names += [s.name for s in (*self.inputs, *self.disturbances, *self.references)]
        return {name: index for index, name in enumerate(names) if name}
