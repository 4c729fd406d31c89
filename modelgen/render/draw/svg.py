"""A scene as SVG text: deterministic (numbers to two decimals, no ids, no dates), Greek as
Unicode and subscripts as smaller, lowered text, so the same spec writes the same bytes."""

from __future__ import annotations

import re
from collections.abc import Callable
from xml.sax.saxutils import escape

from modelgen.render.draw.scene import FONT, Circle, Path, Piece, Scene, Text

SCALE = 40.0  # pixels per drawing unit
STROKE = 1.3  # pixels for a line of width 1
FILLS = {"none": "none", "black": "#000", "white": "#fff", "gray": "#ccc"}
_ANCHOR = {"west": "start", "east": "end"}
# A name's head and its subscript (x_s, θ1, R_12): the subscript is set smaller and lower.
_SUBSCRIPT = re.compile(r"([^\W\d_]+)(?:_([^\W_]+)|(\d+))?")


def number(value: float) -> str:
    text = f"{value:.2f}".rstrip("0").rstrip(".")
    return "0" if text in ("-0", "") else text


def svg_text(scene: Scene, title: str = "") -> str:
    left, bottom, right, top = scene.bounds()
    width, height = (right - left) * SCALE, (top - bottom) * SCALE

    def xy(point: tuple[float, float]) -> str:
        return f"{number((point[0] - left) * SCALE)},{number((top - point[1]) * SCALE)}"

    lines = [
        '<svg xmlns="http://www.w3.org/2000/svg" '
        f'width="{number(width)}" height="{number(height)}" '
        f'viewBox="0 0 {number(width)} {number(height)}">',
        f"<title>{escape(title)}</title>",
        f'<rect width="{number(width)}" height="{number(height)}" fill="#fff"/>',
        '<g fill="none" stroke="#000" stroke-linecap="round" stroke-linejoin="round" '
        f'font-family="DejaVu Serif, Times New Roman, serif" font-size="{number(FONT * SCALE)}">',
    ]
    for shape in scene.shapes:
        if isinstance(shape, Path):
            points = " ".join(xy(p) for p in shape.points)
            tag = "polygon" if shape.closed else "polyline"
            style = _stroke(shape.width, shape.fill)
            if shape.dashed:
                style += ' stroke-dasharray="5,4"'
            lines.append(f'<{tag} points="{points}"{style}/>')
        elif isinstance(shape, Circle):
            x, y = xy(shape.center).split(",")
            lines.append(
                f'<circle cx="{x}" cy="{y}" r="{number(shape.radius * SCALE)}"'
                f"{_stroke(shape.width, shape.fill)}/>"
            )
        else:
            lines.append(_text(shape, xy))
    lines += ["</g>", "</svg>", ""]
    return "\n".join(lines)


def _stroke(width: float, fill: str) -> str:
    style = f' stroke-width="{number(width * STROKE)}"'
    if fill != "none":
        style += f' fill="{FILLS[fill]}"'
    return style


def _text(shape: Text, xy: Callable[[tuple[float, float]], str]) -> str:
    x, y = xy(shape.at).split(",")
    anchor = next((v for k, v in _ANCHOR.items() if k in shape.anchor), "middle")
    size = FONT * SCALE * shape.size
    # SVG places the baseline at y: shift by the anchor's vertical side.
    shift = 0.35 * size
    if "north" in shape.anchor:
        shift = 0.85 * size
    elif "south" in shape.anchor:
        shift = -0.15 * size
    attributes = f'x="{x}" y="{number(float(y) + shift)}" text-anchor="{anchor}"'
    if shape.size != 1.0:
        attributes += f' font-size="{number(size)}"'
    fill = "#555" if shape.gray else "#000"
    body = "".join(_piece(piece) for piece in shape.pieces)
    return f'<text {attributes} stroke="none" fill="{fill}">{body}</text>'


def _piece(piece: Piece) -> str:
    if not piece.math:
        return escape(piece.text)
    out = []
    position = 0
    text = piece.text
    for match in _SUBSCRIPT.finditer(text):
        out.append(escape(text[position : match.start()]))
        head, sub = match.group(1), match.group(2) or match.group(3)
        out.append(f'<tspan font-style="italic">{escape(head)}</tspan>')
        if sub:
            out.append(f'<tspan font-size="75%" baseline-shift="sub">{escape(sub)}</tspan>')
        position = match.end()
    out.append(escape(text[position:]))
    return "".join(out)
