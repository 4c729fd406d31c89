"""Gradebooks as CSV, one row per student and one column per item plus the total, in the
layouts the LMSs import (docs/grading.md has their column conventions), and the summary table
the terminal shows.

Canvas: the columns Student, ID, SIS User ID, SIS Login ID and Section come first, then one
column per item; the second row, "Points Possible", gives each column's points. Canvas matches
a row by its SIS Login ID, else by the student's name, and leaves a blank cell as it is.
Moodle: the identity columns, one column per item and one feedback column; no points row
(Moodle would take it for a student it cannot find). Moodle's import stops at a row whose
identifier matches no user, and gives a row with a blank identifier the user of the row before
it: a student without an id is left out of its gradebook (and named in the summary). A blank
cell is an item left for the instructor (free text, an answer checking could not decide, a
file that could not be graded); Moodle imports it as "no grade".
"""

from __future__ import annotations

import csv
import io
import itertools

from modelgen.check.homework import ClassGrade
from modelgen.check.scoring import MISSING, NOT_GRADED, RIGHT, ItemScore, StudentGrade

CANVAS_IDENTITY = ("Student", "ID", "SIS User ID", "SIS Login ID", "Section")
MOODLE_IDENTITY = ("Full name", "ID number")


def points(value: float | None) -> str:
    """4 -> "4", 2.5 -> "2.5", 4/3 -> "1.33"; None (for the instructor) -> ""."""
    if value is None:
        return ""
    text = f"{value:.2f}".rstrip("0").rstrip(".")
    return "0" if text in ("", "-0") else text


def item_columns(grades: ClassGrade) -> list[str]:
    return [
        f"{problem.name} {item.title}"
        for problem in grades.assignment.problems
        for item in problem.items
    ]


def total_column(grades: ClassGrade) -> str:
    return f"{grades.assignment.title} (auto-graded total)"


def auto_possible(grades: ClassGrade) -> float:
    """The points checking can award: required items that are not free text."""
    return sum(
        item.points
        for problem in grades.assignment.problems
        for item in problem.items
        if item.required and item.kind != "text"
    )


_FORMULA = ("=", "+", "-", "@", "\t", "\r")


def _cell(text: str) -> str:
    """A cell a spreadsheet would run as a formula (a student's name or id starting with =, +,
    -, @) is quoted with a leading ', as OWASP advises against CSV injection; no grade is."""
    return "'" + text if text.startswith(_FORMULA) else text


def _csv(rows: list[list[str]]) -> str:
    out = io.StringIO()
    csv.writer(out, lineterminator="\n").writerows([[_cell(c) for c in row] for row in rows])
    return out.getvalue()


def _cells(student: StudentGrade) -> list[str]:
    """An item's points; blank when checking gave none: left for the instructor, or in a file
    that could not be graded (unreadable, or past its time limit), which is not a 0."""
    return ["" if item.status == NOT_GRADED else points(item.earned) for item in student.items]


def _total(student: StudentGrade) -> str:
    """The total; blank when none of the student's files could be graded."""
    if student.items and all(item.status == NOT_GRADED for item in student.items):
        return ""
    return points(student.earned)


def canvas(grades: ClassGrade) -> str:
    header = [*CANVAS_IDENTITY, *item_columns(grades), total_column(grades)]
    possible = [
        "    Points Possible",
        "",
        "",
        "",
        "",
        *(points(item.points) for problem in grades.assignment.problems for item in problem.items),
        points(auto_possible(grades)),
    ]
    rows = [header, possible]
    for student in grades.students:
        rows.append(
            [
                student.student,
                "",
                "",
                student.student_id,
                "",
                *_cells(student),
                _total(student),
            ]
        )
    return _csv(rows)


def _item_feedback(item: ItemScore) -> str:
    head = f"{item.column}: {item.status}"
    faults = [f.message for r in item.results for f in r.faults if r.verdict != "correct"]
    if item.note:
        faults.append(item.note)
    return f"{head} ({'; '.join(faults)})" if faults else head


def _problem_feedback(problem: str, items: list[ItemScore]) -> list[str]:
    """A problem not answered, or whose file could not be read, in one part; else one part
    per item that is not right."""
    if all(i.status == MISSING and not i.results and not i.note for i in items):
        return [f"{problem}: not answered"]
    notes = {i.note for i in items}
    if all(i.status == NOT_GRADED for i in items) and len(notes) == 1:
        return [f"{problem}: not graded ({notes.pop()})"]
    return [_item_feedback(item) for item in items if item.status != RIGHT]


def feedback_line(student: StudentGrade) -> str:
    """What is not right, in one line (Moodle's feedback cell)."""
    parts = []
    for problem, items in itertools.groupby(student.items, key=lambda i: i.problem):
        parts += _problem_feedback(problem, list(items))
    return " | ".join(parts) if parts else "all correct"


def identity_notes(grades: ClassGrade) -> list[str]:
    """What an LMS cannot match: students without an id, and an id given by more than one
    submission (an LMS keeps one row per student, so the last row would win unseen)."""
    notes = []
    unnamed = [s.key or s.student for s in grades.students if not s.student_id]
    if unnamed:
        notes.append(
            f"no id: {', '.join(unnamed)}: Canvas matches these rows by name only, and the "
            "Moodle gradebook leaves them out (give each submission an id:)"
        )
    by_id: dict[str, list[StudentGrade]] = {}
    for student in grades.students:
        if student.student_id:
            by_id.setdefault(student.student_id, []).append(student)
    for student_id, same in sorted(by_id.items()):
        if len(same) > 1:
            notes.append(
                f"the id '{student_id}' is given by {len(same)} submissions "
                f"({', '.join(s.key or s.student for s in same)}): a gradebook holds one row "
                "per student and its import keeps only one of them; remove the others"
            )
    return notes


def moodle(grades: ClassGrade) -> str:
    header = [*MOODLE_IDENTITY, *item_columns(grades), total_column(grades), "Feedback"]
    rows = [header]
    for student in grades.students:
        if not student.student_id:
            continue  # Moodle would stop there, or give the grades to the row before
        rows.append(
            [
                student.student,
                student.student_id,
                *_cells(student),
                _total(student),
                feedback_line(student),
            ]
        )
    return _csv(rows)


def summary(grades: ClassGrade) -> str:
    """The terminal's table: per student, points per problem and the total, then the notes."""
    problems = grades.assignment.problems
    header = ["student", *(p.name for p in problems), "total", "by hand"]
    rows = [header]
    for student in grades.students:
        cells = []
        for problem in problems:
            own = [i for i in student.items if i.problem == problem.name]
            earned = sum(i.earned or 0.0 for i in own)
            possible = sum(i.possible for i in own)
            cells.append(f"{points(earned)}/{points(possible)}")
        rows.append(
            [
                student.student,
                *cells,
                f"{points(student.earned)}/{points(student.possible)}",
                str(len(student.to_review)),
            ]
        )
    widths = [max(len(row[i]) for row in rows) for i in range(len(header))]
    lines = ["  ".join(c.ljust(w) for c, w in zip(row, widths)).rstrip() for row in rows]
    lines.insert(1, "  ".join("-" * w for w in widths))
    count = len(grades.students)
    mean = sum(s.score for s in grades.students) / count if count else 0.0
    lines.append(
        f"{count} student{'s' if count != 1 else ''}; mean score {100 * mean:.1f} % of the "
        f"points possible; {sum(s.all_right for s in grades.students)} all right"
    )
    notes = [
        *grades.notes,
        *(n for s in grades.students for n in s.notes),
        *identity_notes(grades),
    ]
    if grades.stopped:
        notes.append(f"the run stopped early ({grades.stopped}): the rest is listed as not graded")
    return "\n".join(lines + notes) + "\n"
