"""Validate a YAML tree into a Spec, gathering every error of the spec in one pass."""

from __future__ import annotations

from typing import TYPE_CHECKING, cast

from modelgen.errors import ErrorList, Location, SpecError, did_you_mean
from modelgen.expr import symbols
from modelgen.expr.namespace import signal_entry
from modelgen.spec.conventions import convention_errors
from modelgen.spec.declaration_reader import DeclarationReader
from modelgen.spec.direction import direction_error, read_direction
from modelgen.spec.fields import (
    BOUNDARY_FIELDS,
    CHECK_FIELDS,
    DRAWING_FIELDS,
    MISTAKE_FIELDS,
    MISTAKE_KINDS,
    OUTPUT_FIELDS,
    TOP_LEVEL,
)
from modelgen.spec.model import (
    DOMAINS,
    Coordinate,
    Domain,
    GivenEquation,
    Mistake,
    Output,
    Quantity,
    Signal,
    Spec,
)
from modelgen.spec.yamltree import YNode, read_tree

if TYPE_CHECKING:
    pass

MAX_DERIVATIVE = 9
_DEFAULT_UNITS = {"translational": "m", "rotational": "rad", "electrical": "C"}


def load_spec(path: str) -> Spec:
    """Read and validate a spec file; raises ErrorList (all errors) or SpecError."""
    from modelgen.limits import about

    about(Location(path))  # a run past its time limit from here on names this spec
    return SpecLoader(read_tree(path), path).load()


def load_spec_tree(tree: YNode, path: str) -> Spec:
    return SpecLoader(tree, path).load()


class SpecLoader(DeclarationReader):
    """Validates a whole spec: declarations, elements, equations, outputs, states."""

    unreadable: set[str]  # coordinates whose 'positive' names no direction

    def load(self) -> Spec:
        self.unreadable = set()
        root = self.tree
        if not isinstance(root.value, dict):
            raise SpecError(
                f"a spec is a mapping of fields (name, parameters, ...), not {root.kind()}",
                root.loc,
            )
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
            self.errors.add(
                f"unknown domain '{domain}'{did_you_mean(domain, DOMAINS)}; "
                f"use one of {', '.join(DOMAINS)}",
                top["domain"].loc,
            )
            domain = "generic"
        boundary = top.get("boundary")
        boundary_map = self.mapping(boundary, "boundary")
        if boundary is not None and boundary_map:
            self.check_keys(boundary, BOUNDARY_FIELDS, "boundary")
        method = self.text(top.get("method"), "method")
        if method and method not in ("loop", "node"):
            self.errors.add(f"unknown method '{method}'; use 'loop' or 'node'", top["method"].loc)
        variables = self.text(top.get("variables"), "variables")
        if variables and variables not in ("charge", "element", "node"):
            self.errors.add(
                f"unknown variables '{variables}'; use 'charge', 'element' or 'node'",
                top["variables"].loc,
            )

        parameters = self.parameters(top.get("parameters"))
        inputs = self.signals(top.get("inputs"), "inputs")
        disturbances = self.signals(top.get("disturbances"), "disturbances")
        references = self.signals(top.get("reference"), "reference")
        coordinates = self.coordinates(top.get("coordinates"), domain, "bodies" in top)
        bodies = self.bodies(top.get("bodies"), coordinates)
        gravity = self.gravity(top.get("gravity"))
        if gravity is not None and not bodies and "bodies" not in top:
            self.errors.add(
                "'gravity' belongs to a planar spec (one with 'bodies'); in a 1-D spec "
                "use a weight element",
                top["gravity"].loc,
            )
        if bodies:
            self.planar_coordinates(coordinates, top.get("coordinates"))
        outputs_node = top.get("outputs")
        # an output may take a name a node voltage v_<node> would have had
        self.output_names = (
            set(outputs_node.value)
            if isinstance(outputs_node, YNode) and isinstance(outputs_node.value, dict)
            else set()
        )
        elements = self.elements(top.get("elements"), coordinates)
        for message, loc in convention_errors(coordinates, elements, self.unreadable):
            self.errors.add(message, loc)
        equations = self.equations(top.get("equations"))
        if bodies and equations:
            self.errors.add("give either bodies or equations, not both", top["equations"].loc)
        if elements and equations:
            self.errors.add("give either elements or equations, not both", top["equations"].loc)
        outputs = self.outputs(top.get("outputs"), coordinates)
        self.check_references(references, outputs)
        state_names = self.state_names(top.get("states"))
        mistakes = self.mistakes(top.get("mistakes"))
        check_states, check_numbers = self.check_options(top.get("check"))
        drawing_ground = self.drawing_options(top.get("drawing"))
        # A circuit needs none: the Kirchhoff law finds its loops (nodes) itself.
        if (
            not coordinates
            and not self.errors.errors
            and not any(type(e).domain in ("electrical", "thermal", "fluid") for e in elements)
        ):
            self.errors.add(
                "the spec declares no coordinates; add a 'coordinates' section", root.loc
            )
        # A planar spec's bodies and gravity are physics enough (a free double pendulum).
        if not elements and not equations and not bodies and not self.errors.errors:
            self.errors.add(
                "the spec has neither elements nor equations; add an 'elements' "
                "or an 'equations' section",
                root.loc,
            )
        description = self.text(top.get("description"), "description")
        objective = self.text(top.get("objective"), "objective")
        includes = self.text_list(boundary_map.get("includes"), "boundary includes")
        excludes = self.text_list(boundary_map.get("excludes"), "boundary excludes")
        assumptions = self.text_list(top.get("assumptions"), "assumptions")
        if self.errors.errors:
            raise ErrorList(self.errors.errors)
        return Spec(
            name=name,
            file=self.file,
            description=description,
            domain=cast(Domain, domain),  # checked against DOMAINS above
            objective=objective,
            includes=includes,
            excludes=excludes,
            assumptions=assumptions,
            parameters=parameters,
            inputs=inputs,
            disturbances=disturbances,
            references=references,
            coordinates=coordinates,
            elements=elements,
            equations=equations,
            outputs=outputs,
            state_names=state_names,
            method=method,
            variables=variables,
            mistakes=mistakes,
            check_states=check_states,
            check_numbers=check_numbers,
            drawing_ground=drawing_ground,
            bodies=bodies,
            gravity=gravity,
            namespace=self.namespace,
            latex_names=tuple(sorted(self.latex_names.items())),
        )

    def coordinates(
        self, node: YNode | None, domain: str, planar: bool = False
    ) -> tuple[Coordinate, ...]:
        declared = self.entries(node, "coordinates")
        for name, _, _ in declared:
            self.namespace.add(name, signal_entry("coordinate", name, MAX_DERIVATIVE))
        # An inertia may depend on the bodies' positions (m r^2 with a coordinate r).
        positions = self.parameter_namespace().with_entries(
            {other: signal_entry("coordinate", other, 0) for other, _, _ in declared}
        )
        result = []
        for name, loc, fields in declared:
            inertia = None
            if "inertia" in fields:
                inertia = self.expression(fields["inertia"], positions, f"the inertia of '{name}'")
                if inertia is not None and (inertia.is_zero or inertia.is_negative):
                    self.errors.add(
                        f"the inertia of '{name}' is {inertia}; an inertia must be "
                        "positive (leave 'inertia' out for a massless point)",
                        fields["inertia"].loc,
                    )
            velocity = self.text(fields.get("velocity"), "velocity")
            if velocity and self.declare(velocity, "velocity of " + name, fields["velocity"].loc):
                self.namespace.add(
                    velocity,
                    signal_entry("coordinate", velocity, MAX_DERIVATIVE, base=name, order=1),
                )
            own_domain = self.text(fields.get("domain"), "domain") or (
                domain if domain in ("translational", "rotational", "electrical") else "generic"
            )
            positive = self.text(fields.get("positive"), "positive")
            direction = None
            if positive and own_domain != "electrical" and not planar:
                # A circuit coordinate's sense is its elements' node order, a planar one's the
                # bodies' geometry: there the text is a caption.
                problem = direction_error(name, positive, own_domain)
                if problem:
                    self.errors.add(problem, fields["positive"].loc)
                    self.unreadable.add(name)
                direction = read_direction(positive)
            result.append(
                Coordinate(
                    name,
                    "coordinate",
                    self.text(fields.get("description"), "description"),
                    self.text(fields.get("unit"), "unit") or _DEFAULT_UNITS.get(own_domain, ""),
                    loc,
                    body=self.text(fields.get("body"), "body"),
                    positive=positive,
                    direction=direction,
                    inertia=inertia,
                    momentum=self.flag(fields, "momentum", False),
                    velocity=velocity,
                    domain=cast(Domain, own_domain),  # a choice of the coordinate's schema
                    range=self.coordinate_range(name, fields.get("range")),
                )
            )
        return tuple(result)

    def coordinate_range(self, name: str, node: YNode | None) -> str:
        """'positive' when the coordinate is declared never zero or negative, else 'any'."""
        text = self.text(node, "range") or "any"
        if text in ("any", "positive"):
            return text
        assert node is not None
        self.errors.add(
            f"the range of '{name}' is '{text}'; use 'positive' (never zero or negative, as a "
            "distance from a pivot) or 'any' (the default)",
            node.loc,
        )
        return "any"

    def planar_coordinates(self, coordinates: tuple[Coordinate, ...], node: YNode | None) -> None:
        """In a planar spec the bodies carry the inertia, not the coordinates."""
        assert node is not None
        for coordinate in coordinates:
            entry = node.value[coordinate.name] if isinstance(node.value, dict) else None
            if entry is not None and isinstance(entry.value, dict) and "inertia" in entry.value:
                self.errors.add(
                    f"coordinate '{coordinate.name}' has an inertia, but in a spec with "
                    "'bodies' the bodies carry mass and inertia: move it to a body",
                    entry.value["inertia"].loc,
                )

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

    def outputs(
        self, node: YNode | None, coordinates: tuple[Coordinate, ...]
    ) -> tuple[Output, ...]:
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
            if str(value_node.raw).strip() == name and self.namespace.get(name) is None:
                # the output's name took the place of the quantity it meant (a node's v_out)
                self.errors.add(
                    f"output '{name}' is defined as itself; to output the quantity {name} (a "
                    f"node voltage), give the output another name (y: {{value: {name}}})",
                    value_node.loc,
                )
                continue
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

    def check_options(self, node: YNode | None) -> tuple[str, str]:
        """check: {states: fixed, numbers: symbols}: how answers to this spec are graded."""
        options = self.mapping(node, "check")
        if node is None or not options:
            return "free", "values"
        self.check_keys(node, CHECK_FIELDS, "check")
        chosen = []
        for key in CHECK_FIELDS:
            value = self.text(options.get(key.name), f"check {key.name}") or key.choices[0]
            if value not in key.choices:
                self.errors.add(
                    f"unknown check {key.name} '{value}'; use {' or '.join(key.choices)}",
                    options[key.name].loc,
                )
                value = key.choices[0]
            chosen.append(value)
        return chosen[0], chosen[1]

    def drawing_options(self, node: YNode | None) -> str:
        """drawing: {ground: below}: where modelgen draw puts the ground ("" for its choice)."""
        options = self.mapping(node, "drawing")
        if node is None or not options:
            return ""
        self.check_keys(node, DRAWING_FIELDS, "drawing")
        key = DRAWING_FIELDS[0]
        value = self.text(options.get(key.name), f"drawing {key.name}")
        if value and value not in key.choices:
            self.errors.add(
                f"unknown drawing {key.name} '{value}'; use {' or '.join(key.choices)}",
                options[key.name].loc,
            )
            return ""
        return value

    def mistakes(self, node: YNode | None) -> tuple[Mistake, ...]:
        """Anticipated mistakes; their answers are parsed by check, against the model."""
        if node is None or node.value is None:
            return ()
        if not isinstance(node.value, list):
            self.errors.add(
                f"mistakes must be a list of {{answer, feedback}}, not {node.kind()}", node.loc
            )
            return ()
        result = []
        for item in node.value:
            if not isinstance(item.value, dict):
                self.errors.add("each mistake is a mapping with 'answer' and 'feedback'", item.loc)
                continue
            self.check_keys(item, MISTAKE_FIELDS, "a mistake")
            fields = item.value
            kind = self.text(fields.get("kind"), "kind")
            if kind and kind not in MISTAKE_KINDS:
                self.errors.add(
                    f"unknown kind '{kind}'{did_you_mean(kind, MISTAKE_KINDS)}; use "
                    f"one of {', '.join(MISTAKE_KINDS)}",
                    fields["kind"].loc,
                )
            missing = [key for key in ("answer", "feedback") if key not in fields]
            for key in missing:
                self.errors.add(f"a mistake needs '{key}'", item.loc)
            if not missing:
                answer = fields["answer"]
                result.append(
                    Mistake(
                        self.text(answer, "answer"),
                        self.text(fields["feedback"], "feedback"),
                        kind,
                        answer.text_start,
                    )
                )
        return tuple(result)

    def check_references(self, references: tuple[Signal, ...], outputs: tuple[Output, ...]) -> None:
        output_names = {o.name for o in outputs}
        for reference in references:
            if reference.tracks and reference.tracks not in output_names:
                self.errors.add(
                    f"reference '{reference.name}' tracks '{reference.tracks}', "
                    f"which is not an output"
                    f"{did_you_mean(reference.tracks, output_names)}",
                    reference.loc,
                )


def quantity_roles(spec: Spec) -> list[Quantity]:
    """Every declared quantity in Table 1 order (for the roles table)."""
    return [*spec.references, *spec.inputs, *spec.disturbances, *spec.parameters]
