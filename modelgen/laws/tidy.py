"""One small energy coefficient in its shortest exact form: sin² + cos² = 1 and the
difference-angle identities, paired term by term, never trigsimp on a whole energy.

The last steps take short cuts where the result is known without sympy: a single monomial is
its own factor_terms (when its angles are) and its own factor, so only sums are factored.
"""

from __future__ import annotations

import sympy

from modelgen.laws.monomials import expanded as expand_plain


def tidy(expr: sympy.Expr) -> sympy.Expr:
    """One small energy coefficient simplified by two exact identities, paired term by term
    (trigsimp took 3.6 s of a 4-link chain): c sin(a)^2 + c cos(a)^2 = c, and
    c cos(a) cos(b) + c sin(a) sin(b) = c cos(a - b), c sin(a) cos(b) - c cos(a) sin(b) =
    c sin(a - b). l^2 m (sin² + cos²) -> l^2 m; m l1 l2 (cos θ1 cos θ2 + sin θ1 sin θ2) ->
    m l1 l2 cos(θ1 - θ2)."""
    return tidy_expanded(expand_plain(expr))


def tidy_expanded(expanded: sympy.Expr) -> sympy.Expr:
    """``tidy`` of an expression already expanded."""
    if not expanded.has(sympy.sin, sympy.cos):
        return expanded
    result = _factor_terms(_paired(expanded))
    # What is left a polynomial (sin² + cos² gone): m (s + L0)^2, not m (s^2 + 2 L0 s + L0^2).
    return result if result.has(sympy.sin, sympy.cos) else _factor(result)


def _factor(expr: sympy.Expr) -> sympy.Expr:
    """sympy.factor, which returns a product of a number and integer powers of symbols
    (l^2 m, m/2) as it is."""
    if all(_symbol_power(f) for f in sympy.Mul.make_args(expr)):
        return expr
    return sympy.factor(expr)


def _symbol_power(factor: sympy.Expr) -> bool:
    if factor.is_Pow:
        return bool(factor.base.is_Symbol and factor.exp.is_Integer)
    return bool(factor.is_Symbol or factor.is_Rational)


def _factor_terms(expr: sympy.Expr) -> sympy.Expr:
    """sympy.factor_terms, which returns one monomial (m l1 l2 cos(θ1 - θ2)) as it is when
    the arguments of its functions are their own factor_terms."""
    if expr.is_Add or not all(_settled(f) for f in sympy.Mul.make_args(expr)):
        return sympy.factor_terms(expr)
    return expr


def _settled(factor: sympy.Expr) -> bool:
    if factor.is_Pow:
        return bool(factor.exp.is_Integer) and _settled(factor.base)
    if isinstance(factor, (sympy.sin, sympy.cos)):
        angle = factor.args[0]
        return _angle_settled(angle)
    return bool(factor.is_Symbol or factor.is_Rational)


_SETTLED: dict[sympy.Expr, bool] = {}


def _angle_settled(angle: sympy.Expr) -> bool:
    """factor_terms leaves the angle as it is (θ1 - θ2, not 2 θ1 + 2 θ2): once per angle."""
    if angle.is_Symbol or (
        angle.is_Add
        and all(t.is_Symbol or (-t).is_Symbol for t in angle.args)
        and any(t.is_Symbol for t in angle.args)
    ):
        return True  # θ1 - θ2: no common factor, and not every term negative
    known = _SETTLED.get(angle)
    if known is None:
        known = _SETTLED[angle] = sympy.factor_terms(angle) == angle
    return known


def _trig_key(factors: list[sympy.Expr]) -> tuple[str, tuple[sympy.Expr, ...]] | None:
    """What pairs with what: ('cc', (a, b)) for cos(a) cos(b), ('ss', ...), ('sc', (a, b))
    for sin(a) cos(b), ('c2', (a,)) for cos(a)^2, ('s2', (a,))."""
    if len(factors) == 1 and factors[0].is_Pow and factors[0].exp == 2:
        base = factors[0].base
        return ("c2" if isinstance(base, sympy.cos) else "s2", (base.args[0],))
    if len(factors) != 2 or any(f.is_Pow for f in factors):
        return None
    first, second = factors
    if isinstance(first, sympy.cos) and isinstance(second, sympy.sin):
        first, second = second, first
    kinds = (type(first).__name__, type(second).__name__)
    a, b = first.args[0], second.args[0]
    if kinds == ("sin", "cos"):
        return ("sc", (a, b))
    ordered = tuple(sorted((a, b), key=sympy.default_sort_key))
    return ("cc" if kinds == ("cos", "cos") else "ss", ordered)


def _paired(expanded: sympy.Expr) -> sympy.Expr:
    groups: dict[tuple[str, tuple[sympy.Expr, ...]], list[sympy.Expr]] = {}
    rest: list[sympy.Expr] = []
    for term in sympy.Add.make_args(expanded):
        trig = [f for f in sympy.Mul.make_args(term) if f.has(sympy.sin, sympy.cos)]
        key = (
            _trig_key(trig)
            if all(
                isinstance(f, (sympy.sin, sympy.cos))
                or (f.is_Pow and isinstance(f.base, (sympy.sin, sympy.cos)))
                for f in trig
            )
            else None
        )
        if key is None:
            rest.append(term)
        else:
            coefficient = sympy.Mul(*(f for f in sympy.Mul.make_args(term) if f not in trig))
            groups.setdefault(key, []).append(coefficient)
    total = {key: sympy.Add(*parts) for key, parts in groups.items()}
    out = list(rest)
    done: set[tuple[str, tuple[sympy.Expr, ...]]] = set()
    for key, c in total.items():
        if key in done:
            continue
        kind, angles = key
        partner = {
            "c2": ("s2", angles),
            "s2": ("c2", angles),
            "cc": ("ss", angles),
            "ss": ("cc", angles),
            "sc": ("sc", angles[::-1]),
        }[kind]
        other = total.get(partner)
        done.add(key)
        if other is not None and partner not in done:
            if kind in ("c2", "s2") and other == c:
                out.append(c)
                done.add(partner)
                continue
            if kind in ("cc", "ss") and other == c:
                out.append(c * sympy.cos(angles[0] - angles[1]))
                done.add(partner)
                continue
            if kind == "sc" and other == -c:
                out.append(c * sympy.sin(angles[0] - angles[1]))
                done.add(partner)
                continue
        out.append(c * _trig_value(key))
    return sympy.Add(*out)


def _trig_value(key: tuple[str, tuple[sympy.Expr, ...]]) -> sympy.Expr:
    kind, angles = key
    if kind == "c2":
        return sympy.cos(angles[0]) ** 2
    if kind == "s2":
        return sympy.sin(angles[0]) ** 2
    if kind == "cc":
        return sympy.cos(angles[0]) * sympy.cos(angles[1])
    if kind == "ss":
        return sympy.sin(angles[0]) * sympy.sin(angles[1])
    return sympy.sin(angles[0]) * sympy.cos(angles[1])
