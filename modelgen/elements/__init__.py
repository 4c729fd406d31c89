"""The elements of a spec, registered by name: importing the package registers every kind.

``base`` defines what an element is and the registry; the domain modules register their
classes with ``@register`` when they are imported, here, so that ``base`` never imports its
own subclasses.
"""

from __future__ import annotations

from modelgen.elements import (
    controlled,
    coupling,
    electrical,
    fluid,
    magnetic,
    mechanical,
    planar,
    rigid,
    sources,
    thermal,
)
from modelgen.elements.base import REGISTRY, Element

__all__ = [
    "controlled",
    "coupling",
    "electrical",
    "element_types",
    "fluid",
    "magnetic",
    "mechanical",
    "planar",
    "rigid",
    "sources",
    "thermal",
]


def element_types() -> dict[str, type[Element]]:
    """The registered element kinds by every name they answer to."""
    return REGISTRY
