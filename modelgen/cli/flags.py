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
    from modelgen.analysis.substitute import apply_settings, settings_map
    from modelgen.laws import derive
    from modelgen.spec.load import load_spec

    derivation = derive(load_spec(path))
    mapping = settings_map(derivation.spec, settings, "--set") if settings else {}
    return analyse(apply_settings(derivation, mapping))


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
            message = f"--t must be a positive end time, not {t_end}"
        elif which == "samples":
            message = "--samples " + message.removeprefix("the number of samples ")
        raise ModelgenError(message, Location(_RUN_FLAGS[which]))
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
    except InitialValueError as error:
        raise ModelgenError(
            f"--ic {error.name}: the value must be a number", Location("--ic")
        ) from None
