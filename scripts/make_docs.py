"""Regenerate what the docs show of the code: docs/spec.schema.json, the element reference in
docs/spec.md (from the element registry) and the example output in README.md (from a real run).
tests/test_docs.py checks that all three are current."""

from __future__ import annotations

import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

START, END = "<!-- elements:start -->", "<!-- elements:end -->"
README_START, README_END = "<!-- derive-output:start -->", "<!-- derive-output:end -->"


def schema_text() -> str:
    from modelgen.spec.schema import spec_schema

    return json.dumps(spec_schema(), indent=2, ensure_ascii=False) + "\n"


def elements_section() -> str:
    from modelgen.elements import element_types

    lines = [START, ""]
    kinds: dict[type, list[str]] = {}
    for name, cls in element_types().items():
        kinds.setdefault(cls, []).append(name)
    for cls, names in sorted(kinds.items(), key=lambda item: (item[0].domain, item[0].kind)):
        names = sorted(names, key=lambda n: (n != cls.kind, n))
        aliases = f" (also: {', '.join(f'`{n}`' for n in names[1:])})" if names[1:] else ""
        lines.append(f"### `{cls.kind}`{aliases} — {cls.domain}")
        lines.append("")
        lines.append(cls.summary[0].upper() + cls.summary[1:] + ".")
        lines.append("")
        lines.append("| field | kind | required | meaning |")
        lines.append("|---|---|---|---|")
        exclusive = getattr(cls, "exclusive", ())
        for spec in cls.fields:
            required = (
                "yes"
                if spec.required
                else ("one of " + "/".join(exclusive) if spec.name in exclusive else "no")
            )
            default = f" (default `{spec.default}`)" if spec.default not in (None, "") else ""
            lines.append(
                f"| `{spec.name}` | {spec.kind} | {required} | {spec.description}{default} |"
            )
        lines.append("")
        lines.append("```yaml")
        lines.append("- " + json.dumps(cls.example, ensure_ascii=False).replace('"', ""))
        lines.append("```")
        lines.append("")
    lines.append(END)
    return "\n".join(lines)


def spec_doc(current: str) -> str:
    head, rest = current.split(START, 1)
    _, tail = rest.split(END, 1)
    return head + elements_section() + tail


def derive_output() -> str:
    """The plain text of `modelgen derive models/mass_spring_damper.yaml`."""
    from modelgen.api import build
    from modelgen.render.document import plain
    from modelgen.render.text import derive_sections

    return plain(derive_sections(build("models/mass_spring_damper.yaml")))


def readme(current: str) -> str:
    head, rest = current.split(README_START, 1)
    _, tail = rest.split(README_END, 1)
    block = (
        f"{README_START}\n```\n$ modelgen derive models/mass_spring_damper.yaml\n"
        f"{derive_output()}```\n{README_END}"
    )
    return head + block + tail


def main() -> None:
    import os

    os.chdir(ROOT)
    (ROOT / "docs" / "spec.schema.json").write_text(schema_text(), encoding="utf-8")
    doc = ROOT / "docs" / "spec.md"
    doc.write_text(spec_doc(doc.read_text(encoding="utf-8")), encoding="utf-8")
    readme_path = ROOT / "README.md"
    readme_path.write_text(readme(readme_path.read_text(encoding="utf-8")), encoding="utf-8")
    print(
        "wrote docs/spec.schema.json, the element reference in docs/spec.md and README.md's "
        "example output"
    )


if __name__ == "__main__":
    main()
