"""Errors that point at the user's text: every one carries a Location and prints as FILE:LINE:COL."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Location:
    """A place in the user's text; line and column count from 1. Line 0 is the file as a whole
    (it is missing, unreadable or too large), or a flag, an argument or an environment variable,
    which have no lines and columns: it prints as the name alone."""

    file: str
    line: int = 1
    column: int = 1

    @classmethod
    def whole(cls, file: str) -> Location:
        return cls(file, 0, 0)

    def shifted(self, columns: int) -> Location:
        return Location(self.file, self.line, self.column + columns)

    def __str__(self) -> str:
        return f"{self.file}:{self.line}:{self.column}" if self.line else self.file


class ModelgenError(Exception):
    """The root of every error modelgen reports to a user (exit code 2 at the CLI)."""

    def __init__(self, message: str, location: Location | None = None, excerpt: str = "") -> None:
        super().__init__(message)
        self.message = message
        self.location = location
        # Source line and caret, shown under the message for syntax errors.
        self.excerpt = excerpt

    def render(self) -> str:
        where = f"{self.location}: " if self.location else ""
        head = f"{where}error: {self.message}"
        return f"{head}\n{self.excerpt}" if self.excerpt else head

    def __str__(self) -> str:
        return self.render()


class SpecError(ModelgenError):
    """A problem with a spec file: its YAML, its structure or its physics."""


class ExprError(ModelgenError):
    """A problem with an expression a user wrote: syntax, unknown name, or a bound exceeded.

    ``offset`` and ``end`` are character offsets into ``source``; the spec loader turns them into
    a file location once it knows where the expression sits in the file.
    """

    def __init__(
        self,
        message: str,
        source: str = "",
        offset: int = 0,
        end: int | None = None,
        location: Location | None = None,
        syntax: bool = True,
    ) -> None:
        self.source = source
        self.offset = offset
        self.end = offset + 1 if end is None else max(end, offset + 1)
        # A syntax error shows its source with a caret; in a spec file, a name error needs
        # only its line and column.
        self.syntax = syntax
        excerpt = caret_excerpt(source, offset, self.end) if syntax or location is None else ""
        super().__init__(message, location, excerpt)

    def at(self, base: Location | None) -> ExprError:
        """The same error, located in a file: ``base`` is where the expression text starts."""
        if base is None:
            return self
        if not base.line:
            # A flag's value is in no file the user can open: the error names the flag alone
            # and shows the value with a caret under the place.
            return ExprError(self.message, self.source, self.offset, self.end, base, True)
        line_start = self.source.rfind("\n", 0, self.offset) + 1
        line_no = self.source.count("\n", 0, self.offset)
        column = self.offset - line_start
        where = (
            Location(base.file, base.line + line_no, column + 1)
            if line_no
            else base.shifted(column)
        )
        return ExprError(self.message, self.source, self.offset, self.end, where, self.syntax)


class ErrorList(ModelgenError):
    """Several errors found in one pass; rendered one per line, in file order."""

    def __init__(self, errors: list[ModelgenError]) -> None:
        def key(error: ModelgenError) -> tuple[str, int, int]:
            loc = error.location
            return (loc.file, loc.line, loc.column) if loc else ("", 0, 0)

        self.errors = sorted(errors, key=key)
        super().__init__(
            self.errors[0].message if self.errors else "no errors",
            self.errors[0].location if self.errors else None,
        )

    def render(self) -> str:
        return "\n".join(error.render() for error in self.errors)


def caret_excerpt(source: str, offset: int, end: int) -> str:
    """The source line holding ``offset`` with carets under ``offset..end`` (kept short)."""
    if not source:
        return "    \n    ^"
    line_start = source.rfind("\n", 0, offset) + 1
    line_end = source.find("\n", offset)
    line_end = len(source) if line_end < 0 else line_end
    line = source[line_start:line_end]
    column = offset - line_start
    width = max(1, min(end, line_end) - offset)
    # Long lines are cut to a window around the caret so one error stays readable.
    if len(line) > 100:
        left = max(0, column - 50)
        line = (
            ("..." if left else "")
            + line[left : left + 100]
            + ("..." if left + 100 < len(line) else "")
        )
        column = column - left + (3 if left else 0)
        width = min(width, 100)
    printable = "".join(ch if ch.isprintable() else "?" for ch in line)
    return f"    {printable}\n    {' ' * column}{'^' * width}"


_CONTROLS = {i: ascii(chr(i))[1:-1] for i in [*range(0x20), *range(0x7F, 0xA0)]}
_CONTROLS.update({0x2028: "\\u2028", 0x2029: "\\u2029", 0x202E: "\\u202e", 0x200E: "\\u200e"})


def printable(text: str) -> str:
    """User text safe to echo to a terminal: every control character (escape sequences, a
    carriage return that would forge a line, a bidirectional override) written as its escape."""
    return text.translate(_CONTROLS)


def closest(name: str, candidates: list[str] | tuple[str, ...] | set[str]) -> str | None:
    """The known name closest to a misspelt one, if any is close enough to suggest."""
    import difflib

    matches = difflib.get_close_matches(name, sorted(candidates), n=1, cutoff=0.6)
    return matches[0] if matches else None


def did_you_mean(name: str, candidates: list[str] | tuple[str, ...] | set[str]) -> str:
    guess = closest(name, candidates)
    return f"; did you mean '{guess}'?" if guess else ""
