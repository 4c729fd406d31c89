"""Drawings of the system a spec describes (``modelgen draw``), as the lecture's figures look.

A layout turns the spec into a ``Scene`` of paths, circles and text (``scene``); a backend
writes it as SVG, TikZ or PNG. Which layout draws what:

- 1-D mechanical systems (``mechanics``): masses as blocks, springs as zig-zags, dampers as
  dashpots, hatched ground, discs and coils for rotation, forces and torques as labelled
  arrows in their declared directions, and each coordinate's positive sense;
- circuits and fluid or thermal networks (``circuits``): a schematic;
- both at once (a DC motor, a solenoid): the circuit, and beside it the mechanical part it
  drives, joined by the shaft (or, for a solenoid, the plunger's pull);
- bodies in the plane (``planar``): a sketch at a sample configuration;
- ODEs written out (``boundary``): the system boundary with its signals (Fig. 1).

Nothing here is imported unless a drawing is asked for.
"""

from __future__ import annotations

from modelgen.elements.controlled import Opamp
from modelgen.elements.coupling import DcMotor
from modelgen.elements.electrical import CircuitElement
from modelgen.elements.magnetic import Solenoid, Transformer
from modelgen.render.draw.labels import Namer
from modelgen.render.draw.scene import Pen, Scene, words
from modelgen.spec.model import Coordinate, Spec

FORMATS = ("svg", "tex", "png")


def drawing(spec: Spec) -> Scene:
    """The drawing of ``spec``, with notes on what the layout chose."""
    from modelgen.render.draw.boundary import boundary_drawing

    namer = Namer(spec)
    if spec.form == "equations":
        return boundary_drawing(spec, namer).scene()
    if spec.form == "planar":
        from modelgen.render.draw.planar import planar_drawing

        try:
            return planar_drawing(spec, namer).scene()
        except (TypeError, ValueError, ZeroDivisionError, OverflowError):
            # A position that is not a real number at the sample configuration.
            pen = boundary_drawing(spec, namer)
            pen.notes.append("the bodies could not be placed at a sample configuration")
            return pen.scene()
    mechanical = mechanical_coordinates(spec)
    circuit = any(isinstance(e, CircuitElement | Opamp | Transformer) for e in spec.elements)
    if circuit and mechanical:
        return _coupled(spec, namer, mechanical)
    if circuit:
        from modelgen.render.draw.circuits import CircuitLayout

        return CircuitLayout(spec, namer).draw().scene()
    if mechanical:
        from modelgen.render.draw.mechanics import MechanicalLayout

        return MechanicalLayout(spec, mechanical, namer).draw().scene()
    return boundary_drawing(spec, namer).scene()


def mechanical_coordinates(spec: Spec) -> list[str]:
    """The coordinates of bodies: translations and rotations (not circuit charges)."""
    return [c.name for c in spec.coordinates if _mechanical(c)]


def _mechanical(coordinate: Coordinate) -> bool:
    if coordinate.direction is not None:
        return coordinate.direction.rotational or coordinate.direction.translational
    return coordinate.domain in ("translational", "rotational") or coordinate.inertia is not None


def _coupled(spec: Spec, namer: Namer, mechanical: list[str]) -> Scene:
    """The circuit on the left, the mechanical part it drives on the right (anchors on the far
    right), joined at the coupling element: a motor by its shaft, a solenoid by its pull."""
    from modelgen.render.draw.circuits import CircuitLayout
    from modelgen.render.draw.mechanics import MechanicalLayout
    from modelgen.render.draw.placement import DISC

    circuit = CircuitLayout(spec, namer)
    circuit_scene = circuit.draw().scene()
    layout = MechanicalLayout(spec, mechanical, namer, sign=-1)
    mechanics = layout.draw().scene()
    couplings = [e for e in spec.elements if isinstance(e, DcMotor | Solenoid)]
    joint = couplings[0] if couplings else None
    driven = ""
    if isinstance(joint, DcMotor):
        driven = joint.shaft
    elif isinstance(joint, Solenoid):
        driven = joint.coordinate
    if joint is None or driven not in layout.places or joint.name not in circuit.coupling_points:
        right = circuit_scene.bounds()[2]
        left = mechanics.bounds()[0]
        return circuit_scene.joined(mechanics.moved(right - left + 1.0, 0.0))
    motor = circuit.coupling_points[joint.name]
    body = layout.places[driven]
    left_of_body = min(x for x, _ in layout.places.values())
    # A solenoid's label sits under the pull, between the coil and the plunger.
    gap = 2.2 if isinstance(joint, DcMotor) else max(2.2, circuit.label_width(joint) + 0.75)
    offset_x = motor[0] + gap - left_of_body + (DISC if isinstance(joint, DcMotor) else 0.65)
    moved = mechanics.moved(offset_x, motor[1] - body[1])
    pen = Pen()
    target = (body[0] + offset_x, motor[1])
    coordinate = spec.coordinate(driven)
    half = DISC if isinstance(joint, DcMotor) else (0.65 if coordinate.inertia is not None else 0)
    if isinstance(joint, DcMotor):
        pen.line((motor[0] + 0.45, motor[1]), (target[0] - half, target[1]), width=2.2)
        pen.text(
            ((motor[0] + target[0] - half) / 2, motor[1] + 0.15),
            [words("shaft")],
            "south",
            0.7,
            True,
        )
    else:
        pen.line((motor[0] + 0.4, motor[1]), (target[0] - half, target[1]), dashed=True)
        pen.text(
            ((motor[0] + target[0] - half) / 2, motor[1] + 0.15),
            [words("magnetic pull")],
            "south",
            0.7,
            True,
        )
    pen.notes.append("a coupled system: the circuit, and the mechanical part it drives")
    return circuit_scene.joined(moved).joined(pen.scene())


def drawing_format(path: str) -> str:
    """The format a file name asks for (svg, tex, png), or "" when it is none of them."""
    extension = path.rsplit(".", 1)[-1].lower() if "." in path.rsplit("/", 1)[-1] else ""
    return extension if extension in FORMATS else ""


def render_scene(
    scene: Scene, form: str, title: str = "", standalone: bool = False, flag: str = "--output"
) -> str | bytes:
    """A drawing as SVG text, TikZ (a tikzpicture, or with ``standalone`` a document pdflatex
    compiles) or PNG bytes (needs matplotlib: the sim extra)."""
    if form == "svg":
        from modelgen.render.draw.svg import svg_text

        return svg_text(scene, title)
    if form == "tex":
        from modelgen.render.draw.tikz import tikz_document, tikz_picture

        return tikz_document(scene) if standalone else tikz_picture(scene)
    from modelgen.render.draw.png import png_bytes

    return png_bytes(scene, flag)
