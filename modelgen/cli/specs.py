"""Where a SPEC argument points: a file path wins, else a bundled model's name
(``modelgen derive pendulum``); and the shell completion of specs (files and bundled names).

Standard library only (no sympy): completion runs on every <TAB>.
"""

from __future__ import annotations

import os

from modelgen import bundled

SPEC_SUFFIXES = (".yaml", ".yml")


def looks_like_path(value: str) -> bool:
    """A value written as a path (a folder part or a spec suffix) is never read as a name."""
    return "/" in value or os.sep in value or value.endswith(SPEC_SUFFIXES)


def resolve(value: str) -> str:
    """The file ``value`` names: itself when it exists or is written as a path (the loader
    reports a missing one), else the bundled model of that name. Raises LookupError with the
    whole message when it is neither."""
    if os.path.exists(value) or looks_like_path(value):
        return value
    path = bundled.model_path(value)
    if path is not None:
        return path
    raise LookupError(unknown_spec(value))


def unknown_spec(value: str) -> str:
    from modelgen.errors import did_you_mean

    names = bundled.model_names()
    files = [value + suffix for suffix in SPEC_SUFFIXES if os.path.isfile(value + suffix)]
    hint = f"; did you mean the file '{files[0]}'?" if files else did_you_mean(value, names)
    listing = f" (bundled: {', '.join(names)})" if names else ""
    from modelgen.files import shown

    return f"{shown(value, 40)}: error: no such file, nor a bundled model{hint}{listing}"


def complete(incomplete: str) -> list[str]:
    """Spec files and folders under the path typed so far, then the bundled names it starts."""
    folder, stem = os.path.split(incomplete)
    try:
        entries = sorted(os.listdir(folder or "."))
    except OSError:
        entries = []
    found = []
    for entry in entries:
        if not entry.startswith(stem) or (entry.startswith(".") and not stem.startswith(".")):
            continue
        path = os.path.join(folder, entry)
        if os.path.isdir(path):
            found.append(path + "/")
        elif entry.endswith(SPEC_SUFFIXES):
            found.append(path)
    if not folder:
        found += [name for name in bundled.model_names() if name.startswith(stem)]
    return found
