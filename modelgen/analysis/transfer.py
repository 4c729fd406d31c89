"""Transfer functions G(s) = Y(s)/U(s) of an LTI model, from each input and each disturbance.

Cheap by construction: the governing ODEs are Laplace-transformed as they stand (zero initial
conditions), so that the polynomial matrix P(s) Q(s) = R(s) W(s) is only as large as the number
of unknowns (one for a single body), and G = c(s)ᵀ adj P(s) R(s) / det P(s) + e(s). This is the
same G as C (sI - A)⁻¹ B + D, without inverting sI - A. The ratio is cancelled to lowest terms
by a polynomial gcd in s; nothing is ever passed to simplify.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, replace
from typing import Literal

import sympy
from sympy.polys.rings import PolyElement, PolyRing

from modelgen.analysis.determinant import (
    TermBudgetExceeded,
    cleared_rows,
    polynomial_ring,
    sparse_det,
    to_ring,
)
from modelgen.analysis.eigen_poles import EigenPoles, eigen_poles
from modelgen.analysis.model import Model
from modelgen.analysis.numeric_roots import numeric_roots
from modelgen.analysis.terms import expand_linear
from modelgen.analysis.transfer_terms import ratio_in_lowest_terms, s
from modelgen.errors import Location, ModelgenError
from modelgen.expr import symbols
from modelgen.expr.printer import to_display
from modelgen.spec.model import Role

# The determinant is expanded sparsely (analysis/determinant.py), so size is bounded by how large
# the result is: a 5-body chain (10 states) has 683 terms in its denominator, an 8-body chain
# 43,691. Past TERM_BUDGET terms a polynomial is refused as unreadable.
MAX_SYMBOLIC_UNKNOWNS = 12
MAX_NUMERIC_UNKNOWNS = 150
TERM_BUDGET = 20_000
FACTOR_TERMS = 12  # symbolic polynomials with more terms are not factored for roots
NUMERIC_ROOT_DEGREE = 24  # numeric polynomials of higher degree are not solved for roots


class TransferError(ModelgenError):
    pass


@dataclass(frozen=True)
class Transfer:
    output: str
    signal: sympy.Symbol  # the input or disturbance
    role: Role  # "input" or "disturbance"
    numerator: sympy.Poly
    denominator: sympy.Poly
    # A long numeric denominator's roots as the eigenvalues of A, with their precision.
    eigen: EigenPoles | None = None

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
        found, rest = self.factored_poles
        return None if rest else found

    @property
    def zeros(self) -> tuple[sympy.Expr, ...] | None:
        found, rest = _roots(self.numerator)
        return None if rest else found

    @property
    def factored_poles(self) -> tuple[tuple[sympy.Expr, ...], tuple[sympy.Poly, ...]]:
        """The poles found in closed form (or numerically), and the factors left over."""
        if self.eigen is not None:
            return self.eigen.values, ()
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
        if poly.degree() > NUMERIC_ROOT_DEGREE:
            # The roots of a long polynomial are ill-conditioned in its coefficients (and
            # mpmath's search takes minutes): they are stated as the roots of the polynomial.
            return (), (poly,)
        if all(c.is_Rational for c in poly.all_coeffs()) and poly.degree() <= 2:
            return _sorted(sympy.roots(poly, multiple=True)), ()
        numeric = numeric_roots(poly, 15)
        if numeric is None:
            return (), (poly,)
        return _sorted([sympy.Float(r, 12) if r.is_real else r for r in numeric]), ()
    if poly.degree() > 2 and len(poly.terms()) > FACTOR_TERMS:
        # Symbolic factoring of a large polynomial costs minutes and rarely finds a factor a
        # student could use: its roots are stated as the roots of the polynomial.
        return (), (poly,)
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
    _refuse_undefined(model, exact, where)
    residuals = [expand_linear(r.xreplace(exact)) for r in model.derivation.residuals]
    size = len(unknowns)
    signal_names = [signal.name for signal, _ in chosen_signals]
    rows = []
    for r in residuals:
        row = _laplace_row(r, [*unknowns, *signal_names])
        rows.append(row[:size] + [-entry for entry in row[size:]])
    # Rows scaled to polynomials (L s + R + 1/(C s) -> C-scaled): x = P^-1 r is unchanged.
    rows = cleared_rows(rows)[0]
    entries = [e for row in rows for e in row]
    outputs_rows = []
    for name, expr in chosen_outputs:
        output = expand_linear(expr.xreplace(exact))
        # The output row and its direct terms (the D of each signal) cleared together.
        row = _laplace_row(output, [*unknowns, *signal_names])
        picked, scale = cleared_rows([row])
        outputs_rows.append((name, picked[0], scale[0]))
        # a static model (no unknown, so no determinant to hold them) keeps its scale's symbols
        entries.extend([*picked[0], scale[0]] if not size else picked[0])
    polys = polynomial_ring(entries, s)
    ring_rows = [{j: to_ring(e, polys) for j, e in enumerate(row) if e != 0} for row in rows]
    plant = [{j: e for j, e in row.items() if j < size} for row in ring_rows]
    determinant = _det(plant, polys, where)
    if not determinant:
        raise TransferError("the equations are singular in s: no transfer function", where)
    result = []
    for name, pick, scale in outputs_rows:
        border = {j: to_ring(e, polys) for j, e in enumerate(pick[:size]) if e != 0}
        for index, (signal, role) in enumerate(chosen_signals):
            # c adj(P) r = -det [[P, r], [c, 0]]: one determinant of the bordered matrix.
            bordered = [
                {
                    **row,
                    **({size: ring_rows[i][size + index]} if size + index in ring_rows[i] else {}),
                }
                for i, row in enumerate(plant)
            ]
            bordered.append(border)
            through = -_det(bordered, polys, where)
            # G = through / (scale det) + direct: one fraction of ring elements, no Expr.
            scaled = to_ring(scale, polys) * determinant
            numerator = through + to_ring(pick[size + index], polys) * determinant
            result.append(lowest_terms(name, signal, role, numerator, scaled, polys))
    if numeric:
        result = _with_eigen_poles(model, result, exact)
    return tuple(result)


def _with_eigen_poles(
    model: Model, transfers: list[Transfer], exact: Mapping[sympy.Basic, sympy.Expr]
) -> list[Transfer]:
    """Each numeric G whose denominator is too long to solve but keeps every state: its poles
    are the eigenvalues of A (analysis/eigen_poles.py), computed once for all of them."""
    matrices = model.state_space.matrices
    if matrices is None:
        return transfers
    states = matrices["A"].rows
    wanted = [
        t.denominator.degree() > NUMERIC_ROOT_DEGREE and t.denominator.degree() == states
        for t in transfers
    ]
    if not any(wanted):
        return transfers
    found = eigen_poles(matrices["A"], exact)
    if found is None:
        return transfers
    return [replace(t, eigen=found) if w else t for t, w in zip(transfers, wanted)]


def _det(rows: list[dict[int, PolyElement]], polys: PolyRing, where: Location) -> PolyElement:
    try:
        return sparse_det(rows, polys, TERM_BUDGET)
    except TermBudgetExceeded:
        raise TransferError(
            f"the transfer function's expanded polynomials would have more than {TERM_BUDGET} "
            "terms, too many to read; give the parameters values (--set or value: in the "
            "spec) for a numeric transfer function",
            where,
        ) from None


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


def _choose(items: list, names: Sequence[str], what: Literal["input", "output"], name_of) -> list:
    if not names:
        return items
    known = [name_of(item) for item in items]
    chosen = []
    for name in names:
        if name not in known:
            raise UnknownChoice(what, name, known)
        chosen.append(items[known.index(name)])
    return chosen


def _laplace_row(expr: sympy.Expr, names: Sequence[str]) -> list[sympy.Expr]:
    """The coefficient polynomial in s of each signal in ``names`` in a linear expression: the
    terms c_k name^(k) give sum c_k s^k (zero initial conditions). One pass over the terms,
    each looked up by its own symbols (not each term searched for every name: that was
    quadratic in the bodies)."""
    place = {name: index for index, name in enumerate(names)}
    parts: list[list[sympy.Expr]] = [[] for _ in names]
    for term in sympy.Add.make_args(expr):
        lowest: dict[int, tuple[int, sympy.Symbol]] = {}
        for symbol in term.free_symbols:
            if not isinstance(symbol, sympy.Symbol):
                continue
            base, order = symbols.split_derivative(symbol)
            index = place.get(base)
            if index is None or order >= 10 or symbol != symbols.signal(base, order):
                continue
            if index not in lowest or order < lowest[index][0]:
                lowest[index] = (order, symbol)
        for index, (order, symbol) in lowest.items():
            parts[index].append(term.xreplace({symbol: sympy.S.One}) * s**order)
    return [sympy.Add(*found) for found in parts]


def lowest_terms(
    name: str,
    signal: sympy.Symbol,
    role: Role,
    top: PolyElement,
    bottom: PolyElement,
    polys: PolyRing,
) -> Transfer:
    """The transfer function top/bottom in lowest terms (analysis/transfer_terms.py)."""
    return Transfer(name, signal, role, *ratio_in_lowest_terms(top, bottom, polys))


def _refuse_undefined(
    model: Model, exact: Mapping[sympy.Basic, sympy.Expr], where: Location
) -> None:
    """TransferError when the parameters' values make a term of an equation or an output
    divide by zero (C = 0 in q/C): that G(s) is undefined, not a polynomial to factor."""
    if not exact:
        return
    undefined = (sympy.zoo, sympy.nan, sympy.oo, -sympy.oo)
    labelled = [
        *(
            (f"the equation of {to_display(sympy.Symbol(u))}", r)
            for u, r in zip(model.derivation.unknowns, model.derivation.residuals)
        ),
        *((f"the output {name}", e) for name, e in model.derivation.outputs),
    ]
    for label, expr in labelled:
        if not expr.xreplace(exact).has(*undefined):
            continue
        for term in sympy.Add.make_args(expr):
            if term.xreplace(exact).has(*undefined):
                zeros = [
                    k for k in sorted(term.free_symbols & set(exact), key=str) if exact[k] == 0
                ]
                given = f" ({', '.join(f'{to_display(k)} = 0' for k in zeros)})" if zeros else ""
                raise TransferError(
                    f"no transfer function with these parameter values{given}: "
                    f"{to_display(term)} in {label} divides by zero; give the parameters "
                    "values that keep the model defined",
                    where,
                )
