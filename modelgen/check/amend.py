"""Amendments to a submission's results after grading: the homework's fixed states, time
dependence written wrong, and a second reading of wrong answers (a parameter's definition or
value written for it)."""

from __future__ import annotations

from dataclasses import replace

from modelgen.check.compare.readings import Reading, decimal, note, numbers_used, uses_definitions
from modelgen.check.read.answers import MATRICES, Submission
from modelgen.check.read.state_choice import Frame, convention_text
from modelgen.check.read.time_use import time_faults
from modelgen.check.reference import Reference
from modelgen.check.verdict import WRONG, Fault, Result, joined

STATE_SPACE = ("state", "output", *MATRICES, "K")
TIMED = ("ode", *STATE_SPACE)


def reread(
    ref: Reference,
    reading: Reading,
    submission: Submission,
    results: list[Result],
    graded: tuple[Result, ...],
    symbols_only: bool = False,
) -> list[Result]:
    """Wrong answers that are right with a parameter's definition or value read for it
    (``graded``: the same submission graded in that reading; ``symbols_only``: a value written
    for a parameter stays wrong, as the spec or --symbols asks)."""
    others = {r.label: r for r in graded}
    by_label = {a.label: a for a in submission.answers}
    updated = []
    for result in results:
        other = others.get(result.label)
        answer = by_label.get(result.label)
        if (
            result.verdict == WRONG
            and other is not None
            and other.passed
            and answer is not None
            and answer.kind == result.kind
        ):
            said = note(reading, answer)
            used = numbers_used(reading, answer)
            if symbols_only and used:
                faults = tuple(
                    Fault(
                        "number_for_parameter",
                        f"{ref.quote(decimal(number))} is {ref.show_name(name)}: write "
                        f"{ref.show_name(name)}, as this homework asks for the parameters' names",
                    )
                    for name, number in used
                )
                result = replace(result, faults=faults, message=joined(faults))
            else:
                result = replace(other, message=f"{other.message} ({said})")
        elif (
            result.verdict == WRONG
            and other is not None
            and answer is not None
            and other.verdict == WRONG
            and uses_definitions(reading, answer)
        ):
            result = other  # its faults are written in the definition the student used
        elif (
            result.verdict == WRONG
            and other is not None
            and answer is not None
            and other.verdict == WRONG
            and not symbols_only
            and numbers_used(reading, answer)
            and len(other.faults) < len(result.faults)
        ):
            # 9.81 written for g in an answer wrong elsewhere: its faults are the other ones,
            # not a "wrong coefficient 981/100 where g is expected".
            faults = (Fault("substituted", f"read with {note(reading, answer)}"), *other.faults)
            result = replace(other, faults=faults, message=joined(faults))
        updated.append(result)
    return updated


def fixed_states(ref: Reference, chosen: Frame, results: list[Result]) -> list[Result]:
    """The homework fixed the states: answers in states of the student's own are wrong."""
    if not (chosen.explicit and not chosen.same_as_spec):
        return results
    fault = Fault(
        "fixed_states",
        f"this homework fixes the states: use {convention_text(ref)}",
    )
    updated = []
    for result in results:
        if result.kind == "states" or (result.kind in STATE_SPACE and result.passed):
            faults = (fault,) if result.kind == "states" else (*result.faults, fault)
            result = replace(result, verdict=WRONG, faults=faults, message=joined(faults))
        updated.append(result)
    return updated


def time_use(ref: Reference, submission: Submission, results: list[Result]) -> list[Result]:
    """b(t) on a constant parameter (or b on a varying one) is wrong, whatever the rest."""
    by_label = {a.label: a for a in submission.answers}
    updated = []
    for result in results:
        answer = by_label.get(result.label)
        found = (
            time_faults(ref, answer)
            if answer is not None and answer.kind == result.kind and answer.kind in TIMED
            else []
        )
        if found:
            faults = (*found, *(result.faults if result.verdict == WRONG else ()))
            result = replace(result, verdict=WRONG, faults=faults, message=joined(faults))
        updated.append(result)
    return updated


def assumed_positive(
    ref: Reference, names: tuple[str, ...], results: list[Result], graded: tuple[Result, ...]
) -> list[Result]:
    """Wrong answers that are right where the coordinates ``names`` are positive (``graded``:
    the same answers graded with |r| = r): still wrong, with the reason in place of the terms
    (the spec lets r be negative, where a spring along r has length |r|)."""
    others = {r.label: r for r in graded}
    shown = " and ".join(ref.show_name(name) for name in names)
    fault = Fault(
        "assumes_positive",
        f"right only where {shown} > 0: {shown} may be negative in this spec, and a length "
        f"along {shown} is then |{shown}| (the model keeps sgn({shown})); if {shown} is never "
        f"negative (a distance from a pivot), declare range: positive on {shown} in the spec",
    )
    updated = []
    for result in results:
        other = others.get(result.label)
        if result.verdict == WRONG and other is not None and other.passed:
            result = replace(result, faults=(fault,), message=joined((fault,)))
        elif (
            result.verdict == WRONG
            and other is not None
            and other.verdict == WRONG
            and len(other.faults) < len(result.faults)
        ):
            # Wrong elsewhere too: its faults as read where r > 0, not sgn(r)'s.
            faults = (fault, *other.faults)
            result = replace(result, faults=faults, message=joined(faults))
        updated.append(result)
    return updated
