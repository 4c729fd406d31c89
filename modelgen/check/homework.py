"""Grade a class's submissions to an assignment (``modelgen grade``).

Two layouts, mixed freely in one folder:

- one file per student, ``ada.yaml``, holding every problem: ``hw1: {ode: ...}``, ``hw2: ...``
  (with a one-problem assignment the answers may also sit at the top of the file);
- one folder per student, ``ada/``, with a file per problem: ``ada/hw1.yaml`` holding hw1's
  answers at its top.

The student is named by a ``student:`` key, else by the file (or folder) name; an ``id:`` key
(a login, an e-mail, an SIS id) is what a gradebook matches on. Each file is one task of the
worker pool, under its own time limit and memory cap.
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass, replace

from modelgen.check import pool
from modelgen.check.assignment import Assignment, Problem
from modelgen.check.checker import Checker
from modelgen.check.grade import guarded
from modelgen.check.read.answers import answers_of
from modelgen.check.read.files import list_folder, read_yaml
from modelgen.check.scoring import (
    MISSING,
    NOT_GRADED,
    ItemScore,
    StudentGrade,
    expected_counts,
    score_problem,
    unanswered,
)
from modelgen.check.verdict import Grade, Result
from modelgen.errors import Location, ModelgenError
from modelgen.limits import TimeLimitExceeded, time_limit
from modelgen.spec.yamltree import YNode

DEFAULT_FILE_TIME_LIMIT = 5.0
_FILE_KEYS = ("student", "id")


@dataclass(frozen=True)
class Task:
    student: str  # the file's or folder's name
    path: str
    problem: str = ""  # "" : the file holds every problem (one file per student)


@dataclass(frozen=True)
class Part:
    """What one file gave: the items of the problems it holds."""

    student: str
    named: str  # the file's student: key
    student_id: str
    path: str
    items: tuple[ItemScore, ...]
    notes: tuple[str, ...] = ()


@dataclass(frozen=True)
class ClassGrade:
    assignment: Assignment
    students: tuple[StudentGrade, ...]
    notes: tuple[str, ...] = ()  # entries skipped, files not matching a problem
    stopped: str = ""  # why the run stopped before the end ("" if it did not)
    seconds: float = 0.0
    jobs: int = 1

    @property
    def all_right(self) -> bool:
        return bool(self.students) and not self.stopped and all(s.all_right for s in self.students)


class Grader:
    """The assignment's checkers, built once (before the workers fork)."""

    def __init__(
        self,
        assignment: Assignment,
        checkers: dict[str, Checker],
        latex: bool = False,
        file_time_limit: float | None = DEFAULT_FILE_TIME_LIMIT,
    ) -> None:
        self.assignment = assignment
        self.checkers = checkers
        self.counts = {name: expected_counts(c.ref.model) for name, c in checkers.items()}
        self.latex = latex
        self.file_time_limit = file_time_limit or None

    def problem_items(self, problem: Problem, node: YNode, source: str) -> tuple[ItemScore, ...]:
        submission = answers_of(
            node, source, self.latex, free_text=problem.free_text, allow_empty=True
        )
        notes = []
        asked = {item.kind for item in problem.items} | {"states"}
        for answer in submission.answers:
            if answer.kind not in asked:
                notes.append(f"{answer.label}: not asked in {problem.name}, not graded")
        notes += [u.error for u in submission.unreadable if u.kind not in asked]
        submission = replace(
            submission, answers=tuple(a for a in submission.answers if a.kind in asked)
        )
        state_notes = []
        if problem.fixed_states and submission.definitions is not None:
            state_notes.append(
                "the states are fixed by the assignment: your state definitions are not used"
            )
            submission = replace(
                submission, answers=tuple(a for a in submission.answers if a.kind != "states")
            )
        grade = self.checkers[problem.name].check(submission)
        if grade.error:
            return unanswered(problem, NOT_GRADED, grade.error)
        notes += [f"{copy.label}: {copy.text} (graded once)" for copy in submission.duplicates]
        items = score_problem(problem, grade, submission, self.counts[problem.name])
        extra = tuple(r for r in grade.results if r.kind == "states")
        # Notes go with the problem's first item; the state definitions' verdict and what the
        # assignment does with them, with its first item read in the states (state, A, ...).
        read = [i for i, item in enumerate(items) if item.kind in _IN_STATES]
        answered = [i for i in read if items[i].status != MISSING]
        at = (answered or read or [0])[0]
        return _noted(_noted(items, 0, notes), at, state_notes, extra)

    def grade_file(self, task: Task) -> Part:
        """One file, under the per-file time limit; any failure is a note, never an exception."""
        problems = self.assignment.problems
        if task.problem:
            problems = tuple(p for p in problems if p.name == task.problem)

        def graded() -> Part | Grade:
            try:
                with time_limit(self.file_time_limit, "the file"):
                    return self._read(task, problems)
            except TimeLimitExceeded as error:
                reason = f"{task.path}: not graded: {error.message} (--file-time-limit)"
                return Grade(task.path, error=reason)

        result = guarded(task.path, graded)
        if isinstance(result, Grade):  # the file could not be read or graded in time
            items = tuple(i for p in problems for i in unanswered(p, NOT_GRADED, result.error))
            return Part(task.student, "", "", task.path, items, (result.error,))
        return result

    def _read(self, task: Task, problems: tuple[Problem, ...]) -> Part:
        tree = read_yaml(task.path)
        if not isinstance(tree.value, dict):
            raise ModelgenError(
                f"an answers file is a mapping (hw1: ..., or ode: ...), not {tree.kind()}", tree.loc
            )
        fields = tree.value
        notes: list[str] = []
        named = _identity(fields, "student", "a name", notes)
        student_id = _identity(fields, "id", "a login, an e-mail or an SIS id", notes)
        names = [p.name for p in self.assignment.problems]
        items: list[ItemScore] = []
        if task.problem:
            # One file of a student's folder: its answers at the top.
            items += self.problem_items(problems[0], tree, task.path)
        elif len(names) == 1 and not any(key in names for key in fields):
            items += self.problem_items(problems[0], tree, task.path)
        else:
            for key, loc in tree.keys.items():
                if key not in names and key not in _FILE_KEYS:
                    notes.append(
                        f"{loc}: not graded: no problem '{key}' in the assignment "
                        f"(its problems: {', '.join(names)})"
                    )
            for problem in problems:
                node = fields.get(problem.name)
                if node is None:
                    items += unanswered(problem)
                else:
                    items += self.problem_items(problem, node, task.path)
        return Part(task.student, named, student_id, task.path, tuple(items), tuple(notes))


_IN_STATES = ("state", "output", "A", "B", "C", "D", "E", "F")


def _noted(
    items: tuple[ItemScore, ...],
    at: int,
    notes: list[str],
    results: tuple[Result, ...] = (),
) -> tuple[ItemScore, ...]:
    """The items with notes (and results) added to the one at ``at``."""
    if not notes and not results:
        return items
    item = items[at]
    noted = replace(
        item,
        note="; ".join(filter(None, [item.note, *notes])),
        results=(*results, *item.results),
    )
    return (*items[:at], noted, *items[at + 1 :])


def _identity(fields: dict[str, YNode], key: str, what: str, notes: list[str]) -> str:
    """A file's student: or id: (text); anything else is noted and not used."""
    node = fields.get(key)
    if node is None:
        return ""
    if isinstance(node.value, (dict, list)) or node.value is None or not node.raw.strip():
        kind = "empty" if isinstance(node.value, str) else node.kind()
        notes.append(f"{node.loc}: '{key}' must be text ({what}), not {kind}; not used")
        return ""
    return node.raw


def tasks_of(assignment: Assignment, path: str, one: bool = False) -> tuple[list[Task], list[str]]:
    """The files to grade: a folder of submissions (both layouts), or with ``one`` a single
    student's submission (a file, or a folder with a file per problem)."""
    names = [p.name for p in assignment.problems]
    if one and not os.path.isdir(path):
        if not os.path.exists(path):
            raise ModelgenError("no such file or folder", Location.whole(path))
        return [Task(_stem(path), path)], []
    listing = list_folder(path, folders=not one)
    notes = list(listing.notes)
    if one:
        return _problem_files(
            os.path.basename(os.path.normpath(path)), listing.entries, names, notes
        ), notes
    tasks: list[Task] = []
    for entry in listing.entries:
        if not entry.folder:
            tasks.append(Task(entry.name, entry.path))
            continue
        inner = list_folder(entry.path, root=path)
        notes += inner.notes
        tasks += _problem_files(entry.name, inner.entries, names, notes)
    return tasks, notes


def _problem_files(student: str, entries: tuple, names: list[str], notes: list[str]) -> list[Task]:
    tasks = []
    for entry in entries:
        if entry.folder:
            continue
        if entry.name in names:
            tasks.append(Task(student, entry.path, entry.name))
        else:
            notes.append(
                f"{entry.path}: not graded: no problem '{entry.name}' in the assignment "
                f"(its problems: {', '.join(names)}; name each file after its problem)"
            )
    return tasks


def _stem(path: str) -> str:
    name = os.path.basename(path)
    return name.rsplit(".", 1)[0] if name.endswith((".yaml", ".yml")) else name


def merge(assignment: Assignment, parts: list[Part]) -> tuple[StudentGrade, ...]:
    """The files of each student as one row: a problem no file answers is missing."""
    by_student: dict[str, list[Part]] = {}
    for part in parts:
        by_student.setdefault(part.student, []).append(part)
    students = []
    for key in sorted(by_student):
        own = sorted(by_student[key], key=lambda p: p.path)
        items: list[ItemScore] = []
        for problem in assignment.problems:
            found = [i for part in own for i in part.items if i.problem == problem.name]
            items += found[: len(problem.items)] if found else list(unanswered(problem))
        named = next((p.named for p in own if p.named), key)
        student_id = next((p.student_id for p in own if p.student_id), "")
        notes = tuple(note for part in own for note in part.notes)
        students.append(
            StudentGrade(named, student_id, tuple(p.path for p in own), tuple(items), notes, key)
        )
    return tuple(students)


def grade_class(
    grader: Grader,
    path: str,
    one: bool = False,
    jobs: int = 2,
    progress: pool.Progress | None = None,
    memory_mb: float | None = pool.DEFAULT_MEMORY_MB,
) -> ClassGrade:
    started = time.perf_counter()
    tasks, notes = tasks_of(grader.assignment, path, one)
    soft = grader.file_time_limit
    done = pool.run(
        tasks,
        grader.grade_file,
        lambda task, reason: Part(
            task.student,
            "",
            "",
            task.path,
            tuple(
                i
                for p in grader.assignment.problems
                if not task.problem or p.name == task.problem
                for i in unanswered(p, NOT_GRADED, reason)
            ),
            (f"{task.path}: {reason}",),
        ),
        jobs,
        progress,
        2 * soft + 5 if soft else None,
        memory_mb,
    )
    return ClassGrade(
        grader.assignment,
        merge(grader.assignment, done.results),
        tuple(notes),
        done.reason,
        time.perf_counter() - started,
        pool.worker_count(jobs, len(tasks)),
    )
