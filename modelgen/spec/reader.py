"""The typed readers a spec loader is built from: text, lists, mappings, expressions and
declared names, each recording its error (with the place in the file) and going on."""

from __future__ import annotations

import re
from typing import Any

import sympy

from modelgen.elements.base import FieldSpec
from modelgen.elements.pathway import DELTA
from modelgen.errors import ErrorList, ExprError, Location, ModelgenError, SpecError, did_you_mean
from modelgen.expr import symbols
from modelgen.expr.build import build_equation, build_expression
from modelgen.expr.namespace import RESERVED, Namespace
from modelgen.spec.fields import Key
from modelgen.spec.model import Signal
from modelgen.spec.yamltree import YNode

LAPLACE = "s"  # the variable of G(s): a parameter named s would read as m s^2 + s s + k
IDENTIFIER = re.compile(r"[A-Za-z][A-Za-z0-9_]*\Z")
MAX_NAME = 32


class Collector:
    """Gathers the errors of one pass over a spec, so that all are reported together."""

    def __init__(self) -> None:
        self.errors: list[ModelgenError] = []

    def add(self, message: str, loc: Location) -> None:
        self.errors.append(SpecError(message, loc))

    def record(self, error: ModelgenError) -> None:
        if isinstance(error, ErrorList):
            self.errors.extend(error.errors)
        else:
            self.errors.append(error)


class Reader:
    """State shared by the loader's passes: the errors so far, the names declared so far."""

    def __init__(self, tree: YNode, file: str) -> None:
        self.tree = tree
        self.file = file
        self.errors = Collector()
        self.latex_names: dict[str, str] = {}  # a declared name -> its LaTeX (the latex field)
        self.namespace = Namespace()
        self.declared: dict[str, tuple[str, Location]] = {}
        self.references: dict[str, Signal] = {}
        self._parameters: tuple[int, Namespace] | None = None
        self._law_space: Namespace | None = None
        self.refused: set[str] = set()  # reserved names a declaration tried to take
        self.output_names: set[str] = set()  # names an output takes before a node voltage may

    def text(self, node: YNode | None, what: str) -> str:
        if node is None or node.value is None:
            return ""
        if isinstance(node.value, (dict, list)):
            self.errors.add(f"{what} must be text, not {node.kind()}", node.loc)
            return ""
        return node.raw

    def latex(self, name: str, node: YNode | None) -> None:
        """A declaration's ``latex`` field: safe LaTeX for the name (letters, digits, _ ^ { } '
        and a fixed set of commands), or an error at the field."""
        text = self.text(node, f"the latex of '{name}'").strip()
        if node is None or not text:
            return
        problem = latex_problem(text)
        if problem:
            self.errors.add(f"the latex of '{name}' {problem}", node.loc)
        else:
            self.latex_names[name] = text

    def text_list(self, node: YNode | None, what: str) -> tuple[str, ...]:
        if node is None or node.value is None:
            return ()
        if isinstance(node.value, str):
            return (node.value,)
        if not isinstance(node.value, list):
            self.errors.add(f"{what} must be a list of text, not {node.kind()}", node.loc)
            return ()
        return tuple(self.text(item, f"each entry of {what}") for item in node.value)

    def mapping(self, node: YNode | None, what: str) -> dict[str, YNode]:
        if node is None or node.value is None:
            return {}
        if not isinstance(node.value, dict):
            self.errors.add(f"{what} must be a mapping, not {node.kind()}", node.loc)
            return {}
        return node.value

    def check_keys(
        self,
        node: YNode,
        allowed: tuple[Key, ...] | tuple[FieldSpec, ...],
        what: str,
        extra: tuple[str, ...] = (),
    ) -> None:
        names = [key.name for key in allowed] + list(extra)
        for key, loc in node.keys.items():
            if key not in names:
                hint = did_you_mean(key, names) or f"; known fields: {', '.join(names)}"
                self.errors.add(f"unknown field '{key}' in {what}{hint}", loc)

    def expression(
        self, node: YNode, namespace: Namespace, what: str, form: str = "expression"
    ) -> Any:
        """Parse an expression-valued node; returns None (and records the error) on failure."""
        if (
            isinstance(node.value, bool)
            or node.value is None
            or isinstance(node.value, (dict, list))
        ):
            self.errors.add(f"{what} must be an expression, not {node.kind()}", node.loc)
            return None
        source = node.raw
        try:
            if form == "equation":
                return build_equation(source, namespace)
            return build_expression(source, namespace)
        except ExprError as exc:
            # A use of a name already refused at its declaration is not a second error.
            if not any(exc.message.startswith(f"unknown name '{n}'") for n in self.refused):
                self.errors.record(exc.at(node.text_start))
            return None

    def declare(self, name: str, role: str, loc: Location) -> bool:
        if len(name) > MAX_NAME or not IDENTIFIER.match(name):
            self.errors.add(
                f"'{name[:40]}' is not a valid name: use ASCII letters, digits and "
                f"'_', starting with a letter, at most {MAX_NAME} characters",
                loc,
            )
            return False
        if name in RESERVED or name == DELTA:
            what = {
                "t": "the time",
                "ground": "the fixed ground",
                DELTA: "the stretch in force laws: a spring's or damper's law is written in "
                "delta and delta'",
                "pi": "the constant pi",
                "diff": "the derivative",
            }.get(name, "a function")
            self.errors.add(f"'{name}' is reserved ({what}); choose another name", loc)
            self.refused.add(name)
            return False
        if name == LAPLACE and role == "parameter":
            self.errors.add(
                f"'{name}' is reserved for parameters (the Laplace variable s of transfer "
                "functions); choose another name",
                loc,
            )
            return False
        if name in self.declared:
            first_role, first = self.declared[name]
            self.errors.add(
                f"'{name}' is already declared as a {first_role} at line "
                f"{first.line}; names must be unique",
                loc,
            )
            return False
        self.declared[name] = (role, loc)
        return True

    def flag(self, fields: dict[str, YNode], key: str, default: bool) -> bool:
        node = fields.get(key)
        if node is None:
            return default
        if not isinstance(node.value, bool):
            self.errors.add(f"'{key}' must be true or false, not {node.kind()}", node.loc)
            return default
        return node.value

    def parameter_namespace(self) -> Namespace:
        """The parameters alone (for stiffnesses, inertias): cached, since a large spec asks
        for it once per element."""
        count = len(self.namespace.entries)
        if self._parameters is None or self._parameters[0] != count:
            only = Namespace(
                {
                    name: entry
                    for name, entry in self.namespace.entries.items()
                    if entry.kind == "parameter"
                }
            )
            self._parameters = (count, only)
        return self._parameters[1]

    def mentions_reference(self, expr: sympy.Expr, node: YNode) -> bool:
        for name in self.references:
            if expr.has(symbols.signal(name)):
                self.errors.add(
                    f"'{name}' is the reference: it specifies the desired behaviour "
                    "and does not enter the plant equations (Lecture 2 §3)",
                    node.loc,
                )
                return True
        return False


# The commands a declared name's LaTeX may use: letters, accents and fonts, nothing else.
LATEX_COMMANDS = frozenset(
    {
        *[
            "alpha",
            "beta",
            "gamma",
            "delta",
            "epsilon",
            "varepsilon",
            "zeta",
            "eta",
            "theta",
            "vartheta",
            "iota",
            "kappa",
            "lambda",
            "mu",
            "nu",
            "xi",
            "pi",
            "rho",
            "sigma",
            "tau",
            "upsilon",
            "phi",
            "varphi",
            "chi",
            "psi",
            "omega",
            "Gamma",
            "Delta",
            "Theta",
            "Lambda",
            "Xi",
            "Pi",
            "Sigma",
            "Phi",
            "Psi",
            "Omega",
        ],
        *[
            "mathit",
            "mathrm",
            "mathbf",
            "mathsf",
            "mathcal",
            "boldsymbol",
            "hat",
            "bar",
            "tilde",
            "vec",
            "check",
            "breve",
        ],
    }
)
_LATEX_TOKEN = re.compile(r"\\([A-Za-z]+)|[A-Za-z0-9_^{}' ,.]")


def latex_problem(text: str) -> str:
    """What makes ``text`` unsafe or unbalanced as a name's LaTeX ('' when nothing does)."""
    if len(text) > 80:
        return "is longer than 80 characters"
    position, depth = 0, 0
    while position < len(text):
        match = _LATEX_TOKEN.match(text, position)
        if match is None:
            return f"may not hold '{text[position]}' (letters, digits, _ ^ {{ }} and \\commands)"
        command = match.group(1)
        if command is not None and command not in LATEX_COMMANDS:
            return f"uses \\{command}; a name's LaTeX may use Greek letters, accents and fonts"
        depth += {"{": 1, "}": -1}.get(match.group(0), 0)
        if depth < 0:
            return "closes a brace it never opened"
        position = match.end()
    return "has an unclosed brace" if depth else ""
