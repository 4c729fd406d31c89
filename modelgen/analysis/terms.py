"""Split an expression into coefficient x monomial terms, ordered the way a textbook writes them.

``m*q'' + b*q' + k*q`` : each term is a coefficient free of the model's variables (parameters,
t) times a monomial in them; terms with the same monomial are collected ((b1 + b2) x1').
Everything here is linear in the number of terms: it runs on 1000-body chains.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Hashable, Sequence
from dataclasses import dataclass
from typing import Any

import sympy

from modelgen.errors import ModelgenError
from modelgen.expr import fast
from modelgen.expr.printer import SyntaxPrinter

MAX_EXPANDED_TERMS = 20_000
_ONE = sympy.S.One
_ZERO = sympy.S.Zero
Rank = Callable[[sympy.Symbol], Hashable | None]  # a variable's place in the order, or None


@dataclass(frozen=True)
class Term:
    coefficient: sympy.Expr
    monomial: sympy.Expr  # 1 for a term free of the variables

    @property
    def value(self) -> sympy.Expr:
        return self.coefficient * self.monomial


def is_one(expr: sympy.Expr) -> bool:
    """``expr == 1``, without sympify's cost for the usual symbol or product."""
    return expr is _ONE or (expr.is_Number and expr == 1)


def _below_zero(number: sympy.Expr) -> bool:
    """``number < 0`` for a sympy number (a rational's sign read off its numerator)."""
    return number.p < 0 if number.is_Rational else bool(number < 0)


def _above_zero(number: sympy.Expr) -> bool:
    return number.p > 0 if number.is_Rational else bool(number > 0)


def _equals(number: sympy.Expr, value: int) -> bool:
    """``number == value`` for a sympy number: a rational other than the integer is not it."""
    if number.is_Rational:
        return number.q == 1 and number.p == value
    return bool(number == value)


def _is_zero(expr: sympy.Expr) -> bool:
    """``expr == 0``, as cheaply."""
    return expr is _ZERO or (expr.is_Number and expr == 0)


class ExpansionTooLarge(ModelgenError):
    pass


def expand_linear(expr: sympy.Expr) -> sympy.Expr:
    """Distribute products over sums — k2*(x1 - x2) becomes k2*x1 - k2*x2 — but leave powers
    ((x1 - x2)^3) and function arguments (sin(θ1 - θ2)) alone, as a textbook does."""
    return sympy.Add(*distributed(expr))


def distributed(expr: sympy.Expr) -> list[sympy.Expr]:
    """The terms of ``expr`` with products distributed over sums (see expand_linear)."""
    return [sympy.Mul(*factors) for factors in factor_lists(expr)]


def factor_lists(expr: sympy.Expr) -> list[tuple[sympy.Expr, ...]]:
    """Each term of the distributed ``expr`` as its tuple of factors (no product is built:
    building sympy products is what costs time on large models)."""
    if expr.is_Add:
        return [factors for arg in expr.args for factors in factor_lists(arg)]
    if not expr.is_Mul:
        return [(expr,)]
    products: list[tuple[sympy.Expr, ...]] = [()]
    for factor in expr.args:
        if not (factor.is_Add or factor.is_Mul):
            products = [(*p, factor) for p in products]
            continue
        pieces = factor_lists(factor)
        if len(products) * len(pieces) > MAX_EXPANDED_TERMS:
            raise ExpansionTooLarge(
                f"expression too large: expanding it gives more than {MAX_EXPANDED_TERMS} terms"
            )
        products = [p + piece for p in products for piece in pieces]
    return products


def split_factors(
    factors: Sequence[sympy.Expr], is_variable: Callable[[sympy.Basic], bool]
) -> tuple[sympy.Expr, sympy.Expr]:
    """(coefficient, monomial): the product of the factors free of variables, and of the rest."""
    coefficient: list[sympy.Expr] = []
    monomial: list[sympy.Expr] = []
    for factor in factors:
        if type(factor) is sympy.Symbol:
            # A plain symbol is its own free symbol (no set built).
            (monomial if is_variable(factor) else coefficient).append(factor)
        elif factor.is_Number or not any(is_variable(s) for s in factor.free_symbols):
            coefficient.append(factor)
        else:
            monomial.append(factor)
    return _product(coefficient), _product(monomial)


def _product(factors: list[sympy.Expr]) -> sympy.Expr:
    if len(factors) == 1:
        return factors[0]
    return fast.mul(factors) if factors else _ONE


def split_term(
    term: sympy.Expr, is_variable: Callable[[sympy.Basic], bool]
) -> tuple[sympy.Expr, sympy.Expr]:
    """(coefficient, monomial) of one product."""
    return split_factors(sympy.Mul.make_args(term), is_variable)


def looks_negative(expr: sympy.Expr) -> bool:
    """Whether a textbook would write ``expr`` with a leading minus: -k, -k/m, -(a + b)/m.

    A cheap, deterministic stand-in for sympy's could_extract_minus_sign, which is slow on sums.
    """
    if expr.is_Number:
        return _below_zero(expr)
    if expr.is_Mul:
        first = expr.args[0]  # the number as_coeff_Mul reads, without building the rest
        return (first.is_Number and _below_zero(first)) or any(
            factor.is_Add and looks_negative(factor) for factor in expr.args
        )
    if expr.is_Add:
        return all(looks_negative(arg) for arg in expr.args)
    return False


def negated(expr: sympy.Expr) -> sympy.Expr:
    """-expr, keeping the shape a textbook shows: the minus comes off the number or the sum
    that carries it (-(k_s + k_t)/m_u -> (k_s + k_t)/m_u), nothing is redistributed."""
    if expr.is_Mul:
        first = expr.args[0]
        if first.is_Number and _below_zero(first):
            coefficient, rest = expr.as_coeff_Mul()
            if _equals(coefficient, -1):
                return rest
            return sympy.Mul(-coefficient, rest, evaluate=False)
        factors = list(expr.args)
        for index, factor in enumerate(factors):
            if factor.is_Add and looks_negative(factor):
                factors[index] = sympy.Add(*(negated(arg) for arg in factor.args))
                return sympy.Mul(*factors, evaluate=False)
    return -expr


def over_one_denominator(coefficient: sympy.Expr) -> sympy.Expr:
    """k_s/m_u + k_t/m_u -> (k_s + k_t)/m_u when every term shares the denominator (cheap,
    unlike together)."""
    if (
        coefficient.is_Mul
        and looks_negative(coefficient)
        and not (coefficient.args[0].is_Number and not _above_zero(coefficient.args[0]))
    ):
        # (-k_s - k_t)/m_u: the minus is inside the sum; bring it out front.
        return sympy.Mul(-1, negated(coefficient))
    if not coefficient.is_Add or not any(
        factor.is_Pow and factor.exp.is_negative
        for term in coefficient.args
        for factor in sympy.Mul.make_args(term)
    ):
        return coefficient
    parts = [term.as_numer_denom() for term in coefficient.args]
    denominators = {d for _, d in parts}
    if len(denominators) != 1 or denominators == {sympy.S.One}:
        return coefficient
    (denominator,) = denominators
    numerators = [n for n, _ in parts]
    if all(looks_negative(n) for n in numerators):
        # -(k_s + k_t)/m_u: a product of three factors keeps its minus outside the sum.
        return sympy.Mul(-1, sympy.Add(*(-n for n in numerators)), 1 / denominator)
    return sympy.Mul(sympy.Add(*numerators), 1 / denominator)


def split_terms(expr: sympy.Expr, order: Rank | Sequence[sympy.Symbol]) -> list[Term]:
    """Collect ``expr`` by monomials in the variables, ordered: linear terms by rank, then
    nonlinear terms, then the terms free of the variables.

    ``order`` is either the variables in order, or a function giving a variable's rank (None
    for anything that is not a variable) — the latter avoids building per-call tables.
    """
    return collect_terms(expr, order)[0]


def collect_terms(
    expr: sympy.Expr, order: Rank | Sequence[sympy.Symbol]
) -> tuple[list[Term], list[sympy.Expr]]:
    """(split_terms of ``expr``, every monomial met, also those whose coefficients cancel):
    the monomials hold every variable of ``expr``, so a caller need not walk it again."""
    rank = as_rank(order)

    def is_variable(symbol: sympy.Basic) -> bool:
        return rank(symbol) is not None

    collected: dict[sympy.Expr, list[sympy.Expr]] = {}
    for factors in factor_lists(expr):
        coefficient, monomial = split_factors(factors, is_variable)
        collected.setdefault(monomial, []).append(coefficient)
    terms = [
        Term(parts[0] if len(parts) == 1 else _collected(parts), monomial)
        for monomial, parts in collected.items()
    ]
    kept = [term for term in terms if not _is_zero(term.coefficient)]
    return order_terms(kept, rank), list(collected)


def as_rank(order: Rank | Sequence[sympy.Symbol]) -> Rank:
    if callable(order):
        return order
    return {symbol: index for index, symbol in enumerate(order)}.get


def order_terms(terms: Sequence[Term], order: Rank | Sequence[sympy.Symbol]) -> list[Term]:
    """Terms in textbook order: by their variable's rank, a nonlinear term right after the
    linear term of its first variable, and last the terms free of the variables."""
    rank = as_rank(order)

    def key(term: Term) -> tuple[int, Hashable, int, str]:
        monomial = term.monomial
        if is_one(monomial):
            return (1, (), 0, "")
        if isinstance(monomial, sympy.Symbol):
            return (0, rank(monomial), 0, "")
        # A nonlinear term follows the linear term of its first variable: k1 q + k3 q^3.
        ranks = sorted(r for s in monomial.free_symbols if (r := rank(s)) is not None)  # type: ignore[type-var]
        return (0, ranks[0] if ranks else (), 1, str(monomial))

    return sorted(terms, key=key)


def signed_coefficient(term: Term) -> tuple[bool, sympy.Expr]:
    """(negative, the coefficient written positive): the sign a textbook puts before a term.
    Shared by the text and LaTeX renderers, so that both sign every term alike."""
    coefficient = term.coefficient
    if coefficient.is_Add or not looks_negative(coefficient):
        return False, coefficient
    return True, negated(coefficient)


def numer_denom(expr: sympy.Expr) -> tuple[sympy.Expr, sympy.Expr]:
    """Numerator and denominator of a product, read off its negative powers (cheaper than
    sympy's as_numer_denom, which also looks inside sums)."""
    if expr.is_Rational:
        return sympy.Integer(expr.p), sympy.Integer(expr.q)
    if not (expr.is_Mul or expr.is_Pow):
        return expr, sympy.S.One
    top: list[sympy.Expr] = []
    bottom: list[sympy.Expr] = []
    for factor in sympy.Mul.make_args(expr):
        if factor.is_Rational and factor.q != 1:
            top.append(sympy.Integer(factor.p))
            bottom.append(sympy.Integer(factor.q))
        elif factor.is_Pow and factor.exp.is_Number and factor.exp.is_negative:
            exponent = factor.exp
            bottom.append(
                factor.base if _equals(exponent, -1) else sympy.Pow(factor.base, -exponent)
            )
        else:
            top.append(factor)
    return fast.mul(top), fast.mul(bottom)


def plain_product(monomial: sympy.Expr) -> list[sympy.Expr] | None:
    """The factors of a monomial that is a plain product (no sum, no quotient), in the order
    a textbook writes them; None for anything else."""
    if not monomial.is_Mul or any(
        f.is_Add or f.is_Number or (f.is_Pow and (f.exp.is_negative or not f.exp.is_Integer))
        for f in monomial.args
    ):
        return None

    def place(factor: sympy.Expr) -> int:
        base = factor.base if factor.is_Pow else factor
        if not isinstance(base, sympy.Symbol):
            return 1
        return 2 if base.name.endswith("'") else 0

    # Positions, then functions, then rates: s sin(θ), cos(θ) θ'', sin(θ) θ'^2, s s' θ'.
    return sorted(monomial.args, key=place)


def term_text(term: Term, printer: SyntaxPrinter) -> tuple[bool, str]:
    """(negative, text) of one term, the coefficient written as a textbook does: (b1 + b2) x1',
    q_e/C, (k/m) x1, m g l sin(θ)."""
    negative, coefficient = signed_coefficient(term)
    monomial = term.monomial
    times = printer.times
    if is_one(monomial):
        return negative, printer.doprint(coefficient)
    product = plain_product(monomial)
    if monomial.is_Add:
        mono = f"({printer.doprint(monomial)})"
    elif product is not None:
        mono = times.join(printer.parenthesize(f, 50, strict=False) for f in product)
    else:
        mono = printer.parenthesize(monomial, 50, strict=False)
    if is_one(coefficient):
        return negative, mono
    if coefficient.is_Add:
        return negative, f"({printer.doprint(coefficient)}){times}{mono}"
    numerator, denominator = numer_denom(coefficient)
    if is_one(numerator) and not is_one(denominator):
        below = printer.doprint(denominator)
        if denominator.is_Mul or denominator.is_Add:
            below = f"({below})"
        return negative, f"{mono}/{below}"
    if not is_one(denominator):
        return negative, f"({printer.doprint(coefficient)}){times}{mono}"
    return negative, f"{printer.doprint(coefficient)}{times}{mono}"


def join_terms(
    terms: Sequence[Term], printer: Any, render: Callable[[Term, Any], tuple[bool, str]] = term_text
) -> str:
    """The terms as one signed sum, each written by ``render`` (text here; LaTeX passes its
    own): m*q'' + b*q' + k*q."""
    if not terms:
        return "0"
    parts = []
    for index, term in enumerate(terms):
        negative, text = render(term, printer)
        if index == 0:
            parts.append(f"-{text}" if negative else text)
        else:
            parts.append(f" - {text}" if negative else f" + {text}")
    return "".join(parts)


def _collected(parts: Sequence[sympy.Expr]) -> sympy.Expr:
    """The coefficients of one monomial summed, a factor common to all of them taken out as a
    textbook does ((m1 + m2) l1^2, not m1 l1^2 + m2 l1^2), over one denominator."""
    total = over_one_denominator(fast.add(parts))
    if not total.is_Add or any(
        f.is_Pow and f.exp.is_negative for t in total.args for f in sympy.Mul.make_args(t)
    ):
        return total
    if _no_common_factor(total.args):
        return total  # what factor_terms would give back (b1 + b2), without its cost
    common = sympy.factor_terms(total)
    return common if common.is_Mul and not common.as_coeff_Mul()[0] < 0 else total


def _no_common_factor(terms: Sequence[sympy.Expr]) -> bool:
    """Whether terms that are each an integer times powers of symbols (b1, -2 k2, m1 l1^2)
    share neither a symbol nor an integer factor, so that factor_terms has nothing to take out;
    False for anything else (factor_terms decides)."""
    common: set[sympy.Expr] | None = None
    content = 0
    for term in terms:
        bases = set()
        number = 1
        for factor in sympy.Mul.make_args(term):
            if factor.is_Integer:
                number = int(factor)
            elif factor.is_Symbol:
                bases.add(factor)
            elif factor.is_Pow and factor.base.is_Symbol and factor.exp.is_Integer:
                if factor.exp < 1:
                    return False
                bases.add(factor.base)
            else:
                return False
        common = bases if common is None else common & bases
        content = math.gcd(content, number)
    return not common and content == 1
