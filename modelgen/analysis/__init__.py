"""Pure analyses of derived equations: canonical form, classification, state form."""

from modelgen.analysis.model import Model, analyse

__all__ = ["Model", "analyse"]
