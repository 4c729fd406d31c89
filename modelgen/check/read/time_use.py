"""Time dependence is part of an answer: b(t) on a constant parameter makes the equation
time-varying, and a time-varying parameter written without (t) makes it time-invariant
(Lecture 2, §7; Homework 3 is about exactly this). Signals may carry (t) or not."""

from __future__ import annotations

from modelgen.check.read.answers import Answer
from modelgen.check.read.parse import tree
from modelgen.check.reference import Reference
from modelgen.check.verdict import Fault
from modelgen.errors import ExprError
from modelgen.expr.syntax import Binary, Call, Equation, Matrix, Name, Node, Unary

KIND = "time_dependence"


def time_faults(ref: Reference, answer: Answer) -> list[Fault]:
    """One fault per parameter whose time dependence the answer gets wrong (first use each)."""
    if answer.from_spec:
        return []
    try:
        root = tree(answer, ref.known_names(), "equation" if "=" in answer.text else "expression")
    except ExprError:
        return []  # the answer's own reading reports what is unreadable
    defined = {p.name for p in ref.model.spec.parameters if p.definition is not None}
    faults: dict[str, Fault] = {}
    stack: list[Node] = [root]
    while stack:
        node = stack.pop()
        if isinstance(node, Call):
            entry = ref.namespace.get(node.function)
            timed = (
                len(node.args) == 1 and isinstance(node.args[0], Name) and node.args[0].name == "t"
            )
            if entry is not None and entry.kind == "parameter" and timed:
                if not entry.varying and node.function not in defined:
                    faults.setdefault(
                        node.function,
                        Fault(
                            KIND,
                            f"{ref.show_name(node.function)} is constant in this model; "
                            f"{ref.show_name(node.function, True)} makes the equation "
                            "time-varying",
                        ),
                    )
                continue
            stack.extend(reversed(node.args))
        elif isinstance(node, Name):
            entry = ref.namespace.get(node.name)
            if (
                entry is not None
                and entry.kind == "parameter"
                and entry.varying
                and not node.primes  # l' is the rate of l(t), written as a rate
                and node.name not in defined
            ):
                faults.setdefault(
                    node.name,
                    Fault(
                        KIND,
                        f"{ref.show_name(node.name)} varies with time here: "
                        f"{ref.show_name(node.name, True)}",
                    ),
                )
        elif isinstance(node, (Binary, Equation)):
            stack.extend((node.right, node.left))
        elif isinstance(node, Unary):
            stack.append(node.operand)
        elif isinstance(node, Matrix):
            stack.extend(cell for row in reversed(node.rows) for cell in reversed(row))
    return list(faults.values())
