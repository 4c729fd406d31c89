"""Faults of a whole equation rather than of its terms: the wrong order (the highest
derivative of the unknown), and a linear answer to a nonlinear model (named as the
linearisation it is, when it is one)."""

from __future__ import annotations

import sympy

from modelgen.check.compare.feedback import is_zero
from modelgen.check.reference import Reference, Terms
from modelgen.check.verdict import Fault
from modelgen.expr import symbols

_ORDINAL = {1: "first order", 2: "second order", 3: "third order", 4: "fourth order"}


def highest(ref: Reference, terms: Terms, unknown: str) -> int:
    orders = [
        symbols.split_derivative(s)[1]
        for m in terms
        for s in m.free_symbols
        if isinstance(s, sympy.Symbol) and s.name.rstrip("'") == unknown
    ]
    return max(orders, default=-1)


def order_fault(ref: Reference, student: Terms, unknown: str, order: int) -> Fault | None:
    yours = highest(ref, student, unknown)
    if yours == order or yours < 0:
        return None
    mine = ref.show(symbols.signal(unknown, order))
    theirs = ref.show(symbols.signal(unknown, yours))
    yours_text = (
        f"has no derivative of {theirs} (it is algebraic)"
        if yours == 0
        else f"is {_ORDINAL.get(yours, f'of order {yours}')} (highest derivative {theirs})"
    )
    return Fault(
        "wrong_order",
        f"wrong order: yours {yours_text}, the model is "
        f"{_ORDINAL.get(order, f'of order {order}')} ({mine})",
    )


def linearised(
    ref: Reference, student: Terms, expected: Terms
) -> tuple[Fault | None, set[sympy.Expr]]:
    """A linear answer to a nonlinear model; names the linearisation when that is what it is.

    Returns the fault and the monomials it explains (not reported again as missing/extra).
    """
    if ref.model.classification.linear:
        return None, set()
    if any(not (m == 1 or (m.is_Symbol and ref.is_signal(m))) for m in student):
        return None, set()
    explained: set[sympy.Expr] = set()
    hints = []
    for monomial in expected:
        if monomial in student:
            continue
        dynamic = [s for s in monomial.free_symbols if ref.is_signal(s)]
        if len(dynamic) != 1:
            continue
        variable = dynamic[0]
        slope = sympy.diff(expected[monomial] * monomial, variable).xreplace({variable: 0})
        if slope.has(sympy.DiracDelta, sympy.zoo, sympy.nan) or slope == 0:
            continue
        model_linear = expected.get(variable, sympy.S.Zero)
        if variable in student and is_zero(student[variable] - model_linear - slope):
            explained |= {monomial}
            if model_linear == 0:
                explained.add(variable)
            hints.append(
                f"{ref.show_term(variable, slope)} is the linearisation of "
                f"{ref.show_term(monomial, expected[monomial])} about "
                f"{ref.show_equal(variable, sympy.S.Zero)}, valid only for small "
                f"{ref.show(variable)}"
            )
    reason = ref.reasons.get("linearity", "nonlinear")
    message = f"your equation is linear, but the model is {reason}"
    if hints:
        message += "; " + "; ".join(hints)
    return Fault("linearised", message), explained
