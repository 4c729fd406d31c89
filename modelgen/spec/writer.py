"""Write a spec as YAML text, deterministically: one line a parameter, signal, coordinate,
element and output, in flow style (``k: {description: ..., unit: N/m}``), as a user writes one.

The record (``SpecDocument``) is built elsewhere (the analogue of a model, in
``analysis/analogy``); this module only decides how each value is spelled.
"""

from __future__ import annotations

import json
import re
from dataclasses import dataclass

from modelgen.spec.model import Domain

# A field's value is text, True or a list of names; None (or "") leaves the field out.
Fields = tuple[tuple[str, object], ...]
Entry = tuple[str, Fields]  # a named entry of a section: (name, its fields)

_KEYWORDS = ("true", "false", "yes", "no", "on", "off", "null", "y", "n")


@dataclass(frozen=True)
class SpecDocument:
    """A spec as a writer sees it: its sections in order, each entry's fields in order.

    ``elements`` and ``equations`` are None when the spec has no such section.
    """

    comments: tuple[str, ...]
    name: str
    description: str
    domain: Domain
    assumptions: tuple[str, ...]
    parameters: tuple[Entry, ...]
    inputs: tuple[Entry, ...]
    disturbances: tuple[Entry, ...]
    coordinates: tuple[Entry, ...]
    elements: tuple[Fields, ...] | None
    equations: tuple[str, ...] | None
    outputs: tuple[Entry, ...]
    variables: str | None = None  # a network's choice of variables (element, node)


def fields(**values: object) -> Fields:
    """Fields in the order given (keyword order is the order written)."""
    return tuple(values.items())


def spec_yaml(document: SpecDocument) -> str:
    lines = [f"# {comment}" for comment in document.comments]
    lines += [
        f"name: {document.name}",
        f"description: {quoted(document.description)}",
        f"domain: {document.domain}",
        "assumptions:",
        *(f"  - {quoted(text)}" for text in document.assumptions),
        "parameters:",
        *_entries(document.parameters),
    ]
    for section, entries in (("inputs", document.inputs), ("disturbances", document.disturbances)):
        if entries:
            lines += [f"{section}:", *_entries(entries)]
    if document.variables:
        lines.append(f"variables: {document.variables}")
    if document.coordinates or document.elements is None:
        lines += ["coordinates:", *_entries(document.coordinates)]
    if document.elements is not None:
        lines += ["elements:", *(f"  - {flow(e)}" for e in document.elements)]
    if document.equations is not None:
        lines += ["equations:", *(f"  - {quoted(text)}" for text in document.equations)]
    if document.outputs:
        lines += ["outputs:", *_entries(document.outputs)]
    return "\n".join(lines) + "\n"


def _entries(entries: tuple[Entry, ...]) -> list[str]:
    return [f"  {name}: {flow(values)}" for name, values in entries]


def flow(values: Fields) -> str:
    """A flow mapping: {type: spring, k: k, between: [x1, ground]}."""
    parts = []
    for key, value in values:
        if value in (None, ""):
            continue
        if value is True:
            parts.append(f"{key}: true")
        elif isinstance(value, list):
            parts.append(f"{key}: [{', '.join(scalar(str(v)) for v in value)}]")
        else:
            parts.append(f"{key}: {scalar(str(value))}")
    return "{" + ", ".join(parts) + "}"


def scalar(text: str) -> str:
    """Plain when it is a simple name or number, double-quoted otherwise."""
    if re.fullmatch(r"[A-Za-z][A-Za-z0-9_]*|-?\d+(\.\d+)?", text) and text not in _KEYWORDS:
        return text
    return quoted(text)


def quoted(text: str) -> str:
    """A YAML double-quoted scalar (JSON's string syntax is valid YAML)."""
    return json.dumps(text, ensure_ascii=False)
