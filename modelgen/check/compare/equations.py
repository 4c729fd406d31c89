"""Compare governing-equation answers with the model: equal up to a nonzero factor (which may
hold parameters), with terms on either side of '=', in any order; a system up to reordering.
Each symbolic decision is cross-checked numerically at random points."""

from __future__ import annotations

import itertools
from dataclasses import dataclass, replace

import sympy

from modelgen.check.compare.combined import regrade
from modelgen.check.compare.dimension_words import dimension_faults
from modelgen.check.compare.feedback import (
    Sides,
    best_scale,
    is_zero,
    order_key,
    relation,
    term_faults,
)
from modelgen.check.compare.formulated import formulated
from modelgen.check.compare.order_faults import linearised, order_fault
from modelgen.check.compare.substituted import Substitution
from modelgen.check.limits import proves_zero
from modelgen.check.numeric import proportional
from modelgen.check.read.answers import Answer
from modelgen.check.read.parse import equation
from modelgen.check.reference import (
    ModelEquation,
    Reference,
    Terms,
    terms_of,
    written_terms,
)
from modelgen.check.verdict import UNDECIDED, WRONG, Fault, Result, decide, joined, wrong
from modelgen.errors import ExprError


@dataclass(frozen=True)
class StudentEquation:
    answer: Answer
    sides: Sides
    residual: sympy.Expr
    terms: Terms


def read_equation(ref: Reference, answer: Answer) -> StudentEquation:
    try:
        left, right = equation(answer, ref.namespace, ref)
    except ExprError as error:
        states = {s.name for s in ref.model.state_space.states}
        name = error.message.split("'")[1] if error.message.startswith("unknown name '") else ""
        if name not in states:
            raise
        # x1' = x2 given as a governing ODE: say where state equations go.
        hinted = ExprError(
            f"'{name}' is a state, not a variable of the governing equations; "
            "give state equations as --state (state: in an answers file)",
            error.source,
            error.offset,
            error.end,
            error.location,
        )
        hinted.excerpt = hinted.excerpt or error.excerpt
        raise hinted from None
    sides = Sides(
        terms_of(left, ref.is_signal),
        terms_of(right, ref.is_signal),
        written_terms(left, right, ref.is_signal),
    )
    return StudentEquation(answer, sides, left - right, sides.residual)


def proportional_terms(student: Terms, model: Terms, c: sympy.Expr | None) -> bool:
    if c is None or is_zero(c) or set(student) != set(model):
        return False
    return all(is_zero(student[m] - c * model[m]) for m in model)


def compare_one(ref: Reference, student: StudentEquation, target: ModelEquation) -> Result:
    answer = student.answer
    key = order_key(ref)
    c = best_scale(student.terms, target.terms, key)
    symbolic = proportional_terms(student.terms, target.terms, c)
    numeric = proportional(student.residual, target.residual, ref.is_signal)
    if not symbolic and numeric and c is not None and not is_zero(c):
        # Terms that differ one by one can still sum to the model's (sin^2 + cos^2 = 1).
        symbolic = proves_zero(student.residual - c * target.residual)
    message, faults = "", []
    if symbolic:
        assert c is not None
        rearranged = set(student.sides.left) != {
            m for m, v in target.terms.items() if _is_left(ref, target, m)
        }
        message = relation(ref, c, rearranged)
    else:
        faults = diagnose(ref, student, target, c)
    return decide(answer.label, answer.kind, answer.text, symbolic, numeric, message, faults)


def _is_left(ref: Reference, target: ModelEquation, monomial: sympy.Expr) -> bool:
    ode = ref.model.odes[[e.unknown for e in ref.odes].index(target.unknown)]
    return any(monomial == term.monomial for term in ode.lhs)


def diagnose(
    ref: Reference, student: StudentEquation, target: ModelEquation, c: sympy.Expr | None
) -> list[Fault]:
    factor = _signal_factor(ref, student, target.residual)
    if factor is not None:
        return [
            Fault(
                "multiplied",
                f"yours is the model's equation multiplied by {ref.show(factor)}, which is not "
                f"a constant: divide both sides by {ref.show(factor)}",
            )
        ]
    faults: list[Fault] = []
    order = order_fault(ref, student.terms, target.unknown, target.order)
    if order is not None:
        faults.append(order)
    scale = c if c is not None and not is_zero(c) else sympy.S.One
    expected = {m: sympy.cancel(scale * v) for m, v in target.terms.items()}
    fault, explained = linearised(ref, student.terms, expected)
    if fault is not None:
        faults.append(fault)
    sides = Sides(
        {m: v for m, v in student.sides.left.items() if m not in explained},
        {m: v for m, v in student.sides.right.items() if m not in explained},
        student.sides.written,
    )
    remaining = {m: v for m, v in expected.items() if m not in explained}
    faults.extend(
        term_faults(
            ref,
            sides,
            remaining,
            ref.roles_for(target.unknown),
            home=lambda m: not _is_left(ref, target, m),
        )
    )
    faults.extend(dimension_faults(ref, list(student.sides.written)))
    return faults


def _signal_factor(
    ref: Reference, student: StudentEquation, model: sympy.Expr
) -> sympy.Expr | None:
    """q in q (m q'' + ...) = q (u + d): a product of signals every term of the student's
    equation carries, by which it is the model's multiplied (None when there is none)."""
    common: dict[sympy.Expr, sympy.Expr] | None = None
    for monomial in student.terms:
        powers = {
            base: exponent
            for base, exponent in monomial.as_powers_dict().items()
            if ref.is_signal(base) and exponent.is_positive
        }
        if common is None:
            common = powers
        else:
            common = {b: min(e, powers[b]) for b, e in common.items() if b in powers}
        if not common:
            return None  # (the usual case, decided without any algebra)
    if not common or model == 0:
        return None
    factor = sympy.Mul(*(base**exponent for base, exponent in common.items()))
    scale = sympy.cancel(student.residual / (factor * model))
    if scale == 0 or any(ref.is_signal(s) for s in scale.free_symbols):
        return None
    return factor


def compare_odes(ref: Reference, answers: list[Answer]) -> list[Result]:
    """Match the student's equations to the model's (any order) and compare each pair; in
    other variables (outputs, mesh charges), judge the system as a whole."""
    other = formulated(ref, answers)
    if isinstance(other, Substitution):
        return _substituted(ref, answers, other)
    if other is not None:
        return other
    students = [read_equation(ref, answer) for answer in answers]
    return _compared(ref, students)


def _substituted(ref: Reference, answers: list[Answer], found: Substitution) -> list[Result]:
    """Answers in names the model defines (y1 = x), graded once substituted: right with a note
    of what was substituted; wrong with their faults where no derivative goes beyond the
    model's own (substituted.Substitution.within), undecided otherwise."""
    students = [
        StudentEquation(
            answer,
            Sides(
                terms_of(left, ref.is_signal),
                terms_of(right, ref.is_signal),
                written_terms(left, right, ref.is_signal),
            ),
            left - right,
            terms_of(left - right, ref.is_signal),
        )
        for answer, (left, right) in zip(answers, found.sides)
    ]
    results = []
    for index, result in enumerate(_compared(ref, students)):
        note = found.notes[index] if index < len(found.notes) else ""
        if not note:
            results.append(result)
            continue
        if result.passed:
            result = replace(result, message=f"{result.message} ({note})")
        elif result.verdict == WRONG and found.within[index]:
            faults = (Fault("substituted", f"read with {note}"), *result.faults)
            result = replace(result, faults=faults, message=joined(faults))
        elif result.verdict == WRONG:
            result = Result(
                result.label,
                result.kind,
                result.answer,
                UNDECIDED,
                f"undecided: with {note}, it is not one of the model's equations nor a "
                "combination of them; for a nonlinear model other forms are not decided",
            )
        results.append(result)
    return results


def _compared(ref: Reference, students: list[StudentEquation]) -> list[Result]:
    targets = list(ref.odes)
    pairing = _pair(ref, students, targets)
    results: list[Result] = []
    used: set[int] = set()
    for index, student in enumerate(students):
        paired = pairing.get(index)
        if paired is None:
            results.append(_extra(ref, student, targets, students, pairing))
            continue
        used.add(paired)
        results.append(compare_one(ref, student, targets[paired]))
    results += _missing(ref, targets, used)
    if 0 < len(students) <= len(targets):
        # Equations that combine the model's (one substituted into the other) are right, also
        # when some are missing (x'' solved from the system, given alone).
        residuals = [s.residual for s in students]
        covered: dict[int, int] = {}
        results = regrade(ref, residuals, [s.sides for s in students], results, covered)
        if covered and len(students) < len(targets):
            # An answer found to be another equation than it was paired with (r θ'' + ... of
            # θ, paired with r's): the missing ones are those no answer gives.
            given = {j for i, j in pairing.items() if i not in covered} | set(covered.values())
            results = results[: len(students)] + _missing(ref, targets, given)
    elif students:
        # Beyond the model's count: an extra equation that combines the model's holds too.
        for index, student in enumerate(students):
            if index not in pairing and not results[index].passed:
                [results[index]] = regrade(
                    ref, [student.residual], [student.sides], [results[index]]
                )
    return results


def _missing(ref: Reference, targets: list[ModelEquation], given: set[int]) -> list[Result]:
    """A fault for each of the model's equations no answer gives."""
    return [
        wrong(
            f"ode for {ref.show(sympy.Symbol(target.unknown))}",
            "ode",
            "",
            [
                Fault(
                    "missing_equation",
                    f"the equation of {ref.show(sympy.Symbol(target.unknown))} is missing",
                )
            ],
        )
        for index, target in enumerate(targets)
        if index not in given
    ]


def _extra(
    ref: Reference,
    student: StudentEquation,
    targets: list[ModelEquation],
    students: list[StudentEquation],
    pairing: dict[int, int],
) -> Result:
    """An equation beyond the model's count: right if it restates one already given."""
    key = order_key(ref)
    best = max(
        range(len(targets)), key=lambda j: (_agreement(student.terms, targets[j].terms, key), -j)
    )
    result = compare_one(ref, student, targets[best])
    owner = next((students[i].answer.label for i, j in pairing.items() if j == best), "")
    if result.passed:
        note = f" (the same equation as {owner})" if owner else ""
        return replace(result, message=result.message + note)
    plural = "s" if len(targets) != 1 else ""
    return replace(
        result,
        faults=(
            Fault(
                "extra_equation",
                f"extra equation: the model has {len(targets)} governing equation{plural}",
            ),
            *result.faults,
        ),
        message=f"extra equation: the model has {len(targets)} governing "
        f"equation{plural}; " + result.message,
    )


def _pair(
    ref: Reference, students: list[StudentEquation], targets: list[ModelEquation]
) -> dict[int, int]:
    """The student-to-model assignment that agrees on the most terms."""
    if not students or not targets:
        return {}
    key = order_key(ref)
    score = [[_agreement(s.terms, t.terms, key) for t in targets] for s in students]
    n, m = len(students), len(targets)
    if max(n, m) <= 6:
        best: dict[int, int] = {}
        best_score = -1
        if n <= m:
            options = (dict(enumerate(chosen)) for chosen in itertools.permutations(range(m), n))
        else:
            options = (
                {i: j for j, i in enumerate(chosen)}
                for chosen in itertools.permutations(range(n), m)
            )
        for option in options:
            total = sum(score[i][j] for i, j in option.items())
            if total > best_score:
                best, best_score = option, total
        return best
    pairs: dict[int, int] = {}
    for i in range(n):  # greedy for large systems: each in turn takes its best free match
        free = [j for j in range(m) if j not in pairs.values()]
        if free:
            pairs[i] = max(free, key=lambda j: (score[i][j], -j))
    return pairs


def _agreement(student: Terms, model: Terms, key) -> int:
    c = best_scale(student, model, key)
    shared = set(student) & set(model)
    if c is None:
        return 0
    same = sum(1 for m in shared if is_zero(student[m] - c * model[m]))
    return 2 * same + len(shared)
