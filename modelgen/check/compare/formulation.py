"""Governing equations in other variables than the model's: the outputs' names (C v' + v/R +
iL = i), the mesh charges Kirchhoff's laws were written in before modelgen reduced the order
(R1 q1' + (q1 - q2)/C = V). Linear time-invariant only.

Each equation is a row of a polynomial matrix in s = d/dt over the variables and inputs. It
holds on the model's solutions when it lies in the row space of the model's relations (rank,
at random exact points: the generic rank), and the system determines them when its rank is the
number of independent relations the model has among those variables (rank of the whole minus
rank of the columns eliminated). Its characteristic polynomial (det of the square system) is
then the model's, or the unreduced Kirchhoff system's (non-minimal, with a note), or neither
(an equation differentiated or combined into extra dynamics: wrong).
"""

from __future__ import annotations

import random
from dataclasses import dataclass, replace

import sympy

from modelgen.analysis.model import Model
from modelgen.check.limits import expand_full
from modelgen.elements.coupling import Constraint
from modelgen.errors import ModelgenError
from modelgen.expr import symbols
from modelgen.laws import Balance, derive

S = sympy.Symbol("s")
ONE = "1"  # the column of constant terms
POINTS = 2
MAX_VARIABLES = 8


@dataclass(frozen=True)
class Description:
    """One way the model is written: its variables (base names) and linear relations."""

    name: str
    variables: tuple[str, ...]
    rows: tuple[sympy.Expr, ...]  # residuals, linear in the signals
    labels: dict[sympy.Expr, str]  # monomial -> the element it comes from ("resistor R1")
    meanings: tuple[str, ...] = ()  # what each variable is: "loop 1 (V1, R1, C1)"


def descriptions(model: Model, is_signal) -> tuple[Description, ...]:
    """The model's own equations with its outputs, then the balances before reduction."""
    derivation = model.derivation
    outputs = [(name, expr) for name, expr in derivation.outputs]
    # A gear, lever or rack ties a coordinate the model eliminated to one it kept (the motor
    # angle behind a gearbox): theta1 - n theta2 = 0 is a relation of the model too.
    tied = [e.relation() for e in model.spec.elements if isinstance(e, Constraint)]
    tied = [(a, b, g) for a, b, g in tied if {a, b} - set(derivation.unknowns)]
    reduced = Description(
        "the model's equations",
        (
            *derivation.unknowns,
            *(name for name, _ in outputs),
            *dict.fromkeys(n for a, b, _ in tied for n in (a, b) if n not in derivation.unknowns),
        ),
        (
            *(ode.lhs_expr - ode.rhs_expr for ode in model.odes),
            *(symbols.signal(name) - expr for name, expr in outputs),
            *(symbols.signal(a) - g * symbols.signal(b) for a, b, g in tied),
        ),
        {},
    )
    found = [reduced]
    # Kirchhoff's loops before reduction (mesh charges); a mechanical balance may lack a
    # constraint's reaction, so only a circuit's are a description of their own.
    balances = [b for b in derivation.balances if b.forces]
    meshes = mesh_balances(model)
    if meshes:
        found.append(_kirchhoff(MESHES, meshes, is_signal))
    if balances and model.spec.domain == "electrical":
        rows: list[sympy.Expr] = []
        labels: dict[sympy.Expr, str] = {}
        names: set[str] = set()
        for balance in balances:
            rows.append(balance.inertia_term - sum((f.value for f in balance.forces), sympy.S.Zero))
            for force in balance.forces:
                for monomial in _monomials(force.value, is_signal):
                    labels.setdefault(monomial, force.label or force.element)
            names |= {getattr(balance, "coordinate", "")}
        variables = tuple(sorted(n for n in names if n))
        if variables and set(variables) != set(derivation.unknowns):
            found.append(
                Description("Kirchhoff's laws before reduction", variables, tuple(rows), labels)
            )
    return tuple(found)


def _kirchhoff(name: str, balances: tuple[Balance, ...], is_signal) -> Description:
    rows: list[sympy.Expr] = []
    labels: dict[sympy.Expr, str] = {}
    for balance in balances:
        rows.append(balance.inertia_term - sum((f.value for f in balance.forces), sympy.S.Zero))
        for force in balance.forces:
            for monomial in _monomials(force.value, is_signal):
                labels.setdefault(monomial, force.label or force.element)
    variables = tuple(sorted({b.coordinate for b in balances if b.coordinate}))
    loops = {b.coordinate: b.law.split(" around ", 1)[-1].split(":")[0] for b in balances}
    return Description(
        name, variables, tuple(rows), labels, tuple(loops.get(v, "") for v in variables)
    )


# A circuit written in element variables (capacitor voltages, inductor currents) or node
# voltages, derived once more by the loop method: its mesh charges' KVL balances.
MESHES = "Kirchhoff's voltage law around the meshes"
_MESHES: dict[int, tuple[Model, tuple[Balance, ...]]] = {}


def mesh_balances(model: Model) -> tuple[Balance, ...]:
    """The KVL balances of a circuit in element or node variables, in the mesh charges the loop
    method names (q1, q2, ...); () for any other model, or when the loop method fails."""
    spec = model.spec
    if spec.domain != "electrical" or spec.variables not in ("element", "node"):
        return ()
    cached = _MESHES.get(id(model))
    if cached is not None and cached[0] is model:
        return cached[1]
    try:
        # (The model's spec holds the element variables as its coordinates: the loop method
        # names its own, q1, q2, ...)
        loop = derive(replace(spec, variables="charge", method="loop", coordinates=()))
    except ModelgenError:
        found: tuple[Balance, ...] = ()
    else:
        found = tuple(b for b in loop.balances if b.forces and b.coordinate)
        if not found or any(b.quantity != "voltage" for b in found):
            found = ()
        found = _in_charges(found, loop.meanings)
    _MESHES[id(model)] = (model, found)
    return found


def _in_charges(balances: tuple[Balance, ...], meanings: dict[str, str]) -> tuple[Balance, ...]:
    """The balances with a loop written in its current (i1 = q1', where q1 never enters) in
    its charge again: an answer in mesh charges writes q1' and q1''."""
    mapping: dict[sympy.Basic, sympy.Expr] = {}
    names: dict[str, str] = {}
    for current, meaning in meanings.items():
        charge, order = symbols.split_derivative(sympy.Symbol(meaning))
        if order != 1:
            continue
        names[current] = charge
        for k in range(4):
            mapping[symbols.signal(current, k)] = symbols.signal(charge, k + 1)
    if not mapping:
        return balances
    return tuple(
        replace(
            b,
            coordinate=names.get(b.coordinate, b.coordinate),
            forces=tuple(replace(f, value=f.value.xreplace(mapping)) for f in b.forces),
            inertia_term=b.inertia_term.xreplace(mapping),
        )
        for b in balances
    )


def _monomials(expr: sympy.Expr, is_signal) -> list[sympy.Expr]:
    out = []
    for term in sympy.Add.make_args(expand_full(expr)):
        signals = [s for s in term.free_symbols if is_signal(s)]
        out.append(term.as_independent(*signals, as_Add=False)[1] if signals else sympy.S.One)
    return out


@dataclass(frozen=True)
class Row:
    """A residual as polynomial entries in s per column; None where it is not linear."""

    entries: dict[str, sympy.Expr]


def as_row(residual: sympy.Expr, is_signal) -> Row | None:
    entries: dict[str, sympy.Expr] = {}
    for term in sympy.Add.make_args(expand_full(residual)):
        signals = [a for a in term.free_symbols if is_signal(a)]
        if not signals:
            entries[ONE] = entries.get(ONE, sympy.S.Zero) + term
            continue
        coefficient, monomial = term.as_independent(*signals, as_Add=False)
        if not isinstance(monomial, sympy.Symbol):
            return None  # q^2, sin(q), q u: not linear
        base, order = symbols.split_derivative(monomial)
        entries[base] = entries.get(base, sympy.S.Zero) + coefficient * S**order
    return Row({k: v for k, v in entries.items() if v != 0})


def points(atoms: list[sympy.Basic]) -> list[dict[sympy.Basic, sympy.Rational]]:
    chooser = random.Random(16016)
    found = []
    for _ in range(POINTS):
        point = {a: sympy.Rational(chooser.randint(11, 97), chooser.randint(7, 31)) for a in atoms}
        point[S] = sympy.Rational(chooser.randint(11, 97), chooser.randint(7, 31))
        found.append(point)
    return found


class Ranks:
    """Exact ranks of row sets at random rational points (parameters and s)."""

    def __init__(self, columns: list[str], rows: list[Row]) -> None:
        self.columns = columns
        atoms: set[sympy.Basic] = set()
        for row in rows:
            for value in row.entries.values():
                atoms |= value.free_symbols - {S}
        self.points = points(sorted(atoms, key=sympy.default_sort_key))

    def rank(self, rows: list[Row], columns: list[str] | None = None) -> int | None:
        """The generic rank; None when the points disagree (a special point: undecided)."""
        columns = self.columns if columns is None else columns
        if not rows or not columns:
            return 0
        found = set()
        for point in self.points:
            matrix = sympy.Matrix(
                [
                    [row.entries.get(c, sympy.S.Zero).xreplace(point) for c in columns]
                    for row in rows
                ]
            )
            found.add(matrix.rank())
        return found.pop() if len(found) == 1 else None


def determinant(rows: list[Row], variables: list[str]) -> sympy.Expr:
    matrix = sympy.Matrix([[row.entries.get(v, sympy.S.Zero) for v in variables] for row in rows])
    return sympy.expand(matrix.det(method="berkowitz"))


def same_polynomial(a: sympy.Expr, b: sympy.Expr) -> bool:
    """Equal up to a nonzero factor free of s."""
    if a == 0 or b == 0:
        return a == b == 0
    pa, pb = sympy.Poly(a, S), sympy.Poly(b, S)
    if pa.degree() != pb.degree():
        return False
    ratio = sympy.cancel(pa.LC() / pb.LC())
    return sympy.expand(a - ratio * b) == 0 or sympy.cancel(a - ratio * b) == 0


def degree(p: sympy.Expr) -> int:
    return sympy.Poly(p, S).degree() if p != 0 else -1
