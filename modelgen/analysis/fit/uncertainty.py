"""Standard errors, 95 % intervals and correlations of the estimates, and the values and intervals
of the identifiable combinations when the estimates themselves are not determined."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from modelgen.analysis.fit.identifiability import Identifiability
from modelgen.analysis.fit.setup import Unknowns


@dataclass(frozen=True)
class Estimate:
    name: str
    unit: str
    value: float
    error: float | None  # standard error; None when the data cannot determine it
    low: float | None
    high: float | None
    initial_state: bool = False


@dataclass(frozen=True)
class CombinationEstimate:
    text: str
    value: float
    low: float
    high: float


def uncertainty(
    setup: Unknowns, theta: Any, jac: Any, ident: Identifiability, t_value: float, numpy: Any
) -> tuple[
    tuple[Estimate, ...], tuple[tuple[float, ...], ...] | None, tuple[CombinationEstimate, ...]
]:
    """Standard errors and 95 % intervals from (J'J)^-1 in z; a positive parameter's interval
    is exp(ln p ± t se) (never below 0), its standard error p se(ln p) to first order."""
    covariance = numpy.linalg.pinv(jac.T @ jac)
    undetermined = set(ident.undetermined)
    estimates = []
    for i, name in enumerate(setup.names):
        value = float(theta[i])
        initial_state = i >= len(setup.parameters)
        if name in undetermined:
            estimates.append(Estimate(name, setup.units[i], value, None, None, None, initial_state))
            continue
        se_z = float(numpy.sqrt(max(covariance[i, i], 0.0)))
        if setup.logarithmic[i]:
            spread = min(t_value * se_z, 700.0)
            low, high = value * numpy.exp(-spread), value * numpy.exp(spread)
            error = value * se_z
        else:
            low, high, error = value - t_value * se_z, value + t_value * se_z, se_z
        estimates.append(
            Estimate(name, setup.units[i], value, error, float(low), float(high), initial_state)
        )
    correlation = None
    if ident.identifiable:
        d = numpy.sqrt(numpy.diag(covariance))
        matrix = covariance / numpy.outer(d, d)
        correlation = tuple(tuple(float(v) for v in row) for row in matrix)
    combos = []
    index = {name: i for i, name in enumerate(setup.names)}
    for combination in ident.combinations:
        a = numpy.zeros(len(setup.names))
        for name, power in combination.powers:
            a[index[name]] = float(power)
        log_value = float(a @ numpy.log(numpy.where(setup.logarithmic, theta, 1.0)))
        se = float(numpy.sqrt(max(a @ covariance @ a, 0.0)))
        combos.append(
            CombinationEstimate(
                combination.text(),
                float(numpy.exp(log_value)),
                float(numpy.exp(log_value - t_value * se)),
                float(numpy.exp(log_value + t_value * se)),
            )
        )
    return tuple(estimates), correlation, tuple(combos)
