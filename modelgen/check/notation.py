"""Feedback in the answer's notation: LaTeX for a LaTeX answer, text for a text one.

A LaTeX answer's faults quote LaTeX from the project's printer, each piece as $...$
($b_{\\theta} \\dot{\\theta}$), a text answer's text (b_θ θ'). A submission of both notations
is graded in each only where its answers are written in it."""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import replace

import sympy

from modelgen.check.amend import STATE_SPACE
from modelgen.check.read.answers import Submission
from modelgen.check.reference import Reference, Role, dimensions_of
from modelgen.check.verdict import Result
from modelgen.expr.printer import to_display
from modelgen.render.latex_printer import ModelLatexPrinter
from modelgen.render.reasons import classification_reasons

Grading = Callable[[Submission], tuple[Result, ...]]
_WORDS = ("classification", "order")  # answers in words, in no notation of their own
_CONDITION = re.compile(r"\$([^$]*)\$\(0\)")


def latex_twin(ref: Reference) -> Reference:
    """The same reference wording its feedback in LaTeX (for an answer written in LaTeX): the
    project's LaTeX printer, each quoted expression as $...$, the reasons and the dimension
    messages in it too."""
    model = ref.model
    printer = ModelLatexPrinter(model.order_names, dict(model.spec.latex_names))
    twin = replace(ref, printer=printer, latex=True)
    show = twin.show

    def name_of(signal: sympy.Symbol) -> str:
        return show(signal)

    def name(text: str) -> str:
        return twin.show_name(text)

    _, worded = classification_reasons(model.classification, show, name_of, name)
    # theta(0) as one piece of math: $\theta(0)$, not $\theta$(0).
    reasons = {key: _CONDITION.sub(r"$\1(0)$", text) for key, text in worded.items()}
    dimensions = dimensions_of(model, show) if ref.dimensions is not None else None
    labels = _labels(ref, show)

    def named(role: Role) -> Role:
        base = role.name.removesuffix(" term")
        tex = labels.get(base)
        return role if tex is None else replace(role, name=role.name.replace(base, tex, 1))

    return replace(
        twin,
        reasons=reasons,
        dimensions=dimensions,
        labels=labels,
        roles={m: named(r) for m, r in ref.roles.items()},
        equation_roles={
            u: {m: named(r) for m, r in own.items()} for u, own in ref.equation_roles.items()
        },
        part_roles={key: named(r) for key, r in ref.part_roles.items()},
    )


def _labels(ref: Reference, show: Callable[[sympy.Expr], str]) -> dict[str, str]:
    """Each circuit element's label with its parameter in LaTeX: "capacitor C1 (C)" ->
    "capacitor C1 ($C$)"."""
    labels = {}
    for element in ref.model.spec.elements:
        coefficient = getattr(element, "coefficient", None)
        if not hasattr(element, "characteristic") or coefficient is None:
            continue
        value = getattr(element, "law", None) or getattr(element, coefficient, None)
        if not isinstance(value, sympy.Expr):
            continue  # a resistor given by its current law i = g(v) is labelled by it
        head = f"{element.kind} {getattr(element, 'name', '')}"
        if getattr(element, "label", "") == f"{head} ({to_display(value)})":
            labels[f"{head} ({to_display(value)})"] = f"{head} ({show(value)})"
    return labels


def in_notations(submission: Submission, text: Grading, tex: Grading) -> tuple[Result, ...]:
    """The submission graded by ``text`` and by ``tex`` (the same checker wording feedback in
    LaTeX), each answer's result in its notation. Words (a classification, an order) are
    LaTeX when some math answer is, and so is a missing equation when an answer of its kind
    is. Answers graded together (the ODEs; the state equations, outputs and matrices) are
    graded in each notation they are written in; the others once, in theirs."""
    math = [a for a in submission.answers if a.kind not in _WORDS]
    if not any(a.latex for a in math):
        return text(submission)
    if all(a.latex for a in math):
        return tuple(replace(r, latex=True) for r in tex(submission))
    notations: dict[str, set[bool]] = {}
    for answer in submission.answers:
        written = answer.latex if answer.kind not in _WORDS else True
        notations.setdefault(_group(answer.kind, answer.label), set()).add(written)
    passes = []
    for latex, grading in ((False, text), (True, tex)):
        kept = tuple(a for a in submission.answers if latex in notations[_group(a.kind, a.label)])
        graded = grading(replace(submission, answers=kept)) if kept else ()
        passes.append({r.label: replace(r, latex=latex) for r in graded})
    plain, latexed = passes
    labels = {a.label: a.latex for a in math}
    kinds = {a.kind for a in math if a.latex}
    chosen: dict[str, Result] = {}
    for label, result in (*plain.items(), *latexed.items()):
        if label not in chosen:
            both = label in latexed and label in plain
            in_tex = label not in plain or (both and labels.get(label, result.kind in kinds))
            chosen[label] = latexed[label] if in_tex else plain[label]
    return tuple(chosen.values())


def _group(kind: str, label: str) -> str:
    """Answers graded together: the ODEs; the state definitions, state equations, outputs and
    matrices; every other answer on its own."""
    if kind == "ode":
        return "ode"
    if kind in (*STATE_SPACE, "states", "at"):
        return "state space"
    return label
