"""Validate a YAML tree into a Spec, gathering every error of the spec in one pass."""
from __future__ import annotations

import re
from typing import Any

import sympy

from ..elements.base import Element, FieldSpec, element_types
from ..elements.mechanical import DELTA, End
from ..errors import ErrorList, ExprError, Location, ModelgenError, SpecError, did_you_mean
from ..expr import symbols
from ..expr.build import build_equation, build_expression
from ..expr.namespace import RESERVED, Entry, Namespace, parameter_entry, signal_entry
from .fields import (BOUNDARY_FIELDS, ENTRY_FIELDS, MISTAKE_FIELDS, MISTAKE_KINDS, OUTPUT_FIELDS,
                     TOP_LEVEL, Key)
from .model import (DOMAINS, Coordinate, GivenEquation, Mistake, Output, Parameter, Quantity,
                    Signal, Spec)
from .yamltree import YNode, read_tree

IDENTIFIER = re.compile(r"[A-Za-z][A-Za-z0-9_]*\Z")
MAX_NAME = 32
MAX_DERIVATIVE = 9
_SECTION_ROLE = {"parameters": "parameter", "inputs": "input", "disturbances": "disturbance",
                 "reference": "reference", "coordinates": "coordinate"}
_DEFAULT_UNITS = {"translational": "m", "rotational": "rad", "electrical": "C"}


class Collector:
    """Gathers errors; ``guard`` runs one check and records its error instead of stopping."""

    def __init__(self) -> None:
        self.errors: list[ModelgenError] = []

    def add(self, message: str, loc: Location) -> None:
        self.errors.append(SpecError(message, loc))

    def record(self, error: ModelgenError) -> None:
        if isinstance(error, ErrorList):
            self.errors.extend(error.errors)
        else:
            self.errors.append(error)


def load_spec(path: str) -> Spec:
    """Read and validate a spec file; raises ErrorList (all errors) or SpecError."""
    return SpecLoader(read_tree(path), path).load()


def load_spec_tree(tree: YNode, path: str) -> Spec:
    return SpecLoader(tree, path).load()


class SpecLoader:
    def __init__(self, tree: YNode, file: str) -> None:
        self.tree = tree
        self.file = file
        self.errors = Collector()
        self.namespace = Namespace()
        self.declared: dict[str, tuple[str, Location]] = {}
        self.references: dict[str, Signal] = {}
        self._parameters: tuple[int, Namespace] | None = None
        self._law_space: Namespace | None = None

    # ----- small typed readers ------------------------------------------------------------
    def text(self, node: YNode | None, what: str) -> str:
        if node is None or node.value is None:
            return ""
        if isinstance(node.value, (dict, list)):
            self.errors.add(f"{what} must be text, not {node.kind()}", node.loc)
            return ""
        return node.raw

    def text_list(self, node: YNode | None, what: str) -> tuple[str, ...]:
        if node is None or node.value is None:
            return ()
        if isinstance(node.value, str):
            return (node.value,)
        if not isinstance(node.value, list):
            self.errors.add(f"{what} must be a list of text, not {node.kind()}", node.loc)
            return ()
        return tuple(self.text(item, f"each entry of {what}") for item in node.value)

    def mapping(self, node: YNode | None, what: str) -> dict[str, YNode]:
        if node is None or node.value is None:
            return {}
        if not isinstance(node.value, dict):
            self.errors.add(f"{what} must be a mapping, not {node.kind()}", node.loc)
            return {}
        return node.value

    def check_keys(self, node: YNode, allowed: tuple[Key, ...] | tuple[FieldSpec, ...],
                   what: str, extra: tuple[str, ...] = ()) -> None:
        names = [key.name for key in allowed] + list(extra)
        for key, loc in node.keys.items():
            if key not in names:
                hint = did_you_mean(key, names) or f"; known fields: {', '.join(names)}"
                self.errors.add(f"unknown field '{key}' in {what}{hint}", loc)

    def expression(self, node: YNode, namespace: Namespace, what: str,
                   form: str = "expression") -> Any:
        """Parse an expression-valued node; returns None (and records the error) on failure."""
        if isinstance(node.value, bool) or node.value is None or isinstance(node.value,
                                                                            (dict, list)):
            self.errors.add(f"{what} must be an expression, not {node.kind()}", node.loc)
            return None
        source = node.raw
        try:
            if form == "equation":
                return build_equation(source, namespace)
            return build_expression(source, namespace)
        except ExprError as exc:
            self.errors.record(exc.at(node.text_start))
            return None

    # ----- the spec -------------------------------------------------------------------------
    def load(self) -> Spec:
        root = self.tree
        if not isinstance(root.value, dict):
            raise SpecError(f"a spec is a mapping of fields (name, parameters, ...), not "
                            f"{root.kind()}", root.loc)
        top = root.value
        self.check_keys(root, TOP_LEVEL, "the spec")
        version = top.get("version")
        if version is not None and version.value != 1:
            self.errors.add("this modelgen reads spec format version 1", version.loc)
        name = self.text(top.get("name"), "name")
        if "name" not in top:
            self.errors.add("the spec needs a 'name'", root.loc)
        domain = self.text(top.get("domain"), "domain") or "generic"
        if domain not in DOMAINS:
            self.errors.add(f"unknown domain '{domain}'{did_you_mean(domain, DOMAINS)}; "
                            f"use one of {', '.join(DOMAINS)}", top["domain"].loc)
            domain = "generic"
        boundary = top.get("boundary")
        boundary_map = self.mapping(boundary, "boundary")
        if boundary is not None and boundary_map:
            self.check_keys(boundary, BOUNDARY_FIELDS, "boundary")
        method = self.text(top.get("method"), "method")
        if method and method not in ("loop", "node"):
            self.errors.add(f"unknown method '{method}'; use 'loop' or 'node'",
                            top["method"].loc)

        parameters = self.parameters(top.get("parameters"))
        inputs = self.signals(top.get("inputs"), "inputs")
        disturbances = self.signals(top.get("disturbances"), "disturbances")
        references = self.signals(top.get("reference"), "reference")
        coordinates = self.coordinates(top.get("coordinates"), domain)
        elements = self.elements(top.get("elements"), coordinates)
        equations = self.equations(top.get("equations"))
        if elements and equations:
            self.errors.add("give either elements or equations, not both",
                            top["equations"].loc)
        outputs = self.outputs(top.get("outputs"), coordinates)
        self.check_references(references, outputs)
        state_names = self.state_names(top.get("states"))
        mistakes = self.mistakes(top.get("mistakes"))
        # A circuit needs none: the Kirchhoff law finds its loops (nodes) itself.
        if not coordinates and not self.errors.errors and not any(
                type(e).domain == "electrical" for e in elements):
            self.errors.add("the spec declares no coordinates; add a 'coordinates' section",
                            root.loc)
        if not elements and not equations and not self.errors.errors:
            self.errors.add("the spec has neither elements nor equations; add an 'elements' "
                            "or an 'equations' section", root.loc)
        description = self.text(top.get("description"), "description")
        objective = self.text(top.get("objective"), "objective")
        includes = self.text_list(boundary_map.get("includes"), "boundary includes")
        excludes = self.text_list(boundary_map.get("excludes"), "boundary excludes")
        assumptions = self.text_list(top.get("assumptions"), "assumptions")
        if self.errors.errors:
            raise ErrorList(self.errors.errors)
        return Spec(
            name=name, file=self.file, description=description, domain=domain,
            objective=objective, includes=includes, excludes=excludes, assumptions=assumptions,
            parameters=parameters, inputs=inputs, disturbances=disturbances,
            references=references, coordinates=coordinates, elements=elements,
            equations=equations, outputs=outputs, state_names=state_names,
            method=method, mistakes=mistakes, namespace=self.namespace)

    # ----- declarations -------------------------------------------------------------------
    def declare(self, name: str, role: str, loc: Location) -> bool:
        if len(name) > MAX_NAME or not IDENTIFIER.match(name):
            self.errors.add(f"'{name[:40]}' is not a valid name: use ASCII letters, digits and "
                            f"'_', starting with a letter, at most {MAX_NAME} characters", loc)
            return False
        if name in RESERVED or name == DELTA:
            what = {"t": "the time", "ground": "the fixed ground",
                    DELTA: "the stretch in force laws", "pi": "the constant pi",
                    "diff": "the derivative"}.get(name, "a function")
            self.errors.add(f"'{name}' is reserved ({what}); choose another name", loc)
            return False
        if name in self.declared:
            first_role, first = self.declared[name]
            self.errors.add(f"'{name}' is already declared as a {first_role} at line "
                            f"{first.line}; names must be unique", loc)
            return False
        self.declared[name] = (role, loc)
        return True

    def entries(self, node: YNode | None, section: str) -> list[tuple[str, Location, dict[str,
                                                                                   YNode]]]:
        """The (name, location, fields) of each entry of a declaration section."""
        result = []
        for name, entry in self.mapping(node, section).items():
            assert node is not None
            loc = node.keys[name]
            if not self.declare(name, _SECTION_ROLE[section], loc):
                continue
            if entry.value is None:
                fields: dict[str, YNode] = {}
            elif isinstance(entry.value, str):
                fields = {"description": entry}
            elif isinstance(entry.value, dict):
                self.check_keys(entry, ENTRY_FIELDS[section], f"{section} entry '{name}'")
                fields = entry.value
            else:
                self.errors.add(f"{section} entry '{name}' must be a mapping of fields or a "
                                f"description, not {entry.kind()}", entry.loc)
                continue
            result.append((name, loc, fields))
        return result

    def flag(self, fields: dict[str, YNode], key: str, default: bool) -> bool:
        node = fields.get(key)
        if node is None:
            return default
        if not isinstance(node.value, bool):
            self.errors.add(f"'{key}' must be true or false, not {node.kind()}", node.loc)
            return default
        return node.value

    def parameters(self, node: YNode | None) -> tuple[Parameter, ...]:
        declared = self.entries(node, "parameters")
        # First every parameter's own symbol, so that definitions can use any of them.
        for name, _, fields in declared:
            positive = self.flag(fields, "positive", True)
            varying = self.flag(fields, "time_varying", False)
            self.namespace.add(name, parameter_entry(name, positive, varying))
        base = Namespace(dict(self.namespace.entries))
        result = []
        for name, loc, fields in declared:
            positive = self.flag(fields, "positive", True)
            varying = self.flag(fields, "time_varying", False)
            value: float | None = None
            definition = None
            value_node = fields.get("value")
            if value_node is not None:
                if isinstance(value_node.value, (int, float)) and not isinstance(
                        value_node.value, bool):
                    value = float(value_node.value)
                    if positive and value <= 0:
                        self.errors.add(f"parameter '{name}' is positive but its value is "
                                        f"{value_node.value}; give a positive value or declare "
                                        "positive: false", value_node.loc)
                else:
                    own = base.with_entries({})
                    own.entries.pop(name, None)
                    definition = self.expression(value_node, own, f"the value of '{name}'")
            if definition is not None and definition.is_Number:
                value, definition = float(definition), None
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
            result.append(Parameter(
                name, "parameter", self.text(fields.get("description"), "description"),
                self.text(fields.get("unit"), "unit"), loc, symbol, positive, varying, value,
                definition))
        return tuple(result)

    def signals(self, node: YNode | None, section: str) -> tuple[Signal, ...]:
        result = []
        role = _SECTION_ROLE[section]
        for name, loc, fields in self.entries(node, section):
            self.namespace.add(name, signal_entry(role, name, 2))
            signal = Signal(name, role, self.text(fields.get("description"), "description"),
                            self.text(fields.get("unit"), "unit"), loc,
                            tracks=self.text(fields.get("tracks"), "tracks"))
            if role == "reference":
                self.references[name] = signal
            result.append(signal)
        return tuple(result)

    def coordinates(self, node: YNode | None, domain: str) -> tuple[Coordinate, ...]:
        declared = self.entries(node, "coordinates")
        for name, _, _ in declared:
            self.namespace.add(name, signal_entry("coordinate", name, MAX_DERIVATIVE))
        parameters_only = self.parameter_namespace()
        result = []
        for name, loc, fields in declared:
            inertia = None
            if "inertia" in fields:
                inertia = self.expression(fields["inertia"], parameters_only,
                                          f"the inertia of '{name}'")
                if inertia is not None and (inertia.is_zero or inertia.is_negative):
                    self.errors.add(f"the inertia of '{name}' is {inertia}; an inertia must be "
                                    "positive (leave 'inertia' out for a massless point)",
                                    fields["inertia"].loc)
            velocity = self.text(fields.get("velocity"), "velocity")
            if velocity and self.declare(velocity, "velocity of " + name,
                                         fields["velocity"].loc):
                self.namespace.add(velocity, signal_entry("coordinate", velocity,
                                                          MAX_DERIVATIVE, base=name, order=1))
            own_domain = self.text(fields.get("domain"), "domain") or (
                domain if domain in ("translational", "rotational", "electrical") else "generic")
            result.append(Coordinate(
                name, "coordinate", self.text(fields.get("description"), "description"),
                self.text(fields.get("unit"), "unit") or _DEFAULT_UNITS.get(own_domain, ""),
                loc, body=self.text(fields.get("body"), "body"),
                positive=self.text(fields.get("positive"), "positive"), inertia=inertia,
                velocity=velocity, domain=own_domain))
        return tuple(result)

    def parameter_namespace(self) -> Namespace:
        """The parameters alone (for stiffnesses, inertias): cached, since a large spec asks
        for it once per element."""
        count = len(self.namespace.entries)
        if self._parameters is None or self._parameters[0] != count:
            only = Namespace({name: entry for name, entry in self.namespace.entries.items()
                              if entry.kind == "parameter"})
            self._parameters = (count, only)
        return self._parameters[1]

    # ----- elements ------------------------------------------------------------------------
    def elements(self, node: YNode | None, coordinates: tuple[Coordinate, ...]) -> tuple[
            Element, ...]:
        if node is None or node.value is None:
            return ()
        if not isinstance(node.value, list):
            self.errors.add(f"elements must be a list, not {node.kind()}", node.loc)
            return ()
        types = element_types()
        result = []
        for item in node.value:
            element = self.element(item, types, coordinates)
            if element is not None:
                result.append(element)
                for name in element.quantity_names():
                    if self.declare(name, f"quantity of a {element.type_name}", element.loc):
                        self.namespace.add(name, signal_entry("element quantity", name, 1))
        return tuple(result)

    def element(self, item: YNode, types: dict[str, type[Element]],
                coordinates: tuple[Coordinate, ...]) -> Element | None:
        if not isinstance(item.value, dict):
            self.errors.add(f"each element must be a mapping with a 'type', not {item.kind()}",
                            item.loc)
            return None
        fields = item.value
        type_node = fields.get("type")
        if type_node is None:
            self.errors.add(f"element has no 'type'; known types: {', '.join(sorted(types))}",
                            item.loc)
            return None
        type_name = type_node.raw
        cls = types.get(type_name)
        if cls is None:
            hint = did_you_mean(type_name, list(types)) or (
                f"; known types: {', '.join(sorted(types))}")
            self.errors.add(f"unknown element type '{type_name}'{hint}", type_node.loc)
            return None
        self.check_keys(item, cls.fields, f"a {type_name}", extra=("type",))
        values: dict[str, Any] = {}
        ok = True
        for spec in cls.fields:
            field_node = fields.get(spec.name)
            if field_node is None:
                if spec.required:
                    self.errors.add(f"a {type_name} needs '{spec.name}' ({spec.description})",
                                    item.loc)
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
            if len(given) != 1:
                self.errors.add(f"a {type_name} needs exactly one of "
                                f"{' or '.join(repr(n) for n in exclusive)}", item.loc)
                ok = False
        if ok and cls.kind == "weight" and "mass" not in values:
            coordinate = next(c for c in coordinates if c.name == values["on"])
            if coordinate.inertia is None:
                self.errors.add(f"a weight on '{coordinate.name}' needs 'mass': that body "
                                "declares no inertia", item.loc)
                ok = False
        if not ok:
            return None
        return cls.create(type_name, item.loc, values)

    def field_value(self, spec: FieldSpec, node: YNode, type_name: str) -> Any:
        what = f"'{spec.name}' of a {type_name}"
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
                    {DELTA: signal_entry("stretch", DELTA, 1)})
            return self.expression(node, self._law_space, what)
        if spec.kind == "coordinate":
            return self.coordinate_name(node, what)
        if spec.kind == "ends":
            return self.ends(node, what)
        if spec.kind == "direction":
            text = self.text(node, what)
            if text not in ("positive", "negative"):
                self.errors.add(f"{what} must be 'positive' or 'negative', not '{text}'",
                                node.loc)
                return None
            return text
        if spec.kind == "nodes":
            return self.nodes(node, what)
        if spec.kind == "text":
            return self.text(node, what)
        raise AssertionError(f"unknown field kind {spec.kind}")  # pragma: no cover

    def coordinate_name(self, node: YNode, what: str) -> str | None:
        name = self.text(node, what)
        entry = self.namespace.get(name)
        if entry is not None and entry.kind == "coordinate":
            return entry.base
        known = [n for n, e in self.namespace.entries.items() if e.kind == "coordinate"]
        role = self.declared.get(name, ("",))[0]
        reason = f"'{name}' is a {role}, not a coordinate" if role else (
            f"unknown coordinate '{name}'{did_you_mean(name, known)}")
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
                known = [n for n, e in self.namespace.entries.items()
                         if e.kind in ("coordinate", "input", "disturbance")] + ["ground"]
                role = self.declared.get(name, ("",))[0]
                reason = (f"'{name}' is a {role}; an end is a coordinate, 'ground', or an "
                          "input or disturbance that moves it") if role else (
                    f"unknown end '{name}'{did_you_mean(name, known)}")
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

    def nodes(self, node: YNode, what: str) -> tuple[str, str] | None:
        if not isinstance(node.value, list) or len(node.value) != 2:
            self.errors.add(f"{what} must be a list of two nodes, such as [n1, ground]",
                            node.loc)
            return None
        names = []
        for item in node.value:
            name = "ground" if item.raw in ("0", "ground", "gnd") else item.raw
            if isinstance(item.value, (dict, list)) or item.value is None or (
                    name != "ground" and not IDENTIFIER.match(name) and not name.isdigit()):
                self.errors.add(f"{what}: '{item.value}' is not a valid node name", item.loc)
                return None
            names.append(name)
        if names[0] == names[1]:
            self.errors.add(f"{what}: both ends are node '{names[0]}'", node.loc)
            return None
        return names[0], names[1]

    # ----- equations, outputs, states -------------------------------------------------------
    def equations(self, node: YNode | None) -> tuple[GivenEquation, ...]:
        if node is None or node.value is None:
            return ()
        items = node.value if isinstance(node.value, list) else [node]
        result = []
        for item in items:
            pair = self.expression(item, self.namespace, "an equation", form="equation")
            if pair is None:
                continue
            lhs, rhs = pair
            if self.mentions_reference(lhs - rhs, item):
                continue
            result.append(GivenEquation(lhs, rhs, item.raw, item.loc))
        return tuple(result)

    def outputs(self, node: YNode | None, coordinates: tuple[Coordinate, ...]) -> tuple[
            Output, ...]:
        result = []
        coordinate_names = {c.name for c in coordinates}
        for name, entry in self.mapping(node, "outputs").items():
            assert node is not None
            loc = node.keys[name]
            value_node, description = entry, ""
            if isinstance(entry.value, dict):
                self.check_keys(entry, OUTPUT_FIELDS, f"output '{name}'")
                description = self.text(entry.value.get("description"), "description")
                if "value" not in entry.value:
                    self.errors.add(f"output '{name}' needs a 'value'", entry.loc)
                    continue
                value_node = entry.value["value"]
            expr = self.expression(value_node, self.namespace, f"output '{name}'")
            if expr is None:
                continue
            # An output may share its coordinate's name (y: y, in T y' + y = K u).
            same = name in coordinate_names and expr == symbols.signal(name)
            if not same and not self.declare(name, "output", loc):
                continue
            if self.mentions_reference(expr, value_node):
                continue
            result.append(Output(name, expr, value_node.raw, description, loc))
        return tuple(result)

    def state_names(self, node: YNode | None) -> tuple[str, ...]:
        names = self.text_list(node, "states")
        assert node is not None or not names
        for name in names:
            if node is not None and not self.declare(name, "state", node.loc):
                return ()
        return names

    def mistakes(self, node: YNode | None) -> tuple[Mistake, ...]:
        """Anticipated mistakes; their answers are parsed by check, against the model."""
        if node is None or node.value is None:
            return ()
        if not isinstance(node.value, list):
            self.errors.add(f"mistakes must be a list of {{answer, feedback}}, not "
                            f"{node.kind()}", node.loc)
            return ()
        result = []
        for item in node.value:
            if not isinstance(item.value, dict):
                self.errors.add("each mistake is a mapping with 'answer' and 'feedback'",
                                item.loc)
                continue
            self.check_keys(item, MISTAKE_FIELDS, "a mistake")
            fields = item.value
            kind = self.text(fields.get("kind"), "kind")
            if kind and kind not in MISTAKE_KINDS:
                self.errors.add(f"unknown kind '{kind}'{did_you_mean(kind, MISTAKE_KINDS)}; use "
                                f"one of {', '.join(MISTAKE_KINDS)}", fields["kind"].loc)
            missing = [key for key in ("answer", "feedback") if key not in fields]
            for key in missing:
                self.errors.add(f"a mistake needs '{key}'", item.loc)
            if not missing:
                answer = fields["answer"]
                result.append(Mistake(self.text(answer, "answer"),
                                      self.text(fields["feedback"], "feedback"), kind,
                                      answer.text_start))
        return tuple(result)

    def mentions_reference(self, expr: sympy.Expr, node: YNode) -> bool:
        for name in self.references:
            if expr.has(symbols.signal(name)):
                self.errors.add(f"'{name}' is the reference: it specifies the desired behaviour "
                                "and does not enter the plant equations (Lecture 2 §3)",
                                node.loc)
                return True
        return False

    def check_references(self, references: tuple[Signal, ...],
                         outputs: tuple[Output, ...]) -> None:
        output_names = {o.name for o in outputs}
        for reference in references:
            if reference.tracks and reference.tracks not in output_names:
                self.errors.add(f"reference '{reference.name}' tracks '{reference.tracks}', "
                                f"which is not an output"
                                f"{did_you_mean(reference.tracks, output_names)}", reference.loc)


def quantity_roles(spec: Spec) -> list[Quantity]:
    """Every declared quantity in Table 1 order (for the roles table)."""
    return [*spec.references, *spec.inputs, *spec.disturbances, *spec.parameters]
