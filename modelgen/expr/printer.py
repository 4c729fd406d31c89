"""Print sympy expressions back in modelgen's own syntax (parseable) or its display form.

The syntax form (``m*q'' + b*q' + k*q``) is what JSON carries and what parses back to the same
expression; the display form (``m q'' + b q' + k q``, θ for theta) is the textbook look for a
terminal. Factors of a product are ordered as the spec declares its names (m g l sin θ).
"""

from __future__ import annotations

import math
from collections.abc import Mapping

import sympy
from mpmath.libmp import to_str
from sympy.printing.precedence import PRECEDENCE, precedence
from sympy.printing.str import StrPrinter

from modelgen.expr import symbols
from modelgen.expr.tokens import GREEK

# A float64 holds every decimal of up to 15 significant digits exactly (its 53 bits are 15.95
# decimal digits), so rounding to 15 keeps each number a user wrote and drops the noise of
# arithmetic in the last bit.
SIGNIFICANT_DIGITS = 15


def short_float(value: float) -> str:
    """A float as the shortest decimal of its value at SIGNIFICANT_DIGITS: 17.76 and 0.027 as
    written (not 0.026999999999999996, which 0.3 - 0.273 gives), 1e-05 in Python's form."""
    if not math.isfinite(value):
        return repr(value)
    return repr(float(f"{value:.{SIGNIFICANT_DIGITS}g}"))


_GREEK_NAMES = {name: letter for letter, name in GREEK.items()}
_FUNCTION_NAMES = {"Abs": "abs", "Heaviside": "heaviside", "Min": "min", "Max": "max"}


def display_name(name: str) -> str:
    """theta -> θ, b_theta -> b_θ, q_e -> q_e: Greek letter names shown as letters."""
    base = name.rstrip("'")
    primes = name[len(base) :]
    return "_".join(_greek(part) for part in base.split("_")) + primes


def _greek(part: str) -> str:
    """theta -> θ and theta1 -> θ1 (a Greek word, then digits)."""
    word = part.rstrip("0123456789")
    letter = _GREEK_NAMES.get(word)
    return letter + part[len(word) :] if letter else part


class SignedSums:
    """Sums and products signed the way modelgen writes them, shared by the text and LaTeX
    printers: a product's sign is its numeric coefficient's, and a sum keeps sympy's fixed
    argument order with numbers last (x - 1), which avoids the costly as_ordered_terms sort."""

    def _group(self, text: str) -> str:
        return f"({text})"

    name_order: dict[str, int]

    def _factor_key(self, factor: sympy.Expr) -> tuple[int, int, str]:
        """Factors in the spec's declaration order (m g l), text and LaTeX alike."""
        base = factor.base if factor.is_Pow else factor
        if isinstance(base, sympy.Symbol):
            name = base.name.rstrip("'")
            return (0, self.name_order.get(name, 10_000), base.name)
        if isinstance(base, sympy.Function) and base.args == (symbols.t,):
            return (0, self.name_order.get(type(base).__name__, 10_000), str(base))
        # Anything else keeps its place: sympy's own argument order is fixed and deterministic,
        # and the sort is stable.
        return (1, 0, "")

    def _product_parts(
        self, coefficient: sympy.Expr, numerator: list[sympy.Expr], denominator: list[sympy.Expr]
    ) -> tuple[list[str], list[str]]:
        """The printed factors above and below the bar (the coefficient not yet in)."""
        raise NotImplementedError

    def _join_product(self, top: list[str], bottom: list[str]) -> str:
        raise NotImplementedError

    def _positive_product(self, coefficient: sympy.Expr, rest: sympy.Expr) -> str:
        """A product with a positive coefficient: the factors with negative powers go below the
        bar, each side in declaration order, the coefficient's numerator and denominator first
        on each side (k/m, 2 g/l); subclasses print the factors and the bar."""
        numerator: list[sympy.Expr] = []
        denominator: list[sympy.Expr] = []
        one, minus_one = sympy.S.One, sympy.S.NegativeOne
        for factor in sympy.Mul.make_args(rest):
            if factor.is_Pow and factor.exp.is_Rational and factor.exp.is_negative:
                exponent = factor.exp
                denominator.append(
                    factor.base if exponent is minus_one else sympy.Pow(factor.base, -exponent)
                )
            elif factor is not one and not (factor.is_Number and factor == 1):
                numerator.append(factor)
        numerator.sort(key=self._factor_key)
        denominator.sort(key=self._factor_key)
        top, bottom = self._product_parts(coefficient, numerator, denominator)
        if coefficient.is_Rational:
            if coefficient.p != 1 or not top:
                top.insert(0, str(coefficient.p))
            if coefficient.q != 1:
                bottom.insert(0, str(coefficient.q))
        elif coefficient != 1:
            top.insert(0, self._print(coefficient))  # type: ignore[attr-defined]
        return self._join_product(top, bottom)

    def _precedence(self, expr: sympy.Expr) -> float:
        return float(precedence(expr))

    def _print_Add(self, expr: sympy.Expr, order: str | None = None) -> str:
        parts = []
        for index, term in enumerate(sorted(expr.args, key=lambda arg: bool(arg.is_Number))):
            text = self._print(term)  # type: ignore[attr-defined]
            if self._precedence(term) < PRECEDENCE["Add"]:
                text = self._group(text)
            if text.startswith("-"):
                parts.append(("-" if index == 0 else " - ") + text[1:])
            else:
                parts.append(text if index == 0 else " + " + text)
        return "".join(parts)

    def _print_Mul(self, expr: sympy.Expr) -> str:
        coefficient, rest = expr.as_coeff_Mul()
        negative = bool(coefficient.is_negative)
        if negative:
            coefficient = -coefficient
        if (
            coefficient is sympy.S.One
            and rest.is_Mul
            and rest is not expr
            and not rest.args[0].is_Number
        ):
            # -k2*(x2 - x1) is printed as k2*(x2 - x1) is (whose coefficient is 1), which a
            # large model prints too (the reaction on the next body): through _print, which
            # remembers it.
            text = self._print(rest)  # type: ignore[attr-defined]
        else:
            text = self._positive_product(coefficient, rest)
        return "-" + text if negative else text


class SyntaxPrinter(SignedSums, StrPrinter):
    """Prints with '^', and orders product factors by the spec's declaration order."""

    printmethod = "_modelgen_syntax"

    def __init__(self, order: Mapping[str, int] | None = None, display: bool = False) -> None:
        super().__init__({"order": "none"})
        self.name_order = dict(order or {})
        self.display = display
        self.times = " " if display else "*"
        # Large models print the same symbols and coefficients (x1', 1/m1, -k2/m1) many times
        # over: each expression's text, grouped text and precedence is worked out once.
        self._memo: dict[sympy.Expr, str] = {}
        self._grouped: dict[tuple[sympy.Expr, int, bool], str] = {}
        self._precedences: dict[sympy.Expr, float] = {}
        # The method sympy's dispatch (a walk up the class's MRO) finds for the commonest types.
        self._direct = {
            sympy.Symbol: self._print_Symbol,
            sympy.Mul: self._print_Mul,
            sympy.Add: self._print_Add,
            sympy.Pow: self._print_Pow,
        }

    def _print(self, expr: sympy.Expr, **kwargs: object) -> str:
        if kwargs:
            return str(super()._print(expr, **kwargs))
        text = self._memo.get(expr)
        if text is None:
            method = self._direct.get(type(expr))
            text = method(expr) if method is not None else super()._print(expr)
            self._memo[expr] = text
        return text

    def _precedence(self, expr: sympy.Expr) -> float:
        value = self._precedences.get(expr)
        if value is None:
            value = self._precedences[expr] = float(precedence(expr))
        return value

    def parenthesize(self, item: sympy.Expr, level: int, strict: bool = False) -> str:
        key = (item, level, strict)
        text = self._grouped.get(key)
        if text is None:
            value = self._precedence(item)
            text = self._print(item)
            if value < level or (not strict and value <= level):
                text = f"({text})"
            self._grouped[key] = text
        return text

    def _print_Symbol(self, expr: sympy.Symbol) -> str:
        return display_name(expr.name) if self.display else expr.name

    def _print_Function(self, expr: sympy.Function) -> str:
        name = type(expr).__name__
        name = _FUNCTION_NAMES.get(name, name)
        if self.display:
            name = "sgn" if name == "sign" else display_name(name)
        return f"{name}({', '.join(self._print(arg) for arg in expr.args)})"

    def _print_Derivative(self, expr: sympy.Derivative) -> str:
        """l'(t) (display) or diff(l(t), t) (parses back): the rate of a parameter l(t) that
        changes with time."""
        function = expr.expr
        order = sum(count for _, count in expr.variable_count)
        if isinstance(function, sympy.Function) and function.args == (symbols.t,):
            name = type(function).__name__
            if not self.display:  # the parseable form
                return f"diff({name}(t), t{'' if order == 1 else f', {order}'})"
            return f"{display_name(name)}{chr(39) * order}(t)"
        return super()._print_Derivative(expr)

    _print_Abs = _print_Function

    def _print_Heaviside(self, expr: sympy.Expr) -> str:
        # sympy keeps H(0) = 1/2 as a second argument; the parser's heaviside(x) means that
        # one, so it is printed as it is written and reads back (heaviside(t - 1)).
        if len(expr.args) == 2 and expr.args[1] == sympy.Rational(1, 2):
            return f"heaviside({self._print(expr.args[0])})"
        return self._print_Function(expr)

    _print_sign = _print_Function

    def _print_MinMaxBase(self, expr: sympy.Expr) -> str:
        name = _FUNCTION_NAMES[type(expr).__name__]
        return f"{name}({', '.join(self._print(arg) for arg in expr.args)})"

    _print_Min = _print_MinMaxBase
    _print_Max = _print_MinMaxBase

    def _print_Float(self, expr: sympy.Float) -> str:
        return float_text(expr)

    def _print_Pi(self, expr: sympy.Expr) -> str:
        return "π" if self.display else "pi"

    def _print_Exp1(self, expr: sympy.Expr) -> str:
        return "exp(1)"

    def _print_Rational(self, expr: sympy.Rational) -> str:
        return str(expr.p) if expr.q == 1 else f"{expr.p}/{expr.q}"

    def _print_Pow(self, expr: sympy.Pow, rational: bool = False) -> str:
        base, exponent = expr.as_base_exp()
        if exponent == sympy.S.Half:
            return f"sqrt({self._print(base)})"
        if exponent.is_Rational and exponent.is_negative:
            return self._print_Mul(sympy.Mul(sympy.S.One, expr, evaluate=False))
        base_text = self._print(base)
        if (
            self._precedence(base) <= PRECEDENCE["Pow"]
            or base.is_Pow
            or (base.is_Number and base.is_negative)
            or (base.is_Rational and base.q != 1)
        ):
            base_text = f"({base_text})"
        exponent_text = self._print(exponent)
        # '^' is right-associative and a call binds tighter, so a^b^c and a^sin(q) need no
        # parentheses; adding them would make a tower of powers print nested deeper than the
        # parser's depth limit allows.
        bare = (
            exponent.is_Symbol
            or exponent.is_Function
            or (exponent.is_Pow and not (exponent.exp.is_Rational and exponent.exp.is_negative))
        )
        if not (exponent.is_Integer and exponent >= 0) and not bare:
            exponent_text = f"({exponent_text})"
        return f"{base_text}^{exponent_text}"

    def _factor(self, factor: sympy.Expr) -> str:
        if factor.is_Symbol:
            return self._print_Symbol(factor)
        return self.parenthesize(factor, PRECEDENCE["Mul"], strict=False)

    def doprint(self, expr: sympy.Expr) -> str:
        return self._print(expr)

    def _product_parts(
        self, coefficient: sympy.Expr, numerator: list[sympy.Expr], denominator: list[sympy.Expr]
    ) -> tuple[list[str], list[str]]:
        return [self._factor(f) for f in numerator], [self._factor(f) for f in denominator]

    def _join_product(self, top: list[str], bottom: list[str]) -> str:
        text = self.times.join(top)
        if bottom:
            below = self.times.join(bottom)
            if len(bottom) > 1:
                below = f"({below})"
            text = f"{text}/{below}"
        return text


def to_text(expr: sympy.Expr, order: Mapping[str, int] | None = None) -> str:
    """The parseable syntax form of an expression."""
    return SyntaxPrinter(order).doprint(expr)


def to_display(expr: sympy.Expr, order: Mapping[str, int] | None = None) -> str:
    """The textbook display form: implicit products, Greek letters."""
    return SyntaxPrinter(order, display=True).doprint(expr)


def float_text(value: sympy.Float) -> str:
    """The shortest decimal at SIGNIFICANT_DIGITS of the double ``value`` holds (short_float); past a double's range (k/m at k = 1e308,
    m = 1e-300) its own 15 digits (1.0e+608), never inf or 0.0."""
    number = float(value)
    if math.isfinite(number) and (number != 0 or value.is_zero):
        return short_float(number)
    return str(to_str(value._mpf_, 15))
