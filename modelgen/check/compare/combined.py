"""Grade a system of governing equations as a whole where equation-by-equation comparison
fails: an answer equation that combines the model's (check/compare/system.py decides it) is
right, with a note on how; one that does not is named against the combination its
highest-derivative terms make, when that explains it in fewer faults than the model's own
equation does."""

from __future__ import annotations

from dataclasses import replace

import sympy

from modelgen.check.compare.feedback import Sides, relation, term_faults
from modelgen.check.compare.system import Judged, System, judge, normal, vanishes
from modelgen.check.reference import Reference, Terms, terms_of
from modelgen.check.verdict import UNDECIDED, Fault, Result, correct, joined, wrong

MANY = 3  # faults past which a one-by-one comparison is more noise than help
MAX_SHOWN_OPS = 45  # a difference longer than this is not shown


def regrade(
    ref: Reference,
    residuals: list[sympy.Expr],
    sides: list[Sides],
    results: list[Result],
    covered: dict[int, int] | None = None,
) -> list[Result]:
    """``results`` (one per answer equation, in order, as compared one by one, then the missing
    equations) revised by the system check; unchanged where it does not apply. ``covered``
    gains, for each answer found right as a multiple of one model equation, that equation's
    index."""
    if len(ref.odes) < 2 or all(r.passed for r in results[: len(residuals)]):
        return results
    system = judge(ref, residuals)
    if system is None:
        return results
    revised = list(results)
    for index, (found, result) in enumerate(zip(system.judged, results)):
        if result.passed:
            continue
        if found.holds is True:
            revised[index] = _holding(ref, system, found, sides[index], result)
            used = [j for j, c in enumerate(found.combination or ()) if c != 0]
            if covered is not None and revised[index].passed and len(used) == 1:
                covered[index] = used[0]
        elif found.holds is False:
            revised[index] = _named(ref, system, index, sides[index], result)
    if len(residuals) < len(ref.odes):
        return revised  # the missing equations are named already; nothing is asked of the set
    holding = all(j.holds is True and j.proven for j in system.judged)
    if holding and system.determines is False:
        shown = _highest(ref, system)
        revised.append(
            wrong(
                "ode",
                "ode",
                "",
                [
                    Fault(
                        "missing_equation",
                        f"an equation is missing: your equations hold on the model's solutions "
                        f"but are dependent, so they do not determine {shown}",
                    )
                ],
            )
        )
    elif holding and system.determines is None:
        why = (
            f"undecided: it holds on the model's solutions, but whether your equations "
            f"determine {_highest(ref, system)} could not be decided"
        )
        revised = [
            replace(r, verdict=UNDECIDED, message=why, faults=())
            if r.passed and not results[i].passed
            else r
            for i, r in enumerate(revised)
        ]
    return revised


def _highest(ref: Reference, system: System) -> str:
    shown = [ref.show(h) for h in system.highest]
    return " and ".join(shown) if len(shown) == 2 else ", ".join(shown)


def _of(ref: Reference, combination: tuple[sympy.Expr, ...]) -> str:
    names = [ref.show(sympy.Symbol(e.unknown)) for e, c in zip(ref.odes, combination) if c != 0]
    if len(names) == 1:
        return f"equation of {names[0]}"
    listed = " and ".join(names) if len(names) == 2 else ", ".join(names)
    return f"equations of {listed}"


def _holding(ref: Reference, system: System, found: Judged, sides: Sides, result: Result) -> Result:
    """An answer equation that holds on the model's solutions."""
    assert found.combination is not None
    label, kind, text = result.label, result.kind, result.answer
    if not found.proven:
        return Result(
            label,
            kind,
            text,
            UNDECIDED,
            "undecided: at random points it holds on the model's solutions (the model's "
            f"{_of(ref, found.combination)} combined), but the symbolic check could not prove "
            "it within the limits; ask your instructor",
        )
    of = _of(ref, found.combination)
    if found.factor is not None:
        factor = ref.show(found.factor)
        if vanishes(ref, found.factor):
            return wrong(
                label,
                kind,
                text,
                [
                    Fault(
                        "multiplied",
                        f"yours is the model's {of} multiplied by {factor}, which is not a "
                        f"constant and is zero for some states: there your equations no longer "
                        f"determine {_highest(ref, system)}; divide both sides by {factor}",
                    )
                ],
            )
        return Result(
            label,
            kind,
            text,
            UNDECIDED,
            f"undecided: yours is the model's {of} multiplied by {factor}, which is not a "
            "constant; whether it is zero for some states (where your equations would no "
            f"longer determine {_highest(ref, system)}) is not decided",
        )
    used = [c for c in found.combination if c != 0]
    if not used:
        # 0 = 0, x' = x': it holds for every motion, so it says nothing of the model's.
        return wrong(
            label,
            kind,
            text,
            [
                Fault(
                    "mismatch",
                    "it holds for every motion (its two sides are the same), so it is none of "
                    "the model's equations",
                )
            ],
        )
    if len(used) == 1:
        return correct(label, kind, text, relation(ref, used[0], True))
    row = system.answer[system.judged.index(found)].coefficients
    present = [h for h, c in zip(system.highest, row) if c != 0]
    how = ""
    if len(present) == 1 and {present[0]} in (set(sides.left), set(sides.right)):
        how = f", solved for {ref.show(present[0])}"
    elif len(present) < len(system.highest):
        gone = [ref.show(h) for h in system.highest if h not in present]
        how = f", {' and '.join(gone)} eliminated"
    return correct(label, kind, text, f"correct: the model's {of} combined{how}")


def _named(ref: Reference, system: System, index: int, sides: Sides, result: Result) -> Result:
    """A wrong answer equation named against the combination of the model's equations its
    highest-derivative terms make, when that takes fewer faults than the comparison with one
    model equation did."""
    combination = system.combination(index)
    if combination is None or sum(1 for c in combination if c != 0) < 2:
        return result
    total = sum((c * e.residual for c, e in zip(combination, ref.odes)), sympy.S.Zero)
    expected = normal(total, cancelled=False)
    mine = Sides(_normal_terms(ref, sides.left), _normal_terms(ref, sides.right))
    faults = term_faults(ref, mine, terms_of(expected, ref.is_signal), ref.roles)
    if not faults or len(faults) >= len(result.faults):
        if len(result.faults) < MANY:
            return result
        # Terms that cannot be matched one by one (a mass matrix solved in other words): the
        # difference from the combination, when it is short.
        residual = sum((m * c for m, c in sides.residual.items()), sympy.S.Zero)
        missing = normal(total - residual)
        if missing == 0 or sympy.count_ops(missing) > MAX_SHOWN_OPS:
            return result
        faults = [_difference(ref, missing, sides, terms_of(expected, ref.is_signal))]
    note = Fault(
        "combined",
        f"compared with the model's {_of(ref, combination)} combined as your "
        f"{_highest(ref, system)} terms combine them",
    )
    return replace(result, faults=(note, *faults), message=joined([note, *faults]))


def _normal_terms(ref: Reference, terms: Terms) -> Terms:
    total = sum((m * c for m, c in terms.items()), sympy.S.Zero)
    return terms_of(normal(total, cancelled=False), ref.is_signal)


def _difference(ref: Reference, missing: sympy.Expr, sides: Sides, expected: Terms) -> Fault:
    """What the equation lacks to hold, added to the side its terms are on (the right-hand
    side of a solved q'' = ...): a missing term, an extra one, or a wrong one."""
    flipped = _flipped(ref, missing, sides)
    if flipped is not None:
        return flipped
    shown = sympy.trigsimp(missing)  # (a short expression: MAX_SHOWN_OPS)
    mine = _normal_terms(ref, dict(sides.residual))
    monomials = set(terms_of(normal(missing, cancelled=False), ref.is_signal))
    kind = (
        "missing_term"
        if not monomials & set(mine) and monomials <= set(expected)
        else "extra_term"
        if not monomials & set(expected)
        else "wrong_coefficient"
    )
    if sides.right and len(sides.left) <= 1:  # q'' = ...: said on the right
        return Fault(kind, f"it holds once {ref.show(-shown)} is added to its right-hand side")
    return Fault(kind, f"it holds once {ref.show(shown)} is added to its left-hand side")


def _flipped(ref: Reference, missing: sympy.Expr, sides: Sides) -> Fault | None:
    """A sign error inside a side written as one fraction (θ'' = (... - (M + m) g sin(θ))/D):
    what it lacks is twice one term of its numerator, so that term has the wrong sign."""
    for side, terms, sign in (("right", sides.right, 1), ("left", sides.left, -1)):
        total = sum((m * c for m, c in terms.items()), sympy.S.Zero)
        numerator, denominator = sympy.fraction(sympy.together(total))
        for monomial, coefficient in terms_of(numerator, ref.is_signal).items():
            piece = coefficient * monomial / denominator
            if normal(missing - 2 * sign * piece) == 0:
                yours = sympy.factor(piece)
                return Fault(
                    "sign_error",
                    f"sign error on the term: {ref.show(yours)} on the {side}-hand side "
                    f"should be {ref.show(-yours)}",
                )
    return None
