"""The plot of a fit: for each fitted output, measured and predicted against t, and the residual
beneath it (measured - predicted); a validation adds its own pair of panels. Reproducible bytes
as ``render.plot`` writes them."""

from __future__ import annotations

import io
import os
from collections.abc import Sequence

from modelgen.errors import Location, ModelgenError
from modelgen.expr.printer import display_name
from modelgen.files import write_output
from modelgen.render.plot import plot_format


def plot_fit(
    path: str,
    title: str,
    outputs: Sequence[str],
    units: Sequence[str],
    panels: Sequence[
        tuple[str, Sequence[float], Sequence[Sequence[float]], Sequence[Sequence[float]]]
    ],
) -> None:
    """``panels``: (label, times, measured per output, predicted per output) for the fit data
    and, when given, the validation data."""
    extension = plot_format(path)
    if not extension:
        raise ModelgenError(
            f"a plot is written as a .png or .svg file, not '{os.path.basename(path)}'",
            Location(path),
        )
    try:
        import matplotlib
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure
    except ImportError:
        raise ModelgenError(
            "plotting needs matplotlib: install modelgen[sim] (pip install 'modelgen[sim]')"
        ) from None
    pairs = [(label, times, m, p, j) for label, times, m, p in panels for j in range(len(outputs))]
    with matplotlib.rc_context({"svg.hashsalt": "modelgen", "svg.fonttype": "path"}):
        figure = Figure(figsize=(7, 3.2 * len(pairs)), dpi=100)
        FigureCanvasAgg(figure)
        grid = figure.add_gridspec(2 * len(pairs), 1, height_ratios=[3, 1] * len(pairs))
        for k, (label, times, measured, predicted, j) in enumerate(pairs):
            name = display_name(outputs[j])
            unit = f" [{units[j]}]" if units[j] else ""
            top = figure.add_subplot(grid[2 * k])
            top.plot(times, measured[j], ".", markersize=2, color="0.45", label="measured")
            top.plot(times, predicted[j], "-", linewidth=1.4, color="C0", label="predicted")
            top.set_ylabel(f"{name}{unit}")
            top.set_title(f"{title}: {label}" if label else title)
            top.grid(True, alpha=0.3)
            top.legend(loc="best")
            top.tick_params(labelbottom=False)
            bottom = figure.add_subplot(grid[2 * k + 1], sharex=top)
            residual = [a - b for a, b in zip(measured[j], predicted[j])]
            bottom.plot(times, residual, ".", markersize=2, color="C3")
            bottom.axhline(0.0, color="0.3", linewidth=0.8)
            bottom.set_ylabel(f"residual{unit}")
            bottom.set_xlabel("t [s]")
            bottom.grid(True, alpha=0.3)
        figure.tight_layout()
        buffer = io.BytesIO()
        metadata = {"Date": None, "Creator": None} if extension == "svg" else {"Software": None}
        figure.savefig(buffer, format=extension, metadata=metadata)
    write_output(path, buffer.getvalue(), "--plot")
