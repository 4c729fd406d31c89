"""Which symbols of a derivation are unknowns, which are signals, and in what order they print."""
from __future__ import annotations

from dataclasses import dataclass

import sympy

from ..expr import symbols
from ..laws.derivation import Derivation


@dataclass(frozen=True)
class Variables:
    unknowns: tuple[str, ...]
    inputs: tuple[str, ...]
    disturbances: tuple[str, ...]
    orders: tuple[int, ...]  # highest derivative of each unknown anywhere in the equations

    def unknown_symbols(self, top: int | None = None) -> list[sympy.Symbol]:
        """All derivatives of the unknowns present up to each one's order."""
        return [symbols.signal(name, k) for name, n in zip(self.unknowns, self.orders)
                for k in range(n + 1 if top is None else top + 1)]

    def signal_symbols(self, orders: int = 2) -> list[sympy.Symbol]:
        """Inputs then disturbances, each with its derivatives (highest first: b y' + k y)."""
        return [symbols.signal(name, k) for name in (*self.inputs, *self.disturbances)
                for k in range(orders, -1, -1)]

    def lhs_order(self, own: int) -> list[sympy.Symbol]:
        """Unknown symbols in textbook order for equation ``own``: by derivative, highest first,
        the equation's own unknown first within each derivative order."""
        top = max(self.orders, default=0)
        names = [self.unknowns[own], *(n for i, n in enumerate(self.unknowns) if i != own)]
        return [symbols.signal(name, k) for k in range(top, -1, -1) for name in names]


def is_unknown(symbol: sympy.Basic, unknowns: tuple[str, ...]) -> bool:
    return isinstance(symbol, sympy.Symbol) and symbol.name.rstrip("'") in unknowns


def derivative_order(expr: sympy.Expr, name: str) -> int:
    """The highest derivative of ``name`` in ``expr`` (-1 when absent)."""
    orders = [symbols.split_derivative(s)[1] for s in expr.free_symbols
              if isinstance(s, sympy.Symbol) and s.name.rstrip("'") == name]
    return max(orders, default=-1)


def variables_of(derivation: Derivation) -> Variables:
    spec = derivation.spec
    orders = tuple(max((derivative_order(r, name) for r in derivation.residuals), default=0)
                   for name in derivation.unknowns)
    return Variables(derivation.unknowns, tuple(s.name for s in spec.inputs),
                     tuple(s.name for s in spec.disturbances), tuple(max(o, 0) for o in orders))
