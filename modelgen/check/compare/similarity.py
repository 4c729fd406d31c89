"""Recognise a state-space answer written in a different but valid choice of states.

Two realisations (A, G) and (A_s, G_s) of one LTI model are related by z = T x with
A_s = T A T^-1 and G_s = T G. When the model is controllable from its inputs, T is fixed by
the controllability matrices (T W = W_s), so it is computed, verified, and shown to the student
as the states their answer implies. Otherwise equal characteristic polynomials (and Markov
parameters C A^k G, when outputs are given) stand as the evidence.
"""

from __future__ import annotations

import random
from dataclasses import dataclass

import sympy

from modelgen.analysis.terms import Term
from modelgen.check.compare.feedback import is_zero
from modelgen.check.limits import proves_zero
from modelgen.check.numeric import SEED, equal_everywhere, exact_point
from modelgen.check.read.state_choice import Frame

MAX_STATES = 6  # symbolic similarity beyond this is left undecided
S = sympy.Symbol("s")


@dataclass(frozen=True)
class Realisation:
    A: sympy.Matrix
    G: sympy.Matrix | None  # [B E], when known
    C: sympy.Matrix | None = None
    H: sympy.Matrix | None = None  # [D F]


@dataclass(frozen=True)
class Similarity:
    holds: bool | None  # None: symbolic and numeric evidence disagree
    states: str  # the student's states in the model's variables, when T is known
    polynomial: str
    T: sympy.Matrix | None = None  # z = T x, when known


def simple(T: sympy.Matrix | None, alike: bool = False) -> bool:
    """A change of states a first course uses: each new state one of the spec's (a coordinate
    or its rate), scaled at most by a number and one parameter; not the spec's states
    themselves, and (unless ``alike``) not all scaled alike (z = m x or z = -x leaves A as it is
    and only scales B: that is the mistake of a forgotten 1/m or a wrong sign, not a choice of
    states, where the spec's names x1, x2 are used)."""
    if T is None or sympy.eye(T.rows) == T:
        return False
    columns = []
    for i in range(T.rows):
        row = [j for j in range(T.cols) if T[i, j] != 0]
        if len(row) != 1:
            return False
        factor = T[i, row[0]]
        _, rest = factor.as_coeff_Mul()
        symbols = rest.free_symbols
        if len(symbols) > 1 or (symbols and rest not in {*symbols, *(1 / s for s in symbols)}):
            return False
        columns.append(row[0])
    if sorted(columns) != list(range(T.cols)):
        return False
    factors = {T[i, columns[i]] for i in range(T.rows)}
    return alike or len(factors) > 1 or factors == {sympy.S.One}


def characteristic(A: sympy.Matrix) -> list[sympy.Expr]:
    return [sympy.cancel(c) for c in A.charpoly(S).all_coeffs()]


def polynomial_text(frame: Frame, coefficients: list[sympy.Expr]) -> str:
    degree = len(coefficients) - 1
    terms = [Term(c, S ** (degree - k)) for k, c in enumerate(coefficients) if c != 0]
    return frame.ref.show_terms(terms)


def _zero(entries: list[sympy.Expr] | sympy.Matrix, frame: Frame) -> bool | None:
    """Whether every entry is zero: True or False where the symbolic and the numeric check
    agree (or no point could be evaluated, and the symbolic one stands), None where they
    disagree on an entry that no identity proves zero."""
    verdict = True
    for entry in entries:
        symbolic = is_zero(entry)
        numeric = equal_everywhere(entry, sympy.S.Zero, frame.ref.is_signal)
        if not symbolic and numeric:
            symbolic = proves_zero(entry)
        if numeric is not None and numeric != symbolic:
            return None
        verdict = verdict and symbolic
    return verdict


def _pivots(W: sympy.Matrix) -> list[int] | None:
    """Independent columns of W, found at a random rational parameter point."""
    chooser = random.Random(SEED)
    point = {
        s: sympy.Rational(chooser.randint(11, 97), chooser.randint(7, 31))
        for s in sorted(W.free_symbols, key=sympy.default_sort_key)
    }
    _, pivots = W.xreplace(point).rref()
    return list(pivots) if len(pivots) == W.rows else None


def _controllability(A: sympy.Matrix, G: sympy.Matrix) -> sympy.Matrix:
    blocks = [G]
    for _ in range(A.rows - 1):
        blocks.append(sympy.Matrix(A * blocks[-1]).applyfunc(sympy.cancel))
    return sympy.Matrix.hstack(*blocks)


def compare(frame: Frame, model: Realisation, student: Realisation) -> Similarity:
    n = model.A.rows
    if student.A.shape != model.A.shape or n > MAX_STATES:
        return Similarity(False, "", "")
    point = exact_point([*model.A, *student.A])
    if model.A.xreplace(point).charpoly(S) != student.A.xreplace(point).charpoly(S):
        return Similarity(False, "", "")  # exact values differ at a point: not similar
    mine, theirs = characteristic(model.A), characteristic(student.A)
    text = polynomial_text(frame, mine)
    same = _zero([a - b for a, b in zip(mine, theirs)], frame)
    if not same:
        return Similarity(same, "", text)
    if student.G is None or model.G is None or student.G.shape != model.G.shape:
        return Similarity(student.G is None, "", text)
    W = _controllability(model.A, model.G)
    pivots = _pivots(W)
    if pivots is None:
        return _markov(frame, model, student, text)
    Ws = _controllability(student.A, student.G)
    T = (W[:, pivots].T.LUsolve(Ws[:, pivots].T)).T.applyfunc(sympy.cancel)
    # A singular T (a left-out input term makes it 0) is no change of states: not similar.
    # Folded into the residual checks, it read as a symbolic "no" against a numeric "yes".
    determinant = sympy.cancel(T.det())
    if is_zero(determinant):
        return Similarity(False, "", text)
    checks = [T * model.A - student.A * T, T * model.G - student.G]
    if student.C is not None and model.C is not None and student.C.shape == model.C.shape:
        checks.append(student.C * T - model.C)
    if student.H is not None and model.H is not None and student.H.shape == model.H.shape:
        checks.append(student.H - model.H)
    for residual in checks:
        zero = _zero(residual, frame)
        if not zero:
            return Similarity(zero, "", text)
    meanings = sympy.Matrix(frame.ref.meanings)
    implied = T * meanings
    states = ", ".join(
        frame.ref.show_equal(s.name, sympy.expand(v)) for s, v in zip(frame.states, implied)
    )
    return Similarity(True, states, text, T)


def _markov(frame: Frame, model: Realisation, student: Realisation, text: str) -> Similarity:
    """Not controllable: the same polynomial, and the same C A^k G when outputs are given."""
    if student.C is None or model.C is None or student.G is None or model.G is None:
        return Similarity(True, "", text)
    power_m, power_s = sympy.eye(model.A.rows), sympy.eye(model.A.rows)
    for _ in range(2 * model.A.rows):
        difference = student.C * power_s * student.G - model.C * power_m * model.G
        zero = _zero(difference, frame)
        if not zero:
            return Similarity(zero, "", text)
        power_m, power_s = model.A * power_m, student.A * power_s
    return Similarity(True, "", text)
