"""How well a predicted output matches its measurement, as system-identification tools report
it: the RMS residual, the NRMSE fit 100 (1 - |y - ŷ| / |y - mean y|) % (MATLAB's ``compare``,
100 % a perfect match, 0 % no better than the mean, negative worse), and R² = 1 - SSres/SStot.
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


def quality(output: str, measured: Any, predicted: Any) -> Quality:
    import numpy

    residual = numpy.asarray(predicted, dtype=float) - numpy.asarray(measured, dtype=float)
    ss_res = float(numpy.sum(residual**2))
    ss_tot = float(numpy.sum((measured - numpy.mean(measured)) ** 2))
    rms = math.sqrt(ss_res / len(residual))
    if ss_tot <= 0:
        return Quality(output, len(residual), rms, None, None)
    return Quality(
        output,
        len(residual),
        rms,
        100.0 * (1.0 - math.sqrt(ss_res / ss_tot)),
        1.0 - ss_res / ss_tot,
    )
