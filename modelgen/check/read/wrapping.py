"""Answers as they arrive from a document: $...$, \\[ \\], \\( \\), \\boxed{...}, a closing stop
and equation numbers (\\quad (8), \\tag{8}) around the answer itself are taken off; what is
left is where the answer's text starts (so a caret still lands under the student's text)."""

from __future__ import annotations

import re
from dataclasses import dataclass

from modelgen.errors import Location

_NUMBER = re.compile(r"(\\tag\*?\{[^{}]*\}|\\q?quad\s*\(\s*[0-9A-Za-z.]+\s*\))\s*$")
_PAIRS = (("$$", "$$"), ("$", "$"), ("\\[", "\\]"), ("\\(", "\\)"))
_BOXED = re.compile(r"\\boxed\s*\{")
_STOPS = ".,;"


@dataclass(frozen=True)
class Unwrapped:
    text: str
    offset: int  # where the text starts in what was written
    latex: bool  # the wrapping was LaTeX's

    def at(self, written: str, loc: Location) -> Location:
        """Where the text starts, when it starts on the line ``loc`` is on."""
        return loc.shifted(self.offset) if "\n" not in written[: self.offset] else loc


def unwrap(written: str) -> Unwrapped:
    text, offset, latex = written, 0, False
    changed = True
    while changed:
        changed = False
        stripped = text.strip()
        offset += len(text) - len(text.lstrip())
        text = stripped
        number = _NUMBER.search(text)
        if number and number.start() > 0:
            text, changed, latex = text[: number.start()].rstrip(), True, True
        if text and text[-1] in _STOPS and not text.endswith("..."):
            text, changed = text[:-1].rstrip(), True
        for opening, closing in _PAIRS:
            fits = len(text) > len(opening) + len(closing)
            if fits and text.startswith(opening) and text.endswith(closing):
                text = text[len(opening) : -len(closing)]
                offset += len(opening)
                changed = latex = True
                break
        boxed = _BOXED.match(text)
        if boxed and text.endswith("}") and _balanced(text[boxed.end() : -1]):
            offset += boxed.end()
            text, changed, latex = text[boxed.end() : -1], True, True
    return Unwrapped(text, offset, latex)


def _balanced(text: str) -> bool:
    depth = 0
    for ch in text:
        depth += {"{": 1, "}": -1}.get(ch, 0)
        if depth < 0:
            return False
    return depth == 0
