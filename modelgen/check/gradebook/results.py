"""Results as JSON: the whole class with every verdict, and one student's result for an
autograder, in the schema Gradescope (results.json) or PrairieLearn (an external grader's
results.json) documents.
"""

from __future__ import annotations

import os
from collections.abc import Collection
from typing import Any

from modelgen.check.assignment import TEXT
from modelgen.check.homework import ClassGrade
from modelgen.check.report import result_dict
from modelgen.check.scoring import MANUAL, NOT_GRADED, REVIEW, RIGHT, ItemScore, StudentGrade
from modelgen.check.verdict import VERDICT_WORDS, Result
from modelgen.jsontext import dumps

_TOP = 4  # decimals kept in scores


def result_json(result: Result) -> dict[str, Any]:
    """One answer's result as ``check --format json`` writes it, with the excerpt it quotes."""
    return {**result_dict(result), **({"excerpt": result.excerpt} if result.excerpt else {})}


def item_json(item: ItemScore) -> dict[str, Any]:
    return {
        "problem": item.problem,
        "item": item.key,
        "title": item.title,
        "points": item.points,
        "required": item.required,
        "earned": item.earned,
        "status": item.status,
        "answer": item.answer,
        "note": item.note,
        "results": [result_json(r) for r in item.results],
    }


def student_json(student: StudentGrade) -> dict[str, Any]:
    return {
        "student": student.student,
        "id": student.student_id,
        "files": list(student.sources),
        "earned": student.earned,
        "possible": student.possible,
        "score": round(student.score, _TOP),
        "to_review": [item.column for item in student.to_review],
        "notes": list(student.notes),
        "items": [item_json(item) for item in student.items],
    }


def class_json(grades: ClassGrade) -> str:
    count = len(grades.students)
    return dumps(
        {
            "assignment": grades.assignment.title,
            "source": grades.assignment.source,
            "problems": [
                {
                    "name": p.name,
                    "title": p.title,
                    "spec": os.path.relpath(p.spec) if os.path.isabs(p.spec) else p.spec,
                    "fixed_states": p.fixed_states,
                    "items": [
                        {
                            "item": i.key,
                            "kind": i.kind,
                            "points": i.points,
                            "required": i.required,
                            "partial_credit": dict(i.credit),
                            **({"text": i.prompt} if i.prompt else {}),
                        }
                        for i in p.items
                    ],
                }
                for p in grades.assignment.problems
            ],
            "summary": {
                "students": count,
                "all_right": sum(s.all_right for s in grades.students),
                "mean_score": round(sum(s.score for s in grades.students) / count, _TOP)
                if count
                else None,
                "stopped": grades.stopped or None,
            },
            "notes": list(grades.notes),
            "students": [student_json(s) for s in grades.students],
        }
    )


_ANSWER = "Your answer: "


def said(note: str, shown: Collection[str]) -> bool:
    """Whether a note is among those already shown (a file's error is shown once, not under
    every item of the file)."""
    return any(note == line or line.endswith(f": {note}") for line in shown)


def item_text(item: ItemScore, shown: Collection[str] = ()) -> str:
    """What an item's verdicts say, as plain lines (an autograder's test output); notes in
    ``shown`` (the student's, given once above) are referred to, not repeated."""
    lines = []
    if item.answer:
        first, *more = item.answer.splitlines() or [""]
        lines.append(_ANSWER + first)
        lines += [" " * len(_ANSWER) + line for line in more]
    if item.status == MANUAL:
        lines.append("Graded by hand by your instructor.")
    elif item.status == REVIEW:
        lines.append("Checking could not decide this answer: your instructor will grade it.")
    for result in item.results:
        word = VERDICT_WORDS[result.verdict]
        if result.faults:
            lines.append(f"{result.label}: {word}:")
            lines += [f"  - {fault.message}" for fault in result.faults]
        else:
            lines.append(f"{result.label}: {result.message}")
        if result.excerpt:
            lines += result.excerpt.splitlines()
    if item.status == NOT_GRADED:
        lines.append("Not graded (see the note above)." if said(item.note, shown) else item.note)
        return "\n".join(lines)
    if not item.results and item.status not in (MANUAL, REVIEW):
        lines.append("Not answered.")
    if item.note:
        lines.append(item.note)
    return "\n".join(lines)


def _overall(student: StudentGrade) -> str:
    extra = f" ({_num(student.extra)} of them extra credit)" if student.extra else ""
    lines = [
        f"{student.student}: {_num(student.earned)} of {_num(student.possible)} points "
        f"checked automatically{extra}."
    ]
    manual = [i.column for i in student.items if i.status == MANUAL]
    review = [i.column for i in student.items if i.status == REVIEW]
    if manual:
        lines.append(f"Graded by hand later: {', '.join(manual)}.")
    if review:
        lines.append(f"To be reviewed by your instructor: {', '.join(review)}.")
    lines += student.notes
    return "\n".join(lines)


def _num(value: float) -> str:
    text = f"{value:.2f}".rstrip("0").rstrip(".")
    return text or "0"


def gradescope(student: StudentGrade, grades: ClassGrade) -> str:
    """A Gradescope autograder's results.json: a top-level score, one test per item."""
    tests = []
    for number, item in enumerate(student.items, 1):
        test: dict[str, Any] = {"name": item.column, "number": str(number)}
        if item.kind != TEXT and item.earned is not None:
            test["score"] = item.earned
        test["max_score"] = item.points
        if item.earned is not None:
            test["status"] = "passed" if item.status == RIGHT else "failed"
        test["output"] = item_text(item, student.notes)
        test["visibility"] = "visible"
        tests.append(test)
    return dumps(
        {
            "score": student.earned,
            "output": _overall(student),
            "visibility": "visible",
            "stdout_visibility": "hidden",
            "tests": tests,
        }
    )


def prairielearn(student: StudentGrade, grades: ClassGrade) -> str:
    """A PrairieLearn external grader's results.json: score 0-1, a message, one test per item.
    A submission none of whose files could be read is not gradable (no attempt is spent)."""
    possible = student.possible
    if student.items and all(i.status == NOT_GRADED for i in student.items):
        return dumps(
            {
                "gradable": False,
                "message": "Your submission could not be read.",
                "format_errors": list(student.notes) or ["the submission could not be read"],
            }
        )
    score = min(1.0, student.earned / possible) if possible else 0.0
    tests = [
        {
            "name": item.column,
            "description": item.title,
            "points": item.earned if item.earned is not None else 0,
            "max_points": item.points,
            "message": item.status,
            "output": item_text(item, student.notes),
        }
        for item in student.items
    ]
    return dumps(
        {
            "gradable": True,
            "score": round(score, _TOP),
            "message": _overall(student),
            "tests": tests,
        }
    )
