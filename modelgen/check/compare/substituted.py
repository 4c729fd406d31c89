"""Governing equations of a nonlinear model written in the outputs' names (y1 = x, y2 = θ) or a
coordinate a gear ties to a kept one: each such name is replaced by its definition in the
model's variables (its derivatives by the chain rule), which is exact, and the answer is then
graded as one written in the model's variables (per equation, and as a system)."""

from __future__ import annotations

from dataclasses import dataclass

import sympy

from modelgen.check.reference import Reference
from modelgen.elements.coupling import Constraint
from modelgen.expr import symbols


@dataclass(frozen=True)
class Substitution:
    """The answers' sides in the model's variables, and what was substituted."""

    sides: tuple[tuple[sympy.Expr, sympy.Expr], ...]
    notes: tuple[str, ...]  # per equation: "y1 = x, y2 = θ substituted", or "" (none used)
    # Per equation: no derivative beyond the model's own highest ones once substituted. Such an
    # equation holds on the model's solutions only if it vanishes at the model's q'', so its
    # faults are as certain as in the model's variables; a higher one (an equation in y alone,
    # eliminated to a higher order) is not decided for a nonlinear model.
    within: tuple[bool, ...]


def definitions(ref: Reference) -> dict[str, sympy.Expr]:
    """Each name with a definition in the model's variables: outputs, and coordinates a gear,
    lever or rack ties to a kept one (θ1 = n θ2)."""
    model = ref.model
    found: dict[str, sympy.Expr] = dict(model.derivation.outputs)
    for element in model.spec.elements:
        if isinstance(element, Constraint):
            a, b, gain = element.relation()
            if b in model.derivation.unknowns and a not in model.derivation.unknowns:
                found.setdefault(a, gain * symbols.signal(b))
    return found


def time_derivative(ref: Reference, expr: sympy.Expr) -> sympy.Expr:
    """d/dt of an expression of signals (q -> q', q' -> q'') and of t."""
    total = sympy.diff(expr, symbols.t)
    for atom in expr.free_symbols:
        if ref.is_signal(atom):
            base, order = symbols.split_derivative(atom)
            total += sympy.diff(expr, atom) * symbols.signal(base, order + 1)
    return total


def substitute(
    ref: Reference,
    sides: list[tuple[sympy.Expr, sympy.Expr]],
    used: set[str],
    is_signal,
) -> Substitution | None:
    """The sides with every used name replaced by its definition; None when one has none (the
    mesh charges before reduction)."""
    known = definitions(ref)
    if not used <= set(known):
        return None
    table: dict[sympy.Symbol, sympy.Expr] = {}
    for left, right in sides:
        for atom in (left - right).free_symbols:
            if not is_signal(atom):
                continue
            base, order = symbols.split_derivative(atom)
            if base in used and atom not in table:
                value = known[base]
                for _ in range(order):
                    value = time_derivative(ref, value)
                table[atom] = value
    replaced = tuple(
        (ref.normalise(left.xreplace(table)), ref.normalise(right.xreplace(table)))
        for left, right in sides
    )
    notes = []
    for left, right in sides:
        mine = sorted(
            {symbols.split_derivative(a)[0] for a in (left - right).free_symbols if is_signal(a)}
            & used
        )
        shown = ", ".join(f"{ref.show(sympy.Symbol(n))} = {ref.show(known[n])}" for n in mine)
        notes.append(f"{shown} substituted" if mine else "")
    tops: dict[str, int] = {}
    for equation in ref.odes:
        for atom in equation.residual.free_symbols:
            if ref.is_signal(atom):
                base, order = symbols.split_derivative(atom)
                tops[base] = max(tops.get(base, 0), order)
    within = tuple(
        all(
            symbols.split_derivative(a)[1] <= tops.get(symbols.split_derivative(a)[0], 0)
            for a in (left - right).free_symbols
            if ref.is_signal(a)
        )
        for left, right in replaced
    )
    return Substitution(replaced, tuple(notes), within)
