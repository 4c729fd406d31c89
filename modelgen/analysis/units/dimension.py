"""A dimension algebra over the SI base dimensions, and our own parser of unit strings.

A dimension is the vector of exponents of M (kg), L (m), T (s), I (A) and Θ (K). The radian is
dimensionless, as SI defines it (rad = m/m): tracking it as a dimension would make the lecture's
own pendulum J θ'' + b θ' + m g l sin θ = u inconsistent, since J is in kg*m^2, not kg*m^2/rad.
So N*m/rad is the dimension of N*m; a coordinate declared in rad is dimensionless.

Unit strings are parsed here (never by sympify): products with '*', '.', '·' or a space,
quotients with '/', powers with '^' or '**' (integers, decimals as m^2.5, or a fraction in
parentheses), parentheses, superscripts (m², s⁻¹) and SI prefixes on the units that take them
(mm, kN, uF, kohm).
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from fractions import Fraction

from modelgen.errors import closest

BASE = ("kg", "m", "s", "A", "K")


@dataclass(frozen=True)
class Dimension:
    """Exponents of kg, m, s, A, K."""

    exponents: tuple[Fraction, ...] = (Fraction(0),) * 5

    def __mul__(self, other: Dimension) -> Dimension:
        return Dimension(tuple(a + b for a, b in zip(self.exponents, other.exponents)))

    def __truediv__(self, other: Dimension) -> Dimension:
        return Dimension(tuple(a - b for a, b in zip(self.exponents, other.exponents)))

    def __pow__(self, power: int | Fraction) -> Dimension:
        return Dimension(tuple(a * Fraction(power) for a in self.exponents))

    @property
    def dimensionless(self) -> bool:
        return not any(self.exponents)

    def base_text(self) -> str:
        """kg*m/s^2: positive exponents above, negative below, in the order kg m s A K."""

        def factor(unit: str, exponent: Fraction) -> str:
            if exponent == 1:
                return unit
            text = str(exponent.numerator) if exponent.denominator == 1 else f"({exponent})"
            return f"{unit}^{text}"

        top = [factor(u, e) for u, e in zip(BASE, self.exponents) if e > 0]
        bottom = [factor(u, -e) for u, e in zip(BASE, self.exponents) if e < 0]
        text = "*".join(top) or "1"
        if bottom:
            below = "*".join(bottom)
            text += f"/({below})" if len(bottom) > 1 else f"/{below}"
        return text

    def __str__(self) -> str:
        """N (kg*m/s^2): a named unit when one fits, with the base units."""
        if self.dimensionless:
            return "1 (dimensionless)"
        base = self.base_text()
        for name in DISPLAY:
            if _DISPLAY[name] == self and name != base:
                return f"{name} ({base})"
        return base


def _dim(kg: int = 0, m: int = 0, s: int = 0, a: int = 0, k: int = 0) -> Dimension:
    return Dimension(tuple(Fraction(e) for e in (kg, m, s, a, k)))


ONE = _dim()
TIME = _dim(s=1)
_N = _dim(kg=1, m=1, s=-2)
_V = _dim(kg=1, m=2, s=-3, a=-1)

# Every unit a spec may write, by its symbol. Scale factors do not matter to a dimension check.
UNITS: dict[str, Dimension] = {
    "1": ONE,
    "kg": _dim(kg=1),
    "g": _dim(kg=1),
    "m": _dim(m=1),
    "s": TIME,
    "A": _dim(a=1),
    "K": _dim(k=1),
    "rad": ONE,
    "deg": ONE,
    "rev": ONE,
    "sr": ONE,
    "min": TIME,
    "h": TIME,
    "N": _N,
    "J": _N * _dim(m=1),
    "W": _N * _dim(m=1, s=-1),
    "Pa": _N / _dim(m=2),
    "Hz": _dim(s=-1),
    "rpm": _dim(s=-1),
    "C": _dim(a=1, s=1),
    "V": _V,
    "ohm": _V / _dim(a=1),
    "S": _dim(a=1) / _V,
    "F": _dim(a=1, s=1) / _V,
    "H": _V * TIME / _dim(a=1),
    "Wb": _V * TIME,
    "T": _V * TIME / _dim(m=2),
}
ALIASES = {
    "Ω": "ohm",
    "Ohm": "ohm",
    "ohms": "ohm",
    "°": "deg",
    "sec": "s",
    "kilogram": "kg",
    "meter": "m",
    "metre": "m",
    "second": "s",
    "newton": "N",
    "volt": "V",
    "amp": "A",
    "radian": "rad",
    "henry": "H",
    "farad": "F",
    "coulomb": "C",
    "mho": "S",
}
# Units that take an SI prefix, and the prefixes (scale is irrelevant here).
PREFIXED = (
    "m",
    "s",
    "g",
    "A",
    "N",
    "J",
    "W",
    "Pa",
    "Hz",
    "C",
    "V",
    "ohm",
    "S",
    "F",
    "H",
    "Wb",
    "T",
    "rad",
)
PREFIXES = ("p", "n", "u", "µ", "μ", "m", "c", "d", "k", "M", "G")
# Names a derived dimension is shown by (first match wins): a force, a torque, a voltage...
DISPLAY = ("N", "N*m", "N/m", "N*s/m", "N*m*s", "V", "ohm", "H", "F", "C", "W", "Wb", "Pa")

_SUPERSCRIPTS = str.maketrans("⁰¹²³⁴⁵⁶⁷⁸⁹⁻", "0123456789-")
_TOKEN = re.compile(
    r"(?P<ws>\s+)|(?P<num>\d+)|(?P<name>[A-Za-zΩµμ°]+)"
    r"|(?P<sup>[⁰¹²³⁴⁵⁶⁷⁸⁹⁻]+)|(?P<op>\*\*|[*/^().·()-])"
)


class UnitError(ValueError):
    """A unit string that does not parse: ``offset`` is where in the text the problem is."""

    def __init__(self, message: str, offset: int = 0) -> None:
        super().__init__(message)
        self.message = message
        self.offset = offset


def unit_names() -> list[str]:
    return sorted({*UNITS, *ALIASES})


def lookup_unit(name: str) -> Dimension | None:
    name = ALIASES.get(name, name)
    if name in UNITS:
        return UNITS[name]
    for prefix in PREFIXES:
        rest = ALIASES.get(name[len(prefix) :], name[len(prefix) :])
        if name.startswith(prefix) and rest in PREFIXED:
            return UNITS[rest]
    return None


def suggest(name: str) -> str:
    """'; did you mean N*s?' for Ns, '; did you mean ohm?' for ohms-like typos."""
    names = [n for n in unit_names() if n != "1"]
    for known in names:
        plural = len(name) > 3 and name.endswith("s") and known.lower() == name.lower()[:-1]
        if known.lower() == name.lower() or plural:
            return f"; did you mean {ALIASES.get(known, known)}?"
    pieces = _split(name, names)
    if pieces:
        return f"; did you mean {'*'.join(pieces)}?"
    guess = closest(name, names) or closest(name.lower(), [n.lower() for n in names])
    return f"; did you mean {guess}?" if guess else f"; known units: {', '.join(names)}"


def _split(name: str, names: list[str]) -> list[str] | None:
    if len(name) > 20:
        return None
    for cut in range(len(name) - 1, 0, -1):
        head, tail = name[:cut], name[cut:]
        if lookup_unit(head) is not None:
            if lookup_unit(tail) is not None:
                return [head, tail]
            rest = _split(tail, names)
            if rest:
                return [head, *rest]
    return None


class _Parser:
    def __init__(self, text: str) -> None:
        self.text = text
        self.tokens: list[tuple[str, str, int]] = []
        pos = 0
        while pos < len(text):
            match = _TOKEN.match(text, pos)
            if match is None:
                raise UnitError(f"unexpected character {text[pos]!r}", pos)
            kind = match.lastgroup or ""
            if kind == "ws":
                # A space between two factors multiplies them (N m); elsewhere it is layout.
                self.tokens.append(("space", " ", pos))
            else:
                self.tokens.append((kind, match.group(), pos))
            pos = match.end()
        self.tokens = [
            tok
            for i, tok in enumerate(self.tokens)
            if tok[0] != "space" or self._between_factors(i)
        ]
        self.tokens.append(("end", "", len(text)))
        self.index = 0

    def _between_factors(self, i: int) -> bool:
        if i == 0 or i + 1 >= len(self.tokens):
            return False
        before, after = self.tokens[i - 1], self.tokens[i + 1]
        return (before[0] in ("name", "num", "sup") or before[1] == ")") and (
            after[0] in ("name", "num") or after[1] == "("
        )

    def peek(self) -> tuple[str, str, int]:
        return self.tokens[self.index]

    def take(self) -> tuple[str, str, int]:
        token = self.tokens[self.index]
        self.index += 1
        return token

    def parse(self) -> Dimension:
        if self.peek()[0] == "end":
            raise UnitError("empty unit", 0)
        result = self.product()
        kind, text, pos = self.peek()
        if kind != "end":
            raise UnitError("unmatched ')'" if text == ")" else f"unexpected '{text}'", pos)
        return result

    def product(self) -> Dimension:
        result = self.power()
        while self.peek()[1] in ("*", "/", ".", "·", " "):
            op = self.take()[1]
            right = self.power()
            result = result / right if op == "/" else result * right
        return result

    def power(self) -> Dimension:
        base = self.atom()
        kind, text, pos = self.peek()
        if kind == "sup":
            self.take()
            return base ** self.integer(text.translate(_SUPERSCRIPTS), pos)
        if text in ("^", "**"):
            self.take()
            return base ** self.exponent()
        return base

    def exponent(self) -> Fraction:
        _, text, pos = self.take()
        if text == "(":
            sign = -1 if self.peek()[1] == "-" and self.take() else 1
            numerator = self.integer(self.take()[1], pos)
            denominator = 1
            if self.peek()[1] == "/":
                self.take()
                denominator = self.integer(self.take()[1], pos)
            if self.take()[1] != ")":
                raise UnitError("expected ')' to close the exponent", pos)
            if denominator == 0:
                raise UnitError("division by zero in the exponent", pos)
            return Fraction(sign * numerator, denominator)
        if text == "-":
            _, digits, at = self.take()
            return -self.decimal(digits, at, pos)
        return self.decimal(text, pos, pos)

    def decimal(self, text: str, at: int, pos: int) -> Fraction:
        """A whole exponent, or a decimal one written without spaces (m^2.5 is m^(5/2))."""
        whole = Fraction(self.integer(text, pos))
        if self.index + 1 >= len(self.tokens):
            return whole
        point, after = self.tokens[self.index], self.tokens[self.index + 1]
        if point[1] != "." or point[2] != at + len(text) or after[0] != "num":
            return whole
        if after[2] != point[2] + 1 or not after[1].isdigit() or len(after[1]) > 3:
            return whole
        self.index += 2
        return Fraction(f"{text}.{after[1]}")

    def integer(self, text: str, pos: int) -> int:
        sign = -1 if text.startswith("-") else 1
        digits = text.lstrip("-")
        if not digits.isdigit() or len(digits) > 3:
            raise UnitError(
                "an exponent must be a whole number (m^2, s^-1), a decimal (m^2.5) or a fraction "
                "in parentheses (m^(1/2))",
                pos,
            )
        return sign * int(digits)

    def atom(self) -> Dimension:
        kind, text, pos = self.take()
        if text == "(":
            inner = self.product()
            if self.take()[1] != ")":
                raise UnitError("expected ')'", pos)
            return inner
        if kind == "num":
            if text != "1":
                raise UnitError(f"a number ({text}) is not a unit; write 1 for dimensionless", pos)
            return ONE
        if kind == "name":
            found = lookup_unit(text)
            if found is None:
                raise UnitError(f"unknown unit '{text}'{suggest(text)}", pos)
            return found
        if kind == "end":
            raise UnitError("unit ends early", pos)
        raise UnitError(f"unexpected '{text}'", pos)


def parse_unit(text: str) -> Dimension:
    """The dimension of a unit string; raises UnitError on anything it cannot read."""
    if len(text) > 200:
        raise UnitError("unit is longer than 200 characters", 0)
    return _Parser(text).parse()


_DISPLAY = {name: parse_unit(name) for name in DISPLAY}
