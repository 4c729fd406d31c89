"""Eliminate what no derivative constrains: an unknown fixed by KVL or KCL alone (a loop of
capacitors, a cutset of inductors, a purely resistive loop), and a combination of equations
that holds none of the highest derivatives (a node only capacitors and current sources reach)."""

from __future__ import annotations

from dataclasses import replace

import sympy

from modelgen.errors import SpecError
from modelgen.expr import symbols
from modelgen.expr.printer import to_text
from modelgen.laws.circuit.system import System, Unknown, derivatives, family, tidy

# What fixes the algebraic unknowns of the element and node variables.
_STORELESS = {
    "source current": "KCL",
    "source voltage": "the source's law",
    "resistor voltage": "KCL over its cutset",
    "resistor current": "KCL",
    "armature current": "KCL",
    "temperature difference": "the heat balance over its cutset",
    "source heat flow": "the heat balance",
    "node temperature": "the heat balance",
    "head difference": "continuity over its cutset",
    "source flow": "continuity",
    "node head": "continuity",
}


# ----- unknowns no derivative constrains ------------------------------------------------------
def eliminate_algebraic(system: System) -> System:
    while True:
        orders = orders_of(system)
        index = next(
            (
                k
                for k, u in enumerate(system.unknowns)
                if (u.domain == "electrical" or not u.inertial) and orders.get(u.name, -1) <= 0
            ),
            None,
        )
        if index is None:
            return system
        system = _eliminate(system, index, orders.get(system.unknowns[index].name, -1) < 0)


def orders_of(system: System) -> dict[str, int]:
    names = system.names()
    highest: dict[str, int] = {}
    for residual in system.residuals:
        for symbol in residual.free_symbols:
            if isinstance(symbol, sympy.Symbol):
                base, order = symbols.split_derivative(symbol)
                if base in names and order > highest.get(base, -1):
                    highest[base] = order
    return highest


def _eliminate(system: System, index: int, absent: bool) -> System:
    unknown = system.unknowns[index]
    symbol = symbols.signal(unknown.name)
    names = system.names()
    if absent and unknown.domain == "mechanical":
        name = next((p for p, rate in system.renames if rate == unknown.name), unknown.name)
        raise SpecError(
            f"'{name}' is a massless point ({unknown.origin}) whose balance does not involve "
            f"{name}: nothing holds it, so no motion of it balances the loads on it; give it "
            "an inertia, or connect it with a spring or damper",
            unknown.loc,
        )
    if absent:
        raise SpecError(
            f"the equations do not determine {unknown.name} ({unknown.origin}): "
            "the circuit is degenerate there",
            unknown.loc,
        )
    solutions = [
        _solve_linear(r, symbol, names) if r.has(symbol) else None for r in system.residuals
    ]
    # Its own equation linear in it suffices (a resistor's v = R(i) elsewhere, with i fixed by
    # KCL, takes the solution in); another equation only when every one is linear in it.
    linear = all(s is not None for s, r in zip(solutions, system.residuals) if r.has(symbol))
    # a motor's armature current (element and node variables) by KCL before a body's balance
    others = sorted(
        (k for k in range(len(system.residuals)) if k != index),
        key=lambda k: (
            unknown.what == "armature current" and system.unknowns[k].domain != unknown.domain
        ),
    )
    for e in [index, *others]:
        if solutions[e] is not None and (linear or e == index):
            return _eliminate_with(system, index, e, solutions[e])
    if unknown.domain == "mechanical":
        raise SpecError(
            f"the balance of the massless point '{unknown.name}' ({unknown.origin}) fixes it "
            "without a derivative, through a nonlinear law: modelgen cannot solve for it; "
            "use linear springs there, or give the point an inertia or a damper",
            unknown.loc,
        )
    raise SpecError(
        f"{unknown.origin} fixes the {unknown.what} {unknown.name} without a "
        "derivative, through a nonlinear law: modelgen cannot solve for it; "
        "use linear elements there, or add an inductor (loop method) or a "
        "capacitor (node method) to it",
        unknown.loc,
    )


def _eliminate_with(
    system: System, index: int, e: int, solution: sympy.Expr, note: str = ""
) -> System:
    """Drop unknown ``index`` and equation ``e`` (which gives ``solution`` for it)."""
    unknown = system.unknowns[index]
    names = system.names()
    solution = tidy(solution, system.dynamic())
    rates = derivatives(solution, system.dynamic() - {unknown.name}, 4)
    mapping = family(unknown.name, rates)
    unknowns = list(system.unknowns)
    residuals = list(system.residuals)
    if e != index:
        residuals[e] = residuals[index]
    del unknowns[index], residuals[index]
    variables = (names - {unknown.name}) | set(system.signals)
    residuals = [_tidied(r, mapping, variables) for r in residuals]
    outputs = tuple((n, _tidied(x, mapping, variables)) for n, x in system.outputs)
    return replace(
        system, unknowns=tuple(unknowns), residuals=tuple(residuals), outputs=outputs
    ).with_note(
        note.format(f"{unknown.name} = {to_text(solution)}")
        if note
        else _algebraic_note(unknown, solution)
    )


def _tidied(
    expr: sympy.Expr, mapping: dict[sympy.Basic, sympy.Expr], variables: set[str]
) -> sympy.Expr:
    substituted = expr.xreplace(mapping)
    return expr if substituted == expr else tidy(substituted, variables)


def _solve_linear(residual: sympy.Expr, symbol: sympy.Symbol, names: set[str]) -> sympy.Expr | None:
    if not residual.has(symbol):
        return None
    expanded = sympy.expand(residual, power_exp=False)
    coefficient = expanded.coeff(symbol, 1)
    rest = sympy.expand(expanded - coefficient * symbol, power_exp=False)
    unknown_in = any(
        isinstance(s, sympy.Symbol) and symbols.split_derivative(s)[0] in names
        for s in coefficient.free_symbols
    )
    if coefficient == 0 or unknown_in or rest.has(symbol):
        return None
    return -rest / coefficient


def _algebraic_note(unknown: Unknown, solution: sympy.Expr) -> str:
    value = f"{unknown.name} = {to_text(solution)}"
    if unknown.domain == "mechanical":
        load = "torque" if unknown.what == "angle" else "force"
        return (
            f"{unknown.name} ({unknown.origin}) is a massless point: its {load} balance has "
            f"no derivative of {unknown.name}, so it fixes {value}, which is eliminated"
        )
    if unknown.what in _STORELESS:
        return (
            f"{unknown.origin} stores no energy: {_STORELESS[unknown.what]} fixes its "
            f"{unknown.what.split()[-1]} without a derivative, so {value} is eliminated"
        )
    if unknown.what == "charge":
        return (
            f"KVL around {unknown.origin} ties the capacitor charges without a derivative, "
            f"so {value} is eliminated"
        )
    if unknown.what == "flux linkage":
        return (
            f"KCL at {unknown.origin} ties the inductor fluxes without a derivative, so "
            f"{value} is eliminated"
        )
    if unknown.what == "current":
        return (
            f"{unknown.origin} has no inductor: KVL fixes its current without a derivative, "
            f"so {value} is eliminated"
        )
    return (
        f"{unknown.origin} has no capacitor: KCL fixes its voltage without a derivative, so "
        f"{value} is eliminated"
    )


# ----- equations dependent in their highest derivatives ---------------------------------------
MAX_DEPENDENT = 30  # beyond this a dense rank test costs more than it can save


def resolve_dependent(system: System) -> System:
    """When the highest derivatives cannot be solved for (a node only capacitors and current
    sources reach), some sum of the equations holds none of them: that sum is an algebraic
    equation, and solving it for one unknown lowers the order."""
    n = len(system.unknowns)
    if not n or n > MAX_DEPENDENT:
        return system
    orders = orders_of(system)
    index = {
        symbols.signal(u.name, max(orders.get(u.name, 0), 0)): j
        for j, u in enumerate(system.unknowns)
    }
    residuals = [sympy.expand(r) for r in system.residuals]
    rows = [highest_row(r, index) for r in residuals]
    if any(row is None for row in rows) or all(
        list(row or {}) == [i] for i, row in enumerate(rows)
    ):
        return system
    mass = sympy.Matrix(n, n, lambda i, j: (rows[i] or {}).get(j, sympy.S.Zero))
    null = mass.T.nullspace()
    if not null:
        return system
    weights = [sympy.cancel(w) for w in null[0]]
    combined = tidy(sympy.Add(*(w * r for w, r in zip(weights, residuals))), system.dynamic())
    names = system.names()
    if any(
        isinstance(s, sympy.Symbol)
        and symbols.split_derivative(s)[0] in names
        and symbols.split_derivative(s)[1] > 0
        for s in combined.free_symbols
    ):
        return system
    target = max((k for k, w in enumerate(weights) if w != 0))
    unknowns = [u for u in system.unknowns if combined.has(symbols.signal(u.name))]
    if not unknowns:
        return system
    residuals = list(system.residuals)
    residuals[target] = combined
    origins = " and ".join(system.unknowns[k].origin for k, w in enumerate(weights) if w != 0)
    note = (
        f"the equations of {origins} are dependent in their highest derivatives: their "
        f"combination {to_text(combined)} = 0 holds no derivative, so {{}} is eliminated"
    )
    involved = [system.unknowns[k] for k, w in enumerate(weights) if w != 0]
    if all(u.domain == "mechanical" and not u.inertial for u in involved):
        note = (
            f"the balances of the massless points {origins} add up to "
            f"{to_text(combined)} = 0, which holds no derivative (one force passes through "
            "them all), so {} is eliminated"
        )
    # A body with mass keeps its coordinate: a massless point's follows from the others.
    last_first = unknowns[::-1]
    for candidate in sorted(last_first, key=lambda u: u.domain == "mechanical" and u.inertial):
        position = [u.name for u in system.unknowns].index(candidate.name)
        solution = _solve_linear(combined, symbols.signal(candidate.name), names)
        if solution is not None:
            return _eliminate_with(
                replace(system, residuals=tuple(residuals)), position, target, solution, note
            )
    return system


def highest_row(
    residual: sympy.Expr, index: dict[sympy.Basic, int]
) -> dict[int, sympy.Expr] | None:
    """The coefficient of each highest derivative in an equation (None if one enters
    nonlinearly: such an equation is left as it is)."""
    row: dict[int, sympy.Expr] = {}
    for term in sympy.Add.make_args(residual):
        found = [s for s in term.free_symbols if s in index]
        if not found:
            continue
        if len(found) > 1:
            return None
        coefficient, monomial = term.as_independent(found[0], as_Add=False)
        if monomial != found[0]:
            return None
        j = index[found[0]]
        row[j] = row.get(j, sympy.S.Zero) + coefficient
    return {j: c for j, c in row.items() if c != 0}
