"""A transfer function's ratio in lowest terms: the common factor in s cancelled, the
parameters' content divided out, and a numeric ratio at the scale a textbook writes it."""

from __future__ import annotations

import sympy
from sympy.polys.rings import PolyElement, PolyRing

s = sympy.Symbol("s")


def ratio_in_lowest_terms(
    top: PolyElement, bottom: PolyElement, polys: PolyRing
) -> tuple[sympy.Poly, sympy.Poly]:
    """top/bottom in lowest terms, as Polys in s: a common factor in s found by the full gcd
    unless one point of the parameters proves there is none; a common factor of the parameters
    alone (the content) divided out; the leading coefficient of the denominator made positive;
    a numeric ratio at a textbook's scale (integer_coefficients)."""
    if not coprime_in_s(top, bottom, polys):
        common = top.gcd(bottom).monic()  # monic: the model's own scale stays (s^2 + s/2 + 4)
        top, bottom = top.exquo(common), bottom.exquo(common)
    else:
        common = _content(top, polys).gcd(_content(bottom, polys))
        if common != 1:
            top, bottom = top.exquo(common), bottom.exquo(common)
    numerator, denominator = _in_s(top, polys), _in_s(bottom, polys)
    if denominator.LC().could_extract_minus_sign():
        numerator, denominator = -numerator, -denominator
    return integer_coefficients(numerator, denominator)


# The model's own scale (1/(m s^2 + b s + k) at its values: 1/(2 s^2 + s/2 + 4)) is kept
# when it leads with an integer and its fractions stay this small; else a monic denominator
# (512/(s^6 + 6 s^5 + ...), not 64/(s^6/8 + ...)) while its fractions do; past that, integer
# coefficients sharing no factor (1/(3375 s^6 + ...), not 1/125/(27 s^6 + ...)).
MAX_SHOWN_DENOMINATOR = 10


def integer_coefficients(top: sympy.Poly, bottom: sympy.Poly) -> tuple[sympy.Poly, sympy.Poly]:
    """top/bottom as the model's scale writes it, or scaled by one rational, when every
    coefficient is a rational number: as it is when the denominator leads with an integer and
    no coefficient has a denominator past MAX_SHOWN_DENOMINATOR; else to a monic denominator
    when that has none; else so that every coefficient is an integer and they share no factor.
    As they are otherwise (a symbolic ratio keeps the model's own scale)."""
    coefficients = [*top.all_coeffs(), *bottom.all_coeffs()]
    if not all(c.is_Rational for c in coefficients):
        return top, bottom
    lead = bottom.LC()
    if lead.is_Integer and all(c.q <= MAX_SHOWN_DENOMINATOR for c in coefficients):
        return top, bottom
    if all((c / lead).q <= MAX_SHOWN_DENOMINATOR for c in coefficients):
        scale = 1 / lead
    else:
        scale = sympy.Rational(
            sympy.ilcm(*(c.q for c in coefficients)), sympy.igcd(*(c.p for c in coefficients))
        )
    return (
        sympy.Poly([c * scale for c in top.all_coeffs()], s),
        sympy.Poly([c * scale for c in bottom.all_coeffs()], s),
    )


def coprime_in_s(top: PolyElement, bottom: PolyElement, polys: PolyRing) -> bool:
    """True when the two polynomials share no factor of positive degree in s, proved at one
    point of the parameters: such a factor would survive the substitution (its leading
    coefficient in s divides the denominator's, checked nonzero there), so a constant gcd of
    the substituted polynomials rules it out. False means "not proved": the caller then takes
    the full gcd."""
    others = polys.gens[1:]
    if not others:
        return False  # no parameters: the exact gcd is cheap
    # Fixed, distinct primes: deterministic, and unlikely to be a root of a leading coefficient.
    point = list(zip(others, sympy.sieve.primerange(101, 10**6)))
    low, high = top.evaluate(point), bottom.evaluate(point)
    if high.degree() != bottom.degree(polys.gens[0]):
        return False
    return low.gcd(high).degree() <= 0


def _by_power(poly: PolyElement, polys: PolyRing) -> dict[int, PolyElement]:
    """The coefficients of each power of s, as polynomials of the parameters (in ``polys``)."""
    found: dict[int, dict[tuple[int, ...], object]] = {}
    for monomial, coefficient in poly.terms():
        found.setdefault(monomial[0], {})[(0, *monomial[1:])] = coefficient
    return {power: polys.from_dict(terms) for power, terms in found.items()}


def _content(poly: PolyElement, polys: PolyRing) -> PolyElement:
    """The gcd of the coefficients in s, starting from the shortest (a monomial ends it soon)."""
    found = polys.zero
    for coefficient in sorted(_by_power(poly, polys).values(), key=len):
        found = coefficient if not found else found.gcd(coefficient)
        if found.is_ground:
            return polys.one
    return found


def _in_s(poly: PolyElement, polys: PolyRing) -> sympy.Poly:
    """A ring element as a sympy Poly in s whose coefficients are expressions of parameters."""
    powers = _by_power(poly, polys)
    degree = max(powers, default=0)
    coefficients = [
        powers[k].as_expr() if k in powers else sympy.S.Zero for k in range(degree, -1, -1)
    ]
    return sympy.Poly(coefficients, s)
