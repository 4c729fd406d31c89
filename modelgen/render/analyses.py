"""Reports beyond the lecture as sections and JSON: units, linearization, transfer functions
(the equilibria: modelgen.render.equilibria). Expressions print in display form for text and in
syntax form for JSON."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

import sympy

from modelgen.analysis.analogy.analogue import Analogy
from modelgen.analysis.eigen_poles import EigenPoles
from modelgen.analysis.linearize import Linearization, linear_odes
from modelgen.analysis.model import Model
from modelgen.analysis.terms import Term, join_terms
from modelgen.analysis.transfer import Transfer, s
from modelgen.analysis.units.consistency import UnitReport
from modelgen.expr.printer import SyntaxPrinter
from modelgen.render.document import Lines, Section, Table
from modelgen.render.equations import matrix_block


def _printer(model: Model, display: bool) -> SyntaxPrinter:
    return SyntaxPrinter(model.order_names, display=display)


def units_sections(model: Model, report: UnitReport) -> list[Section]:
    declared = ", ".join(f"{d.name} [{d.unit}]" for d in report.declared) or "(none)"
    rows = []
    for check in report.equations:
        if check.conflicts:
            verdict = check.conflicts[0]
        elif check.offending:
            term, dimension = check.offending[0]
            verdict = (
                f"INCONSISTENT: {term} is {dimension}, but {check.reference} is {check.dimension}"
            )
        elif check.dimension is None:
            verdict = "not checked (no units)"
        else:
            verdict = (
                f"every term {check.dimension}"
                if not check.unchecked
                else (f"{check.dimension}; not checked: {', '.join(check.unchecked)}")
            )
        rows.append((check.text, verdict))
    lines = [f"declared: {declared}"]
    blocks: list[Lines | Table] = [
        Lines(tuple(lines)),
        Table(("equation", "dimension"), tuple(rows)),
    ]
    extra = [f"value: {problem}" for problem in report.problems]
    if report.missing:
        extra.append(f"no unit declared for: {', '.join(report.missing)}")
    for name, dimension in report.inferred:
        extra.append(f"  {name} would need {dimension} for its equation to be consistent")
    extra.append(report.verdict())
    blocks.append(Lines(tuple(extra)))
    return [Section("Units (Lecture 2, §10: check units)", tuple(blocks))]


def units_json(report: UnitReport) -> dict[str, Any]:
    return {
        "consistent": report.consistent,
        "verdict": report.verdict(),
        "declared": [
            {"name": d.name, "unit": d.unit, "dimension": d.dimension.base_text()}
            for d in report.declared
        ],
        "equations": [
            {
                "equation": c.text,
                "dimension": c.dimension.base_text() if c.dimension else None,
                "offending": [{"term": t, "dimension": d.base_text()} for t, d in c.offending],
                "unchecked": list(c.unchecked),
                "conflicts": list(c.conflicts),
            }
            for c in report.equations
        ],
        "missing": list(report.missing),
        "problems": list(report.problems),
    }


def _point_text(model: Model, linear: Linearization, show: SyntaxPrinter) -> str:
    return ", ".join(f"{show.doprint(k)} = {show.doprint(v)}" for k, v in linear.point)


def _matrix_lines(linear: Linearization, show: SyntaxPrinter) -> list[str]:
    lines: list[str] = []
    for name, matrix in linear.matrices.items():
        if matrix.rows and matrix.cols:
            lines.extend(
                matrix_block(
                    name,
                    [
                        [show.doprint(matrix[i, j]) for j in range(matrix.cols)]
                        for i in range(matrix.rows)
                    ],
                )
            )
    return lines


def linearization_sections(model: Model, linear: Linearization) -> list[Section]:
    show = _printer(model, True)
    form = model.state_space
    head = [f"operating point: {_point_text(model, linear, show)}"]
    if linear.defaulted:
        head.append(
            f"(not given, taken as 0: {', '.join(show.doprint(d) for d in linear.defaulted)})"
        )
    head.extend(linear.notes)
    blocks: list[Lines | Table] = [Lines(tuple(head))]
    if not form.states:  # a static model: the outputs' slopes alone
        law = "δy = D δu" + (" + F δd" if form.disturbances else "")
        blocks.append(Lines((f"static model (no state): {law} about the point",)))
        blocks.append(Lines(tuple(_matrix_lines(linear, show)), math=True))
        return [Section("Linearization", tuple(blocks))]
    if linear.equilibrium:
        blocks.append(
            Lines(
                (
                    "an equilibrium: f(x0, u0) = 0",
                    "linearized equations, in deviations from the point:",
                )
            )
        )
        odes = linear_odes(model, linear)
        blocks.append(
            Lines(
                tuple(f"{join_terms(o.lhs, show)} = {join_terms(o.rhs, show)}" for o in odes),
                math=True,
            )
        )
    else:
        values = ", ".join(show.doprint(v) for v in linear.f0)
        blocks.append(
            Lines(
                (
                    (
                        f"not an equilibrium: f(x0, u0) = [{values}]; the linear model "
                        "holds near this instant only: x' = f(x0, u0) + A δx + B δu"
                        " + E δd"
                    ),
                )
            )
        )
    names = ", ".join(
        f"{show.doprint(st.symbol)} = {show.doprint(st.meaning)}" for st in form.states
    )
    blocks.append(
        Lines(
            (
                (
                    f"δx' = A δx + B δu + E δd, δy = C δx + D δu + F δd   with {names} "
                    "measured from the point"
                ),
            )
        )
    )
    blocks.append(Lines(tuple(_matrix_lines(linear, show)), math=True))
    return [Section("Linearization", tuple(blocks))]


def linearization_json(model: Model, linear: Linearization) -> dict[str, Any]:
    show = _printer(model, False)
    return {
        "point": {show.doprint(k): show.doprint(v) for k, v in linear.point},
        "defaulted": [show.doprint(d) for d in linear.defaulted],
        "equilibrium": linear.equilibrium,
        "f0": [show.doprint(v) for v in linear.f0],
        "matrices": {
            name: [[show.doprint(m[i, j]) for j in range(m.cols)] for i in range(m.rows)]
            for name, m in linear.matrices.items()
        },
        "notes": list(linear.notes),
    }


def poly_text(poly: sympy.Poly, show: SyntaxPrinter) -> str:
    """m s^2 + b s + k: descending powers of s, coefficients as a textbook writes them."""
    terms = [Term(c, s**k) for (k,), c in poly.terms() if c != 0]
    return join_terms(terms, show)


def ratio_text(transfer: Transfer, show: SyntaxPrinter, static: bool = False) -> str:
    """G(s) as numerator/(denominator); a static model's G is its gain, written as one
    expression (-R2/R1)."""
    if static:
        return show.doprint(sympy.cancel(transfer.expr))
    top, bottom = poly_text(transfer.numerator, show), poly_text(transfer.denominator, show)
    if transfer.denominator.degree() == 0 and transfer.denominator.LC() == 1:
        return top
    # A sum needs its parentheses, also when it is one coefficient of s^0: (k + alpha)/(...).
    if len(transfer.numerator.terms()) > 1 or transfer.numerator.as_expr().is_Add:
        top = f"({top})"
    return f"{top}/({bottom})"


def _simple(expr: sympy.Expr) -> bool:
    return all(
        f.is_Symbol or f.is_Function or (f.is_Pow and f.exp.is_positive)
        for f in sympy.Mul.make_args(expr)
    )


def second_order_text(transfer: Transfer, show: SyntaxPrinter) -> tuple[str, str] | None:
    """('sqrt(k/m)', 'b/(2*sqrt(k*m))'): ωn = sqrt(a0/a2), ζ = a1/(2 sqrt(a0 a2))."""
    found = transfer.second_order
    if found is None:
        return None
    a2, a1, a0 = found
    if all(c.is_number for c in found):
        wn, zeta = transfer.natural_frequency, transfer.damping_ratio
        assert wn is not None and zeta is not None
        return (
            show.doprint(wn) if wn.is_Rational else f"{float(wn):.6g}",
            show.doprint(zeta) if zeta.is_Rational else f"{float(zeta):.6g}",
        )
    times = show.times
    top, bottom = sympy.fraction(sympy.cancel(a0 / a2))
    # sqrt(k/m), and 1/sqrt(R1 R2 C1 C2) rather than sqrt(1/(R1 R2 C1 C2)).
    ratio = show.doprint(top / bottom)
    root = f"1/sqrt({show.doprint(bottom)})" if top == 1 else f"sqrt({ratio})"
    product = (
        f"{show.doprint(a0)}{times}{show.doprint(a2)}"
        if _simple(a0) and _simple(a2) and a0 != 1 and a2 != 1
        else show.doprint(sympy.cancel(a0 * a2))
    )
    wn, zeta = transfer.natural_frequency, transfer.damping_ratio
    assert wn is not None and zeta is not None
    # Parameters are positive, so sympy's sqrt(a0/a2) and a1/(2 sqrt(a0 a2)) have cancelled
    # what they can (b = 2 sqrt(k m) gives ζ = 1); a root left is printed the textbook way.
    natural = show.doprint(wn) if not _has_root(wn) else root
    if a1 == 0 or not _has_root(zeta):
        return natural, show.doprint(zeta)
    damping = show.doprint(a1)
    if a1.is_Add:
        damping = f"({damping})"
    return natural, f"{damping}/(2{times}sqrt({product}))"


def _has_root(expr: sympy.Expr) -> bool:
    return any(p.exp.is_Rational and p.exp.q != 1 for p in expr.atoms(sympy.Pow))


def _roots_text(
    found: tuple[tuple[sympy.Expr, ...], tuple[sympy.Poly, ...]],
    show: SyntaxPrinter,
    eigen: EigenPoles | None = None,
) -> str:
    roots, rest = found
    digits = eigen.digits if eigen is not None else 6
    parts = [root_text(r, show, digits) for r in roots]
    parts += [f"the roots of {poly_text(p, show)}" for p in rest]
    text = ", ".join(parts) or "none"
    return f"{text} ({eigen.words()})" if eigen is not None else text


def root_text(root: sympy.Expr, show: SyntaxPrinter, digits: int = 6) -> str:
    """A numeric root as a decimal (complex ones as a ± bj); a symbolic one as it stands."""
    if not root.is_number or root.is_Rational:
        return show.doprint(root)
    # Enough working precision for the cancellation in an exact root's formula: at m = 1e-300,
    # (-1 + sqrt(1 - 8 m))/(2 m) is -2, but complex() at 53 bits gives 5e176.
    value = complex(sympy.N(root, 15, maxn=5000))
    if value.imag == 0:
        return f"{value.real:.{digits}g}"
    sign = "+" if value.imag > 0 else "-"
    return f"{value.real:.{digits}g} {sign} {abs(value.imag):.{digits}g}j"


def _signal_name(symbol: sympy.Symbol, show: SyntaxPrinter) -> str:
    """Y(s), U(s) for one-letter ASCII names, as the textbook writes them; θ(s) otherwise."""
    name = show.doprint(symbol)
    return f"{name.upper() if len(name) == 1 and name.isascii() else name}(s)"


def transfer_sections(model: Model, transfers: Sequence[Transfer]) -> list[Section]:
    show = _printer(model, True)
    static = model.classification.static
    lines: list[str] = []
    for transfer in transfers:
        if lines:
            lines.append("")
        output, signal = sympy.Symbol(transfer.output), transfer.signal
        lines.append(
            f"{_signal_name(output, show)}/{_signal_name(signal, show)} = "
            f"{ratio_text(transfer, show, static)}   ({transfer.role} {show.doprint(signal)} "
            f"to output {show.doprint(output)}"
            + ("; a static gain: no poles, so the output follows at once)" if static else ")")
        )
        lines.append(f"  poles: {_roots_text(transfer.factored_poles, show, transfer.eigen)}")
        lines.append(f"  zeros: {_roots_text(transfer.factored_zeros, show)}")
        gain = transfer.dc_gain
        lines.append(
            f"  DC gain G(0): {show.doprint(gain) if gain is not None else 'infinite (a pole at s = 0)'}"
        )
        second = second_order_text(transfer, show)
        if second:
            lines.append(f"  second order: ωn = {second[0]}, ζ = {second[1]}")
    if model.state_space.constant is not None:
        lines.append("")
        lines.append(
            "the constant forcing (a weight) is left out: G(s) relates deviations from "
            "the equilibrium"
        )
    return [Section("Transfer functions (zero initial conditions)", (Lines(tuple(lines)),))]


def transfer_json(model: Model, transfers: Sequence[Transfer]) -> list[dict[str, Any]]:
    show = _printer(model, False)

    def roots(
        found: tuple[tuple[sympy.Expr, ...], tuple[sympy.Poly, ...]],
        eigen: EigenPoles | None = None,
    ) -> dict[str, Any]:
        digits = eigen.digits if eigen is not None else 6
        return {
            "roots": [root_text(r, show, digits) for r in found[0]],
            "unsolved_factors": [poly_text(p, show) for p in found[1]],
            **({"precision": eigen.words()} if eigen is not None else {}),
        }

    result = []
    for transfer in transfers:
        second = second_order_text(transfer, show)
        gain = transfer.dc_gain
        result.append(
            {
                "output": transfer.output,
                "from": transfer.signal.name,
                "role": transfer.role,
                "numerator": poly_text(transfer.numerator, show),
                "denominator": poly_text(transfer.denominator, show),
                "G": ratio_text(transfer, show, model.classification.static),
                "poles": roots(transfer.factored_poles, transfer.eigen),
                "zeros": roots(transfer.factored_zeros),
                "dc_gain": show.doprint(gain) if gain is not None else None,
                "wn": second[0] if second else None,
                "zeta": second[1] if second else None,
            }
        )
    return result


def table_text() -> str:
    """Table 3 in five domains, aligned in columns, with its notes."""
    from modelgen.analysis.analogy.printed import TABLE_NOTES, table_rows

    rows = table_rows()
    widths = [max(len(row[i]) for row in rows) for i in range(len(rows[0]))]
    lines = ["Table 3 (Lecture 2), grown to five domains", ""]
    for index, row in enumerate(rows):
        lines.append("  ".join(c.ljust(w) for c, w in zip(row, widths)).rstrip())
        if index == 0:
            lines.append("  ".join("-" * w for w in widths))
    lines += ["", *(f"- {note}" for note in TABLE_NOTES)]
    return "".join(line + "\n" for line in lines)


def analogy_words(analogy: Analogy) -> str:
    """Which analogy maps the two, in words: "force-voltage analogy", or between networks
    "effort-effort analogy: temperature -> voltage, heat flow -> current, heat -> charge"."""
    if analogy.analogy == "force-voltage":
        return "force-voltage analogy"
    from modelgen.analysis.analogy.network import network_words

    return f"effort-effort analogy: {network_words(analogy.source, analogy.target)}"


def structure_lines(
    source: Model, analogue: Model, analogy: Analogy, same: bool, path: str
) -> list[str]:
    """What the analogue is, its equations beside the source's, and the verdict."""
    lines = [f"wrote {path}: the {analogy.target} analogue of {source.spec.name}"]
    if analogy.compared is not None and analogy.analogy == "force-voltage":
        lines.append(
            f"  (Table 3 maps loop charges: {source.spec.name} is compared in charge variables)"
            if analogy.compared.spec.name == source.spec.name
            else f"  (Table 3 maps loop charges: {source.spec.name} is compared as its "
            f"electrical analogue {analogy.compared.spec.name}, in charge variables)"
        )
    elif analogy.compared is not None:
        lines.append(
            f"  (the {analogy.target} network has no charge variables: {source.spec.name} is "
            "compared in element variables)"
        )
    for model in (analogy.compared or source, analogue):
        show = _printer(model, True)
        for ode in model.odes:
            lines.append(
                f"  {model.spec.name}: {join_terms(ode.lhs, show)} = {join_terms(ode.rhs, show)}"
            )
    show = _printer(analogue, True)
    pairs = ", ".join(
        f"{old} -> {show.doprint(new)}"
        for old, new in (
            (p.name, analogy.symbols[p.symbol])
            for p in source.spec.parameters
            if p.symbol in analogy.symbols and p.name in analogy.names
        )
    )
    lines.append(
        f"same structure (Lecture 2, Table 3, {analogy_words(analogy)}): {pairs}"
        if same
        else "the structure differs: please report this with the spec"
    )
    return lines
