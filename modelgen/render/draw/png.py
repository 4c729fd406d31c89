"""A scene as a PNG, through matplotlib (the sim extra), with the labels in its mathtext and
no date or version in the file, so the same spec writes the same bytes."""

from __future__ import annotations

import io

from modelgen.errors import Location, ModelgenError
from modelgen.render.draw.scene import FONT, Circle, Path, Scene

DPI = 100
CM = 1 / 2.54  # inches per drawing unit
FILLS = {"none": "none", "black": "black", "white": "white", "gray": "#cccccc"}
_HA = {"west": "left", "east": "right"}
_VA = {"north": "top", "south": "bottom"}


def png_bytes(scene: Scene, flag: str = "--output") -> bytes:
    try:
        import matplotlib
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure
        from matplotlib.patches import Circle as CirclePatch
        from matplotlib.patches import Polygon
    except ImportError:
        raise ModelgenError(
            "a PNG drawing needs matplotlib: install modelgen[sim] "
            "(pip install 'modelgen[sim]'), or write .svg or .tex",
            Location.whole(flag),
        ) from None
    left, bottom, right, top = scene.bounds()
    with matplotlib.rc_context({"mathtext.fontset": "dejavuserif", "font.family": "DejaVu Serif"}):
        figure = Figure(figsize=((right - left) * CM * 1.6, (top - bottom) * CM * 1.6), dpi=DPI)
        FigureCanvasAgg(figure)
        axes = figure.add_axes((0, 0, 1, 1))
        axes.set_xlim(left, right)
        axes.set_ylim(bottom, top)
        axes.set_aspect("equal")
        axes.axis("off")
        points_per_unit = 72 * CM * 1.6
        for shape in scene.shapes:
            if isinstance(shape, Path):
                axes.add_patch(
                    Polygon(
                        list(shape.points),
                        closed=shape.closed,
                        fill=shape.fill != "none",
                        facecolor=FILLS[shape.fill],
                        edgecolor="black",
                        linewidth=shape.width * 0.9,
                        linestyle="--" if shape.dashed else "-",
                        joinstyle="round",
                        capstyle="round",
                    )
                )
            elif isinstance(shape, Circle):
                axes.add_patch(
                    CirclePatch(
                        shape.center,
                        shape.radius,
                        fill=shape.fill != "none",
                        facecolor=FILLS[shape.fill],
                        edgecolor="black",
                        linewidth=shape.width * 0.9,
                    )
                )
            else:
                text = "".join(
                    f"${p.latex}$" if p.math else p.text.replace("$", r"\$") for p in shape.pieces
                )
                horizontal = next((v for k, v in _HA.items() if k in shape.anchor), "center")
                vertical = next((v for k, v in _VA.items() if k in shape.anchor), "center")
                axes.text(
                    shape.at[0],
                    shape.at[1],
                    text,
                    ha=horizontal,
                    va=vertical,
                    fontsize=FONT * shape.size * points_per_unit * 0.8,
                    color="#555555" if shape.gray else "black",
                )
        buffer = io.BytesIO()
        figure.savefig(buffer, format="png", metadata={"Software": None})
    return buffer.getvalue()
