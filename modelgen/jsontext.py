"""The one JSON text modelgen writes: two-space indent, UTF-8 kept, a final newline.

Low in the layers (it imports nothing of modelgen) so that ``render`` and ``check``, siblings
that must not import each other, write the same bytes. Keys keep their insertion order: the
writers build their mappings in a fixed order, so the same data gives the same text every run.
"""

from __future__ import annotations

import json
from typing import Any


def dumps(data: Any) -> str:
    return json.dumps(data, indent=2, ensure_ascii=False) + "\n"
