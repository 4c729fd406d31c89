"""The tokenizer of the plain expression syntax: numbers, names, operators and primes.

A Greek letter in a name stands for its name (θ is theta); ″ is two primes. The limits here
(length, tokens, nesting, digits) bound the work any one expression can ask for.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from modelgen.ascii_notation import GREEK_NAMES
from modelgen.errors import ExprError

MAX_LENGTH = 20_000
MAX_TOKENS = 2_000
MAX_DEPTH = 60
MAX_DIGITS = 60

# The Greek letters by name (one table, in the bottom layer); λ reads as lambda_, since
# `lambda` is a word the syntax keeps for itself.
GREEK = {**GREEK_NAMES, "λ": "lambda_"}


@dataclass(frozen=True)
class Token:
    kind: str  # num, name, op, prime, end
    text: str
    start: int
    end: int


# Only ASCII digits are digits and only ASCII blanks are space: Python's \d would read '1١' as
# 11 and '１.５' as 1.5, and its \s takes the control character \x1c for a space.
_TOKEN = re.compile(
    r"(?P<ws>[ \t\r\n]+)"
    r"|(?P<num>(?:[0-9]+\.?[0-9]*|\.[0-9]+)(?:[eE][+-]?[0-9]+)?)"
    r"|(?P<name>[A-Za-z_α-ωΑ-Ω][A-Za-z0-9_α-ωΑ-Ω]*)"
    r"|(?P<op>\*\*|[-+*/^(),;=\[\]])"
    r"|(?P<prime>['′″])"
)


def tokenize(source: str) -> list[Token]:
    if len(source) > MAX_LENGTH:
        raise ExprError(
            f"expression is {len(source)} characters long; the limit is {MAX_LENGTH}", source, 0, 1
        )
    tokens: list[Token] = []
    pos = 0
    while pos < len(source):
        ch = source[pos]
        match = _TOKEN.match(source, pos)
        if match is None:
            word = source[pos : pos + 4]
            if word.lower() in _YAML_SPECIAL:  # .inf, .NaN: YAML's, not a number here
                meaning = _YAML_SPECIAL[word.lower()]
                raise ExprError(
                    f"{word} ({meaning} in YAML) is not a number here: give a finite number",
                    source,
                    pos,
                    pos + 4,
                )
            raise ExprError(_bad_character(ch), source, pos, pos + 1)
        kind = match.lastgroup or ""
        text = match.group()
        if kind == "prime":
            # ″ is a double prime; normalise both to ASCII apostrophes.
            text = "''" if text == "″" else "'"
        if kind == "name":
            # Greek letters stand for their names: θ is theta, b_θ is b_theta.
            text = "".join(GREEK.get(ch, ch) for ch in text)
        if kind != "ws":
            if kind == "name" and text.startswith("__"):
                raise ExprError(
                    f"'{text}' is not a valid name: names may not start with '__'",
                    source,
                    pos,
                    match.end(),
                )
            tokens.append(Token(kind, text, pos, match.end()))
            if len(tokens) > MAX_TOKENS:
                raise ExprError(
                    f"expression has more than {MAX_TOKENS} tokens; split it or simplify it",
                    source,
                    pos,
                    match.end(),
                )
        pos = match.end()
    tokens.append(Token("end", "", len(source), len(source)))
    return tokens


_YAML_SPECIAL = {".inf": "infinity", ".nan": "not a number"}


def _bad_character(ch: str) -> str:
    if ch in '"`':
        return f"unexpected {ch!r}: strings are not part of an expression"
    if ch == ".":
        return "unexpected '.': attribute access is not part of an expression"
    if ch in "{}\\":
        return f"unexpected {ch!r}: LaTeX is accepted only in answers (use --latex)"
    if ch == "\x00":
        return "unexpected NUL byte in expression"
    return odd_character(ch)


def odd_character(ch: str) -> str:
    """Why a character that no expression holds is refused: a digit that is not ASCII, a
    control character, or another letter or sign that is not ASCII."""
    import unicodedata

    if unicodedata.category(ch) == "Nd":
        return (
            f"{ch!r} (U+{ord(ch):04X} {unicodedata.name(ch, 'DIGIT')}) is not an ASCII digit: "
            "write numbers with the digits 0-9"
        )
    if unicodedata.category(ch) in ("Cc", "Zl", "Zp") or (ch.isspace() and ch != " "):
        return f"unexpected control character {ch!r} (U+{ord(ch):04X})"
    if not ch.isascii():
        return (
            f"unexpected character {ch!r} (U+{ord(ch):04X}): names must be ASCII letters, "
            "digits and '_'"
        )
    return f"unexpected character {ch!r}"
