"""The spec's own text with each estimated parameter's ``value:`` put in, everything else (its
comments, order and layout) kept as written; the result is read back and checked before it is
handed to be written.

A flow mapping ``m: {description: mass, unit: kg}`` gains ``, value: 2.00266``; a block mapping
gains a ``value:`` line under its other keys; an existing ``value:`` is replaced.
"""

from __future__ import annotations

from collections.abc import Mapping

import yaml

from modelgen.errors import Location, ModelgenError
from modelgen.spec.load import load_spec_tree
from modelgen.spec.yamltree import load_tree

DIGITS = 6


def spelled(value: float) -> str:
    return f"{value:.{DIGITS}g}"


def with_values(text: str, path: str, values: Mapping[str, float]) -> str:
    """``text`` (the spec read from ``path``) with ``values`` (parameter name -> number)."""
    root = yaml.compose(text, Loader=yaml.SafeLoader)
    section = _child(root, "parameters")
    if not isinstance(section, yaml.MappingNode):
        raise ModelgenError(
            "the spec has no parameters mapping to write values into", Location(path)
        )
    edits: list[tuple[int, int, str]] = []
    for name, value in values.items():
        node = _child(section, name)
        if node is None:
            raise ModelgenError(f"the spec declares no parameter '{name}'", Location(path))
        edits.append(_edit(text, node, spelled(value)))
    for start, end, insert in sorted(edits, reverse=True):
        text = text[:start] + insert + text[end:]
    spec = load_spec_tree(load_tree(text, path), path)
    for parameter in spec.parameters:
        if parameter.name in values and parameter.value != float(spelled(values[parameter.name])):
            raise ModelgenError(
                f"could not write the value of '{parameter.name}' into the spec's layout",
                Location(path),
            )
    return text


def _child(node: yaml.Node | None, key: str) -> yaml.Node | None:
    if not isinstance(node, yaml.MappingNode):
        return None
    for k, v in node.value:
        if isinstance(k, yaml.ScalarNode) and k.value == key:
            return v
    return None


def _edit(text: str, node: yaml.Node, number: str) -> tuple[int, int, str]:
    if isinstance(node, yaml.ScalarNode):
        # m: 2.0, m: "a description"? A bare scalar is a value or nothing: replace it.
        if node.start_mark.index == node.end_mark.index:
            return node.start_mark.index, node.end_mark.index, f"{{value: {number}}}"
        return node.start_mark.index, node.end_mark.index, f"{{value: {number}}}"
    assert isinstance(node, yaml.MappingNode)
    existing = _child(node, "value")
    if existing is not None:
        return existing.start_mark.index, existing.end_mark.index, number
    if node.flow_style:
        close = node.end_mark.index - 1  # the closing brace
        inner = text[node.start_mark.index + 1 : close].strip()
        return close, close, (", " if inner else "") + f"value: {number}"
    first_key = node.value[0][0]
    indent = " " * first_key.start_mark.column
    last = node.value[-1][1]
    end = text.find("\n", last.end_mark.index - 1)
    end = len(text) if end < 0 else end
    return end, end, f"\n{indent}value: {number}"
