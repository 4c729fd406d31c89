"""The poles of a long numeric transfer function as the eigenvalues of the numeric A.

Past NUMERIC_ROOT_DEGREE the roots of the expanded denominator are ill-conditioned in its
coefficients (a 200-state chain has coefficients of hundreds of digits); the eigenvalues of A
are the same numbers, found stably, whenever the denominator keeps every state (its degree is
the number of states: it then equals det(sI - A) up to a constant factor). They are computed in
double precision with numpy (the ``sim`` extra), each with a first-order error bound from its
condition number, and stated to the digits that bound allows (at most 6): a pole is never
printed as exact. Without numpy, or when some pole cannot be told to 3 digits (a defective or
badly conditioned A), nothing is returned and the caller states the polynomial instead.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass

import sympy

from modelgen.analysis.statespace import Matrix

MAX_DIGITS = 6  # the digits a numeric root is shown to (render/analyses.root_text)
MIN_DIGITS = 3  # fewer than this and the poles are left as the roots of the polynomial


@dataclass(frozen=True)
class EigenPoles:
    """Poles found as eigenvalues of A, each good to at least ``digits`` significant digits."""

    values: tuple[sympy.Expr, ...]  # sorted by real part, then imaginary part
    digits: int

    def words(self) -> str:
        return f"eigenvalues of A in double precision, {self.digits} significant digits"


def eigen_poles(a: Matrix, values: Mapping[sympy.Basic, sympy.Expr]) -> EigenPoles | None:
    """The eigenvalues of ``a`` with ``values`` put in, or None (no numpy, an entry that is not
    a number, or a pole not known to MIN_DIGITS digits)."""
    try:
        import numpy
    except ImportError:  # the sim extra is not installed
        return None
    dense = numpy.zeros((a.rows, a.cols))
    for (i, j), entry in a.entries.items():
        number = entry.xreplace(dict(values))
        if not number.is_number or not number.is_real:
            return None
        dense[i, j] = float(number)
    if not numpy.all(numpy.isfinite(dense)):
        return None
    found, vectors = numpy.linalg.eig(dense)
    try:
        left = numpy.linalg.inv(vectors)
    except numpy.linalg.LinAlgError:  # defective: no basis of eigenvectors
        return None
    # |error of λi| <= cond(λi) eps ||A|| to first order, cond(λi) = |xi| |yi| / |yi* xi| with
    # yi* the i-th row of X^-1 (so yi* xi = 1).
    scale = numpy.finfo(float).eps * numpy.linalg.norm(dense)
    digits = MAX_DIGITS
    for index, value in enumerate(found):
        condition = numpy.linalg.norm(vectors[:, index]) * numpy.linalg.norm(left[index, :])
        bound = condition * scale
        size = abs(value)
        if not math.isfinite(bound) or size == 0:
            return None
        if bound > 0:
            digits = min(digits, math.floor(math.log10(size / bound)))
    if digits < MIN_DIGITS:
        return None
    poles = sorted((complex(v) for v in found), key=lambda v: (v.real, v.imag))
    return EigenPoles(tuple(_number(v) for v in poles), digits)


def _number(value: complex) -> sympy.Expr:
    if value.imag == 0:
        return sympy.Float(value.real, 15)
    return sympy.Float(value.real, 15) + sympy.Float(value.imag, 15) * sympy.I
