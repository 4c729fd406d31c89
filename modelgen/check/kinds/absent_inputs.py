"""B and D written for the inputs that enter the model: a pendulum whose support is moved by s(t)
has u = [s, s''] (the signal and the derivative the law brings in), but s itself never enters,
only s'', so the textbook's B for u = s'' lacks the column of zeros of s. That B is right, and
said so; a B that lacks a column of an input that does enter is named by that input."""

from __future__ import annotations

from dataclasses import dataclass

import sympy

from modelgen.check.read.state_choice import Frame
from modelgen.expr import symbols

Grid = list[list[sympy.Expr]]
_SIGNALS = {"B": "inputs", "D": "inputs", "E": "disturbances", "F": "disturbances"}
_VECTOR = {"inputs": "u", "disturbances": "d"}


@dataclass(frozen=True)
class Columns:
    """The signals of a matrix's columns, and those that never enter the model themselves
    (only through a derivative that is a column too: s of u = [s, s''])."""

    signals: tuple[sympy.Symbol, ...]
    absent: tuple[int, ...]
    vector: str  # u or d


def columns(frame: Frame, name: str) -> Columns | None:
    """``name``'s columns (B, D: the inputs; E, F: the disturbances), or None for A, C, K."""
    which = _SIGNALS.get(name)
    if which is None:
        return None
    form = frame.ref.model.state_space
    signals = tuple(getattr(form, which))
    used: set[sympy.Basic] = set()
    for expr in (*frame.ref.f, *frame.ref.outputs.values()):
        used |= expr.free_symbols
    bases = {symbols.split_derivative(s) for s in signals}
    absent = tuple(
        j
        for j, signal in enumerate(signals)
        if signal not in used
        and any(
            base == symbols.split_derivative(signal)[0]
            and order > symbols.split_derivative(signal)[1]
            for base, order in bases
        )
    )
    return Columns(signals, absent, _VECTOR[which])


def shape_of(grid: Grid, flat: bool, wanted: tuple[int, int]) -> tuple[int, int]:
    """The answer's shape as it will be read (a flat vector as the row or column wanted)."""
    shape = (len(grid), len(grid[0]) if grid else 0)
    if flat and shape != wanted and shape == (wanted[1], wanted[0]) and 1 in shape:
        return wanted
    return shape


@dataclass(frozen=True)
class Left:
    """The columns an answer leaves out: the signals it is written for, and why."""

    vector: str  # u = [s'']
    why: str  # s enters only through s'', so its column of zeros is left out


def without_absent(
    frame: Frame, name: str, grid: Grid, wanted: Grid, flat: bool
) -> tuple[Grid, Left | None]:
    """``wanted`` without the absent signals' columns when the answer leaves them out (with
    what it is written for), else ``wanted`` as it is and None."""
    found = columns(frame, name)
    if found is None or not found.absent or not wanted or not wanted[0]:
        return wanted, None
    if len(wanted[0]) != len(found.signals):
        return wanted, None
    kept = [j for j in range(len(found.signals)) if j not in found.absent]
    reduced = [[row[j] for j in kept] for row in wanted]
    full = (len(wanted), len(wanted[0]))
    if not kept or shape_of(grid, flat, full) == full:
        return wanted, None
    if shape_of(grid, flat, (len(reduced), len(kept))) != (len(reduced), len(kept)):
        return wanted, None
    ref = frame.ref
    left = [found.signals[j] for j in found.absent]
    through = [
        next(
            s
            for s in (found.signals[k] for k in kept)
            if symbols.split_derivative(s)[0] == symbols.split_derivative(signal)[0]
        )
        for signal in left
    ]
    vector = ", ".join(ref.show(found.signals[j]) for j in kept)
    pieces = [f"{ref.show(a)} enters only through {ref.show(b)}" for a, b in zip(left, through)]
    zeros = "its column of zeros is" if len(left) == 1 else "their columns of zeros are"
    return reduced, Left(
        f"{found.vector} = [{vector}]", f"{'; '.join(pieces)}, so {zeros} left out"
    )


def column_name(frame: Frame, name: str, index: int) -> str:
    """Column ``index`` (from 0) of ``name`` by its signal: 'the column of s'''."""
    found = columns(frame, name)
    if found is None or index >= len(found.signals):
        return f"column {index + 1}"
    return f"the column of {frame.ref.show(found.signals[index])}"


def vector_text(frame: Frame, name: str) -> str:
    """'u = [s, s'']' for B and D, 'd = [...]' for E and F; '' for the others."""
    found = columns(frame, name)
    if found is None:
        return ""
    return f"{found.vector} = [{', '.join(frame.ref.show(s) for s in found.signals)}]"
