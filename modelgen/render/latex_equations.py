"""The equations of ``modelgen latex``: the governing ODEs (align), the state vector and state
equations, and the matrices (bmatrix) of an LTI model, as a fragment for a document that loads
amsmath. ``render.latex_document`` puts the same blocks in the ``--standalone`` write-up."""

from __future__ import annotations

from modelgen.analysis.model import Model
from modelgen.analysis.statespace import Matrix
from modelgen.render.equations import static_quantities
from modelgen.render.latex_printer import LatexModel
from modelgen.render.text import DENSE_LIMIT

_MULTIPLIES = {"A": "x", "B": "u", "E": "d", "C": "x", "D": "u", "F": "d"}


def align(rows: list[tuple[str, str]], numbered: bool = True) -> str:
    env = "align" if numbered else "align*"
    body = " \\\\\n".join(f"  {lhs} &= {rhs}" for lhs, rhs in rows)
    return f"\\begin{{{env}}}\n{body}\n\\end{{{env}}}\n"


def ode_block(model: Model, show: LatexModel) -> str:
    if model.classification.static:  # no ODE: the outputs' algebraic equations
        pairs = zip(static_quantities(model), model.state_space.h)
        return align([(show.expr(quantity), show.ordered(h)) for quantity, h in pairs])
    return align([show.ode(ode) for ode in model.odes])


def state_vector_block(model: Model, show: LatexModel) -> str:
    """x = [x1; x2] = [q; q'] as columns (Lecture 2, Eq. 12); a long state as one row each."""
    states = model.state_space.states
    if not states:
        return "% No state: the model is static (order 0), with no state equation\n"
    if len(states) > DENSE_LIMIT:
        return align([(show.symbol(s.name), show.expr(s.meaning)) for s in states], False)
    names = show.column([show.symbol(s.name) for s in states])
    meanings = show.column([show.expr(s.meaning) for s in states])
    return f"\\begin{{equation*}}\n  \\mathbf{{x}} = {names} = {meanings}\n\\end{{equation*}}\n"


def state_block(model: Model, show: LatexModel) -> str:
    return align(show.state_equations() + show.output_equations())


def _vector(letter: str, count: int) -> str:
    return letter if count <= 1 else rf"\mathbf{{{letter}}}"


def matrices_block(model: Model, show: LatexModel) -> str:
    """x' = A x + B u + E d (+ K), y = C x + D u + F d, then the matrices as bmatrix."""
    form = model.state_space
    matrices = form.matrices
    if matrices is None:
        return ""
    vector = {
        "x": r"\mathbf{x}",
        "u": _vector("u", len(form.inputs)),
        "d": _vector("d", len(form.disturbances)),
    }
    laws: list[tuple[str, str]] = []
    rows: list[str] = []
    for target, names in ((r"\dot{\mathbf{x}}", "ABE"), (_vector("y", len(form.outputs)), "CDF")):
        present = [n for n in names if matrices[n].rows and matrices[n].cols]
        if not present:
            continue
        # Bold, as a matrix is written: a parameter C or B (the RLC's C) stays a plain C.
        terms = [rf"\mathbf{{{n}}} {vector[_MULTIPLIES[n]]}" for n in present]
        shown = [_matrix(rf"\mathbf{{{n}}}", matrices[n], show) for n in present]
        if names == "ABE" and form.constant is not None:
            terms.append("K")
            shown.append(f"K = {show.column([show.expr(k) for k in form.constant])}")
        laws.append((target, " + ".join(terms)))
        rows.append(", \\quad\n  ".join(shown))
    # What the matrices multiply: u = [v], d = [...], y = [...] (the text output says the same).
    # A lone signal named as its vector (u = [u]) goes without saying.
    named = [
        ("u", [show.expr(s) for s in form.inputs]),
        ("d", [show.expr(s) for s in form.disturbances]),
        ("y", [show.symbol(n) for n in form.outputs]),
    ]
    signals = [
        f"{_vector(letter, len(entries))} = {show.column(entries)}"
        for letter, entries in named
        if entries and entries != [letter]
    ]
    if signals:
        rows.insert(0, ", \\quad ".join(signals))
    body = " \\\\\n  ".join(rows)
    return align(laws, False) + f"\\begin{{gather*}}\n  {body}\n\\end{{gather*}}\n"


def _matrix(name: str, matrix: Matrix, show: LatexModel) -> str:
    if max(matrix.rows, matrix.cols) > DENSE_LIMIT:
        return (
            rf"{name} \ (\text{{{matrix.rows} $\times$ {matrix.cols}, "
            rf"{len(matrix.entries)} nonzero entries: see the JSON output}})"
        )
    return f"{name} = {show.bmatrix(matrix)}"


def equations_latex(model: Model) -> str:
    """The equations alone, to paste into a document that loads amsmath."""
    show = LatexModel(model)
    parts = [
        "% Governing equations\n",
        ode_block(model, show),
        "% State form: state vector, state and output equations\n",
        state_vector_block(model, show),
        state_block(model, show),
    ]
    matrices = model.state_space.matrices
    if matrices is not None:
        parts.append("% LTI form and matrices\n")
        if any(10 < m.cols <= DENSE_LIMIT for m in matrices.values()):
            # amsmath's bmatrix takes 10 columns unless told more.
            parts.append(f"\\setcounter{{MaxMatrixCols}}{{{DENSE_LIMIT}}}\n")
        parts.append(matrices_block(model, show))
    else:
        parts.append("% Not linear time-invariant: no A, B, C, D matrices\n")
    return "".join(parts)
