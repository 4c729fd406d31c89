"""What the report says beside the numbers: how the initial states were found, the inputs that
stayed zero (what to measure), searches that ran far, and the unit of each output."""

from __future__ import annotations

from typing import Any

import sympy

from modelgen.analysis.fit.data import Measured
from modelgen.analysis.fit.predictor import Predictor
from modelgen.analysis.fit.setup import Unknowns
from modelgen.analysis.model import Model
from modelgen.errors import ModelgenError


def unexcited(model: Model, measured: Measured) -> tuple[tuple[str, str], ...]:
    spec = model.spec
    units = {q.name: q.unit for q in (*spec.inputs, *spec.disturbances)}
    quiet = []
    for symbol in model.state_space.inputs:
        column = measured.signals.get(symbol.name)
        if column is None or not any(column):
            quiet.append((symbol.name, units.get(symbol.name, "")))
    return tuple(quiet)


def start_notes(model: Model, setup: Unknowns, predictor: Predictor) -> tuple[str, ...]:
    states = model.state_space.states
    unread = [i for i in setup.other_states if i not in predictor.start.from_sample]
    notes = []
    read = [states[i].meaning.name for i in predictor.start.from_sample]
    if read:
        notes.append(
            f"initial {', '.join(read)} from the first sample, noise included (give it or "
            "estimate it when the noise matters)"
        )
    if unread:
        names = ", ".join(states[i].meaning.name for i in unread)
        notes.append(f"initial {names} = 0: the outputs do not measure it (give it or estimate it)")
    return tuple(notes)


def far_moves(setup: Unknowns, start: Any, theta: Any) -> tuple[str, ...]:
    """A note for each parameter the search took more than six decades from where it began:
    often a flat end of a local minimum (a stiffness run to rigid), rarely the answer."""
    import math

    notes = []
    for i, parameter in enumerate(setup.parameters):
        if start[i] > 0 and theta[i] > 0 and abs(math.log10(theta[i] / start[i])) > 6:
            notes.append(
                f"the search took {parameter.name} from {start[i]:.3g} to {theta[i]:.3g}; if "
                "that is implausible, give a guess near the expected value"
            )
    return tuple(notes)


def output_unit(model: Model, name: str) -> str:
    """The unit of an output from the units the spec declares ("" when it has none)."""
    from modelgen.analysis.units.consistency import declared_dimensions, dimension_lookup
    from modelgen.analysis.units.dimension_of import DimensionConflict, Dimensions

    expr = dict(model.derivation.outputs).get(name)
    try:
        lookup = dimension_lookup(model, declared_dimensions(model.spec))
        dimension = Dimensions(lookup).of(sympy.Add(expr)) if expr is not None else None
    except (ModelgenError, DimensionConflict):
        return ""
    if dimension is None:
        return ""
    text = str(dimension)
    return text.split(" (")[0] if not dimension.dimensionless else ""


def absent(model: Model, measured: Measured) -> tuple[str, ...]:
    """A note for the disturbances the data has no column for: taken as 0."""
    names = [s.name for s in model.state_space.disturbances if s.name not in measured.signals]
    if not names:
        return ()
    verb = "is" if len(names) == 1 else "are"
    return (f"{', '.join(names)} {verb} not in the data: taken as 0 throughout",)
