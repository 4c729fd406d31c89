"""A simulated response as a PNG or SVG plot (matplotlib, without pyplot's global state).

The files are made reproducible: no creation date or software version in their metadata, and a
fixed salt for SVG element ids, so the same run writes the same bytes.
"""

from __future__ import annotations

import io
import os
from collections.abc import Mapping, Sequence

from modelgen.errors import Location, ModelgenError
from modelgen.expr.printer import display_name
from modelgen.files import write_output

FORMATS = ("png", "svg")


def plot_format(path: str) -> str:
    """The figure format a path asks for (png, svg), or "" when it is neither."""
    extension = os.path.splitext(path)[1].lower().lstrip(".")
    return extension if extension in FORMATS else ""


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
    times = [row[0] for row in rows]
    with matplotlib.rc_context({"svg.hashsalt": "modelgen", "svg.fonttype": "path"}):
        figure = Figure(figsize=(7, 4), dpi=100)
        FigureCanvasAgg(figure)
        axes = figure.add_subplot()
        for name in curves:
            index = list(columns).index(name)
            axes.plot(times, [row[index] for row in rows], label=curve_label(name, units or {}))
        axes.set_xlabel("t [s]")
        axes.set_ylabel(y_label(curves, units or {}))
        axes.set_title(title)
        axes.grid(True, alpha=0.3)
        axes.legend(loc="best")
        figure.tight_layout()
        buffer = io.BytesIO()
        metadata = {"Date": None, "Creator": None} if extension == "svg" else {"Software": None}
        figure.savefig(buffer, format=extension, metadata=metadata)
    write_output(path, buffer.getvalue(), "--plot")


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
