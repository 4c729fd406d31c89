"""The bundled models and docs, found as package data through ``importlib.resources``.

An installed wheel carries them inside the package (``modelgen/models/``, ``modelgen/docs/``,
copied there at build time by ``setup.py`` from the repository's ``models/`` and ``docs/``,
which stay the one source of truth); a checkout or an editable install reads the repository's
folders beside the package. Standard library only: shell completion and ``--help`` use it.
"""

from __future__ import annotations

import os
from importlib import resources

SUFFIX = ".yaml"


def _folder(name: str) -> str | None:
    """The bundled folder ``name`` as a path: package data first, then the checkout's."""
    packaged = resources.files("modelgen") / name
    # A wheel installs to a folder on disk, where the Traversable is a Path; in a zip import
    # (not how pip installs) it is not a folder of files, and the checkout's is looked for.
    if packaged.is_dir() and os.path.isdir(str(packaged)):
        return str(packaged)
    checkout = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), name)
    return checkout if os.path.isdir(checkout) else None


def models_dir() -> str | None:
    """The folder of bundled models, or None when this installation has none."""
    return _folder("models")


def docs_dir() -> str | None:
    """The folder of the docs (spec.md, cli.md, json.md, tutorial.md), or None."""
    return _folder("docs")


def model_names() -> list[str]:
    """The names of the bundled models (``pendulum``), sorted."""
    folder = models_dir()
    if folder is None:
        return []
    return sorted(
        file[: -len(SUFFIX)]
        for file in os.listdir(folder)
        if file.endswith(SUFFIX) and os.path.isfile(os.path.join(folder, file))
    )


def model_path(name: str) -> str | None:
    """The file of the bundled model ``name`` (``pendulum`` or ``pendulum.yaml``), or None."""
    folder = models_dir()
    stem = name[: -len(SUFFIX)] if name.endswith(SUFFIX) else name
    if folder is None or not stem or os.sep in stem or "/" in stem or stem.startswith("."):
        return None
    path = os.path.join(folder, stem + SUFFIX)
    return path if os.path.isfile(path) else None
