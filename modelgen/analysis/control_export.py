"""Hand a model to control-design tools: sympy.physics.control objects (symbolic) and
python-control StateSpace / TransferFunction objects (numeric, for given parameter values).

python-control is optional and imported only here, when asked for.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import sympy

from modelgen.analysis.model import Model
from modelgen.analysis.substitute import parameter_values, settings_map, unvalued
from modelgen.analysis.transfer import Transfer, s, transfer_functions
from modelgen.errors import Location, ModelgenError


def _lti_matrices(model: Model) -> tuple[sympy.Matrix, sympy.Matrix, sympy.Matrix, sympy.Matrix]:
    """A, [B E], C, [D F]: every input and disturbance is an input to a control tool."""
    form = model.state_space
    if form.matrices is None:
        raise ModelgenError(
            f"the model is not LTI ({model.classification.summary()}): linearize it first",
            Location(model.spec.file),
        )
    m = {name: matrix.dense() for name, matrix in form.matrices.items()}
    return (
        sympy.Matrix(m["A"]),
        sympy.Matrix.hstack(m["B"], m["E"]),
        sympy.Matrix(m["C"]),
        sympy.Matrix.hstack(m["D"], m["F"]),
    )


def sympy_state_space(model: Model) -> Any:
    """sympy.physics.control.StateSpace(A, [B E], C, [D F]), symbolic in the parameters."""
    from sympy.physics.control import StateSpace

    return StateSpace(*_lti_matrices(model))


def sympy_transfer_function(transfer: Transfer) -> Any:
    """sympy.physics.control.TransferFunction of one G(s), in lowest terms."""
    from sympy.physics.control import TransferFunction

    return TransferFunction(transfer.numerator.as_expr(), transfer.denominator.as_expr(), s)


def _numbers(
    model: Model, values: Mapping[str, float] | Sequence[str]
) -> dict[sympy.Basic, sympy.Expr]:
    texts = (
        [f"{k}={v!r}" for k, v in values.items()] if isinstance(values, Mapping) else list(values)
    )
    return parameter_values(model.spec, settings_map(model.spec, texts, "values"))


def _control() -> Any:
    try:
        import control
    except ImportError:
        raise ModelgenError("python-control is not installed: pip install control") from None
    return control


def _numeric(
    matrix: sympy.Matrix, numbers: dict[sympy.Basic, sympy.Expr], model: Model
) -> list[list[float]]:
    filled = matrix.subs(numbers) if numbers else matrix
    missing = unvalued(model.spec, numbers, list(matrix))
    if missing:
        raise ModelgenError(
            f"no value for {', '.join(missing)}: give every parameter a number",
            Location(model.spec.file),
        )
    return [[float(filled[i, j]) for j in range(filled.cols)] for i in range(filled.rows)]


def control_state_space(model: Model, values: Mapping[str, float] | Sequence[str] = ()) -> Any:
    """control.StateSpace(A, [B E], C, [D F]) with the parameters put to ``values``."""
    control = _control()
    numbers = _numbers(model, values)
    a, b, c, d = (_numeric(m, numbers, model) for m in _lti_matrices(model))
    form = model.state_space
    return control.ss(
        a,
        b,
        c,
        d,
        states=[st.name for st in form.states],
        inputs=[u.name for u in (*form.inputs, *form.disturbances)],
        outputs=list(form.outputs),
        name=model.spec.name,
    )


def control_transfer_function(
    model: Model,
    values: Mapping[str, float] | Sequence[str] = (),
    input_name: str | None = None,
    output_name: str | None = None,
) -> Any:
    """control.TransferFunction of G(s) from one input (default: the first) to one output."""
    control = _control()
    numbers = _numbers(model, values)
    found = transfer_functions(
        model, [input_name] if input_name else (), [output_name] if output_name else (), numbers
    )
    transfer = found[0]
    coefficients = (transfer.numerator.all_coeffs(), transfer.denominator.all_coeffs())
    missing = unvalued(model.spec, numbers, [c for part in coefficients for c in part])
    if missing or any(not c.is_number for part in coefficients for c in part):
        raise ModelgenError(
            f"no value for {', '.join(missing) or 'every parameter'}: give every "
            "parameter a number",
            Location(model.spec.file),
        )
    num, den = ([float(c) for c in part] for part in coefficients)
    return control.tf(
        num,
        den,
        inputs=[transfer.signal.name],
        outputs=[transfer.output],
        name=f"{model.spec.name}: {transfer.output}/{transfer.signal.name}",
    )
