"""Which symbols of a derivation are unknowns, which are signals, and in what order they print."""

from __future__ import annotations

from collections.abc import Hashable
from dataclasses import dataclass, field
from functools import cached_property

import sympy

from modelgen.expr import fast, symbols
from modelgen.laws.derivation import Derivation


@dataclass(frozen=True)
class Variables:
    unknowns: tuple[str, ...]
    inputs: tuple[str, ...]
    disturbances: tuple[str, ...]
    orders: tuple[int, ...]  # highest derivative of each unknown anywhere in the equations
    # "electrical", "mechanical" or "generic" for each unknown: coupling terms between the two
    # physical domains are written as the textbook does (J w' + b w = Kt i - tl).
    families: tuple[str, ...] = ()
    _index: dict[str, int] = field(default_factory=dict, compare=False, repr=False)
    # unknown_index of each symbol asked about (the canonical form asks tens of thousands of
    # times on a 1000-body chain).
    _found: dict[sympy.Basic, tuple[int, int] | None] = field(
        default_factory=dict, compare=False, repr=False
    )

    def __post_init__(self) -> None:
        self._index.update({name: i for i, name in enumerate(self.unknowns)})

    def unknown_symbols(self) -> list[sympy.Symbol]:
        """All derivatives of the unknowns present up to each one's order."""
        return [
            symbols.signal(name, k)
            for name, n in zip(self.unknowns, self.orders)
            for k in range(n + 1)
        ]

    def signal_symbols(self, orders: int = 2) -> list[sympy.Symbol]:
        """Inputs then disturbances, each with its derivatives (highest first: b y' + k y)."""
        return [
            symbols.signal(name, k)
            for name in (*self.inputs, *self.disturbances)
            for k in range(orders, -1, -1)
        ]

    @cached_property
    def _signal_rank(self) -> dict[sympy.Symbol, int]:
        return {s: i for i, s in enumerate(self.signal_symbols())}

    def unknown_index(self, symbol: sympy.Basic) -> tuple[int, int] | None:
        """(which unknown, derivative order) of an unknown's symbol, else None."""
        if not isinstance(symbol, sympy.Symbol):
            return None
        try:
            return self._found[symbol]
        except KeyError:
            pass
        base, order = symbols.split_derivative(symbol)
        index = self._index.get(base)
        found = None if index is None else (index, order)
        self._found[symbol] = found
        return found

    def equation_rank(self, own: int):
        """Rank of each variable in equation ``own``, in textbook order: unknowns by derivative,
        highest first, the equation's own unknown first within each order; then signals."""
        signal_rank = self._signal_rank

        def rank(symbol: sympy.Basic) -> Hashable | None:
            found = self.unknown_index(symbol)
            if found is not None:
                index, order = found
                return (0, -order, 0 if index == own else 1 + index)
            position = signal_rank.get(symbol)
            return None if position is None else (1, position, 0)

        return rank


def orders_of(expressions: list[sympy.Expr], unknowns: tuple[str, ...]) -> dict[str, int]:
    """The highest derivative of each unknown over all ``expressions`` (one pass)."""
    wanted = set(unknowns)
    highest: dict[str, int] = {}
    for expr in expressions:
        for symbol in fast.free_symbols(expr):
            if isinstance(symbol, sympy.Symbol):
                base, order = symbols.split_derivative(symbol)
                if base in wanted and order > highest.get(base, -1):
                    highest[base] = order
    return highest


_FAMILY = {"electrical": "electrical", "translational": "mechanical", "rotational": "mechanical"}


def families_of(derivation: Derivation) -> tuple[str, ...]:
    """The physical domain family of each unknown: its coordinate's, or the coordinate whose
    rate it is (i = q', w = theta'); one lookup table, not a scan of the coordinates per
    unknown."""
    domains = {c.name: c.domain for c in derivation.spec.coordinates}
    return tuple(
        _FAMILY.get(domains.get(derivation.meanings.get(u, u).rstrip("'"), ""), "generic")
        for u in derivation.unknowns
    )


def variables_of(derivation: Derivation) -> Variables:
    spec = derivation.spec
    highest = orders_of(list(derivation.residuals), derivation.unknowns)
    return Variables(
        derivation.unknowns,
        tuple(s.name for s in spec.inputs),
        tuple(s.name for s in spec.disturbances),
        tuple(max(highest.get(name, 0), 0) for name in derivation.unknowns),
        families_of(derivation),
    )
