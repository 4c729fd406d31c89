"""The Python API: load a spec, derive its model, render it."""

from __future__ import annotations

from collections.abc import Sequence

from modelgen.analysis.model import Model, analyse
from modelgen.files import write_output
from modelgen.laws import derive
from modelgen.spec.load import load_spec
from modelgen.spec.model import Spec


def build(path: str, settings: Sequence[str] = ()) -> Model:
    """Load, derive and analyse the spec at ``path``; ``settings`` (``"b=0"``) put parameters
    to values first, for limiting cases."""
    from modelgen.analysis.substitute import apply_settings

    return analyse(apply_settings(derive(load_spec(path)), settings))


def model_of(spec: Spec) -> Model:
    return analyse(derive(spec))


def write_atomic(path: str, text: str) -> None:
    """Write ``text`` to ``path`` without destroying anything: atomically for a regular file
    (keeping its mode and its hard links), through a device, FIFO or symlink, never onto a file
    the run has read (modelgen.files.write_output)."""
    write_output(path, text)
