"""Dimensional consistency (Lecture 2 §10, "check units"): every term of every derived equation
has one dimension, computed from the units the spec declares (see ``dimension.py``)."""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from fractions import Fraction

import sympy

from modelgen.analysis.model import Model
from modelgen.analysis.terms import Term, join_terms, split_terms, term_text
from modelgen.analysis.units.dimension import TIME, Dimension, UnitError, parse_unit
from modelgen.analysis.units.dimension_of import DimensionConflict, Dimensions
from modelgen.errors import ErrorList, ModelgenError, SpecError
from modelgen.expr import symbols
from modelgen.expr.printer import SyntaxPrinter
from modelgen.spec.model import Role, Spec


@dataclass(frozen=True)
class Declared:
    name: str
    role: Role
    unit: str
    dimension: Dimension


@dataclass(frozen=True)
class EquationCheck:
    text: str  # the equation or output as displayed: m q'' + b q' + k q = u + d
    dimension: Dimension | None  # of its first term of known dimension
    reference: str  # that term
    offending: tuple[tuple[str, Dimension], ...] = ()  # terms of another dimension
    unchecked: tuple[str, ...] = ()  # terms whose dimension is unknown (a unit is missing)
    conflicts: tuple[str, ...] = ()  # a term that has no dimension at all (sin of a length)


@dataclass(frozen=True)
class UnitReport:
    declared: tuple[Declared, ...]
    equations: tuple[EquationCheck, ...]
    missing: tuple[str, ...] = ()  # names used without a unit
    inferred: tuple[tuple[str, Dimension], ...] = ()  # what a missing unit must be
    problems: tuple[str, ...] = ()  # a parameter's value disagrees with its unit

    @property
    def consistent(self) -> bool:
        return not self.problems and not any(e.offending or e.conflicts for e in self.equations)

    def verdict(self) -> str:
        for equation in self.equations:
            if equation.conflicts:
                return f"units: inconsistent: in {equation.text}: {equation.conflicts[0]}"
            if equation.offending:
                term, dimension = equation.offending[0]
                return (
                    f"units: inconsistent: in {equation.text}, the term {term} is "
                    f"{dimension} but {equation.reference} is {equation.dimension}"
                )
        if self.problems:
            return f"units: inconsistent: {self.problems[0]}"
        if self.missing:
            return f"units: consistent where declared; no unit for {', '.join(self.missing)}"
        return "units: consistent"


def declared_dimensions(spec: Spec) -> tuple[Declared, ...]:
    """Every unit the spec declares, parsed; all unreadable units raised together."""
    errors: list[ModelgenError] = []
    result = []
    for quantity in (
        *spec.parameters,
        *spec.inputs,
        *spec.disturbances,
        *spec.references,
        *spec.coordinates,
    ):
        if not quantity.unit:
            continue
        try:
            result.append(
                Declared(quantity.name, quantity.role, quantity.unit, parse_unit(quantity.unit))
            )
        except UnitError as error:
            errors.append(
                SpecError(
                    f"the unit '{quantity.unit}' of {quantity.role} "
                    f"'{quantity.name}': {error.message}",
                    quantity.loc,
                )
            )
    if errors:
        raise ErrorList(errors)
    return tuple(result)


def dimension_lookup(model: Model, declared: Sequence[Declared]) -> dict[sympy.Basic, Dimension]:
    """The dimension of each symbol the equations may hold: parameters, signals, coordinates and
    their derivatives (each derivative divides by a time), and rates written for coordinates."""
    spec = model.spec
    units = {d.name: d.dimension for d in declared}
    lookup: dict[sympy.Basic, Dimension] = {}
    for parameter in spec.parameters:
        if (parameter.name in units and parameter.definition is None) or (
            parameter.name in units and parameter.time_varying
        ):
            lookup[parameter.symbol] = units[parameter.name]
    for quantity in (*spec.inputs, *spec.disturbances, *spec.coordinates):
        if quantity.name in units:
            for order in range(10):
                lookup[symbols.signal(quantity.name, order)] = units[quantity.name] / (TIME**order)
    for rate, meaning in model.derivation.meanings.items():
        base, order = meaning.rstrip("'"), len(meaning) - len(meaning.rstrip("'"))
        if base in units:
            for k in range(10):
                lookup[symbols.signal(rate, k)] = units[base] / (TIME ** (order + k))
    return lookup


def check_terms(
    text: str, terms: Sequence[Term], finder: Dimensions, show_term: Callable[[Term], str]
) -> EquationCheck:
    """The dimension most terms share is the equation's (the first such term is named); every
    other term is offending."""
    known: list[tuple[str, Dimension]] = []
    unchecked, conflicts = [], []
    for term in terms:
        try:
            found = finder.of(term.value)
        except DimensionConflict as conflict:
            conflicts.append(str(conflict))
            continue
        if found is None:
            unchecked.append(show_term(term))
        else:
            known.append((show_term(term), found))
    if not known:
        return EquationCheck(text, None, "", (), tuple(unchecked), tuple(conflicts))
    counts = [sum(1 for _, d in known if d == dimension) for _, dimension in known]
    label, dimension = known[counts.index(max(counts))]
    offending = tuple((t, d) for t, d in known if d != dimension)
    return EquationCheck(text, dimension, label, offending, tuple(unchecked), tuple(conflicts))


def check_equation(model: Model, lhs: sympy.Expr, rhs: sympy.Expr, text: str = "") -> EquationCheck:
    """The dimensional verdict of one equation written against a model (a student's answer):
    its terms must share one dimension."""
    printer = SyntaxPrinter(model.order_names, display=True)
    finder = Dimensions(dimension_lookup(model, declared_dimensions(model.spec)), printer.doprint)
    variables = [*model.variables.unknown_symbols(), *model.variables.signal_symbols()]
    terms = [*split_terms(lhs, variables), *split_terms(rhs, variables)]
    return check_terms(
        text or f"{printer.doprint(lhs)} = {printer.doprint(rhs)}",
        terms,
        finder,
        lambda term: term_text(term, printer)[1],
    )


def check_units(model: Model) -> UnitReport:
    """The dimensional verdict of every ODE and output of a model."""
    declared = declared_dimensions(model.spec)
    lookup = dimension_lookup(model, declared)
    printer = SyntaxPrinter(model.order_names, display=True)
    problems = _definition_problems(model.spec, declared, Dimensions(lookup, printer.doprint))
    inferred = _infer(model, lookup)
    finder = Dimensions(lookup, printer.doprint)

    def show_term(term: Term) -> str:
        return term_text(term, printer)[1]

    checks = []
    for ode in model.odes:
        lhs, rhs = join_terms(ode.lhs, printer), join_terms(ode.rhs, printer)
        checks.append(check_terms(f"{lhs} = {rhs}", (*ode.lhs, *ode.rhs), finder, show_term))
    variables = [*model.variables.unknown_symbols(), *model.variables.signal_symbols()]
    for name, expr in model.derivation.outputs:
        checks.append(
            check_terms(
                f"{printer.doprint(sympy.Symbol(name))} = {printer.doprint(expr)}",
                split_terms(expr, variables),
                finder,
                show_term,
            )
        )
    missing = sorted({_name_of(atom) for atom in _atoms(model) if atom not in lookup})
    return UnitReport(
        declared,
        tuple(checks),
        tuple(missing),
        tuple((n, d) for n, d in inferred if n in missing),
        tuple(problems),
    )


def _name_of(atom: sympy.Basic) -> str:
    name = type(atom).__name__ if isinstance(atom, sympy.Function) else str(atom)
    return name.rstrip("'")


def _atoms(model: Model) -> list[sympy.Basic]:
    """The symbols (and m(t)) the model's equations and outputs use, t aside."""
    exprs = [*model.derivation.residuals, *(e for _, e in model.derivation.outputs)]
    found: set[sympy.Basic] = set()
    for expr in exprs:
        found |= {s for s in expr.free_symbols if s != symbols.t}
        found |= {f for f in expr.atoms(sympy.Function) if f.args == (symbols.t,)}
    return sorted(found, key=str)


def _definition_problems(spec: Spec, declared: Sequence[Declared], finder: Dimensions) -> list[str]:
    """A parameter defined by a value (k = k0*(1 + e*cos(w*t))) must have its declared unit."""
    units = {d.name: d for d in declared}
    problems = []
    for parameter in spec.parameters:
        if parameter.definition is None or parameter.name not in units:
            continue
        try:
            found = finder.of(parameter.definition)
        except DimensionConflict as conflict:
            problems.append(f"the value of '{parameter.name}': {conflict}")
            continue
        wanted = units[parameter.name].dimension
        if found is not None and found != wanted:
            problems.append(
                f"the value of '{parameter.name}' is {found}, but its unit "
                f"{units[parameter.name].unit} is {wanted}"
            )
    return problems


def _infer(model: Model, lookup: Mapping[sympy.Basic, Dimension]) -> list[tuple[str, Dimension]]:
    """For a term whose one undeclared factor is a single name, what its unit must be."""
    finder = Dimensions(dict(lookup))
    result: list[tuple[str, Dimension]] = []
    for ode in model.odes:
        terms = [*ode.lhs, *ode.rhs]
        try:
            reference = next((d for t in terms if (d := finder.of(t.value)) is not None), None)
        except DimensionConflict:
            continue
        if reference is None:
            continue
        for term in terms:
            try:
                if finder.of(term.value) is not None:
                    continue
                powers = sympy.Mul(term.value).as_powers_dict()
                unknown = [b for b in powers if b not in finder.lookup and finder.of(b) is None]
                if len(unknown) != 1 or not powers[unknown[0]].is_Rational:
                    continue
                rest = finder.of(term.value / unknown[0] ** powers[unknown[0]])
            except DimensionConflict:
                continue
            if rest is None:
                continue
            exponent = powers[unknown[0]]
            found = (reference / rest) ** Fraction(int(exponent.q), int(exponent.p))
            finder.lookup[unknown[0]] = found  # type: ignore[index]
            result.append((_name_of(unknown[0]), found))
    return result


def quantity_units(model: Model) -> dict[str, str]:
    """The unit of each state (x1: m, x2: m/s) and output, from the declared units, for axis
    labels: a named unit when one fits (N), else in base units (kg*m/s^2); a quantity whose
    dimension is unknown (an undeclared unit) is left out."""
    lookup = dimension_lookup(model, declared_dimensions(model.spec))
    finder = Dimensions(lookup)
    found: dict[str, str] = {}
    quantities = [(s.name, s.meaning) for s in model.state_space.states]
    for name, expr in (*quantities, *model.derivation.outputs):
        try:
            dimension = finder.of(expr)
        except DimensionConflict:
            dimension = None
        if dimension is not None:
            found[name] = "1" if dimension.dimensionless else _short(dimension)
    return found


def _short(dimension: Dimension) -> str:
    """N, not N (kg*m/s^2): the named unit alone when one fits."""
    return str(dimension).split(" (", 1)[0]
