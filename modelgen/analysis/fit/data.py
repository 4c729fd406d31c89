"""Measured data for a fit: a CSV file with a header row, a time column and one column for each
input, disturbance and output it measures; every error names ``file:line:col``.

Lines starting with ``#`` and blank lines are skipped. Time must increase strictly (the
sampling may be uneven); every cell must be a finite number. The file is read up to a bounded
size (``MAX_BYTES``) so that no file can exhaust memory.
"""

from __future__ import annotations

import math
import os
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

from modelgen.errors import Location, ModelgenError

MAX_BYTES = 64 * 1024 * 1024
MAX_ROWS = 1_000_000


class DataError(ModelgenError):
    """A problem with a data file, located at its line and column."""


@dataclass(frozen=True)
class Measured:
    """The columns a fit uses, by the model's names; ``t`` strictly increasing."""

    source: str
    t: tuple[float, ...]
    signals: Mapping[str, tuple[float, ...]]  # inputs and disturbances, by name
    outputs: Mapping[str, tuple[float, ...]]  # measured outputs, by name
    lines: tuple[int, ...]  # the file line of each sample, for errors


def read_text(path: str) -> str:
    """The file's text, refused when it is missing, a folder, too large or not UTF-8."""
    if not path.strip():
        raise DataError("the data file's name is empty; give a CSV file", Location.whole("DATA"))
    where = Location.whole(path)  # the file as a whole: it has no line to point at
    try:
        if os.path.isdir(path):
            raise DataError("this is a folder, not a CSV file", where)
        with open(path, "rb") as stream:
            data = stream.read(MAX_BYTES + 1)
    except OSError as error:
        reason = (error.strerror or str(error)).lower()
        raise DataError(f"cannot read the data file: {reason}", where) from None
    if len(data) > MAX_BYTES:
        raise DataError(f"the data file is larger than {MAX_BYTES // 2**20} MB", where)
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError as error:
        line = data[: error.start].count(b"\n") + 1
        raise DataError("the data file is not UTF-8 text", Location(path, line)) from None


def read_measured(
    path: str,
    text: str,
    time: str,
    signals: Sequence[str],
    outputs: Sequence[str],
    columns: Mapping[str, str],
    optional: Sequence[str] = (),
) -> Measured:
    """The samples of ``text`` (read from ``path``): the time column ``time`` and the columns of
    ``signals`` and ``outputs``, each under its own name or the name ``columns`` maps it to.
    A signal of ``optional`` (a disturbance) and all but one output may be absent."""
    rows = [
        (number, line)
        for number, line in enumerate(text.splitlines(), start=1)
        if line.strip() and not line.lstrip().startswith("#")
    ]
    if not rows:
        raise DataError("the data file is empty; it needs a header row and samples", Location(path))
    header_line, header = rows[0]
    names = [cell.strip() for cell in header.split(",")]
    starts = _cell_starts(header)
    seen: dict[str, int] = {}
    for index, name in enumerate(names):
        if name in seen:
            raise DataError(
                f"the column '{name}' appears twice", Location(path, header_line, starts[index] + 1)
            )
        seen[name] = index

    def column_of(quantity: str) -> int | None:
        return seen.get(columns.get(quantity, quantity))

    def missing(quantity: str, what: str) -> DataError:
        wanted = columns.get(quantity, quantity)
        return DataError(
            f"no column '{wanted}' for the {what} {quantity}; the header has "
            f"{', '.join(names)} (name a column with --column {quantity}=NAME)",
            Location(path, header_line),
        )

    time_index = column_of("t") if time == "t" else seen.get(time)
    if time_index is None:
        raise missing("t", "time")
    wanted: dict[str, int] = {}
    for name in signals:
        found = column_of(name)
        if found is None and name not in optional:
            raise missing(name, "input")
        if found is not None:
            wanted[name] = found
    measured_outputs = {name: column_of(name) for name in outputs}
    present = {name: index for name, index in measured_outputs.items() if index is not None}
    if not present:
        raise missing(outputs[0], "output") if outputs else DataError("the model has no output")
    body = rows[1:]
    if len(body) > MAX_ROWS:
        raise DataError(f"the data file has more than {MAX_ROWS} samples", Location(path))
    table: list[list[float]] = []
    for number, line in body:
        cells = line.split(",")
        cell_starts = _cell_starts(line)
        if len(cells) != len(names):
            raise DataError(
                f"this row has {len(cells)} cells; the header has {len(names)}",
                Location(path, number),
            )
        table.append(
            [
                _number(cells[i], Location(path, number, cell_starts[i] + 1))
                for i in sorted({time_index, *wanted.values(), *present.values()})
            ]
        )
    order = sorted({time_index, *wanted.values(), *present.values()})
    position = {index: k for k, index in enumerate(order)}
    lines = tuple(number for number, _ in body)
    times = [row[position[time_index]] for row in table]
    for k in range(1, len(times)):
        if not times[k] > times[k - 1]:
            starts_k = _cell_starts(body[k][1])
            raise DataError(
                f"time must increase from sample to sample: {times[k]:g} follows {times[k - 1]:g}",
                Location(path, lines[k], starts_k[time_index] + 1),
            )
    return Measured(
        path,
        tuple(times),
        {name: tuple(row[position[i]] for row in table) for name, i in wanted.items()},
        {name: tuple(row[position[i]] for row in table) for name, i in present.items()},
        lines,
    )


def _cell_starts(line: str) -> list[int]:
    """The 0-based offset of each cell's first non-blank character."""
    starts, offset = [], 0
    for cell in line.split(","):
        starts.append(offset + len(cell) - len(cell.lstrip()))
        offset += len(cell) + 1
    return starts


def _number(cell: str, where: Location) -> float:
    text = cell.strip()
    try:
        value = float(text)
    except ValueError:
        shown = text if len(text) <= 40 else text[:40] + "..."
        raise DataError(f"'{shown}' is not a number", where) from None
    if not math.isfinite(value):
        raise DataError(f"the value '{text}' is not a finite number (NaN or infinity)", where)
    return value
