"""An assignment: the problems of a homework, each with its spec, the items a student answers,
their points, and how much of them a fault kind keeps. Read from YAML with the safe, located
reader; every mistake in the file is reported at once, at its file:line:col.

    title: Lecture 2 homework
    partial_credit: {sign_error: 0.5}       # the default for every item
    problems:
      hw1:
        spec: rotational                    # a bundled model, or a path beside this file
        items:
          ode: 4                            # points
          initial_conditions: {points: 1, required: false}
      hw4:
        spec: hw4_state_form
        fixed_states: true                  # x1 = q, x2 = q' as the spec says
        items:
          state: {points: 4, partial_credit: {wrong_coefficient: 0.5}}
          justification: {text: "Why two equations?", points: 1}   # free text, graded by hand
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass

from modelgen.check.read.answers import KINDS
from modelgen.check.read.files import read_yaml
from modelgen.check.verdict import FAULT_KINDS
from modelgen.errors import ErrorList, Location, ModelgenError, SpecError, did_you_mean
from modelgen.spec.yamltree import YNode

ITEM_KINDS = tuple(kind for kind in KINDS if kind != "states")  # definitions are not items
TEXT = "text"  # a free-text item, carried to the reports for manual grading
# Partial credit may also be given for a state-space answer right for other states.
CREDIT_KEYS = (*FAULT_KINDS, "different_states")
_TOP = ("title", "partial_credit", "problems")
_PROBLEM = ("title", "spec", "fixed_states", "partial_credit", "items")
_ITEM = ("points", "required", "partial_credit", "title", "text")
_TITLES = {"initial_conditions": "initial conditions"}


@dataclass(frozen=True)
class Item:
    key: str  # what the submission calls it: ode, state, A, ..., or a free-text item's name
    kind: str  # one of ITEM_KINDS, or TEXT
    points: float
    required: bool
    credit: tuple[tuple[str, float], ...]  # (fault kind, share of the points it keeps)
    title: str
    prompt: str = ""  # a free-text item's question

    def share(self, kind: str, default: float = 0.0) -> float:
        return dict(self.credit).get(kind, default)


@dataclass(frozen=True)
class Problem:
    name: str
    title: str
    spec: str  # the spec's path
    items: tuple[Item, ...]
    fixed_states: bool = False

    @property
    def free_text(self) -> tuple[str, ...]:
        return tuple(item.key for item in self.items if item.kind == TEXT)


@dataclass(frozen=True)
class Assignment:
    source: str
    title: str
    problems: tuple[Problem, ...]

    @property
    def possible(self) -> float:
        return sum(item.points for problem in self.problems for item in problem.items)

    def problem(self, name: str) -> Problem | None:
        return next((p for p in self.problems if p.name == name), None)


def models_folder() -> str | None:
    """The bundled models: beside the package in a checkout, or installed with it."""
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    for candidate in (os.path.join(here, "models"), os.path.join(os.path.dirname(here), "models")):
        if os.path.isdir(candidate):
            return candidate
    return None


class _Reader:
    def __init__(self, source: str) -> None:
        self.source = source
        self.errors: list[ModelgenError] = []

    def error(self, message: str, loc: Location) -> None:
        self.errors.append(SpecError(message, loc))

    def mapping(self, node: YNode, what: str, keys: tuple[str, ...] | None) -> dict[str, YNode]:
        if not isinstance(node.value, dict):
            self.error(f"{what} must be a mapping, not {node.kind()}", node.loc)
            return {}
        if keys is not None:
            for key, loc in node.keys.items():
                if key not in keys:
                    hint = did_you_mean(key, keys) or f"; known keys: {', '.join(keys)}"
                    self.error(f"unknown key '{key}' in {what}{hint}", loc)
        return node.value

    def text(self, node: YNode | None, what: str, default: str = "") -> str:
        if node is None:
            return default
        if isinstance(node.value, (dict, list)) or node.value is None:
            self.error(f"{what} must be text, not {node.kind()}", node.loc)
            return default
        return node.raw

    def number(self, node: YNode, what: str, most: float | None = None) -> float:
        value = node.value
        if (
            isinstance(value, bool)
            or not isinstance(value, (int, float))
            or not math.isfinite(value)
        ):
            self.error(f"{what} must be a number, not {node.kind()} ({node.raw!r})", node.loc)
            return 0.0
        if value < 0 or (most is not None and value > most):
            bound = f"between 0 and {most:g}" if most is not None else "0 or more"
            self.error(f"{what} must be {bound}, not {value:g}", node.loc)
            return 0.0
        return float(value)

    def flag(self, node: YNode | None, what: str, default: bool) -> bool:
        if node is None:
            return default
        if not isinstance(node.value, bool):
            self.error(f"{what} must be true or false, not {node.raw!r}", node.loc)
            return default
        return node.value

    def credit(self, node: YNode | None, what: str) -> dict[str, float]:
        if node is None:
            return {}
        shares = {}
        for kind, value in self.mapping(node, what, None).items():
            if kind not in CREDIT_KEYS:
                hint = did_you_mean(kind, CREDIT_KEYS) or f"; fault kinds: {', '.join(CREDIT_KEYS)}"
                self.error(f"unknown fault kind '{kind}' in {what}{hint}", node.keys[kind])
                continue
            shares[kind] = self.number(value, f"the partial credit for '{kind}'", most=1.0)
        return shares

    def spec(self, node: YNode | None, problem: str, loc: Location) -> str:
        if node is None:
            self.error(f"problem '{problem}' needs a spec (a bundled model or a path)", loc)
            return ""
        name = self.text(node, "'spec'")
        if not name:
            return ""
        beside = os.path.join(os.path.dirname(self.source), name)
        if os.path.isfile(beside):
            return os.path.normpath(beside)
        folder = models_folder()
        bundled = os.path.join(folder, f"{name}.yaml") if folder else ""
        if bundled and "/" not in name and os.path.isfile(bundled):
            return bundled
        known = sorted(f[:-5] for f in os.listdir(folder) if f.endswith(".yaml")) if folder else []
        hint = did_you_mean(name, known)
        self.error(
            f"no spec '{name}': neither a file beside the assignment nor a bundled model{hint}",
            node.text_start,
        )
        return ""

    def item(
        self, key: str, node: YNode, problem: str, defaults: dict[str, float], at: Location
    ) -> Item | None:
        what = f"item '{key}' of problem '{problem}'"
        if isinstance(node.value, dict):
            fields = self.mapping(node, what, _ITEM)
        else:
            fields = {"points": node}
        prompt = fields.get("text")
        kind = TEXT if prompt is not None else key
        if kind not in ITEM_KINDS and kind != TEXT:
            hint = did_you_mean(key, ITEM_KINDS) or (
                f"; an item is one of {', '.join(ITEM_KINDS)}, or free text (give 'text:')"
            )
            self.error(f"unknown item '{key}' in problem '{problem}'{hint}", at)
            return None
        if kind == TEXT and key in KINDS:
            self.error(f"a free-text item needs a name of its own, not '{key}'", at)
            return None
        points = (
            self.number(fields["points"], f"the points of {what}") if "points" in fields else 1.0
        )
        credit = {
            **defaults,
            **self.credit(fields.get("partial_credit"), f"the partial credit of {what}"),
        }
        return Item(
            key,
            kind,
            points,
            self.flag(fields.get("required"), f"'required' of {what}", True),
            tuple(sorted(credit.items())),
            self.text(fields.get("title"), f"the title of {what}", _TITLES.get(key, key)),
            self.text(prompt, f"the text of {what}"),
        )

    def problem(self, name: str, node: YNode, defaults: dict[str, float]) -> Problem | None:
        fields = self.mapping(node, f"problem '{name}'", _PROBLEM)
        if not fields:
            return None
        shares = {
            **defaults,
            **self.credit(fields.get("partial_credit"), f"the partial credit of problem '{name}'"),
        }
        spec = self.spec(fields.get("spec"), name, node.loc)
        items_node = fields.get("items")
        items: list[Item] = []
        if items_node is None:
            self.error(f"problem '{name}' needs items (ode: 2, order: 1, ...)", node.loc)
        else:
            for key, value in self.mapping(
                items_node, f"the items of problem '{name}'", None
            ).items():
                item = self.item(key, value, name, shares, items_node.keys[key])
                if item is not None:
                    items.append(item)
        return Problem(
            name,
            self.text(fields.get("title"), f"the title of problem '{name}'", name),
            spec,
            tuple(items),
            self.flag(fields.get("fixed_states"), f"'fixed_states' of problem '{name}'", False),
        )


def read_assignment(path: str) -> Assignment:
    """Read and validate an assignment file; raises ErrorList (every error) or SpecError."""
    tree = read_yaml(path)
    reader = _Reader(path)
    fields = reader.mapping(tree, "an assignment", _TOP)
    defaults = reader.credit(fields.get("partial_credit"), "the partial credit")
    problems: list[Problem] = []
    node = fields.get("problems")
    if node is None:
        reader.error("an assignment needs problems (hw1: {spec: ..., items: ...})", tree.loc)
    else:
        for name, value in reader.mapping(node, "'problems'", None).items():
            if name in ("student", "id", "latex"):
                reader.error(f"a problem cannot be called '{name}'", node.keys[name])
                continue
            problem = reader.problem(name, value, defaults)
            if problem is not None:
                problems.append(problem)
    if reader.errors:
        raise ErrorList(reader.errors)
    title = reader.text(fields.get("title"), "the title", os.path.basename(path))
    return Assignment(path, title, tuple(problems))
