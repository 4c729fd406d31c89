"""Numerical response of a model (optional extra ``modelgen[sim]``: numpy, scipy, matplotlib).

The right-hand side is lambdified from modelgen's own state form f(x, u, d, t) and outputs h,
with numbers put in for the parameters; no user text reaches lambdify. The run is cut into a
fixed number of pieces (and at each step or impulse), so that a progress callback can report
and the samples are the same on every run. A step in a signal whose derivative enters f, or an
impulse in a signal that enters f, becomes a jump of the states (x(t+) = x(t-) + area ∂f/∂w).
"""

from __future__ import annotations

import warnings
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from itertools import pairwise
from typing import Any

import sympy

from modelgen.analysis.model import Model
from modelgen.analysis.simulate.guard import (
    UNDEFINED,
    SimulationStopped,
    Stopped,
    domain_reason,
    guarded,
    numeric,
    refuse_undefined,
)
from modelgen.analysis.simulate.signals import InputSignal
from modelgen.analysis.substitute import parameter_values, unvalued
from modelgen.errors import Location, ModelgenError
from modelgen.expr import symbols
from modelgen.expr.printer import to_display
from modelgen.spec.model import Spec

PIECES = 20
MAX_SAMPLES = 1_000_000
METHODS = ("LSODA", "RK45", "DOP853", "Radau", "BDF")


def require_sim() -> tuple[Any, Any]:
    try:
        import numpy
        from scipy import integrate
    except ImportError:
        raise ModelgenError(
            "simulation needs numpy and scipy: install modelgen[sim] (pip install 'modelgen[sim]')"
        ) from None
    return numpy, integrate


@dataclass(frozen=True)
class Simulation:
    columns: tuple[str, ...]  # t, the states by meaning (q, q'), the outputs
    rows: tuple[tuple[float, ...], ...]
    notes: tuple[str, ...] = ()

    def column(self, name: str) -> list[float]:
        index = self.columns.index(name)
        return [row[index] for row in self.rows]

    def csv(self) -> str:
        lines = [",".join(self.columns)]
        lines += [",".join(f"{value:.12g}" for value in row) for row in self.rows]
        return "\n".join(lines) + "\n"


class MissingValues(ModelgenError):
    """Parameters the run needs that have no number (``names``)."""

    def __init__(self, names: Sequence[str], location: Location | None) -> None:
        super().__init__(f"no value for {', '.join(names)}: give each parameter a number", location)
        self.names = tuple(names)


class InitialValueError(ModelgenError):
    """An initial condition that is not a number once the parameters have theirs."""

    def __init__(self, name: str) -> None:
        super().__init__(f"the initial value of {name} must be a number")
        self.name = name


def run_problem(t_end: float, samples: int, method: str) -> tuple[str, str] | None:
    """Which of a run's end time ("t_end"), sample count ("samples") or method ("method")
    cannot be used, and why; None when all can."""
    # Below a picosecond the solver's steps underflow and it never finishes (--t 1e-200).
    if not (t_end >= 1e-12 and t_end < 1e12):
        return "t_end", f"the end time must be from 1e-12 s to below 1e12 s, not {t_end}"
    if not 2 <= samples <= MAX_SAMPLES:
        return "samples", f"the number of samples must be from 2 to {MAX_SAMPLES}"
    if method not in METHODS:
        return "method", f"unknown method '{method}'; use one of {', '.join(METHODS)}"
    return None


def run_values(
    spec: Spec, params: Mapping[sympy.Basic, sympy.Expr] | None
) -> dict[sympy.Basic, sympy.Expr]:
    """The parameters' numbers for a run: ``params`` over the spec's values, and each
    time-varying parameter's definition in them."""
    values = parameter_values(spec, params)
    for parameter in spec.parameters:
        if parameter.time_varying and parameter.definition is not None:
            values.setdefault(parameter.symbol, parameter.definition.subs(values))
    return values


def valued_equations(
    model: Model, values: Mapping[sympy.Basic, sympy.Expr]
) -> tuple[list[sympy.Expr], list[sympy.Expr]]:
    """f and h with the parameters' numbers in; MissingValues when some have none."""
    spec, form = model.spec, model.state_space
    where = Location(spec.file)
    # A number put in for a time-varying parameter leaves Derivative(1.0, t): doit makes it 0.
    f = [_valued(e, values) for e in form.f]
    h = [_valued(e, values) for e in form.h]
    missing = unvalued(spec, values, [*form.f, *form.h])
    if missing:
        raise MissingValues(missing, where)
    known = {state.symbol for state in form.states} | {*form.inputs, *form.disturbances}
    stray = set().union(*(e.free_symbols for e in (*f, *h))) - known - {symbols.t}
    if stray:
        raise ModelgenError(
            f"cannot simulate: {', '.join(sorted(map(str, stray)))} has no value", where
        )
    return f, h


def _valued(expr: sympy.Expr, values: Mapping[sympy.Basic, sympy.Expr]) -> sympy.Expr:
    done = expr.subs(values)
    return done.doit() if done.has(sympy.Derivative) else done


def simulate(
    model: Model,
    params: Mapping[sympy.Basic, sympy.Expr] | None = None,
    inputs: Mapping[str, InputSignal] | None = None,
    initial: Mapping[sympy.Symbol, sympy.Expr] | None = None,
    t_end: float = 10.0,
    samples: int = 501,
    method: str = "LSODA",
    progress: Callable[[float], None] | None = None,
) -> Simulation:
    """The response from ``initial`` (state meaning -> value; the rest 0) to ``inputs`` (by
    name; the rest 0), with ``params`` over the spec's values (``settings_map``,
    ``parse_inputs`` and ``parse_assignments`` read them from NAME=VALUE texts)."""
    numpy, integrate = require_sim()
    spec, form = model.spec, model.state_space
    where = Location(spec.file)
    problem = run_problem(t_end, samples, method)
    if problem is not None:
        raise ModelgenError(problem[1])
    values = run_values(spec, params)
    f, h = valued_equations(model, values)
    f, h = [numeric(e) for e in f], [numeric(e) for e in h]
    zeros = [p.name for p in spec.parameters if p.symbol in values and values[p.symbol].is_zero]
    refuse_undefined(f, h, [s.name for s in form.states], list(form.outputs), zeros)
    x = [state.symbol for state in form.states]
    w = [*form.inputs, *form.disturbances]
    signals = dict(inputs or {})
    start = dict(initial or {})
    x0 = []
    for state in form.states:
        value = start.get(state.meaning, sympy.S.Zero).subs(values)
        if not value.is_number:
            raise InitialValueError(state.meaning.name)
        x0.append(float(value))
    notes: list[str] = []
    jumps = _jumps(f, x, w, signals, notes)
    meanings = {state.symbol: state.meaning for state in form.states}
    describe = domain_reason(f, x, w, meanings)
    rhs = guarded(sympy.lambdify([symbols.t, x, w], f, modules="numpy", dummify=True), describe)
    slopes = sympy.Matrix(f).jacobian(x).applyfunc(numeric) if x else sympy.Matrix()
    # The Jacobian only helps the stiff methods; where it is undefined they go without it.
    jac = (
        None
        if not x or slopes.has(*UNDEFINED) or method not in ("LSODA", "Radau", "BDF")
        else sympy.lambdify([symbols.t, x, w], slopes, modules="numpy", dummify=True)
    )
    out = guarded(sympy.lambdify([symbols.t, x, w], h, modules="numpy", dummify=True), describe)
    times = numpy.linspace(0.0, t_end, samples)
    breaks = sorted(
        {
            0.0,
            t_end,
            *(t_end * k / PIECES for k in range(1, PIECES)),
            *(sig.start for sig in signals.values() if 0 < sig.start < t_end),
        }
    )
    state = numpy.array(x0, dtype=float)
    rows: list[tuple[float, ...]] = []
    columns = ("t", *(s.meaning.name for s in form.states))
    columns += tuple(n if n not in columns else f"{n}_output" for n in form.outputs)
    # numpy's warnings would print lambdify's generated source; the guard says what happened.
    with warnings.catch_warnings(), numpy.errstate(all="ignore"):
        warnings.simplefilter("ignore")
        for index, (left, right) in enumerate(pairwise(breaks)):
            state = state + sum((jump for at, jump in jumps if at == left), numpy.zeros(len(x)))
            drive = _drive(w, signals, left)
            last = index == len(breaks) - 2
            inside = times[(times >= left) & ((times <= right) if last else (times < right))]
            if not x:  # a static model: its outputs are evaluated, nothing is integrated
                rows += [(float(at), *map(float, out(at, state, drive(at)))) for at in inside]
                continue

            def solve(
                end: float, wanted: Any, drive: Any = drive, left: float = left, start: Any = state
            ) -> Any:
                return integrate.solve_ivp(
                    lambda t, y: rhs(t, y, drive(t)),
                    (left, end),
                    start,
                    method=method,
                    t_eval=wanted,
                    rtol=1e-10,
                    atol=1e-12,
                    jac=None if jac is None else (lambda t, y: jac(t, y, drive(t))),
                )

            # The piece's end is evaluated too: it is where the next piece starts.
            ends = inside[-1] < right if len(inside) else True
            try:
                solution = solve(right, numpy.append(inside, right) if ends else inside)
            except Stopped as stop:
                rows += _until(stop, solve, inside, out, drive, left)
                raise SimulationStopped(
                    stop.reason, columns, tuple(rows), stop.where or where
                ) from None
            if not solution.success:
                raise ModelgenError(
                    f"the solver stopped near t = {left:g}: {solution.message}", where
                )
            rows += _rows(solution, len(inside), out, drive)
            state = solution.y[:, -1]
            if progress is not None:
                progress(right / t_end)
    return Simulation(columns, tuple(rows), tuple(notes))


def _rows(solution: Any, count: int, out: Any, drive: Any) -> list[tuple[float, ...]]:
    rows = []
    for k, t in enumerate(solution.t[:count]):
        point = solution.y[:, k]
        rows.append((float(t), *map(float, point), *(float(v) for v in out(t, point, drive(t)))))
    return rows


def _until(
    stop: Stopped, solve: Callable[..., Any], inside: Any, out: Any, drive: Any, left: float
) -> list[tuple[float, ...]]:
    """The samples of a piece before the run stopped at ``stop.t``, solved again up to there
    (a method's trial step can pass its end and stop it again: each retry ends sooner)."""
    end = stop.t
    for _ in range(10):
        wanted = inside[inside < end]
        if not len(wanted) or end <= left:
            return []
        try:
            return _rows(solve(end, wanted), len(wanted), out, drive)
        except Stopped as again:
            end = left + (min(again.t, end) - left) * 0.9
    return []


def _drive(
    w: Sequence[sympy.Symbol], signals: Mapping[str, InputSignal], left: float
) -> Callable[[float], list[float]]:
    """The value of every signal symbol (u, and u' where it enters) on one piece."""
    exprs = []
    for symbol in w:
        name, order = symbols.split_derivative(symbol)
        signal = signals.get(name)
        if signal is None:
            exprs.append(sympy.S.Zero)
            continue
        piece = signal.value(left >= signal.start)
        exprs.append(sympy.diff(piece, symbols.t, order) if order else piece)
    function = sympy.lambdify([symbols.t], exprs, modules="math")

    def value(t: float) -> list[float]:
        try:
            return function(t)
        except (OverflowError, ValueError, ZeroDivisionError):
            for symbol, expr in zip(w, exprs):
                try:
                    float(sympy.lambdify([symbols.t], expr, modules="math")(t))
                except (OverflowError, ValueError, ZeroDivisionError):
                    name = symbols.split_derivative(symbol)[0]
                    raise Stopped(
                        t,
                        f"the input {to_display(symbol)} has no finite value at t = {t:.6g}",
                        signals[name].where,
                    ) from None
            raise

    return value


def _jumps(
    f: Sequence[sympy.Expr],
    x: Sequence[sympy.Symbol],
    w: Sequence[sympy.Symbol],
    signals: Mapping[str, InputSignal],
    notes: list[str],
) -> list[tuple[float, Any]]:
    """State jumps at steps (where the signal's derivative enters f) and impulses."""
    import numpy

    result = []
    present = set().union(*(e.free_symbols for e in f)) if f else set()
    for name, signal in signals.items():
        jump = signal.jump() if signal.kind == "step" else 0.0
        for order in (0, 1, 2):
            symbol = symbols.signal(name, order)
            if symbol not in present:
                continue
            # An impulse enters through w itself; a step's jump through w'.
            area = (signal.area if order == 0 else 0.0) + (jump if order == 1 else 0.0)
            if (signal.kind == "impulse" and order >= 1) or (signal.kind == "step" and order == 2):
                raise ModelgenError(
                    f"{symbol.name} enters the state equations, so a "
                    f"{signal.kind} in {name} would need a derivative of an "
                    "impulse; use a smooth signal (sine or an expression)",
                    signal.where,
                )
            if not area:
                continue
            gain = [sympy.diff(e, symbol) for e in f]
            if any(g.free_symbols for g in gain):
                raise ModelgenError(
                    f"{symbol.name} enters the state equations nonlinearly; "
                    f"a {signal.kind} in {name} has no defined response",
                    signal.where,
                )
            result.append((signal.start, numpy.array([float(g) * area for g in gain])))
            notes.append(
                f"the {signal.kind} in {name} at t = {signal.start:g} makes the states jump"
            )
    return result
