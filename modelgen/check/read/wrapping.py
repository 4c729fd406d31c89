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


# A dot over a letter (ẋ, ẍ, q̇): the letter's time derivative, as the primes write it.
_DOTTED = {"ẋ": ("x", 1), "ẍ": ("x", 2), "ẏ": ("y", 1), "ż": ("z", 1)}
_OVER = {"\u0307": 1, "\u0308": 2}
_DOTTED_NAME = re.compile(r"([A-Za-z])([\u0307\u0308])([A-Za-z0-9_]*)|([ẋẍẏż])([A-Za-z0-9_]*)")


def undotted(text: str) -> str:
    """ẋ1 -> x1', q̈ -> q''."""

    def primed(match: re.Match[str]) -> str:
        if match.group(1):
            return match.group(1) + match.group(3) + "'" * _OVER[match.group(2)]
        letter, primes = _DOTTED[match.group(4)]
        return letter + match.group(5) + "'" * primes

    return _DOTTED_NAME.sub(primed, text)


# Only blanks are taken off: any other control character stays, for the parser to refuse.
_BLANKS = " \t\r\n"


def unwrap(written: str) -> Unwrapped:
    text, offset, latex = undotted(written), 0, False
    changed = True
    while changed:
        changed = False
        stripped = text.strip(_BLANKS)
        offset += len(text) - len(text.lstrip(_BLANKS))
        text = stripped
        number = _NUMBER.search(text)
        if number and number.start() > 0:
            text, changed, latex = text[: number.start()].rstrip(_BLANKS), True, True
        if text and text[-1] in _STOPS and not text.endswith("..."):
            text, changed = text[:-1].rstrip(_BLANKS), True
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
