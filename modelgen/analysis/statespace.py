"""The first-order state form x' = f(x, u, d, t), y = h(x, u, d, t) (Lecture 2 §8), and for LTI
models the matrices A, B, E, C, D, F read straight off the coefficients (no solve, no simplify).

f and h are held as ordered Terms, computed once from the canonical ODEs' collected terms, so a
1000-body chain never rebuilds or re-expands its expressions.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from functools import cached_property

import sympy

from modelgen.analysis.canonical import ODE
from modelgen.analysis.inverse import Inversion, StateFormError, invert, linear_factor
from modelgen.analysis.terms import Term, is_one, order_terms, split_terms
from modelgen.analysis.variables import Variables
from modelgen.expr import fast, symbols

Sparse = dict[tuple[int, int], sympy.Expr]


@dataclass(frozen=True)
class State:
    name: str  # x1
    meaning: sympy.Symbol  # q, or q'

    @property
    def symbol(self) -> sympy.Symbol:
        return symbols.signal(self.name)


@dataclass(frozen=True)
class Matrix:
    """A (possibly large) matrix held sparsely: only its nonzero entries."""

    rows: int
    cols: int
    entries: Sparse

    def dense(self) -> sympy.ImmutableMatrix:
        return sympy.ImmutableMatrix(sympy.SparseMatrix(self.rows, self.cols, self.entries))

    def get(self, row: int, col: int) -> sympy.Expr:
        return self.entries.get((row, col), sympy.S.Zero)


@dataclass(frozen=True)
class StateSpace:
    states: tuple[State, ...]
    inputs: tuple[sympy.Symbol, ...]
    disturbances: tuple[sympy.Symbol, ...]
    outputs: tuple[str, ...]
    f_terms: tuple[tuple[Term, ...], ...]  # x_i' = sum of f_terms[i], in textbook order
    h_terms: tuple[tuple[Term, ...], ...]
    matrices: dict[str, Matrix] | None  # A, B, E, C, D, F when the model is LTI
    constant: tuple[sympy.Expr, ...] | None = None  # x' = A x + ... + K, when K != 0
    # When the highest derivatives were solved from a coefficient matrix M(x): what it is.
    inversion: Inversion | None = None

    @cached_property
    def f(self) -> tuple[sympy.Expr, ...]:
        return tuple(sympy.Add(*(t.value for t in terms)) for terms in self.f_terms)

    @cached_property
    def h(self) -> tuple[sympy.Expr, ...]:
        return tuple(sympy.Add(*(t.value for t in terms)) for terms in self.h_terms)

    def rank(self, symbol: sympy.Basic) -> int | None:
        """A variable's place in x, u, d order (for ordering terms), None for the rest."""
        return self._ranks.get(symbol)

    @cached_property
    def _ranks(self) -> dict[sympy.Symbol, int]:
        order = [s.symbol for s in self.states] + list(self.inputs) + list(self.disturbances)
        return {symbol: index for index, symbol in enumerate(order)}


def state_space(
    odes: Sequence[ODE],
    variables: Variables,
    outputs: Sequence[tuple[str, sympy.Expr]],
    names: Sequence[str] = (),
    lti: bool = False,
    taken: frozenset[str] = frozenset(),
) -> StateSpace:
    unknowns, orders = variables.unknowns, variables.orders
    for name, order in zip(unknowns, orders):
        if order == 0:
            raise StateFormError(
                f"the equation of '{name}' is algebraic (no derivative of "
                f"{name} appears): it has no state; give the body an inertia "
                "or a damper, or eliminate it"
            )
    meanings = [symbols.signal(n, k) for n, order in zip(unknowns, orders) for k in range(order)]
    if names and len(names) != len(meanings):
        raise StateFormError(
            f"the spec names {len(names)} states but the model has "
            f"{len(meanings)} ({', '.join(m.name for m in meanings)})"
        )
    names = list(names) or default_state_names(len(meanings), taken)
    states = tuple(State(n, m) for n, m in zip(names, meanings))
    to_state = {m: symbols.signal(n) for n, m in zip(names, meanings)}
    highest = [symbols.signal(n, order) for n, order in zip(unknowns, orders)]
    solved, inversion = solve_highest(odes, highest, to_state)

    signal_set = set(variables.signal_symbols())
    printed = [s.symbol for s in states] + list(variables.signal_symbols())
    rank = {symbol: index for index, symbol in enumerate(printed)}.get
    f_terms: list[tuple[Term, ...]] = []
    position = 0
    for unknown_order, solution in zip(orders, solved):
        for k in range(unknown_order - 1):
            f_terms.append((Term(sympy.S.One, symbols.signal(names[position + k + 1])),))
        f_terms.append(tuple(order_terms(solution, rank)))
        position += unknown_order
    used = {s for _, expr in outputs for s in expr.free_symbols}
    # Only a highest derivative an output uses (an acceleration sensor) needs its solution.
    substitution = {
        **to_state,
        **{h: sympy.Add(*(t.value for t in s)) for h, s in zip(highest, solved) if h in used},
    }
    h_terms = []
    for name, expr in outputs:
        value = expr.xreplace(substitution)
        leftover = [s for s in value.free_symbols if variables.unknown_index(s) is not None]
        if leftover:
            base, order = symbols.split_derivative(leftover[0])
            highest_order = orders[unknowns.index(base)]
            error = StateFormError(
                f"output '{name}' uses {leftover[0].name}, a derivative the "
                f"state form cannot express; use {base} up to "
                f"{symbols.signal(base, highest_order).name}"
            )
            error.output = name
            raise error
        h_terms.append(tuple(split_terms(value, rank)))
    present = {
        s
        for terms in (*f_terms, *h_terms)
        for t in terms
        for s in t.monomial.free_symbols
        if s in signal_set
    }
    inputs = _signals(variables.inputs, present)
    disturbances = _signals(variables.disturbances, present)
    matrices, constant = None, None
    if lti:
        matrices, constant = _matrices(
            f_terms, h_terms, [s.symbol for s in states], inputs, disturbances
        )
    return StateSpace(
        states,
        inputs,
        disturbances,
        tuple(n for n, _ in outputs),
        tuple(f_terms),
        tuple(h_terms),
        matrices,
        constant,
        inversion,
    )


def default_state_names(count: int, taken: frozenset[str]) -> list[str]:
    """x1, x2, ... as the lecture names states — or z1, z2, ... when the spec already uses
    such names (a chain whose coordinates are x1 ... xN), so that no state is mistaken for a
    coordinate."""
    for letter in ("x", "z", "w", "s"):
        names = [f"{letter}{i + 1}" for i in range(count)]
        if not taken.intersection(names):
            return names
    return [f"state{i + 1}" for i in range(count)]


def _signals(names: Sequence[str], present: set[sympy.Basic]) -> tuple[sympy.Symbol, ...]:
    """Each declared signal, plus any derivative of it the equations use (a moving base y')."""
    result = []
    for name in names:
        result.append(symbols.signal(name))
        result.extend(symbols.signal(name, k) for k in (1, 2) if symbols.signal(name, k) in present)
    return tuple(result)


def _lowest(coefficient: sympy.Expr, scale: sympy.Expr, summed: bool) -> sympy.Expr:
    """coefficient * scale; cancelled when the scale is a sum (``summed``), so that
    (1/R2 + 1/R3) over (1/R2 + 1/R3) reads 1."""
    product = fast.mul((coefficient, scale))
    if not summed:
        return product
    cancelled = sympy.factor(sympy.cancel(product))
    return cancelled if sympy.count_ops(cancelled) < sympy.count_ops(product) else product


def solve_highest(
    odes: Sequence[ODE], highest: Sequence[sympy.Symbol], to_state: dict[sympy.Symbol, sympy.Symbol]
) -> tuple[list[list[Term]], Inversion | None]:
    """Solve M h = -R for the highest derivatives h, from the ODEs' collected terms.

    The general path for any set of ODEs whose highest derivatives enter linearly, each term
    ``c(x, t) * h_j`` with a coefficient free of the highest derivatives: a 1-D inertia that
    depends on a coordinate (``m r^2 θ''``), a mass matrix M(q) from Lagrange's equations, or
    given ``equations:`` coupled through their accelerations. Call it with the canonical ODEs,
    the symbols of the highest derivatives (q'', θ'') and the map from q, q' to the state
    symbols; it returns each highest derivative's solution as terms in the states, and, when
    M depends on the states, the ``Inversion`` that says what was inverted and where that
    holds (det M ≠ 0), which the state form keeps and the renderers show.

    A diagonal M (one body per equation, the usual case) is divided row by row; a constant
    coupled M is solved by LU; an M(x) of up to MAX_INVERTED rows by its adjugate over det M.
    """
    index = {h: i for i, h in enumerate(highest)}
    rows: list[dict[int, sympy.Expr]] = []
    rests: list[list[Term]] = []
    for ode in odes:
        row: dict[int, sympy.Expr] = {}
        rest: list[Term] = []
        residual = [*ode.lhs, *(Term(-t.coefficient, t.monomial) for t in ode.rhs)]
        for term in residual:
            monomial = term.monomial
            if monomial in index:
                j = index[monomial]
                row[j] = row[j] + term.coefficient if j in row else term.coefficient
            elif type(monomial) is sympy.Symbol:
                rest.append(Term(term.coefficient, to_state.get(monomial, monomial)))
            elif monomial.free_symbols & index.keys():
                j, factor = linear_factor(monomial, index)
                row[j] = row.get(j, sympy.S.Zero) + term.coefficient * factor.xreplace(to_state)
            else:
                rest.append(Term(term.coefficient, monomial.xreplace(to_state)))
        rows.append(row)
        rests.append(rest)
    states = frozenset(to_state.values())
    varying = any(entry.free_symbols & states for row in rows for entry in row.values())
    if varying:
        return invert(rows, rests, highest, states)
    if all(list(row) == [i] for i, row in enumerate(rows)):
        solved = []
        for i, (row, rest) in enumerate(zip(rows, rests)):
            # One product per term: c * (-1/m) keeps a sum's sign outside, -(k5 + k6)/m5.
            scale = fast.mul((sympy.S.NegativeOne, sympy.Pow(row[i], -1)))  # -1/m
            summed = scale.has(sympy.Add)
            solved.append([Term(_lowest(t.coefficient, scale, summed), t.monomial) for t in rest])
        return solved, None
    n = len(highest)
    mass = sympy.Matrix(n, n, lambda i, j: rows[i].get(j, sympy.S.Zero))
    if mass.rank() < n:
        raise StateFormError(
            "the equations cannot be solved for the highest derivatives "
            f"({', '.join(h.name for h in highest)}): their coefficient matrix "
            "is singular"
        )
    right = sympy.Matrix([-sympy.Add(*(t.value for t in rest)) for rest in rests])
    solution = mass.LUsolve(right)
    variables = {m for rest in rests for t in rest for m in t.monomial.free_symbols}
    return [
        split_terms(sympy.cancel(entry), sorted(variables, key=str)) for entry in solution
    ], None


def _matrices(
    f_terms: Sequence[Sequence[Term]],
    h_terms: Sequence[Sequence[Term]],
    x: Sequence[sympy.Symbol],
    u: Sequence[sympy.Symbol],
    d: Sequence[sympy.Symbol],
) -> tuple[dict[str, Matrix], tuple[sympy.Expr, ...] | None]:
    columns = {s: ("x", i) for i, s in enumerate(x)}
    columns.update({s: ("u", i) for i, s in enumerate(u)})
    columns.update({s: ("d", i) for i, s in enumerate(d)})

    def split(rows: Sequence[Sequence[Term]]) -> tuple[dict[str, Sparse], list[sympy.Expr]]:
        parts: dict[str, Sparse] = {"x": {}, "u": {}, "d": {}}
        constants = []
        for row, terms in enumerate(rows):
            constant = sympy.S.Zero
            for term in terms:
                if is_one(term.monomial):
                    constant += term.coefficient
                    continue
                part, col = columns[term.monomial]
                parts[part][(row, col)] = term.coefficient
            constants.append(constant)
        return parts, constants

    state_parts, state_constants = split(f_terms)
    output_parts, _ = split(h_terms)
    n, m, p, r = len(x), len(u), len(d), len(h_terms)
    matrices = {
        "A": Matrix(n, n, state_parts["x"]),
        "B": Matrix(n, m, state_parts["u"]),
        "E": Matrix(n, p, state_parts["d"]),
        "C": Matrix(r, n, output_parts["x"]),
        "D": Matrix(r, m, output_parts["u"]),
        "F": Matrix(r, p, output_parts["d"]),
    }
    constant = tuple(state_constants) if any(c != 0 for c in state_constants) else None
    return matrices, constant
