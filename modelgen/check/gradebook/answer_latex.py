"""A student's answer in LaTeX notation, as they wrote it (their terms, in their order).

The answer is parsed with modelgen's own parser into its syntax tree and printed from that
tree: nothing of the student's text reaches TeX except through the printer (names go through
``latex_name``, anything else through ``escape_text``), so a LaTeX answer cannot smuggle a
command into the feedback document. An answer that does not parse is quoted as escaped text.
"""

from __future__ import annotations

import re

from modelgen.errors import ModelgenError
from modelgen.expr.latex import parse_latex
from modelgen.expr.syntax import Binary, Call, Equation, Matrix, Name, Node, Num, Unary, parse
from modelgen.render.latex_escape import escape_text
from modelgen.render.latex_printer import GREEK_LETTERS, latex_name

_FUNCTIONS = {
    "sin": r"\sin",
    "cos": r"\cos",
    "tan": r"\tan",
    "asin": r"\arcsin",
    "acos": r"\arccos",
    "atan": r"\arctan",
    "sinh": r"\sinh",
    "cosh": r"\cosh",
    "tanh": r"\tanh",
    "exp": r"\exp",
    "log": r"\log",
    "ln": r"\ln",
    "min": r"\min",
    "max": r"\max",
    "sign": r"\operatorname{sign}",
    "sgn": r"\operatorname{sgn}",
    "heaviside": r"\operatorname{H}",
    "atan2": r"\operatorname{atan2}",
}
_CONDITION = re.compile(r"\s*([A-Za-z][A-Za-z0-9_]*'*)\s*\(\s*0\s*\)\s*\Z")
_RANK = {"+": 1, "-": 1, "*": 2, "/": 2, "^": 4}


def _rank(node: Node) -> int:
    if isinstance(node, Binary):
        return _RANK[node.op]
    if isinstance(node, Unary):
        return 3
    return 5


def _wrapped(node: Node, below: int) -> str:
    text = _tex(node)
    return rf"\left({text}\right)" if _rank(node) < below else text


def _tex(node: Node) -> str:
    if isinstance(node, Num):
        return escape_text(node.text)
    if isinstance(node, Name):
        return latex_name(node.name + "'" * node.primes)
    if isinstance(node, Unary):
        return f"{node.op}{_wrapped(node.operand, 2)}"
    if isinstance(node, Binary):
        return _binary(node)
    if isinstance(node, Call):
        args = ", ".join(_tex(arg) for arg in node.args)
        if node.function == "sqrt":
            return rf"\sqrt{{{args}}}"
        if node.function == "abs":
            return rf"\left|{args}\right|"
        head = _FUNCTIONS.get(node.function) or latex_name(node.function)
        return rf"{head}\left({args}\right)"
    if isinstance(node, Equation):
        return f"{_tex(node.left)} = {_tex(node.right)}"
    if isinstance(node, Matrix):
        rows = r" \\ ".join(" & ".join(_tex(cell) for cell in row) for row in node.rows)
        return rf"\begin{{bmatrix}} {rows} \end{{bmatrix}}"
    return escape_text(str(node))


def _binary(node: Binary) -> str:
    if node.op == "/":
        return rf"\frac{{{_tex(node.left)}}}{{{_tex(node.right)}}}"
    if node.op == "^":
        return rf"{_wrapped(node.left, 5)}^{{{_tex(node.right)}}}"
    if node.op == "*":
        left, right = _wrapped(node.left, 2), _wrapped(node.right, 3)
        # A number after a factor needs a dot: 2 3 would read as 23.
        joint = r" \cdot " if isinstance(node.right, Num) or right[:1].isdigit() else " "
        return f"{left}{joint}{right}"
    right = _wrapped(node.right, 2) if node.op == "-" else _tex(node.right)
    return f"{_tex(node.left)} {node.op} {right}"


# What modelgen's LaTeX printer writes in a feedback message's math: these commands, the
# escaped specials, and plain ASCII; nothing that reads a file, defines or writes (\input,
# \def, \write18, \begin{filecontents}) nor a ^^ character code.
_PRINTED = ("frac", "dfrac", "dot", "ddot", "left", "right", "cdot", "sqrt", "pi", "exp", "infty")
_WORDS = ("mathit", "mathrm", "operatorname", "text", "ensuremath", "backslash")
_TRIGONOMETRY = ("sin", "cos", "tan", "cot", "sec", "csc", "sinh", "cosh", "tanh", "log", "ln")
_COMMANDS = frozenset(
    {
        *GREEK_LETTERS,
        *(tex.lstrip("\\") for tex in _FUNCTIONS.values() if not tex.startswith("\\operatorname")),
        *_PRINTED,
        *_WORDS,
        *_TRIGONOMETRY,
    }
)
_COMMAND = re.compile(r"\\([A-Za-z]+|[{}_&#%,;! |$^~])")
_PLAIN = re.compile(r"[A-Za-z0-9 +\-*/=^_{}()\[\],.'|<>:]*")


def safe_math(tex: str) -> bool:
    """Whether ``tex`` is math as modelgen's printer writes it (see _COMMANDS): it may then go
    into a document as it is."""
    if "^^" in tex or tex.count("{") != tex.count("}"):
        return False
    for command in _COMMAND.finditer(tex):
        name = command.group(1)
        if name.isalpha() and name not in _COMMANDS:
            return False
    return bool(_PLAIN.fullmatch(_COMMAND.sub("", tex)))


def message_latex(message: str, latex: bool) -> str:
    """A feedback message as LaTeX text: its $...$ pieces (the math of feedback on a LaTeX
    answer) as math where they are what the printer writes, everything else escaped."""
    pieces = message.split("$")
    if not latex or len(pieces) % 2 == 0:
        return escape_text(message)
    out = []
    for index, piece in enumerate(pieces):
        if index % 2 == 0:
            out.append(escape_text(piece))
        elif piece.strip() and safe_math(piece):
            out.append(f"${piece}$")
        else:
            out.append(r"\texttt{" + escape_text(piece) + "}")
    return "".join(out)


def _parts(text: str) -> list[str]:
    """A list answer (q(0), q'(0)) split at its top-level commas."""
    parts, depth, start = [], 0, 0
    for index, ch in enumerate(text):
        depth += ch in "([{"
        depth -= ch in ")]}"
        if ch == "," and depth == 0:
            parts.append(text[start:index])
            start = index + 1
    parts.append(text[start:])
    return [part.strip() for part in parts if part.strip()]


def _part(text: str) -> str:
    condition = _CONDITION.match(text)  # q'(0): an initial condition
    if condition:
        return latex_name(condition.group(1)) + "(0)"
    return _tex(parse(text, "either"))


def answer_latex(text: str, latex: bool = False) -> str | None:
    """The answer as LaTeX math (without $), or None if it does not parse."""
    try:
        if latex:
            return _tex(parse_latex(text, (), "either"))
        if text.lstrip().startswith("[") or "," not in text:
            return _tex(parse(text, "either"))
        return ", ".join(_part(part) for part in _parts(text))
    except (ModelgenError, RecursionError):
        return None
