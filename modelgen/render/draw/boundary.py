"""The drawing of a spec with no elements to draw (ODEs written out): the system boundary, as
the lecture's Fig. 1 draws it. A box named after the system with its coordinates inside, the
inputs entering from the left, the disturbances from above and the outputs leaving on the
right."""

from __future__ import annotations

from modelgen.render.draw import shapes
from modelgen.render.draw.labels import Namer
from modelgen.render.draw.scene import Pen, Piece, words
from modelgen.spec.model import Spec

WIDTH = 4.0
ROW = 0.7


def boundary_drawing(spec: Spec, namer: Namer, pen: Pen | None = None) -> Pen:
    pen = pen or Pen()
    inputs = [s.name for s in spec.inputs]
    outputs = [o.name for o in spec.outputs]
    disturbances = [s.name for s in spec.disturbances]
    rows = max(len(inputs), len(outputs), 2)
    height = rows * ROW + 0.8
    shapes.block(pen, (0.0, 0.0), WIDTH, height)
    pen.text((0.0, 0.25), [words(spec.name.replace("_", " "))])
    coordinates = [namer.name(c.name) for c in spec.coordinates]
    if coordinates:
        pieces: list[Piece] = [words("coordinates: ")]
        for index, piece in enumerate(coordinates):
            pieces += [words(", ")] if index else []
            pieces.append(piece)
        pen.text((0.0, -0.3), pieces, size=0.8)
    for index, name in enumerate(inputs):
        y = (index - (len(inputs) - 1) / 2) * -ROW
        shapes.arrow(pen, (-WIDTH / 2 - 1.4, y), (-WIDTH / 2, y))
        pen.text((-WIDTH / 2 - 1.5, y), [namer.name(name)], "east")
    for index, name in enumerate(outputs):
        y = (index - (len(outputs) - 1) / 2) * -ROW
        shapes.arrow(pen, (WIDTH / 2, y), (WIDTH / 2 + 1.4, y))
        pen.text((WIDTH / 2 + 1.5, y), [namer.name(name)], "west")
    for index, name in enumerate(disturbances):
        x = (index - (len(disturbances) - 1) / 2) * 1.0
        shapes.arrow(pen, (x, height / 2 + 1.1), (x, height / 2))
        pen.text((x, height / 2 + 1.2), [namer.name(name)], "south")
    pen.notes.append(
        "the spec writes its equations out: drawn as the system boundary with its inputs, "
        "disturbances and outputs (Lecture 2, Fig. 1)"
    )
    return pen
