"""Why an equation in other variables (check/compare/formulated.py) does not hold: the one term
that would make it hold (a sign, an extra term, a coefficient, a missing term), named by its
element, found by the rank of the model's relations with that term changed."""

from __future__ import annotations

import sympy

from modelgen.check.compare.formulation import ONE, Description, Ranks, Row, S
from modelgen.check.reference import Reference
from modelgen.check.verdict import Fault
from modelgen.expr import symbols


def _term(ref: Reference, column: str, power: int, coefficient: sympy.Expr) -> sympy.Expr:
    if column == ONE:
        return coefficient
    return coefficient * symbols.signal(column, power)


def _shown(ref: Reference, column: str, power: int, coefficient: sympy.Expr) -> str:
    """A term as the feedback prints terms: ((b2 + b1 n^2)/n^2) θ1', -R2 q2'."""
    if column == ONE:
        return ref.show(coefficient)
    return ref.show_term(symbols.signal(column, power), coefficient)


def _label(ref: Reference, chosen: Description, monomial: sympy.Expr) -> str:
    """'the resistor R2 (R2) term' (its element), 'the damping term' (its role), else the
    term by its variable ('the iL term')."""
    role = str(chosen.labels.get(monomial) or getattr(ref.roles.get(monomial), "name", ""))
    role = ref.labels.get(role, role)
    if role:
        return f"the {role}" if role.endswith("term") else f"the {role} term"
    return f"the {ref.show(monomial)} term"


def _pieces(row: Row) -> list[tuple[str, int, sympy.Expr]]:
    found = []
    for column, entry in row.entries.items():
        poly = sympy.Poly(entry, S)
        for (power,), coefficient in poly.terms():
            found.append((column, power, coefficient))
    return found


def _with(row: Row, column: str, power: int, change: sympy.Expr) -> Row:
    entries = dict(row.entries)
    entries[column] = sympy.expand(entries.get(column, sympy.S.Zero) + change * S**power)
    return Row({k: v for k, v in entries.items() if v != 0})


def diagnose(
    ref: Reference,
    chosen: Description,
    relations: list[Row],
    row: Row,
    ranks: Ranks,
    whole: int,
    allowed: set[str],
) -> list[Fault]:
    """The one term that makes the equation hold: a sign, an extra term, a coefficient, a
    missing term; else that it is no combination of the model's equations."""
    pieces = _pieces(row)
    for column, power, coefficient in pieces:
        label = _label(ref, chosen, _term(ref, column, power, sympy.S.One))
        if ranks.rank([*relations, _with(row, column, power, -2 * coefficient)]) == whole:
            return [
                Fault(
                    "sign_error",
                    f"sign error on {label}: {_shown(ref, column, power, coefficient)} should be "
                    f"{_shown(ref, column, power, -coefficient)}",
                )
            ]
        if ranks.rank([*relations, _with(row, column, power, -coefficient)]) == whole:
            return [
                Fault(
                    "extra_term",
                    f"{label} {_shown(ref, column, power, coefficient)} does not belong in "
                    "this equation",
                )
            ]
    present = {(c, p) for c, p, _ in pieces}
    # A fix in the variables the student wrote: their own terms first, then the model's.
    model_pieces = [(c, p) for r in relations for c, p, _ in _pieces(r)]
    top = max((p for _, p in [*model_pieces, *((c, p) for c, p, _ in pieces)]), default=0)
    every = [(c, p) for c in sorted(allowed) if c in chosen.variables for p in range(top + 1)]
    candidates = [
        (c, p)
        for c, p in dict.fromkeys([(c, p) for c, p, _ in pieces] + model_pieces + every)
        if c in allowed
    ]
    for column, power in candidates:
        unit = Row({column: S**power})
        with_unit = ranks.rank([*relations, unit])
        if with_unit is None or with_unit == whole:
            continue  # that term alone is a consequence of the model: it cannot be located
        if ranks.rank([*relations, unit, row]) != with_unit:
            continue
        change = _solve(relations, row, unit, ranks.columns)
        if change is None:
            continue
        label = _label(ref, chosen, _term(ref, column, power, sympy.S.One))
        if (column, power) in present:
            yours = next(c for c2, p2, c in pieces if (c2, p2) == (column, power))
            wanted = sympy.cancel(yours + change)
            return [
                Fault(
                    "wrong_coefficient",
                    f"wrong coefficient on {label} "
                    f"({ref.show(_term(ref, column, power, sympy.S.One))}): "
                    f"{ref.show(yours)} where {ref.show(wanted)} is expected",
                )
            ]
        return [Fault("missing_term", f"{label} {_shown(ref, column, power, change)} is missing")]
    return [
        Fault(
            "mismatch",
            f"it does not hold on the model's solutions: it is no combination of {chosen.name}",
        )
    ]


def _solve(relations: list[Row], row: Row, unit: Row, columns: list[str]) -> sympy.Expr | None:
    """mu with row + mu * unit in the span of the relations, free of s; None if there is none."""
    lambdas = sympy.symbols(f"lambda0:{len(relations)}")
    mu = sympy.Symbol("mu")
    equations = []
    for column in columns:
        combined = sum(
            (lam * r.entries.get(column, sympy.S.Zero) for lam, r in zip(lambdas, relations)),
            sympy.S.Zero,
        )
        equations.append(
            combined
            - row.entries.get(column, sympy.S.Zero)
            - mu * unit.entries.get(column, sympy.S.Zero)
        )
    solution = sympy.linsolve(equations, [*lambdas, mu])
    for values in solution:
        value = sympy.cancel(values[-1])
        if value.free_symbols & ({mu, *lambdas, S}):
            return None
        return value if value != 0 else None
    return None
