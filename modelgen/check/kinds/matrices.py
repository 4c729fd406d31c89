"""Check matrix answers A, B, E, C, D, F entry by entry, in the student's states."""

from __future__ import annotations

from dataclasses import replace

import sympy

from modelgen.check.compare.feedback import is_zero
from modelgen.check.kinds.absent_inputs import column_name, vector_text, without_absent
from modelgen.check.kinds.arrangement import arrangement
from modelgen.check.kinds.linearized import check_linearized
from modelgen.check.kinds.state_equations import linear_parts
from modelgen.check.limits import proves_zero
from modelgen.check.numeric import equal_everywhere
from modelgen.check.read.answers import Answer
from modelgen.check.read.parse import matrix, read_matrix
from modelgen.check.read.state_choice import Frame
from modelgen.check.verdict import DIFFERENT_STATES, WRONG, Fault, Result, decide, joined, wrong

Grid = list[list[sympy.Expr]]
_WHAT = {
    "A": "states",
    "B": "inputs",
    "E": "disturbances",
    "C": "states",
    "D": "inputs",
    "F": "disturbances",
    "K": "states",
}
_SHAPE = {
    "A": "a row and a column per state",
    "B": "a column per input",
    "E": "a column per disturbance",
    "C": "a row per output",
    "D": "a row per output, a column per input",
    "F": "a row per output, a column per disturbance",
    "K": "a row per state",
}


def expected_matrices(frame: Frame) -> dict[str, Grid] | str:
    """The model's A ... F in the student's states, or why the model has none."""
    ref = frame.ref
    classification = ref.classification
    if not classification.lti:
        reason = ref.reasons["linearity" if not classification.linear else "time"]
        return f"the model is not LTI ({reason}), so it has no constant A, B, C, D matrices"
    states = [frame.in_states(e) for e in frame.expected]
    outputs = [frame.in_states(h) for h in ref.outputs.values()]
    if any(e is None for e in (*states, *outputs)):
        return "your state definitions are not linear in the model's variables"
    dynamics = linear_parts(frame, states)
    measured = linear_parts(frame, outputs)
    if dynamics is None or measured is None:
        return "your state definitions make the model nonlinear in your states"
    return {
        "A": dynamics["x"],
        "B": dynamics["u"],
        "E": dynamics["d"],
        "C": measured["x"],
        "D": measured["u"],
        "F": measured["d"],
    }


def check_matrices(frame: Frame, answers: list[Answer]) -> tuple[list[Result], dict[str, Grid]]:
    expected = expected_matrices(frame) if answers else {}
    results = []
    grids: dict[str, Grid] = {}
    for answer in answers:
        if isinstance(expected, str):
            grid = matrix(answer, frame.ref.namespace, frame.ref)
            grids[answer.kind] = grid
            linearized = check_linearized(
                frame,
                answer,
                grid,
                lambda f, a, g, w: check_matrix(f, a, g, w, flat_vector(a)),
            )
            if linearized is not None:
                results.append(linearized)
                continue
            results.append(
                wrong(answer.label, answer.kind, answer.text, [Fault("not_lti", expected)])
            )
            continue
        result, grids[answer.kind] = graded_matrix(frame, answer, expected)
        results.append(result)
    return results, grids


def graded_matrix(frame: Frame, answer: Answer, expected: dict[str, Grid]) -> tuple[Result, Grid]:
    """One matrix answer against ``expected[answer.kind]``: entry by entry, or named as out of
    place (rows swapped, ...); how ambiguous spacing was read is said either way."""
    grid, readings = read_matrix(answer, frame.ref.namespace, frame.ref)
    flat = flat_vector(answer)
    result = check_matrix(frame, answer, grid, expected[answer.kind], flat)
    # Against B for the inputs that enter (u = s'', not [s, s'']) when the answer is written so.
    wanted, _ = without_absent(frame, answer.kind, grid, expected[answer.kind], flat)
    placed = (
        arrangement(
            answer.kind,
            grid,
            {**expected, answer.kind: wanted},
            lambda j: column_name(frame, answer.kind, j),
            vector_text(frame, answer.kind) if wanted is expected[answer.kind] else "",
        )
        if result.verdict == WRONG
        else None
    )
    if placed is not None:
        result = wrong(answer.label, answer.kind, answer.text, [placed])
    if readings:
        said = "; ".join(readings)
        if result.faults:
            faults = (*result.faults, Fault("read_as", said))
            result = replace(result, faults=faults, message=joined(faults))
        else:
            result = replace(result, message=f"{result.message} ({said})")
    return result, grid


def flat_vector(answer: Answer) -> bool:
    """Written as a bare list [a, b]: a vector, read as the row or column expected. A matrix
    written with its rows, [[a, b]], or in LaTeX has the shape it is written in."""
    text = answer.text.strip()
    return (
        not answer.latex
        and text.startswith("[")
        and not text[1:].lstrip().startswith("[")
        and ";" not in text
    )


def check_matrix(
    frame: Frame, answer: Answer, grid: Grid, wanted: Grid, flat: bool = False
) -> Result:
    name = answer.kind
    wanted, left_out = without_absent(frame, name, grid, wanted, flat)
    grid, note, fault = _fitted(frame, name, grid, wanted, flat)
    if left_out is not None:
        said = f"{left_out.vector}: {left_out.why}"
        note = f"{note[:-1]}; {said})" if note else f" ({said})"
    if fault is not None:
        return wrong(answer.label, name, answer.text, [fault])
    faults, symbolic, numeric = _entries(frame, name, grid, wanted)
    message = "correct" + note
    if frame.explicit and not frame.same_as_spec:
        message = "correct for your states" + note
    if left_out is not None and faults:
        said = f"compared with {name} for {left_out.vector} ({left_out.why})"
        faults.insert(0, Fault("read_as", said))
    result = decide(answer.label, name, answer.text, symbolic, numeric, message, faults)
    if result.passed and frame.explicit and not frame.same_as_spec:
        return Result(result.label, name, answer.text, DIFFERENT_STATES, result.message)
    return result


def _fitted(
    frame: Frame, name: str, grid: Grid, wanted: Grid, flat: bool
) -> tuple[Grid, str, Fault | None]:
    """The answer in the model's shape (a flat vector read as a row or a column, said in the
    note), or the fault that it cannot be: no such matrix, a wrong shape, a signal inside."""
    rows, cols = len(wanted), len(wanted[0]) if wanted else 0
    if not rows or not cols:
        return (
            grid,
            "",
            Fault(
                "wrong_shape",
                f"the model has no {_WHAT[name] if not cols else 'outputs'}, so it "
                f"has no {name} matrix",
            ),
        )
    note = ""
    shape = (len(grid), len(grid[0]))
    if flat and shape != (rows, cols) and shape == (cols, rows) and 1 in shape:
        grid = [list(column) for column in zip(*grid)]
        note = " (read as a column)" if cols == 1 else " (read as a row)"
    if (len(grid), len(grid[0])) != (rows, cols):
        return (
            grid,
            note,
            Fault(
                "wrong_shape",
                f"{name} has the shape {shape[0]}x{shape[1]}; it must be "
                f"{rows}x{cols} ({_SHAPE[name]})",
            ),
        )
    ref = frame.ref
    stray = [s for row in grid for e in row for s in e.free_symbols if ref.is_signal(s)]
    if stray:
        return (
            grid,
            note,
            Fault(
                "wrong_entry", f"{name} holds {ref.show(stray[0])}: matrix entries are parameters"
            ),
        )
    return grid, note, None


def _entries(
    frame: Frame, name: str, grid: Grid, wanted: Grid
) -> tuple[list[Fault], bool, bool | None]:
    """Entry by entry: the faults, whether every entry is proved equal, and whether they agree
    numerically (None when that cannot be decided)."""
    ref = frame.ref
    faults = []
    symbolic = True
    numeric: bool | None = True
    for i, (row, target_row) in enumerate(zip(grid, wanted)):
        for j, (yours, target) in enumerate(zip(row, target_row)):
            agrees = equal_everywhere(yours, target, ref.is_signal)
            same = is_zero(yours - target) or (bool(agrees) and proves_zero(yours - target))
            if agrees is not None and numeric is not None:
                numeric = numeric and agrees
            if same:
                continue
            symbolic = False
            where = f"{name}[{i + 1},{j + 1}]"
            if is_zero(yours + target):
                faults.append(
                    Fault(
                        "sign_error",
                        f"sign error in {where}: {ref.show(yours)} "
                        f"where {ref.show(target)} is expected",
                    )
                )
            else:
                faults.append(
                    Fault(
                        "wrong_entry",
                        f"{where}: {ref.show(yours)} where {ref.show(target)} is expected",
                    )
                )
    return faults, symbolic, numeric
