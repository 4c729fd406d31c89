"""Elements of a spec: each element's fields, validated by the kind its class declares."""

from __future__ import annotations

from dataclasses import replace
from typing import Any

from modelgen.elements import element_types
from modelgen.elements.base import Element, FieldSpec
from modelgen.elements.pathway import DELTA, End, LinearOrLaw
from modelgen.errors import closest, did_you_mean
from modelgen.expr.namespace import signal_entry
from modelgen.spec.direction import VOCABULARY, read_direction
from modelgen.spec.model import Coordinate
from modelgen.spec.planar_reader import PLANAR_FIELD_KINDS, PlanarReader
from modelgen.spec.reader import IDENTIFIER, MAX_NAME
from modelgen.spec.yamltree import YNode


class ElementReader(PlanarReader):
    """Reads the ``elements`` list through the element registry."""

    def elements(
        self, node: YNode | None, coordinates: tuple[Coordinate, ...]
    ) -> tuple[Element, ...]:
        if node is None or node.value is None:
            return ()
        if not isinstance(node.value, list):
            self.errors.add(f"elements must be a list, not {node.kind()}", node.loc)
            return ()
        types = element_types()
        result = []
        for item in node.value:
            element = self.element(item, types, coordinates)
            if isinstance(element, LinearOrLaw) and element.name:
                rotational = {c.name for c in coordinates if c.domain == "rotational"}
                if any(end.name in rotational for end in element.between):
                    element = replace(element, rotational=True)
            if element is not None:
                result.append(element)
                for name in element.quantity_names():
                    if self.declare(name, f"quantity of a {element.type_name}", element.loc):
                        self.namespace.add(name, signal_entry("element quantity", name, 1))
        self.node_voltages(result)
        return tuple(result)

    def node_voltages(self, elements: list[Element]) -> None:
        """v_<node>, the voltage of each circuit node from ground, unless the name is taken."""
        for element in elements:
            if type(element).domain not in ("electrical", "thermal", "fluid"):
                continue
            for spec in element.fields:
                if spec.kind != "nodes" or spec.name == "sense":
                    continue
                for node in getattr(element, spec.name, ()):
                    name = f"{getattr(type(element), 'effort', 'v')}_{node}"
                    taken = name in self.declared or name in self.output_names
                    if node == "ground" or taken or len(name) > MAX_NAME:
                        continue
                    self.declare(name, "node voltage", element.loc)
                    self.namespace.add(name, signal_entry("node voltage", name, 1))

    def element(
        self, item: YNode, types: dict[str, type[Element]], coordinates: tuple[Coordinate, ...]
    ) -> Element | None:
        if not isinstance(item.value, dict):
            self.errors.add(
                f"each element must be a mapping with a 'type', not {item.kind()}", item.loc
            )
            return None
        fields = item.value
        type_node = fields.get("type")
        if type_node is None:
            self.errors.add(
                f"element has no 'type'; known types: {', '.join(sorted(types))}", item.loc
            )
            return None
        type_name = type_node.raw
        cls = types.get(type_name)
        if cls is None:
            hint = did_you_mean(type_name, list(types)) or (
                f"; known types: {', '.join(sorted(types))}"
            )
            self.errors.add(f"unknown element type '{type_name}'{hint}", type_node.loc)
            return None
        self.check_keys(item, cls.fields, f"a {type_name}", extra=("type",))
        # A misspelt field (Rr for R) is said once, at the typo, not again as a missing one.
        names = [f.name for f in cls.fields]
        meant = {closest(key, names) for key in item.keys if key not in names and key != "type"}
        values: dict[str, Any] = {}
        ok = True
        for spec in cls.fields:
            field_node = fields.get(spec.name)
            if field_node is None:
                if spec.required and spec.name in meant:
                    ok = False
                elif spec.required:
                    self.errors.add(
                        f"a {type_name} needs '{spec.name}' ({spec.description})", item.loc
                    )
                    ok = False
                elif spec.default is not None:
                    values[spec.name] = spec.default
                continue
            value = self.field_value(spec, field_node, type_name)
            if value is None:
                ok = False
            else:
                values[spec.name] = value
        exclusive = getattr(cls, "exclusive", ())
        if ok and exclusive:
            given = [name for name in exclusive if name in values]
            if len(given) != 1 and not (len(given) == 0 and meant & set(exclusive)):
                self.errors.add(
                    f"a {type_name} needs exactly one of {' or '.join(repr(n) for n in exclusive)}",
                    item.loc,
                )
            if len(given) != 1:
                ok = False
        if ok and cls.kind == "weight" and "mass" not in values:
            coordinate = next(c for c in coordinates if c.name == values["on"])
            if coordinate.inertia is None:
                self.errors.add(
                    f"a weight on '{coordinate.name}' needs 'mass': that body declares no inertia",
                    item.loc,
                )
                ok = False
        if not ok:
            return None
        return cls.create(type_name, item.loc, values)

    def field_value(self, spec: FieldSpec, node: YNode, type_name: str) -> Any:
        what = f"'{spec.name}' of a {type_name}"
        if spec.kind in PLANAR_FIELD_KINDS:
            return self.planar_field(spec, node, what)
        if spec.kind == "parameters":
            value = self.expression(node, self.parameter_namespace(), what)
            return value
        if spec.kind == "expression":
            value = self.expression(node, self.namespace, what)
            if value is not None and self.mentions_reference(value, node):
                return None
            return value
        if spec.kind == "law":
            if self._law_space is None:
                self._law_space = self.parameter_namespace().with_entries(
                    {DELTA: signal_entry("stretch", DELTA, 1)}
                )
            return self.expression(node, self._law_space, what)
        if spec.kind == "coordinate":
            return self.coordinate_name(node, what)
        if spec.kind == "ends":
            return self.ends(node, what)
        if spec.kind == "direction":
            text = self.text(node, what)
            if text not in ("positive", "negative") and read_direction(text) is None:
                self.errors.add(
                    f"{what} must be 'positive', 'negative' (along the coordinate) or a "
                    f"direction ({VOCABULARY}), not '{text}'",
                    node.loc,
                )
                return None
            return text
        if spec.kind == "nodes":
            return self.nodes(node, what)
        if spec.kind == "text":
            return self.text(node, what)
        if spec.kind == "elements":
            return self.element_pair(node, what)
        raise AssertionError(f"unknown field kind {spec.kind}")  # pragma: no cover

    def coordinate_name(self, node: YNode, what: str) -> str | None:
        name = self.text(node, what)
        entry = self.namespace.get(name)
        if entry is not None and entry.kind == "coordinate":
            return entry.base
        known = [n for n, e in self.namespace.entries.items() if e.kind == "coordinate"]
        role = self.declared.get(name, ("",))[0]
        reason = (
            f"'{name}' is a {role}, not a coordinate"
            if role
            else (f"unknown coordinate '{name}'{did_you_mean(name, known)}")
        )
        self.errors.add(f"{what}: {reason}", node.loc)
        return None

    def ends(self, node: YNode, what: str) -> tuple[End, End] | None:
        if not isinstance(node.value, list) or len(node.value) != 2:
            self.errors.add(f"{what} must be a list of two ends, such as [q, ground]", node.loc)
            return None
        ends = []
        for item in node.value:
            name = self.text(item, what)
            entry = self.namespace.get(name)
            if name == "ground" or name == "0":
                ends.append(End("ground", "ground"))
            elif entry is not None and entry.kind == "coordinate":
                ends.append(End(entry.base, "coordinate"))
            elif entry is not None and entry.kind in ("input", "disturbance"):
                ends.append(End(name, "signal"))
            else:
                known = [
                    n
                    for n, e in self.namespace.entries.items()
                    if e.kind in ("coordinate", "input", "disturbance")
                ] + ["ground"]
                role = self.declared.get(name, ("",))[0]
                reason = (
                    (
                        f"'{name}' is a {role}; an end is a coordinate, 'ground', or an "
                        "input or disturbance that moves it"
                    )
                    if role
                    else (f"unknown end '{name}'{did_you_mean(name, known)}")
                )
                self.errors.add(f"{what}: {reason}", item.loc)
                return None
        first, second = ends
        if first.kind != "coordinate":
            first, second = second, first
        if first.kind != "coordinate":
            self.errors.add(f"{what}: at least one end must be a coordinate", node.loc)
            return None
        if first == second:
            self.errors.add(f"{what}: both ends are '{first.name}'", node.loc)
            return None
        return first, second

    def element_pair(self, node: YNode, what: str) -> tuple[str, str] | None:
        items = node.value if isinstance(node.value, list) else []
        names = [item.raw for item in items if isinstance(item.raw, str)]
        if len(items) != 2 or len(names) != 2 or not all(IDENTIFIER.match(n) for n in names):
            self.errors.add(
                f"{what} must be a list of two element names, such as [L1, L2]", node.loc
            )
            return None
        if names[0] == names[1]:
            self.errors.add(f"{what}: both are element '{names[0]}'", node.loc)
            return None
        return names[0], names[1]

    def nodes(self, node: YNode, what: str) -> tuple[str, str] | None:
        if not isinstance(node.value, list) or len(node.value) != 2:
            self.errors.add(f"{what} must be a list of two nodes, such as [n1, ground]", node.loc)
            return None
        names = []
        for item in node.value:
            name = "ground" if item.raw in ("0", "ground", "gnd") else item.raw
            if (
                isinstance(item.value, (dict, list))
                or item.value is None
                or (name != "ground" and not IDENTIFIER.match(name) and not name.isdigit())
            ):
                self.errors.add(f"{what}: '{item.value}' is not a valid node name", item.loc)
                return None
            names.append(name)
        if names[0] == names[1]:
            self.errors.add(f"{what}: both ends are node '{names[0]}'", node.loc)
            return None
        return names[0], names[1]
