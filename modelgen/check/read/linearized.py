"""An answers file's linearization: ``linearized: {at: {theta: 0}, A: ..., B: ..., K: ...}``,
read into the answers `--at`, `--A` ... `--K` give on the command line."""

from __future__ import annotations

from modelgen.errors import ModelgenError, SpecError, did_you_mean
from modelgen.spec.yamltree import YNode

KEYS = ("at", "A", "B", "C", "D", "E", "F", "K")


def linearized_texts(node: YNode, errors: list[ModelgenError]) -> list[tuple[str, YNode]]:
    """(kind, node) of each answer the mapping holds; 'at' as NAME=VALUE, ... text."""
    if not isinstance(node.value, dict):
        errors.append(
            SpecError("'linearized' is a mapping: {at: {theta: 0}, A: ..., B: ...}", node.loc)
        )
        return []
    found = []
    for key, loc in node.keys.items():
        if key not in KEYS:
            hint = did_you_mean(key, KEYS) or f"; its keys are {', '.join(KEYS)}"
            errors.append(SpecError(f"unknown key '{key}' in 'linearized'{hint}", loc))
    if "at" not in node.value:
        errors.append(SpecError("'linearized' needs 'at', the operating point", node.loc))
    for key in KEYS:
        if key in node.value:
            found.append((key, node.value[key]))
    return found


def point_text(node: YNode, errors: list[ModelgenError]) -> str:
    """{theta: 0, u: 0} -> 'theta=0, u=0'; a text is kept as written."""
    value = node.value
    if isinstance(value, dict):
        parts = []
        for name, item in value.items():
            if isinstance(item.value, (dict, list)) or item.value is None:
                errors.append(
                    SpecError(f"the value of '{name}' in 'at' must be a number", item.loc)
                )
                continue
            parts.append(f"{name}={item.raw}")
        return ", ".join(parts)
    if isinstance(value, (list, type(None))):
        errors.append(SpecError("'at' is a mapping of values, as {theta: 0}", node.loc))
        return ""
    return node.raw
