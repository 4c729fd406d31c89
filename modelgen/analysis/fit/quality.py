"""How well a predicted output matches its measurement, as system-identification tools report
it: the RMS residual, the NRMSE fit 100 (1 - |y - ŷ| / |y - mean y|) % (MATLAB's ``compare``,
100 % a perfect match, 0 % no better than the mean, negative worse), R² = 1 - SSres/SStot, and the Ljung-Box test of the residual's whiteness.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any


@dataclass(frozen=True)
class Quality:
    output: str
    samples: int
    rms: float  # of the residual, in the output's unit
    fit_percent: float | None  # None when the measurement is constant
    r_squared: float | None
    whiteness: float | None = None  # Ljung-Box p-value of the residual over LAGS lags


LAGS = 20


def ljung_box(residual: Any) -> float | None:
    """The p-value that the residual is white noise (Ljung-Box Q over ``LAGS`` sample lags):
    a model that explains the data leaves a white residual; a small p says it misses dynamics."""
    import numpy

    count = len(residual)
    lags = min(LAGS, count // 4)
    centred = residual - numpy.mean(residual)
    energy = float(centred @ centred)
    if lags < 1 or energy <= 0:
        return None
    q = sum(
        float(centred[k:] @ centred[:-k]) ** 2 / energy**2 / (count - k) for k in range(1, lags + 1)
    )
    return chi2_survival(count * (count + 2) * q, lags)


def chi2_survival(x: float, dof: int) -> float:
    """P(X > x) for X ~ chi-squared with ``dof`` degrees of freedom, by its closed forms (a
    Poisson sum for even dof, erfc and a half-integer sum for odd): no scipy.stats import."""
    if x <= 0:
        return 1.0
    half = x / 2.0
    if dof % 2 == 0:
        term, total = math.exp(-half), 0.0
        for i in range(dof // 2):
            total += term
            term *= half / (i + 1)
        return min(1.0, total)
    total = math.erfc(math.sqrt(half))
    for i in range(1, (dof - 1) // 2 + 1):
        total += math.exp((i - 0.5) * math.log(half) - half - math.lgamma(i + 0.5))
    return min(1.0, total)


def student_quantile(probability: float, dof: int) -> float:
    """The ``probability`` quantile of Student's t with ``dof`` degrees of freedom: the root of
    its CDF (the density integrated by Simpson's rule) by bisection, to 1e-10."""
    log_norm = math.lgamma((dof + 1) / 2) - math.lgamma(dof / 2) - 0.5 * math.log(dof * math.pi)

    def density(t: float) -> float:
        return math.exp(log_norm - (dof + 1) / 2 * math.log1p(t * t / dof))

    def cdf(x: float) -> float:
        steps = 2000
        h = x / steps
        area = density(0.0) + density(x)
        area += sum((4 if k % 2 else 2) * density(k * h) for k in range(1, steps))
        return 0.5 + area * h / 3

    low, high = 0.0, 1.0
    while cdf(high) < probability:
        low, high = high, high * 2
    for _ in range(60):
        middle = (low + high) / 2
        if cdf(middle) < probability:
            low = middle
        else:
            high = middle
        if high - low < 1e-10:
            break
    return (low + high) / 2


def quality(output: str, measured: Any, predicted: Any) -> Quality:
    import numpy

    residual = numpy.asarray(predicted, dtype=float) - numpy.asarray(measured, dtype=float)
    ss_res = float(numpy.sum(residual**2))
    ss_tot = float(numpy.sum((measured - numpy.mean(measured)) ** 2))
    rms = math.sqrt(ss_res / len(residual))
    white = ljung_box(residual)
    if ss_tot <= 0:
        return Quality(output, len(residual), rms, None, None, white)
    return Quality(
        output,
        len(residual),
        rms,
        100.0 * (1.0 - math.sqrt(ss_res / ss_tot)),
        1.0 - ss_res / ss_tot,
        white,
    )
