"""What answers are checked against: the model's equations as term tables, the names an answer
may use, and the role of each term (the damping term b q') for feedback. Built once per spec."""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy

from modelgen.analysis.classify import Classification
from modelgen.analysis.model import Model
from modelgen.analysis.terms import Term, join_terms, term_text
from modelgen.check.compare.limits import expand_full
from modelgen.errors import ModelgenError
from modelgen.expr import symbols
from modelgen.expr.namespace import Namespace, signal_entry
from modelgen.expr.printer import SyntaxPrinter
from modelgen.render.reasons import printed_reasons

_ROLE = {
    "spring": "spring term",
    "damper": "damping term",
    "coulomb_friction": "friction term",
    "weight": "weight term",
}
_OPPOSES = {
    "spring": "the spring force opposes the displacement",
    "damper": "the damping force opposes the velocity",
    "coulomb_friction": "friction opposes the motion",
}
Terms = dict[sympy.Expr, sympy.Expr]  # monomial -> coefficient


@dataclass(frozen=True)
class Role:
    name: str  # "damping term"
    why: str = ""  # why its sign is what it is


@dataclass(frozen=True)
class ModelEquation:
    unknown: str
    residual: sympy.Expr  # lhs - rhs of the canonical ODE
    terms: Terms
    order: int
    text: str  # the canonical form, in display notation


@dataclass(frozen=True)
class Reference:
    model: Model
    namespace: Namespace
    signals: frozenset[str]  # base names of every signal: coordinates, rates, inputs, ...
    rates: dict[sympy.Symbol, sympy.Symbol]  # x', x'' -> v, v' when written in velocity
    odes: tuple[ModelEquation, ...]
    roles: dict[sympy.Expr, Role]
    meanings: tuple[sympy.Symbol, ...]  # what each model state stands for: q, q'
    f: tuple[sympy.Expr, ...]  # the state equations in the meanings: q' , -(k/m) q - ...
    outputs: dict[str, sympy.Expr]  # each output in the meanings
    classification: Classification  # the model's
    reasons: dict[str, str]  # its reasons in display notation, by key (render.reasons)
    dimensions: object | None  # analysis.units.Dimensions when the spec declares units
    printer: SyntaxPrinter = field(compare=False)

    def is_signal(self, atom: sympy.Basic) -> bool:
        return isinstance(atom, sympy.Symbol) and atom.name.rstrip("'") in self.signals

    def known_names(self) -> list[str]:
        return self.namespace.names()

    def show(self, expr: sympy.Expr) -> str:
        return self.printer.doprint(expr)

    def show_term(self, monomial: sympy.Expr, coefficient: sympy.Expr, signed: bool = True) -> str:
        negative, text = term_text(Term(coefficient, monomial), self.printer)
        return f"-{text}" if negative and signed else text

    def normalise(self, expr: sympy.Expr) -> sympy.Expr:
        """x' -> v for a model written in velocity; decimals -> exact fractions."""
        if self.rates:
            expr = expr.xreplace(self.rates)
        floats = expr.atoms(sympy.Float)
        if floats:
            expr = expr.xreplace({f: sympy.Rational(repr(float(f))) for f in floats})
        return expr


def terms_of(expr: sympy.Expr, is_signal) -> Terms:  # type: ignore[no-untyped-def]
    """``expr`` expanded into monomials of the signals, each with its coefficient."""
    collected: Terms = {}
    for term in sympy.Add.make_args(expand_full(expr)):
        signals = [s for s in term.free_symbols if is_signal(s)]
        if signals:
            coefficient, monomial = term.as_independent(*signals, as_Add=False)
        else:
            coefficient, monomial = term, sympy.S.One
        collected[monomial] = collected.get(monomial, sympy.S.Zero) + coefficient
    return {m: c for m, c in collected.items() if c != 0}


def written_terms(
    left: sympy.Expr,
    right: sympy.Expr,
    is_signal,  # type: ignore[no-untyped-def]
) -> tuple[tuple[sympy.Expr, sympy.Expr], ...]:
    """Each term as the student wrote it (not collected), as (monomial, coefficient) of
    lhs - rhs: m q'' and b q'' stay two terms."""
    found = []
    for side, sign in ((left, 1), (right, -1)):
        for term in sympy.Add.make_args(expand_full(side)):
            if term == 0:
                continue  # "... = 0" writes no term
            signals = [s for s in term.free_symbols if is_signal(s)]
            coefficient, monomial = (
                term.as_independent(*signals, as_Add=False) if signals else (term, sympy.S.One)
            )
            found.append((monomial, sign * coefficient))
    return tuple(found)


def reference(model: Model) -> Reference:
    spec = model.spec
    derivation = model.derivation
    namespace = Namespace(dict(spec.namespace.entries))
    rates: dict[sympy.Symbol, sympy.Symbol] = {}
    for rate, meaning in derivation.meanings.items():
        base = meaning.rstrip("'")
        for order in range(1, 10):
            rates[symbols.signal(base, order)] = symbols.signal(rate, order - 1)
        if namespace.get(rate) is None:
            namespace.add(rate, signal_entry("coordinate", rate, 9))
    signals = frozenset(
        {
            *(
                entry.base or name
                for name, entry in namespace.entries.items()
                if entry.kind != "parameter"
            ),
            *derivation.unknowns,
        }
    )
    printer = SyntaxPrinter(model.order_names, display=True)

    def is_signal(atom: sympy.Basic) -> bool:
        return isinstance(atom, sympy.Symbol) and atom.name.rstrip("'") in signals

    roles = _roles(model, is_signal, rates)

    odes = []
    for ode in model.odes:
        residual = ode.lhs_expr - ode.rhs_expr
        text = f"{join_terms(ode.lhs, printer)} = {join_terms(ode.rhs, printer)}"
        odes.append(
            ModelEquation(ode.unknown, residual, terms_of(residual, is_signal), ode.order, text)
        )
    form = model.state_space
    meanings = tuple(state.meaning for state in form.states)
    to_meaning = {state.symbol: state.meaning for state in form.states}
    f = tuple(expr.xreplace(to_meaning) for expr in form.f)
    outputs = {name: expr.xreplace(to_meaning) for name, expr in zip(form.outputs, form.h)}
    _, reasons = printed_reasons(model.classification, model.order_names, display=True)
    return Reference(
        model,
        namespace,
        signals,
        rates,
        tuple(odes),
        roles,
        meanings,
        f,
        outputs,
        model.classification,
        reasons,
        _dimensions(model, printer),
        printer,
    )


def _dimensions(model: Model, printer: SyntaxPrinter) -> object | None:
    """A dimension finder over the declared units (None when the spec declares none)."""
    try:
        from modelgen.analysis.units.consistency import (
            Dimensions,
            declared_dimensions,
            dimension_lookup,
        )
    except ImportError:  # pragma: no cover - units arrive with the analysis extras
        return None
    try:
        lookup = dimension_lookup(model, declared_dimensions(model.spec))
    except ModelgenError:
        return None  # unreadable units are the spec's problem, reported by `modelgen units`
    return Dimensions(lookup, printer.doprint) if lookup else None


def _roles(
    model: Model,
    is_signal,
    rates: dict[sympy.Symbol, sympy.Symbol],  # type: ignore[no-untyped-def]
) -> dict[sympy.Expr, Role]:
    """The role of each monomial of the equations, read off the free-body diagrams."""
    roles: dict[sympy.Expr, Role] = {}
    inputs = {s.name for s in model.spec.inputs}
    disturbances = {s.name for s in model.spec.disturbances}
    for balance in model.derivation.balances:
        inertia = balance.inertia_term.xreplace(rates)
        for monomial in terms_of(inertia, is_signal):
            roles.setdefault(monomial, Role("inertia term"))
        for force in balance.forces:
            value = force.value.xreplace(rates)
            for monomial in terms_of(value, is_signal):
                dynamic = {s for s in monomial.free_symbols if is_signal(s)}
                if not dynamic:
                    roles.setdefault(sympy.S.One, Role(_ROLE.get(force.element, "constant term")))
                    continue
                name = _ROLE.get(force.element)
                if name is None:
                    names = {s.name.rstrip("'") for s in dynamic}
                    name = (
                        "input term"
                        if names <= inputs
                        else "disturbance term"
                        if names <= disturbances
                        else f"{force.label or force.element.replace('_', ' ')} term"
                    )
                roles.setdefault(monomial, Role(name, _OPPOSES.get(force.element, "")))
    for name in inputs:
        roles.setdefault(symbols.signal(name), Role("input term"))
    for name in disturbances:
        roles.setdefault(symbols.signal(name), Role("disturbance term"))
    return roles
