"""Reports of checking: the per-answer text and JSON of one submission, and the summary table,
CSV and JSON of a batch. Plain data and strings only; the CLI styles them."""

from __future__ import annotations

import csv
import io
import os
from collections.abc import Sequence
from typing import Any

from modelgen.check.read.answers import KINDS
from modelgen.check.verdict import (
    CORRECT,
    DIFFERENT_STATES,
    INVALID,
    UNDECIDED,
    VERDICT_WORDS,
    WRONG,
    Grade,
    Result,
)
from modelgen.errors import printable
from modelgen.jsontext import dumps

_CELL = {CORRECT: "ok", DIFFERENT_STATES: "ok*", WRONG: "wrong", UNDECIDED: "?", INVALID: "invalid"}


def result_lines(result: Result) -> list[str]:
    """An answer and its verdict; the student's text with its control characters escaped."""
    answer = printable(result.answer)
    head = f"{result.label}: {answer}" if answer else f"{result.label}:"
    if result.faults:
        word = VERDICT_WORDS[result.verdict]
        return [
            head,
            f"  {word}:",
            *(f"    - {printable(fault.message)}" for fault in result.faults),
        ]
    return [head, f"  {printable(result.message)}"]


def grade_text(grade: Grade) -> str:
    lines: list[str] = []
    for result in grade.results:
        lines.extend(result_lines(result))
    if grade.error:
        lines.append(f"error: {printable(grade.error)}")
    lines.append(
        f"score: {grade.passed}/{grade.total} answer{'s' if grade.total != 1 else ''} right"
    )
    return "\n".join(lines) + "\n"


def result_dict(result: Result) -> dict[str, Any]:
    return {
        "label": result.label,
        "kind": result.kind,
        "answer": result.answer,
        "verdict": result.verdict,
        "message": result.message,
        "faults": [{"kind": f.kind, "message": f.message} for f in result.faults],
    }


def grade_dict(grade: Grade) -> dict[str, Any]:
    return {
        "source": grade.source,
        "student": grade.student,
        "verdict": "correct" if grade.all_right else ("error" if grade.error else "wrong"),
        "passed": grade.passed,
        "total": grade.total,
        "score": round(grade.score, 4),
        "error": grade.error or None,
        "answers": [result_dict(r) for r in grade.results],
    }


def columns(grades: Sequence[Grade]) -> list[str]:
    """Answer labels across a batch, in the order of the answer kinds."""
    seen: dict[str, tuple[int, int]] = {}
    for grade in grades:
        for position, result in enumerate(grade.results):
            kind = KINDS.index(result.kind) if result.kind in KINDS else len(KINDS)
            seen.setdefault(result.label, (kind, position))
    return sorted(seen, key=lambda label: (seen[label], label))


def table(grades: Sequence[Grade]) -> tuple[tuple[str, ...], list[tuple[str, ...]]]:
    """The summary table: file, student, each answer's verdict, score."""
    labels = columns(grades)
    header = ("file", "student", *labels, "score")
    rows = []
    for grade in grades:
        verdicts = {r.label: _CELL[r.verdict] for r in grade.results}
        score = f"{grade.passed}/{grade.total}" if not grade.error else "error"
        rows.append(
            (
                printable(os.path.basename(grade.source)),
                printable(grade.student),
                *(verdicts.get(label, "-") for label in labels),
                score,
            )
        )
    return header, rows


def table_text(grades: Sequence[Grade]) -> str:
    header, rows = table(grades)
    widths = [max(len(str(row[i])) for row in (header, *rows)) for i in range(len(header))]
    lines = [
        "  ".join(c.ljust(w) for c, w in zip(header, widths)).rstrip(),
        "  ".join("-" * w for w in widths),
    ]
    lines += ["  ".join(c.ljust(w) for c, w in zip(row, widths)).rstrip() for row in rows]
    return "\n".join(lines) + "\n"


def summary_line(grades: Sequence[Grade]) -> str:
    right = sum(g.all_right for g in grades)
    errors = sum(bool(g.error) for g in grades)
    answers = sum(g.total for g in grades)
    passed = sum(g.passed for g in grades)
    text = (
        f"{len(grades)} submission{'s' if len(grades) != 1 else ''}: {right} all right; "
        f"{passed}/{answers} answers right"
    )
    if errors:
        text += f"; {errors} could not be graded"
    return text + "\n"


def errors_text(grades: Sequence[Grade]) -> str:
    return "".join(
        f"{printable(os.path.basename(g.source))}: {printable(g.error)}\n"
        for g in grades
        if g.error
    )


def batch_csv(grades: Sequence[Grade]) -> str:
    labels = columns(grades)
    out = io.StringIO()
    writer = csv.writer(out, lineterminator="\n")
    writer.writerow(["file", "student", *labels, "passed", "total", "score", "error"])
    for grade in grades:
        verdicts = {r.label: r.verdict for r in grade.results}
        writer.writerow(
            [
                grade.source,
                grade.student,
                *(verdicts.get(label, "") for label in labels),
                grade.passed,
                grade.total,
                f"{grade.score:.4f}",
                grade.error,
            ]
        )
    return out.getvalue()


def batch_json(spec: str, grades: Sequence[Grade]) -> str:
    scores = [g.score for g in grades]
    return dumps(
        {
            "spec": spec,
            "summary": {
                "submissions": len(grades),
                "all_right": sum(g.all_right for g in grades),
                "errors": sum(bool(g.error) for g in grades),
                "mean_score": round(sum(scores) / len(scores), 4) if scores else None,
            },
            "submissions": [grade_dict(g) for g in grades],
        }
    )
