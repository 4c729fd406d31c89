"""Sums and products built straight in sympy's canonical form, when nothing in them combines.

``sympy.Add(*terms)`` and ``sympy.Mul(*factors)`` evaluate their arguments: they collect like
terms and powers of one base, fold numbers, distribute a number over a sum, then sort. On a
1000-body chain the laws, the canonical form and the state form build tens of thousands of
small sums and products in which nothing combines (k2*(x2 - x1), -k2, -k2/m1), and that
evaluation is most of their time (about 60 us a sum, against 4 us for the sort alone).

``add`` and ``mul`` check first that the result is the plain sorted list of their arguments:
plain symbols, sums, products and integer or rational powers of a symbol or a sum, with
rational numbers; no two terms with the same non-numeric part (x and 2 x), no two factors
with the same base (x and 1/x), and none of the cases where sympy distributes a number over a
sum (2 (a + b)). Then they sort with sympy's own sort key and build the expression from its
arguments, which gives the very tree sympy builds (equal, same hash, same printing). Anything
else goes to sympy unchanged. The arguments are sympy's evaluated expressions, or unevaluated
products of them (as ``analysis.terms.negated`` builds). ``general()`` switches the shortcut off, so that tests can check
that both give the same results.
"""

from __future__ import annotations

from collections.abc import Iterable, Iterator, Sequence
from contextlib import contextmanager

import sympy
from sympy.core.add import _addsort
from sympy.core.mul import _mulsort

_ONE = sympy.S.One
_ZERO = sympy.S.Zero
_SYMBOL = sympy.Symbol
_ADD = sympy.Add
_MUL = sympy.Mul
_POW = sympy.Pow
_enabled = [True]


@contextmanager
def general() -> Iterator[None]:
    """Within the block, every sum and product goes through sympy's evaluation (the general
    path), as a check that the shortcut changes nothing."""
    _enabled.append(False)
    try:
        yield
    finally:
        _enabled.pop()


def enabled() -> bool:
    return _enabled[-1]


def _plain_base(expr: sympy.Basic) -> bool:
    """A symbol or a sum: a base that sympy keeps as it is in a product."""
    kind = type(expr)
    return (kind is _SYMBOL or kind is _ADD) and expr.is_commutative is True


def _term_key(term: sympy.Basic) -> tuple[sympy.Basic, ...] | None:
    """What Add collects a term by (its non-numeric part), or None when the term is not one
    this module builds sums of."""
    kind = type(term)
    if kind is _SYMBOL:
        return (term,) if term.is_commutative is True else None
    if kind is _MUL:
        args = term.args
        if (
            term.is_commutative is not True
            or type(args[0]) is _MUL
            or any(type(a) is _MUL or a.is_Number for a in args[1:])
        ):
            return None  # an unevaluated product of products, or with numbers inside
        if args[0].is_Number:
            if not args[0].is_Rational or args[0] is _ONE or args[0] is _ZERO:
                return None  # an unevaluated 1*x or 0*x: sympy rewrites it
            return args[1:]
        return args
    if kind is _POW:
        base = term.args[0]
        return None if base.is_Number or term.is_commutative is not True else (term,)
    return None


def try_add(terms: Iterable[sympy.Expr]) -> sympy.Expr | None:
    """``sympy.Add(*terms)`` when no two terms combine, else None."""
    if not _enabled[-1]:
        return None
    pending = [term for term in terms if term is not _ZERO]
    if len(pending) <= 1:  # as sympy: a single term comes back as it is
        return pending[0] if pending else _ZERO
    seen: set[tuple[sympy.Basic, ...]] = set()
    kept: list[sympy.Expr] = []
    number: sympy.Expr = _ZERO
    while pending:
        term = pending.pop()
        if type(term) is _ADD:
            if term.is_commutative is not True:
                return None
            pending.extend(term.args)
            continue
        if term.is_Number:
            if not term.is_Rational:
                return None
            number = number + term
            continue
        key = _term_key(term)
        if key is None or key in seen:
            return None
        seen.add(key)
        kept.append(term)
    if not kept:
        return number
    if len(kept) == 1 and number is _ZERO:
        return kept[0]
    _addsort(kept)
    if number is not _ZERO:
        kept.insert(0, number)
    return _ADD._from_args(kept, True)


def add(terms: Iterable[sympy.Expr]) -> sympy.Expr:
    """``sympy.Add(*terms)``, built directly when no two terms combine."""
    terms = list(terms)
    built = try_add(terms)
    return _ADD(*terms) if built is None else built


def _factors(factors: Sequence[sympy.Expr]) -> tuple[sympy.Expr, list[sympy.Expr]] | None:
    """(the number, the other factors) of a product none of whose bases repeat, or None."""
    number: sympy.Expr = _ONE
    kept: list[sympy.Expr] = []
    bases: set[sympy.Basic] = set()
    pending = list(factors)
    while pending:
        factor = pending.pop()
        kind = type(factor)
        if kind is _SYMBOL or kind is _ADD:
            if factor.is_commutative is not True:
                return None
            base = factor
        elif kind is _MUL:
            if factor.is_commutative is not True:
                return None
            pending.extend(factor.args)
            continue
        elif factor.is_Number:
            if not factor.is_Rational:
                return None
            number = number * factor
            continue
        elif kind is _POW:
            base, exponent = factor.args
            # x^1 and x^0 are what an unevaluated power may hold: sympy would rewrite them.
            if not (_plain_base(base) and exponent.is_Rational) or exponent in (_ONE, _ZERO):
                return None
        else:
            return None
        if base in bases:
            return None
        bases.add(base)
        kept.append(factor)
    return number, kept


def try_mul(factors: Sequence[sympy.Expr]) -> sympy.Expr | None:
    """``sympy.Mul(*factors)`` when no two factors combine and no number is distributed over
    a sum, else None."""
    if not _enabled[-1]:
        return None
    given = [f for f in factors if f is not _ONE]
    if len(given) <= 1:
        return given[0] if given else _ONE
    if len(given) == 2:
        first, second = given
        if second.is_Rational:
            first, second = second, first
        # Mul(2, a + b) and Mul(2, 3 (a + b)) distribute or regroup: sympy decides.
        if first.is_Rational and second.as_coeff_Mul()[1].is_Add:
            return None
    found = _factors(given)
    if found is None:
        return None
    number, kept = found
    if number is _ZERO:
        return None
    if not kept:
        return number
    if number is _ONE and len(kept) == 1:
        return kept[0]
    if number is not _ONE and len(kept) == 1 and type(kept[0]) is _ADD:
        return None  # 2 (a + b) -> 2 a + 2 b
    _mulsort(kept)
    if number is not _ONE:
        kept.insert(0, number)
    return _MUL._from_args(kept, True)


def mul(factors: Sequence[sympy.Expr]) -> sympy.Expr:
    """``sympy.Mul(*factors)``, built directly when no two factors combine."""
    built = try_mul(factors)
    return _MUL(*factors) if built is None else built


def free_symbols(expr: sympy.Basic) -> set[sympy.Basic]:
    """``expr.free_symbols``, walking sums, products and powers without building a set per
    node (the other nodes, which may bind symbols, answer for themselves)."""
    found: set[sympy.Basic] = set()
    pending = [expr]
    while pending:
        node = pending.pop()
        kind = type(node)
        if kind is _SYMBOL:
            found.add(node)
        elif kind is _ADD or kind is _MUL or kind is _POW:
            pending.extend(node.args)
        elif not node.is_Number:
            found |= node.free_symbols
    return found


def negated_terms(expr: sympy.Expr) -> list[sympy.Expr]:
    """The terms of ``-expr``: a sum's terms each negated (as sympy distributes the minus)."""
    if type(expr) is _ADD:
        return [-term for term in expr.args]
    return [-expr]


def sub(first: sympy.Expr, second: sympy.Expr) -> sympy.Expr:
    """``first - second``, built directly when no two terms combine."""
    if second is _ZERO:
        return first
    built = try_add([first, *negated_terms(second)])
    return first - second if built is None else built
