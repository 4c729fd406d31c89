"""Name what is wrong with an equation, term by term, in the student's own scale and sides:
"the damping term b q' is missing", "sign error on the spring term", "k/m where k is expected",
a wrong order, a linear answer to a nonlinear model."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from functools import cached_property

import sympy

from modelgen.check.numeric import Sampler, atoms_of, evaluate
from modelgen.check.reference import Reference, Role, Terms
from modelgen.check.verdict import Fault
from modelgen.expr import symbols


@dataclass(frozen=True)
class Sides:
    """An equation as the student wrote it: the terms of each side."""

    left: Terms
    right: Terms
    written: tuple[tuple[sympy.Expr, sympy.Expr], ...] = ()  # each term as written, lhs - rhs

    @cached_property
    def residual(self) -> Terms:
        merged = dict(self.left)
        for monomial, coefficient in self.right.items():
            merged[monomial] = merged.get(monomial, sympy.S.Zero) - coefficient
        return {m: c for m, c in merged.items() if not is_zero(c)}


def is_zero(expr: sympy.Expr) -> bool:
    """Exactly zero as a function of the parameters. Expanding first settles most cases
    cheaply: a nonzero polynomial is nonzero; only quotients need cancelling."""
    if expr == 0:
        return True
    expanded = sympy.expand(expr)
    if expanded == 0:
        return True
    if not expanded.is_Add:
        return False  # one product of nonzero factors
    if all(
        not (p.exp.is_negative or not p.exp.is_Integer) for p in expanded.atoms(sympy.Pow)
    ) and not expanded.atoms(sympy.Function):
        return False
    # A quotient: a clearly nonzero value at a sample point settles it without cancelling.
    point = Sampler(lambda _: False).draws(atoms_of([expanded]), 1, 1)[0][0]
    value = evaluate(expanded, point)
    if value is not None and abs(value) > 1e-9:
        return False
    return sympy.cancel(expanded) == 0


def ratio(a: sympy.Expr, b: sympy.Expr) -> sympy.Expr:
    return sympy.cancel(a / b)


def best_scale(
    student: Terms, model: Terms, key: Callable[[sympy.Expr], tuple]
) -> sympy.Expr | None:
    """The factor c making the most student terms equal c times the model's; ties go to the
    term that leads the model's equation (its highest derivative)."""
    rank = {monomial: index for index, monomial in enumerate(sorted(model, key=key))}
    votes: dict[sympy.Expr, list[int]] = {}
    for monomial in set(student) & set(model):
        c = ratio(student[monomial], model[monomial])
        votes.setdefault(c, []).append(rank[monomial])
    if not votes:
        return None
    # A student scales an equation by a product (m, -1, 1/m), not by a sum: (L + R)/L from
    # L i' + R i' = v is a wrong term, not a factor.
    return max(votes, key=lambda c: (len(votes[c]), not c.find(sympy.Add), -min(votes[c])))


def order_key(ref: Reference) -> Callable[[sympy.Expr], tuple]:
    """Textbook order: unknowns by derivative (highest first), then inputs, then constants."""
    spec = ref.model.spec
    inputs = {s.name for s in (*spec.inputs, *spec.disturbances)}
    names = ref.model.order_names

    def key(monomial: sympy.Expr) -> tuple:
        dynamic = sorted(
            (s for s in monomial.free_symbols if ref.is_signal(s)), key=lambda s: s.name
        )
        if not dynamic:
            return (3, 0, 0, sympy.srepr(monomial))
        orders = [symbols.split_derivative(s) for s in dynamic]
        # Unknowns and states first (by derivative, highest first), then the inputs.
        unknown = [order for base, order in orders if base not in inputs]
        group = 0 if unknown else 1
        if not monomial.is_Symbol:
            group = 2 if not unknown else 0
        top = max(order for _, order in orders)
        first = min(names.get(base, 999) for base, _ in orders)
        return (group, -top, first, sympy.srepr(monomial))

    return key


def term_faults(
    ref: Reference,
    sides: Sides,
    expected: Terms,
    roles: dict[sympy.Expr, Role],
    prefix: str = "",
    home: Callable[[sympy.Expr], bool] | None = None,
) -> list[Fault]:
    """Missing, extra, sign-flipped and wrongly scaled terms (``expected`` is in the student's
    scale, as lhs - rhs). ``home(monomial)``: whether the model has that term on its
    right-hand side, where a missing term goes when the student's own terms of its kind do not
    say which side (none written, as in ... = 0); a side left at 0 is then named."""
    student = sides.residual
    key = order_key(ref)
    faults: list[Fault] = []
    for monomial in sorted(set(student) | set(expected), key=key):
        role = _role_of(ref, roles, monomial, expected.get(monomial, student.get(monomial)))
        name = role.name if role else "term"
        if monomial not in student:
            # Shown with the sign it has on the side it goes to; a side left at 0 is named,
            # since "-u is missing" and "u is missing" differ only in that side.
            on_right = _missing_side(ref, sides, monomial, home)
            side = "right" if on_right else "left"
            term = ref.show_term(monomial, (-1 if on_right else 1) * expected[monomial])
            empty = not (sides.right if on_right else sides.left)
            where = f" (on the {side}-hand side)" if empty and home is not None else ""
            faults.append(Fault("missing_term", f"{prefix}the {name} {term} is missing{where}"))
            continue
        on_right = monomial in sides.right and monomial not in sides.left
        side = "right" if on_right else "left"
        sign = -1 if on_right else 1
        if monomial not in expected:
            term = ref.show_term(monomial, sign * student[monomial])
            faults.append(
                Fault("extra_term", f"{prefix}extra term {term}: the model has no such term")
            )
            continue
        yours, wanted = sign * student[monomial], sign * expected[monomial]
        if is_zero(yours - wanted):
            continue
        extra = _extra_parts(sides, monomial, expected[monomial])
        if extra:
            faults.extend(_extra_fault(ref, sides, monomial, c, sign, prefix) for c in extra)
            continue
        if is_zero(yours + wanted):
            why = f" ({role.why})" if role and role.why else ""
            faults.append(
                Fault(
                    "sign_error",
                    f"{prefix}sign error on the {name}: "
                    f"{ref.show_term(monomial, yours)} on the {side}-hand side "
                    f"should be {ref.show_term(monomial, wanted)}{why}",
                )
            )
            continue
        part = _part_fault(ref, sides, monomial, expected[monomial], sign, name, prefix)
        if part is not None:
            faults.append(part)
            continue
        why = f" ({role.why})" if role and role.why else ""
        flipped = _flipped_and_extra(
            ref, sides, monomial, expected[monomial], sign, (name, why), prefix
        )
        if flipped:
            faults.extend(flipped)
            continue
        faults.append(
            Fault(
                "wrong_coefficient",
                f"{prefix}wrong coefficient on the {name} "
                f"({ref.show(monomial)}): {ref.show(yours)} where "
                f"{ref.show(wanted)} is expected",
            )
        )
    return faults


def _role_of(
    ref: Reference,
    roles: dict[sympy.Expr, Role],
    monomial: sympy.Expr,
    coefficient: sympy.Expr | None,
) -> Role | None:
    """The role of a term: by the parameters of its coefficient where two elements share the
    monomial (fv1 x1' of the wall damper, fv2 x1' of the coupling damper in x2's equation),
    else the monomial's (an equation's own roles, a circuit's, come first)."""
    shared = roles.get(monomial)
    if coefficient is None or shared is not ref.roles.get(monomial):
        return shared
    used = frozenset(coefficient.free_symbols)
    own = ref.part_roles.get((monomial, used))
    if own is not None:
        return own
    candidates = {
        role.name: role
        for (m, parameters), role in ref.part_roles.items()
        if m == monomial and parameters and parameters <= used
    }
    return next(iter(candidates.values())) if len(candidates) == 1 else shared


def _parts(coefficients: list[sympy.Expr]) -> list[sympy.Expr]:
    return [p for c in coefficients for p in sympy.Add.make_args(sympy.expand(c)) if p != 0]


def _part_fault(
    ref: Reference,
    sides: Sides,
    monomial: sympy.Expr,
    expected: sympy.Expr,
    sign: int,
    name: str,
    prefix: str,
) -> Fault | None:
    """Two terms of one monomial (k1 x1 + k2 x1 on a chain): one of them missing, extra, of
    the wrong sign or coefficient, named by itself rather than by their sum."""
    mine = _parts([c for m, c in sides.written if m == monomial])
    model = _parts([expected])
    if len(model) < 2 and len(mine) < 2:
        return None

    def without(items: list[sympy.Expr], item: sympy.Expr) -> list[sympy.Expr] | None:
        for index, other in enumerate(items):
            if is_zero(other - item):
                return items[:index] + items[index + 1 :]
        return None

    rest_mine, rest_model = list(mine), []
    for part in model:
        left = without(rest_mine, part)
        if left is None:
            rest_model.append(part)
        else:
            rest_mine = left
    show = ref.show_term
    if rest_model:
        # The part's own element: the tire's k_t x_u, not the suspension's k_s x_u.
        own = ref.part_roles.get((monomial, frozenset(rest_model[0].free_symbols)))
        name = own.name if own is not None else name
    if not rest_mine and len(rest_model) == 1:
        return Fault(
            "missing_term", f"{prefix}the {name} {show(monomial, sign * rest_model[0])} is missing"
        )
    if len(rest_mine) == 1 and not rest_model:
        term = show(monomial, sign * rest_mine[0])
        return Fault("extra_term", f"{prefix}extra term {term}: the model has no such term")
    if len(rest_mine) == 1 and len(rest_model) == 1:
        right = _parts([sides.right[monomial]]) if monomial in sides.right else []
        on_right = any(is_zero(p + rest_mine[0]) for p in right)
        side = -1 if on_right else 1
        yours, wanted = side * rest_mine[0], side * rest_model[0]
        if is_zero(yours + wanted):
            where = "right" if on_right else "left"
            return Fault(
                "sign_error",
                f"{prefix}sign error on the {name}: {show(monomial, yours)} on the "
                f"{where}-hand side should be {show(monomial, wanted)}",
            )
        return Fault(
            "wrong_coefficient",
            f"{prefix}wrong coefficient on the {name} ({ref.show(monomial)}): "
            f"{show(monomial, yours, False)} where {show(monomial, wanted, False)} is expected",
        )
    return None


def _flipped_and_extra(
    ref: Reference,
    sides: Sides,
    monomial: sympy.Expr,
    expected: sympy.Expr,
    sign: int,
    named: tuple[str, str],
    prefix: str,
) -> list[Fault]:
    """m q'' - b q' + k q' for m q'' + b q': a sign error on the damping term and an extra
    term k q', not "k - b where b is expected" (the terms written in one monomial, one of them
    the expected one with its sign flipped). ``named``: the term's role and why its sign."""
    mine = _parts([c for m, c in sides.written if m == monomial])
    if len(mine) < 2 or len(_parts([expected])) != 1:
        return []
    index = next((i for i, c in enumerate(mine) if is_zero(c + expected)), None)
    if index is None:
        return []
    side = "right" if sign < 0 else "left"
    role, why = named
    faults = [
        Fault(
            "sign_error",
            f"{prefix}sign error on the {role}: {ref.show_term(monomial, sign * mine[index])} "
            f"on the {side}-hand side should be {ref.show_term(monomial, sign * expected)}{why}",
        )
    ]
    faults += [
        _extra_fault(ref, sides, monomial, c, sign, prefix)
        for i, c in enumerate(mine)
        if i != index
    ]
    return faults


def _extra_fault(
    ref: Reference, sides: Sides, monomial: sympy.Expr, c: sympy.Expr, sign: int, prefix: str
) -> Fault:
    """An extra term c (of lhs - rhs) quoted as the student wrote it: where the monomial is
    written on both sides (u - k q' + b q' after b q' on the left), on the side it was
    written, with that side's sign and the side named."""
    if monomial in sides.left and monomial in sides.right:
        on_right = any(is_zero(p + c) for p in _parts([sides.right[monomial]]))
        mine = _parts([sides.left[monomial]])
        if on_right or any(is_zero(p - c) for p in mine):
            where = "right" if on_right else "left"
            term = ref.show_term(monomial, -c if on_right else c)
            return Fault(
                "extra_term",
                f"{prefix}extra term {term} on the {where}-hand side: the model has no such term",
            )
    term = ref.show_term(monomial, sign * c)
    return Fault("extra_term", f"{prefix}extra term {term}: the model has no such term")


def _missing_side(
    ref: Reference, sides: Sides, monomial: sympy.Expr, home: Callable[[sympy.Expr], bool] | None
) -> bool:
    """Whether a missing term goes on the right: the side of the student's terms of its kind
    (terms of the unknowns, or the others: inputs, constants), else the model's side."""
    unknown = _is_unknown_term(ref, monomial)
    left = sum(_is_unknown_term(ref, m) == unknown for m in sides.left)
    right = sum(_is_unknown_term(ref, m) == unknown for m in sides.right)
    if left != right:
        return right > left
    if home is not None:
        return home(monomial)
    return bool(right) and not unknown


def _extra_parts(sides: Sides, monomial: sympy.Expr, wanted: sympy.Expr) -> list[sympy.Expr]:
    """When the student wrote several terms in one monomial (m q'' + b q'') and one of them is
    the expected term, the others are extra terms, not a wrong coefficient."""
    written = [c for m, c in sides.written if m == monomial]
    if len(written) < 2:
        return []
    for index, coefficient in enumerate(written):
        if is_zero(coefficient - wanted):
            return written[:index] + written[index + 1 :]
    return []


def _is_unknown_term(ref: Reference, monomial: sympy.Expr) -> bool:
    unknowns = set(ref.model.derivation.unknowns)
    return any(ref.is_signal(s) and s.name.rstrip("'") in unknowns for s in monomial.free_symbols)


def relation(ref: Reference, c: sympy.Expr, rearranged: bool) -> str:
    """How a correct equation relates to the model's: identical, rearranged, or scaled."""
    if c == 1:
        return (
            "correct: matches the model's equation"
            if not rearranged
            else "correct: the model's equation with its terms rearranged"
        )
    if c == -1:
        return "equivalent: yours is the model's equation multiplied by -1"
    inverse = sympy.cancel(1 / c)
    numerator, _ = c.as_numer_denom()
    if numerator in (1, -1) or (inverse.is_Symbol or (inverse.is_Mul and c.is_Pow)):
        sign = "-" if c.could_extract_minus_sign() else ""
        shown = ref.show(sympy.factor(-inverse if sign else inverse))
        return f"equivalent: yours is the model's equation divided by {sign}{shown}"
    return f"equivalent: yours is the model's equation multiplied by {ref.show(sympy.factor(c))}"
