"""What answers are checked against: the model's equations as term tables, the names an answer
may use, and the role of each term (the damping term b q') for feedback. Built once per spec."""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

import sympy

from modelgen.analysis.classify import Classification
from modelgen.analysis.model import Model
from modelgen.analysis.terms import Term, join_terms, term_text
from modelgen.check.limits import expand_full
from modelgen.errors import ModelgenError
from modelgen.expr import symbols
from modelgen.expr.namespace import Entry, Namespace, signal_entry
from modelgen.expr.printer import SyntaxPrinter
from modelgen.render.latex_printer import latex_name, term_latex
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
    printer: Any = field(compare=False)  # a SyntaxPrinter, or ModelLatexPrinter when latex
    # The roles read off each unknown's own balance, ahead of the shared ones: in a circuit the
    # same voltage enters several balances through different elements.
    equation_roles: dict[str, dict[sympy.Expr, Role]] = field(default_factory=dict)

    # Another reading of answers (check/compare/readings.py): a parameter's definition for its
    # name (k(t) -> k0 (1 + e cos(w t))) and parameters for their values (981/100 -> g).
    expand: dict[sympy.Expr, sympy.Expr] = field(default_factory=dict, compare=False)
    numbers: dict[sympy.Expr, sympy.Expr] = field(default_factory=dict, compare=False)
    # The role of each part of a monomial's coefficient, by the part's parameters (k_t of x_u).
    part_roles: dict[tuple[sympy.Expr, frozenset[sympy.Basic]], Role] = field(
        default_factory=dict, compare=False
    )
    # Feedback on a LaTeX answer quotes its math in LaTeX, each piece as $...$ (check.notation).
    latex: bool = field(default=False, compare=False)
    # Element labels in that notation: "resistor R2 (R2)" -> "resistor R2 ($R_{2}$)".
    labels: dict[str, str] = field(default_factory=dict, compare=False)

    def roles_for(self, unknown: str) -> dict[sympy.Expr, Role]:
        own = self.equation_roles.get(unknown)
        return {**self.roles, **own} if own else self.roles

    def is_signal(self, atom: sympy.Basic) -> bool:
        return isinstance(atom, sympy.Symbol) and atom.name.rstrip("'") in self.signals

    def known_names(self) -> list[str]:
        return self.namespace.names()

    def quote(self, text: str) -> str:
        return f"${text}$" if self.latex else text

    def show(self, expr: sympy.Expr) -> str:
        return self.quote(self.printer.doprint(expr))

    def show_term(self, monomial: sympy.Expr, coefficient: sympy.Expr, signed: bool = True) -> str:
        if _over_a_sum(monomial):
            # A term of a solved q'' (sin(θ)/(M l + m l sin(θ)^2) times -M g - m g): shown as
            # one factored product, -g (M + m) sin(θ)/(l (M + m sin(θ)^2)).
            whole = sympy.factor(coefficient * monomial)
            if not signed and whole.could_extract_minus_sign():
                whole = -whole
            return self.show(whole)
        render = term_latex if self.latex else term_text
        negative, text = render(Term(coefficient, monomial), self.printer)
        return self.quote(f"-{text}" if negative and signed else text)

    def show_terms(self, terms: list[Term]) -> str:
        """A signed sum of terms (a characteristic polynomial), in the answer's notation."""
        return self.quote(join_terms(terms, self.printer, term_latex if self.latex else term_text))

    def show_name(self, name: str, timed: bool = False) -> str:
        """A name as the answer writes it (b_theta; in LaTeX b_{\\theta}), with (t) if timed."""
        if not self.latex:
            return f"{name}(t)" if timed else name
        return self.quote(latex_name(name, self.printer.names) + ("(t)" if timed else ""))

    def show_equal(self, left: str | sympy.Expr, expr: sympy.Expr) -> str:
        """left = expr (x1 = q', θ = 0) as one piece of math; a str left is a name as written."""
        if not self.latex:
            shown = left if isinstance(left, str) else self.show(left)
            return f"{shown} = {self.show(expr)}"
        tex = (
            latex_name(left, self.printer.names)
            if isinstance(left, str)
            else self.printer.doprint(left)
        )
        return self.quote(f"{tex} = {self.printer.doprint(expr)}")

    def normalise(self, expr: sympy.Expr) -> sympy.Expr:
        """x' -> v for a model written in velocity; decimals -> exact fractions."""
        if self.rates:
            expr = expr.xreplace(self.rates)
        floats = expr.atoms(sympy.Float)
        if floats:
            expr = expr.xreplace({f: sympy.Rational(repr(float(f))) for f in floats})
        if self.expand:
            expr = expr.xreplace(self.expand)
        if self.numbers:
            expr = named_numbers(expr, self.numbers)
        return expr


def _over_a_sum(monomial: sympy.Expr) -> bool:
    """A monomial divided by a sum (a solved q'' over det M), which reads badly as a product."""
    denominator = sympy.fraction(monomial)[1]
    return denominator != 1 and any(
        isinstance(a, sympy.Add) for a in sympy.preorder_traversal(denominator)
    )


def named_numbers(expr: sympy.Expr, numbers: dict[sympy.Expr, sympy.Expr]) -> sympy.Expr:
    """Numbers that are parameters' values as those parameters (9.81 m l -> g m l); an exponent
    stays a number (q^2 is no power g)."""
    if expr.is_Number:
        if expr in numbers:
            return numbers[expr]
        if -expr in numbers:
            return -numbers[-expr]
        return expr
    if not expr.args:
        return expr
    if isinstance(expr, sympy.Pow):
        return sympy.Pow(named_numbers(expr.base, numbers), expr.exp)
    return expr.func(*(named_numbers(arg, numbers) for arg in expr.args))


def terms_of(expr: sympy.Expr, is_signal) -> Terms:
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
    is_signal,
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
    named = set(spec.state_names)  # the spec's own names (states: [v, iL]), not x1, x2
    states = {s.name: s.meaning for s in model.state_space.states if s.name in named}
    namespace = namespace.with_entries(coordinate_states(namespace, states))
    # An element or node quantity (v_C1, i_L1, v_a) stands for its value in the unknowns.
    for name, values in derivation.quantities.items():
        for order, value in enumerate(values):
            rates[symbols.signal(name, order)] = value.xreplace(rates)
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

    part_roles: dict[tuple[sympy.Expr, frozenset[sympy.Basic]], Role] = {}
    roles = _roles(model, is_signal, rates, part_roles)
    by_equation = _equation_roles(model, is_signal, rates)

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
        dimensions_of(model, printer.doprint),
        printer,
        by_equation,
        part_roles=part_roles,
    )


def coordinate_states(namespace: Namespace, states: dict[str, sympy.Expr]) -> dict[str, Entry]:
    """The names of states that are coordinates themselves (states: [v, iL] for v_C1 and i_L1,
    as a textbook writes C v' + v/R + iL = is), as names of those coordinates in a governing
    equation; a state for a rate (x2 = q') is not one, so x1' = x2 given as an ODE is still
    told where state equations go."""
    return {
        name: signal_entry("coordinate", name, 9, base=meaning.name)
        for name, meaning in states.items()
        if isinstance(meaning, sympy.Symbol)
        and "'" not in meaning.name
        and meaning.name != name
        and namespace.get(name) is None
    }


def with_states(ref: Reference, states: dict[str, sympy.Expr]) -> Reference:
    """The reference with a student's state names (--states "v=v_C1") known in its ODEs."""
    extra = coordinate_states(ref.namespace, states)
    return replace(ref, namespace=ref.namespace.with_entries(extra)) if extra else ref


def dimensions_of(model: Model, show: Any) -> object | None:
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
    return Dimensions(lookup, show) if lookup else None


def _equation_roles(
    model: Model,
    is_signal,
    rates: dict[sympy.Symbol, sympy.Symbol],
) -> dict[str, dict[sympy.Expr, Role]]:
    """The element each monomial of a balance comes from, for the balances of an unknown that
    keeps its own equation (a circuit's node, cutset or loop written in its variables); a
    monomial two elements of one balance share is named by its kind when they agree."""
    unknowns = set(model.derivation.unknowns)
    if model.derivation.law.startswith("Newton"):
        return {}
    result: dict[str, dict[sympy.Expr, Role]] = {}
    fixed = fixed_nodes(model)
    for balance in model.derivation.balances:
        if balance.coordinate not in unknowns:
            continue
        names: dict[sympy.Expr, set[str]] = {}
        kinds: dict[sympy.Expr, set[str]] = {}
        for force in balance.forces:
            label = fixed.get(force.label, force.label) if force.element == "node" else force.label
            for monomial in terms_of(force.value.xreplace(rates), is_signal):
                # a constant of an element's law (a diode's -Is) is that element's term too
                names.setdefault(monomial, set()).add(f"{label} term")
                kinds.setdefault(monomial, set()).add(force.element.replace("_", " "))
        own = {}
        for monomial, labels in names.items():
            if len(labels) == 1:
                own[monomial] = Role(next(iter(labels)))
            elif len(kinds[monomial]) == 1:
                own[monomial] = Role(f"{next(iter(kinds[monomial]))} term")
            else:
                own[monomial] = Role("term")
        result[balance.coordinate] = own
    return result


def fixed_nodes(model: Model) -> dict[str, str]:
    """'node c' -> the element that fixes that node's voltage from ground (a motor's back emf,
    a voltage source), so that the node's term in an inductor's law is named by it."""
    found: dict[str, str] = {}
    for element in model.spec.elements:
        between = tuple(getattr(element, "between", ()))
        if getattr(type(element), "letter", "") in ("V", "M", "E") and "ground" in between:
            node = between[0] if between[1] == "ground" else between[1]
            found.setdefault(f"node {node}", element.label)  # type: ignore[attr-defined]
    return found


def _roles(
    model: Model,
    is_signal,
    rates: dict[sympy.Symbol, sympy.Symbol],
    part_roles: dict[tuple[sympy.Expr, frozenset[sympy.Basic]], Role],
) -> dict[sympy.Expr, Role]:
    """The role of each monomial of the equations, read off the free-body diagrams."""
    roles: dict[sympy.Expr, Role] = {}
    parts = part_roles
    inputs = {s.name for s in model.spec.inputs}
    disturbances = {s.name for s in model.spec.disturbances}
    labelled = {getattr(e, "label", "") for e in model.spec.elements} - {""}
    fixed = fixed_nodes(model)
    for balance in model.derivation.balances:
        inertia = balance.inertia_term.xreplace(rates)
        for monomial in terms_of(inertia, is_signal):
            roles.setdefault(monomial, Role("inertia term"))
        for force in balance.forces:
            value = force.value.xreplace(rates)
            for monomial, coefficient in terms_of(value, is_signal).items():
                dynamic = {s for s in monomial.free_symbols if is_signal(s)}
                if not dynamic:
                    roles.setdefault(sympy.S.One, Role(_ROLE.get(force.element, "constant term")))
                    continue
                name = _ROLE.get(force.element)
                if name is not None and force.label in labelled and force.element != "weight":
                    # The spec's own label names the element: "the tire stiffness term".
                    name = f"{force.label} term"
                if name is None:
                    names = {s.name.rstrip("'") for s in dynamic}
                    name = (
                        "input term"
                        if names <= inputs
                        else "disturbance term"
                        if names <= disturbances
                        else f"{fixed.get(force.label, force.label) if force.element == 'node' else force.label or force.element.replace('_', ' ')} term"
                    )
                role = Role(name, _OPPOSES.get(force.element, ""))
                roles.setdefault(monomial, role)
                # k_s x_u and k_t x_u share x_u: each part keeps its own element's name.
                parts.setdefault((monomial, frozenset(coefficient.free_symbols)), role)
    for name in inputs:
        roles.setdefault(symbols.signal(name), Role("input term"))
    for name in disturbances:
        roles.setdefault(symbols.signal(name), Role("disturbance term"))
    return roles
