"""A rendered report as plain data (sections of lines and tables), so that the CLI can style
it with rich on a terminal and print it unstyled when piped, from one source."""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class Table:
    header: tuple[str, ...]
    rows: tuple[tuple[str, ...], ...]


@dataclass(frozen=True)
class Lines:
    lines: tuple[str, ...]
    math: bool = False  # equations: shown indented and highlighted


Block = Table | Lines


@dataclass(frozen=True)
class Section:
    title: str
    blocks: tuple[Block, ...]


def plain(sections: list[Section]) -> str:
    """The document as plain text, identical on every run."""
    out: list[str] = []
    for section in sections:
        if out:
            out.append("")
        out.append(section.title)
        out.append("=" * len(section.title))
        for block in section.blocks:
            if isinstance(block, Table):
                out.extend(table_lines(block))
            else:
                indent = "    " if block.math else ""
                out.extend(indent + line if line else "" for line in block.lines)
    return "\n".join(out) + "\n"


def table_lines(table: Table) -> list[str]:
    widths = [
        max(len(row[i]) for row in (table.header, *table.rows)) for i in range(len(table.header))
    ]

    def line(cells: tuple[str, ...]) -> str:
        return "  ".join(cell.ljust(width) for cell, width in zip(cells, widths)).rstrip()

    return [line(table.header), "  ".join("-" * w for w in widths), *map(line, table.rows)]
