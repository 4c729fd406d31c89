"""Read YAML safely into a tree of located values.

The tree is built from PyYAML's event stream with an explicit stack (no recursion, so deep
nesting cannot overflow), and refuses what a spec never needs and an attacker would use:
Python or custom tags, aliases and merge keys, duplicate keys, several documents, huge files.
"""

from __future__ import annotations

import codecs
import functools
import math
import os
import re
from dataclasses import dataclass, field
from typing import Any

import yaml
from yaml.constructor import SafeConstructor
from yaml.resolver import Resolver

from modelgen.errors import Location, ModelgenError, SpecError
from modelgen.expr.tokens import MAX_DIGITS

# A spec may be up to 16 MB (a 10,000-body chain is about 2.4 MB) with 125,000 YAML nodes per
# MB; MODELGEN_MAX_SPEC_MB raises or lowers both. Answers files keep their own 1 MB.
SIZE_VARIABLE = "MODELGEN_MAX_SPEC_MB"
DEFAULT_SPEC_MB = 16
NODES_PER_MB = 125_000
MAX_SPEC_MB = 1024  # the largest value SIZE_VARIABLE may take
MAX_BYTES = DEFAULT_SPEC_MB * 1_000_000
MAX_DEPTH = 40
MAX_EVENTS = DEFAULT_SPEC_MB * NODES_PER_MB


def spec_limits() -> tuple[int, int]:
    """(bytes, YAML nodes) a spec may have: the defaults, or MODELGEN_MAX_SPEC_MB megabytes."""
    text = os.environ.get(SIZE_VARIABLE, "").strip()
    if not text:
        return MAX_BYTES, MAX_EVENTS
    try:
        megabytes = float(text) if text.isascii() else math.nan
    except ValueError:
        megabytes = math.nan
    if not (0 < megabytes <= MAX_SPEC_MB):
        raise ModelgenError(
            f"{SIZE_VARIABLE} must be a number of megabytes above 0 and at most {MAX_SPEC_MB}, "
            f"not {text[:40]!r}"
        )
    return int(megabytes * 1_000_000), int(megabytes * NODES_PER_MB)


def _size_hint(kind: str) -> str:
    return f"; set {SIZE_VARIABLE} to raise it" if kind == "spec" else ""


_PLAIN_TAGS = {
    "tag:yaml.org,2002:str",
    "tag:yaml.org,2002:int",
    "tag:yaml.org,2002:float",
    "tag:yaml.org,2002:bool",
    "tag:yaml.org,2002:null",
}
_COLLECTION_TAGS = {"tag:yaml.org,2002:map", "tag:yaml.org,2002:seq"}


@dataclass(frozen=True)
class YNode:
    """A YAML value with its location; mappings keep the location of each key too."""

    value: Any  # dict[str, YNode] | list[YNode] | str | int | float | bool | None
    loc: Location
    keys: dict[str, Location] = field(default_factory=dict)
    style: str | None = None  # a scalar's quote style: None (plain), "'", '"', "|", ">"
    raw: str = ""  # a scalar's text as written (YAML 1.1 reads `on` as true; a key stays "on")

    @property
    def text_start(self) -> Location:
        """Where a scalar's own text begins (after an opening quote)."""
        if self.style in ("'", '"'):
            return self.loc.shifted(1)
        if self.style in ("|", ">"):
            return Location(self.loc.file, self.loc.line + 1, self.loc.column + 2)
        return self.loc

    def kind(self) -> str:
        return type_name(self.value)


def type_name(value: Any) -> str:
    if isinstance(value, dict):
        return "a mapping"
    if isinstance(value, list):
        return "a list"
    if isinstance(value, bool):
        return "a boolean"
    if isinstance(value, (int, float)):
        return "a number"
    if value is None:
        return "empty"
    return "a string"


def decode(data: bytes, file: str, max_bytes: int | None = None) -> str:
    limit = spec_limits()[0] if max_bytes is None else max_bytes
    if len(data) > limit:
        raise SpecError(
            f"file is {len(data)} bytes; the limit for a spec is {limit} bytes", Location(file)
        )
    for bom, name in (
        (codecs.BOM_UTF32_LE, "UTF-32"),
        (codecs.BOM_UTF32_BE, "UTF-32"),
        (codecs.BOM_UTF16_LE, "UTF-16"),
        (codecs.BOM_UTF16_BE, "UTF-16"),
    ):
        if data.startswith(bom):
            raise SpecError(f"file is {name}-encoded; save it as UTF-8", Location(file))
    data = data.removeprefix(codecs.BOM_UTF8)
    try:
        text = data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise SpecError(
            f"invalid UTF-8 (byte 0x{data[exc.start]:02x}); save the file as UTF-8",
            _offset_location(data, exc.start, file),
        ) from None
    nul = text.find("\x00")
    if nul >= 0:
        raise SpecError("NUL byte in file; a spec is a text file", _text_location(text, nul, file))
    return text


def _offset_location(data: bytes, offset: int, file: str) -> Location:
    before = data[:offset]
    line = before.count(b"\n") + 1
    column = len(before) - (before.rfind(b"\n") + 1) + 1
    return Location(file, line, column)


def _text_location(text: str, offset: int, file: str) -> Location:
    line = text.count("\n", 0, offset) + 1
    return Location(file, line, offset - (text.rfind("\n", 0, offset) + 1) + 1)


def _mark(mark: Any, file: str) -> Location:
    return Location(file, mark.line + 1, mark.column + 1)


def _short(tag: str) -> str:
    return tag.replace("tag:yaml.org,2002:", "!!")


# libyaml's parser is ten times faster on large specs; the events (and marks) are the same.
_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_constructor = SafeConstructor()
_resolver = Resolver()


_STR = "tag:yaml.org,2002:str"
_INT_BOUND = 10**MAX_DIGITS  # the integers a literal can write


@functools.lru_cache(maxsize=16384)
def _value(tag: str | None, text: str, implicit: tuple[bool, bool]) -> Any:
    """The value of a scalar with an allowed (or no) tag.

    Calls the tag's constructor directly: ``construct_object`` would remember every node in the
    module's constructor for ever (a leak across the files of a batch). Cached, because a large
    spec repeats the same words and numbers (bounded: a batch reads many files).
    """
    if tag in (None, "!"):
        tag = _resolver.resolve(yaml.ScalarNode, text, implicit)
    if tag not in _PLAIN_TAGS or tag == _STR:
        return text  # timestamps and the like stay text
    return _constructor.yaml_constructors[tag](_constructor, yaml.ScalarNode(tag, text))


def _scalar(event: yaml.ScalarEvent, file: str) -> YNode:
    mark = event.start_mark
    loc = Location(file, mark.line + 1, mark.column + 1)
    tag = event.tag
    text = event.value
    if tag is not None and tag != "!" and tag not in _PLAIN_TAGS:
        raise SpecError(f"YAML tag '{_short(tag)}' is not allowed; write plain values", loc)
    implicit = event.implicit
    try:
        # A quoted scalar without a tag is text; a plain one is resolved (and cached).
        value = text if tag is None and not implicit[0] else _value(tag, text, implicit)
    except (yaml.YAMLError, ValueError) as exc:
        raise SpecError(f"invalid value {text!r}: {exc}", loc) from None
    kind = type(value)
    if kind is str:
        pass  # most scalars: names, expressions, words
    elif kind is float and not math.isfinite(value):
        value = text  # .nan / .inf are not numbers a spec can use; keep the text
    elif kind is int and (":" in text or not -_INT_BOUND < value < _INT_BOUND):
        _bounded_integer(value, text, loc)
    return YNode(value, loc, {}, event.style or None, text)


def _bounded_integer(value: int, text: str, loc: Location) -> None:
    """An integer as the parser would take it: at most MAX_DIGITS digits (a 400-digit value,
    or its hex, octal or binary form, would overflow every float), and never YAML 1.1's
    base-60 reading of 190:20:30."""
    if ":" in text:
        raise SpecError(
            f"'{text[:40]}' is a base-60 number to YAML 1.1 ({value}); quote it if it is text, "
            "or write the number in decimal",
            loc,
        )
    digits = int(abs(value).bit_length() * 0.30103) + 1
    if digits > MAX_DIGITS:
        raise SpecError(
            f"integer has about {digits} digits; numbers may have at most {MAX_DIGITS}", loc
        )


def _hint(problem: str, text: str, loc: Location) -> str:
    """What to do about PyYAML's commonest complaints, which name only the symptom."""
    line = text.splitlines()[loc.line - 1] if 0 < loc.line <= len(text.splitlines()) else ""
    if "\t" in line[: loc.column] or ("cannot start any token" in problem and "\t" in line):
        return " (a tab: indent with spaces)"
    if any(
        words in problem
        for words in (
            "expected key",
            "expected <block end>",
            "expected '-' indicator",
            "mapping values are not",
        )
    ):
        return " (check the indentation, and quote values that contain ': ')"
    return ""


_FLOW_STOP = re.compile("['\"#]")  # what starts a quote or a comment
_BRACKET = re.compile(r"[\[\]{}]")


def _flow_depth(text: str, file: str) -> None:
    """Refuse [[[[...]]]] nesting before PyYAML sees it: libyaml has a depth limit of its own
    (from 6.0.4), and ours must answer first, at the same place, whatever the version.

    A bracket counts unless it is in a comment (from '#' to the end of its line) or between
    quotes; the text is read a stretch at a time, from one quote or comment to the next."""
    depth = 0
    position = 0
    while True:
        stop = _FLOW_STOP.search(text, position)
        upto = len(text) if stop is None else stop.start()
        brackets = _BRACKET.findall(text, position, upto)
        for index, ch in enumerate(brackets):
            if ch in "[{":
                depth += 1
                if depth >= MAX_DEPTH:
                    offset = _nth_bracket(text, position, index)
                    raise SpecError(
                        f"spec is nested more than {MAX_DEPTH} levels deep",
                        _text_location(text, offset, file),
                    )
            elif depth:
                depth -= 1
        if stop is None:
            return
        # A comment ends at its line's end, a quote at the same quote character.
        close = text.find("\n" if text[upto] == "#" else text[upto], upto + 1)
        if close < 0:
            return
        position = close + 1


def _nth_bracket(text: str, position: int, index: int) -> int:
    """The offset of the bracket ``index`` places after ``position``."""
    for count, match in enumerate(_BRACKET.finditer(text, position)):
        if count == index:
            return match.start()
    raise AssertionError("fewer brackets than counted")


def load_tree(text: str, file: str, max_nodes: int | None = None) -> YNode:
    """Parse YAML text into a YNode tree, or raise SpecError at the offending place."""
    _flow_depth(text, file)
    limit = spec_limits()[1] if max_nodes is None else max_nodes
    # One frame per open collection: [value, location, key locations, pending key, its location]
    # (a sequence's frame has keys None).
    stack: list[list[Any]] = []
    root: YNode | None = None
    documents = 0
    count = 0
    loader = _LOADER(text)
    get_event = loader.get_event
    scalar_event, alias_event = yaml.ScalarEvent, yaml.AliasEvent
    start_events = (yaml.MappingStartEvent, yaml.SequenceStartEvent)
    end_events = (yaml.MappingEndEvent, yaml.SequenceEndEvent)
    mapping_start = yaml.MappingStartEvent
    try:
        # The loader's events one by one (yaml.parse adds a generator per event), scalars first:
        # they are most of a spec, and a 1 MB file of them must be refused in well under 5 s.
        while (event := get_event()) is not None:
            count += 1
            if count > limit:
                raise SpecError(
                    f"spec has more than {limit} YAML nodes"
                    + _size_hint("spec" if max_nodes is None else ""),
                    _mark(event.start_mark, file),
                )
            kind_of = type(event)
            if kind_of is scalar_event:
                node = _scalar(event, file)
            elif kind_of in end_events:
                frame = stack.pop()
                node = YNode(frame[0], frame[1], frame[2] if frame[2] is not None else {})
            elif kind_of in start_events:
                mark = event.start_mark
                loc = Location(file, mark.line + 1, mark.column + 1)
                if event.tag not in (None, "!") and event.tag not in _COLLECTION_TAGS:
                    raise SpecError(
                        f"YAML tag '{_short(event.tag)}' is not allowed; write plain values", loc
                    )
                if len(stack) >= MAX_DEPTH:
                    raise SpecError(f"spec is nested more than {MAX_DEPTH} levels deep", loc)
                if kind_of is mapping_start:
                    stack.append([{}, loc, {}, None, None])
                else:
                    stack.append([[], loc, None, None, None])
                continue
            elif kind_of is alias_event:
                raise SpecError(
                    "YAML aliases (*name) are not allowed in a spec; write the value out",
                    _mark(event.start_mark, file),
                )
            elif kind_of is yaml.DocumentStartEvent:
                documents += 1
                if documents > 1:
                    raise SpecError(
                        "a spec holds one YAML document; remove the second '---'",
                        _mark(event.start_mark, file),
                    )
                continue
            else:
                continue
            if not stack:
                root = node
                continue
            parent = stack[-1]
            keys = parent[2]
            if keys is None:
                parent[0].append(node)
            elif parent[3] is None:
                parent[3], parent[4] = _key(node, parent[0], keys), node.loc
            else:
                parent[0][parent[3]] = node
                keys[parent[3]] = parent[4]
                parent[3] = None
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        loc = _mark(mark, file) if mark else Location(file)
        problem = exc.problem or exc.context or "invalid YAML"
        raise SpecError(f"invalid YAML: {problem}{_hint(problem, text, loc)}", loc) from None
    except yaml.YAMLError as exc:  # reader errors: unacceptable characters
        position = getattr(exc, "position", 0)
        raise SpecError(
            f"invalid YAML: {getattr(exc, 'reason', exc)}",
            _text_location(text, int(position), file),
        ) from None
    finally:
        loader.dispose()
    if root is None:
        raise SpecError("the spec is empty", Location(file))
    return root


def _key(node: YNode, mapping: dict[str, YNode], keys: dict[str, Location]) -> str:
    """The key a scalar node gives the mapping it opens an entry of."""
    if not isinstance(node.value, (str, int, float, bool)):
        raise SpecError("a mapping key must be a plain name", node.loc)
    key = node.raw
    if key == "<<":
        raise SpecError(
            "YAML merge keys (<<) are not allowed in a spec; write the fields out", node.loc
        )
    if key in mapping:
        first = keys[key]
        raise SpecError(
            f"duplicate key '{key}' (first given at line {first.line}); remove one", node.loc
        )
    return key


def read_tree(path: str, limits: tuple[int, int] | None = None, kind: str = "spec") -> YNode:
    """Read a spec file into a YNode tree; ``limits`` (bytes, YAML nodes) bound another kind of
    file (an answers file: ``kind``) instead of a spec's."""
    from modelgen.files import note_input
    from modelgen.limits import activity

    limit, nodes = spec_limits() if limits is None else limits
    where = Location.whole(path)
    try:
        # A FIFO nobody writes to blocks in open(): the run's time limit says so.
        with (
            activity(
                "reading the file did not finish within {seconds} s (is it a FIFO or a "
                "device nobody writes to?)",
                where,
            ),
            open(path, "rb") as handle,
        ):
            note_input(path)
            data = handle.read(limit + 1)
    except FileNotFoundError:
        raise SpecError("no such file", where) from None
    except IsADirectoryError:
        folder = "; grade a folder with --answers-dir" if kind != "spec" else ""
        raise SpecError(f"is a folder, not {article(kind)} {kind} file{folder}", where) from None
    except OSError as exc:
        raise SpecError(
            f"cannot read the file: {(exc.strerror or str(exc)).lower()}", where
        ) from None
    if len(data) > limit:
        raise SpecError(
            f"file is larger than {limit} bytes, the limit for a spec"
            + _size_hint("spec" if limits is None else ""),
            Location.whole(path),
        )
    return load_tree(decode(data, path, limit), path, None if limits is None else nodes)


def article(word: str) -> str:
    return "an" if word[:1] in "aeiou" else "a"
