"""Wrong answers graded once more with one thing they wrote changed, to name that thing: a
number near a parameter's value (9.8 for g = 9.81) written as the value, and an element
quantity the answer names (f_d) with its sign flipped or left out. The fault is then said by
what the student wrote, not by the model's expanded terms."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

from modelgen.check.amend import TIMED
from modelgen.check.compare.readings import Reading, decimal, near_values, with_values
from modelgen.check.read.answers import Answer, Submission
from modelgen.check.read.parse import tree
from modelgen.check.reference import Reference
from modelgen.check.verdict import WRONG, Fault, Result, joined
from modelgen.errors import ExprError, ModelgenError
from modelgen.expr.syntax import Name, nodes

Grade = Callable[[Submission], tuple[Result, ...]]
# How the corrected answer was read is not said: the student did not write it.
_UNSAID = ("number_for_parameter", "substituted")
MAX_TRIED = 4  # quantities of one answer tried, each with its sign flipped and left out


def _wrong_answers(submission: Submission, results: tuple[Result, ...]) -> list[Answer]:
    by_label = {a.label: a for a in submission.answers}
    found = []
    for result in results:
        answer = by_label.get(result.label)
        wrong = result.verdict == WRONG and result.kind in TIMED
        if wrong and answer is not None and answer.kind == result.kind:
            found.append(answer)
    return found


def _regraded(
    grade: Grade, submission: Submission, changed: dict[str, Answer]
) -> dict[str, Result] | None:
    answers = tuple(changed.get(a.label, a) for a in submission.answers)
    try:
        return {r.label: r for r in grade(replace(submission, answers=answers))}
    except ModelgenError:
        return None


def near_values_read(
    ref: Reference,
    reading: Reading,
    submission: Submission,
    results: tuple[Result, ...],
    grade: Grade,
) -> tuple[Result, ...]:
    """Wrong answers with a number near a parameter's value (9.8 for g = 9.81): graded with
    the spec's value written instead, and wrong for that number, with what else is."""
    near = {
        a.label: found
        for a in _wrong_answers(submission, results)
        if (found := near_values(reading, a))
    }
    if not near:
        return results
    by_label = {a.label: a for a in submission.answers}
    others = _regraded(grade, submission, {k: with_values(by_label[k], v) for k, v in near.items()})
    if others is None:
        return results
    updated = []
    for result in results:
        other = others.get(result.label)
        if result.label in near and other is not None and other.kind == result.kind:
            faults = [
                Fault(
                    "wrong_coefficient",
                    f"{ref.quote(n.written)} differs from the spec's value of "
                    f"{ref.show_name(n.name)}, {ref.quote(decimal(n.value))}: "
                    f"write {ref.show_name(n.name)}",
                )
                for n in near[result.label]
            ]
            if not other.passed:
                faults += [f for f in other.faults if f.kind not in _UNSAID]
            result = replace(result, verdict=WRONG, faults=tuple(faults), message=joined(faults))
        updated.append(result)
    return tuple(updated)


def _quantity_names(ref: Reference, answer: Answer, only: str = "") -> list[Name]:
    """The element quantities (f_d, delta_s) the answer names (``only``: that one), each
    where it is written."""
    quantities = ref.model.derivation.quantities
    if not quantities or answer.latex:
        return []
    try:
        root = tree(answer, ref.known_names(), "equation" if "=" in answer.text else "expression")
    except ExprError:
        return []
    found: list[Name] = []
    for node in nodes(root):
        if isinstance(node, Name):
            wanted = node.name == only if only else node.name in quantities
            if wanted and answer.text[node.start : node.end] == node.name:
                found.append(node)
    return sorted(found, key=lambda n: n.start)


def _written(answer: Answer, node: Name, text: str) -> Answer:
    return replace(answer, text=answer.text[: node.start] + text + answer.text[node.end :])


def quantities_read(
    ref: Reference, submission: Submission, results: tuple[Result, ...], grade: Grade
) -> tuple[Result, ...]:
    """Wrong answers naming an element quantity (m_s x_s'' - f_d + f_s = u): right once that
    quantity's sign is flipped (or it is left out) are wrong for that quantity, said by its
    name, instead of by the terms of its expansion (b_s x_s', b_s x_u')."""
    answers = _wrong_answers(submission, results)
    named = {a.label: (a, nodes) for a in answers if len(nodes := _quantity_names(ref, a)) > 0}
    if not named:
        return results
    said: dict[str, Fault] = {}
    for change, kind in (("(-{})", "sign_error"), ("0", "extra_term")):
        for label, (answer, nodes) in named.items():
            if label in said:
                continue
            for node in nodes[:MAX_TRIED]:
                others = _regraded(
                    grade, submission, {label: _written(answer, node, change.format(node.name))}
                )
                other = others.get(label) if others is not None else None
                if other is not None and other.passed:
                    said[label] = _fault(ref, answer, node, kind)
                    break
    if not said:
        return results
    return tuple(
        replace(r, faults=(said[r.label],), message=joined((said[r.label],)))
        if r.label in said
        else r
        for r in results
    )


_WORDS = {
    "f": "force",
    "tau": "torque",
    "delta": "stretch",
    "v": "voltage",
    "i": "current",
    "q": "charge",
}


def _what(ref: Reference, name: str) -> str:
    """'the suspension damper's force f_d' for f_d (the element named d, by its label)."""
    kind, _, own = name.partition("_")
    element = next((e for e in ref.model.spec.elements if getattr(e, "name", "") == own), None)
    word = _WORDS.get(kind, "")
    if element is None or not word:
        return ref.show_name(name)
    if kind == "q" and getattr(type(element), "domain", "") == "fluid":
        word = "flow"
    label = getattr(element, "label", "") or f"{getattr(element, 'kind', '')} {own}".strip()
    return f"the {word} {ref.show_name(name)} of the {label}"


def _fault(ref: Reference, answer: Answer, node: Name, kind: str) -> Fault:
    value = ref.model.derivation.quantities[node.name][0]
    equals = ref.show_equal(node.name, value)
    what = _what(ref, node.name)
    side = "left" if node.start < answer.text.find("=") else "right"
    if kind == "sign_error":
        return Fault(kind, f"sign error on {what} on the {side}-hand side ({equals})")
    if len(_quantity_names(ref, answer, node.name)) > 1:
        return Fault(
            kind, f"{what} is written twice: the one on the {side}-hand side is extra ({equals})"
        )
    return Fault(kind, f"extra term {what}: the model has no such term ({equals})")
