"""The closed vocabulary of classification answers (Lecture 2, §7), with its synonyms.

"nonlinear, time-invariant", "LTI", "linear time-varying", "non-smooth nonlinear", "second
order": each phrase sets attributes; a word outside the vocabulary is an error with a caret.
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from modelgen.errors import ExprError, did_you_mean

# phrase (words joined by one space, lower case) -> attributes it states
PHRASES: dict[str, dict[str, object]] = {
    "lti": {"linear": True, "time_invariant": True},
    "linear time invariant": {"linear": True, "time_invariant": True},
    "ltv": {"linear": True, "time_invariant": False},
    "linear time varying": {"linear": True, "time_invariant": False},
    "linear time variant": {"linear": True, "time_invariant": False},
    "linear": {"linear": True},
    "nonlinear": {"linear": False},
    "non linear": {"linear": False},
    "time invariant": {"time_invariant": True},
    "invariant": {"time_invariant": True},
    "time independent": {"time_invariant": True},
    "stationary": {"time_invariant": True},
    "constant coefficient": {"time_invariant": True},
    "constant coefficients": {"time_invariant": True},
    "autonomous": {"time_invariant": True},
    "time varying": {"time_invariant": False},
    "time variant": {"time_invariant": False},
    "time dependent": {"time_invariant": False},
    "nonstationary": {"time_invariant": False},
    "non stationary": {"time_invariant": False},
    "varying coefficient": {"time_invariant": False},
    "ti": {"time_invariant": True},
    "tv": {"time_invariant": False},
    "lti system": {"linear": True, "time_invariant": True},
    "affine": {"linear": True},
    "linear with constant forcing": {"linear": True},
    "linear with a constant forcing": {"linear": True},
    "smooth": {"smooth": True},
    "nonsmooth": {"smooth": False},
    "non smooth": {"smooth": False},
    "discontinuous": {"smooth": False},
    "piecewise": {"smooth": False},
    # order 0: no derivative (a resistive circuit's algebraic model)
    "static": {"order": 0},
    "algebraic": {"order": 0},
    "memoryless": {"order": 0},
}
ORDINALS = {
    "first": 1,
    "second": 2,
    "third": 3,
    "fourth": 4,
    "fifth": 5,
    "sixth": 6,
    "1st": 1,
    "2nd": 2,
    "3rd": 3,
    "4th": 4,
    "5th": 5,
    "6th": 6,
    "one": 1,
    "two": 2,
    "three": 3,
    "four": 4,
    "zero": 0,
    "zeroth": 0,
    "0th": 0,
}
FILLER = {
    "and",
    "model",
    "system",
    "ode",
    "equation",
    "it",
    "is",
    "a",
    "an",
    "the",
    "but",
    "order",
    "ordinary",
    "differential",
}
ATTRIBUTES = ("linear", "time_invariant", "smooth", "order")
_WORD = re.compile(r"[A-Za-z0-9]+")
_LONGEST = max(len(p.split()) for p in PHRASES)
_LEADING = {p.split()[0] for p in PHRASES if " " in p} - set(PHRASES)


@dataclass(frozen=True)
class Claims:
    """What a classification answer states; None where it says nothing. ``ignored``: words of
    a sentence that state nothing ("linear because every term is first degree")."""

    linear: bool | None = None
    time_invariant: bool | None = None
    smooth: bool | None = None
    order: int | None = None
    ignored: tuple[str, ...] = ()

    def get(self, attribute: str) -> object:
        return getattr(self, attribute)


def parse_classification(text: str) -> Claims:
    words = [(m.group().lower(), m.start(), m.end()) for m in _WORD.finditer(text)]
    if not words:
        raise ExprError(
            "empty classification; say e.g. 'linear, time-invariant'", text, 0, max(1, len(text))
        )
    claims: dict[str, object] = {}
    where: dict[str, tuple[int, int]] = {}
    ignored: list[str] = []
    # A sentence (a word outside the vocabulary): its claims are read by their keywords and
    # the rest reported; an ordinal then counts only next to "order" ("first degree" is none).
    sentence = _is_sentence(words)
    index = 0
    while index < len(words):
        negated = words[index][0] in _NEGATIONS and index + 1 < len(words)
        start_at = index + 1 if negated else index
        sizes = list(range(min(_LONGEST, len(words) - start_at), 0, -1))
        if negated:
            # "not linear, time-invariant" negates "linear", not "linear time invariant".
            single = [
                size
                for size in sizes
                if len(
                    PHRASES.get(" ".join(w for w, _, _ in words[start_at : start_at + size]), ())
                )
                == 1
            ]
            sizes = single + [size for size in sizes if size not in single]
        for size in sizes:
            phrase = " ".join(w for w, _, _ in words[start_at : start_at + size])
            if phrase in PHRASES and negated and len(PHRASES[phrase]) > 1:
                raise ExprError(
                    f"'{text[words[index][1] : words[start_at + size - 1][2]]}' is ambiguous: "
                    "say which attribute does not hold, as in 'nonlinear, time-invariant'",
                    text,
                    words[index][1],
                    words[start_at + size - 1][2],
                )
            if phrase in PHRASES:
                span = (words[index][1], words[start_at + size - 1][2])
                for attribute, value in PHRASES[phrase].items():
                    _claim(claims, where, attribute, not value if negated else value, span, text)
                index = start_at + size
                break
        else:
            word, start, end = words[index]
            after = words[index + 1][0] if index + 1 < len(words) else ""
            if (word in ORDINALS or word.isdigit()) and (not sentence or after == "order"):
                order = ORDINALS[word] if word in ORDINALS else int(word[:3])
                _claim(claims, where, "order", order, (start, end), text)
            elif sentence and word not in FILLER:
                ignored.append(text[start:end])
            elif word not in FILLER:
                known = sorted({*PHRASES, *ORDINALS})
                if word in _LEADING and index + 1 < len(words):
                    # "time variing": the misspelling is in the phrase, so judge it whole.
                    word, end = f"{word} {words[index + 1][0]}", words[index + 1][2]
                hint = did_you_mean(word, known) or (
                    "; use words such as linear, nonlinear, time-invariant, time-varying, "
                    "smooth, nonsmooth, LTI"
                )
                raise ExprError(f"unknown classification term '{word}'{hint}", text, start, end)
            index += 1
    if sentence and not claims:
        # Nothing read: the first word that is no term is the one to show.
        word, start, end = next(w for w in words if w[0] not in FILLER)
        raise ExprError(
            f"unknown classification term '{word}'; use words such as linear, nonlinear, "
            "time-invariant, time-varying, smooth, nonsmooth, LTI",
            text,
            start,
            end,
        )
    return Claims(**claims, ignored=tuple(ignored))  # type: ignore[arg-type]


_NEGATIONS = {"not", "no", "isn"}


def _is_sentence(words: list[tuple[str, int, int]]) -> bool:
    """More than the vocabulary: three or more words of which one is no term of it."""
    known = {w for p in PHRASES for w in p.split()} | set(ORDINALS) | FILLER | _NEGATIONS
    return len(words) >= 3 and any(
        w not in known and not w.isdigit() and not _near(w, known) for w, _, _ in words
    )


def _near(word: str, known: set[str]) -> bool:
    """A misspelling of a term ('time variing'): an error to report, not a word to ignore."""
    return bool(did_you_mean(word, sorted(known)))


def _claim(
    claims: dict[str, object],
    where: dict[str, tuple[int, int]],
    attribute: str,
    value: object,
    span: tuple[int, int],
    text: str,
) -> None:
    if attribute in claims and claims[attribute] != value:
        first = where[attribute]
        raise ExprError(
            f"contradictory classification: '{text[first[0] : first[1]]}' and "
            f"'{text[span[0] : span[1]]}'",
            text,
            span[0],
            span[1],
        )
    claims[attribute] = value
    where.setdefault(attribute, span)


def parse_order(text: str) -> int:
    """'2', 'second', '2nd order', 'second-order' -> 2."""
    words = [(m.group().lower(), m.start(), m.end()) for m in _WORD.finditer(text)]
    values = [
        ORDINALS[w] if w in ORDINALS else (int(w) if w.isdigit() and len(w) <= 3 else None)
        for w, _, _ in words
        if w not in FILLER
    ]
    # Between the words only spaces, hyphens joining words (second-order) and a closing stop:
    # "-2" and "2²" are not the order 2.
    stray = _ORDER_STRAY.search(_WORD.sub("w", text.strip().rstrip(".")))
    if len(values) == 1 and values[0] is not None and values[0] >= 0 and stray is None:
        return values[0]
    return _bad_order(text, words)


_ORDER_STRAY = re.compile(r"[^w\s-]|^-|-$|-(?=\s)|(?<=\s)-")


def _bad_order(text: str, words: list[tuple[str, int, int]]) -> int:
    start, end = (words[0][1], words[-1][2]) if words else (0, max(1, len(text)))
    raise ExprError(
        "an order is a whole number (2, or 0 for a static model) or a word (second)",
        text,
        start,
        end,
    )
