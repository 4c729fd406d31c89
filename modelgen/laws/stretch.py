"""A named spring's or damper's element quantities: its stretch delta_X and force f_X (tau_X).

The loader declares them as placeholder signals; before a law derives the model, the outputs
get each placeholder's value in the ends' motions, and the derivation keeps every value with
its rates so that an answer may name them (``m q'' + b delta_s' + f_s = u``).
"""

from __future__ import annotations

from dataclasses import replace

import sympy

from modelgen.elements.pathway import LinearOrLaw
from modelgen.expr import symbols
from modelgen.laws.derivation import Derivation
from modelgen.spec.model import Spec

RATES = 2  # a quantity's value, rate and second rate, as a circuit quantity keeps them


def element_values(spec: Spec) -> dict[str, sympy.Expr]:
    """delta_X and f_X (tau_X) of each named spring and damper, in the ends' motions."""
    values: dict[str, sympy.Expr] = {}
    for element in spec.elements:
        if isinstance(element, LinearOrLaw):
            values.update(element.quantities())
    return values


def rates(spec: Spec) -> dict[str, tuple[sympy.Expr, ...]]:
    """Each quantity with its rates: name -> (value, value', value'')."""
    signals = {c.name for c in spec.coordinates} | {
        s.name for s in (*spec.inputs, *spec.disturbances)
    }
    result = {}
    for name, value in element_values(spec).items():
        chain = [value]
        for _ in range(RATES):
            chain.append(_derivative(chain[-1], signals))
        result[name] = tuple(chain)
    return result


def _derivative(expr: sympy.Expr, signals: set[str]) -> sympy.Expr:
    total = sympy.S.Zero
    for symbol in sorted(expr.free_symbols, key=str):
        if isinstance(symbol, sympy.Symbol) and symbol != symbols.t:
            base, order = symbols.split_derivative(symbol)
            if base in signals:
                total += expr.diff(symbol) * symbols.signal(base, order + 1)
    if expr.has(symbols.t):
        total += expr.diff(symbols.t)
    return total


def in_ends(spec: Spec) -> Spec:
    """The spec with its outputs written in the ends' motions instead of the quantities."""
    chains = rates(spec)
    if not chains:
        return spec
    mapping: dict[sympy.Basic, sympy.Expr] = {}
    for name, chain in chains.items():
        for order, value in enumerate(chain):
            mapping[symbols.signal(name, order)] = value
    outputs = tuple(replace(o, expr=o.expr.xreplace(mapping)) for o in spec.outputs)
    return replace(spec, outputs=outputs)


def keep_quantities(derivation: Derivation, spec: Spec) -> Derivation:
    """The derivation with the quantities an answer may name, written in its unknowns; its
    spec keeps the outputs as written (travel = delta_s), as a circuit's keeps v_C1."""
    chains = rates(spec)
    if not chains:
        return derivation
    written = replace(derivation.spec, outputs=spec.outputs)
    return replace(derivation, spec=written, quantities={**chains, **derivation.quantities})
