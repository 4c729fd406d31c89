"""Limiting cases (Lecture 2 §10): b = 0 puts a parameter to a value or an expression of the
other parameters before the model is analysed, e.g. the undamped oscillator.

``settings_map`` reads NAME=VALUE texts into the mapping the rest takes; ``source`` names where
the texts come from (the CLI passes its flag) and labels their errors.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import replace

import sympy

from modelgen.errors import ExprError, Location, SpecError, did_you_mean
from modelgen.expr.build import Builder, power_problem
from modelgen.expr.namespace import Namespace
from modelgen.expr.printer import to_display
from modelgen.expr.syntax import Equation, Name, Node, parse
from modelgen.laws.derivation import Derivation
from modelgen.spec.model import Parameter, Spec


def parameter_namespace(spec: Spec) -> Namespace:
    """The names a setting's value may use: the spec's parameters (and pi, t)."""
    return Namespace(
        {name: entry for name, entry in spec.namespace.entries.items() if entry.kind == "parameter"}
    )


def parse_setting(text: str, spec: Spec, option: str) -> tuple[Parameter, sympy.Expr]:
    """'b=0' -> (the parameter b, 0); the value is parsed by modelgen's own parser."""
    where = Location.whole(option)
    try:
        tree = parse(text, "equation")
    except ExprError as error:
        if "expected an equation" in error.message:
            raise SpecError(
                f"{option} takes NAME=VALUE (b=0, k=4*m), not '{text}'", where
            ) from None
        raise error.at(where) from None
    assert isinstance(tree, Equation)
    if not isinstance(tree.left, Name) or tree.left.primes:
        raise ExprError(
            f"{option} sets a parameter: write NAME=VALUE", text, tree.left.start, tree.left.end
        ).at(where)
    name = tree.left.name
    parameter = next((p for p in spec.parameters if p.name == name), None)
    if parameter is None:
        known = [p.name for p in spec.parameters]
        role = next(
            (
                q.role
                for q in (*spec.inputs, *spec.disturbances, *spec.coordinates)
                if q.name == name
            ),
            "",
        )
        article = "an" if role[:1] in ("a", "e", "i", "o", "u") else "a"
        reason = (
            f"'{name}' is {article} {role}, not a parameter"
            if role
            else f"unknown parameter '{name}'{did_you_mean(name, known)}"
        )
        raise ExprError(reason, text, tree.left.start, tree.left.end).at(where)
    if parameter.definition is not None and not parameter.time_varying:
        raise ExprError(
            f"'{name}' is defined by its value {to_display(parameter.definition)}; "
            "set the parameters it is made of",
            text,
            tree.left.start,
            tree.left.end,
        ).at(where)
    only_parameters(tree.right, text, spec, where)
    builder = Builder(text, parameter_namespace(spec))
    try:
        value = builder.build(tree.right)
    except ExprError as error:
        raise error.at(where) from None
    if value.has(sympy.zoo, sympy.nan, sympy.oo):
        raise ExprError("the value is undefined", text, tree.right.start, tree.right.end).at(where)
    if value.has(parameter.symbol):
        raise ExprError(
            f"the value of '{name}' may not use '{name}' itself",
            text,
            tree.right.start,
            tree.right.end,
        ).at(where)
    return parameter, value


def only_parameters(node: Node, text: str, spec: Spec, where: Location) -> None:
    """A value may use parameters, numbers, pi and t: name a declared signal and say so."""
    stack = [node]
    while stack:
        current = stack.pop()
        if isinstance(current, Name):
            entry = spec.namespace.get(current.name)
            if entry is not None and entry.kind != "parameter":
                article = "an" if entry.kind[:1] in "aeiou" else "a"
                raise ExprError(
                    f"'{current.name}' is {article} {entry.kind}; a value here may use "
                    "parameters, numbers, pi and t only",
                    text,
                    current.start,
                    current.end,
                ).at(where)
        for value in vars(current).values():
            if isinstance(value, Node):
                stack.append(value)
            elif isinstance(value, tuple):
                stack.extend(v for v in value if isinstance(v, Node))
                stack.extend(
                    w for v in value if isinstance(v, tuple) for w in v if isinstance(w, Node)
                )


def settings_map(spec: Spec, settings: Sequence[str], option: str) -> dict[sympy.Basic, sympy.Expr]:
    """Each NAME=VALUE of ``settings`` as parameter symbol -> value (``option`` labels errors)."""
    mapping: dict[sympy.Basic, sympy.Expr] = {}
    seen: set[str] = set()
    for text in settings:
        parameter, value = parse_setting(text, spec, option)
        if parameter.name in seen:
            raise SpecError(f"{option} gives '{parameter.name}' twice", Location.whole(option))
        seen.add(parameter.name)
        mapping[parameter.symbol] = value
    given = dict(mapping)
    # Settings may use each other (b=2*sqrt(k*m), k=4): apply them until nothing changes.
    for _ in range(len(mapping)):
        mapping = {key: value.xreplace(mapping) for key, value in mapping.items()}
    looped = [key for key, value in mapping.items() if value.has(*mapping)]
    if looped:
        raise SpecError(_cycle(given, looped[0]), Location.whole(option))
    return mapping


_UNDEFINED = (sympy.zoo, sympy.nan, sympy.oo, -sympy.oo)


def _cycle(given: Mapping[sympy.Basic, sympy.Expr], start: sympy.Basic) -> str:
    """The words for settings that refer to each other (b=k, k=b): no value is defined."""
    path = [start]
    while True:
        following = next(key for key in given if key != path[-1] and given[path[-1]].has(key))
        if following in path:
            loop = [*path[path.index(following) :], following]
            break
        path.append(following)
    names = [to_display(key) for key in loop]
    listed = ", ".join(f"'{name}'" for name in names[:-1])
    return (
        f"the values of {listed} refer to each other ({' -> '.join(names)}): a cycle, so no "
        "value is defined; give one of them a number"
    )


class ValueTooLarge(SpecError):
    """A value put in for a parameter makes an expression the parser would refuse to build."""


def check_bounds(
    exprs: Sequence[sympy.Expr],
    mapping: Mapping[sympy.Basic, sympy.Expr],
    division: bool = True,
) -> None:
    """Refuse values that make a power past the parser's bounds (n = 20000 in delta^n), before
    they are put in: the same limits as a number written in the text. With ``division`` False
    a zero to a negative power is left to the caller, which names the term and its equation."""
    keys = list(mapping)
    for expr in exprs:
        if not expr.has(*keys):
            continue
        for power in sorted(expr.atoms(sympy.Pow), key=sympy.default_sort_key):
            if not power.has(*keys):
                continue
            exponent = power.exp.xreplace(mapping)
            if not exponent.is_Number:
                continue
            base = power.base.xreplace(mapping)
            if not division and base.is_zero and exponent.is_negative:
                continue
            problem = power_problem(base, exponent)
            if problem is not None:
                names = ", ".join(
                    f"{to_display(k)} = {to_display(mapping[k])}" for k in keys if power.has(k)
                )
                raise ValueTooLarge(f"{names} in {to_display(power)}: {problem}")


def apply_settings(derivation: Derivation, mapping: Mapping[sympy.Basic, sympy.Expr]) -> Derivation:
    """The derivation with each parameter of ``mapping`` put to its value in its residuals,
    outputs and free-body forces (a force that becomes zero drops out of its balance)."""
    if not mapping:
        return derivation
    outputs = [e for _, e in derivation.outputs]
    check_bounds([*derivation.residuals, *outputs], mapping, division=False)

    # subs, not xreplace: m(t) is replaced as a whole, and the result re-evaluates (0*q' -> 0).
    def put(expr: sympy.Expr) -> sympy.Expr:
        return expr.subs(mapping) if expr.has(*mapping) else expr

    def shown(expr: sympy.Expr) -> sympy.Expr:
        # A step's term the setting leaves undefined (v_R/R at R = 0, eliminated from the
        # equations) is shown as written, never as zoo.
        value = put(expr)
        return expr if value.has(*_UNDEFINED) else value

    balances = tuple(
        replace(
            balance,
            inertia_term=shown(balance.inertia_term),
            forces=tuple(
                replace(force, value=shown(force.value))
                for force in balance.forces
                if not put(force.value).is_zero
            ),
        )
        for balance in derivation.balances
    )
    words = ", ".join(f"{to_display(key)} = {to_display(value)}" for key, value in mapping.items())
    residuals = tuple(put(r) for r in derivation.residuals)
    for unknown, before, after in zip(derivation.unknowns, derivation.residuals, residuals):
        if after.has(*_UNDEFINED):
            term = next((t for t in sympy.Add.make_args(before) if put(t).has(*_UNDEFINED)), before)
            raise SpecError(
                f"{words} makes {to_display(term)} undefined (a division by zero) in the "
                f"equation of {unknown}: that limiting case has no model; give a nonzero "
                "value or leave the parameter out",
                Location.whole("--set"),
            )
    check_bounds(outputs, mapping)
    return replace(
        derivation,
        residuals=residuals,
        outputs=tuple((name, put(expr)) for name, expr in derivation.outputs),
        balances=balances,
        notes=(*derivation.notes, f"limiting case: {words} (set before deriving)"),
    )


def parameter_values(
    spec: Spec, given: Mapping[sympy.Basic, sympy.Expr] | None = None
) -> dict[sympy.Basic, sympy.Expr]:
    """Numbers for parameters: the spec's nominal ``value``s, overridden by ``given`` (read by
    ``settings_map``; a value may use other parameters: b = 2 sqrt(k m))."""
    values: dict[sympy.Basic, sympy.Expr] = {
        p.symbol: sympy.Float(p.value, 15)
        for p in spec.parameters
        if p.value is not None and p.definition is None
    }
    values.update(given or {})
    for _ in range(len(values) + 1):
        values = {
            key: value.subs(values) if value.free_symbols else value
            for key, value in values.items()
        }
    return values


def unvalued(
    spec: Spec, values: Mapping[sympy.Basic, sympy.Expr], exprs: Sequence[sympy.Expr]
) -> list[str]:
    """The parameters the expressions use that still have no number."""
    names = []
    for parameter in spec.parameters:
        symbol = parameter.symbol
        used = any(expr.has(symbol) for expr in exprs)
        value = values.get(symbol)
        if used and (value is None or not value.is_number):
            names.append(parameter.name)
    return names
