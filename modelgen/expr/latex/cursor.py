"""The reader's cursor over raw LaTeX tokens: lookahead, counted output tokens, errors.

``Cursor`` declares the grammar's recursive entry points (a factor, a sequence up to a stop, a
braced argument, a bracketed group, an exponent, a function call) that the constructs and the
names it reads call back into; ``reader.LatexReader`` defines them.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Iterable

from modelgen.errors import ExprError
from modelgen.expr.latex.tokens import Raw, lex
from modelgen.expr.tokens import MAX_TOKENS, Token

Factor = list[Token]


class Cursor(ABC):
    """Raw LaTeX tokens in, plain-syntax tokens out (at most MAX_TOKENS of them)."""

    def __init__(self, source: str, known: Iterable[str], raws: list[Raw] | None = None) -> None:
        self.source = source
        self.known = set(known) | {"t", "pi"}
        self.raws = lex(source) if raws is None else raws
        self.index = 0
        self.depth = 0
        self.count = 0

    # ----- raw token access ----------------------------------------------------------------
    def peek(self, skip_ws: bool = True) -> Raw:
        index = self.index
        while skip_ws and self.raws[index].kind == "ws":
            index += 1
        return self.raws[index]

    def advance(self) -> Raw:
        """The next token past white space; at the end, the end token again (never past it)."""
        while self.raws[self.index].kind == "ws":
            self.index += 1
        raw = self.raws[self.index]
        if raw.kind != "end":
            self.index += 1
        return raw

    def error(self, message: str, raw: Raw) -> ExprError:
        return ExprError(message, self.source, raw.start, max(raw.end, raw.start + 1))

    def token(self, kind: str, text: str, start: int, end: int) -> Token:
        self.count += 1
        if self.count > MAX_TOKENS:
            raise ExprError(
                f"expression has more than {MAX_TOKENS} tokens; split it or simplify it",
                self.source,
                start,
                max(end, start + 1),
            )
        return Token(kind, text, start, end)

    def op(self, text: str, raw: Raw) -> Token:
        return self.token("op", text, raw.start, raw.end)

    def call_tokens(self, function: str, start: Raw, inner: list[Token], end: Raw) -> Factor:
        if not inner:
            raise self.error(f"{function}() needs an argument", start)
        name = self.token("name", function, start.start, start.end)
        return [
            name,
            self.token("op", "(", start.end, start.end),
            *inner,
            self.token("op", ")", end.start, end.end),
        ]

    def braced_raws(self) -> list[Raw] | None:
        raw = self.peek()
        if raw.text != "{":
            return None
        self.advance()
        inside: list[Raw] = []
        level = 0
        while True:
            raw = self.raws[self.index]
            self.index += 1
            if raw.kind == "end":
                self.index -= 1  # stay on the end token: the next peek must not run past it
                return None
            if raw.text == "{":
                level += 1
            elif raw.text == "}":
                if level == 0:
                    return inside
                level -= 1
            if raw.kind != "ws":
                inside.append(raw)

    # ----- the recursive entry points -----------------------------------------------------
    @abstractmethod
    def factor(self) -> Factor:
        """One factor: a number, a run of names, a group, a command."""

    @abstractmethod
    def sequence(self, stops: frozenset[str]) -> list[Token]:
        """Tokens up to (not including) a stop."""

    @abstractmethod
    def braced(self, what: str) -> list[Token]:
        """A {...} argument, or the single next token."""

    @abstractmethod
    def group(self, open_raw: Raw, close: str) -> list[Token]:
        """A bracketed group as a parenthesised factor."""

    @abstractmethod
    def exponent(self, caret: Raw) -> list[Token]:
        """The exponent after a '^'."""

    @abstractmethod
    def operator(self, raw: Raw) -> str | None:
        """The plain-syntax operator a raw token stands for, if any."""

    @abstractmethod
    def function(self, function: str, raw: Raw) -> Factor:
        """A function call written in LaTeX's ways."""
