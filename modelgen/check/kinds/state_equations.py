"""Check state equations x' = f(x, u) against the model, in the student's states (their
definitions or the spec's convention); the solving and fault naming outputs.py shares."""

from __future__ import annotations

from dataclasses import dataclass

import sympy

from modelgen.check.compare.dimension_words import dimension_faults
from modelgen.check.compare.feedback import (
    Sides,
    is_zero,
    term_faults,
)
from modelgen.check.compare.order_faults import linearised
from modelgen.check.limits import proves_zero
from modelgen.check.numeric import equal_everywhere
from modelgen.check.read.answers import Answer
from modelgen.check.read.parse import equation
from modelgen.check.read.state_choice import Frame
from modelgen.check.reference import Role, Terms, terms_of, written_terms
from modelgen.check.verdict import DIFFERENT_STATES, Fault, Result, decide, wrong
from modelgen.expr.namespace import Entry


@dataclass(frozen=True)
class Solved:
    """A state or output equation solved for its target: target = c^-1 * (...)."""

    answer: Answer
    target: sympy.Symbol  # z_i' or y
    index: int  # which state or output
    scale: sympy.Expr  # the coefficient the student wrote on the target
    value: sympy.Expr  # what the target equals
    sides: Sides


def solve_answer(
    frame: Frame,
    answer: Answer,
    targets: list[sympy.Symbol],
    what: str,
    extra: dict[str, Entry] | None = None,
) -> Solved | Fault:
    namespace = frame.namespace.with_entries(extra or {})
    known = list(namespace.names())
    left, right = equation(answer, namespace, frame.ref, known)
    ref = frame.ref
    names = set(extra or {})

    def is_signal(atom: sympy.Basic) -> bool:
        return ref.is_signal(atom) or getattr(atom, "name", "") in names

    sides = Sides(
        terms_of(left, is_signal), terms_of(right, is_signal), written_terms(left, right, is_signal)
    )
    residual = sides.residual
    present = [t for t in targets if any(m.has(t) for m in residual)]
    if (
        len(present) != 1
        or present[0] not in residual
        or any(m.has(present[0]) for m in residual if m != present[0])
    ):
        found = ", ".join(ref.show(t) for t in present) or "none"
        return Fault(
            "not_state_form",
            f"{what} gives exactly one "
            f"{'state derivative' if what == 'a state equation' else 'output'}, as in "
            f"{ref.show(targets[-1])} = ...; yours has {found}",
        )
    target = present[0]
    scale = residual[target]
    value = -sympy.Add(*(m * c for m, c in residual.items() if m != target)) / scale
    return Solved(answer, target, targets.index(target), scale, value, sides)


def stray_signal(frame: Frame, value: sympy.Expr) -> Fault | None:
    """A right-hand side must use states and inputs only (not q'' or q when states are x)."""
    form = frame.ref.model.state_space
    allowed = {s.symbol for s in frame.states} | set(form.inputs) | set(form.disturbances)
    stray = sorted(
        (s for s in value.free_symbols if frame.ref.is_signal(s) and s not in allowed),
        key=lambda s: s.name,
    )
    if not stray:
        return None
    names = ", ".join(frame.ref.show_name(s.name) for s in frame.states)
    return Fault(
        "non_state",
        f"uses {frame.ref.show(stray[0])}, which is not a state: write "
        f"the right-hand side in the states {names} and the inputs",
    )


def find_faults(
    frame: Frame, solved: Solved, expected_states: sympy.Expr | None, plain: bool = False
) -> list[Fault]:
    if expected_states is None:
        return [Fault("mismatch", "does not hold for the model")]
    expected: Terms = {solved.target: solved.scale}
    for monomial, coefficient in terms_of(expected_states, frame.ref.is_signal).items():
        expected[monomial] = expected.get(monomial, sympy.S.Zero) - solved.scale * coefficient
    expected = {m: c for m, c in expected.items() if not is_zero(c)}
    student = solved.sides.residual
    scaled = _common_factor(frame, student, expected, solved.target)
    if scaled is not None:
        return [scaled]
    fault, explained = linearised(frame.ref, student, expected)
    faults = [fault] if fault else []
    sides = Sides(
        {m: v for m, v in solved.sides.left.items() if m not in explained},
        {m: v for m, v in solved.sides.right.items() if m not in explained},
        solved.sides.written,
    )
    remaining = {m: v for m, v in expected.items() if m not in explained}
    # An output's (or a kinematic row's) terms are no forces: no roles to name them by.
    faults += term_faults(
        frame.ref,
        sides,
        remaining,
        {} if plain else _roles(frame, solved.index),
        home=lambda m: m != solved.target,
    )
    return faults + dimension_faults(frame.ref, list(solved.sides.written), _state_units(frame))


def _roles(frame: Frame, index: int) -> dict[sympy.Expr, Role]:
    """The roles of a state's terms, its own balance's first (a circuit's loop names R i_L the
    resistor's where the capacitor's node has i_L as its inertia), in the student's states."""
    definition = frame.states[index].definition
    own = frame.ref.equation_roles.get(getattr(definition, "name", ""), {})
    if not own:
        return frame.ref.roles
    mapped = {s.symbol: own[s.definition] for s in frame.states if s.definition in own}
    return {**frame.ref.roles, **own, **mapped}


def _common_factor(
    frame: Frame, student: Terms, expected: Terms, target: sympy.Symbol
) -> Fault | None:
    """Every term of the right-hand side off by one factor (forgot to divide by m)."""
    mine = {m: c for m, c in student.items() if m != target}
    wanted = {m: c for m, c in expected.items() if m != target}
    if set(mine) != set(wanted) or len(mine) < 2:
        return None
    factors = {sympy.cancel(mine[m] / wanted[m]) for m in mine}
    if len(factors) != 1:
        return None
    factor = factors.pop()
    if factor == 1 or factor == -1:
        return (
            None
            if factor == 1
            else Fault("sign_error", "every term of the right-hand side has the wrong sign")
        )
    top, bottom = sympy.fraction(factor)
    fix = (
        f"divide it by {frame.ref.show(factor)}"
        if bottom == 1
        else f"multiply it by {frame.ref.show(bottom)}"
        if top == 1
        else f"multiply it by {frame.ref.show(sympy.cancel(1 / factor))}"
    )
    return Fault(
        "wrong_coefficient",
        f"every term of the right-hand side is multiplied by {frame.ref.show(factor)}: {fix}",
    )


def _state_units(frame: Frame) -> dict[sympy.Basic, object]:
    """Each student state has the units of what it stands for; its rate, those per second."""
    finder = frame.ref.dimensions
    if finder is None:
        return {}
    from modelgen.analysis.units.consistency import DimensionConflict
    from modelgen.analysis.units.dimension import TIME

    units: dict[sympy.Basic, object] = {}
    for state in frame.states:
        try:
            found = finder.of(state.definition)  # type: ignore[attr-defined]
        except DimensionConflict:
            continue
        if found is not None:
            units[state.symbol], units[state.rate] = found, found / TIME
    return units


def solved_message(frame: Frame, solved: Solved, what: str) -> str:
    head = (
        "correct for a different state choice"
        if frame.explicit and not frame.same_as_spec
        else "correct"
    )
    if solved.scale != 1:
        head += f" (yours is the {what} multiplied by {frame.ref.show(solved.scale)})"
    return head


def final_verdict(frame: Frame, result: Result) -> Result:
    if result.passed and frame.explicit and not frame.same_as_spec:
        return Result(
            result.label,
            result.kind,
            result.answer,
            DIFFERENT_STATES,
            result.message,
            result.faults,
        )
    return result


@dataclass(frozen=True)
class Checked:
    """Results, and what each answered target equals (by state or output index)."""

    results: list[Result]
    values: dict[int, sympy.Expr]


def check_states(frame: Frame, answers: list[Answer]) -> Checked:
    rates = [s.rate for s in frame.states]
    results: list[Result] = []
    values: dict[int, sympy.Expr] = {}
    seen: dict[int, str] = {}
    for answer in answers:
        solved = solve_answer(frame, answer, rates, "a state equation")
        if isinstance(solved, Fault):
            results.append(wrong(answer.label, answer.kind, answer.text, [solved]))
            continue
        if solved.index in seen:
            results.append(
                wrong(
                    answer.label,
                    answer.kind,
                    answer.text,
                    [
                        Fault(
                            "extra_equation",
                            f"a second equation for {frame.ref.show(solved.target)} "
                            f"(the first is {seen[solved.index]})",
                        )
                    ],
                )
            )
            continue
        seen[solved.index] = answer.label
        stray = stray_signal(frame, solved.value)
        if stray is not None:
            results.append(wrong(answer.label, answer.kind, answer.text, [stray]))
            continue
        values[solved.index] = solved.value
        claimed = solved.value.xreplace(frame.to_model)
        wanted = frame.expected[solved.index]
        symbolic, numeric = compared(frame, claimed, wanted)
        # A kinematic row (x1' = x2) has no forces in it: its terms have no roles to name.
        kinematic = wanted in frame.ref.meanings
        faults = [] if symbolic else find_faults(frame, solved, frame.in_states(wanted), kinematic)
        message = solved_message(frame, solved, "state equation")
        results.append(graded(frame, answer, symbolic, numeric, message, faults))
    for index, state in enumerate(frame.states):
        if answers and index not in seen:
            results.append(
                wrong(
                    f"state {state.name}'",
                    "state",
                    "",
                    [
                        Fault(
                            "missing_equation",
                            f"the state equation for {frame.ref.show(state.rate)} is missing",
                        )
                    ],
                )
            )
    return Checked(results, values)


def compared(frame: Frame, claimed: sympy.Expr, wanted: sympy.Expr) -> tuple[bool, bool | None]:
    """Whether the answer is proved equal to the model's, and whether they agree numerically."""
    numeric = equal_everywhere(claimed, wanted, frame.ref.is_signal)
    return same(claimed, wanted, frame.ref.is_signal, numeric), numeric


def graded(
    frame: Frame,
    answer: Answer,
    symbolic: bool,
    numeric: bool | None,
    message: str,
    faults: list[Fault],
) -> Result:
    """The verdict on one solved answer, settled for the student's choice of states."""
    return final_verdict(
        frame, decide(answer.label, answer.kind, answer.text, symbolic, numeric, message, faults)
    )


def same(
    left: sympy.Expr,
    right: sympy.Expr,
    is_signal,
    numeric: bool | None = None,
) -> bool:
    """Equal as functions of the signals: every coefficient of the difference is zero (by
    is_zero, so (k^2 - b^2)/(k - b) equals k + b here as it does numerically). When the numeric
    check says equal (``numeric``), identities get a look before the two are said to disagree."""
    if all(is_zero(c) for c in terms_of(left - right, is_signal).values()):
        return True
    return bool(numeric) and proves_zero(left - right)


def linear_parts(frame: Frame, exprs: list[sympy.Expr]) -> dict[str, list[list[sympy.Expr]]] | None:
    """Coefficient matrices of expressions of the student's states: x, u, d, and the constant
    column k; None when a term is not linear in them."""
    form = frame.ref.model.state_space
    columns = {
        "x": [s.symbol for s in frame.states],
        "u": list(form.inputs),
        "d": list(form.disturbances),
    }
    parts = {key: [[sympy.S.Zero] * len(cols) for _ in exprs] for key, cols in columns.items()}
    parts["k"] = [[sympy.S.Zero] for _ in exprs]  # a constant term: x' = A x + B u + K
    for row, expr in enumerate(exprs):
        for monomial, coefficient in terms_of(expr, frame.ref.is_signal).items():
            if monomial == 1:
                parts["k"][row][0] = sympy.cancel(coefficient)
                continue
            for key, cols in columns.items():
                if monomial in cols:
                    parts[key][row][cols.index(monomial)] = sympy.cancel(coefficient)
                    break
            else:
                return None
    return parts
