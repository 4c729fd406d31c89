"""What checking says about an answer: a verdict, the faults found, one line on how it relates."""

from __future__ import annotations

from dataclasses import dataclass, field

CORRECT = "correct"
DIFFERENT_STATES = "different_states"  # correct for a different choice of state variables
WRONG = "wrong"
UNDECIDED = "undecided"  # symbolic and numeric checks disagree: no guess is made
INVALID = "invalid"  # the answer could not be read: that item's error; the others are graded
PASSING = (CORRECT, DIFFERENT_STATES)
VERDICT_WORDS = {
    CORRECT: "correct",
    DIFFERENT_STATES: "correct for a different state choice",
    WRONG: "wrong",
    UNDECIDED: "undecided",
    INVALID: "invalid",
}


# The fault kinds checking names (an assignment's partial credit is given per kind).
FAULT_KINDS = (
    "missing_term",
    "extra_term",
    "sign_error",
    "wrong_coefficient",
    "wrong_order",
    "linearised",
    "units",
    "mismatch",
    "wrong_attribute",
    "missing_attribute",
    "not_lti",
    "not_state_form",
    "non_state",
    "missing_equation",
    "extra_equation",
    "wrong_entry",
    "wrong_shape",
    "wrong_output",
    "no_outputs",
    "missing_condition",
    "extra_condition",
    "invalid_definitions",
    "time_dependence",
    "number_for_parameter",
    "fixed_states",
    "swapped",
    "transposed",
    "mixed_up",
    "missing_column",
    "extra_column",
    "multiplied",
    "extra_dynamics",
    "assumes_positive",
)
# Faults that only say more about others (a hint, the instructor's remark, how an answer was
# read, the words of a sentence not read, a system combined or substituted): they cost nothing.
HINT_FAULTS = (
    "anticipated",
    "other_states",
    "in_states",
    "read_as",
    "unread",
    "combined",
    "substituted",
)


@dataclass(frozen=True)
class Fault:
    """One named mistake. ``kind``: missing_term, extra_term, sign_error, wrong_coefficient,
    wrong_order, linearised, wrong_attribute, missing_attribute, not_state_form, non_state,
    missing_equation, extra_equation, wrong_entry, wrong_shape, missing_condition,
    extra_condition, invalid_definitions, not_lti, unreadable, anticipated, other_states (a hint: right
    for another choice of states), wrong_output, in_states (how an output in the coordinates
    was read in the states)."""

    kind: str
    message: str


@dataclass(frozen=True)
class Result:
    label: str
    kind: str
    answer: str
    verdict: str
    message: str
    faults: tuple[Fault, ...] = ()
    excerpt: str = ""  # an unreadable answer's line with a caret under the offending text
    latex: bool = False  # the answer was LaTeX: its messages quote math as $...$ in LaTeX

    @property
    def passed(self) -> bool:
        return self.verdict in PASSING


def correct(label: str, kind: str, answer: str, message: str) -> Result:
    return Result(label, kind, answer, CORRECT, message)


def joined(faults: list[Fault] | tuple[Fault, ...]) -> str:
    """Fault messages as one line (a sentence of the instructor's ends with its own stop)."""
    text = ""
    for fault in faults:
        text += ("" if not text else " " if text.endswith(".") else "; ") + fault.message
    return text


def wrong(label: str, kind: str, answer: str, faults: list[Fault]) -> Result:
    message = joined(faults) or "does not match the model"
    return Result(label, kind, answer, WRONG, message, tuple(faults))


def decide(
    label: str,
    kind: str,
    answer: str,
    symbolic: bool,
    numeric: bool | None,
    message: str,
    faults: list[Fault],
) -> Result:
    """Combine the symbolic and the numeric decision; they must agree (None: no numeric point
    could be evaluated, and the symbolic decision stands)."""
    if numeric is not None and numeric != symbolic:
        said = "equal" if symbolic else "different"
        return Result(
            label,
            kind,
            answer,
            UNDECIDED,
            f"undecided: the symbolic check finds it {said} but the numeric check at "
            "random parameter values does not agree; ask your instructor",
        )
    if symbolic:
        return correct(label, kind, answer, message)
    return wrong(label, kind, answer, faults)


@dataclass(frozen=True)
class Grade:
    """All results of one submission (or the error that kept it from being read)."""

    source: str
    student: str = ""
    results: tuple[Result, ...] = ()
    error: str = ""  # a submission that could not be read or timed out
    seconds: float = field(default=0.0, compare=False)

    @property
    def passed(self) -> int:
        return sum(result.passed for result in self.results)

    @property
    def total(self) -> int:
        return len(self.results)

    @property
    def score(self) -> float:
        return self.passed / self.total if self.total else 0.0

    @property
    def all_right(self) -> bool:
        return not self.error and self.total > 0 and self.passed == self.total
