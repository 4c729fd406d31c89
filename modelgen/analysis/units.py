"""Dimensional consistency (Lecture 2 §10, "check units"): every term of every derived equation
has one dimension, computed from the units the spec declares (see ``dimension.py``)."""
from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass
from fractions import Fraction

import sympy

from ..errors import ErrorList, ModelgenError, SpecError
from ..expr import symbols
from ..spec.model import Spec
from .dimension import ONE, TIME, Dimension, UnitError, parse_unit
from .model import Model
from .terms import Term, split_terms, term_text

Lookup = Mapping[sympy.Basic, Dimension]
_TRANSCENDENTAL = (sympy.sin, sympy.cos, sympy.tan, sympy.asin, sympy.acos, sympy.atan,
                   sympy.sinh, sympy.cosh, sympy.tanh, sympy.exp, sympy.log)
_DIMENSIONLESS_RESULT = (sympy.sign, sympy.Heaviside)


class DimensionConflict(Exception):
    """Inside one expression, two things that must agree do not (sin of a length, q + q')."""


@dataclass(frozen=True)
class Declared:
    name: str
    role: str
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
                return (f"units: inconsistent: in {equation.text}, the term {term} is "
                        f"{dimension} but {equation.reference} is {equation.dimension}")
        if self.problems:
            return f"units: inconsistent: {self.problems[0]}"
        if self.missing:
            return (f"units: consistent where declared; no unit for {', '.join(self.missing)}")
        return "units: consistent"


class Dimensions:
    """The dimension of a sympy expression from the dimensions of its symbols (None: unknown)."""

    def __init__(self, lookup: Lookup, show: Callable[[sympy.Expr], str] = str) -> None:
        self.lookup = lookup
        self.show = show

    def of(self, expr: sympy.Expr) -> Dimension | None:
        if expr.is_Number or expr.is_NumberSymbol or expr in (sympy.E, sympy.I):
            return ONE
        if expr in self.lookup:
            return self.lookup[expr]
        if expr == symbols.t:
            return TIME
        if isinstance(expr, sympy.Symbol) or (isinstance(expr, sympy.Function)
                                              and expr.args == (symbols.t,)
                                              and not isinstance(expr, _TRANSCENDENTAL)):
            return None
        if expr.is_Add:
            return self.common(expr.args, expr)
        if expr.is_Mul:
            result = ONE
            for factor in expr.args:
                found = self.of(factor)
                if found is None:
                    return None
                result = result * found
            return result
        if expr.is_Pow:
            return self.power(expr)
        if isinstance(expr, _TRANSCENDENTAL):
            self.dimensionless(expr.args[0], expr)
            return ONE
        if isinstance(expr, _DIMENSIONLESS_RESULT):
            self.of(expr.args[0])
            return ONE
        if isinstance(expr, sympy.atan2):
            self.common(expr.args, expr)
            return ONE
        if isinstance(expr, (sympy.Abs, sympy.Min, sympy.Max)):
            return self.common(expr.args, expr)
        return None

    def power(self, expr: sympy.Expr) -> Dimension | None:
        base, exponent = expr.as_base_exp()
        if exponent.is_Rational:
            found = self.of(base)
            return None if found is None else found ** Fraction(int(exponent.p), int(exponent.q))
        self.dimensionless(exponent, expr)
        self.dimensionless(base, expr)
        return ONE

    def dimensionless(self, argument: sympy.Expr, whole: sympy.Expr) -> None:
        found = self.of(argument)
        if found is not None and not found.dimensionless:
            raise DimensionConflict(f"{self.show(whole)} needs a dimensionless argument, but "
                                    f"{self.show(argument)} is {found}")

    def common(self, parts: Sequence[sympy.Expr], whole: sympy.Expr) -> Dimension | None:
        known: tuple[sympy.Expr, Dimension] | None = None
        for part in parts:
            found = self.of(part)
            if found is None:
                continue
            if known is None:
                known = (part, found)
            elif found != known[1]:
                raise DimensionConflict(f"{self.show(whole)} combines {self.show(known[0])} "
                                        f"({known[1]}) with {self.show(part)} ({found})")
        return known[1] if known else None


def declared_dimensions(spec: Spec) -> tuple[Declared, ...]:
    """Every unit the spec declares, parsed; all unreadable units raised together."""
    errors: list[ModelgenError] = []
    result = []
    for quantity in (*spec.parameters, *spec.inputs, *spec.disturbances, *spec.references,
                     *spec.coordinates):
        if not quantity.unit:
            continue
        try:
            result.append(Declared(quantity.name, quantity.role, quantity.unit,
                                   parse_unit(quantity.unit)))
        except UnitError as error:
            errors.append(SpecError(f"the unit '{quantity.unit}' of {quantity.role} "
                                    f"'{quantity.name}': {error.message}", quantity.loc))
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
        if parameter.name in units and parameter.definition is None or (
                parameter.name in units and parameter.time_varying):
            lookup[parameter.symbol] = units[parameter.name]
    for quantity in (*spec.inputs, *spec.disturbances, *spec.coordinates):
        if quantity.name in units:
            for order in range(10):
                lookup[symbols.signal(quantity.name, order)] = units[quantity.name] / (
                    TIME ** order)
    for rate, meaning in model.derivation.meanings.items():
        base, order = meaning.rstrip("'"), len(meaning) - len(meaning.rstrip("'"))
        if base in units:
            for k in range(10):
                lookup[symbols.signal(rate, k)] = units[base] / (TIME ** (order + k))
    return lookup


def check_terms(text: str, terms: Sequence[Term], finder: Dimensions,
                show_term: Callable[[Term], str]) -> EquationCheck:
    reference: tuple[str, Dimension] | None = None
    offending, unchecked, conflicts = [], [], []
    for term in terms:
        label = show_term(term)
        try:
            found = finder.of(term.value)
        except DimensionConflict as conflict:
            conflicts.append(str(conflict))
            continue
        if found is None:
            unchecked.append(label)
        elif reference is None:
            reference = (label, found)
        elif found != reference[1]:
            offending.append((label, found))
    return EquationCheck(text, reference[1] if reference else None,
                         reference[0] if reference else "", tuple(offending), tuple(unchecked),
                         tuple(conflicts))


def check_units(model: Model) -> UnitReport:
    """The dimensional verdict of every ODE and output of a model."""
    from ..render.math import ModelPrinter

    declared = declared_dimensions(model.spec)
    lookup = dimension_lookup(model, declared)
    show = ModelPrinter(model, display=True)
    problems = _definition_problems(model.spec, declared, Dimensions(lookup, show.expr))
    inferred = _infer(model, lookup)
    finder = Dimensions(lookup, show.expr)

    def show_term(term: Term) -> str:
        negative, text = term_text(term, show.printer)
        return text

    checks = []
    for ode in model.odes:
        lhs, rhs = show.ode(ode)
        checks.append(check_terms(f"{lhs} = {rhs}", (*ode.lhs, *ode.rhs), finder, show_term))
    variables = [*model.variables.unknown_symbols(), *model.variables.signal_symbols()]
    for name, expr in model.derivation.outputs:
        checks.append(check_terms(f"{show.symbol(name)} = {show.expr(expr)}",
                                  split_terms(expr, variables), finder, show_term))
    missing = sorted({_name_of(atom) for atom in _atoms(model) if atom not in lookup})
    return UnitReport(declared, tuple(checks), tuple(missing),
                      tuple((n, d) for n, d in inferred if n in missing), tuple(problems))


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


def _definition_problems(spec: Spec, declared: Sequence[Declared],
                         finder: Dimensions) -> list[str]:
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
            problems.append(f"the value of '{parameter.name}' is {found}, but its unit "
                            f"{units[parameter.name].unit} is {wanted}")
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
