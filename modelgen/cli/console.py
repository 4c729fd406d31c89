"""Rich styling of a rendered document for a terminal."""

from __future__ import annotations

from rich.console import Console
from rich.table import Table as RichTable
from rich.text import Text

from modelgen.render.document import Lines, Section, Table


def print_sections(sections: list[Section]) -> None:
    console = Console(highlight=False, soft_wrap=True)
    for index, section in enumerate(sections):
        if index:
            console.print()
        console.rule(Text(section.title, style="bold"), align="left")
        for block in section.blocks:
            if isinstance(block, Table):
                table = RichTable(show_edge=False, header_style="bold", pad_edge=False)
                for column in block.header:
                    table.add_column(column)
                for row in block.rows:
                    table.add_row(*(Text(cell) for cell in row))
                console.print(table)
            elif isinstance(block, Lines):
                for line in block.lines:
                    if block.math:
                        console.print(Text("    " + line, style="bold cyan"))
                    else:
                        console.print(Text(line))
