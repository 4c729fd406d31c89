"""What the names in an expression mean: the declared parameters, signals and coordinates."""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy

from modelgen.expr import symbols

# Functions an expression may call, with their sympy counterparts and arity.
FUNCTIONS: dict[str, tuple[type[sympy.Basic] | sympy.FunctionClass, int]] = {
    "sin": (sympy.sin, 1),
    "cos": (sympy.cos, 1),
    "tan": (sympy.tan, 1),
    "asin": (sympy.asin, 1),
    "acos": (sympy.acos, 1),
    "atan": (sympy.atan, 1),
    "atan2": (sympy.atan2, 2),
    "sinh": (sympy.sinh, 1),
    "cosh": (sympy.cosh, 1),
    "tanh": (sympy.tanh, 1),
    "exp": (sympy.exp, 1),
    "log": (sympy.log, 1),
    "ln": (sympy.log, 1),
    "sqrt": (sympy.sqrt, 1),
    "abs": (sympy.Abs, 1),
    "sign": (sympy.sign, 1),
    "sgn": (sympy.sign, 1),
    "heaviside": (sympy.Heaviside, 1),
    "min": (sympy.Min, 2),
    "max": (sympy.Max, 2),
    # sympy writes these itself (abs(exp(z)) is exp(re(z)) for a z that may be complex), so
    # whatever modelgen prints reads back; they stay free for a spec to declare (below).
    "re": (sympy.re, 1),
    "im": (sympy.im, 1),
}
# Functions only because sympy's results hold them: a spec may still declare the name (Re).
UNRESERVED_FUNCTIONS = frozenset({"re", "im"})
CONSTANTS: dict[str, sympy.Expr] = {"pi": sympy.pi}
# Names no spec may declare: the time, the ground node/body, and the parser's own words.
RESERVED = frozenset({"t", "ground", "diff", *FUNCTIONS, *CONSTANTS}) - UNRESERVED_FUNCTIONS


@dataclass(frozen=True)
class Entry:
    """One declared name. ``kind`` is its role in the lecture's Table 1 (or 'coordinate')."""

    kind: str
    value: sympy.Expr
    # For signals: the base symbol name and which derivative the bare name already is
    # (a velocity name v of coordinate x is x' : base 'x', order 1).
    base: str = ""
    order: int = 0
    max_order: int = 0
    varying: bool = False

    def derivative(self, primes: int) -> sympy.Expr:
        return symbols.signal(self.base, self.order + primes)


@dataclass
class Namespace:
    entries: dict[str, Entry] = field(default_factory=dict)

    def add(self, name: str, entry: Entry) -> None:
        self.entries[name] = entry

    def get(self, name: str) -> Entry | None:
        return self.entries.get(name)

    def names(self) -> list[str]:
        return sorted(self.entries)

    def with_entries(self, extra: dict[str, Entry]) -> Namespace:
        return Namespace({**self.entries, **extra})


def signal_entry(
    kind: str, name: str, max_order: int, base: str | None = None, order: int = 0
) -> Entry:
    base = base or name
    return Entry(kind, symbols.signal(base, order), base, order, max_order)


def parameter_entry(
    name: str, positive: bool = True, varying: bool = False, value: sympy.Expr | None = None
) -> Entry:
    if value is not None:
        return Entry("parameter", value)
    if varying:
        return Entry("parameter", symbols.varying_parameter(name, positive), varying=True)
    return Entry("parameter", symbols.parameter(name, positive))
