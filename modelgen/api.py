"""The Python API: load a spec, derive its model, render it."""

from __future__ import annotations

from collections.abc import Sequence
from typing import TYPE_CHECKING

from modelgen.analysis.model import Model, analyse
from modelgen.laws import derive
from modelgen.spec.load import load_spec
from modelgen.spec.model import Spec

if TYPE_CHECKING:
    from modelgen.check.checker import Checker


def build(path: str, settings: Sequence[str] = (), source: str = "settings") -> Model:
    """Load, derive and analyse the spec at ``path``; ``settings`` (``"b=0"``) put parameters
    to values first, for limiting cases (``source`` names them in errors: the CLI's flag)."""
    from modelgen.analysis.substitute import apply_settings, settings_map

    derivation = derive(load_spec(path))
    mapping = settings_map(derivation.spec, settings, source) if settings else {}
    return analyse(apply_settings(derivation, mapping))


def model_of(spec: Spec) -> Model:
    return analyse(derive(spec))


def checker_for(path: str, time_limit: float | None, numbers: str | None = None) -> Checker:
    """A checker of students' answers against the model of the spec at ``path``, with at most
    ``time_limit`` seconds per answer (None: no limit); ``numbers="symbols"``: a parameter's
    value written for it is wrong (None: as the spec's check: {numbers: ...} says)."""
    from modelgen.check.checker import Checker

    return Checker(build(path), time_limit, numbers=numbers)
