"""The fit command: estimate a spec's parameters from measured data (needs the sim extra)."""

from __future__ import annotations

import os
from typing import Annotated

import typer

from modelgen.cli.app import (
    EXIT_OK,
    EXIT_WRONG,
    Format,
    FormatOption,
    Many,
    OutputOption,
    PlainOption,
    SetOption,
    SpecArgument,
    app,
    emit,
    file_flag,
    guarded,
    show_sections,
)
from modelgen.errors import Location, ModelgenError

NameValues = Annotated[Many, typer.Option(metavar="NAME=VALUE")]


@app.command()
def fit(
    spec: SpecArgument,
    data: Annotated[str, typer.Argument(metavar="DATA.csv", help="The measured response.")],
    estimate: Annotated[
        str | None,
        typer.Option(
            "--estimate",
            metavar="m,b,k",
            help="The parameters to estimate (default: every parameter without a value).",
        ),
    ] = None,
    bound: Annotated[
        Many, typer.Option("--bound", metavar="NAME=LOW:HIGH", help="Bounds (b=0:10). Repeatable.")
    ] = None,
    guess: Annotated[
        Many,
        typer.Option(
            "--guess", metavar="NAME=VALUE", help="A first guess (default: the spec's value)."
        ),
    ] = None,
    params: Annotated[
        Many,
        typer.Option(
            "--param", "-p", metavar="NAME=VALUE", help="A known parameter's number. Repeatable."
        ),
    ] = None,
    initial: Annotated[
        Many,
        typer.Option(
            "--ic",
            metavar="NAME=VALUE",
            help="A known initial state (q=0.1); the others from the first sample, or 0.",
        ),
    ] = None,
    estimate_ic: Annotated[
        bool, typer.Option("--estimate-ic", help="Estimate the initial states not given by --ic.")
    ] = False,
    column: Annotated[
        Many,
        typer.Option(
            "--column",
            metavar="NAME=COLUMN",
            help="The data column of a signal, output or t (y=position, t=time). Repeatable.",
        ),
    ] = None,
    hold: Annotated[
        str,
        typer.Option(
            "--hold", metavar="zoh|linear", help="Inputs between samples: held or interpolated."
        ),
    ] = "zoh",
    validate: Annotated[
        str | None,
        typer.Option(
            "--validate",
            metavar="OTHER.csv",
            help="Held-out data to predict.",
            callback=file_flag("for no validation"),
        ),
    ] = None,
    plot: Annotated[
        str | None,
        typer.Option(
            "--plot",
            metavar="FIG.png",
            help="Measured vs predicted, and residuals.",
            callback=file_flag("for no plot"),
        ),
    ] = None,
    write_values: Annotated[
        str | None,
        typer.Option(
            "--write-values",
            metavar="OUT.yaml",
            help="Write the spec with the estimated values.",
            callback=file_flag("to write no spec"),
        ),
    ] = None,
    settings: SetOption = None,
    fmt: FormatOption = Format.text,
    plain: PlainOption = False,
    output: OutputOption = None,
) -> None:
    """Estimate parameters from measured data (exit 1 if not identifiable or not validated)."""

    def action() -> int:
        from modelgen.analysis.fit.predictor import HOLDS, require_fit
        from modelgen.render.figure import plot_format

        if hold not in HOLDS:
            raise ModelgenError(f"--hold is zoh or linear, not '{hold}'", Location.whole("--hold"))
        if plot and not plot_format(plot):
            name = os.path.basename(plot)
            raise ModelgenError(
                f"--plot writes .png or .svg files, not '{name}'", Location.whole("--plot")
            )
        inputs = [p for p in (spec, data, validate) if p]
        for flag, path in (
            ("--write-values", write_values),
            ("--plot", plot),
            ("--output", output),
        ):
            if path:
                _refuse_inputs(path, inputs, flag)
        require_fit()
        return _run(
            spec,
            data,
            estimate,
            bound or [],
            guess or [],
            params or [],
            initial or [],
            estimate_ic,
            column or [],
            hold,
            validate,
            plot,
            write_values,
            settings or [],
            fmt,
            plain,
            output,
        )

    guarded(action)


def _run(
    spec: str,
    data: str,
    estimate: str | None,
    bound: list[str],
    guess: list[str],
    params: list[str],
    initial: list[str],
    estimate_ic: bool,
    column: list[str],
    hold: str,
    validate: str | None,
    plot: str | None,
    write_values: str | None,
    settings: list[str],
    fmt: Format,
    plain: bool,
    output: str | None,
) -> int:
    from modelgen.analysis.fit.data import read_measured, read_text
    from modelgen.analysis.fit.estimate import fit
    from modelgen.analysis.fit.validate import validate as validate_fit
    from modelgen.analysis.substitute import settings_map
    from modelgen.cli import flags
    from modelgen.render.fit_report import fit_json, fit_sections

    model = flags.model_with_settings(spec, settings)
    form = model.state_space
    columns = flags.pairs(column, "--column", "NAME=COLUMN (y=position)")
    known = {"t", *(s.name for s in (*form.inputs, *form.disturbances)), *form.outputs}
    for name in columns:
        if name not in known:
            raise ModelgenError(
                f"'{name}' is not t, a signal or an output of {model.spec.name} "
                f"(choose from {', '.join(sorted(known))})",
                Location.whole("--column"),
            )
    signals = [s.name for s in (*form.inputs, *form.disturbances)]
    optional = [s.name for s in form.disturbances]

    def measured(path: str):
        return read_measured(
            path, read_text(path), "t", signals, list(form.outputs), columns, optional
        )

    from modelgen.analysis.fit.setup import ChoiceError

    try:
        result = fit(
            model,
            measured(data),
            flags.names_list(estimate, "--estimate"),
            flags.bounds_map(bound),
            flags.guesses_map(guess),
            settings_map(model.spec, params, "--param"),
            flags.initial_map(model, initial),
            estimate_ic,
            hold,  # type: ignore[arg-type]
        )
    except ChoiceError as error:
        # Said in the words of the flag that made the choice.
        flag = f"--{error.about}"
        raise ModelgenError(error.message, Location.whole(flag)) from None
    checked = validate_fit(model, result, measured(validate)) if validate else None
    if fmt is Format.json:
        from modelgen.render.json_output import dumps

        emit(dumps(fit_json(result, checked)), output)
    else:
        show_sections(fit_sections(result, checked), plain, output)
    if plot:
        from modelgen.render.fit_plot import plot_fit

        panels = [("estimation data", result.times, result.measured, result.predicted)]
        if checked is not None:
            panels.append(("validation data", checked.times, checked.measured, checked.predicted))
        outputs = [q.output for q in result.quality]
        plot_fit(plot, model.spec.name, outputs, result.units, panels)
    if write_values:
        from modelgen.analysis.fit.values import with_values

        if not result.identifiability.identifiable:
            raise ModelgenError(
                "--write-values: the estimates are not unique (see Identifiability); nothing "
                "written",
                Location.whole("--write-values"),
            )
        with open(spec, encoding="utf-8") as stream:
            text = stream.read()
        # The known numbers of the fit (-p) too, so that the written spec reproduces it.
        given = settings_map(model.spec, params, "--param")
        values = {
            p.name: float(given[p.symbol])
            for p in model.spec.parameters
            if p.symbol in given and given[p.symbol].is_number
        }
        values.update({e.name: e.value for e in result.estimates if not e.initial_state})
        written = with_values(text, spec, values)
        _write(write_values, written)
    passed = result.identifiability.identifiable and (checked is None or checked.passed)
    return EXIT_OK if passed else EXIT_WRONG


def _write(path: str, text: str) -> None:
    """Through modelgen's one safe write (never onto an input, symlinks and modes kept)."""
    from modelgen.files import write_output

    write_output(path, text, "--write-values")


def _refuse_inputs(path: str, inputs: list[str], flag: str) -> None:
    """No output may be written onto an input of the run (the spec, the data)."""
    for source in inputs:
        try:
            same = os.path.exists(path) and os.path.samefile(path, source)
        except OSError:
            same = False
        if same:
            raise ModelgenError(
                f"{flag} would overwrite the input '{source}'; give another file",
                Location.whole(flag),
            )
