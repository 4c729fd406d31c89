"""Values and slopes at an operating point that are not finite: which term, where, and why.

A fractional power such as the orifice's sqrt(h) has no finite slope at h = 0; a zoo, nan or
oo there is never printed as a result: the message names the term, the point and the
element (or given equation) it comes from.
"""

from __future__ import annotations

from collections.abc import Mapping

import sympy

from modelgen.analysis.model import Model
from modelgen.analysis.smoothness import switches
from modelgen.errors import Location
from modelgen.expr.printer import to_display

UNDEFINED = (sympy.zoo, sympy.nan, sympy.oo, -sympy.oo)


def point_words(point: Mapping[sympy.Symbol, sympy.Expr], model: Model) -> str:
    return ", ".join(
        f"{to_display(k, model.order_names)} = {to_display(v, model.order_names)}"
        for k, v in point.items()
    )


def undefined_at(
    expr: sympy.Expr,
    wrt: sympy.Symbol | None,
    at: Mapping[sympy.Symbol, sympy.Expr],
    point: Mapping[sympy.Symbol, sympy.Expr],
    model: Model,
) -> tuple[str, Location]:
    """The message and place for a value (``wrt`` None) or slope not finite at the point."""
    meanings = {s.symbol: s.meaning for s in model.state_space.states}

    def show(e: sympy.Expr) -> str:
        return to_display(e.xreplace(meanings), model.order_names)

    culprit = next(
        (
            term
            for term in sympy.Add.make_args(expr)
            if (sympy.diff(term, wrt) if wrt is not None else term).xreplace(at).has(*UNDEFINED)
        ),
        expr,
    )
    singular = [s for s in switches(culprit, set(at)) if s.verdict == "singular"]
    why = (
        f": {show(singular[0].atom)} is not differentiable at {show(singular[0].argument)} = 0 "
        f"(its slope grows without bound); linearize about a point with "
        f"{show(singular[0].argument)} > 0"
        if singular
        else "; give the parameters it depends on numbers, or linearize about another "
        "operating point"
    )
    of = (
        f"the slope of {show(culprit)} with respect to {show(wrt)}"
        if wrt is not None
        else f"the value of {show(culprit)}"
    )
    atom = singular[0].atom if singular else culprit
    return (
        f"cannot linearize at {point_words(point, model)}: {of} is undefined there{why}",
        element_location(model, atom.xreplace(meanings)),
    )


def simplified(value: sympy.Expr) -> sympy.Expr:
    """f at the point in its simplest form, so that one identically zero is an equilibrium
    (sin(pi/2)**2 + cos(pi/2)**2 - 1); big expressions are left as they are."""
    if value == 0 or value.is_Number or sympy.count_ops(value) > 200:
        return value
    return sympy.simplify(value)


def element_location(model: Model, atom: sympy.Expr) -> Location:
    """Where the element (or given equation) that brings a term is written (else the file)."""
    inertias = {c.name: c.inertia for c in model.spec.coordinates}
    for element in model.spec.elements:
        forces = getattr(element, "forces", None)
        if forces is not None and any(f.value.has(atom) for f in forces(inertias)):
            return element.loc
    for equation in model.spec.equations:
        if (equation.lhs - equation.rhs).has(atom):
            return equation.loc
    return Location(model.spec.file)
