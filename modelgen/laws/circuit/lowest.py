"""The element and node variables' equations in the textbook's form: each coefficient in lowest
terms, each equation scaled to show the fewest parameters (R C v_C' + v_C = v_in), a rate with a
variable coefficient (a solenoid's L(x) i') made free of it, and an input's rate absorbed into
a shifted state (z = i_L2 - L1/(L1 + L2) i_s) so that the state form has a D term instead."""

from __future__ import annotations

from dataclasses import replace

import sympy

from modelgen.expr import symbols
from modelgen.expr.printer import to_text
from modelgen.laws.circuit.part import free_name
from modelgen.laws.circuit.system import System, derivatives, family, tidy


def tidied(system: System) -> System:
    """Each equation collected by its variables, every coefficient in lowest terms, and scaled
    by the denominator that leaves the fewest parameters (R C v_C' + v_C = v_in)."""
    variables = system.dynamic()
    residuals = tuple(
        _whole_exponents(
            _unit_mass(r, u.name, variables)
            or _simplest(_lowest(tidy(r, variables), variables), variables)
        )
        if u.domain == "electrical"
        else r
        for r, u in zip(system.residuals, system.unknowns)
    )
    outputs = tuple(
        (n, _whole_exponents(_shorter(tidy(x, variables), x))) for n, x in system.outputs
    )
    return replace(system, residuals=residuals, outputs=outputs)


def _whole_exponents(residual: sympy.Expr) -> sympy.Expr:
    """An exponential's argument as one fraction, exp((u - v)/VT), as the law was written,
    rather than the distributed exp(u/VT - v/VT)."""
    if not residual.has(sympy.exp):
        return residual
    return residual.replace(
        lambda e: isinstance(e, sympy.exp), lambda e: sympy.exp(sympy.factor(e.args[0]))
    )


def _simplest(residual: sympy.Expr, variables: set[str]) -> sympy.Expr:
    """Each coefficient that is a sum in the form that shows the fewest terms once its products
    are distributed: 1/(A + 1) + Ri/Rf rather than its factored (Rf + Ri + Ri A)/(Rf (A + 1))."""
    collected: dict[sympy.Expr, sympy.Expr] = {}
    for term in sympy.Add.make_args(sympy.expand(residual, power_exp=False)):
        coefficient = _coefficient(term, variables)
        monomial = term / coefficient
        collected[monomial] = collected.get(monomial, sympy.S.Zero) + coefficient
    return sympy.Add(*(_fewest(c) * m for m, c in collected.items()))


def _fewest(coefficient: sympy.Expr) -> sympy.Expr:
    if not coefficient.has(sympy.Add) or coefficient.has(sympy.Function):
        return coefficient
    candidates = [sympy.factor(coefficient)]
    for symbol in sorted(coefficient.free_symbols, key=str):
        try:
            candidates.append(sympy.apart(coefficient, symbol))
        except (sympy.PolynomialError, NotImplementedError):
            continue

    def size(expr: sympy.Expr) -> tuple[int, int]:
        return (
            len(sympy.Add.make_args(sympy.expand(expr, power_exp=False))),
            sympy.count_ops(expr),
        )

    return min(candidates, key=size)


def _shorter(tidied: sympy.Expr, original: sympy.Expr) -> sympy.Expr:
    return tidied if sympy.count_ops(tidied) <= sympy.count_ops(original) else original


def _unit_mass(residual: sympy.Expr, name: str, variables: set[str]) -> sympy.Expr | None:
    """An equation whose rate x' has a coefficient depending on a variable (a solenoid's
    L(x) i') divided by that coefficient, so that the state form is x' = f(x, u); else None."""
    for order in (2, 1):
        mass = sympy.expand(residual, power_exp=False).coeff(symbols.signal(name, order), 1)
        if mass != 0:
            if not _has_unknown(mass, variables):
                return None
            terms = sympy.Add.make_args(sympy.expand(residual, power_exp=False))
            return sympy.Add(*(sympy.factor(sympy.cancel(t / mass)) for t in terms))
    return None


def _weight(expr: sympy.Expr, variables: set[str]) -> int:
    """How many parameters the distributed equation shows, a ratio of them counting double."""
    total = 0
    for term in sympy.Add.make_args(sympy.expand(expr, power_exp=False)):
        coefficient = _coefficient(term, variables)
        numerator, denominator = (
            len([s for s in part.free_symbols if s != symbols.t])
            for part in sympy.fraction(coefficient)
        )
        total += numerator + denominator + (2 if numerator and denominator else 0)
    return total


def _lowest(residual: sympy.Expr, variables: set[str]) -> sympy.Expr:
    """The residual scaled to show the fewest parameters: one term's coefficient made 1, or
    the common denominator of the terms (R C v' + v = v_in rather than C v' + v/R = v_in/R)."""
    terms = sympy.Add.make_args(sympy.expand(residual, power_exp=False))
    coefficients = [_coefficient(t, variables) for t in terms]
    signed = [c for c in coefficients if c.is_positive or c.is_negative]
    scales = [1 / abs(c) for c in signed]
    rates = [
        c
        for t, c in zip(terms, coefficients)
        if (c.is_positive or c.is_negative)
        and any(
            symbols.split_derivative(s)[1] for s in t.free_symbols if isinstance(s, sympy.Symbol)
        )
    ]
    if signed:
        head = abs((rates or signed)[0])
        denominators = [sympy.fraction(sympy.cancel(abs(c) / head))[1] for c in signed]
        denominators = [d for d in denominators if d != 1]
        if denominators:
            scales += [sympy.gcd_list(denominators) / head, sympy.lcm_list(denominators) / head]
    best, weight = residual, _weight(residual, variables)
    for scale in dict.fromkeys(scales):
        if scale == 1 or scale.has(sympy.Add):
            continue
        scaled = tidy(residual * scale, variables)
        if (w := _weight(scaled, variables)) < weight:
            best, weight = scaled, w
    return best


def _coefficient(term: sympy.Expr, variables: set[str]) -> sympy.Expr:
    return sympy.Mul(
        *(
            f
            for f in sympy.Mul.make_args(term)
            if not any(symbols.split_derivative(s)[0] in variables for s in f.free_symbols)
        )
    )


def absorb_input_rates(system: System) -> System:
    """A state whose equation holds an input's rate (a current source feeding a cutset of
    inductors, a voltage source closing a loop of capacitors) is shifted by that input,
    z = x + (c/m) u, so that z' holds no u': the state form keeps one input column per input
    and gains a D term, as textbooks write it."""
    names = system.names()
    for _ in range(len(system.unknowns)):
        found = next(
            (
                (k, rates)
                for k, u in enumerate(system.unknowns)
                if (rates := _input_rates(system.residuals[k], u.name, names, system.signals))
            ),
            None,
        )
        if found is None:
            return system
        system = _shift(system, *found)
    return system


def _input_rates(
    residual: sympy.Expr, name: str, names: set[str], signals: frozenset[str]
) -> dict[str, sympy.Expr] | None:
    """The coefficients c_u/m of the input rates u' in x's equation m x' + ... + c_u u' = 0,
    when that equation is first order in x alone and the rates enter linearly."""
    expanded = sympy.expand(residual, power_exp=False)
    rate = symbols.signal(name, 1)
    mass = expanded.coeff(rate, 1)
    if mass == 0 or mass.free_symbols & {symbols.t} or _has_unknown(mass, names):
        return None
    found: dict[str, sympy.Expr] = {}
    for symbol in sorted(expanded.free_symbols, key=str):
        if not isinstance(symbol, sympy.Symbol):
            continue
        base, order = symbols.split_derivative(symbol)
        if base in names and order >= 1 and symbol != rate:
            return None  # another state's rate: the mass matrix is not diagonal here
        if base in signals and order >= 1:
            coefficient = expanded.coeff(symbol, 1)
            if (
                order > 1
                or _has_unknown(coefficient, names | signals)
                or coefficient.has(symbols.t)
            ):
                return None
            found[base] = sympy.factor(coefficient / mass)
    return found or None


def _has_unknown(expr: sympy.Expr, names: set[str] | frozenset[str]) -> bool:
    return any(
        isinstance(s, sympy.Symbol) and symbols.split_derivative(s)[0] in names
        for s in expr.free_symbols
    )


def _shift(system: System, index: int, rates: dict[str, sympy.Expr]) -> System:
    unknown = system.unknowns[index]
    taken = set(system.taken) | system.names() | set(system.signals)
    name = free_name(["z", "z1", "z2", "z3", f"z_{unknown.name}"], taken)
    shift = sympy.Add(*(c * symbols.signal(u) for u, c in rates.items()))
    dynamic = (system.dynamic() - {unknown.name}) | {name}
    values = derivatives(symbols.signal(name) - shift, dynamic, 3)
    mapping = family(unknown.name, values)
    residuals = [tidy(r.xreplace(mapping), dynamic) for r in system.residuals]
    outputs = tuple((n, tidy(x.xreplace(mapping), dynamic)) for n, x in system.outputs)
    unknowns = list(system.unknowns)
    definition = to_text(symbols.signal(unknown.name) + shift)
    unknowns[index] = replace(
        unknown,
        name=name,
        description=f"{definition} ({unknown.description}, shifted by the input)",
    )
    inputs = ", ".join(f"{u}'" for u in rates)
    note = (
        f"the equation of {unknown.name} holds the input rate{'s' if len(rates) > 1 else ''} "
        f"{inputs}: the state {name} = {definition} absorbs "
        f"{'them' if len(rates) > 1 else 'it'} ({unknown.name} = {to_text(values[0])}), so "
        f"{name}' holds no input rate and the outputs gain a direct (D) term"
    )
    return replace(
        system, unknowns=tuple(unknowns), residuals=tuple(residuals), outputs=outputs
    ).with_note(note)
