"""The JSON Schema of the spec format, generated from the field tables and element registry."""

from __future__ import annotations

from typing import Any

from modelgen.elements import element_types
from modelgen.elements.base import FieldSpec
from modelgen.spec.direction import ALIASES, AXIS_PATTERN, WORDS
from modelgen.spec.fields import (
    BODY_FIELDS,
    BOUNDARY_FIELDS,
    CHECK_FIELDS,
    DRAWING_FIELDS,
    ENTRY_FIELDS,
    GRAVITY_FIELDS,
    OUTPUT_FIELDS,
    TOP_LEVEL,
    Key,
)

NAME_PATTERN = "^[A-Za-z][A-Za-z0-9_]*$"
_KIND_SCHEMA: dict[str, dict[str, Any]] = {
    "text": {"type": "string"},
    "integer": {"type": "integer"},
    "text_list": {"type": "array", "items": {"type": "string"}},
    "bool": {"type": "boolean"},
    "name": {"type": "string", "pattern": NAME_PATTERN},
    "expression": {"type": ["string", "number"]},
    "parameters": {"type": ["string", "number"]},
    "law": {"type": "string"},
    "number_or_expression": {"type": ["number", "string"]},
    "coordinate": {"type": "string", "pattern": NAME_PATTERN},
    "direction": {
        "anyOf": [
            {"enum": ["positive", "negative", *WORDS, *ALIASES]},
            {"type": "string", "pattern": AXIS_PATTERN},
        ]
    },
    "ends": {"type": "array", "items": {"type": "string"}, "minItems": 2, "maxItems": 2},
    "elements": {"type": "array", "items": {"type": "string"}, "minItems": 2, "maxItems": 2},
    "vector": {
        "type": "array",
        "items": {"type": ["string", "number"]},
        "minItems": 2,
        "maxItems": 2,
    },
    "point": {
        "oneOf": [
            {"type": "string"},
            {
                "type": "array",
                "items": {"type": ["string", "number"]},
                "minItems": 2,
                "maxItems": 2,
            },
        ]
    },
    "body": {"type": "string", "pattern": NAME_PATTERN},
    "points": {
        "type": "array",
        "items": {
            "oneOf": [
                {"type": "string"},
                {
                    "type": "array",
                    "items": {"type": ["string", "number"]},
                    "minItems": 2,
                    "maxItems": 2,
                },
            ]
        },
        "minItems": 2,
        "maxItems": 2,
    },
    "nodes": {
        "type": "array",
        "items": {"type": ["string", "integer"]},
        "minItems": 2,
        "maxItems": 2,
    },
}


def _key(key: Key) -> dict[str, Any]:
    schema = dict(_KIND_SCHEMA.get(key.kind, {}))
    if key.kind == "choice":
        schema = {"enum": list(key.choices)}
    schema["description"] = key.description
    if key.example is not None:
        schema["examples"] = [key.example]
    return schema


def _object(keys: tuple[Key, ...]) -> dict[str, Any]:
    return {
        "type": "object",
        "additionalProperties": False,
        "properties": {key.name: _key(key) for key in keys},
    }


def _entries(section: str) -> dict[str, Any]:
    entry = {"oneOf": [{"type": "null"}, {"type": "string"}, _object(ENTRY_FIELDS[section])]}
    return {
        "type": "object",
        "propertyNames": {"pattern": NAME_PATTERN},
        "additionalProperties": entry,
    }


def _field(spec: FieldSpec) -> dict[str, Any]:
    schema = dict(_KIND_SCHEMA[spec.kind])
    schema["description"] = spec.description
    if spec.default is not None:
        schema["default"] = spec.default
    if spec.example is not None:
        schema["examples"] = [spec.example]
    return schema


def _elements() -> dict[str, Any]:
    variants = []
    for name, cls in sorted(element_types().items()):
        properties = {"type": {"const": name}}
        properties.update({f.name: _field(f) for f in cls.fields})
        variants.append(
            {
                "title": name,
                "description": cls.summary,
                "type": "object",
                "additionalProperties": False,
                "properties": properties,
                "required": ["type", *(f.name for f in cls.fields if f.required)],
            }
        )
    return {"type": "array", "items": {"oneOf": variants}}


def spec_schema() -> dict[str, Any]:
    properties: dict[str, Any] = {}
    for key in TOP_LEVEL:
        if key.kind == "declarations":
            schema = _entries(key.name)
            schema["description"] = key.description
        elif key.kind == "boundary":
            schema = {**_object(BOUNDARY_FIELDS), "description": key.description}
        elif key.kind == "check":
            schema = {**_object(CHECK_FIELDS), "description": key.description}
        elif key.kind == "drawing":
            schema = {**_object(DRAWING_FIELDS), "description": key.description}
        elif key.kind == "bodies":
            schema = {
                "type": "object",
                "description": key.description,
                "propertyNames": {"pattern": NAME_PATTERN},
                "additionalProperties": {**_object(BODY_FIELDS), "required": ["mass", "position"]},
            }
        elif key.kind == "gravity":
            schema = {
                "description": key.description,
                "oneOf": [{"type": ["string", "number"]}, _object(GRAVITY_FIELDS)],
                "examples": [key.example],
            }
        elif key.kind == "elements":
            schema = {**_elements(), "description": key.description}
        elif key.kind == "outputs":
            schema = {
                "type": "object",
                "description": key.description,
                "additionalProperties": {"oneOf": [{"type": "string"}, _object(OUTPUT_FIELDS)]},
            }
        elif key.kind == "states":
            schema = {
                "type": "array",
                "items": {"type": "string", "pattern": NAME_PATTERN},
                "description": key.description,
            }
        else:
            schema = _key(key)
        properties[key.name] = schema
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": "modelgen spec (version 1)",
        "description": "A lumped physical system for modelgen to derive equations from.",
        "type": "object",
        "additionalProperties": False,
        "required": ["name"],
        "properties": properties,
    }
