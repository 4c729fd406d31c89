"""The roots of a polynomial with number coefficients, each to ``digits`` digits, with their
multiplicities: mpmath's Durand-Kerner search (sympy's ``nroots``) does not converge on a
repeated root ((s + 1)^4, s^2 (s + 2) at b = 0), so each square-free factor is searched alone.
Float coefficients are taken as the exact rationals they hold (1.0, 4.0, 6.0 is (s + 1)^4).
None when even a square-free factor does not converge: the caller states the polynomial."""

from __future__ import annotations

import sympy
from mpmath.libmp.libhyper import NoConvergence


def numeric_roots(poly: sympy.Poly, digits: int) -> list[sympy.Expr] | None:
    exact = sympy.Poly([sympy.Rational(c) for c in poly.all_coeffs()], *poly.gens)
    found: list[sympy.Expr] = []
    try:
        for factor, multiplicity in sympy.sqf_list(exact)[1]:
            found.extend(factor.nroots(n=digits) * multiplicity)
    except NoConvergence:
        return None
    return found
