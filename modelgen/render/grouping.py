"""Terms a textbook keeps together when printing: k exp(a) and the constant -k are the one
term k (exp(a) - 1), as the Shockley law writes a diode's current Is (exp(v/VT) - 1)."""

from __future__ import annotations

from collections.abc import Sequence

import sympy

from modelgen.analysis.terms import Term


def grouped(terms: Sequence[Term]) -> list[Term]:
    """k exp(a) + ... - k -> k (exp(a) - 1) + ...: the constant joins the exponential whose
    coefficient it cancels (the first such), the others stay as they are."""
    result = list(terms)
    for index, term in enumerate(result):
        if not isinstance(term.monomial, sympy.exp):
            continue
        match = next(
            (
                k
                for k, other in enumerate(result)
                if other.monomial == 1 and other.coefficient == -term.coefficient
            ),
            None,
        )
        if match is not None:
            result[index] = Term(term.coefficient, sympy.Add(term.monomial, -1, evaluate=False))
            del result[match]
            return grouped(result)
    return result


def grouped_sides(lhs: Sequence[Term], rhs: Sequence[Term]) -> tuple[list[Term], list[Term]]:
    """An equation's sides with k exp(a) on one and k on the other written k (exp(a) - 1) where
    the exponential stands: C v' + v/R - Is (exp((u - v)/VT) - 1) = 0."""
    left = grouped(lhs)
    right = grouped(rhs)
    for side, other in ((left, right), (right, left)):
        for index, term in enumerate(side):
            if not isinstance(term.monomial, sympy.exp):
                continue
            match = next(
                (
                    k
                    for k, candidate in enumerate(other)
                    if candidate.monomial == 1 and candidate.coefficient == term.coefficient
                ),
                None,
            )
            if match is not None:
                side[index] = Term(term.coefficient, sympy.Add(term.monomial, -1, evaluate=False))
                del other[match]
    return left, right
