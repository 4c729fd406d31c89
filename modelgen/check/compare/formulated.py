"""Grade governing equations written in other variables than the model's (outputs' names, the
mesh charges before reduction): correct when they hold on the model's solutions and determine
them (check/compare/formulation.py says how), each failing equation diagnosed by the one term
that would make it hold."""

from __future__ import annotations

import re
from dataclasses import replace

import sympy

from modelgen.check.compare.formulation import (
    ONE,
    Description,
    Ranks,
    Row,
    S,
    as_row,
    degree,
    descriptions,
    determinant,
    same_polynomial,
)
from modelgen.check.compare.reference import Reference
from modelgen.check.read.answers import Answer
from modelgen.check.read.parse import equation
from modelgen.check.verdict import UNDECIDED, Fault, Result, correct, wrong
from modelgen.elements.coupling import Constraint
from modelgen.errors import ExprError
from modelgen.expr import symbols
from modelgen.expr.namespace import signal_entry


def formulated(ref: Reference, answers: list[Answer]) -> list[Result] | None:
    """The results, or None when the answers use only the model's own variables."""
    model = ref.model
    outputs = [name for name, _ in model.derivation.outputs]
    balanced = [getattr(b, "coordinate", "") for b in model.derivation.balances]
    tied = [n for e in model.spec.elements if isinstance(e, Constraint) for n in e.relation()[:2]]
    unknowns = set(model.derivation.unknowns) | {
        s.rstrip("'") for s in model.derivation.meanings.values()
    }
    extras = [
        n
        for n in dict.fromkeys([*outputs, *balanced, *tied])
        if n and n not in unknowns and (n not in ref.signals or n in tied)
    ]
    if not extras:
        return None
    words = {w for a in answers for w in re.findall(r"[A-Za-z_][A-Za-z_0-9]*", a.text)}
    if not words & {*extras, *outputs, *(_latex_name(n) for n in (*extras, *outputs))}:
        return None  # (a cheap look first: most answers use the model's own variables)
    namespace = ref.namespace.with_entries(
        {n: signal_entry("coordinate", n, 9) for n in extras if ref.namespace.get(n) is None}
    )
    names = frozenset(ref.signals) | set(extras) | set(outputs)

    def is_signal(atom: sympy.Basic) -> bool:
        return isinstance(atom, sympy.Symbol) and atom.name.rstrip("'") in names

    residuals = []
    raw = replace(ref, rates={})  # q2' stays q2' (the mesh charges keep their own rates)
    for answer in answers:
        try:
            left, right = equation(answer, namespace, raw, namespace.names())
        except ExprError:
            return None  # the usual reading says what is wrong with it
        residuals.append(left - right)
    used = {
        symbols.split_derivative(a)[0] for r in residuals for a in r.free_symbols if is_signal(a)
    }
    if not used & (set(extras) | set(outputs)):
        return None
    if not model.classification.lti:
        return _undecided(
            answers,
            f"undecided: equations in {', '.join(sorted(used & set(extras)))} are checked for "
            "linear time-invariant models only; write them in "
            f"{', '.join(ref.show(sympy.Symbol(u)) for u in model.derivation.unknowns)}",
        )
    inputs = [s.name for s in (*model.spec.inputs, *model.spec.disturbances)]
    chosen = next(
        (d for d in descriptions(model, is_signal) if used <= set(d.variables) | set(inputs)),
        None,
    )
    if chosen is not None and chosen.name == "the model's equations":
        residuals = [ref.normalise(r) for r in residuals]
    rows = [as_row(r, is_signal) for r in residuals]
    if chosen is None or any(r is None for r in rows):
        why = "are not linear" if chosen is not None else "mix variables of two descriptions"
        return _undecided(
            answers,
            f"undecided: your equations {why}; write them in "
            f"{', '.join(ref.show(sympy.Symbol(u)) for u in model.derivation.unknowns)}",
        )
    return _grade(ref, answers, chosen, [r for r in rows if r is not None], used, inputs, is_signal)


def _latex_name(name: str) -> str:
    return name.split("_")[0]


def _undecided(answers: list[Answer], message: str) -> list[Result]:
    return [Result(a.label, a.kind, a.text, UNDECIDED, message) for a in answers]


def _grade(
    ref: Reference,
    answers: list[Answer],
    chosen: Description,
    student: list[Row],
    used: set[str],
    inputs: list[str],
    is_signal,  # type: ignore[no-untyped-def]
) -> list[Result]:
    model_rows = [as_row(r, is_signal) for r in chosen.rows]
    if any(r is None for r in model_rows):
        return _undecided(answers, "undecided: the model's equations are not linear")
    relations = [r for r in model_rows if r is not None]
    columns = [*chosen.variables, *inputs, ONE]
    ranks = Ranks(columns, [*relations, *student])
    whole = ranks.rank(relations)
    holds = [ranks.rank([*relations, row]) for row in student]
    unused = [v for v in chosen.variables if v not in used]
    eliminated = ranks.rank(relations, unused)
    if whole is None or eliminated is None or any(h is None for h in holds):
        return _undecided(answers, "undecided: the rank of your equations could not be decided")
    needed = whole - eliminated
    written = ", ".join(ref.show(sympy.Symbol(v)) for v in sorted(used) if v not in inputs)
    results: list[Result] = []
    for answer, row, rank in zip(answers, student, holds):
        if rank == whole:
            results.append(
                correct(
                    answer.label,
                    answer.kind,
                    answer.text,
                    f"correct: it holds on the model's solutions ({chosen.name}, in {written})",
                )
            )
        else:
            faults = diagnose(ref, chosen, relations, row, ranks, whole, {*used, *inputs, ONE})
            results.append(wrong(answer.label, answer.kind, answer.text, faults))
    holding = [row for row, rank in zip(student, holds) if rank == whole]
    independent: list[Row] = []
    for row in holding:
        if ranks.rank([*independent, row]) == len(independent) + 1:
            independent.append(row)
    if len(holding) < len(student):
        return results
    if len(independent) < needed:
        results.append(
            wrong(
                "ode",
                "ode",
                "",
                [
                    Fault(
                        "missing_equation",
                        f"an equation is missing: the model has {needed} independent equations "
                        f"in {written}; yours have {len(independent)}",
                    )
                ],
            )
        )
        return results
    message = _message(ref, chosen, independent, used, inputs, written)
    if message.startswith("wrong:"):
        fault = Fault("extra_dynamics", message[len("wrong: ") :])
        return [wrong(r.label, r.kind, r.answer, [fault]) if r.passed else r for r in results]
    return [correct(r.label, r.kind, r.answer, message) if r.passed else r for r in results]


def _message(
    ref: Reference,
    chosen: Description,
    independent: list[Row],
    used: set[str],
    inputs: list[str],
    written: str,
) -> str:
    variables = [v for v in chosen.variables if v in used]
    if len(independent) != len(variables):
        return f"correct: it holds for the model and determines {written}"
    mine = determinant(independent, variables)
    model = ref.model
    unknowns = list(model.derivation.unknowns)
    own = [
        as_row(
            ode.lhs_expr - ode.rhs_expr,
            lambda a: isinstance(a, sympy.Symbol) and a.name.rstrip("'") in unknowns,
        )
        for ode in model.odes
    ]
    minimal = determinant([r for r in own if r is not None], unknowns)
    order = degree(minimal)
    if same_polynomial(mine, minimal):
        return f"correct: equivalent to the model's equations, written in {written}"
    if chosen.name != "the model's equations":
        balances = [
            as_row(
                r, lambda a: isinstance(a, sympy.Symbol) and a.name.rstrip("'") in chosen.variables
            )
            for r in chosen.rows
        ]
        full = determinant([r for r in balances if r is not None], list(chosen.variables))
        if same_polynomial(mine, full):
            shown = ", ".join(ref.show(sympy.Symbol(u)) for u in unknowns)
            return (
                f"correct: Kirchhoff's laws in {written} (order {degree(mine)}); not every "
                f"combination of {written} is dynamic, so the minimal order is {order}: "
                f"modelgen writes the model in {shown}"
            )
    return (
        f"wrong: your equations have order {degree(mine)}, the model's {order}: an equation is "
        "differentiated or combined with another, which adds dynamics the model does not have"
    )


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
    role = chosen.labels.get(monomial) or getattr(ref.roles.get(monomial), "name", "")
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
