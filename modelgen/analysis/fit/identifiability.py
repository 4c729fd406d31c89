"""Which estimated quantities this data can tell apart, from the Jacobian of the fit.

The Jacobian is taken in log-parameters (d prediction / d ln p), so that a direction of its null
space is a product of powers that leaves the prediction unchanged: a free response of the
mass-spring-damper does not change when m, b and k are scaled together, the null direction
(1, 1, 1). The identifiable combinations are the monomials whose exponent vectors are orthogonal
to the null space; with one parameter of each null direction fixed (the one with the largest
share of it, the first declared on a tie) they are each other parameter over its powers of
those: b/m and k/m.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from fractions import Fraction
from typing import Any

# Below this fraction of the largest singular value a direction counts as undetermined: the
# prediction is computed exactly (the matrix exponential) or to a solver's tolerance (an ODE).
RANK_TOLERANCE = {"exact": 1e-7, "ode": 1e-4}


@dataclass(frozen=True)
class Combination:
    """A product of powers of parameters that the data determines: (name, exponent) pairs."""

    powers: tuple[tuple[str, Fraction | float], ...]

    def text(self) -> str:
        up = [(n, e) for n, e in self.powers if e > 0]
        down = [(n, -e) for n, e in self.powers if e < 0]

        def part(items: list[tuple[str, Fraction | float]]) -> str:
            return "*".join(n if e == 1 else f"{n}^{_exponent(e)}" for n, e in items)

        top = part(up) or "1"
        if not down:
            return top
        bottom = part(down)
        return f"{top}/({bottom})" if len(down) > 1 else f"{top}/{bottom}"


@dataclass(frozen=True)
class Identifiability:
    identifiable: bool
    undetermined: tuple[str, ...]  # the quantities a null direction moves
    fixed: tuple[str, ...]  # one to fix for each null direction
    combinations: tuple[Combination, ...]  # what can be estimated instead
    condition: float  # largest over smallest singular value of the log-Jacobian
    null: tuple[tuple[float, ...], ...]  # the null directions, each scaled to its largest entry


def _exponent(e: Fraction | float) -> str:
    if isinstance(e, Fraction):
        return str(e.numerator) if e.denominator == 1 else f"({e.numerator}/{e.denominator})"
    return f"{e:.3g}"


def analyse(
    jacobian: Any, names: Sequence[str], logarithmic: Sequence[bool], path: str
) -> Identifiability:
    """The identifiability of ``names`` from the log-scaled ``jacobian`` (rows: weighted
    residuals; columns: d/d ln p for a parameter, d/dx scaled by its size for an initial state)."""
    import numpy

    _, singular, vt = numpy.linalg.svd(jacobian, full_matrices=False)
    top = float(singular[0]) if len(singular) else 0.0
    count = len(names)
    full = numpy.zeros(count)
    full[: len(singular)] = singular
    tolerance = RANK_TOLERANCE[path] * top
    small = [i for i in range(count) if full[i] <= tolerance]
    condition = float(top / full[-1]) if full[-1] > 0 else float("inf")
    if not small:
        return Identifiability(True, (), (), (), condition, ())
    basis = vt[small, :]  # null directions as rows
    fixed = _choose_fixed(basis)
    reduced = numpy.linalg.solve(basis[:, fixed], basis)  # reduced[j, fixed[j]] = 1
    reduced[numpy.abs(reduced) < 1e-9] = 0.0
    moved = [i for i in range(count) if numpy.any(reduced[:, i] != 0)]
    undetermined = tuple(names[i] for i in moved)
    fixed_names = tuple(names[i] for i in fixed)
    combinations: list[Combination] = []
    if all(logarithmic[i] for i in moved):
        for i in range(count):
            if i in fixed or not logarithmic[i]:
                continue
            powers: list[tuple[str, Fraction | float]] = [(names[i], Fraction(1))]
            for j, f in enumerate(fixed):
                power = _rational(-float(reduced[j, i]))
                if power != 0:
                    powers.append((names[f], power))
            order = {name: k for k, name in enumerate(names)}
            combinations.append(Combination(tuple(sorted(powers, key=lambda e: order[e[0]]))))
    null = tuple(
        tuple(float(v) for v in row / row[numpy.argmax(numpy.abs(row))]) for row in reduced
    )
    return Identifiability(False, undetermined, fixed_names, tuple(combinations), condition, null)


def _choose_fixed(basis: Any) -> list[int]:
    """One column for each null direction: the largest remaining share, the first on a tie."""
    import numpy

    rest = numpy.array(basis, dtype=float)
    chosen: list[int] = []
    for _ in range(rest.shape[0]):
        norms = numpy.linalg.norm(rest, axis=0)
        norms[chosen] = -1.0
        best = float(norms.max())
        pick = int(numpy.flatnonzero(norms >= best * (1 - 1e-6))[0])
        chosen.append(pick)
        column = rest[:, pick] / numpy.linalg.norm(rest[:, pick])
        rest = rest - numpy.outer(column, column @ rest)
    return chosen


def _rational(value: float) -> Fraction | float:
    """A small fraction when the exponent is one (to 1e-3), else the number."""
    fraction = Fraction(value).limit_denominator(12)
    return fraction if abs(float(fraction) - value) < 1e-3 else value
