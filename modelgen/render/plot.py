"""A simulated response as a PNG or SVG plot, with reproducible bytes (``render.figure``)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

from modelgen.expr.printer import display_name
from modelgen.render.figure import written_figure


def plot_response(
    columns: Sequence[str],
    rows: Sequence[Sequence[float]],
    path: str,
    curves: Sequence[str],
    title: str,
    units: Mapping[str, str] | None = None,
) -> None:
    """Plot ``curves`` (column names) against t and write the figure to ``path``; ``units``
    (a column's unit, from the spec's declared units) label the legend and the y axis."""
    times = [row[0] for row in rows]
    with written_figure(path, (7, 4), "--plot") as figure:
        axes = figure.add_subplot()
        for name in curves:
            index = list(columns).index(name)
            axes.plot(times, [row[index] for row in rows], label=curve_label(name, units or {}))
        axes.set_xlabel("t [s]")
        axes.set_ylabel(y_label(curves, units or {}))
        axes.set_title(title)
        axes.grid(True, alpha=0.3)
        axes.legend(loc="best")


def curve_label(name: str, units: Mapping[str, str]) -> str:
    """x2 [m/s]: the curve's name and its unit when known."""
    unit = units.get(name)
    return f"{display_name(name)} [{unit}]" if unit else display_name(name)


def y_label(curves: Sequence[str], units: Mapping[str, str]) -> str:
    """The y axis: the curve itself when alone (y [m]), the shared unit of several ([m]), or
    a pointer to the legend when their units differ or are not all known."""
    if len(curves) == 1:
        return curve_label(curves[0], units)
    found = {units.get(name) for name in curves}
    if len(found) == 1 and None not in found:
        return f"{', '.join(map(display_name, curves))} [{found.pop()}]"
    return "value (units in the legend)"
