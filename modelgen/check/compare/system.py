"""A system of governing equations judged as a whole. The model's equations are linear in the
highest derivatives even where they are nonlinear in q, q' (the mass-matrix form M(q) q'' =
f(q, q', u, t)), so an answer that arranges them otherwise (one solved for x'' and substituted
into the other, Ogata's combined (M + m sin(θ)^2) x'' form, a sum of two) is right when it
determines the same highest derivatives.

An answer equation, a(q, q', u) q'' + c(q, q', u) = 0, holds on the model's solutions when it
vanishes at the model's q'' = -M^-1 b: numerically at random points (the model's system solved
there, 30 digits), and exactly (det M times it, with M^-1 = adj M / det M, is 0 in exact
arithmetic at random rational points of the parameters and of each angle's unit circle). The
answers determine the q'' when the det of their own coefficient matrix is not zero there. Each holding equation is then a
combination T_i of the model's (T = A M^-1); one multiplied by a factor that vanishes for some
states (cos(θ)) no longer determines q'' there, and is said to be so.
"""

from __future__ import annotations

import random
from dataclasses import dataclass, replace

import sympy

from modelgen.check.limits import TooLarge, guard_size
from modelgen.check.numeric import Sampler, atoms_of, close, evaluate, solve
from modelgen.check.reference import Reference
from modelgen.expr import symbols

MAX_UNKNOWNS = 4  # the symbolic look (adjugates) stays small
EXACT_POINTS = 2  # exact rational points at which an identity is asked
SEED = 18016


@dataclass(frozen=True)
class Linear:
    """A residual as coefficients of the highest derivatives plus the rest."""

    coefficients: tuple[sympy.Expr, ...]
    rest: sympy.Expr


@dataclass(frozen=True)
class Judged:
    """What the system check found for one answer equation."""

    holds: bool | None  # on the model's solutions (None: no point could be evaluated)
    proven: bool  # symbolically
    combination: tuple[sympy.Expr, ...] | None  # T_i: the model's equations it combines
    factor: sympy.Expr | None  # a non-constant factor of the whole combination


@dataclass(frozen=True)
class System:
    highest: tuple[sympy.Symbol, ...]
    model: tuple[Linear, ...]
    answer: tuple[Linear, ...]
    judged: tuple[Judged, ...]
    determines: bool | None  # det of the answer's coefficient matrix nonzero at the points
    det: sympy.Expr  # det M of the model's coefficient matrix
    adjugate: sympy.Matrix  # adj M

    def combination(self, index: int) -> tuple[sympy.Expr, ...]:
        """T_i: the answer equation's highest-derivative row times M^-1, the multiples of the
        model's equations its q'' terms are made of."""
        row = self.answer[index].coefficients
        return tuple(
            normal(sum((c * self.adjugate[i, j] for i, c in enumerate(row)), 0) / self.det)
            for j in range(len(self.model))
        )


def highest_derivatives(ref: Reference) -> tuple[sympy.Symbol, ...] | None:
    """Each dynamic variable's highest derivative in the model's equations (None when one
    enters without derivatives, or there are too many for this check)."""
    spec = ref.model.spec
    inputs = {s.name for s in (*spec.inputs, *spec.disturbances)}
    orders: dict[str, int] = {}
    for equation in ref.odes:
        for atom in equation.residual.free_symbols:
            if ref.is_signal(atom):
                base, order = symbols.split_derivative(atom)
                if base not in inputs:
                    orders[base] = max(orders.get(base, 0), order)
    if not orders or len(orders) != len(ref.odes) or len(orders) > MAX_UNKNOWNS:
        return None
    if min(orders.values()) == 0:
        return None  # an algebraic variable: not a system of this form
    names = ref.model.order_names
    ordered = sorted(orders, key=lambda b: (names.get(b, 999), b))
    return tuple(symbols.signal(b, orders[b]) for b in ordered)


def linear(
    ref: Reference, residual: sympy.Expr, highest: tuple[sympy.Symbol, ...]
) -> Linear | None:
    """``residual`` as a q'' + c; None when it is not linear in them or has higher ones."""
    tops = {symbols.split_derivative(h)[0]: symbols.split_derivative(h)[1] for h in highest}
    for atom in residual.free_symbols:
        if ref.is_signal(atom):
            base, order = symbols.split_derivative(atom)
            if base in tops and order > tops[base]:
                return None  # differentiated: extra dynamics, named by the equation's faults
    coefficients = tuple(sympy.diff(residual, h) for h in highest)
    if any(c.has(*highest) for c in coefficients):
        return None
    rest = residual.xreplace(dict.fromkeys(highest, sympy.S.Zero))
    return Linear(coefficients, rest)


def judge(ref: Reference, residuals: list[sympy.Expr]) -> System | None:
    """The answer's equations (lhs - rhs, in the model's variables) against the model's system;
    None when the system is not of this form. Fewer equations than the model's (one of them
    solved for x'') are judged each on its own; whether they determine the q'' is then not
    asked (``determines`` None)."""
    highest = highest_derivatives(ref)
    if highest is None or not 0 < len(residuals) <= len(highest):
        return None
    model = [linear(ref, e.residual, highest) for e in ref.odes]
    answer = [linear(ref, r, highest) for r in residuals]
    if any(m is None for m in model) or any(a is None for a in answer):
        return None
    rows = [m for m in model if m is not None]
    mine = [a for a in answer if a is not None]
    holds, determines = _numeric(ref, highest, rows, mine)
    if determines is None and all(h is None for h in holds):
        return None
    M = sympy.Matrix([list(r.coefficients) for r in rows])
    try:
        for entry in (*M, *(r.rest for r in rows), *(a.rest for a in mine)):
            guard_size(entry)
        det = sympy.expand(M.det(method="berkowitz"))
        adjugate = M.adjugate(method="berkowitz")
    except TooLarge:
        return None
    solved = -adjugate * sympy.Matrix([r.rest for r in rows])  # det M times the model's q''
    found = System(highest, tuple(rows), tuple(mine), (), determines, det, adjugate)
    judged = []
    for index, (row, held) in enumerate(zip(mine, holds)):
        if held is not True:
            judged.append(Judged(held, False, None, None))
            continue
        scaled = sum((c * s for c, s in zip(row.coefficients, solved)), det * row.rest)
        combination = found.combination(index)
        judged.append(Judged(True, _zero(scaled), combination, _factor(ref, combination)))
    return replace(found, judged=tuple(judged))


def _numeric(
    ref: Reference,
    highest: tuple[sympy.Symbol, ...],
    model: list[Linear],
    answer: list[Linear],
) -> tuple[list[bool | None], bool | None]:
    """Per answer equation, whether it vanishes at the model's q'' at every point; and whether
    the answer's coefficient matrix is nonsingular at some point (False: at none)."""
    exprs = [e for row in (*model, *answer) for e in (*row.coefficients, row.rest)]
    atoms = [a for a in atoms_of(exprs) if a not in highest]
    holds: list[bool | None] = [None] * len(answer)
    determines: bool | None = None
    for group in Sampler(ref.is_signal).draws(atoms, 2, 3):
        for point in group:
            values = [[evaluate(c, point) for c in row.coefficients] for row in model]
            rests = [evaluate(row.rest, point) for row in model]
            if any(v is None for row in values for v in row) or any(r is None for r in rests):
                continue
            solution = solve(values, [-r for r in rests])  # type: ignore[operator]
            if solution is None:
                continue
            mine: list[list | None] = []
            for index, row in enumerate(answer):
                coefficients = [evaluate(c, point) for c in row.coefficients]
                rest = evaluate(row.rest, point)
                if rest is None or any(c is None for c in coefficients):
                    mine.append(None)
                    continue
                mine.append(coefficients)
                parts = [c * s for c, s in zip(coefficients, solution)]
                value = sum(parts, rest)
                scale = max([abs(p) for p in parts] + [abs(rest)])
                if holds[index] is not False:
                    holds[index] = close(value, 0 * value, scale)
            rows = [m for m in mine if m is not None]
            if len(rows) == len(mine) == len(model):
                nonsingular = solve(rows, [1] * len(rows)) is not None
                determines = bool(determines) or nonsingular
    return holds, determines


def _zero(expr: sympy.Expr) -> bool:
    """Zero as a function, decided exactly at random rational points: each angle's sine and
    cosine are 2 t/(1 + t^2) and (1 - t^2)/(1 + t^2) for a rational t (every point of the
    circle but one), the other atoms rationals. A nonzero rational function of these vanishes
    at such a point with negligible probability; two points are asked, both must give 0."""
    expr = sympy.expand_trig(expr)
    trig = expr.atoms(sympy.sin, sympy.cos)
    if any(not f.args[0].is_Symbol for f in trig) or expr.has(sympy.tan, sympy.exp, sympy.log):
        return False
    chooser = random.Random(SEED)
    tried = 0
    for _ in range(2 * EXACT_POINTS):
        point: dict[sympy.Basic, sympy.Expr] = {}
        for f in trig:
            t = sympy.Rational(chooser.randint(-97, 97), chooser.randint(7, 31))
            point[sympy.sin(f.args[0])] = 2 * t / (1 + t**2)
            point[sympy.cos(f.args[0])] = (1 - t**2) / (1 + t**2)
        value = expr.xreplace(point)
        atoms = atoms_of([value])
        value = value.xreplace(
            {a: sympy.Rational(chooser.randint(11, 97), chooser.randint(7, 31)) for a in atoms}
        )
        if value.has(sympy.zoo, sympy.nan, sympy.oo):
            continue  # a pole: another point
        if not value.is_Number:
            value = sympy.expand(value)  # square roots of rationals: a canonical sum
            if value.has(sympy.zoo, sympy.nan, sympy.oo):
                continue
        if value != 0:
            return False
        tried += 1
        if tried == EXACT_POINTS:
            return True
    return False


def normal(expr: sympy.Expr, cancelled: bool = True) -> sympy.Expr:
    """A canonical form of a rational function of sines and cosines: sums of angles expanded,
    numerator and denominator reduced modulo sin(a)^2 + cos(a)^2 - 1 (no sine squared is
    left) and (``cancelled``) cancelled; otherwise each term reduced on its own."""
    expr = sympy.expand_trig(expr)
    angles = sorted(
        {f.args[0] for f in expr.atoms(sympy.sin, sympy.cos)}, key=sympy.default_sort_key
    )
    if not angles:
        return sympy.cancel(expr) if cancelled else expr
    sines = [sympy.Dummy(f"s{i}") for i in range(len(angles))]
    cosines = [sympy.Dummy(f"c{i}") for i in range(len(angles))]
    table = {sympy.sin(a): s for a, s in zip(angles, sines)}
    table.update({sympy.cos(a): c for a, c in zip(angles, cosines)})
    back = {v: k for k, v in table.items()}
    flat = expr.xreplace(table)
    if flat.has(*angles):
        return sympy.cancel(expr) if cancelled else expr
    basis = [s**2 + c**2 - 1 for s, c in zip(sines, cosines)]

    def reduced(polynomial: sympy.Expr) -> sympy.Expr:
        polynomial = sympy.expand(polynomial)
        if not polynomial.has(*sines):
            return polynomial
        return sympy.reduced(polynomial, basis, *sines, *cosines)[1]

    if not cancelled:
        terms = [reduced(n) / d for n, d in (sympy.fraction(t) for t in sympy.Add.make_args(flat))]
        return sympy.Add(*terms).xreplace(back)
    top, bottom = sympy.fraction(sympy.cancel(flat))
    top, bottom = sympy.fraction(sympy.cancel(reduced(top) / reduced(bottom)))
    return sympy.factor(reduced(top) / reduced(bottom)).xreplace(back)


def _factor(ref: Reference, combination: tuple[sympy.Expr, ...]) -> sympy.Expr | None:
    """The product of signals' functions every entry of T_i carries (cos(θ) of cos(θ) times
    the model's equation), None when there is none."""
    tops = [sympy.numer(sympy.together(c)) for c in combination if c != 0]
    if not tops:
        return None
    common = tops[0]
    for other in tops[1:]:
        common = sympy.gcd(common, other)
    factors = [
        base**exponent
        for base, exponent in sympy.factor(common).as_powers_dict().items()
        if any(ref.is_signal(s) for s in base.free_symbols)
    ]
    return sympy.Mul(*factors) if factors else None


def vanishes(ref: Reference, factor: sympy.Expr) -> bool | None:
    """Whether ``factor`` is zero for some states: True when it changes sign (or is zero) at
    sampled points, None when the samples do not show it."""
    points = [p for group in Sampler(ref.is_signal).draws(atoms_of([factor]), 2, 12) for p in group]
    signs = set()
    for point in points:
        value = evaluate(factor, point)
        if value is None:
            continue
        if abs(value) < 1e-12:
            return True
        signs.add(value > 0)
    return True if len(signs) == 2 else None
