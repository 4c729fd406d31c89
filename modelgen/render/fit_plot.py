"""The plot of a fit: for each fitted output, measured and predicted against t, and the residual
beneath it (measured - predicted); a validation adds its own pair of panels. Reproducible bytes
as ``render.figure`` writes them."""

from __future__ import annotations

from collections.abc import Sequence

from modelgen.expr.printer import display_name
from modelgen.render.figure import written_figure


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
    pairs = [(label, times, m, p, j) for label, times, m, p in panels for j in range(len(outputs))]
    with written_figure(path, (7, 3.2 * len(pairs)), "--plot") as figure:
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
