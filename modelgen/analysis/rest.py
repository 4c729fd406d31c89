"""The equilibria of a model from its governing equations at rest: every rate q', q'' of every
coordinate 0 and the inputs at their constant values leave G(q) = 0 (the cart-pendulum's
m g l sin θ = 0), solved coordinate by coordinate, never the state form's M(q)⁻¹ expressions.

The solve, in the order tried: an equation in one coordinate is solved for it (an angle whose
shift by 2π leaves the equations as they are, in (-π, π]; any other coordinate on the real
line); an equation that factors is split into its factors ((L0 + s) sin θ = 0: s = -L0 or
sin θ = 0); equations linear in their nonlinear terms are eliminated against each other (the
two-link arm's cos q1 and cos(q1 + q2)); an equation linear in a coordinate with a coefficient
free of the coordinates gives it in terms of the others (k s = m g cos θ). Only real roots are
kept: a root sympy proves non-real is dropped, and one whose realness depends on the parameters
is not listed but said to be undecided. What cannot be solved this way is reported, never
guessed, and the caller searches numerically where it can (modelgen.analysis.roots).
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field

import sympy

from modelgen.expr import symbols
from modelgen.expr.printer import to_display

Point = dict[sympy.Symbol, sympy.Expr | None]  # None: any value
MAX_BRANCHES = 64  # cases (factors times roots) tried in all: beyond this the set is undecided


@dataclass(frozen=True)
class Rest:
    """The equations at rest: G(q) = 0 for the ``coordinates`` they hold; ``free`` ones appear in
    none (the cart's x: it rests anywhere); ``periodic`` ones repeat every 2π."""

    equations: tuple[sympy.Expr, ...]
    coordinates: tuple[sympy.Symbol, ...]
    free: tuple[sympy.Symbol, ...]
    periodic: tuple[sympy.Symbol, ...]


def at_rest(
    residuals: Sequence[sympy.Expr],
    unknowns: Sequence[str],
    orders: Sequence[int],
    constant: Mapping[sympy.Symbol, sympy.Expr],
) -> Rest:
    """The residuals with every rate of the unknowns and of the signals 0, the signals at
    ``constant``."""
    still: dict[sympy.Symbol, sympy.Expr] = dict(constant)
    for name, order in zip(unknowns, orders):
        for k in range(1, order + 2):
            still[symbols.signal(name, k)] = sympy.S.Zero
    for signal in constant:
        for k in range(1, 4):
            still[symbols.signal(signal.name, k)] = sympy.S.Zero
    coordinates = [symbols.signal(name) for name in unknowns]
    equations = []
    for residual in residuals:
        value = sympy.expand(residual.xreplace(still))
        if value != 0:
            equations.append(value)
    held = [q for q in coordinates if any(e.has(q) for e in equations)]
    free = [q for q in coordinates if q not in held]
    periodic = [q for q in coordinates if _periodic(residuals, q)]
    return Rest(tuple(equations), tuple(held), tuple(free), tuple(periodic))


def _periodic(residuals: Sequence[sympy.Expr], q: sympy.Symbol) -> bool:
    """Whether q enters only through sin, cos and tan, so that q + 2π gives the same equations
    (a pendulum's angle; not one with a torsional spring k θ)."""
    trig = (sympy.sin, sympy.cos, sympy.tan)
    if not any(atom.has(q) for r in residuals for atom in r.atoms(*trig)):
        return False
    shift = {q: q + 2 * sympy.pi}
    return all(sympy.expand(r.xreplace(shift) - r) == 0 for r in residuals)


@dataclass
class Solved:
    """The real solutions found (each coordinate to its value, None for any value), and what
    was left undecided or excluded, in words."""

    points: list[Point] = field(default_factory=list)
    undecided: list[str] = field(default_factory=list)
    excluded: list[str] = field(default_factory=list)
    branches: int = 0
    show: Callable[[sympy.Expr], str] = to_display  # an expression in the model's words


def solve_rest(
    rest: Rest,
    admissible: Callable[[Mapping[sympy.Symbol, sympy.Expr]], str | None],
    solved: Solved,
) -> None:
    """Fill ``solved`` (a record the caller keeps, so that a time limit keeps what was found).
    ``admissible`` says why a (partial) point is excluded (the state form undefined there: a
    singular mass matrix), or None."""
    _branch(list(rest.equations), list(rest.coordinates), {}, [], rest, admissible, solved)


def _branch(
    equations: list[sympy.Expr],
    pending: list[sympy.Symbol],
    known: dict[sympy.Symbol, sympy.Expr],
    later: list[tuple[sympy.Symbol, sympy.Expr]],
    rest: Rest,
    admissible: Callable[[Mapping[sympy.Symbol, sympy.Expr]], str | None],
    solved: Solved,
) -> None:
    solved.branches += 1
    if solved.branches > MAX_BRANCHES:
        if not any(text.startswith("more than") for text in solved.undecided):
            solved.undecided.append(f"more than {MAX_BRANCHES} cases to solve")
        return
    left = []
    for equation in equations:
        value = sympy.expand(equation.xreplace(known)) if known else equation
        if value == 0:
            continue
        if not value.free_symbols & set(pending):
            if value.is_zero is False or value.is_number:
                return  # no solution on this branch: the constant is not 0
            solved.undecided.append(
                f"{solved.show(value)} = 0 (it holds for some parameter values)"
            )
            return
        left.append(value)
    if not left:
        point: Point = {**known, **dict.fromkeys(pending)}
        for symbol, expr in reversed(later):
            point[symbol] = expr.xreplace({k: v for k, v in point.items() if v is not None})
        why = admissible({k: v for k, v in point.items() if v is not None})
        if why is not None:
            solved.excluded.append(why)
        elif not any(_same(point, p) for p in solved.points):
            solved.points.append(point)
        return

    def go(new: list[sympy.Expr], value: dict[sympy.Symbol, sympy.Expr]) -> None:
        ahead = {**known, **value}
        why = admissible(ahead)
        if why is not None:
            solved.excluded.append(why)
            return
        _branch(new, [p for p in pending if p not in value], ahead, later, rest, admissible, solved)

    single = [
        (e, (e.free_symbols & set(pending)).pop()) for e in left if _unknowns(e, pending) == 1
    ]
    if single:
        equation, q = single[0]
        others = [e for e in left if e is not equation]
        roots, undecided = _roots(equation, q, q in rest.periodic, solved.show)
        solved.undecided.extend(undecided)
        for root in roots:
            go(others, {q: root})
        return
    for index, equation in enumerate(left):
        factors = [f for f in sympy.Mul.make_args(sympy.factor(equation)) if _unknowns(f, pending)]
        if len(factors) > 1:
            others = left[:index] + left[index + 1 :]
            for factor in factors:
                base = _root_factor(factor)
                if base is None:
                    continue
                _branch([base, *others], pending, known, later, rest, admissible, solved)
            return
    reduced = _eliminated(left, pending)
    if reduced is not None:
        _branch(reduced, pending, known, later, rest, admissible, solved)
        return
    for equation in left:
        for q in pending:
            slope = sympy.diff(equation, q)
            if slope != 0 and not _unknowns(slope, pending) and slope.is_zero is False:
                value = sympy.expand(q - equation / slope)
                if not value.has(q):
                    others = [
                        sympy.expand(e.xreplace({q: value})) for e in left if e is not equation
                    ]
                    remaining = [p for p in pending if p != q]
                    _branch(
                        others, remaining, known, [*later, (q, value)], rest, admissible, solved
                    )
                    return
    shown = "; ".join(f"{solved.show(e)} = 0" for e in left)
    solved.undecided.append(f"no closed form for {shown}")


def _unknowns(expr: sympy.Expr, pending: Sequence[sympy.Symbol]) -> int:
    return len(expr.free_symbols & set(pending))


def _eliminated(
    equations: list[sympy.Expr], pending: list[sympy.Symbol]
) -> list[sympy.Expr] | None:
    """The equations row-reduced as linear in their terms that hold coordinates (each term's
    coordinate-dependent factor a column, those of most coordinates eliminated first), when that
    leaves an equation in fewer coordinates than any before; else None."""
    rows: list[dict[sympy.Expr, sympy.Expr]] = []
    for equation in equations:
        row: dict[sympy.Expr, sympy.Expr] = {}
        for term in sympy.Add.make_args(equation):
            coefficient, part = term.as_independent(*pending, as_Add=False)
            row[part] = row.get(part, sympy.S.Zero) + coefficient
        rows.append(row)
    columns = sorted(
        {c for row in rows for c in row},
        key=lambda c: (-_unknowns(c, pending), sympy.default_sort_key(c)),
    )
    before = min(_unknowns(e, pending) for e in equations)
    used: set[int] = set()
    for column in columns:
        if _unknowns(column, pending) == 0:
            continue
        pivot = next(
            (
                i
                for i, row in enumerate(rows)
                if i not in used and sympy.factor(row.get(column, 0)).is_zero is False
            ),
            None,
        )
        if pivot is None:
            continue
        used.add(pivot)
        lead = rows[pivot][column]
        for i, row in enumerate(rows):
            factor = row.get(column, sympy.S.Zero)
            if i == pivot or factor == 0:
                continue
            ratio = factor / lead
            merged = {
                c: sympy.cancel(row.get(c, 0) - ratio * rows[pivot].get(c, 0)) for c in columns
            }
            rows[i] = {c: v for c, v in merged.items() if v != 0}
    reduced = [sympy.Add(*(v * c for c, v in row.items())) for row in rows]
    reduced = [e for e in reduced if e != 0]
    if not reduced or min(_unknowns(e, pending) for e in reduced) >= before:
        return None
    return reduced


def _roots(
    equation: sympy.Expr, q: sympy.Symbol, periodic: bool, show: Callable[[sympy.Expr], str]
) -> tuple[list[sympy.Expr], list[str]]:
    """The real roots of ``equation`` in q (in (-π, π] when q repeats every 2π), and what was
    undecided."""
    domain = sympy.Interval.Lopen(-sympy.pi, sympy.pi) if periodic else sympy.S.Reals
    found: list[sympy.Expr] = []
    undecided: list[str] = []
    for factor in sympy.Mul.make_args(sympy.factor(equation)):
        base = _root_factor(factor)
        if base is None or not base.has(q):
            continue
        result = sympy.solveset(base, q, domain)
        if isinstance(result, sympy.Intersection) and sympy.S.Reals in result.args:
            finite = [a for a in result.args if isinstance(a, sympy.FiniteSet)]
            result = finite[0] if len(finite) == 1 else result
        if result is sympy.S.EmptySet:
            continue
        if not isinstance(result, sympy.FiniteSet):
            condition = _trig_condition(base, q, show)
            undecided.append(condition or f"no closed form for {show(base)} = 0")
            continue
        for root in result.args:
            if root.is_real is False:
                continue  # a complex root is no equilibrium
            if root.is_real is None or root.has(sympy.I):
                undecided.append(f"{show(q)} = {show(root)} is real only for some parameter values")
                continue
            if root.has(symbols.t):
                undecided.append(f"{show(q)} = {show(root)} moves with t: no equilibrium")
                continue
            if not any(sympy.simplify(root - r) == 0 for r in found):
                found.append(root)
    return found, undecided


def _trig_condition(
    equation: sympy.Expr, q: sympy.Symbol, show: Callable[[sympy.Expr], str]
) -> str | None:
    """For a sin q + c = 0 (or cos q), its roots and the condition on the parameters under
    which they exist (|c/a| <= 1), which the parameters' symbols leave open; None for another
    equation."""
    for function, roots in (
        (sympy.sin, ("asin({r})", "π - asin({r})")),
        (sympy.cos, ("acos({r})", "-acos({r})")),
    ):
        z = sympy.Dummy()
        written = equation.xreplace({function(q): z})
        if written.has(q) or not written.has(z):
            continue
        polynomial = sympy.Poly(written, z)
        if polynomial.degree() != 1:
            return None
        a, c = polynomial.all_coeffs()
        ratio = sympy.factor(-c / a)
        top, bottom = sympy.fraction(ratio)
        if bottom.is_positive and not sympy.Abs(top).has(sympy.Abs):
            condition = f"{show(sympy.Abs(top))} <= {show(bottom)}"  # b <= m g l, for -b too
        elif bottom.is_positive:
            condition = f"|{show(top)}| <= {show(bottom)}"
        else:
            condition = f"|{show(ratio)}| <= 1"
        text = show(ratio)
        text = f"({text})" if ratio.is_Add else text
        shown = " and ".join(f"{show(q)} = {r.format(r=text)}" for r in roots)
        return (
            f"{show(function(q))} = {show(ratio)} has the roots {shown} only when {condition}, "
            "which these parameters leave open"
        )
    return None


def _root_factor(factor: sympy.Expr) -> sympy.Expr | None:
    """The factor whose zeros are the product's: f for f^2; None for 1/f, never zero."""
    if factor.is_Pow:
        return factor.base if factor.exp.is_positive else None
    return factor


def _same(one: Point, other: Point) -> bool:
    for key, value in one.items():
        there = other.get(key)
        if (value is None) != (there is None):
            return False
        if (
            value is not None
            and there is not None
            and value != there
            and sympy.simplify(value - there) != 0
        ):
            return False
    return True


def sort_key(point: Point, order: Sequence[sympy.Symbol]) -> list[tuple]:
    """Numeric values in increasing order, then symbolic ones, then 'any'."""
    key: list[tuple] = []
    for q in order:
        value = point.get(q)
        if value is None:
            key.append((2,))
        elif value.is_number:
            key.append((0, float(value)))
        else:
            key.append((1, sympy.default_sort_key(value)))
    return key
