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
    complete_spec,
    emit,
    fail,
    file_flag,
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
        model = model_of(loaded)  # the physics must hold together too (loops, orders, outputs)
        if loaded.mistakes:  # and every anticipated mistake must be an answer check can read
            from modelgen.check.checker import Checker

            Checker(model)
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
    """The bundled models' folder (package data of an installed wheel, or the checkout's)."""
    from modelgen.bundled import models_dir as folder

    found = folder()
    if found is None:
        fail("error: this installation has no bundled models (reinstall modelgen)")
    return found


def _bundled() -> list[tuple[str, str]]:
    """(name, description) of each bundled model, read from the YAML without deriving it."""
    from modelgen.bundled import model_names
    from modelgen.spec.yamltree import read_tree

    folder = models_dir()
    result = []
    for name in model_names():
        tree = read_tree(os.path.join(folder, f"{name}.yaml"))
        description = tree.value.get("description") if isinstance(tree.value, dict) else None
        result.append((name, description.raw if description is not None else ""))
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
        str,
        typer.Option(
            "--from",
            metavar="SPEC",
            help="The spec to start from: a bundled model's name or a spec file.",
            callback=file_flag("to start from mass_spring_damper", "spec"),
            autocompletion=complete_spec,
        ),
    ] = "mass_spring_damper",
    output: Annotated[
        str | None,
        typer.Option(
            "--output",
            "-o",
            metavar="FILE",
            help="Write the new spec to FILE instead of NAME.yaml (never over an existing file).",
            callback=file_flag("to write NAME.yaml"),
        ),
    ] = None,
) -> None:
    """Write a starter spec, copied from a bundled model, to NAME.yaml (or -o FILE)."""

    def action() -> int:
        import re

        from modelgen.cli.specs import resolve
        from modelgen.files import shown

        if not re.fullmatch(r"[A-Za-z][A-Za-z0-9_]{0,99}", name):
            fail(
                f"NAME: error: '{shown(name, 40)}' is not a valid model name: use up to 100 "
                "ASCII letters, digits and '_', starting with a letter"
            )
        try:
            source_path = resolve(from_model)
        except LookupError as error:
            fail(str(error))
        target = output or f"{name}.yaml"
        flag = "--output" if output else "NAME"
        if os.path.lexists(target):
            fail(f"{flag}: error: {shown(target)} exists; choose another name or remove it first")
        from modelgen.spec.yamltree import read_tree

        read_tree(source_path)  # a missing or unreadable --from is reported as a spec is
        with open(source_path, encoding="utf-8") as source:
            text = source.read()
        text = re.sub(r"(?m)^name:.*$", f"name: {name}", text, count=1)
        emit(text, target, flag)
        emit(
            f"wrote {shown(target)} (from {from_model}); edit it, then run "
            f"'modelgen derive {shown(target)}'\n",
            None,
        )
        return EXIT_OK

    guarded(action)


SHELLS = ("bash", "zsh", "fish")


@app.command()
def completion(
    shell: Annotated[str, typer.Argument(metavar="SHELL", help="bash, zsh or fish.")],
) -> None:
    """Print the shell completion script (commands, options, spec files, bundled names).

    \b
    bash: eval "$(modelgen completion bash)" in ~/.bashrc
    zsh:  modelgen completion zsh > ~/.zfunc/_modelgen
          (with fpath+=~/.zfunc before compinit in ~/.zshrc)
    fish: modelgen completion fish > ~/.config/fish/completions/modelgen.fish
    """
    from modelgen.cli.app import COMPLETE_VAR

    if shell not in SHELLS:
        from modelgen.errors import did_you_mean

        fail(
            f"SHELL: error: no completion for the shell '{shell}'{did_you_mean(shell, SHELLS)}; "
            "modelgen completes bash, zsh and fish"
        )
    from typer._completion_shared import get_completion_script

    emit(get_completion_script(prog_name="modelgen", complete_var=COMPLETE_VAR, shell=shell), None)
    raise typer.Exit(EXIT_OK)
