"""The LaTeX tokenizer: raw tokens (commands, letters, numbers, symbols) with their offsets, and
the helpers that read short runs of them (the d^n of a derivative, the span of each letter)."""

from __future__ import annotations

import re

from modelgen.errors import ExprError
from modelgen.expr.tokens import GREEK, MAX_TOKENS, odd_character

RAW = re.compile(
    r"(?P<ws>[ \t\r\n]+|\\[,;:! ]|~|\\q?quad(?![A-Za-z]))"
    r"|(?P<cmd>\\(?:[A-Za-z]+|\\|[{}|]))"
    r"|(?P<num>[0-9]+\.[0-9]+|\.[0-9]+|[0-9]+)"
    r"|(?P<letter>[A-Za-zα-ωΑ-Ω])"
    r"|(?P<sym>[-+*/=()\[\]{}^_',&|]|′|″)"
)


class Raw:
    __slots__ = ("end", "kind", "start", "text")

    def __init__(self, kind: str, text: str, start: int, end: int) -> None:
        self.kind, self.text, self.start, self.end = kind, text, start, end


def lex(source: str) -> list[Raw]:
    raws: list[Raw] = []
    pos = 0
    while pos < len(source):
        match = RAW.match(source, pos)
        if match is None:
            ch = source[pos]
            plain = ch.isascii() and ch.isprintable()
            reason = f"unexpected character {ch!r} in LaTeX" if plain else odd_character(ch)
            raise ExprError(reason, source, pos, pos + 1)
        kind = match.lastgroup or ""
        raws.append(Raw(kind, match.group(), pos, match.end()))
        pos = match.end()
        if len(raws) > 4 * MAX_TOKENS:
            raise ExprError(
                f"expression has more than {MAX_TOKENS} tokens; split it or simplify it",
                source,
                match.start(),
                pos,
            )
    raws.append(Raw("end", "", len(source), len(source)))
    return raws


def letter(text: str) -> str:
    return GREEK.get(text, text)


def d_prefix(raws: list[Raw]) -> tuple[int, list[Raw]]:
    """'d', 'd^2', 'd^{2}', '\\mathrm{d}' at the front: (order, the rest); (0, raws) if none."""
    items = list(raws)
    if items[:4] and [r.text for r in items[:4]] == ["\\mathrm", "{", "d", "}"]:
        items = [items[2], *items[4:]]
    if not items or items[0].text != "d":
        return 0, raws
    rest = items[1:]
    order = 1
    if rest and rest[0].text == "^":
        if len(rest) > 1 and rest[1].kind == "num":
            order, rest = int(rest[1].text), rest[2:]
        elif (
            len(rest) > 3 and rest[1].text == "{" and rest[2].kind == "num" and rest[3].text == "}"
        ):
            order, rest = int(rest[2].text), rest[4:]
        else:
            return 0, raws
    if not 1 <= order <= 9:
        return 0, raws
    return order, rest


def dt_order(raws: list[Raw]) -> int:
    """'dt', 'dt^2', 'dt^{2}', '\\mathrm{d}t': the order of the denominator of d^n q/dt^n."""
    order, rest = d_prefix(raws)
    if order != 1 or not rest or rest[0].text != "t":
        return 0
    power = [r.text for r in rest[1:]]
    if not power:
        return 1
    if len(power) == 2 and power[0] == "^" and power[1].isdigit():
        return int(power[1])
    if (
        len(power) == 4
        and power[0] == "^"
        and power[1] == "{"
        and power[2].isdigit()
        and power[3] == "}"
    ):
        return int(power[2])
    return 0


def split_known(text: str, known: set[str]) -> list[str]:
    """The fewest declared names (and numbers) that spell ``text``; ``[text]`` if none do."""
    if text in known or len(text) > 40:
        return [text]
    best: list[list[str] | None] = [None] * (len(text) + 1)
    best[0] = []
    for end in range(1, len(text) + 1):
        for begin in range(end):
            head = best[begin]
            if head is None:
                continue
            piece = text[begin:end]
            if piece in known or piece.isdigit():
                candidate = [*head, piece]
                current = best[end]
                if current is None or len(candidate) < len(current):
                    best[end] = candidate
    result = best[len(text)]
    return result if result and len(result) > 1 else [text]


def offsets(raws: list[Raw]) -> list[tuple[int, int]]:
    """Source span of each character of a run (a Greek letter is one character, many names)."""
    spans = []
    for raw in raws:
        text = letter(raw.text) if raw.kind == "letter" else raw.text
        if raw.kind == "letter":
            spans.extend([(raw.start, raw.end)] * len(text))
        else:
            spans.extend((raw.start + i, raw.start + i + 1) for i in range(len(text)))
    return spans


def place(
    pieces: list[str], spans: list[tuple[int, int]], raws: list[Raw]
) -> list[tuple[str, int, int]]:
    placed = []
    position = 0
    for piece in pieces:
        # A subscripted last piece (k_1) is longer than the letters it covers.
        width = min(len(piece), len(spans) - position) if spans else 0
        begin = spans[min(position, len(spans) - 1)][0]
        finish = spans[min(position + max(width, 1), len(spans)) - 1][1]
        placed.append((piece, begin, finish))
        position += len(piece)
    return placed
