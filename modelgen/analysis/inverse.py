"""Solving for the highest derivatives when their coefficient matrix M(x) depends on the state
(a mass matrix M(q), an inertia m r^2): symbolically, by the adjugate over det M, for a few
coordinates, with det M and the condition it is nonzero kept as a record."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import sympy

from modelgen.analysis.terms import Term, split_terms
from modelgen.errors import ModelgenError

MAX_INVERTED = 3  # a symbolic inverse of a 4x4 M(q) of trigonometric entries is unreadable


class StateFormError(ModelgenError):
    output = ""  # the output the error is about, when it is about one


@dataclass(frozen=True)
class Inversion:
    """x' = f(x) needed M(x) h = r solved for the highest derivatives h: M is inverted where
    det M ≠ 0 (everywhere when ``everywhere``: det M has a fixed sign)."""

    highest: tuple[sympy.Symbol, ...]  # q'', θ''
    mass: sympy.ImmutableMatrix  # in the state symbols
    determinant: sympy.Expr
    everywhere: bool


def linear_factor(monomial: sympy.Expr, index: dict[sympy.Symbol, int]) -> tuple[int, sympy.Expr]:
    """(j, rest) when ``monomial`` is the highest derivative h_j times a factor free of every
    highest derivative (cos(θ) θ''); otherwise the equations are not linear in them."""
    factors = sympy.Mul.make_args(monomial)
    found = [f for f in factors if f in index]
    others = [f for f in factors if f not in index]
    if len(found) == 1 and not any(f.free_symbols & index.keys() for f in others):
        return index[found[0]], sympy.Mul(*others)
    raise StateFormError(
        f"{monomial} enters nonlinearly, so the equations cannot be written as x' = f(x, u)"
    )


def tidy_determinant(determinant: sympy.Expr) -> sympy.Expr:
    """det M in its shortest usual form: l^2 m (M + m sin(θ)^2), not M l^2 m + ... - cos^2."""
    factored = sympy.factor(sympy.expand(determinant))
    if not factored.has(sympy.sin, sympy.cos):
        return factored
    return sympy.factor_terms(sympy.Mul(*(_tidy_factor(f) for f in sympy.Mul.make_args(factored))))


def _tidy_factor(factor: sympy.Expr) -> sympy.Expr:
    """The shortest of the factor, and of it with cos² = 1 - sin² (or sin² = 1 - cos²)."""
    if not factor.has(sympy.sin, sympy.cos):
        return factor
    wild = sympy.Wild("a")
    candidates = [factor]
    for square, other in ((sympy.cos, sympy.sin), (sympy.sin, sympy.cos)):
        rewritten = factor.replace(square(wild) ** 2, 1 - other(wild) ** 2)
        candidates.append(sympy.factor_terms(sympy.expand(rewritten)))
    return min(candidates, key=sympy.count_ops)


def invert(
    rows: Sequence[dict[int, sympy.Expr]],
    rests: Sequence[Sequence[Term]],
    highest: Sequence[sympy.Symbol],
    states: frozenset[sympy.Symbol],
) -> tuple[list[list[Term]], Inversion]:
    """Solve M(x) h = -Σ rests for h: row by row for a diagonal M, else by the adjugate."""
    n = len(highest)
    names = ", ".join(h.name for h in highest)
    if n > MAX_INVERTED:
        raise StateFormError(
            f"the coefficient matrix of {names} is {n}x{n} and depends on the state: "
            f"the state form inverts such a matrix symbolically for at most {MAX_INVERTED} "
            "coordinates; use the governing equations in mass-matrix form, or linearize"
        )
    mass = sympy.ImmutableMatrix(n, n, lambda i, j: rows[i].get(j, sympy.S.Zero))
    right = [-sympy.Add(*(t.value for t in rest)) for rest in rests]
    variables = sorted(
        {s for rest in rests for t in rest for s in t.monomial.free_symbols} | states, key=str
    )
    diagonal = all(mass[i, j] == 0 for i in range(n) for j in range(n) if i != j)
    if diagonal:
        determinant = sympy.Mul(*(mass[i, i] for i in range(n)))
        solution = [right[i] / mass[i, i] for i in range(n)]
    else:
        raw = sympy.expand(mass.det(method="berkowitz"))
        if raw == 0:
            raise StateFormError(
                f"the equations cannot be solved for the highest derivatives ({names}): "
                "their coefficient matrix is singular"
            )
        determinant = tidy_determinant(raw)
        adjugate = mass.adjugate(method="berkowitz")
        solution = []
        for i in range(n):
            numerator = sympy.expand(sympy.Add(*(adjugate[i, j] * right[j] for j in range(n))))
            top, bottom = sympy.fraction(sympy.cancel(numerator / raw))
            solution.append(sympy.expand(top) / tidy_determinant(bottom))
    if determinant == 0:
        raise StateFormError(
            f"the equations cannot be solved for the highest derivatives ({names}): "
            "their coefficient matrix is singular"
        )
    everywhere = bool(determinant.is_positive or determinant.is_negative)
    solved = [split_terms(entry, variables) for entry in solution]
    return solved, Inversion(tuple(highest), mass, determinant, everywhere)
