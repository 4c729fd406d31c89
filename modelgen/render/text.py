"""The derive report as text sections, in the order of the lecture's workflow (§5, §10)."""

from __future__ import annotations

from modelgen.analysis.model import Model
from modelgen.laws.derivation import Balance
from modelgen.render.document import Lines, Section, Table
from modelgen.render.energy import energy_blocks, inversion_line
from modelgen.render.equations import ModelPrinter, matrix_block
from modelgen.render.reasons import printed_reasons

_ROLE_TITLE = {
    "reference": "reference",
    "input": "control input",
    "disturbance": "disturbance",
    "parameter": "parameter",
}
DENSE_LIMIT = 12  # matrices with more rows or columns are summarised, not printed in full


def summary_section(model: Model) -> Section:
    spec = model.spec
    lines = [f"{spec.name}: {spec.description}" if spec.description else spec.name]
    if spec.objective:
        lines.append(f"objective: {spec.objective}")
    if spec.domain != "generic":
        lines.append(f"domain: {spec.domain}")
    if spec.includes:
        lines.append(f"boundary includes: {', '.join(spec.includes)}")
    if spec.excludes:
        lines.append(f"boundary excludes: {', '.join(spec.excludes)}")
    blocks: list[Lines | Table] = [Lines(tuple(lines))]
    if spec.assumptions:
        blocks.append(Lines(("assumptions:", *(f"  - {a}" for a in spec.assumptions))))
    return Section("Model", tuple(blocks))


def roles_section(model: Model, show: ModelPrinter) -> Section:
    """Lecture 2, Table 1: every quantity with its role, symbol, meaning and unit."""
    spec = model.spec
    rows: list[tuple[str, str, str, str]] = []
    meanings = model.derivation.meanings
    for state in model.state_space.states:
        meaning = show.expr(state.meaning)
        base = state.meaning.name.rstrip("'")
        order = len(state.meaning.name) - len(base)
        described = next((c.description for c in spec.coordinates if c.name == base), "")
        if base in meanings:
            described = f"{show.symbol(meanings[base])}, rate of {meanings[base].rstrip(chr(39))}"
        if order:
            described = (
                f"time derivative of {show.symbol(base)}"
                if order == 1
                else (f"derivative {order} of {show.symbol(base)}")
            )
        rows.append(
            (
                "state",
                show.symbol(state.name),
                f"{meaning}" + (f" ({described})" if described else ""),
                "",
            )
        )
    for quantity in (*spec.references, *spec.inputs, *spec.disturbances):
        rows.append(
            (
                _ROLE_TITLE[quantity.role],
                show.symbol(quantity.name),
                quantity.description,
                quantity.unit,
            )
        )
    for output in spec.outputs:
        rows.append(
            (
                "output",
                show.symbol(output.name),
                f"{show.expr(output.expr)}"
                + (f" ({output.description})" if output.description else ""),
                "",
            )
        )
    for parameter in spec.parameters:
        symbol = (
            show.expr(parameter.symbol)
            if parameter.definition is None
            else (f"{show.expr(parameter.symbol)} = {show.expr(parameter.definition)}")
        )
        rows.append(("parameter", symbol, parameter.description, parameter.unit))
    return Section(
        "Quantities (Lecture 2, Table 1)",
        (Table(("role", "symbol", "meaning", "unit"), tuple(rows)),),
    )


# What Step 2 lists for each kind of balance: title, and the columns (place, item, value).
_DIAGRAMS = {
    "voltage": (
        "Step 2. Element voltages around each loop (drops along the loop's direction)",
        ("loop", "element", "voltage"),
    ),
    "current": ("Step 2. Element currents leaving each node", ("node", "element", "current")),
    "cutset current": (
        "Step 2. Link currents through each tree branch's cutset (into the capacitor, resistor)",
        ("cutset", "element", "current"),
    ),
    "loop voltage": (
        "Step 2. Tree voltages around each link's loop (across the inductor)",
        ("loop", "element", "voltage"),
    ),
    "inductor voltage": (
        "Step 2. Node voltages across each inductor",
        ("inductor", "node", "voltage"),
    ),
    "cutset heat flow": (
        "Step 2. Link heat flows through each tree branch's cutset (into the capacitance)",
        ("cutset", "element", "heat flow"),
    ),
    "heat flow": ("Step 2. Heat flows leaving each node", ("node", "element", "heat flow")),
    "cutset flow": (
        "Step 2. Link flows through each tree branch's cutset (into the tank)",
        ("cutset", "element", "flow"),
    ),
    "flow": ("Step 2. Flows leaving each node", ("node", "element", "flow")),
}
_LOADS: dict[tuple[str, ...], str] = {("force",): "forces", ("torque",): "torques"}


def _diagram_blocks(balances: tuple[Balance, ...], show: ModelPrinter) -> list[Lines | Table]:
    """Step 2, one table per kind of balance: free bodies, loops, nodes."""
    blocks: list[Lines | Table] = []
    kinds = [b.quantity if b.quantity in _DIAGRAMS else "mechanical" for b in balances]
    for kind in dict.fromkeys(kinds):  # in the order the balances come
        chosen = [b for b, k in zip(balances, kinds) if k == kind]
        header: tuple[str, ...]
        if kind in _DIAGRAMS:
            title, header = _DIAGRAMS[kind]
        else:
            loads = _LOADS.get(tuple(sorted({b.quantity for b in chosen})), "forces and torques")
            title = f"Step 2. Free-body diagram: {loads} along each positive direction"
            header = ("body", "load", "value")
        reasons = any(force.reason for balance in chosen for force in balance.forces)
        if reasons:
            header = (*header, "sign")
        rows: list[tuple[str, ...]] = []
        for balance in chosen:
            place = balance.body or balance.coordinate
            for force in balance.forces:
                row = (place, force.label, show.expr(force.value))
                rows.append((*row, force.reason) if reasons else row)
            if not balance.forces:
                rows.append(
                    (place, "(nothing acts)", "0", "")
                    if reasons
                    else (place, "(nothing acts)", "0")
                )
        blocks.extend([Lines((title,)), Table(header, tuple(rows))])
    return blocks


def steps_section(model: Model, show: ModelPrinter) -> Section:
    derivation = model.derivation
    spec = model.spec
    blocks: list[Lines | Table] = []
    coordinate_lines = []
    for coordinate in spec.coordinates:
        text = f"{show.symbol(coordinate.name)}: {coordinate.description or coordinate.name}"
        if coordinate.positive:
            text += f"; positive {coordinate.positive}"
        if coordinate.name in derivation.conventions:
            text += f", {derivation.conventions[coordinate.name]}"
        coordinate_lines.append(text)
    if not coordinate_lines and model.classification.static:
        coordinate_lines.append("none: no energy store, so no coordinate (a static model)")
    blocks.append(
        Lines(
            (
                "Step 1. Coordinates and sign conventions:",
                *(f"  {line}" for line in coordinate_lines),
            )
        )
    )
    if derivation.energy is not None:
        blocks.extend(energy_blocks(derivation.energy, show.expr, show.symbol))
    elif derivation.balances:
        blocks.extend(_diagram_blocks(derivation.balances, show))
        law_lines = [f"Step 3. Apply {derivation.law}:"]
        for balance in derivation.balances:
            total = " + ".join(show.expr(f.value) for f in balance.forces) or "0"
            total = total.replace("+ -", "- ")
            law_lines.append(f"  {balance.law}")
            if balance.quantity in _DIAGRAMS and balance.inertia_term == 0:
                law_lines.append(f"    {total} = 0")  # Kirchhoff: the sum is zero
            else:
                law_lines.append(f"    {show.expr(balance.inertia_term)} = {total}")
        blocks.append(Lines(tuple(law_lines)))
    else:
        blocks.append(Lines((f"The spec gives its equations directly ({derivation.law}).",)))
    for note in derivation.notes:
        blocks.append(Lines((f"Note: {note}",)))
    return Section("Derivation", tuple(blocks))


def equations_section(model: Model, show: ModelPrinter) -> Section:
    if model.classification.static:
        head = Lines(
            (
                "no differential equation: the model is static (order 0); its outputs are algebraic "
                "in the inputs:",
            )
        )
        return Section(
            "Governing equations", (head, Lines(tuple(show.static_equations()), math=True))
        )
    lines = []
    for ode in model.odes:
        lhs, rhs = show.ode(ode)
        lines.append(f"{lhs} = {rhs}")
    return Section("Governing equations", (Lines(tuple(lines), math=True),))


def classification_section(model: Model) -> Section:
    c = model.classification
    conditions, reasons = printed_reasons(c, model.order_names, display=True)
    lines = [
        f"order: {c.order} ({reasons['order']})",
        f"initial conditions: {', '.join(conditions) or 'none'}",
        reasons["linearity"],
    ]
    if "smoothness" in reasons:
        lines.append(reasons["smoothness"])
    lines.append(reasons["time"])
    lines.append(f"verdict: {c.summary()}")
    return Section("Classification (Lecture 2, §7)", (Lines(tuple(lines)),))


def state_section(model: Model, show: ModelPrinter) -> Section:
    form = model.state_space
    state_vector = ", ".join(show.expr(s.meaning) for s in form.states)
    names = ", ".join(show.symbol(s.name) for s in form.states)
    blocks: list[Lines | Table] = [
        Lines(
            (
                f"x = [{names}] = [{state_vector}]",
                *(f"{show.symbol(s.name)} = {show.expr(s.meaning)}" for s in form.states),
            )
            if form.states
            else ("x = [] (no state: the model is static, so there is no state equation)",)
        ),
        Lines(tuple(show.state_equations()), math=True),
    ]
    if form.inversion is not None:
        blocks.insert(1, Lines((inversion_line(form.inversion, show.expr),)))
    if form.outputs:
        blocks.append(Lines(tuple(show.output_equations()), math=True))
    if form.matrices is not None:
        vectors = [f"u = [{', '.join(show.expr(s) for s in form.inputs)}]"]
        if form.disturbances:
            vectors.append(f"d = [{', '.join(show.expr(s) for s in form.disturbances)}]")
        if form.outputs:
            vectors.append(f"y = [{', '.join(show.symbol(n) for n in form.outputs)}]")
        state_law = "x' = A x + B u + E d" if form.disturbances else "x' = A x + B u"
        output_law = ", y = C x + D u" + (" + F d" if form.disturbances else "")
        if not form.states:
            state_law, output_law = "", "y = D u" + (" + F d" if form.disturbances else "")
        blocks.append(
            Lines(
                (
                    f"LTI: {state_law}{output_law if form.outputs else ''}   with "
                    + "; ".join(vectors),
                )
            )
        )
        matrix_lines: list[str] = []
        if not form.states:
            empty = "A, B, E and C" if form.disturbances else "A, B and C"
            matrix_lines.append(f"{empty} are empty (no state); D alone is the model")
        # A parameter named B or C (cruise control's B, the RLC's C) must not read as a matrix.
        clash = bool(set(form.matrices) & set(model.spec.namespace.names()))
        for letter, matrix in form.matrices.items():
            name = f"matrix {letter}" if clash else letter
            if matrix.rows == 0 or matrix.cols == 0:
                continue
            if max(matrix.rows, matrix.cols) > DENSE_LIMIT:
                matrix_lines.append(
                    f"{name}: {matrix.rows}x{matrix.cols}, "
                    f"{len(matrix.entries)} nonzero entries (see --format json)"
                )
            else:
                matrix_lines.extend(matrix_block(name, show.matrix_rows(matrix)))
        blocks.append(Lines(tuple(matrix_lines), math=True))
        if form.constant is not None:
            blocks.append(
                Lines(
                    (
                        "constant forcing K (x' = A x + B u + E d + K): "
                        + ", ".join(show.expr(k) for k in form.constant),
                    )
                )
            )
    else:
        blocks.append(Lines(("no A, B, C, D: the model is not linear time-invariant",)))
    return Section("State form (Lecture 2, §8)", tuple(blocks))


def derive_sections(model: Model, display: bool = True) -> list[Section]:
    show = ModelPrinter(model, display)
    return [
        summary_section(model),
        roles_section(model, show),
        steps_section(model, show),
        equations_section(model, show),
        classification_section(model),
        state_section(model, show),
    ]


def classify_sections(model: Model, display: bool = True) -> list[Section]:
    show = ModelPrinter(model, display)
    return [equations_section(model, show), classification_section(model)]


def state_sections(model: Model, display: bool = True) -> list[Section]:
    show = ModelPrinter(model, display)
    return [equations_section(model, show), state_section(model, show)]
