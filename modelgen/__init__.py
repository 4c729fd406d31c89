"""modelgen: from a YAML spec of a lumped physical system to its governing equations.

The API is imported lazily so that ``modelgen --help`` never pays for importing sympy::

    import modelgen
    model = modelgen.build("models/mass_spring_damper.yaml")
    model.odes, model.classification, model.state_space
"""

from __future__ import annotations

from typing import Any

__version__ = "0.1.0"
__all__ = ["__version__", "analyse", "build", "derive", "load_spec", "model_of"]

_LAZY = {
    "build": "api",
    "model_of": "api",
    "load_spec": "spec.load",
    "derive": "laws",
    "analyse": "analysis.model",
}


def __getattr__(name: str) -> Any:
    if name in _LAZY:
        import importlib

        module = importlib.import_module(f".{_LAZY[name]}", __name__)
        return getattr(module, name)
    raise AttributeError(f"module 'modelgen' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
