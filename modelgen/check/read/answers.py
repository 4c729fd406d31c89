"""A student's answers, read from command-line options or an answers file, each with where it
was written (so an error's caret lands in the student's own text)."""

from __future__ import annotations

import os
from collections.abc import Sequence
from dataclasses import dataclass

from modelgen.check.read.linearized import linearized_texts, point_text
from modelgen.check.read.wrapping import unwrap
from modelgen.errors import ErrorList, Location, ModelgenError, SpecError, did_you_mean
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
class Submission:
    source: str  # the answers file, or "<command line>"
    answers: tuple[Answer, ...]
    student: str = ""

    def of(self, kind: str) -> list[Answer]:
        return [answer for answer in self.answers if answer.kind == kind]

    @property
    def definitions(self) -> Answer | None:
        found = self.of("states")
        return found[0] if found else None


def _label(kind: str, index: int, count: int) -> str:
    title = _TITLES.get(kind, kind)
    return f"{title} {index + 1}" if count > 1 else title


def _ordered(answers: list[Answer]) -> tuple[Answer, ...]:
    return tuple(sorted(answers, key=lambda a: KINDS.index(a.kind)))


def from_options(options: dict[str, Sequence[str] | str | None], latex: bool = False) -> Submission:
    """Answers given on the command line: ``{"ode": [...], "A": "...", "order": "2"}``."""
    answers: list[Answer] = []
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
                Location(option),
            )
        for index, text in enumerate(texts):
            bare = unwrap(text)
            answers.append(
                Answer(
                    kind,
                    bare.text,
                    _label(kind, index, len(texts)),
                    bare.at(text, Location(option, index + 1, 1)),
                    latex or bare.latex or looks_like_latex(bare.text),
                )
            )
    if not answers:
        raise ModelgenError(
            "no answer to check: give --ode, --state, --output, --A ... "
            "--classification, --order, --initial-conditions, or --answers FILE"
        )
    return Submission("<command line>", _ordered(answers))


def read_answers(path: str, latex: bool = False) -> Submission:
    """An answers file (YAML, read with the safe loader): the keys are the answer kinds."""
    try:
        tree = read_tree(path, ANSWERS_LIMITS, "answers")
    except SpecError as error:
        # The YAML reader speaks of specs; this file is a student's answers.
        message = error.message.replace("a spec", "an answers file").replace(
            "the spec", "the answers file"
        )
        raise SpecError(message, error.location) from None
    if not isinstance(tree.value, dict):
        raise SpecError(
            f"an answers file is a mapping of answers (ode: ..., order: ...), not {tree.kind()}",
            tree.loc,
        )
    errors: list[ModelgenError] = []
    for key, loc in tree.keys.items():
        if key not in FILE_KEYS:
            hint = did_you_mean(key, FILE_KEYS) or f"; known keys: {', '.join(FILE_KEYS)}"
            errors.append(SpecError(f"unknown answer '{key}'{hint}", loc))
    fields = tree.value
    student = fields["student"].raw if "student" in fields else ""
    force = latex
    if "latex" in fields:
        flag = fields["latex"]
        if not isinstance(flag.value, bool):
            errors.append(SpecError("'latex' must be true or false", flag.loc))
        else:
            force = force or flag.value
    answers: list[Answer] = []
    for kind in KINDS:
        node = fields.get(kind)
        if node is None:
            continue
        items = _texts(node, kind, errors)
        for index, (text, loc) in enumerate(items):
            bare = unwrap(text)
            answers.append(
                Answer(
                    kind,
                    bare.text,
                    _label(kind, index, len(items)),
                    bare.at(text, loc),
                    force or bare.latex or looks_like_latex(bare.text),
                )
            )
    if "linearized" in fields:
        answers += _linearized(fields["linearized"], {a.kind for a in answers}, force, errors)
    if errors:
        raise ErrorList(errors)
    if not answers:
        raise SpecError(
            "the answers file holds no answer (ode, state, output, A, ..., "
            "classification, order, initial_conditions)",
            tree.loc,
        )
    return Submission(path, _ordered(answers), student)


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


def submission_files(directory: str) -> list[str]:
    """The answers files in a folder (*.yaml, *.yml), sorted by name; not recursive."""
    if not os.path.isdir(directory):
        raise ModelgenError(
            "no such folder"
            if not os.path.exists(directory)
            else "is not a folder (grade one answers file with --answers FILE)",
            Location(directory),
        )
    names = sorted(
        name
        for name in os.listdir(directory)
        if name.endswith((".yaml", ".yml")) and not name.startswith(".")
    )
    from modelgen.files import note_input

    paths = [os.path.join(directory, name) for name in names]
    for path in paths:
        note_input(path)
    return paths


def link_outside(directory: str, path: str) -> str | None:
    """Why ``path`` of the folder is not read, if it is a symbolic link that leads out of the
    folder (a link to /etc/shadow must not land in a report); links inside it are fine."""
    if not os.path.islink(path):
        return None
    folder = os.path.realpath(directory)
    target = os.path.realpath(path)
    if os.path.commonpath([folder, target]) == folder:
        return None
    return "is a symbolic link to a file outside the folder; not read (copy the file in instead)"
