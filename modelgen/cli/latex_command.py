"""The latex command: the model's equations, or with --standalone a complete write-up, as LaTeX."""

from __future__ import annotations

from typing import Annotated

import typer

from modelgen.cli.app import EXIT_OK, OutputOption, SpecArgument, app, emit, guarded

StandaloneOption = Annotated[
    bool,
    typer.Option(
        "--standalone",
        help="Write a complete amsmath document (model, assumptions, variables, "
        "forces, law, ODEs, classification, state form) instead of the "
        "equations alone.",
    ),
]


@app.command()
def latex(
    spec: SpecArgument, output: OutputOption = None, standalone: StandaloneOption = False
) -> None:
    """LaTeX of the model: ODEs (align), state equations, and matrices (bmatrix) if LTI."""

    def action() -> int:
        from modelgen.api import build
        from modelgen.render.formats import FORMATS

        if output and output.lower().endswith((".pdf", ".dvi")):
            from modelgen.errors import Location, ModelgenError

            raise ModelgenError(
                "latex writes LaTeX source, not a PDF: give a .tex file (with --standalone "
                "pdflatex compiles it)",
                Location.whole("--output"),
            )
        model = build(spec)
        emit(FORMATS["latex"].text(model, "document" if standalone else "equations"), output)
        return EXIT_OK

    guarded(action)
