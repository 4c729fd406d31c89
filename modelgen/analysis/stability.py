"""The stability of an equilibrium from its linearization: the eigenvalues of A, found factor by
factor of det(sI - A), and on which side of the imaginary axis each lies.

Lyapunov's indirect method: every eigenvalue with a negative real part makes the equilibrium
(locally) asymptotically stable, one with a positive real part makes it unstable, also for the
nonlinear model. An eigenvalue on the axis (0, or ±jω with nothing to the right) is marginal:
then the linearization does not decide the nonlinear model's stability, and the verdict says so.
A factor of degree 3 or more is decided by the Routh-Hurwitz test on its coefficients (the signs
of the Routh array's first column, from the Hurwitz determinants); parameters are positive.
"""

from __future__ import annotations

import itertools
from collections.abc import Callable
from dataclasses import dataclass

import sympy

from modelgen.analysis.numeric_roots import numeric_roots
from modelgen.expr.printer import to_display

S = sympy.Symbol("s")
LEFT, AXIS, RIGHT, UNKNOWN = "left", "axis", "right", "unknown"
TOLERANCE = 1e-9  # numeric roots: |Re| below this counts as on the axis
MAX_FACTORED_OPS = 400  # det(sI - A) is factored (for its roots in closed form) up to this size
MAX_SMALL_OPS = 120  # an A this small has its det(sI - A) taken directly


@dataclass(frozen=True)
class Eigenvalues:
    """The eigenvalues, each factor of det(sI - A) as one item: ("root", r) a root r; ("pm", w)
    the pair ±sqrt(w); ("pmj", w) the pair ±j sqrt(w); ("poly", p) the roots of p (in s), left unsolved;
    ("charpoly", n) the n roots of det(sI - A), too long to show."""

    items: tuple[tuple[str, sympy.Basic, int], ...]  # (kind, value, multiplicity)
    sides: tuple[str, ...]  # LEFT, AXIS, RIGHT or UNKNOWN, one per item
    deciding: tuple[sympy.Expr, ...] = ()  # whose sign, unknown, decides an UNKNOWN item


def eigenvalues(
    a: sympy.MatrixBase, undamped: Callable[[], str | None] | None = None
) -> Eigenvalues:
    """The eigenvalues of A factor by factor; ``undamped`` decides a factor the coefficients
    leave undecided, when A is a mechanism's without damping (modelgen.analysis.equilibria)."""
    coefficients, scaled = _charpoly(a)
    zeros = 0
    while len(coefficients) > 1 and coefficients[-1] == 0:
        coefficients.pop()
        zeros += 1
    items: list[tuple[str, sympy.Basic, int]] = []
    sides: list[str] = []
    deciding: list[sympy.Expr] = []
    if zeros:
        items.append(("root", sympy.S.Zero, zeros))
        sides.append(AXIS)
    floating = any(c.has(sympy.Float) for c in coefficients)
    # Over floats sympy's own domain would rewrite s^2 + ... as 1.0 s^2 + 17.76 (1.0 L + ...).
    rest = sympy.Poly(coefficients, S, domain="EX") if floating else sympy.Poly(coefficients, S)
    if rest.degree() < 1:
        return Eigenvalues(tuple(items), tuple(sides), ())
    factors = [(rest, 1)]  # a long polynomial: factoring costs far more than deciding its side
    exact = not rest.as_expr().has(sympy.Float)  # floats: their roots are found numerically
    if exact and not scaled and sympy.count_ops(rest.as_expr()) <= MAX_FACTORED_OPS:
        factors = sympy.factor_list(rest)[1]
    for factor, multiplicity in sorted(factors, key=lambda f: (f[0].degree(), str(f[0]))):
        item, side = _factor(sympy.Poly(factor, S))
        if side == UNKNOWN and undamped is not None and _even(item):
            side = undamped() or UNKNOWN
        if side == UNKNOWN and item[0] in ("root", "ratio"):
            deciding.extend(_undecided_factors(item[1]))
            item = ("poly", sympy.Poly(factor, S))
        if scaled:  # the roots of det(sI - N), N = d A: the sides are A's, not the values
            item = ("charpoly", sympy.Integer(rest.degree()))
        items.append((*item, multiplicity))
        sides.append(side)
    return Eigenvalues(tuple(items), tuple(sides), tuple(dict.fromkeys(deciding)))


def _charpoly(a: sympy.MatrixBase) -> tuple[list[sympy.Expr], bool]:
    """det(sI - A)'s coefficients, highest power first, and False; or, for a large A, those of
    det(sI - N) with N = d A, d > 0 the common denominator of A's entries, and True: its roots
    are d times A's, on the same sides of the axis, and it has polynomial entries, far faster
    than A's fractions."""
    if sum(sympy.count_ops(e) for e in a) <= MAX_SMALL_OPS:
        # Floats held as symbols meanwhile: over floats, charpoly and factor write 1.0 s^2 and
        # 17.76 (1.0 L + 0.0563063063063063 C R) for s^2 and C R + 17.76 L.
        from modelgen.analysis.linearize import floats_held

        packed = floats_held(
            lambda m: sympy.Matrix([[sympy.factor(c) for c in _coefficients(sympy.Matrix(m))]]),
            sympy.ImmutableMatrix(a),
        )
        return list(packed), False
    fractions = [sympy.fraction(sympy.together(e)) for e in a]
    d = sympy.lcm_list([den for _, den in fractions])
    if d.is_positive is not True:
        return [sympy.cancel(c) for c in _coefficients(sympy.Matrix(a))], False
    entries = [
        num if den == d else sympy.expand(num * sympy.cancel(d / den)) for num, den in fractions
    ]
    numerators = sympy.Matrix(a.rows, a.cols, entries)
    return [sympy.expand(c) for c in _coefficients(numerators)], True


def _coefficients(a: sympy.Matrix) -> list[sympy.Expr]:
    """det(sI - A)'s coefficients. sympy's block-triangular charpoly sorts its factors and
    fails on entries it cannot order (l'(t) at g = 0 in a reeled pendulum: TypeError); the
    Berkowitz determinant has no sort."""
    try:
        return list(a.charpoly(S).all_coeffs())
    except TypeError:
        eye = sympy.eye(a.rows)
        return list(sympy.Poly((S * eye - a).det(method="berkowitz"), S).all_coeffs())


def _even(item: tuple[str, sympy.Basic]) -> bool:
    kind, value = item
    return kind == "poly" and all(k % 2 == 0 for (k,) in value.monoms())


def _undecided_factors(value: sympy.Basic) -> list[sympy.Expr]:
    """The factors of a product whose signs the parameters leave open: m g - k L0."""
    bases = [f.base if f.is_Pow else f for f in sympy.Mul.make_args(sympy.factor(value))]
    return [b for b in bases if _sign(b) is None]


def _sign(value: sympy.Expr) -> int | None:
    if value.is_positive is None and sympy.count_ops(value) <= MAX_FACTORED_OPS:
        value = sympy.factor(value)
    if value.is_positive:
        return 1
    if value.is_negative:
        return -1
    if value.is_zero:
        return 0
    return None


def _factor(p: sympy.Poly) -> tuple[tuple[str, sympy.Basic], str]:
    coefficients = p.all_coeffs()
    lead = _sign(coefficients[0])
    if lead is not None and lead < 0:
        p, coefficients = -p, [-c for c in coefficients]
        lead = 1
    degree = p.degree()
    if degree == 1:
        root = sympy.factor(-coefficients[1] / coefficients[0])
        sign = _sign(root)
        side = {None: UNKNOWN, 1: RIGHT, -1: LEFT, 0: AXIS}[sign]
        return ("root", root), side
    if all(c.is_number for c in coefficients):
        return ("poly", p), _numeric_side(p)
    if degree == 2 and coefficients[1] == 0:
        ratio = sympy.factor(coefficients[2] / coefficients[0])
        sign = _sign(ratio)
        if sign == 1:
            return ("pmj", ratio), AXIS
        if sign == -1:
            return ("pm", -ratio), RIGHT
        return ("ratio", ratio), UNKNOWN
    return ("poly", p), _routh_side(coefficients, lead)


def _numeric_side(p: sympy.Poly) -> str:
    found = numeric_roots(p, 30)
    if found is None:
        return UNKNOWN
    parts = [complex(r).real for r in found]
    if any(re > TOLERANCE for re in parts):
        return RIGHT
    if any(abs(re) <= TOLERANCE for re in parts):
        return AXIS
    return LEFT


def _routh_side(coefficients: list[sympy.Expr], lead: int | None) -> str:
    """RIGHT when a root has a positive real part, LEFT when every root has a negative one."""
    signs = [_sign(c) for c in coefficients]
    if lead == 1 and any(s == -1 for s in signs):
        return RIGHT  # a root in the closed left half plane only gives positive coefficients
    if lead != 1 or any(s is None for s in signs):
        return UNKNOWN
    if any(s == 0 for s in signs):
        return UNKNOWN  # a zero coefficient: roots on or right of the axis, not told apart
    column = [sympy.S.One, *_hurwitz(coefficients)]
    first = [_sign(column[0] * coefficients[0])]
    for previous, current in itertools.pairwise(column):
        first.append(_sign(sympy.cancel(current / previous)))
    if any(s is None or s == 0 for s in first):
        return UNKNOWN
    changes = sum(1 for x, y in itertools.pairwise(first) if x != y)
    return RIGHT if changes else LEFT


def _hurwitz(coefficients: list[sympy.Expr]) -> list[sympy.Expr]:
    """The leading principal minors Δ1 ... Δn of the Hurwitz matrix of a0 s^n + ... + an."""
    n = len(coefficients) - 1

    def a(k: int) -> sympy.Expr:
        return coefficients[k] if 0 <= k <= n else sympy.S.Zero

    matrix = sympy.Matrix(n, n, lambda i, j: a(2 * j - i + 1))
    return [sympy.factor(matrix[:k, :k].det()) for k in range(1, n + 1)]


def stability(a: sympy.MatrixBase) -> str:
    """The verdict on the equilibrium whose linearization has this A."""
    return verdict(eigenvalues(a))


def undamped_side(
    a: sympy.MatrixBase, mass: sympy.MatrixBase, pairs: list[tuple[int, int]]
) -> str | None:
    """A mechanism with no damping at rest: x = (q, q'), q'' = X q with X = -M⁻¹K. When K =
    -M X is symmetric (the forces at rest conservative), M⁻¹K has K's inertia (Sylvester's law),
    so K positive definite puts every eigenvalue s = ±j sqrt(λ) on the axis, and K with a
    negative direction (a diagonal entry or det K < 0) gives a real s > 0. None: not decided."""
    positions = [i for i, _ in pairs]
    rates = [j for _, j in pairs]
    for i, j in pairs:
        if any(a[i, c] != (1 if c == j else 0) for c in range(a.cols)):
            return None
        if any(a[j, c] != 0 for c in rates):
            return None  # damped, or a rate enters: the coefficients decide
    x = sympy.Matrix([[a[j, i] for i in positions] for j in rates])
    stiffness = (-sympy.Matrix(mass) * x).applyfunc(sympy.cancel)
    if any(
        sympy.cancel(stiffness[r, c] - stiffness[c, r]) != 0
        for r in range(x.rows)
        for c in range(r)
    ):
        return None
    n = x.rows
    if any(_sign(stiffness[k, k]) == -1 for k in range(n)):
        return RIGHT
    minors = [_sign(sympy.cancel(stiffness[:k, :k].det())) for k in range(1, n + 1)]
    if all(m == 1 for m in minors):
        return AXIS
    if minors[-1] == -1:
        return RIGHT
    return None


def verdict(found: Eigenvalues) -> str:
    sides = found.sides
    if RIGHT in sides:
        return (
            "unstable (an eigenvalue has a positive real part: unstable also for the nonlinear "
            "model)"
        )
    if UNKNOWN in sides:
        if found.deciding:
            named = ", ".join(to_display(e) for e in found.deciding)
            return f"unknown (the sign of {named} decides it, and the parameters do not fix it)"
        return "unknown (the signs of the eigenvalues' real parts depend on the parameters)"
    if AXIS in sides:
        kinds = {kind for (kind, _, _), side in zip(found.items, sides) if side == AXIS}
        where = "an eigenvalue 0" if kinds == {"root"} else "eigenvalues on the imaginary axis"
        return (
            f"marginal ({where}, none to the right): the linearization does not decide the "
            "stability of the nonlinear model"
        )
    return "asymptotically stable"
