"""The student's state variables: names and definitions ("x1 = q, x2 = q'", or the spec's
convention), what each state's derivative must be, and the model re-expressed in them.

A definition z = e(q, q', u, ...) turns a state equation z' = F(z, u) into a claim about the
model: F(e) must equal d/dt e along the model's solutions. That check needs no inverse; the
inverse (when e is affine in q, q') only serves to name the faults in the student's states.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace

import sympy

from modelgen.check.numeric import Sampler, atoms_of, evaluate
from modelgen.check.read.answers import Answer
from modelgen.check.read.parse import build, item_error, split_list, sub_answer, tree
from modelgen.check.reference import Reference, Role
from modelgen.check.verdict import CORRECT, DIFFERENT_STATES, Fault, Result, joined
from modelgen.errors import ExprError
from modelgen.expr import symbols
from modelgen.expr.namespace import RESERVED, Entry, Namespace
from modelgen.expr.syntax import Call, Name

MAX_SYMBOLIC_STATES = 8  # inverse and determinant done symbolically up to this many states


@dataclass(frozen=True)
class StudentState:
    name: str
    symbol: sympy.Symbol  # z
    rate: sympy.Symbol  # z'
    definition: sympy.Expr  # e, in the model's variables


@dataclass(frozen=True)
class Frame:
    ref: Reference  # the reference with the student's state names as signals
    states: tuple[StudentState, ...]
    explicit: bool  # the student defined them (else: the spec's convention)
    same_as_spec: bool
    namespace: Namespace
    to_model: dict[sympy.Symbol, sympy.Expr]  # z -> e
    expected: tuple[sympy.Expr, ...]  # d/dt e_i, in the model's variables
    to_states: dict[sympy.Symbol, sympy.Expr] | None  # q, q' -> expressions of z (affine e)
    # The student named states of their own (z1' = ...) without defining them: what they stand
    # for is found from the answer (a different state choice), not taken from the spec.
    renamed: bool = False

    def in_states(self, expr: sympy.Expr) -> sympy.Expr | None:
        return None if self.to_states is None else expr.xreplace(self.to_states)

    def definitions_text(self) -> str:
        return ", ".join(self.ref.show_equal(s.name, s.definition) for s in self.states)


def convention_text(ref: Reference) -> str:
    return ", ".join(ref.show_equal(s.name, s.meaning) for s in ref.model.state_space.states)


def time_derivative(ref: Reference, expr: sympy.Expr) -> sympy.Expr:
    """d/dt of an expression of the model's variables, along the model's solutions."""
    total = sympy.diff(expr, symbols.t)
    for meaning, rate in zip(ref.meanings, ref.f):
        total += sympy.diff(expr, meaning) * rate
    for atom in expr.free_symbols:
        if ref.is_signal(atom) and atom not in ref.meanings:
            base, order = symbols.split_derivative(atom)
            total += sympy.diff(expr, atom) * symbols.signal(base, order + 1)
    return total


def frame(ref: Reference, answer: Answer | None) -> tuple[Frame, Result | None]:
    """The student's states, and the grading of their definitions when they gave them."""
    if answer is None:
        return convention(ref), None
    states, result = definitions(ref, answer)
    if states is None:
        return convention(ref), result
    return make_frame(ref, states, explicit=True), result


def convention(ref: Reference) -> Frame:
    states = tuple(
        StudentState(s.name, s.symbol, symbols.signal(s.name, 1), s.meaning)
        for s in ref.model.state_space.states
    )
    return make_frame(ref, states, explicit=False)


def named(ref: Reference, answers: list[Answer]) -> Frame | None:
    """State equations in names of the student's own (z1' = z2, z2' = ...), given without
    definitions: the spec's states under those names, in name order; None when the answers use
    the spec's names (or do not name exactly one new state each)."""
    n = len(ref.meanings)
    if len(answers) != n or not n:
        return None
    known = ref.known_names()
    own = {s.name for s in ref.model.state_space.states}
    names: list[str] = []
    for answer in answers:
        try:
            node = tree(answer, known, "equation")
        except ExprError:
            return None
        left = getattr(node, "left", None)
        if not isinstance(left, Name) or left.primes != 1:
            return None
        name = left.name
        if re.sub(r"_(?=\d+\Z)", "", name) in own:
            return None  # x_1 is the spec's x1, written as LaTeX writes it
        if name in RESERVED or name in names:
            return None
        names.append(name)
    if all(ref.namespace.get(name) is not None for name in names):
        return quantities(ref, names)
    if any(ref.namespace.get(name) is not None for name in names):
        return None
    ordered = sorted(
        names,
        key=lambda name: [
            (0, int(part), "") if part.isdigit() else (1, 0, part)
            for part in re.split(r"(\d+)", name)
        ],
    )
    states = tuple(
        StudentState(name, symbols.signal(name), symbols.signal(name, 1), meaning)
        for name, meaning in zip(ordered, ref.meanings)
    )
    return make_frame(ref, states, explicit=False, renamed=True)


def quantities(ref: Reference, names: list[str]) -> Frame | None:
    """State equations in the model's own quantities (v_C' = i_L/C, h_T1' = ...; in a circuit
    in charges, v_C1' = i_L1/C): those quantities are the states, in the spec's order when they
    are the spec's states (Nise writes them so); None when they are not a valid choice."""
    values: list[sympy.Expr] = []
    for name in names:
        entry = ref.namespace.get(name)
        if entry is None or entry.kind in ("parameter", "input", "disturbance", "state"):
            return None
        value = ref.normalise(entry.value)
        if not ref.is_signal(entry.value) or value in values:
            return None
        values.append(value)
    meanings = list(ref.meanings)
    if set(values) == set(meanings):
        names = [names[values.index(m)] for m in meanings]
        values = meanings
    states = [
        StudentState(name, symbols.signal(name), symbols.signal(name, 1), value)
        for name, value in zip(names, values)
    ]
    if _validity(ref, states):
        return None
    return make_frame(ref, tuple(states), explicit=values != meanings)


def make_frame(
    ref: Reference, states: tuple[StudentState, ...], explicit: bool, renamed: bool = False
) -> Frame:
    entries = {s.name: Entry("state", s.symbol, s.name, 0, 1) for s in states}
    namespace = ref.namespace.with_entries(entries)
    # A state named as a quantity of the model (v_C1 = q_e/C) is that state in the answer,
    # not the quantity's value in the model's variables.
    rates = {
        key: value
        for key, value in ref.rates.items()
        if not any(key in (s.symbol, s.rate) for s in states)
    }
    extended = replace(
        ref,
        signals=ref.signals | {s.name for s in states},
        roles=_state_roles(ref, states),
        rates=rates,
    )
    to_model = {s.symbol: s.definition for s in states}
    expected = tuple(time_derivative(ref, s.definition) for s in states)
    same = [s.definition for s in states] == list(ref.meanings)
    return Frame(
        extended,
        states,
        explicit,
        same,
        namespace,
        to_model,
        expected,
        _inverse(ref, states),
        renamed,
    )


def _state_roles(ref: Reference, states: tuple[StudentState, ...]) -> dict[sympy.Expr, Role]:
    roles = dict(ref.roles)
    for state in states:
        role = ref.roles.get(state.definition)
        if role is not None:
            roles[state.symbol] = role
    return roles


def _inverse(
    ref: Reference, states: tuple[StudentState, ...]
) -> dict[sympy.Symbol, sympy.Expr] | None:
    """q, q' as expressions of the student's states, when the definitions are affine."""
    meanings = list(ref.meanings)
    if [s.definition for s in states] == meanings:
        return {m: s.symbol for m, s in zip(meanings, states)}
    n = len(meanings)
    if n > MAX_SYMBOLIC_STATES:
        return None
    jacobian = sympy.Matrix(n, n, lambda i, j: sympy.diff(states[i].definition, meanings[j]))
    if any(entry.free_symbols & set(meanings) for entry in jacobian):
        return None
    offset = sympy.Matrix([s.definition for s in states]) - jacobian * sympy.Matrix(meanings)
    try:
        solved = jacobian.LUsolve(sympy.Matrix([s.symbol for s in states]) - offset)
    except (ValueError, ZeroDivisionError):
        return None
    return {m: sympy.cancel(v) for m, v in zip(meanings, solved)}


def definitions(ref: Reference, answer: Answer) -> tuple[tuple[StudentState, ...] | None, Result]:
    """Read "x1 = q, x2 = q'" and judge whether it is a valid choice of states."""
    known = set(ref.known_names()) | {s.name for s in ref.model.state_space.states}
    states: list[StudentState] = []
    for item, offset in split_list(answer):
        part, text = sub_answer(answer, item, offset)
        node = tree(part, known, "equation", text)
        left = getattr(node, "left", None)
        if isinstance(left, Call) and _timed(left):
            left = Name(left.start, left.end, left.function)  # x1(t) = q(t)
        name = getattr(left, "name", None)
        if name is None or getattr(left, "primes", None):
            raise item_error(
                answer, "each definition names a state, as in x1 = q", offset, len(item)
            )
        if name in RESERVED:
            raise item_error(
                answer,
                f"'{name}' is reserved ({'the time' if name == 't' else 'a word of the parser'})"
                "; choose another name for the state, as in x1 = q",
                offset,
                len(item),
            )
        entry = ref.namespace.get(name)
        if entry is not None and entry.kind in ("parameter", "input", "disturbance"):
            raise item_error(
                answer,
                f"'{name}' is a {entry.kind}; choose another name for the state",
                offset,
                len(item),
            )
        if any(s.name == name for s in states):
            raise item_error(answer, f"state '{name}' is defined twice", offset, len(item))
        value = build(part, node.right, ref.namespace, ref, text)  # type: ignore[attr-defined]
        states.append(StudentState(name, symbols.signal(name), symbols.signal(name, 1), value))
    faults = _validity(ref, states)
    result_kind = answer.kind
    if faults:
        # Answers in states that are not states cannot be graded: no verdict is better than a
        # confident one in the spec's states (x1' = x2 "correct" after x1 = q, x2 = q).
        raise item_error(
            answer,
            f"{joined(faults)}; define {len(ref.meanings)} independent states, as "
            f"{convention_text(ref)}",
            0,
            len(answer.text),
        )
    chosen = tuple(states)
    same = [s.definition for s in chosen] == list(ref.meanings)
    if same:
        return chosen, Result(
            answer.label, result_kind, answer.text, CORRECT, "correct: the spec's choice of states"
        )
    return chosen, Result(
        answer.label,
        result_kind,
        answer.text,
        DIFFERENT_STATES,
        f"a valid choice of states, different from the spec's ({convention_text(ref)})",
    )


def _timed(call: Call) -> bool:
    return len(call.args) == 1 and isinstance(call.args[0], Name) and call.args[0].name == "t"


def _validity(ref: Reference, states: list[StudentState]) -> list[Fault]:
    n = len(ref.meanings)
    meanings = set(ref.meanings)
    allowed = meanings | set(ref.model.state_space.inputs) | set(ref.model.state_space.disturbances)
    faults = []
    if len(states) != n:
        faults.append(
            Fault(
                "invalid_definitions",
                f"the model has {n} state"
                f"{'s' if n != 1 else ''} (order {n}); you defined {len(states)}",
            )
        )
    for state in states:
        stray = sorted(
            (s for s in state.definition.free_symbols if ref.is_signal(s) and s not in allowed),
            key=lambda s: s.name,
        )
        if stray:
            faults.append(
                Fault(
                    "invalid_definitions",
                    f"{ref.show_equal(state.name, state.definition)} is not a state: states are made "
                    f"of {', '.join(ref.show(m) for m in ref.meanings)}, not "
                    f"{ref.show(stray[0])}",
                )
            )
    if faults:
        return faults
    jacobian = sympy.Matrix(n, n, lambda i, j: sympy.diff(states[i].definition, ref.meanings[j]))
    point = Sampler(ref.is_signal).draws(atoms_of(list(jacobian)), 1, 1)[0][0]
    determinant = evaluate(jacobian.xreplace(point).det(), point) if n else sympy.Float(1)
    if determinant is not None and abs(determinant) < 1e-12:
        faults.append(
            Fault(
                "invalid_definitions",
                f"the states {', '.join(s.name for s in states)}"
                " are not independent: they do not determine "
                f"{', '.join(ref.show(m) for m in ref.meanings)}",
            )
        )
    return faults
