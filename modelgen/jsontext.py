"""The one JSON text modelgen writes: two-space indent, UTF-8 kept, a final newline.

Low in the layers (it imports nothing of modelgen) so that ``render`` and ``check``, siblings
that must not import each other, write the same bytes. Keys keep their insertion order: the
writers build their mappings in a fixed order, so the same data gives the same text every run.

The text is ``json.dumps(data, indent=2, ensure_ascii=False)``'s, written by a plain recursive
writer: with an indent, the standard library leaves its C encoder for a generator per nested
value, which is most of the time of writing a 1000-body model. Data of any other type than
dicts, lists, strings, numbers, booleans and None goes to ``json.dumps`` itself.
"""

from __future__ import annotations

import json
import math
from json.encoder import encode_basestring
from typing import Any

_CONSTANTS = {True: "true", False: "false", None: "null"}


class _Unplain(Exception):
    """A value the plain writer leaves to json.dumps (a subclass, a number as a key, NaN)."""


def dumps(data: Any) -> str:
    chunks: list[str] = []
    try:
        _write(data, "\n", chunks)
    except _Unplain:
        return json.dumps(data, indent=2, ensure_ascii=False) + "\n"
    chunks.append("\n")
    return "".join(chunks)


def _write(value: Any, newline: str, chunks: list[str]) -> None:
    """Append the text of ``value``, whose line starts with ``newline`` (a newline and the
    indent of its level)."""
    kind = type(value)
    if kind is str:
        chunks.append(encode_basestring(value))
    elif kind is dict:
        if not value:
            chunks.append("{}")
            return
        inner = newline + "  "
        separator = "{" + inner
        for key, item in value.items():
            if type(key) is not str:
                raise _Unplain
            chunks.append(separator)
            chunks.append(encode_basestring(key))
            chunks.append(": ")
            _write(item, inner, chunks)
            separator = "," + inner
        chunks.append(newline + "}")
    elif kind is list or kind is tuple:
        if not value:
            chunks.append("[]")
            return
        inner = newline + "  "
        separator = "[" + inner
        for item in value:
            chunks.append(separator)
            _write(item, inner, chunks)
            separator = "," + inner
        chunks.append(newline + "]")
    elif kind is int:
        chunks.append(int.__repr__(value))
    elif kind is bool or value is None:
        chunks.append(_CONSTANTS[value])
    elif kind is float and math.isfinite(value):
        chunks.append(float.__repr__(value))
    else:
        raise _Unplain
