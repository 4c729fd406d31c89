"""The numeric roots of a polynomial, repeated roots included (by square-free factors)."""

from __future__ import annotations

import sympy
from mpmath.libmp.libhyper import NoConvergence


def numeric_roots(poly: sympy.Poly, digits: int) -> list[sympy.Expr] | None:
    """The roots of ``poly`` (number coefficients) to ``digits`` digits, with multiplicity.
    mpmath's Durand-Kerner search (sympy's ``nroots``) does not converge on a repeated root
    ((s + 1)^4, s (s + 1)^2 at b1 = 0), so each square-free factor is searched alone; float
    coefficients are taken as the exact rationals they hold (1.0, 4.0, 6.0, 4.0, 1.0 is
    (s + 1)^4). None when a factor does not converge: the caller states the polynomial."""
    coefficients = poly.all_coeffs()
    found: list[sympy.Expr] = []
    try:
        if not all(c.is_Rational or c.is_Float for c in coefficients):  # sqrt(2), pi: as given
            return list(poly.nroots(n=digits))
        exact = sympy.Poly([sympy.Rational(c) for c in coefficients], *poly.gens)
        for factor, multiplicity in sympy.sqf_list(exact)[1]:
            found.extend(factor.nroots(n=digits) * multiplicity)
    except NoConvergence:
        return None
    return found
