"""A student's answers, read from command-line options or an answers file, each with where it
was written (so an error's caret lands in the student's own text)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from modelgen.check.read.linearized import linearized_texts, point_text
from modelgen.check.read.wrapping import unwrap
from modelgen.errors import Location, ModelgenError, SpecError, did_you_mean
from modelgen.expr.latex import looks_like_latex
from modelgen.spec.yamltree import YNode, read_tree

# (bytes, YAML nodes): a student's answers file is a few KB; a spec may be 16 MB.
ANSWERS_LIMITS = (1_000_000, 200_000)

MATRICES = ("A", "B", "C", "D", "E", "F")
# The kinds of answer, in the order a report lists them.
KINDS = (
    "states",
    "at",  # the operating point the matrices are a linearization at
    "ode",
    "state",
    "output",
    *MATRICES,
    "K",  # the constant forcing term of x' = A x + B u + K
    "classification",
    "order",
    "initial_conditions",
)
LISTS = ("ode", "state", "output")  # kinds that may be given several times
FILE_KEYS = ("student", "latex", "linearized", *KINDS)
_TITLES = {
    "states": "state definitions",
    "initial_conditions": "initial conditions",
    "at": "operating point",
}


@dataclass(frozen=True)
class Answer:
    kind: str  # one of KINDS
    text: str
    label: str  # how a report names it: "ode", "state 2", "A", "initial conditions"
    loc: Location  # where the text starts
    latex: bool = False
    from_spec: bool = False  # an anticipated mistake the spec lists, not a student's answer


@dataclass(frozen=True)
class Unreadable:
    """An answer that could not be read: graded as that item's error, the others still graded."""

    label: str
    kind: str  # one of KINDS, or the unknown key as written
    text: str
    error: str  # "FILE:LINE:COL: error: MESSAGE" (what is wrong and what to do)
    excerpt: str = ""  # the answer's line with a caret under the offending text


@dataclass(frozen=True)
class Submission:
    source: str  # the answers file, or "<command line>"
    answers: tuple[Answer, ...]
    student: str = ""
    unreadable: tuple[Unreadable, ...] = ()
    duplicates: tuple[Answer, ...] = ()  # a second copy of an answer, graded once
    texts: tuple[Answer, ...] = ()  # free-text answers (kind "text"), kept for manual grading
    student_id: str = ""  # an id the gradebook matches on (login, e-mail, SIS id)
    # Answers set aside as unreadable (check/per_item.py): a state equation's left-hand side
    # still names the student's own state (z2' = ... with an unknown name on its right).
    withdrawn: tuple[Answer, ...] = ()

    def of(self, kind: str) -> list[Answer]:
        return [answer for answer in self.answers if answer.kind == kind]

    @property
    def definitions(self) -> Answer | None:
        found = self.of("states")
        return found[0] if found else None


def unreadable(error: ModelgenError, label: str, kind: str, text: str) -> Unreadable:
    """A reading error as an item's verdict: its first line, and the caret under it if any."""
    head, _, excerpt = error.render().partition("\n")
    return Unreadable(label, kind, text, head, excerpt)


def _label(kind: str, index: int, count: int) -> str:
    title = _TITLES.get(kind, kind)
    return f"{title} {index + 1}" if count > 1 else title


def _ordered(answers: list[Answer]) -> tuple[Answer, ...]:
    return tuple(sorted(answers, key=lambda a: KINDS.index(a.kind)))


def _distinct(
    kind: str, items: list[tuple[str, Location]]
) -> tuple[list[tuple[str, Location]], list[tuple[str, Location]]]:
    """The answers of one kind without repeats (the same text, spaces aside): a copy is graded
    once, so two copies of one ODE do not count twice."""
    seen: set[str] = set()
    kept: list[tuple[str, Location]] = []
    repeated: list[tuple[str, Location]] = []
    for text, loc in items:
        key = "".join(text.split())
        (repeated if key in seen else kept).append((text, loc))
        seen.add(key)
    return kept, repeated


def _answers(
    kind: str, items: list[tuple[str, Location]], latex: bool
) -> tuple[list[Answer], list[Answer]]:
    kept, repeated = _distinct(kind, items)
    answers = []
    for index, (text, loc) in enumerate(kept):
        bare = unwrap(text)
        answers.append(
            Answer(
                kind,
                bare.text,
                _label(kind, index, len(kept)),
                bare.at(text, loc),
                latex or bare.latex or looks_like_latex(bare.text),
            )
        )
    copies = [
        Answer(kind, text, f"{_TITLES.get(kind, kind)} (repeated)", loc, latex)
        for text, loc in repeated
    ]
    return answers, copies


def from_options(options: dict[str, Sequence[str] | str | None], latex: bool = False) -> Submission:
    """Answers given on the command line: ``{"ode": [...], "A": "...", "order": "2"}``."""
    answers: list[Answer] = []
    duplicates: list[Answer] = []
    for kind in KINDS:
        given = options.get(kind)
        if given is None or given == [] or given == ():
            continue
        texts = [given] if isinstance(given, str) else list(given)
        option = "--" + kind.replace("_", "-")
        if len(texts) > MAX_ANSWERS:
            # The same bound as an answers file's: thousands would only stall the check.
            raise ModelgenError(
                f"{len(texts)} answers given to {option}; the limit is {MAX_ANSWERS}",
                Location.whole(option),
            )
        items = [(text, Location(option, index + 1, 1)) for index, text in enumerate(texts)]
        kept, copies = _answers(kind, items, latex)
        answers += kept
        duplicates += copies
    if not answers:
        raise ModelgenError(
            "no answer to check: give --ode, --state, --output, --A ... "
            "--classification, --order, --initial-conditions, or --answers FILE"
        )
    return Submission("<command line>", _ordered(answers), duplicates=tuple(duplicates))


def read_answers(path: str, latex: bool = False) -> Submission:
    """An answers file (YAML, read with the safe loader): the keys are the answer kinds."""
    return answers_of(_answers_tree(path), path, latex)


def _answers_tree(path: str) -> YNode:
    try:
        return read_tree(path, ANSWERS_LIMITS, "answers")
    except SpecError as error:
        raise as_answers_error(error) from None


def as_answers_error(error: SpecError) -> SpecError:
    """The YAML reader speaks of specs; this file is a student's answers."""
    message = error.message.replace("a spec", "an answers file").replace(
        "the spec", "the answers file"
    )
    return SpecError(message, error.location, error.excerpt)


def answers_of(
    tree: YNode,
    source: str,
    latex: bool = False,
    free_text: Sequence[str] = (),
    allow_empty: bool = False,
    student: str = "",
    student_id: str = "",
) -> Submission:
    """The answers of one mapping (a whole answers file, or one problem of it). Each key is read
    on its own: a key that cannot be read is that item's error, and the others are still read.
    ``free_text`` names the keys kept as free text for manual grading."""
    if not isinstance(tree.value, dict):
        raise SpecError(
            f"an answers file is a mapping of answers (ode: ..., order: ...), not {tree.kind()}",
            tree.loc,
        )
    fields = tree.value
    bad: list[Unreadable] = []
    known = (*FILE_KEYS, "id", *free_text)
    for key, loc in tree.keys.items():
        if key not in known:
            hint = did_you_mean(key, known) or f"; known keys: {', '.join(known)}"
            node = fields[key]
            bad.append(
                unreadable(SpecError(f"unknown answer '{key}'{hint}", loc), key, key, node.raw)
            )
    if "student" in fields:
        student = fields["student"].raw or student
    if "id" in fields:
        student_id = fields["id"].raw or student_id
    force = latex
    if "latex" in fields:
        flag = fields["latex"]
        if not isinstance(flag.value, bool):
            error = SpecError("'latex' must be true or false", flag.loc)
            bad.append(unreadable(error, "latex", "latex", flag.raw))
        else:
            force = force or flag.value
    answers: list[Answer] = []
    duplicates: list[Answer] = []
    for kind in KINDS:
        node = fields.get(kind)
        if node is None:
            continue
        errors: list[ModelgenError] = []
        items = _texts(node, kind, errors)
        if errors:
            first = sorted(errors, key=lambda e: _place(e.location))[0]
            bad.append(unreadable(first, _TITLES.get(kind, kind), kind, node.raw))
            continue
        kept, copies = _answers(kind, items, force)
        answers += kept
        duplicates += copies
    if "linearized" in fields:
        node = fields["linearized"]
        errors = []
        found = _linearized(node, {a.kind for a in answers}, force, errors)
        if errors:
            first = sorted(errors, key=lambda e: _place(e.location))[0]
            bad.append(unreadable(first, "linearized", "linearized", node.raw))
        else:
            answers += found
    texts = [
        Answer("text", _free_text(fields[key]), key, fields[key].text_start)
        for key in free_text
        if key in fields
    ]
    if not answers and not bad and not texts and not allow_empty:
        raise SpecError(
            "the answers file holds no answer (ode, state, output, A, ..., "
            "classification, order, initial_conditions)",
            tree.loc,
        )
    return Submission(
        source,
        _ordered(answers),
        student,
        tuple(bad),
        tuple(duplicates),
        tuple(texts),
        student_id,
    )


def _place(loc: Location | None) -> tuple[int, int]:
    return (loc.line, loc.column) if loc else (0, 0)


def _free_text(node: YNode) -> str:
    """A free-text answer as written (a list of lines is joined)."""
    if isinstance(node.value, list):
        return "\n".join(item.raw for item in node.value)
    if isinstance(node.value, dict):
        return "\n".join(f"{key}: {value.raw}" for key, value in node.value.items())
    return node.raw


MAX_ANSWERS = 100


def _linearized(
    node: YNode, given: set[str], latex: bool, errors: list[ModelgenError]
) -> list[Answer]:
    """linearized: {at: ..., A: ..., K: ...}: the same answers as --at, --A ... --K."""
    found = []
    for kind, item in linearized_texts(node, errors):
        if kind in given:
            errors.append(
                SpecError(f"'{kind}' is given twice: at the top and in 'linearized'", item.loc)
            )
            continue
        if kind == "at":
            texts = [(point_text(item, errors), item.loc)]
        else:
            texts = _texts(item, kind, errors)
        for text, loc in texts:
            bare = unwrap(text)
            found.append(
                Answer(
                    kind,
                    bare.text,
                    _label(kind, 0, 1),
                    bare.at(text, loc),
                    latex or bare.latex or looks_like_latex(bare.text),
                )
            )
    return found


def _texts(node: YNode, kind: str, errors: list[ModelgenError]) -> list[tuple[str, Location]]:
    """The answer texts of one key, each with the location where its text starts."""
    value = node.value
    if value is None:
        errors.append(SpecError(f"'{kind}' is empty", node.loc))
        return []
    if isinstance(value, dict):
        errors.append(SpecError(f"'{kind}' must be text, not a mapping", node.loc))
        return []
    if not isinstance(value, list):
        return [(node.raw, node.text_start)]
    if kind in (*MATRICES, "K"):
        return [(_matrix_text(node, errors), node.loc)]
    if kind in ("initial_conditions", "states", "classification"):
        return [(", ".join(_scalar(item, kind, errors) for item in value), node.loc)]
    if kind not in LISTS:
        errors.append(SpecError(f"'{kind}' takes one answer, not a list", node.loc))
        return []
    if len(value) > MAX_ANSWERS:
        # A homework has a handful of equations; thousands would only stall a batch.
        errors.append(
            SpecError(
                f"the answers file holds {len(value)} answers to '{kind}'; the "
                f"limit is {MAX_ANSWERS}",
                node.loc,
            )
        )
        return []
    return [(_scalar(item, kind, errors), item.text_start) for item in value]


def _scalar(item: YNode, kind: str, errors: list[ModelgenError]) -> str:
    if isinstance(item.value, (dict, list)) or item.value is None:
        errors.append(SpecError(f"each entry of '{kind}' must be text", item.loc))
        return ""
    return item.raw


def _matrix_text(node: YNode, errors: list[ModelgenError]) -> str:
    """A matrix written as a YAML list of rows, back into the answer syntax [[a, b], [c, d]];
    a flat list [a, b] stays a vector (read as the row or column expected)."""
    if not any(isinstance(item.value, list) for item in node.value):
        return "[" + ", ".join(_scalar(item, "matrix", errors) for item in node.value) + "]"
    rows = []
    for row in node.value:
        items = row.value if isinstance(row.value, list) else [row]
        rows.append("[" + ", ".join(_scalar(item, "matrix", errors) for item in items) + "]")
    return "[" + ", ".join(rows) + "]"
