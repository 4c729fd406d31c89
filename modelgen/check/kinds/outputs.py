"""Check output equations y = h(x, u) against the model, in the student's states; an output
written in the coordinates (y = q') is read in the states first."""

from __future__ import annotations

import sympy

from modelgen.check.compare.feedback import Sides
from modelgen.check.kinds.state_equations import (
    Checked,
    Solved,
    compared,
    find_faults,
    graded,
    solve_answer,
    solved_message,
    stray_signal,
)
from modelgen.check.read.answers import Answer
from modelgen.check.read.state_choice import Frame
from modelgen.check.reference import terms_of, written_terms
from modelgen.check.verdict import Fault, Result, wrong
from modelgen.expr.namespace import Entry


def check_outputs(frame: Frame, answers: list[Answer]) -> Checked:
    ref = frame.ref
    names = list(ref.outputs)
    targets = [sympy.Symbol(name, real=True) for name in names]
    extra = {name: Entry("output", symbol) for name, symbol in zip(names, targets)}
    results: list[Result] = []
    values: dict[int, sympy.Expr] = {}
    for answer in answers:
        if not names:
            results.append(
                wrong(
                    answer.label,
                    answer.kind,
                    answer.text,
                    [Fault("no_outputs", "the spec declares no outputs to compare with")],
                )
            )
            continue
        solved = solve_answer(frame, answer, targets, "an output equation", extra)
        if isinstance(solved, Fault):
            results.append(wrong(answer.label, answer.kind, answer.text, [solved]))
            continue
        written = solved.value
        solved, reading = _output_in_states(frame, solved)
        hint = f" (in the states: {reading})" if reading else ""
        stray = stray_signal(frame, solved.value)
        if stray is not None:
            measured = _measured(frame, solved, written)
            results.append(wrong(answer.label, answer.kind, answer.text, [measured or stray]))
            continue
        values[solved.index] = solved.value
        claimed = solved.value.xreplace(frame.to_model)
        wanted = ref.outputs[names[solved.index]]
        symbolic, numeric = compared(frame, claimed, wanted)
        faults = (
            []
            if symbolic
            else (
                _other_signal(frame, solved, written, claimed, wanted)
                or find_faults(frame, solved, frame.in_states(wanted), True)
            )
        )
        if faults and reading and faults[0].kind != "wrong_output":
            # The faults name the states' terms (x2): say how the answer was read in them.
            faults.insert(0, Fault("in_states", f"read in the states as {reading}"))
        message = solved_message(frame, solved, "output equation") + hint
        results.append(graded(frame, answer, symbolic, numeric, message, faults))
    return Checked(results, values)


def _output_in_states(frame: Frame, solved: Solved) -> tuple[Solved, str]:
    """An output written in the coordinates (y = q', as the lecture writes y = q-dot) read in
    the states (y = x2), with that reading ("y = x2"); other answers unchanged (and "")."""
    if frame.to_states is None or stray_signal(frame, solved.value) is None:
        return solved, ""
    value = solved.value.xreplace(frame.to_states)
    if stray_signal(frame, value) is not None:
        return solved, ""
    ref = frame.ref

    def is_signal(atom: sympy.Basic) -> bool:
        return ref.is_signal(atom) or getattr(atom, "name", "") in ref.outputs

    left = sympy.Add(*(m * c for m, c in solved.sides.left.items())).xreplace(frame.to_states)
    right = sympy.Add(*(m * c for m, c in solved.sides.right.items())).xreplace(frame.to_states)
    sides = Sides(
        terms_of(left, is_signal), terms_of(right, is_signal), written_terms(left, right, is_signal)
    )
    moved = Solved(solved.answer, solved.target, solved.index, solved.scale, value, sides)
    return moved, ref.show_equal(str(solved.target), value)


def _measured(frame: Frame, solved: Solved, written: sympy.Expr) -> Fault | None:
    """y = q'' for a velocity sensor: name what the answer measures and what the output is."""
    ref = frame.ref
    if not isinstance(written, sympy.Symbol) or not ref.is_signal(written):
        return None
    name = ref.show(solved.target)
    wanted = ref.outputs[list(ref.outputs)[solved.index]]
    described = next(
        (o.description for o in ref.model.spec.outputs if o.name == str(solved.target)), ""
    )
    about = f": {described}" if described else ""
    in_states = frame.in_states(wanted)
    also = f" (= {ref.show(in_states)})" if in_states is not None and in_states != wanted else ""
    return Fault(
        "wrong_output",
        f"{ref.show_equal(str(solved.target), written)} measures {ref.show(written)}, but this "
        "model's output "
        f"{name} is {ref.show(wanted)}{also}{about}",
    )


def _other_signal(
    frame: Frame, solved: Solved, written: sympy.Expr, claimed: sympy.Expr, wanted: sympy.Expr
) -> list[Fault]:
    """y = x1 where the output is q': the answer measures another signal of the model."""
    ref = frame.ref
    if claimed not in ref.meanings or not isinstance(written, sympy.Symbol):
        return []
    target = ref.show(solved.target)
    measures = f" measures {ref.show(claimed)}" if written != claimed else ""
    in_states = frame.in_states(wanted)
    also = f" (= {ref.show(in_states)})" if in_states is not None and in_states != wanted else ""
    return [
        Fault(
            "wrong_output",
            f"{target} = {ref.show(written)}{measures}, but this model's "
            f"output {target} is {ref.show(wanted)}{also}",
        )
    ]
