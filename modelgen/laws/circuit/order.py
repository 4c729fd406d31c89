"""Why a circuit (or thermal or fluid network) has the order it has: its energy stores, less one
for each loop of capacitors (and voltage sources) and each cutset of inductors (and current
sources), read off the normal tree's fundamental loops."""

from __future__ import annotations

from collections.abc import Iterable

from modelgen.laws.circuit.graph import Branch, Circuit, Loop
from modelgen.laws.circuit.words import ELECTRICAL, words_of


def order_notes(circuit: Circuit, loops: list[Loop]) -> list[str]:
    """Why the circuit has the order it has: its energy stores, less one for each loop of
    capacitors (and voltage sources) and each cutset of inductors (and current sources)."""
    inductors, capacitors = len(circuit.of("L")), len(circuit.of("C"))
    words = words_of(circuit.branches[0].element)
    notes: list[str] = []
    for loop in loops:
        if loop.link.letter == "C":
            sources = any(b.letter == "V" for b, _ in loop.branches)
            notes.append(
                f"{_listing(b for b, _ in loop.branches)} form a loop of {words['C']}s"
                f"{' and ' + words['V'] + 's' if sources else ''}: {words['tie']} and the "
                "order drops by one"
            )
    cutsets: dict[int, list[Branch]] = {}
    for loop in loops:
        for branch, _ in loop.branches[1:]:
            if branch.letter == "L":
                cutsets.setdefault(branch.index, [branch]).append(loop.link)
    for index in sorted(cutsets):
        members = cutsets[index]
        notes.append(
            f"{_listing(members)} form a cutset of inductors"
            f"{' and current sources' if any(b.letter == 'I' for b in members) else ''}"
            ": KCL ties their currents, so one inductor current is not independent and "
            "the order drops by one"
        )
    drops = len(notes)
    order = inductors + capacitors - drops
    head = (
        f"the {words['network']} stores {words['stores']} in "
        f"{_count(inductors, words['L'])} and {_count(capacitors, words['C'])}"
        if words is ELECTRICAL or inductors
        else f"the {words['network']} stores {words['stores']} in {_count(capacitors, words['C'])}"
    )
    head += f"; {drops} of them {'is' if drops == 1 else 'are'} dependent (below)" if drops else ""
    return [f"{head}: its order is {order}", *notes]


def _count(n: int, word: str) -> str:
    return f"{n} {word}{'' if n == 1 else 's'}"


def _listing(branches: Iterable[Branch]) -> str:
    return ", ".join(b.name for b in sorted(branches, key=lambda b: b.index))
