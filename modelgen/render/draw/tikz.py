"""A scene as a TikZ picture (plain TikZ, no library): the same shapes as the SVG, with the
labels in the write-up's LaTeX. ``tikz_document`` wraps it in a document pdflatex compiles."""

from __future__ import annotations

from modelgen.render.draw.scene import Circle, Path, Piece, Scene, Text
from modelgen.render.draw.svg import number
from modelgen.render.latex_escape import escape_text

LINE = 0.6  # pt for a line of width 1
FILLS = {"black": "black", "white": "white", "gray": "black!20"}


def tikz_picture(scene: Scene) -> str:
    lines = [r"\begin{tikzpicture}[x=1cm,y=1cm,line cap=round,line join=round]"]
    for shape in scene.shapes:
        if isinstance(shape, Path):
            points = " -- ".join(_xy(p) for p in shape.points)
            if shape.closed:
                points += " -- cycle"
            command = r"\filldraw" if shape.fill != "none" else r"\draw"
            lines.append(f"  {command}[{_style(shape.width, shape.fill, shape.dashed)}] {points};")
        elif isinstance(shape, Circle):
            command = r"\filldraw" if shape.fill != "none" else r"\draw"
            style = _style(shape.width, shape.fill, False)
            lines.append(
                f"  {command}[{style}] {_xy(shape.center)} circle[radius={number(shape.radius)}];"
            )
        else:
            lines.append(_node(shape))
    lines.append(r"\end{tikzpicture}")
    return "\n".join(lines) + "\n"


def tikz_document(scene: Scene) -> str:
    """A document of the picture alone, its page the picture's size: compile with pdflatex."""
    left, bottom, right, top = scene.bounds()
    size = f"paperwidth={number(right - left + 0.4)}cm,paperheight={number(top - bottom + 0.4)}cm"
    return (
        "\\documentclass{article}\n\\usepackage{amsmath}\n\\usepackage{tikz}\n"
        f"\\usepackage[{size},margin=0.2cm]{{geometry}}\n"
        "\\pagestyle{empty}\n\\begin{document}\n\\noindent\n"
        + tikz_picture(scene)
        + "\\end{document}\n"
    )


def _xy(point: tuple[float, float]) -> str:
    return f"({number(point[0])},{number(point[1])})"


def _style(width: float, fill: str, dashed: bool) -> str:
    style = [f"line width={number(width * LINE)}pt"]
    if fill != "none":
        style.append(f"fill={FILLS[fill]}")
    if dashed:
        style.append("dashed")
    return ",".join(style)


def _node(shape: Text) -> str:
    options = [f"anchor={shape.anchor}", "inner sep=1pt"]
    if shape.size < 0.9:
        options.append("font=\\footnotesize")
    if shape.gray:
        options.append("text=black!60")
    body = "".join(_piece(piece) for piece in shape.pieces)
    return f"  \\node[{','.join(options)}] at {_xy(shape.at)} {{{body}}};"


def _piece(piece: Piece) -> str:
    if piece.math:
        return f"${piece.latex}$"
    return escape_text(piece.text)
