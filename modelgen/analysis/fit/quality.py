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
    from scipy.stats import chi2

    count = len(residual)
    lags = min(LAGS, count // 4)
    centred = residual - numpy.mean(residual)
    energy = float(centred @ centred)
    if lags < 1 or energy <= 0:
        return None
    q = sum(
        float(centred[k:] @ centred[:-k]) ** 2 / energy**2 / (count - k) for k in range(1, lags + 1)
    )
    return float(chi2.sf(count * (count + 2) * q, lags))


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
