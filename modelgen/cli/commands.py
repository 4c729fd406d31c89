"""The spec commands: validate, schema, derive, classify, state, models, new."""

from __future__ import annotations

import os
from typing import Annotated

import typer

from modelgen.cli.app import (
    EXIT_OK,
    Format,
    FormatOption,
    Many,
    OutputOption,
    PlainOption,
    SetOption,
    SpecArgument,
    app,
    emit,
    fail,
    guarded,
    show_sections,
)


@app.command()
def validate(spec: SpecArgument) -> None:
    """Check a spec: its YAML, fields, names, expressions, and that it derives. Exit 2 with
    every error found."""

    def action() -> int:
        from modelgen.api import model_of
        from modelgen.spec.load import load_spec

        loaded = load_spec(spec)
        model_of(loaded)  # the physics must hold together too (loops, orders, outputs)
        emit(
            f"{spec}: ok ({loaded.name}: {len(loaded.coordinates)} coordinate(s), "
            f"{len(loaded.elements) or len(loaded.equations)} "
            f"{'element(s)' if loaded.elements else 'equation(s)'})\n",
            None,
        )
        return EXIT_OK

    guarded(action)


@app.command()
def schema(output: OutputOption = None) -> None:
    """Print the JSON Schema of the spec format (for yaml-language-server and editors)."""

    def action() -> int:
        from modelgen.render.json_output import dumps
        from modelgen.spec.schema import spec_schema

        emit(dumps(spec_schema()), output)
        return EXIT_OK

    guarded(action)


def _report(
    spec: str, fmt: Format, plain_flag: bool, output: str | None, part: str, settings: Many
) -> None:
    def action() -> int:
        from modelgen.cli.flags import model_with_settings
        from modelgen.render.formats import FORMATS

        model = model_with_settings(spec, settings or ())
        rendered = FORMATS[fmt.value].render(model, part)
        if isinstance(rendered, str):
            emit(rendered, output)
        else:
            show_sections(rendered, plain_flag, output)
        return EXIT_OK

    guarded(action)


@app.command()
def derive(
    spec: SpecArgument,
    fmt: FormatOption = Format.text,
    plain: PlainOption = False,
    settings: SetOption = None,
    output: OutputOption = None,
) -> None:
    """Derive the model: summary, quantities, forces per body, ODEs, classification, state form."""
    _report(spec, fmt, plain, output, "derive", settings)


@app.command()
def classify(
    spec: SpecArgument,
    fmt: FormatOption = Format.text,
    plain: PlainOption = False,
    settings: SetOption = None,
    output: OutputOption = None,
) -> None:
    """Classify the model: order, initial conditions, linearity, smoothness, time variance."""
    _report(spec, fmt, plain, output, "classify", settings)


@app.command()
def state(
    spec: SpecArgument,
    fmt: FormatOption = Format.text,
    plain: PlainOption = False,
    settings: SetOption = None,
    output: OutputOption = None,
) -> None:
    """The first-order state form x' = f(x,u,d), y = h(x,u,d), and A, B, E, C, D, F if LTI."""
    _report(spec, fmt, plain, output, "state", settings)


def models_dir() -> str:
    """The bundled models: beside the package in a checkout, or installed with it."""
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    for candidate in (os.path.join(here, "models"), os.path.join(os.path.dirname(here), "models")):
        if os.path.isdir(candidate):
            return candidate
    fail("error: the bundled models folder was not found")


def _bundled() -> list[tuple[str, str]]:
    """(name, description) of each bundled model, read from the YAML without deriving it."""
    from modelgen.spec.yamltree import read_tree

    folder = models_dir()
    result = []
    for file in sorted(os.listdir(folder)):
        if file.endswith(".yaml"):
            tree = read_tree(os.path.join(folder, file))
            description = tree.value.get("description") if isinstance(tree.value, dict) else None
            result.append((file[:-5], description.raw if description is not None else ""))
    return result


@app.command()
def models(fmt: FormatOption = Format.text) -> None:
    """List the bundled models with a one-line description each."""

    def action() -> int:
        bundled = _bundled()
        if fmt is Format.json:
            from modelgen.render.json_output import dumps

            emit(dumps([{"name": n, "description": d} for n, d in bundled]), None)
        else:
            width = max(len(name) for name, _ in bundled)
            emit(
                "".join(f"{name.ljust(width)}  {description}\n" for name, description in bundled),
                None,
            )
        return EXIT_OK

    guarded(action)


@app.command()
def new(
    name: Annotated[str, typer.Argument(help="Name of the new model (also its file).")],
    from_model: Annotated[
        str, typer.Option("--from", help="A bundled model to start from.")
    ] = "mass_spring_damper",
    output: OutputOption = None,
) -> None:
    """Write a starter spec, copied from a bundled model, to NAME.yaml (or -o FILE)."""

    def action() -> int:
        import re

        from modelgen.errors import did_you_mean

        if not re.fullmatch(r"[A-Za-z][A-Za-z0-9_]*", name):
            fail(f"error: '{name}' is not a valid model name: use letters, digits and '_'")
        known = [n for n, _ in _bundled()]
        if from_model not in known:
            fail(
                f"error: no bundled model '{from_model}'{did_you_mean(from_model, known)}; "
                "see 'modelgen models'"
            )
        target = output or f"{name}.yaml"
        if os.path.exists(target):
            fail(f"error: {target} exists; choose another name or remove it first")
        with open(os.path.join(models_dir(), f"{from_model}.yaml"), encoding="utf-8") as source:
            text = source.read()
        text = re.sub(r"(?m)^name:.*$", f"name: {name}", text, count=1)
        emit(text, target)
        emit(
            f"wrote {target} (from {from_model}); edit it, then run 'modelgen derive {target}'\n",
            None,
        )
        return EXIT_OK

    guarded(action)
