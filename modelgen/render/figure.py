"""A matplotlib figure written as PNG or SVG with reproducible bytes (without pyplot's global
state): no creation date or software version in the metadata, and a fixed salt for SVG element
ids, so the same run writes the same bytes. matplotlib loads only when a figure is drawn."""

from __future__ import annotations

import io
import os
from collections.abc import Iterator
from contextlib import contextmanager
from typing import TYPE_CHECKING

from modelgen.errors import Location, ModelgenError
from modelgen.files import write_output

if TYPE_CHECKING:
    from matplotlib.figure import Figure

FORMATS = ("png", "svg")


def plot_format(path: str) -> str:
    """The figure format a path asks for (png, svg), or "" when it is neither."""
    extension = os.path.splitext(path)[1].lower().lstrip(".")
    return extension if extension in FORMATS else ""


@contextmanager
def written_figure(path: str, size: tuple[float, float], flag: str) -> Iterator[Figure]:
    """A figure of ``size`` inches to draw on; on leaving the block it is laid out and written
    to ``path`` through the one safe write (``flag`` names the option in its errors)."""
    extension = plot_format(path)
    if not extension:
        raise ModelgenError(
            f"a plot is written as a .png or .svg file, not '{os.path.basename(path)}'",
            Location.whole(flag),
        )
    try:
        import matplotlib
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure
    except ImportError:
        raise ModelgenError(
            "plotting needs matplotlib: install modelgen[sim] (pip install 'modelgen[sim]')"
        ) from None
    with matplotlib.rc_context({"svg.hashsalt": "modelgen", "svg.fonttype": "path"}):
        figure = Figure(figsize=size, dpi=100)
        FigureCanvasAgg(figure)
        yield figure
        figure.tight_layout()
        buffer = io.BytesIO()
        metadata = {"Date": None, "Creator": None} if extension == "svg" else {"Software": None}
        figure.savefig(buffer, format=extension, metadata=metadata)
    write_output(path, buffer.getvalue(), flag)
