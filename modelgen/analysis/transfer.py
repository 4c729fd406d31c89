"""Transfer functions G(s) = Y(s)/U(s) of an LTI model, from each input and each disturbance.

Cheap by construction: the governing ODEs are Laplace-transformed as they stand (zero initial
conditions), so that the polynomial matrix P(s) Q(s) = R(s) W(s) is only as large as the number
of unknowns (one for a single body), and G = c(s)ᵀ adj P(s) R(s) / det P(s) + e(s). This is the
same G as C (sI - A)⁻¹ B + D, without inverting sI - A. The ratio is cancelled to lowest terms
by a polynomial gcd in s; nothing is ever passed to simplify.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Literal

import sympy

from modelgen.analysis.model import Model
from modelgen.analysis.terms import expand_linear
from modelgen.errors import Location, ModelgenError
from modelgen.expr import symbols
from modelgen.spec.model import Role

s = sympy.Symbol("s")
MAX_SYMBOLIC_UNKNOWNS = 4
MAX_NUMERIC_UNKNOWNS = 12


class TransferError(ModelgenError):
    pass


@dataclass(frozen=True)
class Transfer:
    output: str
    signal: sympy.Symbol  # the input or disturbance
    role: Role  # "input" or "disturbance"
    numerator: sympy.Poly
    denominator: sympy.Poly

    @property
    def expr(self) -> sympy.Expr:
        return self.numerator.as_expr() / self.denominator.as_expr()

    @property
    def dc_gain(self) -> sympy.Expr | None:
        """G(0); None when G has a pole at s = 0 (an integrator)."""
        below = self.denominator.nth(0)
        return None if below == 0 else sympy.cancel(self.numerator.nth(0) / below)

    @property
    def poles(self) -> tuple[sympy.Expr, ...] | None:
        """Every pole, or None when some have no closed form (see ``factored_poles``)."""
        found, rest = _roots(self.denominator)
        return None if rest else found

    @property
    def zeros(self) -> tuple[sympy.Expr, ...] | None:
        found, rest = _roots(self.numerator)
        return None if rest else found

    @property
    def factored_poles(self) -> tuple[tuple[sympy.Expr, ...], tuple[sympy.Poly, ...]]:
        """The poles found in closed form, and the factors of degree > 2 left over."""
        return _roots(self.denominator)

    @property
    def factored_zeros(self) -> tuple[tuple[sympy.Expr, ...], tuple[sympy.Poly, ...]]:
        return _roots(self.numerator)

    @property
    def second_order(self) -> tuple[sympy.Expr, sympy.Expr, sympy.Expr] | None:
        """(a2, a1, a0) of a second-order denominator a2 s^2 + a1 s + a0 with a0/a2 > 0."""
        if self.denominator.degree() != 2:
            return None
        a2, a1, a0 = self.denominator.all_coeffs()
        ratio = sympy.cancel(a0 / a2)
        return (a2, a1, a0) if ratio.is_positive else None

    @property
    def natural_frequency(self) -> sympy.Expr | None:
        """ωn = sqrt(a0/a2)."""
        found = self.second_order
        return sympy.sqrt(sympy.cancel(found[2] / found[0])) if found else None

    @property
    def damping_ratio(self) -> sympy.Expr | None:
        """ζ = a1 / (2 sqrt(a0 a2))."""
        found = self.second_order
        return found[1] / (2 * sympy.sqrt(found[2] * found[0])) if found else None


def _roots(poly: sympy.Poly) -> tuple[tuple[sympy.Expr, ...], tuple[sympy.Poly, ...]]:
    """Roots with multiplicity: by formula per factor up to degree 2, numerically when the
    coefficients are numbers; symbolic factors of higher degree are returned unsolved (a
    symbolic cubic formula helps nobody)."""
    if poly.degree() <= 0:
        return (), ()
    if all(c.is_number for c in poly.all_coeffs()):
        if all(c.is_Rational for c in poly.all_coeffs()) and poly.degree() <= 2:
            return _sorted(sympy.roots(poly, multiple=True)), ()
        return _sorted([sympy.Float(r, 12) if r.is_real else r for r in poly.nroots(n=15)]), ()
    found: list[sympy.Expr] = []
    rest: list[sympy.Poly] = []
    for factor, multiplicity in sympy.factor_list(poly)[1]:
        if factor.degree() > 2:
            rest.extend([factor] * multiplicity)
        else:
            found.extend(sympy.roots(factor, multiple=True) * multiplicity)
    return tuple(found), tuple(rest)


def _sorted(values: Sequence[sympy.Expr]) -> tuple[sympy.Expr, ...]:
    return tuple(sorted(values, key=lambda v: (float(sympy.re(v)), float(sympy.im(v)))))


def transfer_functions(
    model: Model,
    inputs: Sequence[str] = (),
    outputs: Sequence[str] = (),
    values: Mapping[sympy.Basic, sympy.Expr] | None = None,
) -> tuple[Transfer, ...]:
    """G(s) from each input and disturbance (or those named) to each output (or those named);
    ``values`` puts numbers for parameters first (then poles and zeros are numeric)."""
    spec = model.spec
    where = Location(spec.file)
    if not model.classification.lti:
        raise TransferError(
            f"no transfer function: the model is not LTI "
            f"({model.classification.summary()}); linearize it first "
            "(modelgen linearize)",
            where,
        )
    if not model.derivation.outputs:
        raise TransferError("no transfer function: the spec declares no outputs", where)
    signals = [(symbols.signal(q.name), q.role) for q in (*spec.inputs, *spec.disturbances)]
    chosen_signals = _choose(signals, inputs, "input", lambda p: p[0].name)
    chosen_outputs = _choose(list(model.derivation.outputs), outputs, "output", lambda p: p[0])
    exact = {k: sympy.nsimplify(v, rational=True) for k, v in (values or {}).items()}
    unknowns = model.derivation.unknowns
    numeric = bool(values) and not any(
        (r.xreplace(exact).free_symbols - _dynamic(model)) for r in model.derivation.residuals
    )
    limit = MAX_NUMERIC_UNKNOWNS if numeric else MAX_SYMBOLIC_UNKNOWNS
    if len(unknowns) > limit:
        raise TransferError(
            f"{len(unknowns)} coupled unknowns: a symbolic transfer function "
            f"is limited to {MAX_SYMBOLIC_UNKNOWNS} (give all parameter values "
            f"for up to {MAX_NUMERIC_UNKNOWNS})",
            where,
        )
    residuals = [expand_linear(r.xreplace(exact)) for r in model.derivation.residuals]
    plant = sympy.Matrix([[_laplace(r, name) for name in unknowns] for r in residuals])
    determinant = sympy.expand(plant.det(method="berkowitz") if len(unknowns) > 1 else plant[0, 0])
    if determinant == 0:
        raise TransferError("the equations are singular in s: no transfer function", where)
    adjugate = plant.adjugate(method="berkowitz") if len(unknowns) > 1 else sympy.Matrix([[1]])
    result = []
    for name, expr in chosen_outputs:
        output = expand_linear(expr.xreplace(exact))
        pick = sympy.Matrix([[_laplace(output, unknown) for unknown in unknowns]])
        row = pick * adjugate
        for signal, role in chosen_signals:
            forcing = sympy.Matrix([-_laplace(r, signal.name) for r in residuals])
            numerator = sympy.expand(
                (row * forcing)[0, 0] + _laplace(output, signal.name) * determinant
            )
            result.append(_lowest(name, signal, role, numerator, determinant))
    return tuple(result)


def _dynamic(model: Model) -> set[sympy.Basic]:
    names = [
        *model.derivation.unknowns,
        *(q.name for q in (*model.spec.inputs, *model.spec.disturbances)),
    ]
    return {symbols.signal(n, k) for n in names for k in range(10)}


class UnknownChoice(TransferError):
    """An input or output named for a transfer function that the model does not have."""

    def __init__(self, what: Literal["input", "output"], name: str, known: Sequence[str]) -> None:
        from modelgen.errors import did_you_mean

        self.what, self.name, self.known = what, name, tuple(known)
        self.hint = f"{did_you_mean(name, list(known))}; choose from {', '.join(known) or '(none)'}"
        super().__init__(f"unknown {what} '{name}'{self.hint}")


def _choose(items: list, names: Sequence[str], what: Literal["input", "output"], name_of) -> list:  # type: ignore[no-untyped-def]
    if not names:
        return items
    known = [name_of(item) for item in items]
    chosen = []
    for name in names:
        if name not in known:
            raise UnknownChoice(what, name, known)
        chosen.append(items[known.index(name)])
    return chosen


def _laplace(expr: sympy.Expr, name: str) -> sympy.Expr:
    """The coefficient polynomial in s of the signal ``name`` in a linear expression: the
    terms c_k name^(k) give sum c_k s^k (zero initial conditions)."""
    total = sympy.S.Zero
    for term in sympy.Add.make_args(expr):
        for order in range(10):
            symbol = symbols.signal(name, order)
            if term.has(symbol):
                total += term.xreplace({symbol: sympy.S.One}) * s**order
                break
    return total


def _lowest(
    name: str, signal: sympy.Symbol, role: Role, numerator: sympy.Expr, denominator: sympy.Expr
) -> Transfer:
    top = sympy.Poly(numerator, s)
    bottom = sympy.Poly(denominator, s)
    common = sympy.gcd(top, bottom)
    if common.degree() > 0 or not common.is_one:
        top, bottom = sympy.div(top, common)[0], sympy.div(bottom, common)[0]
    top, bottom = _cleared(top, bottom)
    if bottom.LC().could_extract_minus_sign():
        top, bottom = -top, -bottom
    return Transfer(name, signal, role, top, bottom)


def _cleared(top: sympy.Poly, bottom: sympy.Poly) -> tuple[sympy.Poly, sympy.Poly]:
    """Both polynomials times the common denominator of their coefficients, so that
    1/C / (L s^2 + R s + 1/C) reads 1 / (L C s^2 + R C s + 1)."""
    multiplier = sympy.S.One
    for coefficient in (*top.all_coeffs(), *bottom.all_coeffs()):
        multiplier = sympy.lcm(multiplier, sympy.fraction(sympy.together(coefficient))[1])
    # Only symbols are cleared: numeric models keep their own scaling (s^2 + s/2 + 4).
    multiplier = multiplier.as_coeff_Mul()[1]
    if multiplier == 1:
        return top, bottom

    def scaled(poly: sympy.Poly) -> sympy.Poly:
        return sympy.Poly([sympy.cancel(c * multiplier) for c in poly.all_coeffs()], s)

    return scaled(top), scaled(bottom)
