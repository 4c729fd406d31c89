"""The declaration sections of a spec: parameters (with their values and definitions) and the
signals (inputs, disturbances, references), each entry declared once in the namespace."""

from __future__ import annotations

from typing import TYPE_CHECKING

from modelgen.errors import Location
from modelgen.expr import symbols
from modelgen.expr.namespace import Entry, Namespace, parameter_entry, signal_entry
from modelgen.spec.element_reader import ElementReader
from modelgen.spec.fields import ENTRY_FIELDS
from modelgen.spec.model import Parameter, Role, Signal
from modelgen.spec.yamltree import YNode

if TYPE_CHECKING:
    import sympy

SECTION_ROLE: dict[str, Role] = {
    "parameters": "parameter",
    "inputs": "input",
    "disturbances": "disturbance",
    "reference": "reference",
    "coordinates": "coordinate",
}


class DeclarationReader(ElementReader):
    """Reads the declaration sections into Parameters and Signals."""

    def entries(
        self, node: YNode | None, section: str
    ) -> list[tuple[str, Location, dict[str, YNode]]]:
        """The (name, location, fields) of each entry of a declaration section."""
        result = []
        for name, entry in self.mapping(node, section).items():
            assert node is not None
            loc = node.keys[name]
            if not self.declare(name, SECTION_ROLE[section], loc):
                continue
            if entry.value is None:
                fields: dict[str, YNode] = {}
            elif isinstance(entry.value, str):
                fields = {"description": entry}
            elif isinstance(entry.value, dict):
                self.check_keys(entry, ENTRY_FIELDS[section], f"{section} entry '{name}'")
                fields = entry.value
                self.latex(name, fields.get("latex"))
            else:
                self.errors.add(
                    f"{section} entry '{name}' must be a mapping of fields or a "
                    f"description, not {entry.kind()}",
                    entry.loc,
                )
                continue
            result.append((name, loc, fields))
        return result

    def parameters(self, node: YNode | None) -> tuple[Parameter, ...]:
        declared = self.entries(node, "parameters")
        # First every parameter's own symbol, so that definitions can use any of them.
        flags = {}
        for name, _, fields in declared:
            positive = self.flag(fields, "positive", True)
            varying = self.flag(fields, "time_varying", False)
            flags[name] = (positive, varying)
            self.namespace.add(name, parameter_entry(name, positive, varying))
        base = Namespace(dict(self.namespace.entries))
        values: dict[str, float | None] = {}
        definitions: dict[str, sympy.Expr] = {}
        for name, _, fields in declared:
            positive = flags[name][0]
            values[name] = None
            value_node = fields.get("value")
            if value_node is None:
                continue
            if isinstance(value_node.value, (int, float)) and not isinstance(
                value_node.value, bool
            ):
                values[name] = float(value_node.value)
                if positive and values[name] <= 0:  # type: ignore[operator]
                    self.errors.add(
                        f"parameter '{name}' is positive but its value is "
                        f"{value_node.value}; give a positive value or declare "
                        "positive: false",
                        value_node.loc,
                    )
                continue
            definition = self.expression(value_node, base, f"the value of '{name}'")
            if definition is not None and definition.is_Number:
                values[name] = float(definition)
            elif definition is not None:
                definitions[name] = definition
        resolved = self.resolve_definitions(declared, base, definitions)
        result = []
        for name, loc, fields in declared:
            positive, varying = flags[name]
            definition = resolved.get(name)
            if definition is not None and definition.has(symbols.t):
                varying = True
            if definition is not None and not varying:
                # A constant definition stands for the parameter wherever it is used.
                self.namespace.add(name, Entry("parameter", definition))
                symbol = definition
            elif varying:
                symbol = symbols.varying_parameter(name, positive)
                self.namespace.add(name, parameter_entry(name, positive, True))
            else:
                symbol = symbols.parameter(name, positive)
            result.append(
                Parameter(
                    name,
                    "parameter",
                    self.text(fields.get("description"), "description"),
                    self.text(fields.get("unit"), "unit"),
                    loc,
                    symbol,
                    positive,
                    varying,
                    values[name],
                    definition,
                )
            )
        return tuple(result)

    def resolve_definitions(
        self,
        declared: list[tuple[str, Location, dict[str, YNode]]],
        base: Namespace,
        definitions: dict[str, sympy.Expr],
    ) -> dict[str, sympy.Expr]:
        """Each parameter defined by the others (b: {value: 2*sqrt(k*m)}), in terms of the
        parameters that are not defined; a definition that leads back to itself (m: k and
        k: m, or m: 2*m) is a cycle, an error naming it."""
        own = {name: base.entries[name].value for name in definitions}
        uses = {
            name: [other for other in definitions if definition.has(own[other])]
            for name, definition in definitions.items()
        }
        where = {name: fields["value"].loc for name, _, fields in declared if name in definitions}
        resolved: dict[str, sympy.Expr] = {}
        reported: set[str] = set()

        def resolve(name: str, path: list[str]) -> sympy.Expr | None:
            if name in resolved:
                return resolved[name]
            if name in path:
                cycle = [*path[path.index(name) :], name]
                if not reported & set(cycle):
                    reported.update(cycle)
                    what = (
                        f"the value of '{name}' uses '{name}' itself"
                        if len(cycle) == 2
                        else "the values of "
                        + ", ".join(f"'{n}'" for n in cycle[:-1])
                        + f" refer to each other ({' -> '.join(cycle)})"
                    )
                    self.errors.add(
                        f"{what}: a cycle, so no value is defined; give one of them a number",
                        where[cycle[0]],
                    )
                return None
            parts = {}
            for other in uses[name]:
                value = resolve(other, [*path, name])
                if value is None:
                    return None
                parts[own[other]] = value
            value = definitions[name].xreplace(parts) if parts else definitions[name]
            resolved[name] = value
            return value

        for name in definitions:
            resolve(name, [])
        return resolved

    def signals(self, node: YNode | None, section: str) -> tuple[Signal, ...]:
        result = []
        role = SECTION_ROLE[section]
        for name, loc, fields in self.entries(node, section):
            self.namespace.add(name, signal_entry(role, name, 2))
            signal = Signal(
                name,
                role,
                self.text(fields.get("description"), "description"),
                self.text(fields.get("unit"), "unit"),
                loc,
                tracks=self.text(fields.get("tracks"), "tracks"),
            )
            if role == "reference":
                self.references[name] = signal
            result.append(signal)
        return tuple(result)
