"""Check classification, order and initial-condition answers; a wrong attribute is explained
with the reason the derivation gives (Reference.reasons)."""

from __future__ import annotations

import re

import sympy

from modelgen.check.read.answers import Answer
from modelgen.check.read.parse import item_error, located, split_list, sub_answer, tree
from modelgen.check.read.vocabulary import Claims, parse_classification, parse_order
from modelgen.check.reference import Reference
from modelgen.check.verdict import Fault, Result, correct, wrong
from modelgen.errors import ExprError
from modelgen.expr import symbols
from modelgen.expr.syntax import Name

_ORDINAL = {1: "first", 2: "second", 3: "third", 4: "fourth"}
_WORDS = {
    "linear": ("linear", "nonlinear"),
    "time_invariant": ("time-invariant", "time-varying"),
    "smooth": ("smooth", "nonsmooth"),
}
_REASON = {"linear": "linearity", "time_invariant": "time", "smooth": "smoothness"}


def _located(answer: Answer, error: ExprError) -> ExprError:
    return located(error, answer.loc)


def claims_of(answer: Answer) -> Claims:
    try:
        return parse_classification(answer.text)
    except ExprError as error:
        raise _located(answer, error) from None


def truth(ref: Reference) -> Claims:
    c = ref.model.classification
    return Claims(c.linear, c.time_invariant, c.smooth, c.order)


def check_classification(ref: Reference, answer: Answer) -> Result:
    claims = claims_of(answer)
    actual = truth(ref)
    reasons = ref.reasons
    faults = []
    for attribute in ("linear", "time_invariant", "smooth"):
        said = claims.get(attribute)
        real = actual.get(attribute)
        if said is None:
            if attribute != "smooth":
                yes, no = _WORDS[attribute]
                faults.append(Fault("missing_attribute", f"say whether the model is {yes} or {no}"))
            continue
        if attribute == "smooth" and actual.linear and said:
            continue  # a linear model is smooth
        if said != real:
            yes, no = _WORDS[attribute]
            right, claimed = (yes, no) if real else (no, yes)
            reason = reasons.get(_REASON[attribute], "").split(": ", 1)[-1]
            faults.append(
                Fault("wrong_attribute", f"the model is {right}, not {claimed}: {reason}")
            )
    if claims.order is not None and claims.order != actual.order:
        faults.append(_order_fault(ref, claims.order))
    unread = f" (words not read: {', '.join(claims.ignored)})" if claims.ignored else ""
    if faults:
        if claims.ignored:
            faults.append(Fault("unread", f"words not read: {', '.join(claims.ignored)}"))
        return wrong(answer.label, answer.kind, answer.text, faults)
    return correct(
        answer.label,
        answer.kind,
        answer.text,
        f"correct: {ref.classification.summary()}{unread}",
    )


def _order_fault(ref: Reference, order: int) -> Fault:
    actual = ref.model.classification.order
    return Fault(
        "wrong_order",
        f"the model is of order {actual}, not {order}: {ref.reasons['order']}",
    )


def check_order(ref: Reference, answer: Answer) -> Result:
    try:
        order = parse_order(answer.text)
    except ExprError as error:
        raise _located(answer, error) from None
    if order != ref.model.classification.order:
        return wrong(answer.label, answer.kind, answer.text, [_order_fault(ref, order)])
    return correct(answer.label, answer.kind, answer.text, f"correct: {ref.reasons['order']}")


_AT_ZERO = re.compile(r"\(\s*0\s*\)\s*(=.*)?$", re.DOTALL)


def conditions_of(ref: Reference, answer: Answer, state_names: dict[str, str]) -> list[str]:
    """'q(0), q'(0)' (or \\dot{q}(0), x1(0)) -> the canonical names q(0), q'(0)."""
    found = []
    known = ref.known_names() + list(state_names)
    for item, offset in split_list(answer):
        match = _AT_ZERO.search(item)
        lead = len(item) - len(item.lstrip())
        if match is None:
            raise item_error(
                answer,
                "write each initial condition as q(0) or q'(0)",
                offset + lead,
                len(item.strip()),
            )
        head = item[: match.start()]
        part, text = sub_answer(answer, head, offset)
        node = tree(part, known, "expression", text)
        if not isinstance(node, Name):
            raise item_error(
                answer,
                "an initial condition is a coordinate or state at t = 0, as in q(0) or q'(0)",
                offset + lead,
                len(item.strip()),
            )
        if node.name in state_names:
            base, order = symbols.split_derivative(symbols.signal(state_names[node.name]))
        else:
            entry = ref.namespace.get(node.name)
            if entry is None or entry.kind == "parameter" or not entry.base:
                raise item_error(
                    answer,
                    f"'{node.name}' is not a signal of the model",
                    offset + node.start,
                    node.end - node.start,
                )
            base, order = entry.base, entry.order
        symbol = ref.normalise(symbols.signal(base, order + node.primes))
        found.append(f"{symbol.name}(0)")
    return found


def check_conditions(ref: Reference, answer: Answer, state_names: dict[str, str]) -> Result:
    given = conditions_of(ref, answer, state_names)
    needed = list(ref.model.classification.initial_conditions)
    faults = []
    order = ref.model.classification.order
    for name in needed:
        if name not in given:
            faults.append(
                Fault(
                    "missing_condition",
                    f"{_show(ref, name)} is missing: an "
                    f"order-{order} model needs {order} initial condition"
                    f"{'s' if order != 1 else ''} ({', '.join(map(_cap(ref), needed))})",
                )
            )
    for name in dict.fromkeys(given):
        if name not in needed:
            faults.append(
                Fault(
                    "extra_condition",
                    f"{_show(ref, name)} is not an initial "
                    "condition of this model: its state is "
                    f"{', '.join(ref.show(sympy.Symbol(n[:-3])) for n in needed)}",
                )
            )
    if len(given) != len(set(given)):
        faults.append(Fault("extra_condition", "an initial condition is given twice"))
    if faults:
        return wrong(answer.label, answer.kind, answer.text, faults)
    return correct(
        answer.label,
        answer.kind,
        answer.text,
        f"correct: {', '.join(_show(ref, n) for n in needed)}",
    )


def _show(ref: Reference, condition: str) -> str:
    """q'(0) as the answer writes it ($\\dot{q}(0)$ in LaTeX)."""
    return ref.quote(ref.printer.doprint(sympy.Symbol(condition[:-3])) + "(0)")


def _cap(ref: Reference):
    return lambda name: _show(ref, name)
