"""The draw command: a figure of the system the spec describes, as SVG, TikZ or PNG."""

from __future__ import annotations

from typing import Annotated

import typer

from modelgen.cli.app import EXIT_OK, SpecArgument, app, file_flag, guarded, say

DrawOutput = Annotated[
    str | None,
    typer.Option(
        "--output",
        "-o",
        metavar="FILE",
        help="Write the figure to FILE: .svg, .tex (TikZ) or .png (the sim extra); "
        "without it, the SVG (or --format's) goes to standard output.",
        callback=file_flag("to write the SVG to standard output"),
    ),
]
FormatChoice = Annotated[
    str | None,
    typer.Option(
        "--format",
        "-f",
        metavar="svg|tex|png",
        help="The figure's format, when FILE's extension does not say it (or for standard output).",
    ),
]
StandaloneFigure = Annotated[
    bool,
    typer.Option(
        "--standalone",
        help="TikZ: a whole document that pdflatex compiles (its page the figure's size), "
        "instead of a tikzpicture to \\input.",
    ),
]


@app.command()
def draw(
    spec: SpecArgument,
    output: DrawOutput = None,
    form: FormatChoice = None,
    standalone: StandaloneFigure = False,
) -> None:
    """A figure of the system: masses, springs, dampers, discs, circuits, with its signals."""

    def action() -> int:
        from modelgen.errors import Location, ModelgenError
        from modelgen.files import write_output, write_stdout
        from modelgen.render.draw import FORMATS, drawing, drawing_format, render_scene
        from modelgen.spec.load import load_spec

        chosen = (form or "").lower()
        if form is not None and chosen not in FORMATS:
            raise ModelgenError(
                f"--format is svg, tex or png, not '{form}'", Location.whole("--format")
            )
        if not chosen and output and output != "-":
            chosen = drawing_format(output)
            if not chosen:
                raise ModelgenError(
                    "the figure is written as a .svg, .tex or .png file; give one of those "
                    "extensions or --format",
                    Location.whole("--output"),
                )
        chosen = chosen or "svg"
        model_spec = load_spec(spec)
        scene = drawing(model_spec)
        title = model_spec.description or model_spec.name
        figure = render_scene(scene, chosen, title, standalone)
        if output:
            write_output(output, figure, "--output", [spec])
        elif isinstance(figure, bytes):
            raise ModelgenError(
                "a PNG cannot go to standard output; give a file with -o FILE.png",
                Location.whole("--format"),
            )
        else:
            write_stdout(figure)
        for note in dict.fromkeys(scene.notes):  # one note per coordinate, not per element
            say(f"note: {note}")
        return EXIT_OK

    guarded(action)
