"""The output formats in one registry: each renders the parts of a model it knows by name.

``FORMATS["json"].render(model, "classify")``; a text part is a list of sections (the CLI
prints them styled or plain), the others are finished text. A new format is one entry here.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Literal

from modelgen.analysis.model import Model
from modelgen.render import json_output, latex_document, text
from modelgen.render.document import Section

FormatName = Literal["text", "json", "latex"]
Rendered = list[Section] | str


@dataclass(frozen=True)
class OutputFormat:
    name: FormatName
    parts: Mapping[str, Callable[[Model], Rendered]]

    def render(self, model: Model, part: str) -> Rendered:
        """The part of the model in this format (a KeyError names a part it lacks)."""
        return self.parts[part](model)

    def text(self, model: Model, part: str) -> str:
        """A part that is finished text (every part of json and latex)."""
        rendered = self.render(model, part)
        assert isinstance(rendered, str), f"{self.name} {part} is sections, not text"
        return rendered


FORMATS: dict[str, OutputFormat] = {
    "text": OutputFormat(
        "text",
        {
            "derive": text.derive_sections,
            "classify": text.classify_sections,
            "state": text.state_sections,
        },
    ),
    "json": OutputFormat(
        "json",
        {
            "derive": json_output.derive_json,
            "classify": json_output.classify_json,
            "state": json_output.state_json,
        },
    ),
    "latex": OutputFormat(
        "latex",
        {
            "equations": latex_document.equations_latex,
            "document": latex_document.standalone_latex,
        },
    ),
}
