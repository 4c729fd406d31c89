"""The first-order state form x' = f(x, u, d, t), y = h(x, u, d, t) (Lecture 2 §8), and for LTI
models the matrices A, B, E, C, D, F built straight from coefficients (no solve, no simplify)."""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import sympy

from ..errors import ModelgenError
from ..expr import symbols
from .terms import expand_linear
from .variables import Variables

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
    f: tuple[sympy.Expr, ...]
    h: tuple[sympy.Expr, ...]
    matrices: dict[str, Matrix] | None  # A, B, E, C, D, F when the model is LTI
    constant: tuple[sympy.Expr, ...] | None = None  # x' = A x + ... + K, when K != 0


class StateFormError(ModelgenError):
    pass


def state_space(residuals: Sequence[sympy.Expr], variables: Variables,
                outputs: Sequence[tuple[str, sympy.Expr]], names: Sequence[str] = (),
                lti: bool = False) -> StateSpace:
    unknowns, orders = variables.unknowns, variables.orders
    for name, order in zip(unknowns, orders):
        if order == 0:
            raise StateFormError(f"the equation of '{name}' is algebraic (no derivative of "
                                 f"{name} appears): it has no state; give the body an inertia "
                                 "or a damper, or eliminate it")
    meanings = [symbols.signal(n, k) for n, order in zip(unknowns, orders) for k in range(order)]
    if names and len(names) != len(meanings):
        raise StateFormError(f"the spec names {len(names)} states but the model has "
                             f"{len(meanings)} ({', '.join(m.name for m in meanings)})")
    names = list(names) or [f"x{i + 1}" for i in range(len(meanings))]
    states = tuple(State(n, m) for n, m in zip(names, meanings))
    to_state = {m: symbols.signal(n) for n, m in zip(names, meanings)}
    highest = [symbols.signal(n, order) for n, order in zip(unknowns, orders)]
    solved = _solve_highest(residuals, highest)
    substitution = {**to_state, **{h: s.xreplace(to_state) for h, s in zip(highest, solved)}}
    f: list[sympy.Expr] = []
    position = 0
    for order, solution in zip(orders, solved):
        for k in range(order - 1):
            f.append(symbols.signal(names[position + k + 1]))
        f.append(expand_linear(solution.xreplace(to_state)))
        position += order
    h = []
    for name, expr in outputs:
        value = expr.xreplace(substitution)
        leftover = [s for s in value.free_symbols
                    if isinstance(s, sympy.Symbol) and s.name.rstrip("'") in unknowns]
        if leftover:
            raise StateFormError(f"output '{name}' uses {leftover[0].name}, a derivative the "
                                 "state form cannot express")
        h.append(expand_linear(value))
    present = set().union(*(e.free_symbols for e in (*f, *h))) if f else set()
    inputs = _signals(variables.inputs, present)
    disturbances = _signals(variables.disturbances, present)
    matrices, constant = None, None
    if lti:
        matrices, constant = _matrices(f, h, [s.symbol for s in states], inputs, disturbances)
    return StateSpace(states, inputs, disturbances, tuple(n for n, _ in outputs), tuple(f),
                      tuple(h), matrices, constant)


def _signals(names: Sequence[str], present: set[sympy.Basic]) -> tuple[sympy.Symbol, ...]:
    """Each declared signal, plus any derivative of it the equations use (a moving base y')."""
    result = []
    for name in names:
        result.append(symbols.signal(name))
        result.extend(symbols.signal(name, k) for k in (1, 2) if symbols.signal(name, k) in present)
    return tuple(result)


def _solve_highest(residuals: Sequence[sympy.Expr],
                   highest: Sequence[sympy.Symbol]) -> list[sympy.Expr]:
    """Solve M h = -R for the highest derivatives h; M is read off the coefficients.

    A diagonal M (one body per equation, the usual case) is divided row by row; anything else
    is solved by LU on the small coupled block.
    """
    index = {h: i for i, h in enumerate(highest)}
    rows: list[dict[int, sympy.Expr]] = []
    rests: list[sympy.Expr] = []
    for residual in residuals:
        row: dict[int, sympy.Expr] = {}
        rest = []
        for term in sympy.Add.make_args(expand_linear(residual)):
            found = term.free_symbols & index.keys()
            if not found:
                rest.append(term)
                continue
            coefficient, monomial = term.as_independent(*found, as_Add=False)
            if monomial not in index:
                raise StateFormError(f"{monomial} enters nonlinearly, so the equations cannot be "
                                     "written as x' = f(x, u)")
            j = index[monomial]
            row[j] = row.get(j, sympy.S.Zero) + coefficient
        rows.append({j: c for j, c in row.items() if c != 0})
        rests.append(sympy.Add(*rest))
    if all(list(row) == [i] for i, row in enumerate(rows)):
        return [-rest / row[i] for i, (row, rest) in enumerate(zip(rows, rests))]
    n = len(highest)
    mass = sympy.Matrix(n, n, lambda i, j: rows[i].get(j, sympy.S.Zero))
    if mass.rank() < n:
        raise StateFormError("the equations cannot be solved for the highest derivatives "
                             f"({', '.join(h.name for h in highest)}): their coefficient matrix "
                             "is singular")
    solution = mass.LUsolve(sympy.Matrix([-r for r in rests]))
    return [sympy.cancel(entry) for entry in solution]


def _matrices(f: Sequence[sympy.Expr], h: Sequence[sympy.Expr], x: Sequence[sympy.Symbol],
              u: Sequence[sympy.Symbol], d: Sequence[sympy.Symbol]) -> tuple[
                  dict[str, Matrix], tuple[sympy.Expr, ...] | None]:
    columns = {s: ("x", i) for i, s in enumerate(x)}
    columns.update({s: ("u", i) for i, s in enumerate(u)})
    columns.update({s: ("d", i) for i, s in enumerate(d)})
    variables = set(columns)

    def split(exprs: Sequence[sympy.Expr]) -> tuple[dict[str, Sparse], list[sympy.Expr]]:
        parts: dict[str, Sparse] = {"x": {}, "u": {}, "d": {}}
        constants = []
        for row, expr in enumerate(exprs):
            constant = sympy.S.Zero
            for term in sympy.Add.make_args(expr):
                found = term.free_symbols & variables
                if not found:
                    constant += term
                    continue
                coefficient, monomial = term.as_independent(*found, as_Add=False)
                part, col = columns[monomial]
                key = (row, col)
                parts[part][key] = parts[part].get(key, sympy.S.Zero) + coefficient
            constants.append(constant)
        for entries in parts.values():
            for key in [k for k, v in entries.items() if v == 0]:
                del entries[key]
        return parts, constants

    state_parts, state_constants = split(f)
    output_parts, _ = split(h)
    n, m, p, r = len(x), len(u), len(d), len(h)
    matrices = {
        "A": Matrix(n, n, state_parts["x"]), "B": Matrix(n, m, state_parts["u"]),
        "E": Matrix(n, p, state_parts["d"]), "C": Matrix(r, n, output_parts["x"]),
        "D": Matrix(r, m, output_parts["u"]), "F": Matrix(r, p, output_parts["d"]),
    }
    constant = tuple(state_constants) if any(c != 0 for c in state_constants) else None
    return matrices, constant
