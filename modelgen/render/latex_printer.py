"""LaTeX in the course's notation: \\dot{q}, \\theta, b_{\\theta}, k_{1}; aligned ODEs; bmatrix.

Expressions are printed by a sympy ``LatexPrinter`` subclass (per-type ``_print_X`` methods,
no string post-editing); equations keep the canonical term order of ``analysis.terms``, so the
LaTeX reads like the text output. Every piece of spec text goes through ``escape_text``.
"""

from __future__ import annotations

import re
from collections.abc import Mapping, Sequence
from decimal import Decimal

import sympy
from sympy.core.function import AppliedUndef
from sympy.printing.latex import LatexPrinter
from sympy.printing.precedence import PRECEDENCE

from modelgen.analysis.canonical import ODE
from modelgen.analysis.model import Model
from modelgen.analysis.statespace import Matrix
from modelgen.analysis.terms import (
    Term,
    join_terms,
    plain_product,
    signed_coefficient,
    split_terms,
)
from modelgen.expr.printer import SignedSums, float_text, short_float
from modelgen.expr.syntax import GREEK
from modelgen.render.grouping import grouped, grouped_sides
from modelgen.render.latex_escape import escape_text

# The Greek words the parser turns θ into (its table spells λ "lambda_"): each is a TeX command.
GREEK_LETTERS = frozenset(name.rstrip("_") for name in GREEK.values())
_NAME = re.compile(r"[A-Za-z][A-Za-z0-9_]*'*\Z")


def latex_name(name: str, names: Mapping[str, str] | None = None) -> str:
    """theta -> \\theta, b_theta -> b_{\\theta}, k1 -> k_{1}, x1'' -> \\ddot{x}_{1},
    q''' -> q^{(3)}; ``names`` holds the spec's own LaTeX of a name (mu: \\mathit{mu})."""
    stem = name.rstrip("'")
    if names and stem in names:
        primes = len(name) - len(stem)
        tex = names[stem]
        if primes in (1, 2):
            return rf"\{'d' * (primes - 1)}dot{{{tex}}}"
        return f"{{{tex}}}^{{({primes})}}" if primes else tex
    if not _NAME.match(name):
        return rf"\text{{{escape_text(name)}}}"
    base = name.rstrip("'")
    order = len(name) - len(base)
    head, *subscripts = [part for part in base.split("_") if part]
    letters = head.rstrip("0123456789")
    if letters != head:  # k1, theta2: trailing digits are a subscript
        subscripts.insert(0, head[len(letters) :])
    if letters in GREEK_LETTERS:
        head_tex = "\\" + letters
    elif len(letters) == 1:
        head_tex = letters
    else:
        head_tex = rf"\mathit{{{letters}}}"
    if order in (1, 2):
        head_tex = rf"\{'d' * (order - 1)}dot{{{head_tex}}}"
    tex = head_tex
    if subscripts:
        tex += "_{" + ",".join(_subscript(part) for part in subscripts) + "}"
    if order > 2:
        tex += f"^{{({order})}}"
    return tex


def _subscript(part: str) -> str:
    letters = part.rstrip("0123456789")
    digits = part[len(letters) :]
    if letters in GREEK_LETTERS:
        return "\\" + letters + digits
    if len(letters) > 1:  # a word is a label: v_{\mathrm{in}}
        return rf"\mathrm{{{letters}}}" + digits
    return part


# Beyond 10^±POSITIONAL a float prints in scientific form.
POSITIONAL = 16


def float_latex(value: float | str) -> str:
    r"""A float as LaTeX that reads back as the float its text shows: the digits of its shortest
    decimal at 15 significant digits (expr/printer.py's short_float, as text and JSON write it),
    or the text given (float_text's, past a double's range), positionally (0.000015,
    -0.0000482253086419753), or beyond 10^±16 as an integer times a power of ten
    (6626 \cdot 10^{-37}), which reads back exactly. A decimal mantissa times 10^e
    (1.5 \cdot 10^{-5}) would be read as a product of two rounded floats."""
    text = value if isinstance(value, str) else short_float(value)
    if "e" not in text:
        return text
    sign, digits, power = Decimal(text).as_tuple()
    lead = "-" if sign else ""
    if -POSITIONAL <= int(power) + len(digits) <= POSITIONAL:
        return lead + format(Decimal(text).copy_abs(), "f")
    return rf"{lead}{''.join(map(str, digits))} \cdot 10^{{{power}}}"


class ModelLatexPrinter(SignedSums, LatexPrinter):
    """sympy's LaTeX printer with modelgen's names and the spec's factor order (m g l)."""

    printmethod = "_modelgen_latex"

    def __init__(
        self, order: Mapping[str, int] | None = None, names: Mapping[str, str] | None = None
    ) -> None:
        super().__init__({"order": "none", "fold_func_brackets": True})
        self.name_order = dict(order or {})  # the factor order, shared with the text printer
        self.names = dict(names or {})  # the spec's latex field of each name that has one

    def _print_Symbol(self, expr: sympy.Symbol, style: str = "plain") -> str:
        return latex_name(expr.name, self.names)

    def _print_Function(self, expr: sympy.Function, exp: str | None = None) -> str:
        if isinstance(expr, AppliedUndef):  # m(t), not m{\left(t \right)}
            tex = f"{latex_name(type(expr).__name__, self.names)}({', '.join(map(self._print, expr.args))})"
            return f"{tex}^{{{exp}}}" if exp is not None else tex
        # \sin\theta, but \operatorname{atan}{\left(b k \right)}: only a lone symbol may go
        # without brackets, or atan(b k) would read as atan(b) k.
        self._settings["fold_func_brackets"] = len(expr.args) == 1 and expr.args[0].is_Symbol
        return super()._print_Function(expr, exp)

    def _print_Derivative(self, expr: sympy.Derivative) -> str:
        r"""\dot{l}(t): the rate of a parameter l(t) that changes with time."""
        function = expr.expr
        order = sum(count for _, count in expr.variable_count)
        if isinstance(function, AppliedUndef) and order <= 2:
            accent = r"\dot" if order == 1 else r"\ddot"
            return f"{accent}{{{latex_name(type(function).__name__)}}}(t)"
        return super()._print_Derivative(expr)

    def _print_Exp1(self, expr: sympy.Expr) -> str:
        return r"\exp(1)"  # a bare e would read as a parameter named e

    def _print_sign(self, expr: sympy.Expr, exp: str | None = None) -> str:
        tex = rf"\operatorname{{sgn}}({self._print(expr.args[0])})"
        return f"{tex}^{{{exp}}}" if exp is not None else tex

    def _print_Heaviside(self, expr: sympy.Expr, exp: str | None = None) -> str:
        # sympy writes \theta(x), which would read as our angle theta.
        tex = rf"\operatorname{{H}}({self._print(expr.args[0])})"
        return f"{tex}^{{{exp}}}" if exp is not None else tex

    def _print_atan2(self, expr: sympy.Expr, exp: str | None = None) -> str:
        tex = rf"\operatorname{{atan2}}({', '.join(map(self._print, expr.args))})"
        return f"{tex}^{{{exp}}}" if exp is not None else tex

    def _print_Pi(self, expr: sympy.Expr) -> str:
        return r"\pi"

    def _print_Rational(self, expr: sympy.Rational) -> str:
        if expr.q == 1:
            return str(expr.p)
        return ("-" if expr.p < 0 else "") + rf"\frac{{{abs(expr.p)}}}{{{expr.q}}}"

    def _print_Float(self, expr: sympy.Float) -> str:
        return float_latex(float_text(expr))

    def _group(self, text: str) -> str:
        return rf"\left({text}\right)"

    def _product_parts(
        self, coefficient: sympy.Expr, numerator: list[sympy.Expr], denominator: list[sympy.Expr]
    ) -> tuple[list[str], list[str]]:
        # A fraction bar groups: \frac{k_{s} + k_{t}}{m_{u}} needs no parentheses.
        alone = len(numerator) == 1 and coefficient == 1 and bool(denominator)
        top = [
            self._print(f) if alone else self.parenthesize(f, PRECEDENCE["Mul"], strict=False)
            for f in numerator
        ]
        # A lone sum under the bar needs no parentheses; beside a number it does: 2 (b + m).
        single = len(denominator) == 1 and not (coefficient.is_Rational and coefficient.q != 1)
        bottom = [
            self._print(f) if single else self.parenthesize(f, PRECEDENCE["Mul"], strict=False)
            for f in denominator
        ]
        return top, bottom

    def _join_product(self, top: list[str], bottom: list[str]) -> str:
        text = " ".join(top)
        return rf"\frac{{{text}}}{{{' '.join(bottom)}}}" if bottom else text


def term_latex(term: Term, printer: ModelLatexPrinter) -> tuple[bool, str]:
    """(negative, LaTeX) of one term, split as ``terms.term_text`` splits it: a coefficient
    free of the variables, then the monomial; (b_{1} + b_{2}) \\dot{x}_{1}, \\frac{1}{C} q_{e}."""
    negative, coefficient = signed_coefficient(term)
    monomial = term.monomial
    if monomial == 1:
        return negative, printer.doprint(coefficient)
    mono = printer.parenthesize(monomial, PRECEDENCE["Mul"], strict=False)
    product = plain_product(monomial)
    if product is not None:
        mono = " ".join(printer.parenthesize(f, PRECEDENCE["Mul"], strict=False) for f in product)
    if monomial.is_Add:
        mono = rf"\left({printer.doprint(monomial)}\right)"
    if coefficient == 1:
        return negative, mono
    if coefficient.is_Add:
        return negative, rf"\left({printer.doprint(coefficient)}\right) {mono}"
    numerator, denominator = coefficient.as_numer_denom()
    if numerator == 1 and denominator != 1:
        return negative, rf"\frac{{1}}{{{printer.doprint(denominator)}}} {mono}"
    return negative, f"{printer.doprint(coefficient)} {mono}"


def join_terms_latex(terms: Sequence[Term], printer: ModelLatexPrinter) -> str:
    return join_terms(terms, printer, term_latex)


def signed_sum(parts: Sequence[str]) -> str:
    """Join printed terms with + and -, each already carrying its own sign."""
    out = ""
    for index, part in enumerate(parts):
        if index == 0:
            out = part
        elif part.startswith("-"):
            out += f" - {part[1:]}"
        else:
            out += f" + {part}"
    return out or "0"


class LatexModel:
    """A model's expressions, equations and matrices in LaTeX (the counterpart of
    ``render.math.ModelPrinter``)."""

    def __init__(self, model: Model) -> None:
        self.model = model
        self.printer = ModelLatexPrinter(model.order_names, dict(model.spec.latex_names))
        form = model.state_space
        order = [s.symbol for s in form.states] + list(form.inputs) + list(form.disturbances)
        self.state_order = {symbol: index for index, symbol in enumerate(order)}.get

    def expr(self, expr: sympy.Expr) -> str:
        return self.printer.doprint(expr)

    def symbol(self, name: str) -> str:
        return latex_name(name, self.printer.names)

    def ode(self, ode: ODE) -> tuple[str, str]:
        lhs, rhs = grouped_sides(ode.lhs, ode.rhs)
        return join_terms_latex(lhs, self.printer), join_terms_latex(rhs, self.printer)

    def ordered(self, expr: sympy.Expr) -> str:
        """An expression of the states and inputs, terms in state order (x1, x2, u, d)."""
        return join_terms_latex(grouped(split_terms(expr, self.state_order)), self.printer)

    def state_equations(self) -> list[tuple[str, str]]:
        form = self.model.state_space
        return [(self.symbol(s.name + "'"), self.ordered(f)) for s, f in zip(form.states, form.f)]

    def output_equations(self) -> list[tuple[str, str]]:
        form = self.model.state_space
        return [(self.symbol(n), self.ordered(h)) for n, h in zip(form.outputs, form.h)]

    def bmatrix(self, matrix: Matrix) -> str:
        rows = [
            " & ".join(self.expr(matrix.get(i, j)) for j in range(matrix.cols))
            for i in range(matrix.rows)
        ]
        return (
            "\\begin{bmatrix}\n"
            + " \\\\\n".join(f"    {row}" for row in rows)
            + ("\n  \\end{bmatrix}")
        )

    def column(self, entries: Sequence[str]) -> str:
        return r"\begin{bmatrix} " + r" \\ ".join(entries) + r" \end{bmatrix}"


def repr_latex(model: Model) -> str:
    """The ODEs, then the state and output equations, as one aligned display for Jupyter."""
    show = LatexModel(model)
    rows = [show.ode(ode) for ode in model.odes]
    rows += show.state_equations() + show.output_equations()
    body = r" \\ ".join(f"{lhs} &= {rhs}" for lhs, rhs in rows)
    return f"$$\\begin{{aligned}} {body} \\end{{aligned}}$$"
