"""Grade governing equations written in other variables than the model's (outputs' names, the
mesh charges before reduction): correct when they hold on the model's solutions and determine
them (check/compare/formulation.py says how), each failing equation diagnosed by the one term
that would make it hold."""

from __future__ import annotations

import re
from dataclasses import replace

import sympy

from modelgen.check.compare.formulated_faults import diagnose
from modelgen.check.compare.formulation import (
    MESHES,
    ONE,
    Description,
    Ranks,
    Row,
    as_row,
    degree,
    descriptions,
    determinant,
    mesh_balances,
    same_polynomial,
)
from modelgen.check.compare.meshes import charges_said, matched
from modelgen.check.compare.substituted import Substitution, substitute
from modelgen.check.read.answers import Answer
from modelgen.check.read.parse import equation
from modelgen.check.reference import Reference
from modelgen.check.verdict import UNDECIDED, WRONG, Fault, Result, correct, joined, wrong
from modelgen.elements.coupling import Constraint
from modelgen.errors import ExprError
from modelgen.expr import symbols
from modelgen.expr.namespace import signal_entry


def formulated(ref: Reference, answers: list[Answer]) -> list[Result] | Substitution | None:
    """The results, or None when the answers use only the model's own variables (or, for a
    nonlinear model, the answers with the names it defines substituted, to grade as usual)."""
    model = ref.model
    outputs = [name for name, _ in model.derivation.outputs]
    balanced = [getattr(b, "coordinate", "") for b in model.derivation.balances]
    tied = [n for e in model.spec.elements if isinstance(e, Constraint) for n in e.relation()[:2]]
    unknowns = set(model.derivation.unknowns) | {
        s.rstrip("'") for s in model.derivation.meanings.values()
    }
    words = {w for a in answers for w in re.findall(r"[A-Za-z_][A-Za-z_0-9]*", a.text)}
    words |= {re.sub(r"_(?=\d+\Z)", "", w) for w in words}  # LaTeX's q_1 for q1
    if any(ref.namespace.get(w) is None for w in words):
        # Names the model does not know: perhaps the mesh charges of a circuit written in
        # element or node variables (derived by the loop method only then).
        balanced += [b.coordinate for b in mesh_balances(model)]
    extras = [
        n
        for n in dict.fromkeys([*outputs, *balanced, *tied])
        if n and n not in unknowns and (n not in ref.signals or n in tied)
    ]
    if not extras:
        return None
    if not words & {*extras, *outputs, *(_latex_name(n) for n in (*extras, *outputs))}:
        return None  # (a cheap look first: most answers use the model's own variables)
    namespace = ref.namespace.with_entries(
        {n: signal_entry("coordinate", n, 9) for n in extras if ref.namespace.get(n) is None}
    )
    names = frozenset(ref.signals) | set(extras) | set(outputs)

    def is_signal(atom: sympy.Basic) -> bool:
        return isinstance(atom, sympy.Symbol) and atom.name.rstrip("'") in names

    residuals = []
    sides = []
    raw = replace(ref, rates={})  # q2' stays q2' (the mesh charges keep their own rates)
    for answer in answers:
        try:
            left, right = equation(answer, namespace, raw, namespace.names())
        except ExprError as error:
            if _unknown(error) not in ("", *extras, *outputs):
                raise  # a name neither reading knows (= v for the input V): name it
            return None  # the usual reading says what is wrong with it
        residuals.append(left - right)
        sides.append((left, right))
    used = {
        symbols.split_derivative(a)[0] for r in residuals for a in r.free_symbols if is_signal(a)
    }
    if not used & (set(extras) | set(outputs)):
        return None
    if not model.classification.lti:
        # Nonlinear: the outputs' names replaced by their definitions (exact), then graded in
        # the model's variables.
        found = substitute(ref, sides, used & (set(extras) | set(outputs)) - unknowns, is_signal)
        if found is not None:
            return found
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
    student = [r for r in rows if r is not None]
    results = _grade(ref, answers, chosen, student, used, inputs, is_signal)
    if chosen.name != MESHES:
        return results
    if any(r.verdict == WRONG for r in results):
        # Perhaps the student numbered or directed the meshes otherwise than modelgen's loops.
        holding = sum(1 for r in results if r.passed and r.answer)
        meshes = matched(ref, chosen, student, inputs, is_signal, holding)
        if meshes is not None:
            regraded = _grade(ref, answers, meshes[0], student, used, inputs, is_signal)
            if meshes[2] and all(r.passed for r in regraded):
                return [replace(r, message=_with(r.message, meshes[1])) for r in regraded]
            if not meshes[2]:
                # Most equations hold in the student's loops: the rest diagnosed in them.
                return [_said(r, meshes[1]) for r in regraded]
    return [_loops_said(ref, chosen, r) for r in results]


def _loops_said(ref: Reference, chosen: Description, result: Result) -> Result:
    n = len(chosen.variables)
    return _said(
        result,
        charges_said(ref, chosen, tuple(tuple(int(i == j) for j in range(n)) for i in range(n))),
    )


def _said(result: Result, said: str) -> Result:
    """The result with what each mesh charge is (modelgen's loops): a note when it passes, a
    fault ahead of the others when it does not."""
    if result.passed:
        return replace(result, message=_with(result.message, said))
    if result.verdict != WRONG or not result.answer:  # (a missing equation: no charges read)
        return result
    faults = (Fault("read_as", f"read with {said}"), *result.faults)
    return replace(result, faults=faults, message=joined(faults))


def _with(message: str, said: str) -> str:
    """The message with what the charges are: inside its closing parenthesis, or in one."""
    return f"{message[:-1]}; with {said})" if message.endswith(")") else f"{message} (with {said})"


def _unknown(error: ExprError) -> str:
    """The name an 'unknown name' error is about, or ''."""
    return error.message.split("'")[1] if error.message.startswith("unknown name '") else ""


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
    is_signal,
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
