"""Validation on held-out data: the fitted model predicts a response it was not fitted to.

The parameters stay at their estimates. The initial states are those of the fit (given, or read
off the first sample); estimated initial states are estimated again on the validation data,
with the parameters fixed, since they belong to an experiment, not to the model. The verdict
compares the prediction's RMS residual with the fit's and tests the prediction error for
whiteness: within ``RATIO`` times the fit's and white (Ljung-Box p >= ``WHITE``), the model
predicts the new data to the noise; otherwise it misses something (a model that fits badly
fits its own data badly too, so the ratio alone would pass it: the correlated error does not).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from modelgen.analysis.fit.data import Measured
from modelgen.analysis.fit.estimate import FitResult, predictor_for
from modelgen.analysis.fit.notes import output_unit
from modelgen.analysis.fit.quality import Quality, quality
from modelgen.analysis.model import Model
from modelgen.errors import Location, ModelgenError

RATIO = 1.5
WHITE = 0.01  # a validation residual whose Ljung-Box p is below this is not noise


@dataclass(frozen=True)
class Validation:
    data: str
    quality: tuple[Quality, ...]
    ratio: float  # the largest of validation RMS / fit RMS over the outputs
    passed: bool
    times: tuple[float, ...]
    measured: tuple[tuple[float, ...], ...]
    predicted: tuple[tuple[float, ...], ...]
    units: tuple[str, ...]

    def verdict(self) -> str:
        white = [q.whiteness for q in self.quality if q.whiteness is not None]
        worst = min(white) if white else None
        if worst is not None and worst < WHITE and self.ratio <= RATIO:
            return (
                f"the model does not explain the validation data: its prediction error is not "
                f"noise (Ljung-Box p = {worst:.2g} over the first lags, below {WHITE:g}); it "
                "may miss dynamics, or the parameters may depend on the operating point"
            )
        if self.passed:
            return (
                f"the model predicts the validation data as well as it fits: RMS residual "
                f"{self.ratio:.2f} times the fit's (at most {RATIO:g})"
            )
        return (
            f"the model predicts the validation data worse than it fits: RMS residual "
            f"{self.ratio:.2f} times the fit's (more than {RATIO:g}); it may miss dynamics, "
            "or the parameters may depend on the operating point"
        )


def validate(model: Model, result: FitResult, measured: Measured) -> Validation:
    import numpy
    from scipy.optimize import least_squares

    setup = result.setup
    fitted = [q.output for q in result.quality]
    missing = [name for name in fitted if name not in measured.outputs]
    if missing:
        raise ModelgenError(
            f"the validation data has no column for the output {missing[0]}, which was fitted",
            Location(measured.source),
        )
    predictor = predictor_for(model, measured, setup, fitted, result.hold)
    theta = numpy.array(result.theta)
    p = len(setup.parameters)
    target = numpy.array([measured.outputs[name] for name in fitted]).T
    if setup.estimated_states:
        base = theta.copy()

        def residuals(x0: Any) -> Any:
            base[p:] = x0
            return (predictor.predict(base) - target).ravel()

        theta[p:] = least_squares(residuals, theta[p:], method="trf").x
    with numpy.errstate(all="ignore"):
        predicted = predictor.predict(theta)
    qualities = tuple(quality(name, target[:, j], predicted[:, j]) for j, name in enumerate(fitted))
    ratios = [
        v.rms / f.rms if f.rms > 0 else float("inf") for v, f in zip(qualities, result.quality)
    ]
    ratio = max(ratios)
    white = all(q.whiteness is None or q.whiteness >= WHITE for q in qualities)
    return Validation(
        measured.source,
        qualities,
        ratio,
        bool(ratio <= RATIO and white),
        measured.t,
        tuple(tuple(map(float, target[:, j])) for j in range(len(fitted))),
        tuple(tuple(map(float, predicted[:, j])) for j in range(len(fitted))),
        tuple(output_unit(model, name) for name in fitted),
    )
