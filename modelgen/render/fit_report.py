"""The report of ``modelgen fit`` as text sections and JSON: the estimates with standard errors
and 95 % intervals, what the data can identify (in words), the correlations, the fit quality,
and the validation on held-out data. Numbers are printed to ``DIGITS`` significant digits, so
the same run prints the same bytes.
"""

from __future__ import annotations

import math
from typing import Any

from modelgen.analysis.fit.estimate import FitResult
from modelgen.analysis.fit.quality import Quality
from modelgen.analysis.fit.validate import Validation
from modelgen.render.document import Lines, Section, Table

DIGITS = 6
WEAK = 0.5  # a relative standard error above this is "poorly determined"
PATHS = {
    "exact": "exact discretisation of the LTI state form (matrix exponential)",
    "ode": "the state form integrated by solve_ivp (LSODA)",
}
HOLDS = {"zoh": "inputs held between samples", "linear": "inputs linear between samples"}
# What a measured input is called, by its unit.
INPUT_WORDS = (("N", "force"), ("N*m", "torque"), ("V", "voltage"), ("A", "current"))


def number(value: float | None) -> str:
    if value is None or not math.isfinite(value):
        return "undecided"
    text = f"{value:.{DIGITS}g}"
    return "0" if text == "-0" else text


def _json_number(value: float | None) -> float | None:
    if value is None or not math.isfinite(value):
        return None
    return float(f"{value:.{DIGITS + 4}g}")


def listed(names: list[str]) -> str:
    if len(names) <= 1:
        return "".join(names)
    return f"{', '.join(names[:-1])} and {names[-1]}"


def identifiability_sentence(result: FitResult) -> str:
    """All identifiable, or which combinations are, what to fix and what to measure."""
    ident = result.identifiability
    names = list(result.setup.names)
    if ident.identifiable:
        if len(names) == 1:
            sentence = f"{names[0]} is identifiable from this data"
        else:
            every = "both" if len(names) == 2 else "all"
            sentence = f"{listed(names)} are {every} identifiable from this data"
        weak = [
            e.name
            for e in result.estimates
            if not e.initial_state
            and e.error is not None
            and (e.value == 0 or abs(e.error / e.value) > WEAK)
        ]
        if weak:
            sentence += (
                f", but {listed(weak)} {'is' if len(weak) == 1 else 'are'} poorly determined "
                f"(standard error above {WEAK * 100:.0f} % of the value): excite the system more, or "
                "measure longer"
            )
        return sentence
    remedy = f"fix {listed(list(ident.fixed))}"
    for name, unit in result.unexcited:
        word = _input_word(unit)
        remedy += f" or add a measured {word} {name}"
    if set(ident.undetermined) == set(ident.fixed):
        verb = "does" if len(ident.fixed) == 1 else "do"
        return (
            f"{listed(list(ident.fixed))} cannot be estimated from this data: the outputs "
            f"{verb} not depend on {'it' if len(ident.fixed) == 1 else 'them'}; {remedy}"
        )
    combos = [c.text() for c in ident.combinations]
    if combos:
        return f"only {listed(combos)} can be estimated from this data; {remedy}"
    return f"{listed(list(ident.undetermined))} cannot be told apart from this data; {remedy}"


def _input_word(unit: str) -> str:
    from modelgen.analysis.units.dimension import UnitError, parse_unit

    try:
        dimension = parse_unit(unit) if unit else None
    except UnitError:
        return "input"
    for text, word in INPUT_WORDS:
        if dimension is not None and parse_unit(text) == dimension:
            return word
    return "input"


def fit_sections(result: FitResult, validation: Validation | None = None) -> list[Section]:
    head = Lines(
        (
            f"data: {result.data}, {result.samples} samples",
            f"method: least squares on {PATHS[result.path]}; {HOLDS[result.hold]}",
            f"evaluations of the model: {result.evaluations}",
        )
    )
    rows = tuple(
        (
            e.name,
            number(e.value) if e.error is not None else "undecided",
            number(e.error),
            f"{number(e.low)} to {number(e.high)}" if e.low is not None else "undecided",
            e.unit,
        )
        for e in result.estimates
    )
    sections = [
        Section(
            f"Fit of {result.model}",
            (head, Table(("estimated", "value", "std. error", "95 % interval", "unit"), rows)),
        )
    ]
    ident = result.identifiability
    lines = [identifiability_sentence(result)]
    condition = ident.condition
    lines.append(
        f"condition number of the log-parameter Jacobian: "
        f"{number(condition) if math.isfinite(condition) else 'infinite'}"
    )
    blocks: list[Lines | Table] = [Lines(tuple(lines))]
    if result.combinations:
        blocks.append(
            Table(
                ("combination", "value", "95 % interval"),
                tuple(
                    (c.text, number(c.value), f"{number(c.low)} to {number(c.high)}")
                    for c in result.combinations
                ),
            )
        )
    sections.append(Section("Identifiability", tuple(blocks)))
    if result.correlation is not None and len(result.estimates) > 1:
        names = [e.name for e in result.estimates]
        table = Table(
            ("", *names),
            tuple(
                (name, *(f"{value:+.3f}" for value in row))
                for name, row in zip(names, result.correlation)
            ),
        )
        sections.append(Section("Correlation of the estimates", (table,)))
    sections.append(Section("Fit quality", (_quality_table(result.quality, result.units),)))
    if validation is not None:
        sections.append(
            Section(
                f"Validation on {validation.data}",
                (
                    _quality_table(validation.quality, validation.units),
                    Lines((f"verdict: {validation.verdict()}",)),
                ),
            )
        )
    if result.notes:
        sections.append(Section("Notes", (Lines(result.notes),)))
    return sections


def _quality_table(qualities: tuple[Quality, ...], units: tuple[str, ...]) -> Table:
    return Table(
        ("output", "samples", "RMS residual", "fit (NRMSE)", "R²", "white (Ljung-Box p)"),
        tuple(
            (
                q.output,
                str(q.samples),
                f"{number(q.rms)} {unit}".rstrip(),
                f"{q.fit_percent:.2f} %" if q.fit_percent is not None else "undecided",
                f"{q.r_squared:.6f}" if q.r_squared is not None else "undecided",
                f"{q.whiteness:.3g}" if q.whiteness is not None else "undecided",
            )
            for q, unit in zip(qualities, units)
        ),
    )


def fit_json(result: FitResult, validation: Validation | None = None) -> dict[str, Any]:
    ident = result.identifiability
    data: dict[str, Any] = {
        "model": result.model,
        "data": result.data,
        "samples": result.samples,
        "method": result.path,
        "hold": result.hold,
        "evaluations": result.evaluations,
        "estimates": [
            {
                "name": e.name,
                "unit": e.unit,
                "value": _json_number(e.value) if e.error is not None else None,
                "std_error": _json_number(e.error),
                "ci95": [_json_number(e.low), _json_number(e.high)] if e.low is not None else None,
                "initial_state": e.initial_state,
            }
            for e in result.estimates
        ],
        "identifiable": ident.identifiable,
        "identifiability": {
            "message": identifiability_sentence(result),
            "undetermined": list(ident.undetermined),
            "fix": list(ident.fixed),
            "combinations": [
                {
                    "combination": c.text,
                    "value": _json_number(c.value),
                    "ci95": [_json_number(c.low), _json_number(c.high)],
                }
                for c in result.combinations
            ],
            "condition_number": _json_number(ident.condition),
        },
        "correlation": None
        if result.correlation is None
        else {
            "names": [e.name for e in result.estimates],
            "matrix": [[_json_number(v) for v in row] for row in result.correlation],
        },
        "quality": [_quality_json(q, u) for q, u in zip(result.quality, result.units)],
        "notes": list(result.notes),
    }
    if validation is not None:
        data["validation"] = {
            "data": validation.data,
            "quality": [_quality_json(q, u) for q, u in zip(validation.quality, validation.units)],
            "rms_ratio": _json_number(validation.ratio),
            "passed": validation.passed,
            "verdict": validation.verdict(),
        }
    return data


def _quality_json(q: Quality, unit: str) -> dict[str, Any]:
    return {
        "output": q.output,
        "unit": unit,
        "samples": q.samples,
        "rms_residual": _json_number(q.rms),
        "fit_percent": _json_number(q.fit_percent),
        "r_squared": _json_number(q.r_squared),
        "ljung_box_p": _json_number(q.whiteness),
    }
