"""Turn a parsed expression tree into sympy objects, resolving names against a Namespace.

Every bound that keeps later algebra from hanging (exponent size, division by zero) is checked
here, where the offending text is still known.
"""

from __future__ import annotations

import math
import sys

import sympy

from modelgen.errors import ExprError, did_you_mean
from modelgen.expr import symbols
from modelgen.expr.namespace import CONSTANTS, FUNCTIONS, Namespace
from modelgen.expr.syntax import (
    MAX_DIGITS,
    Binary,
    Call,
    Equation,
    Matrix,
    Name,
    Node,
    Num,
    Unary,
    parse,
)

MAX_EXPONENT = 100
# A number the parser builds must print as text it can read back: no more digits than a
# literal may have, and a float a Python float can hold (the printer writes its shortest
# decimal at 15 significant digits).
MAX_RESULT_DIGITS = MAX_DIGITS


def exponent_problem(value: sympy.Expr) -> str | None:
    """Why ``value`` prints past the parser's exponent bound, if it does: sympy merges powers
    ((x^-64)^-6 is x^384, x^60*x^60 is x^120), so a result is checked, not only its parts."""
    for piece in (value, *(value.args if value.is_Mul else ())):
        if piece.is_Pow and piece.exp.is_Number and abs(piece.exp) > MAX_EXPONENT:
            return f"the powers here combine to exponent {piece.exp} (the limit is {MAX_EXPONENT})"
    return None


def power_problem(base: sympy.Expr, exponent: sympy.Expr) -> str | None:
    """Why base^exponent (a number exponent) is beyond what the parser builds, if it is: an
    exponent past MAX_EXPONENT, 0 to a negative power, a number with too many digits. Values
    put in from outside the text (--set, -p) pass the same bounds."""
    if abs(exponent) > MAX_EXPONENT:
        return f"exponent {exponent} is too large (the limit is {MAX_EXPONENT})"
    if base.is_zero and exponent.is_negative:
        return "division by zero (0 to a negative power)"
    if base.is_Number and not base.is_zero:
        size = max(abs(base.p), base.q) if base.is_Rational else abs(float(base))
        digits = float(abs(exponent)) * abs(math.log10(size))
        if digits > (MAX_RESULT_DIGITS if base.is_Rational else 300):
            shown = f"({base})" if base.is_negative or not base.is_Integer else base
            return f"{shown}^{exponent} has too many digits"
    return None


class Builder:
    def __init__(self, source: str, namespace: Namespace) -> None:
        self.source = source
        self.namespace = namespace

    def error(self, message: str, node: Node) -> ExprError:
        return ExprError(message, self.source, node.start, node.end, syntax=False)

    def build(self, node: Node) -> sympy.Expr:
        if isinstance(node, Num):
            return self.checked(self.number(node), node)
        if isinstance(node, Name):
            return self.name(node)
        if isinstance(node, Unary):
            operand = self.build(node.operand)
            return -operand if node.op == "-" else operand
        if isinstance(node, Binary):
            return self.checked(self.binary(node), node)
        if isinstance(node, Call):
            return self.call(node)
        if isinstance(node, Equation):
            raise self.error("an equation ('=') is not allowed here", node)
        if isinstance(node, Matrix):
            raise self.error("a matrix is not allowed here", node)
        raise self.error("unsupported expression", node)  # pragma: no cover - exhaustive above

    def checked(self, value: sympy.Expr, node: Node) -> sympy.Expr:
        """``value`` if it is not a number out of the printable range, else an error."""
        problem = number_problem(value)
        if problem:
            raise self.error(f"{self.source[node.start : node.end]} {problem}", node)
        merged = exponent_problem(value)
        if merged:
            raise self.error(merged, node)
        return value

    def number(self, node: Num) -> sympy.Expr:
        text = node.text
        if any(ch in text for ch in ".eE"):
            return sympy.Float(text, 15)
        return sympy.Integer(int(text))

    def name(self, node: Name) -> sympy.Expr:
        entry = self.namespace.get(node.name)
        if entry is None:
            spelled = self.spelling(node)
            if spelled is not None:
                return self.name(spelled)
            if node.name in CONSTANTS and not node.primes:
                return CONSTANTS[node.name]
            if node.name == "t" and not node.primes:
                return symbols.t
            if node.name in FUNCTIONS:
                raise self.error(f"'{node.name}' is a function; write {node.name}(...)", node)
            raise self.unknown(node.name, node)
        if node.primes and entry.varying and node.primes <= 2:
            # l'(t) of a parameter l(t) that changes with time (a cable reeled in).
            return sympy.diff(entry.value, symbols.t, node.primes)
        if node.primes:
            if entry.max_order == 0 and not entry.base:
                raise self.error(
                    f"'{node.name}' is a {entry.kind} and has no time derivative; "
                    "only coordinates, states and signals take a prime",
                    node,
                )
            if entry.max_order and entry.order + node.primes > entry.max_order:
                raise self.error(
                    f"{node.name}{chr(39) * node.primes} is a derivative of order "
                    f"{entry.order + node.primes}; at most "
                    f"{entry.max_order - entry.order} prime(s) are allowed on "
                    f"'{node.name}'",
                    node,
                )
            return entry.derivative(node.primes)
        return entry.value

    def spelling(self, node: Name) -> Name | None:
        """Other spellings of a declared name: x_2 for x2, x1dot for x1', qddot for q''."""
        name = node.name
        for suffix, primes in (("ddot", 2), ("dot", 1)):
            base = name[: -len(suffix)].rstrip("_")
            if name.endswith(suffix) and base and self.namespace.get(base) is not None:
                return Name(node.start, node.end, base, node.primes + primes)
        joined = name.replace("_", "")
        if "_" in name and joined and self.namespace.get(joined) is not None:
            return Name(node.start, node.end, joined, node.primes)
        return None

    def derivative_quotient(self, node: Binary) -> sympy.Expr | None:
        """dx/dt, d2x/dt2 (Leibniz's notation written in plain text) for x', x''."""
        left, right = node.left, node.right
        if not (isinstance(left, Name) and isinstance(right, Name)) or left.primes:
            return None
        for order, top, bottom in ((2, "d2", "dt2"), (1, "d", "dt")):
            base = left.name[len(top) :]
            known = self.namespace.get(base) is not None or self.spelling(Name(0, 0, base))
            if left.name.startswith(top) and right.name == bottom and base and known:
                return self.name(Name(node.start, node.end, base, order))
        return None

    def unknown(self, name: str, node: Node) -> ExprError:
        known = self.namespace.names()
        # Students write kq for k*q: say so when the name splits into declared names.
        split = split_product(name, known) if len(name) > 1 else None
        hint = f"; did you mean {'*'.join(split)}?" if split else did_you_mean(name, known)
        if not hint:
            hint = "; declare it in the spec (parameters, inputs, disturbances or coordinates)"
        return self.error(f"unknown name '{name}'{hint}", node)

    def binary(self, node: Binary) -> sympy.Expr:
        if node.op == "/" and isinstance(node.right, Name):
            rate = self.derivative_quotient(node)
            if rate is not None:
                return rate
            left = node.left
            if isinstance(left, Binary) and left.op == "*" and isinstance(left.right, Name):
                # m d2q/dt2 reads as (m d2q)/dt2: the quotient is the last factor's.
                inner = Binary(left.right.start, node.end, "/", left.right, node.right)
                rate = self.derivative_quotient(inner)
                if rate is not None:
                    return self.build(left.left) * rate
        left = self.build(node.left)
        right = self.build(node.right)
        if node.op == "+":
            return left + right
        if node.op == "-":
            return left - right
        if node.op == "*":
            return left * right
        if node.op == "/":
            if right.is_zero:
                raise self.error("division by zero", node.right)
            return left / right
        return self.power(left, right, node)

    def power(self, base: sympy.Expr, exponent: sympy.Expr, node: Binary) -> sympy.Expr:
        if exponent.is_Number:
            problem = power_problem(base, exponent)
            if problem is not None:
                raise self.error(problem, node.right if problem.startswith("exponent") else node)
        elif exponent.has(sympy.Symbol) or exponent.has(sympy.Function):
            pass
        else:
            raise self.error(
                "exponent must be a number or an expression of declared names", node.right
            )
        return sympy.Pow(base, exponent)

    def call(self, node: Call) -> sympy.Expr:
        name = node.function
        primes = len(name) - len(name.rstrip("'"))
        name = name.rstrip("'")
        if name == "diff":
            return self.diff(node)
        entry = self.namespace.get(name)
        if entry is not None:
            # m(t), q(t), u(t): a declared quantity written with its time argument.
            if len(node.args) != 1 or not (
                isinstance(node.args[0], Name)
                and node.args[0].name == "t"
                and not node.args[0].primes
            ):
                raise self.error(
                    f"'{name}' is a {entry.kind}, not a function; write {name} or {name}(t)", node
                )
            if primes:
                return self.name(Name(node.start, node.end, name, primes))
            return entry.value
        if name not in FUNCTIONS:
            hint = did_you_mean(name, list(FUNCTIONS) + self.namespace.names())
            raise self.error(f"unknown function '{name}'{hint}", node)
        if primes:
            raise self.error("a prime (') may only follow a name, as in q'", node)
        function, arity = FUNCTIONS[name]
        # min and max take any number from two: sympy flattens min(a, min(b, c)) to
        # Min(a, b, c), and what modelgen prints must parse back.
        variadic = name in ("min", "max")
        if len(node.args) != arity and not (variadic and len(node.args) > arity):
            plural = "s" if arity > 1 else ""
            more = " or more" if variadic else ""
            raise self.error(
                f"{name}() takes {arity}{more} argument{plural}, got {len(node.args)}", node
            )
        args = [self.build(arg) for arg in node.args]
        if name in ("log", "ln") and args[0].is_zero:
            raise self.error("log(0) is undefined", node)
        return function(*args)

    def diff(self, node: Call) -> sympy.Expr:
        args = node.args
        if len(args) not in (2, 3):
            raise self.error("diff takes (name, t) or (name, t, order)", node)
        target, variable = args[0], args[1]
        if isinstance(target, Call) and len(target.args) == 1:
            target = Name(target.start, target.end, target.function)
        if not isinstance(target, Name):
            raise self.error("diff differentiates a name, as in diff(q, t, 2)", args[0])
        if not (isinstance(variable, Name) and variable.name == "t" and not variable.primes):
            raise self.error("diff differentiates with respect to t", variable)
        order = 1
        if len(args) == 3:
            count = args[2]
            if not (isinstance(count, Num) and count.text.isdigit() and 1 <= int(count.text) <= 9):
                raise self.error("the order of diff must be a whole number from 1 to 9", count)
            order = int(count.text)
        return self.name(Name(node.start, node.end, target.name, target.primes + order))


def split_product(name: str, known: list[str]) -> list[str] | None:
    """Split 'mgl' into ['m', 'g', 'l'] when every piece is a declared name (longest first)."""
    if len(name) > 40:
        return None
    names = sorted(known, key=lambda n: (-len(n), n))
    memo: dict[str, list[str] | None] = {}

    def split(rest: str) -> list[str] | None:
        if not rest:
            return []
        if rest in memo:
            return memo[rest]
        found = None
        for candidate in names:
            if rest.startswith(candidate):
                tail = split(rest[len(candidate) :])
                if tail is not None:
                    found = [candidate, *tail]
                    break
        memo[rest] = found
        return found

    pieces = split(name)
    return pieces if pieces and len(pieces) > 1 else None


def build_expression(source: str, namespace: Namespace) -> sympy.Expr:
    """Parse and build one expression (no '=')."""
    builder = Builder(source, namespace)
    result = builder.build(parse(source, "expression"))
    return _finite(result, source)


def build_equation(source: str, namespace: Namespace) -> tuple[sympy.Expr, sympy.Expr]:
    """Parse and build one equation 'left = right'."""
    tree = parse(source, "equation")
    assert isinstance(tree, Equation)
    builder = Builder(source, namespace)
    left = _finite(builder.build(tree.left), source)
    right = _finite(builder.build(tree.right), source)
    return left, right


def number_problem(value: sympy.Basic) -> str:
    """What makes a number unprintable as readable text ('' when nothing does)."""
    if value.is_Rational:
        if max(len(str(abs(value.p))), len(str(value.q))) > MAX_RESULT_DIGITS:
            return f"gives a number with more than {MAX_RESULT_DIGITS} digits"
    elif value.is_Float:
        approximate = float(value)
        # is_zero, not == 0: sympy (>= 1.13) holds Float(0.0) != 0. A subnormal (1e-320) is
        # refused too: its reciprocal overflows (1/m would print as inf).
        if not math.isfinite(approximate) or (
            (abs(approximate) < sys.float_info.min) != bool(value.is_zero)
        ):
            return "is out of the range of floating-point numbers (about 1e-308 to 1e308)"
    return ""


def _finite(value: sympy.Expr, source: str) -> sympy.Expr:
    if value.is_Symbol:
        return value  # most values a spec gives: a parameter's or a coordinate's name
    if value.has(sympy.zoo, sympy.nan, sympy.oo, -sympy.oo):
        raise ExprError(
            "expression is undefined (division by zero or infinity)", source, 0, len(source)
        )
    # Numbers combined inside a product or a function (k*1e300*1e300, exp(1e3)).
    for number in value.atoms(sympy.Number):
        if number_problem(number):
            raise ExprError(f"expression {number_problem(number)}", source, 0, len(source))
    return value
