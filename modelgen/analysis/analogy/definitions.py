"""A parameter that holds a role of Table 3 and is defined by others (a convection resistance
R = 1/(h_c*A_w)): the analogue keeps the one parameter, in the target's units, and leaves its
factors out, whose meaning belongs to the source's domain."""

from __future__ import annotations

import sympy

from modelgen.analysis.analogy.table import AnalogyError
from modelgen.analysis.model import Model
from modelgen.expr.printer import to_text


def made_of(model: Model, roles: dict[str, str]) -> dict[str, dict[sympy.Symbol, sympy.Expr]]:
    """The parameters holding a role that are defined as a product of powers of others
    (R = 1/(h_c*A_w)): each with its factors and their powers. The analogue keeps the one
    parameter and leaves its factors out: their meaning (a convection coefficient, an area)
    belongs to the source's domain."""
    declared = {p.symbol: p for p in model.spec.parameters if p.definition is None}
    found: dict[str, dict[sympy.Symbol, sympy.Expr]] = {}
    for parameter in model.spec.parameters:
        definition = parameter.definition
        if parameter.name not in roles or definition is None or parameter.time_varying:
            continue
        powers: dict[sympy.Symbol, sympy.Expr] = {}
        for factor in sympy.Mul.make_args(definition):
            if factor.is_Number:
                continue
            base, power = factor.as_base_exp()
            if base not in declared or not power.is_Rational:
                raise AnalogyError(
                    f"parameter '{parameter.name}' plays the role of {roles[parameter.name]} and "
                    f"is defined as {to_text(definition)}, which is not a product of powers of "
                    "parameters; give it a number, or no value, for its analogue",
                    parameter.loc,
                )
            assert isinstance(base, sympy.Symbol)
            powers[base] = powers.get(base, sympy.S.Zero) + power
        found[parameter.name] = powers
    return found


def absorb(
    model: Model,
    factors: dict[str, dict[sympy.Symbol, sympy.Expr]],
    roles: dict[str, str],
    mapping: dict[sympy.Basic, sympy.Expr],
) -> None:
    """R = 1/(h_c*A_w) -> R_new: the first factor carries the whole product, so the source's
    equations read in R_new; refused when a factor is used anywhere else."""
    by_name = {p.name: p for p in model.spec.parameters}
    for name, powers in factors.items():
        used = sorted(str(b) for b in powers if str(b) in roles)
        if used:
            raise AnalogyError(
                f"parameter '{name}' is defined by {', '.join(used)}, which "
                + ("play roles of their own" if len(used) > 1 else "plays a role of its own")
                + "; Table 3 maps one parameter per role: give it a number, or no value",
                by_name[name].loc,
            )
        definition = by_name[name].symbol
        first = sorted(powers, key=str)[0]
        rest = definition / first ** powers[first]
        mapping[first] = (mapping[definition] / rest) ** (1 / powers[first])
    inside = {b for powers in factors.values() for b in powers}
    for residual in model.derivation.residuals:
        stray = sorted(str(s) for s in residual.xreplace(mapping).free_symbols & inside)
        if stray:
            name = next(n for n, powers in factors.items() if set(powers) & inside)
            raise AnalogyError(
                f"parameter '{name}' is defined by {', '.join(stray)}, which the model also "
                "uses elsewhere; Table 3 maps one parameter per role: give it a number, or no "
                "value",
                by_name[name].loc,
            )
