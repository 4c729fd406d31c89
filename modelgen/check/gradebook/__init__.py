"""The reports of grading a class, one renderer per format, chosen by name.

A class renderer writes one file for the whole class (the gradebooks, the JSON report); a
per-student renderer writes one file per student (feedback, an autograder's results).
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass

from modelgen.check.gradebook import feedback, results, tables
from modelgen.check.homework import ClassGrade
from modelgen.check.scoring import StudentGrade


@dataclass(frozen=True)
class Renderer:
    name: str
    suffix: str
    describe: str
    whole: Callable[[ClassGrade], str] | None = None
    each: Callable[[StudentGrade, ClassGrade], str] | None = None

    @property
    def per_student(self) -> bool:
        return self.each is not None


RENDERERS = {
    r.name: r
    for r in (
        Renderer("text", ".txt", "the summary table", whole=tables.summary),
        Renderer("canvas", ".csv", "a Canvas gradebook CSV", whole=tables.canvas),
        Renderer("moodle", ".csv", "a Moodle gradebook CSV", whole=tables.moodle),
        Renderer(
            "json", ".json", "every verdict, fault kind and message", whole=results.class_json
        ),
        Renderer("gradescope", ".json", "Gradescope autograder results", each=results.gradescope),
        Renderer(
            "prairielearn",
            ".json",
            "PrairieLearn external grader results",
            each=results.prairielearn,
        ),
        Renderer("markdown", ".md", "feedback per student (Markdown)", each=feedback.markdown),
        Renderer("latex", ".tex", "feedback per student (LaTeX)", each=feedback.latex),
        Renderer("feedback", ".txt", "feedback per student (plain text)", each=feedback.plain),
    )
}


def file_name(student: StudentGrade, suffix: str) -> str:
    """A student's report file: their file's or folder's name, made safe for any file system."""
    stem = re.sub(r"[^A-Za-z0-9._-]", "_", student.key or student.student).strip(".") or "student"
    return stem + suffix


def render_each(renderer: Renderer, grades: ClassGrade) -> dict[str, str]:
    """A per-student renderer's files, by name."""
    assert renderer.each is not None
    return {
        file_name(student, renderer.suffix): renderer.each(student, grades)
        for student in grades.students
    }
