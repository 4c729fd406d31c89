"""A simulated response as a PNG or SVG plot (matplotlib, without pyplot's global state).

The files are made reproducible: no creation date or software version in their metadata, and a
fixed salt for SVG element ids, so the same run writes the same bytes.
"""

from __future__ import annotations

import io
import os
import tempfile
from collections.abc import Sequence

from modelgen.errors import Location, ModelgenError
from modelgen.expr.printer import display_name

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
) -> None:
    """Plot ``curves`` (column names) against t and write the figure to ``path``."""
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
            axes.plot(times, [row[index] for row in rows], label=display_name(name))
        axes.set_xlabel("t [s]")
        axes.set_title(title)
        axes.grid(True, alpha=0.3)
        axes.legend(loc="best")
        figure.tight_layout()
        buffer = io.BytesIO()
        metadata = {"Date": None, "Creator": None} if extension == "svg" else {"Software": None}
        figure.savefig(buffer, format=extension, metadata=metadata)
    write_bytes(path, buffer.getvalue())


def write_bytes(path: str, data: bytes) -> None:
    """Write through a temporary file and a rename (never a half-written plot)."""
    folder = os.path.dirname(os.path.abspath(path))
    handle, temporary = tempfile.mkstemp(prefix=".modelgen-", dir=folder)
    try:
        with os.fdopen(handle, "wb") as stream:
            stream.write(data)
        # mkstemp makes the file private; a plot is an ordinary file (umask applies).
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(temporary, 0o666 & ~umask)
        os.replace(temporary, path)
    except BaseException:
        if os.path.exists(temporary):
            os.unlink(temporary)
        raise
