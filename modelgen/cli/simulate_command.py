"""`modelgen simulate`: the response computed numerically (solve_ivp), as CSV or a plot."""

from __future__ import annotations

import os
import sys
from typing import Annotated

import typer

from modelgen.cli.analyses import ParamOption, model_for
from modelgen.cli.app import (
    EXIT_OK,
    EXIT_WRONG,
    TO_STANDARD_OUTPUT,
    Many,
    SetOption,
    SpecArgument,
    app,
    emit,
    file_flag,
    guarded,
    say,
)
from modelgen.errors import Location, ModelgenError


@app.command()
def simulate(
    spec: SpecArgument,
    params: ParamOption = None,
    inputs: Annotated[
        Many,
        typer.Option(
            "--input",
            "-i",
            metavar="NAME=SIGNAL",
            help=(
                "step, step(A, t0), impulse(area, t0), sine(A, w, phase), constant(c), a number, "
                "or an expression of t; unset signals are 0. Repeatable."
            ),
        ),
    ] = None,
    initial: Annotated[
        Many,
        typer.Option(
            "--ic",
            metavar="NAME=VALUE",
            help=("An initial condition (q=0.1, q'=0); the rest are 0. Repeatable."),
        ),
    ] = None,
    t_end: Annotated[float, typer.Option("--t", help="End time, in seconds.")] = 10.0,
    samples: Annotated[int, typer.Option("--samples", help="Number of samples.")] = 501,
    method: Annotated[
        str, typer.Option("--method", help=("solve_ivp method: LSODA, RK45, DOP853, Radau, BDF."))
    ] = "LSODA",
    csv: Annotated[
        str | None,
        typer.Option(
            "--csv",
            metavar="FILE",
            help=("Write the samples as CSV (default: standard output)."),
            callback=file_flag(TO_STANDARD_OUTPUT),
        ),
    ] = None,
    plot: Annotated[
        str | None,
        typer.Option(
            "--plot",
            metavar="FILE",
            help=("Plot the outputs (or the states) to a .png or .svg file."),
            callback=file_flag("for no plot"),
        ),
    ] = None,
    settings: SetOption = None,
) -> None:
    """Simulate the response numerically (needs numpy, scipy, matplotlib: the sim extra)."""

    def action() -> int:
        from modelgen.analysis.simulate.response import require_sim
        from modelgen.cli.flags import simulate_flags
        from modelgen.files import check_writable
        from modelgen.render.figure import plot_format
        from modelgen.render.plot import plot_response

        if plot and not plot_format(plot):
            name = os.path.basename(plot)
            raise ModelgenError(
                f"--plot writes .png or .svg files, not '{name}'", Location.whole("--plot")
            )
        for path, flag in ((csv, "--csv"), (plot, "--plot")):
            if path:
                check_writable(path, flag, [spec])
        from modelgen.analysis.simulate.guard import SimulationStopped
        from modelgen.analysis.simulate.response import Simulation

        require_sim()
        model = model_for(spec, settings)
        stopped = None
        with _progress() as report:
            try:
                result = simulate_flags(
                    model, params or [], inputs or [], initial or [], t_end, samples, method, report
                )
            except SimulationStopped as error:
                # The samples up to where the run left the model's domain, then why (exit 1).
                stopped = error
                result = Simulation(error.columns, error.rows)
        if csv or not plot:
            emit(result.csv(), csv, "--csv")
        if plot:
            form = model.state_space
            curves = result.columns[1 + len(form.states) :] or result.columns[1:]
            title = f"{model.spec.name}: {', '.join(inputs or []) or 'free response'}"
            from modelgen.analysis.units.consistency import quantity_units

            units = quantity_units(model)
            plot_response(result.columns, result.rows, plot, curves, title, units)
        for note in result.notes:
            sys.stderr.write(f"note: {note}\n")
        if stopped is not None:
            say(stopped.render())
            return EXIT_WRONG
        return EXIT_OK

    guarded(action)


class _progress:
    """A rich progress bar on a terminal's standard error; nothing when it is not a terminal."""

    def __enter__(self):
        self.bar = None
        if sys.stderr is not None and sys.stderr.isatty():
            from rich.progress import Progress

            self.bar = Progress(transient=True)
            self.bar.start()
            self.task = self.bar.add_task("simulating", total=1.0)
        return self.update if self.bar else None

    def update(self, fraction: float) -> None:
        assert self.bar is not None
        self.bar.update(self.task, completed=fraction)

    def __exit__(self, *exc: object) -> None:
        if self.bar is not None:
            self.bar.stop()
