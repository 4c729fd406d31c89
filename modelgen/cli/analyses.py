"""Commands beyond the lecture: units, linearize, tf, analog (simulate is in
``cli.simulate_command``)."""

from __future__ import annotations

import os
from typing import TYPE_CHECKING, Annotated

import typer

from modelgen.cli.app import (
    EXIT_OK,
    EXIT_WRONG,
    TO_STANDARD_OUTPUT,
    Format,
    FormatOption,
    Many,
    OptionalSpecArgument,
    OutputOption,
    PlainOption,
    SetOption,
    SpecArgument,
    app,
    emit,
    file_flag,
    guarded,
    say,
    show_sections,
)
from modelgen.errors import Location, ModelgenError

if TYPE_CHECKING:
    from collections.abc import Sequence

    import sympy

    from modelgen.analysis.model import Model

ParamOption = Annotated[
    Many,
    typer.Option(
        "--param",
        "-p",
        metavar="NAME=VALUE",
        help="A number for a parameter (a spec's own 'value' is the default). Repeatable.",
    ),
]


def model_for(spec: str, settings: Many) -> Model:
    from modelgen.cli.flags import model_with_settings

    return model_with_settings(spec, settings or ())


def spec_values(model: Model, settings: Sequence[str]) -> dict[sympy.Basic, sympy.Expr]:
    """The spec's own 'value' of each parameter (the default of -p), except those --set puts."""
    import sympy

    put = {text.split("=", 1)[0].strip() for text in settings}
    return {
        parameter.symbol: sympy.Float(parameter.value)
        for parameter in model.spec.parameters
        if parameter.value is not None and parameter.name not in put
    }


def _json(data: object, output: str | None, flag: str = "--output") -> None:
    from modelgen.render.json_output import dumps

    emit(dumps(data), output, flag)


@app.command()
def units(
    spec: SpecArgument,
    settings: SetOption = None,
    fmt: FormatOption = Format.text,
    plain: PlainOption = False,
    output: OutputOption = None,
) -> None:
    """Check units: every term of every equation must have the same dimension (exit 1 if not)."""

    def action() -> int:
        from modelgen.analysis.units.consistency import check_units
        from modelgen.render.analyses import units_json, units_sections

        model = model_for(spec, settings)
        report = check_units(model)
        if fmt is Format.json:
            _json(units_json(report), output)
        else:
            show_sections(units_sections(model, report), plain, output)
        return EXIT_OK if report.consistent else EXIT_WRONG

    guarded(action)


@app.command()
def linearize(
    spec: SpecArgument,
    at: Annotated[
        Many,
        typer.Option(
            "--at",
            metavar="NAME=VALUE",
            help=(
                "The operating point: a state, rate or input (theta=pi, u=0); the rest are 0. "
                "Repeatable, or several split by commas."
            ),
        ),
    ] = None,
    equilibrium: Annotated[
        Many,
        typer.Option(
            "--equilibrium",
            metavar="NAME=VALUE",
            help=(
                "List the equilibria for these constant inputs (u=0), each with its linear model "
                "and stability. Repeatable."
            ),
        ),
    ] = None,
    equilibria: Annotated[
        bool, typer.Option("--equilibria", help=("List the equilibria with every input at 0."))
    ] = False,
    settings: SetOption = None,
    fmt: FormatOption = Format.text,
    plain: PlainOption = False,
    output: OutputOption = None,
) -> None:
    """Linearize a smooth model about an operating point, or list its equilibria."""

    def action() -> int:
        from modelgen.analysis import linearize as lin
        from modelgen.render import analyses as beyond

        model = model_for(spec, settings)
        if (equilibrium or equilibria) and model.classification.static:
            flag = "--equilibrium" if equilibrium else "--equilibria"
            raise ModelgenError(
                "the model is static (order 0): it has no state, so no equilibrium "
                "to list; its outputs follow from the inputs at every instant (linearize "
                "--at gives their slopes D)",
                Location(flag),
            )
        if equilibrium or equilibria:
            from modelgen.analysis.equilibria import equilibria_search
            from modelgen.render.equilibria import equilibria_json, equilibria_sections

            search = equilibria_search(model, equilibrium or [], "--equilibrium")
            given = ", ".join(equilibrium or []) or "every input 0"
            if fmt is Format.json:
                _json(equilibria_json(model, search), output)
                if search.note:
                    say(f"note: {search.note}")
            else:
                show_sections(equilibria_sections(model, search, given), plain, output)
            return EXIT_OK
        linear = lin.linearize(model, at or [], "--at")
        if fmt is Format.json:
            _json(beyond.linearization_json(model, linear), output)
        else:
            show_sections(beyond.linearization_sections(model, linear), plain, output)
        return EXIT_OK

    guarded(action)


@app.command()
def tf(
    spec: SpecArgument,
    inputs: Annotated[
        Many,
        typer.Option(
            "--input",
            "-i",
            metavar="NAME",
            help=("Only from this input or disturbance. Repeatable."),
        ),
    ] = None,
    outputs: Annotated[
        Many, typer.Option("--output", metavar="NAME", help=("Only to this output. Repeatable."))
    ] = None,
    params: ParamOption = None,
    settings: SetOption = None,
    symbolic: Annotated[
        bool,
        typer.Option(
            "--symbolic",
            help="Keep every parameter a symbol: ignore the spec's 'value's (-p still applies).",
        ),
    ] = False,
    fmt: FormatOption = Format.text,
    plain: PlainOption = False,
    output: Annotated[
        str | None,
        typer.Option(
            "--file",
            "-o",
            metavar="FILE",
            help=("Write to FILE (atomically) instead of standard output."),
            callback=file_flag(TO_STANDARD_OUTPUT),
        ),
    ] = None,
) -> None:
    """Transfer functions G(s) of an LTI model: lowest terms, poles, zeros, DC gain, ωn, ζ."""

    def action() -> int:
        from modelgen.analysis.substitute import settings_map
        from modelgen.analysis.transfer import UnknownChoice, transfer_functions

        # One BLAS thread for the numeric poles' eig (numpy loads later, if at all): for a few
        # hundred states OpenBLAS's threads only spin (a 200 x 200 eig takes 0.03 s of CPU on
        # one thread, over 1 s on a loaded machine's two). A variable already set is kept; this
        # process is the command's own, so the library's callers are not touched.
        os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
        from modelgen.render import analyses as beyond

        model = model_for(spec, settings)
        given = settings_map(model.spec, params or [], "--param") if params else {}
        values = given if symbolic else {**spec_values(model, settings or ()), **given}
        try:
            found = transfer_functions(model, inputs or [], outputs or [], values or None)
        except UnknownChoice as error:
            flag = f"--{error.what}"
            raise ModelgenError(
                f"unknown name '{error.name}'{error.hint}", Location.whole(flag)
            ) from None
        if fmt is Format.json:
            _json(beyond.transfer_json(model, found), output, "--file")
        else:
            show_sections(beyond.transfer_sections(model, found), plain, output, "--file")
        return EXIT_OK

    guarded(action)


@app.command()
def analog(
    spec: OptionalSpecArgument = None,
    to: Annotated[
        str | None,
        typer.Option(
            "--to",
            metavar="DOMAIN",
            help=("translational, rotational, electrical, fluid or thermal (Table 3)"),
        ),
    ] = None,
    table: Annotated[
        bool, typer.Option("--table", help="Print Table 3 in its five domains, and stop.")
    ] = False,
    output: OutputOption = None,
) -> None:
    """Write the analogous spec in another domain (Table 3: m↔J↔L↔I, b↔b_θ↔R, k↔k_θ↔1/C)."""

    def action() -> int:
        from modelgen.analysis.analogy.analogue import TargetError, same_structure
        from modelgen.analysis.analogy.analogue import analog as make
        from modelgen.analysis.analogy.table import DOMAINS
        from modelgen.api import build
        from modelgen.render.analyses import structure_lines, table_text
        from modelgen.spec.writer import spec_yaml

        if table:
            emit(table_text(), output)
            return EXIT_OK
        if spec is None or to is None:
            flag = "SPEC" if spec is None else "--to"
            raise ModelgenError(
                f"{flag} is missing: write 'modelgen analog SPEC --to DOMAIN', or "
                "'modelgen analog --table'",
                Location.whole(flag),
            )
        model = model_for(spec, [])
        if to not in DOMAINS:
            raise ModelgenError(
                f"--to must be one of {', '.join(DOMAINS)}, not '{to}'", Location.whole("--to")
            )
        try:
            found = make(model, to)
        except TargetError as error:
            raise ModelgenError(error.message, Location.whole("--to")) from None
        emit(spec_yaml(found.spec), output)
        if output:
            twin = build(output)
            same = same_structure(model, twin, found)
            emit(
                "".join(line + "\n" for line in structure_lines(model, twin, found, same, output)),
                None,
            )
            return EXIT_OK if same else EXIT_WRONG
        return EXIT_OK

    guarded(action)
