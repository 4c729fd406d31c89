"""Estimate parameters (and initial states) by nonlinear least squares on the measured outputs.

scipy's ``least_squares`` (trust-region reflective, with bounds) moves ln p for a positive
parameter (so that the guess may be decades off) and p itself otherwise. Each output's residual
is divided by the spread of its measurement while fitting, then by its own residual RMS for the
covariance, so outputs in different units weigh alike. At the optimum the Jacobian is taken
again by central differences; the covariance is (J'J)^-1, the 95 % intervals use Student's t
with N - p degrees of freedom.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any

import sympy

from modelgen.analysis.fit.data import DataError, Measured
from modelgen.analysis.fit.identifiability import Identifiability, analyse
from modelgen.analysis.fit.notes import absent, far_moves, output_unit, start_notes, unexcited
from modelgen.analysis.fit.predictor import Hold, Predictor, Start, require_fit
from modelgen.analysis.fit.quality import Quality, quality, student_quantile
from modelgen.analysis.fit.setup import Unknowns, unknowns
from modelgen.analysis.fit.uncertainty import CombinationEstimate, Estimate, uncertainty
from modelgen.analysis.model import Model
from modelgen.errors import Location, ModelgenError

STEP = {"exact": 1e-5, "ode": 1e-4}  # central-difference step at the optimum (in ln p)


@dataclass(frozen=True)
class FitResult:
    model: str
    data: str
    path: str  # "exact" (ZOH/FOH discretisation) or "ode"
    hold: Hold
    estimates: tuple[Estimate, ...]
    correlation: tuple[tuple[float, ...], ...] | None
    identifiability: Identifiability
    combinations: tuple[CombinationEstimate, ...]
    quality: tuple[Quality, ...]
    samples: int
    evaluations: int
    notes: tuple[str, ...]
    times: tuple[float, ...]
    measured: tuple[tuple[float, ...], ...]  # per output
    predicted: tuple[tuple[float, ...], ...]
    units: tuple[str, ...]  # of each fitted output
    theta: tuple[float, ...]
    unexcited: tuple[tuple[str, str], ...] = ()  # inputs zero (or absent) throughout: (name, unit)
    setup: Unknowns = field(repr=False, compare=False, default=None)  # type: ignore[assignment]


def fit(
    model: Model,
    measured: Measured,
    estimate: Sequence[str] | None = None,
    bounds: Mapping[str, tuple[float, float]] | None = None,
    guesses: Mapping[str, float] | None = None,
    params: Mapping[sympy.Basic, sympy.Expr] | None = None,
    initial: Mapping[sympy.Symbol, float] | None = None,
    estimate_initial: bool = False,
    hold: Hold = "zoh",
) -> FitResult:
    """Fit ``estimate`` (default: every parameter without a value) to ``measured``."""
    numpy, _ = require_fit()
    from scipy.optimize import least_squares

    setup = unknowns(
        model, estimate, bounds or {}, guesses or {}, params, initial or {}, estimate_initial
    )
    fitted = [name for name in model.state_space.outputs if name in measured.outputs]
    predictor = predictor_for(model, measured, setup, fitted, hold)
    count, samples = len(setup.names), len(measured.t)
    residual_count = samples * len(fitted)
    if residual_count <= count or samples < 3:
        raise DataError(
            f"too few samples: {samples} samples of {len(fitted)} output(s) cannot determine "
            f"{count} quantities; measure at least {max(3, count // len(fitted) + 1)} samples",
            Location(measured.source),
        )
    target = numpy.array([measured.outputs[name] for name in fitted]).T
    spread = numpy.array([_spread(target[:, j]) for j in range(len(fitted))])
    start, scales = _start(predictor, setup, spread, numpy)
    log = numpy.array(setup.logarithmic)

    def theta_of(z: Any) -> Any:
        return numpy.where(log, numpy.exp(numpy.clip(z, -700.0, 700.0)), z)

    def residuals(z: Any, scale: Any) -> Any:
        with numpy.errstate(all="ignore"):
            r = ((predictor.predict(theta_of(z)) - target) / scale).ravel()
        return numpy.where(numpy.isfinite(r), r, 1e150)

    z0 = numpy.where(log, numpy.log(numpy.where(log, start, 1.0)), start)
    unguessed = [
        i
        for i, parameter in enumerate(setup.parameters)
        if parameter.value is None and parameter.name not in (guesses or {})
    ]
    low = numpy.array([_z(lo, lg) for (lo, _), lg in zip(setup.bounds, setup.logarithmic)])
    high = numpy.array([_z(hi, lg) for (_, hi), lg in zip(setup.bounds, setup.logarithmic)])
    with numpy.errstate(invalid="ignore"):
        inner = numpy.where(numpy.isfinite(low), low + 1e-9 * (1 + abs(low)), low)
        outer = numpy.where(numpy.isfinite(high), high - 1e-9 * (1 + abs(high)), high)
    z0 = numpy.clip(z0, inner, outer)
    path = "exact" if predictor.lti else "ode"

    def search(start: Any) -> Any:
        return least_squares(
            residuals,
            start,
            bounds=(low, high),
            method="trf",
            x_scale=scales,
            ftol=1e-12,
            xtol=1e-12,
            gtol=1e-12,
            max_nfev=100 * (count + 1),
            diff_step=1e-7 if path == "exact" else 1e-5,
            args=(spread,),
        )

    solution = search(z0)
    evaluations = int(solution.nfev)
    if unguessed and _poor(solution.fun, len(fitted), numpy):
        # A poor fit from a guess of 1: start again from the best decade of each unguessed
        # parameter, and keep the better of the two.
        scanned = _scan(lambda z: residuals(z, spread), z0, unguessed, inner, outer, numpy)
        second = search(scanned)
        evaluations += int(second.nfev) + 13 * len(unguessed)
        if second.cost < solution.cost:
            solution = second
    theta = theta_of(solution.x)
    with numpy.errstate(all="ignore"):
        predicted = predictor.predict(theta)
    if not numpy.all(numpy.isfinite(predicted)):
        raise ModelgenError(
            "the fit diverged: the response is not finite at the estimates; give guesses or bounds",
            Location(measured.source),
        )
    dof = residual_count - count
    # Each output's noise level from its own residual, with its share of the lost freedoms.
    noise = numpy.sqrt(numpy.sum((predicted - target) ** 2, axis=0) / (dof / len(fitted)))
    noise = numpy.where(noise > 0, noise, spread * 1e-12)
    jac = _jacobian(residuals, solution.x, noise, STEP[path], scales, numpy)
    scaled = jac * numpy.where(log, 1.0, scales)
    ident = analyse(scaled, setup.names, setup.logarithmic, path)
    t_value = student_quantile(0.975, dof)
    estimates, correlation, combos = uncertainty(setup, theta, jac, ident, t_value, numpy)
    qualities = tuple(quality(name, target[:, j], predicted[:, j]) for j, name in enumerate(fitted))
    return FitResult(
        model.spec.name,
        measured.source,
        path,
        hold,
        estimates,
        correlation,
        ident,
        combos,
        qualities,
        samples,
        evaluations,
        (
            *absent(model, measured),
            *start_notes(model, setup, predictor),
            *far_moves(setup, start, theta),
        ),
        measured.t,
        tuple(tuple(map(float, target[:, j])) for j in range(len(fitted))),
        tuple(tuple(map(float, predicted[:, j])) for j in range(len(fitted))),
        tuple(output_unit(model, name) for name in fitted),
        tuple(map(float, theta)),
        unexcited(model, measured),
        setup,
    )


def predictor_for(
    model: Model, measured: Measured, setup: Unknowns, fitted: Sequence[str], hold: Hold
) -> Predictor:
    import numpy

    form = model.state_space
    names = [*(s.name for s in form.inputs), *(s.name for s in form.disturbances)]
    zeros = (0.0,) * len(measured.t)
    w = numpy.array([measured.signals.get(name, zeros) for name in names], dtype=float).T
    w = w.reshape(len(measured.t), len(names))
    rows = [form.outputs.index(name) for name in fitted]
    first = numpy.array([measured.outputs[name][0] for name in fitted])
    start = Start(setup.given_states, {i: k for k, i in enumerate(setup.estimated_states)}, ())
    predictor = Predictor(
        model,
        [p.symbol for p in setup.parameters],
        setup.values,
        numpy.array(measured.t),
        w,
        rows,
        first,
        start,
        hold,
    )
    guess = numpy.array([g if g is not None else 0.0 for g in setup.guesses])
    readable = predictor.measured_states(guess, [*setup.estimated_states, *setup.other_states])
    predictor.start = Start(
        start.given,
        start.estimated,
        tuple(i for i in readable if i in setup.other_states),
    )
    predictor.readable_estimated = tuple(i for i in readable if i in setup.estimated_states)
    return predictor


def _start(predictor: Predictor, setup: Unknowns, spread: Any, numpy: Any) -> tuple[Any, Any]:
    """The first guess of every estimated quantity and its scale (1 for ln p): an estimated
    initial state starts where the first sample puts it (0 when the outputs do not fix it)."""
    p = len(setup.parameters)
    guess = numpy.array([g if g is not None else 0.0 for g in setup.guesses], dtype=float)
    scales = numpy.ones(len(guess))
    if setup.estimated_states:
        read = Start(setup.given_states, {}, predictor.readable_estimated)
        saved, predictor.start = predictor.start, read
        x0 = predictor.initial(guess)
        predictor.start = saved
        c = numpy.atleast_2d(numpy.asarray(predictor.c_of(list(guess[:p])), dtype=float))
        for k, i in enumerate(setup.estimated_states):
            guess[p + k] = x0[i]
            gain = float(numpy.abs(c[:, i]).max()) if c.size else 0.0
            size = float(spread.max()) / gain if gain > 0 else float(spread.max())
            scales[p + k] = max(abs(x0[i]), size, 1e-300)
    return guess, scales


def _scan(cost: Any, z0: Any, indices: Sequence[int], low: Any, high: Any, numpy: Any) -> Any:
    """A first guess for the parameters with none: each in turn over the decades 1e-6 to 1e6
    (the others held), the best kept, so that the local search starts in the right decade."""
    z = z0.copy()
    best = float(numpy.sum(cost(z) ** 2))
    for i in indices:
        for exponent in range(-6, 7):
            trial = z.copy()
            trial[i] = numpy.clip(exponent * numpy.log(10.0), low[i], high[i])
            value = float(numpy.sum(cost(trial) ** 2))
            if value < best:
                best, z = value, trial
    return z


def _poor(residual: Any, outputs: int, numpy: Any) -> bool:
    """A fit that leaves more than 10 % of some output's spread (NRMSE fit below 90 %)."""
    per_output = residual.reshape(-1, outputs)
    return bool(numpy.any(numpy.sqrt(numpy.mean(per_output**2, axis=0)) > 0.1))


def _spread(column: Any) -> float:
    import numpy

    spread = float(numpy.std(column))
    return spread if spread > 0 else max(float(numpy.abs(column).max()), 1.0)


def _z(bound: float, logarithmic: bool) -> float:
    import math

    if not logarithmic:
        return bound
    return math.log(bound) if bound > 0 else -math.inf


def _jacobian(residuals: Any, z: Any, noise: Any, step: float, scales: Any, numpy: Any) -> Any:
    """d residual / d z by central differences, the residuals divided by each output's noise."""
    columns = []
    for i in range(len(z)):
        h = step * scales[i]
        up, down = z.copy(), z.copy()
        up[i] += h
        down[i] -= h
        columns.append((residuals(up, noise) - residuals(down, noise)) / (2 * h))
    return numpy.array(columns).T
