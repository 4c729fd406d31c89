"""LaTeX documents: the equations of ``modelgen latex`` and the ``--standalone`` write-up, whose
sections follow the lecture's workflow (model, assumptions, variables, forces, law, ODE,
classification, state form). Spec text is escaped; math comes from ``render.latex``."""

from __future__ import annotations

import re
from collections.abc import Sequence

import sympy

from modelgen.analysis.model import Model
from modelgen.render.latex_equations import (
    align,
    equations_latex,
    matrices_block,
    ode_block,
    state_block,
    state_vector_block,
)
from modelgen.render.latex_escape import escape_text
from modelgen.render.latex_printer import LatexModel, signed_sum
from modelgen.render.reasons import classification_reasons
from modelgen.render.text import DENSE_LIMIT

__all__ = ["equations_latex", "reasons_latex", "standalone_latex"]

_ROLE_TITLE = {"reference": "reference", "input": "control input", "disturbance": "disturbance"}
# The loads of a balance, and where a balance is written: forces on a body, voltages in a loop.
_LOADS = {
    "force": ("forces", "on each body"),
    "torque": ("torques", "on each body"),
    "voltage": ("voltages", "around each loop"),
    "current": ("currents", "at each node"),
    "cutset current": ("currents", "through each tree branch's cutset"),
    "loop voltage": ("voltages", "around each link's loop"),
    "inductor voltage": ("voltages", "across each inductor"),
    "cutset heat flow": ("heat flows", "through each tree branch's cutset"),
    "heat flow": ("heat flows", "at each node"),
    "cutset flow": ("flows", "through each tree branch's cutset"),
    "flow": ("flows", "at each node"),
}
# A math piece of a classification reason, with what follows it and belongs in the same
# formula: q(0), and q' = 0.
_MARK = re.compile("\ue000([0-9]+)\ue001((?:\\(0\\)| = 0\\b)?)")
PREAMBLE = r"""\documentclass[11pt]{article}
\usepackage{amsmath}
\usepackage{array}
\usepackage{longtable}
\usepackage[margin=2.5cm]{geometry}
\allowdisplaybreaks
% The default bullet is a TS1 glyph that a minimal TeX installation lacks as a Type 1 font.
\renewcommand{\labelitemi}{\ensuremath{\bullet}}
% The figure of the system is TikZ; without it the document still compiles, and says so.
\usepackage{graphicx}
\IfFileExists{tikz.sty}{\usepackage{tikz}}{}
"""
# amsmath's bmatrix takes 10 columns unless told more; the dense matrices shown have up to 12.
PREAMBLE += f"\\setcounter{{MaxMatrixCols}}{{{DENSE_LIMIT}}}\n"


def reasons_latex(model: Model, show: LatexModel) -> list[str]:
    """The classification (Lecture 2, §7), each verdict with its reason, math in $...$."""
    pieces: list[str] = []

    def mark(expr: sympy.Expr) -> str:
        pieces.append(show.expr(expr))
        return f"\ue000{len(pieces) - 1}\ue001"

    c = model.classification
    conditions, reasons = classification_reasons(c, mark, mark, str)

    def tex(text: str) -> str:
        out, last = [], 0
        for match in _MARK.finditer(text):
            out.append(escape_text(text[last : match.start()]))
            out.append(f"${pieces[int(match.group(1))]}{match.group(2)}$")
            last = match.end()
        return "".join(out) + escape_text(text[last:])

    items = [
        rf"\textbf{{Order}} {c.order}: {tex(reasons['order'])}.",
        rf"\textbf{{Initial conditions}}: {tex(', '.join(conditions)) or 'none'}.",
    ]
    items += [
        tex(reasons[key][0].upper() + reasons[key][1:]) + "."
        for key in ("linearity", "smoothness", "time")
        if key in reasons
    ]
    items.append(rf"\textbf{{Verdict}}: {escape_text(c.summary())}.")
    return items


def _section(title: str, *body: str) -> str:
    return f"\n\\section{{{title}}}\n" + "".join(body)


def _itemize(items: list[str]) -> str:
    return (
        "\\begin{itemize}\n"
        + "".join(f"  \\item {item}\n" for item in items)
        + ("\\end{itemize}\n")
    )


def _table(
    header: tuple[str, ...], widths: tuple[float, ...], rows: Sequence[tuple[str, ...]]
) -> str:
    """A longtable (it breaks across pages) of fixed-width columns, so that one pdflatex run
    lays it out (natural-width columns need a second run to line up)."""
    spec = "".join(rf">{{\raggedright\arraybackslash}}p{{{w}\linewidth}}" for w in widths)
    head = " & ".join(rf"\textbf{{{h}}}" for h in header)
    lines = "".join(" & ".join(row) + " \\\\\n" for row in rows)
    return (
        f"\\begin{{longtable}}{{{spec}}}\n{head} \\\\\n\\hline\n\\endhead\n{lines}"
        "\\end{longtable}\n"
    )


def model_section(model: Model) -> str:
    spec = model.spec
    facts = [
        (label, escape_text(value))
        for label, value in (
            ("Description", spec.description),
            ("Objective", spec.objective),
            ("Domain", spec.domain if spec.domain != "generic" else ""),
            ("Boundary includes", ", ".join(spec.includes)),
            ("Boundary excludes", ", ".join(spec.excludes)),
        )
        if value
    ]
    if not facts:  # an empty description list is a LaTeX error
        return _section("Model", "The spec gives no description.\n")
    items = "".join(f"  \\item[{label}] {value}\n" for label, value in facts)
    return _section("Model", f"\\begin{{description}}\n{items}\\end{{description}}\n")


def figure_block(model: Model) -> str:
    """The drawing of the system (``modelgen draw``) as a TikZ figure, scaled down to the
    text width when wider."""
    from modelgen.render.draw import drawing
    from modelgen.render.draw.tikz import tikz_picture

    picture = tikz_picture(drawing(model.spec))
    return (
        "\\begin{figure}[h]\n\\centering\n\\ifdefined\\tikzpicture\n"
        "\\resizebox{\\ifdim\\width>\\linewidth\\linewidth\\else\\width\\fi}{!}{%\n"
        f"{picture}}}\n"
        "\\else\n\\fbox{The figure needs TikZ: \\texttt{modelgen draw} writes it as SVG.}\n"
        "\\fi\n\\caption{The system as the spec describes it.}\n\\end{figure}\n"
    )


def assumptions_section(model: Model) -> str:
    assumptions = [escape_text(a) for a in model.spec.assumptions]
    return _section(
        "Assumptions", _itemize(assumptions) if assumptions else "The spec states no assumptions.\n"
    )


def variables_section(model: Model, show: LatexModel) -> str:
    """Lecture 2, Table 1: every quantity with its role, symbol, meaning and unit."""
    spec = model.spec
    meanings = model.derivation.meanings
    rows: list[tuple[str, ...]] = []
    for state in model.state_space.states:
        base = state.meaning.name.rstrip("'")
        order = len(state.meaning.name) - len(base)
        described = escape_text(
            next((c.description for c in spec.coordinates if c.name == base), "")
        )
        if base in meanings:
            described = (
                f"${show.symbol(meanings[base])}$, rate of "
                f"${show.symbol(meanings[base].rstrip(chr(39)))}$"
            )
        if order:
            described = (
                f"time derivative of ${show.symbol(base)}$"
                if order == 1
                else f"derivative {order} of ${show.symbol(base)}$"
            )
        meaning = f"${show.expr(state.meaning)}$" + (f" ({described})" if described else "")
        rows.append(("state", f"${show.symbol(state.name)}$", meaning, ""))
    for quantity in (*spec.references, *spec.inputs, *spec.disturbances):
        rows.append(
            (
                _ROLE_TITLE[quantity.role],
                f"${show.symbol(quantity.name)}$",
                escape_text(quantity.description),
                escape_text(quantity.unit),
            )
        )
    for output in spec.outputs:
        described = f" ({escape_text(output.description)})" if output.description else ""
        rows.append(
            (
                "output",
                f"${show.symbol(output.name)}$",
                f"${show.expr(output.expr)}$" + described,
                "",
            )
        )
    for parameter in spec.parameters:
        symbol = show.expr(parameter.symbol)
        if parameter.definition is not None:
            symbol += f" = {show.expr(parameter.definition)}"
        rows.append(
            (
                "parameter",
                f"${symbol}$",
                escape_text(parameter.description),
                escape_text(parameter.unit),
            )
        )
    return _section(
        "Variables (Lecture 2, Table 1)",
        _table(("Role", "Symbol", "Meaning", "Unit"), (0.15, 0.15, 0.42, 0.16), rows),
    )


def forces_section(model: Model, show: LatexModel) -> str:
    derivation = model.derivation
    coordinates = []
    for coordinate in model.spec.coordinates:
        text = f"${show.symbol(coordinate.name)}$: " + escape_text(
            coordinate.description or coordinate.name
        )
        if coordinate.positive:
            text += f"; positive {escape_text(coordinate.positive)}"
        if coordinate.name in derivation.conventions:
            text += f", {escape_text(derivation.conventions[coordinate.name])}"
        coordinates.append(text)
    body = ["Coordinates and sign conventions:\n", _itemize(coordinates) if coordinates else ""]
    places: dict[str, list[str]] = {}
    for kind in dict.fromkeys(b.quantity for b in derivation.balances):
        loads, where = _LOADS.get(kind, (f"{kind}s", "on each body"))
        places.setdefault(where, []).append(loads)
    title = "; ".join(f"{' and '.join(loads)} {where}" for where, loads in places.items())
    if derivation.balances:
        rows: list[tuple[str, ...]] = [
            (escape_text(b.body or b.coordinate), escape_text(f.label), f"${show.expr(f.value)}$")
            for b in derivation.balances
            for f in b.forces
        ]
        rows += [
            (escape_text(b.body or b.coordinate), "(none)", "$0$")
            for b in derivation.balances
            if not b.forces
        ]
        header: tuple[str, ...] = (
            "Body" if set(places) == {"on each body"} else "Body or loop",
            "Load",
            "Value",
        )
        widths: tuple[float, ...] = (0.22, 0.38, 0.28)
        reasons = [f.reason for b in derivation.balances for f in b.forces]
        if any(reasons):
            header, widths = (*header, "Sign"), (0.14, 0.24, 0.2, 0.34)
            rows = [
                (*row, escape_text(reason))
                for row, reason in zip(rows, [*reasons, *[""] * (len(rows) - len(reasons))])
            ]
        body += [
            "Free-body diagram: each load along the positive direction of its coordinate.\n",
            _table(header, widths, rows),
        ]
    title = title or "loads on each body"
    return _section(title[0].upper() + title[1:], *body)


def _energy_body(model: Model, show: LatexModel) -> list[str]:
    """The energy method: T, V, D and each coordinate's Lagrange equation, term by term."""
    steps = model.derivation.energy
    assert steps is not None
    found = steps.energies
    rows = [("T", show.expr(found.T)), ("V", show.expr(found.V)), ("D", show.expr(found.D))]
    for equation in steps.equations:
        q = show.symbol(equation.coordinate)
        dq = show.expr(sympy.Symbol(equation.coordinate + "'"))
        slope = sympy.expand(equation.kinetic_slope - equation.potential_slope)
        rows += [
            (
                rf"\frac{{d}}{{dt}} \frac{{\partial L}}{{\partial {dq}}}",
                show.expr(equation.momentum_rate),
            ),
            (rf"\frac{{\partial L}}{{\partial {q}}}", show.expr(slope)),
            (rf"\frac{{\partial D}}{{\partial {dq}}}", show.expr(equation.dissipation_slope)),
            (rf"Q_{{{q}}}", show.expr(equation.force)),
        ]
    return [
        "Lagrange's equations "
        r"$\frac{d}{dt}\frac{\partial L}{\partial \dot{q}} - \frac{\partial L}{\partial q}"
        r" + \frac{\partial D}{\partial \dot{q}} = Q$ with $L = T - V$, from the kinetic "
        "energy $T$, the potential energy $V$ and the dissipation function $D$:\n",
        align(rows, False),
    ]


def law_section(model: Model, show: LatexModel) -> str:
    derivation = model.derivation
    body = []
    if derivation.energy is not None:
        body += _energy_body(model, show)
    elif derivation.balances:
        rows = [
            (
                show.expr(b.inertia_term),
                signed_sum([show.expr(f.value) for f in b.forces])
                + rf" && \text{{({escape_text(b.body or b.coordinate)})}}",
            )
            for b in derivation.balances
        ]
        body += [
            f"{escape_text(derivation.law)}, summing the loads on each body:\n",
            align(rows, False),
        ]
    else:
        body.append(f"The spec gives its equations directly ({escape_text(derivation.law)}).\n")
    body += [f"\n\\noindent Note: {escape_text(note)}\n" for note in derivation.notes]
    return _section("Law applied", *body)


def state_section(model: Model, show: LatexModel) -> str:
    body = [state_vector_block(model, show), state_block(model, show)]
    if model.classification.static:
        body[0] = "The model is static (order 0): it has no state, so no state equation.\n"
    if model.state_space.matrices is not None:
        lti = (
            "The model is linear and static: $A$, $B$ and $C$ are empty (no state), and $D$ "
            "alone is the model:\n"
            if model.classification.static
            else "The model is linear time-invariant:\n"
        )
        body += [lti, matrices_block(model, show)]
    else:
        body.append(
            "The model is not linear time-invariant, so it has no $A$, $B$, $C$, $D$ matrices.\n"
        )
    return _section("State form (Lecture 2, \\ensuremath{\\S}8)", *body)


def standalone_latex(model: Model) -> str:
    """A complete amsmath document: the derivation written up, ready to compile."""
    show = LatexModel(model)
    return "".join(
        [
            PREAMBLE,
            "\n\\begin{document}\n",
            rf"\begin{{center}}{{\Large\bfseries {escape_text(model.spec.name)}}}\end{{center}}",
            "\n",
            model_section(model),
            figure_block(model),
            assumptions_section(model),
            variables_section(model, show),
            forces_section(model, show),
            law_section(model, show),
            _section("Governing equations", ode_block(model, show)),
            _section(
                "Classification (Lecture 2, \\ensuremath{\\S}7)",
                _itemize(reasons_latex(model, show)),
            ),
            state_section(model, show),
            "\n\\end{document}\n",
        ]
    )
