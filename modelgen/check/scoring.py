"""Points for a student's answers to one problem of an assignment: each item scored from its
verdicts, with the partial credit the assignment gives per fault kind.

An item of several answers (the state equations) earns the mean credit of its answers over the
number the model has (or the number given, if more): two copies count once (the reader drops
repeats), and extra wrong equations cost. An undecided answer, and a free-text item, get no
points here: they are left for the instructor, never guessed.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from modelgen.check.assignment import TEXT, Item, Problem
from modelgen.check.read.answers import LISTS, Submission
from modelgen.check.verdict import (
    CORRECT,
    DIFFERENT_STATES,
    HINT_FAULTS,
    INVALID,
    UNDECIDED,
    Grade,
    Result,
)

# An item's status, as the reports name it.
RIGHT = "correct"
PARTIAL = "partial"
WRONG = "wrong"
MISSING = "missing"
UNREADABLE = "unreadable"
REVIEW = "review"  # an undecided answer: the instructor decides
MANUAL = "manual"  # free text: graded by hand
NOT_GRADED = "not graded"  # the file could not be read, or ran out of time


@dataclass(frozen=True)
class ItemScore:
    problem: str
    key: str
    kind: str  # an answer kind, or "text" (free text, graded by hand)
    title: str
    points: float  # what the item is worth
    earned: float | None  # None: for the instructor (free text, undecided)
    status: str
    required: bool = True
    results: tuple[Result, ...] = ()
    answer: str = ""  # the student's answers, one a line (free text as written)
    note: str = ""

    @property
    def column(self) -> str:
        return f"{self.problem} {self.title}"

    @property
    def possible(self) -> float:
        """Points checking can award: an optional item is extra credit, never in the points
        possible, and a free-text item is the instructor's to grade."""
        return self.points if self.required and self.kind != TEXT else 0.0


@dataclass(frozen=True)
class StudentGrade:
    student: str
    student_id: str
    sources: tuple[str, ...]
    items: tuple[ItemScore, ...]
    notes: tuple[str, ...] = ()
    key: str = ""  # the file's or folder's name: what per-student reports are named after

    @property
    def earned(self) -> float:
        return round(sum(item.earned or 0.0 for item in self.items), 4)

    @property
    def possible(self) -> float:
        return round(sum(item.possible for item in self.items), 4)

    @property
    def extra(self) -> float:
        """Points earned on extra-credit (optional) items."""
        return round(sum(item.earned or 0.0 for item in self.items if not item.required), 4)

    @property
    def score(self) -> float:
        return self.earned / self.possible if self.possible else 0.0

    @property
    def all_right(self) -> bool:
        return all(item.status in (RIGHT, MANUAL) for item in self.items if item.required)

    @property
    def to_review(self) -> tuple[ItemScore, ...]:
        return tuple(item for item in self.items if item.earned is None)


def credit(result: Result, item: Item, fixed_states: bool) -> float | None:
    """The share of an item's points one verdict earns (None: undecided)."""
    if result.verdict == CORRECT:
        return 1.0
    if result.verdict == DIFFERENT_STATES:
        return item.share("different_states", 0.0 if fixed_states else 1.0)
    if result.verdict == UNDECIDED:
        return None
    if result.verdict == INVALID:
        return 0.0
    faults = [fault.kind for fault in result.faults if fault.kind not in HINT_FAULTS]
    return min((item.share(kind) for kind in faults), default=0.0)


def expected_counts(model: object) -> dict[str, int]:
    """How many answers each list kind has in the model (ODEs, state and output equations)."""
    state_space = getattr(model, "state_space", None)
    spec = getattr(model, "spec", None)
    return {
        "ode": len(getattr(model, "odes", ()) or ()),
        "state": len(getattr(state_space, "states", ()) or ()),
        "output": len(getattr(spec, "outputs", ()) or ()),
    }


def _status(share: float, results: Sequence[Result]) -> str:
    if share >= 1.0:
        return RIGHT
    if share > 0.0:
        return PARTIAL
    if results and all(r.verdict == INVALID for r in results):
        return UNREADABLE
    return WRONG


def _scored(
    item: Item,
    problem: Problem,
    earned: float | None,
    status: str,
    results: tuple[Result, ...] = (),
    answer: str = "",
    note: str = "",
) -> ItemScore:
    return ItemScore(
        problem.name,
        item.key,
        item.kind,
        item.title,
        item.points,
        earned,
        status,
        item.required,
        results,
        answer,
        note,
    )


def score_item(
    item: Item,
    problem: Problem,
    grade: Grade,
    submission: Submission,
    counts: dict[str, int],
) -> ItemScore:
    if item.kind == TEXT:
        text = next((a.text for a in submission.texts if a.label == item.key), None)
        if text is None or not text.strip():
            return _scored(item, problem, 0.0, MISSING)
        return _scored(item, problem, None, MANUAL, answer=text)
    written = {a.label for a in submission.answers if a.kind == item.kind}
    written |= {u.label for u in submission.unreadable if u.kind == item.kind}
    results = tuple(r for r in grade.results if r.kind == item.kind)
    own = [r for r in results if r.label in written]
    if not own:
        return _scored(item, problem, 0.0, MISSING, results)
    answer = "\n".join(r.answer for r in own)
    shares = [credit(r, item, problem.fixed_states) for r in own]
    if any(share is None for share in shares):
        return _scored(item, problem, None, REVIEW, results, answer)
    total = sum(share or 0.0 for share in shares)
    if item.kind in LISTS:
        share = total / max(counts.get(item.kind, 1), len(own), 1)
    else:
        share = total / len(own)
    # Hundredths, as the gradebooks show them: the points shown add up to the total shown
    # (4/3 + 4/3 is 1.33 + 1.33 = 2.66, never a total of 2.67 beside cells of 1.33).
    return _scored(
        item, problem, round(item.points * share, 2), _status(share, own), results, answer
    )


def score_problem(
    problem: Problem, grade: Grade, submission: Submission, counts: dict[str, int]
) -> tuple[ItemScore, ...]:
    return tuple(score_item(item, problem, grade, submission, counts) for item in problem.items)


def unanswered(problem: Problem, status: str = MISSING, note: str = "") -> tuple[ItemScore, ...]:
    """A problem with nothing to grade: every item 0 (a missing optional item costs nothing)."""
    return tuple(_scored(item, problem, 0.0, status, note=note) for item in problem.items)
