"""The analysed model: canonical ODEs, classification and state form of one derivation."""

from __future__ import annotations

from dataclasses import dataclass

from modelgen.analysis.canonical import ODE, canonical
from modelgen.analysis.classify import Classification, classify, classify_static
from modelgen.analysis.statespace import StateFormError, StateSpace, state_space
from modelgen.analysis.variables import Variables, variables_of
from modelgen.errors import Location
from modelgen.laws.derivation import Derivation
from modelgen.spec.model import Spec


@dataclass(frozen=True)
class Model:
    derivation: Derivation
    variables: Variables
    odes: tuple[ODE, ...]
    classification: Classification
    state_space: StateSpace

    @property
    def spec(self) -> Spec:
        return self.derivation.spec

    @property
    def order_names(self) -> dict[str, int]:
        return order_names(self.derivation)

    def _repr_latex_(self) -> str:
        """The ODEs and state equations, so that Jupyter shows the model as math.

        The one import against the layers (analysis below render), declared in pyproject's
        import-linter contract: Jupyter looks the hook up on the object's class, so it lives
        here and calls the renderer lazily (sympy's Basic._repr_latex_ does the same).
        """
        from modelgen.render.latex_printer import repr_latex

        return repr_latex(self)


def order_names(derivation: Derivation) -> dict[str, int]:
    """The order names are printed in: the spec's declarations, then derived unknowns."""
    order = derivation.spec.declaration_order()
    for name in derivation.unknowns:
        order.setdefault(name, len(order))
    return order


def analyse(derivation: Derivation) -> Model:
    variables = variables_of(derivation)
    spec = derivation.spec
    odes = tuple(
        canonical(residual, index, variables) for index, residual in enumerate(derivation.residuals)
    )
    classification = (
        classify(odes, variables) if odes else classify_static(derivation.outputs, variables)
    )
    try:
        taken = frozenset(spec.namespace.names()) | frozenset(derivation.unknowns)
        form = state_space(
            odes,
            variables,
            derivation.outputs,
            spec.state_names,
            taken=taken,
            lti=classification.lti,
        )
    except StateFormError as error:
        about = next((o.loc for o in spec.outputs if o.name == error.output), None)
        error.location = error.location or about or Location(spec.file)
        raise
    return Model(derivation, variables, odes, classification, form)
