"""The JSON Schema of an assignment file (docs/assignment.schema.json), built from the same
constants the reader checks against, so the schema and the reader cannot drift apart."""

from __future__ import annotations

from typing import Any

from modelgen.check.assignment import CREDIT_KEYS, ITEM_KINDS


def _credit() -> dict[str, Any]:
    return {
        "type": "object",
        "description": "The share of an item's points (0 to 1) an answer with this fault "
        "kind keeps; a fault not listed keeps nothing. different_states: a state-space "
        "answer right for another choice of states.",
        "propertyNames": {"enum": list(CREDIT_KEYS)},
        "additionalProperties": {"type": "number", "minimum": 0, "maximum": 1},
    }


def _item(free_text: bool) -> dict[str, Any]:
    fields: dict[str, Any] = {
        "points": {"type": "number", "minimum": 0, "default": 1},
        "required": {
            "type": "boolean",
            "default": True,
            "description": "false: extra credit (never in the points possible; a missing "
            "answer costs nothing)",
        },
        "partial_credit": {"$ref": "#/$defs/partial_credit"},
        "title": {"type": "string", "description": "How reports name the item."},
    }
    if free_text:
        fields["text"] = {
            "type": "string",
            "description": "The question: the answer is carried to the reports and graded by hand.",
        }
    body = {"type": "object", "properties": fields, "additionalProperties": False}
    if free_text:  # only written out: a bare number names no question
        return {**body, "required": ["text"]}
    return {"oneOf": [{"type": "number", "minimum": 0, "description": "the points"}, body]}


def assignment_schema() -> dict[str, Any]:
    kinds = {kind: {"$ref": "#/$defs/item"} for kind in ITEM_KINDS}
    problem = {
        "type": "object",
        "properties": {
            "title": {"type": "string"},
            "spec": {
                "type": "string",
                "description": "A bundled model's name, or a spec file's path beside the "
                "assignment file.",
            },
            "fixed_states": {
                "type": "boolean",
                "default": False,
                "description": "The spec's states are the only ones accepted: a student's own "
                "state definitions are not used.",
            },
            "partial_credit": {"$ref": "#/$defs/partial_credit"},
            "items": {
                "type": "object",
                "properties": kinds,
                "additionalProperties": {"$ref": "#/$defs/free_text"},
                "minProperties": 1,
            },
        },
        "required": ["spec", "items"],
        "additionalProperties": False,
    }
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$id": "https://modelgen.invalid/assignment.schema.json",
        "title": "modelgen assignment",
        "description": "The problems of a homework for `modelgen grade` (docs/grading.md).",
        "type": "object",
        "properties": {
            "title": {"type": "string"},
            "partial_credit": {"$ref": "#/$defs/partial_credit"},
            "problems": {
                "type": "object",
                "propertyNames": {"not": {"enum": ["student", "id", "latex"]}},
                "additionalProperties": {"$ref": "#/$defs/problem"},
                "minProperties": 1,
            },
        },
        "required": ["problems"],
        "additionalProperties": False,
        "$defs": {
            "partial_credit": _credit(),
            "item": _item(False),
            "free_text": _item(True),
            "problem": problem,
        },
    }
