"""What a fit estimates and from where it starts: the free parameters (with bounds and guesses),
the initial states (given, read off the first sample, or estimated), the outputs measured.

Parameters with a ``value:`` are known and fixed at it unless they are named to be estimated; a
time-varying parameter given by an expression of t (m(t) = m0*(1 + a*t)) is fitted through its
constants (m0, a), never itself.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import sympy

from modelgen.analysis.model import Model
from modelgen.analysis.substitute import parameter_values
from modelgen.errors import Location, ModelgenError, did_you_mean
from modelgen.spec.model import Parameter


class ChoiceError(ModelgenError):
    """A choice of what to estimate that cannot be used; ``about`` says which choice: the
    estimated parameters ("estimate"), a bound ("bound") or a guess ("guess")."""

    def __init__(self, message: str, about: str, location: Location) -> None:
        super().__init__(message, location)
        self.about = about


@dataclass(frozen=True)
class Unknowns:
    parameters: tuple[Parameter, ...]  # estimated, in the order asked
    names: tuple[str, ...]  # the parameters, then the estimated initial states: "q(0)"
    units: tuple[str, ...]
    logarithmic: tuple[bool, ...]  # fitted in ln p (a positive parameter)
    bounds: tuple[tuple[float, float], ...]
    guesses: tuple[float | None, ...]  # None: an initial state, started from the first sample
    values: Mapping[sympy.Basic, sympy.Expr]  # every known parameter's number
    given_states: Mapping[int, float]
    estimated_states: tuple[int, ...]
    other_states: tuple[int, ...]  # neither given nor estimated: the first sample, or 0
    notes: tuple[str, ...]


def unknowns(
    model: Model,
    estimate: Sequence[str] | None,
    bounds: Mapping[str, tuple[float, float]],
    guesses: Mapping[str, float],
    params: Mapping[sympy.Basic, sympy.Expr] | None,
    initial: Mapping[sympy.Symbol, float],
    estimate_initial: bool,
) -> Unknowns:
    spec = model.spec
    where = Location(spec.file)
    by_name = {p.name: p for p in spec.parameters}
    fittable = [p.name for p in spec.parameters if p.definition is None and not p.time_varying]
    if estimate is None:
        valued = set(params or {})
        chosen = [
            p
            for p in spec.parameters
            if p.value is None and p.symbol not in valued and p.name in fittable
        ]
        chosen = [p for p in chosen if _used(model, p) or _in_definitions(spec.parameters, p)]
        if not chosen and not estimate_initial:
            raise ChoiceError(
                "every parameter has a value: name the parameters to estimate", "estimate", where
            )
    else:
        chosen = []
        for name in estimate:
            parameter = by_name.get(name)
            if parameter is None:
                raise ChoiceError(
                    f"'{name}' is not a parameter of {spec.name}{did_you_mean(name, list(by_name))}",
                    "estimate",
                    where,
                )
            if name not in fittable:
                why = (
                    "varies with time; estimate the constants of its definition"
                    if parameter.time_varying
                    else "is defined by other parameters; estimate those"
                )
                raise ChoiceError(f"'{name}' {why}", "estimate", where)
            if parameter in chosen:
                raise ChoiceError(f"'{name}' is named twice among the estimated", "estimate", where)
            chosen.append(parameter)
    clash = [p.name for p in chosen if p.symbol in (params or {})]
    if clash:
        raise ChoiceError(f"'{clash[0]}' is given a value and also estimated", "estimate", where)
    chosen_names = {p.name for p in chosen}
    for about, given_for in (("bound", set(bounds)), ("guess", set(guesses))):
        for name in sorted(given_for):
            if name not in chosen_names:
                raise ChoiceError(f"'{name}' has a {about} but is not estimated", about, where)
    free = {p.symbol for p in chosen}
    values = {k: v for k, v in parameter_values(spec, params).items() if k not in free}
    for parameter in spec.parameters:
        if parameter.time_varying and parameter.definition is not None:
            values[parameter.symbol] = parameter.definition.subs(values)
    names: list[str] = []
    units: list[str] = []
    logs: list[bool] = []
    limits: list[tuple[float, float]] = []
    starts: list[float | None] = []
    for parameter in chosen:
        low, high = bounds.get(parameter.name, (0.0 if parameter.positive else -math.inf, math.inf))
        if parameter.positive and low < 0:
            raise ChoiceError(
                f"the lower bound of '{parameter.name}' is negative, but it is a positive "
                "parameter",
                "bound",
                where,
            )
        guess = guesses.get(parameter.name, parameter.value)
        if guess is None:
            guess = _inside(low, high)
        if not low <= guess <= high or (parameter.positive and guess <= 0):
            raise ChoiceError(
                f"the guess {guess:g} of '{parameter.name}' is outside its bounds "
                f"{low:g} to {high:g}",
                "guess",
                where,
            )
        names.append(parameter.name)
        units.append(parameter.unit)
        logs.append(parameter.positive)
        limits.append((low, high))
        starts.append(float(guess))
    states = model.state_space.states
    given = {i: float(initial[s.meaning]) for i, s in enumerate(states) if s.meaning in initial}
    estimated = tuple(i for i in range(len(states)) if estimate_initial and i not in given)
    for i in estimated:
        names.append(f"{states[i].meaning.name}(0)")
        units.append(_state_unit(model, i))
        logs.append(False)
        limits.append((-math.inf, math.inf))
        starts.append(None)
    others = tuple(i for i in range(len(states)) if i not in given and i not in estimated)
    return Unknowns(
        tuple(chosen),
        tuple(names),
        tuple(units),
        tuple(logs),
        tuple(limits),
        tuple(starts),
        values,
        given,
        estimated,
        others,
        (),
    )


def _used(model: Model, parameter: Parameter) -> bool:
    form = model.state_space
    return any(sympy.Add(e).has(parameter.symbol) for e in (*form.f, *form.h))


def _in_definitions(parameters: Sequence[Parameter], parameter: Parameter) -> bool:
    return any(p.definition is not None and p.definition.has(parameter.symbol) for p in parameters)


def _inside(low: float, high: float) -> float:
    """A first guess within the bounds: 1, or their (geometric) middle when 1 is outside."""
    if low <= 1.0 <= high and not (low == 1.0 or high == 1.0):
        return 1.0
    if math.isinf(high):
        return low * 2 if low > 0 else low + 1
    if math.isinf(low):
        return high - 1
    if low > 0:
        return math.sqrt(low * high)
    return (low + high) / 2


def _state_unit(model: Model, index: int) -> str:
    meaning = model.state_space.states[index].meaning.name
    base = meaning.rstrip("'")
    order = len(meaning) - len(base)
    unit = next((c.unit for c in model.spec.coordinates if c.name == base), "")
    if not unit or not order:
        return unit
    return f"{unit}/s" if order == 1 else f"{unit}/s^{order}"
