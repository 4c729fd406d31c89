"""NAME=VALUE flags into the typed mappings the core takes, before the core is called; the
errors of a flag name the flag (the core's name quantities: the end time, a parameter)."""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import TYPE_CHECKING

from modelgen.errors import Location, ModelgenError

if TYPE_CHECKING:
    from modelgen.analysis.model import Model
    from modelgen.analysis.simulate.response import Simulation

_RUN_FLAGS = {"t_end": "--t", "samples": "--samples", "method": "--method"}


def model_with_settings(path: str, settings: Sequence[str]) -> Model:
    """The model of the spec at ``path`` with each ``--set NAME=VALUE`` put in first."""
    from modelgen.analysis.model import analyse
    from modelgen.analysis.substitute import ValueTooLarge, apply_settings, settings_map
    from modelgen.laws import derive
    from modelgen.spec.load import load_spec

    derivation = derive(load_spec(path))
    mapping = settings_map(derivation.spec, settings, "--set") if settings else {}
    try:
        return analyse(apply_settings(derivation, mapping))
    except ValueTooLarge as error:
        raise ModelgenError(error.message, Location.whole("--set")) from None


def simulate_flags(
    model: Model,
    params: Sequence[str] = (),
    inputs: Sequence[str] = (),
    initial: Sequence[str] = (),
    t_end: float = 10.0,
    samples: int = 501,
    method: str = "LSODA",
    progress: Callable[[float], None] | None = None,
) -> Simulation:
    """``modelgen simulate``: -p, -i and --ic read into mappings, --t, --samples and --method
    checked, then the run; a core error about one of them is said in the flag's words."""
    from modelgen.analysis.point import parse_assignments
    from modelgen.analysis.simulate.guard import UndefinedValues
    from modelgen.analysis.simulate.response import (
        InitialValueError,
        MissingValues,
        run_problem,
        run_values,
        simulate,
        valued_equations,
    )
    from modelgen.analysis.simulate.signals import parse_inputs
    from modelgen.analysis.substitute import settings_map

    problem = run_problem(t_end, samples, method)
    if problem is not None:
        which, message = problem
        if which == "t_end":
            message = f"--t must be a positive end time (1e-12 s to below 1e12 s), not {t_end}"
        elif which == "samples":
            message = "--samples " + message.removeprefix("the number of samples ")
        raise ModelgenError(message, Location.whole(_RUN_FLAGS[which]))
    spec = model.spec
    given = settings_map(spec, params, "--param")
    values = run_values(spec, given)
    try:
        # Every parameter needs a number before the other flags are read.
        valued_equations(model, values)
        signals = parse_inputs(spec, inputs, values, "--input")
        meanings = [state.meaning for state in model.state_space.states]
        start = parse_assignments(model, initial, "--ic", allowed=meanings)
        return simulate(model, given, signals, start, t_end, samples, method, progress)
    except MissingValues as error:
        names = error.names
        raise ModelgenError(
            f"no value for {', '.join(names)}: give each with --param (e.g. --param {names[0]}=1)",
            error.location,
        ) from None
    except UndefinedValues as error:
        raise ModelgenError(error.message, Location.whole("--param")) from None
    except InitialValueError as error:
        raise ModelgenError(
            f"the value of {error.name} must be a number", Location.whole("--ic")
        ) from None


def names_list(text: str | None, flag: str) -> list[str] | None:
    """``--estimate m,b,k`` -> ["m", "b", "k"]; None when the flag is not given."""
    if text is None:
        return None
    names = [name.strip() for name in text.split(",")]
    if not all(names):
        raise ModelgenError(
            f"{flag} takes names separated by commas (m,b,k), not '{text}'", Location.whole(flag)
        )
    return names


def pairs(texts: Sequence[str], flag: str, example: str) -> dict[str, str]:
    """NAME=TEXT flags into a mapping; a flag without '=' or given twice is an error."""
    result: dict[str, str] = {}
    for text in texts:
        name, sign, value = text.partition("=")
        name, value = name.strip(), value.strip()
        if not sign or not name or not value:
            raise ModelgenError(f"{flag} takes {example}, not '{text}'", Location.whole(flag))
        if name in result:
            raise ModelgenError(f"{flag} gives '{name}' twice", Location.whole(flag))
        result[name] = value
    return result


def flag_number(text: str, flag: str, what: str) -> float:
    import math

    try:
        value = float(text)
    except ValueError:
        raise ModelgenError(f"{what} '{text}' is not a number", Location.whole(flag)) from None
    if math.isnan(value):
        raise ModelgenError(f"{what} must be a number, not NaN", Location.whole(flag))
    return value


def bounds_map(texts: Sequence[str]) -> dict[str, tuple[float, float]]:
    """``--bound b=0:10`` (either side may be left out: ``b=:10``, ``b=0:``)."""
    import math

    result = {}
    for name, text in pairs(texts, "--bound", "NAME=LOW:HIGH (b=0:10)").items():
        low_text, colon, high_text = text.partition(":")
        if not colon:
            raise ModelgenError(
                f"--bound takes NAME=LOW:HIGH (b=0:10), not '{name}={text}'",
                Location.whole("--bound"),
            )
        low = flag_number(low_text, "--bound", "the lower bound") if low_text.strip() else -math.inf
        high = (
            flag_number(high_text, "--bound", "the upper bound") if high_text.strip() else math.inf
        )
        if not low < high:
            raise ModelgenError(
                f"the lower bound of {name} must be below the upper", Location.whole("--bound")
            )
        result[name] = (low, high)
    return result


def guesses_map(texts: Sequence[str]) -> dict[str, float]:
    import math
    import sys

    result = {}
    for name, text in pairs(texts, "--guess", "NAME=VALUE (m=1.5)").items():
        value = flag_number(text, "--guess", f"the guess of {name}")
        # inf, or a subnormal whose reciprocal overflows (1/m in A): the search cannot start.
        if not math.isfinite(value) or 0 < abs(value) < sys.float_info.min:
            raise ModelgenError(
                f"--guess: the guess of {name} must be a number of about 1e-308 to 1e308 "
                f"(or 0), not '{text}'",
                Location("--guess"),
            )
        result[name] = value
    return result


def initial_map(model: Model, texts: Sequence[str]) -> dict[object, float]:
    """``--ic q=0.1`` by state meaning; each value must be a number."""
    from modelgen.analysis.point import parse_assignments

    meanings = [state.meaning for state in model.state_space.states]
    start = parse_assignments(model, texts, "--ic", allowed=meanings)
    result: dict[object, float] = {}
    for symbol, value in start.items():
        if not value.is_number or not value.is_real:
            raise ModelgenError(f"the value of {symbol} must be a number", Location.whole("--ic"))
        result[symbol] = float(value)
    return result
