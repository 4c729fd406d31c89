"""Spec generators for the benchmarks: an N-body spring-damper chain and an N-section RLC ladder,
each the text of a valid modelgen spec file (the same systems ``peers.py`` builds for its peers)."""

from __future__ import annotations

import json
import os
from typing import Any

# Why plain string building rather than yaml.dump: the output must be byte-identical run to run
# and readable, with one flow-style mapping per element like the bundled models.


def chain_yaml(n: int) -> str:
    """Bodies x1..xn; body i is tied to body i-1 by spring k_i and damper b_i (body 1 to ground);
    force F acts on body n; the output is the last body's position."""
    if n < 1:
        raise ValueError("a chain needs at least one body")
    lines = [
        f"name: chain_{n}",
        f'description: "{n}-body spring-damper chain, force on the last body"',
        "domain: translational",
        "parameters:",
    ]
    for i in range(1, n + 1):
        lines += [
            f"  m{i}: {{description: mass {i}, unit: kg}}",
            f"  k{i}: {{description: stiffness {i}, unit: N/m}}",
            f"  b{i}: {{description: damping {i}, unit: N*s/m}}",
        ]
    lines += ["inputs:", "  F: {description: force on the last body, unit: N}", "coordinates:"]
    lines += [
        f"  x{i}: {{body: body {i}, inertia: m{i}, description: displacement of body {i}, "
        "positive: right}"
        for i in range(1, n + 1)
    ]
    lines.append("elements:")
    for i in range(1, n + 1):
        other = f"x{i - 1}" if i > 1 else "ground"
        lines += [
            f"  - {{type: spring, k: k{i}, between: [x{i}, {other}]}}",
            f"  - {{type: damper, b: b{i}, between: [x{i}, {other}]}}",
        ]
    lines += [
        f"  - {{type: force, value: F, on: x{n}}}",
        "outputs:",
        f"  y: {{value: x{n}, description: position of the last body}}",
    ]
    return "\n".join(lines) + "\n"


def ladder_yaml(n: int) -> str:
    """Section i runs n{i-1} -R_i- m{i} -L_i- n{i}, with C_i from n{i} to ground; the voltage
    source V1 drives n0; the output is the last capacitor's voltage (Kirchhoff's loop law)."""
    if n < 1:
        raise ValueError("a ladder needs at least one section")
    lines = [
        f"name: rlc_ladder_{n}",
        f'description: "{n}-section RLC ladder (series R and L, shunt C)"',
        "domain: electrical",
        "parameters:",
    ]
    for i in range(1, n + 1):
        lines += [
            f"  R{i}: {{description: resistance {i}, unit: ohm}}",
            f"  L{i}: {{description: inductance {i}, unit: H}}",
            f"  C{i}: {{description: capacitance {i}, unit: F}}",
        ]
    lines += [
        "inputs:",
        "  v: {description: source voltage, unit: V}",
        "elements:",
        "  - {type: voltage_source, name: V1, value: v, between: [n0, ground]}",
    ]
    for i in range(1, n + 1):
        lines += [
            f"  - {{type: resistor, name: R{i}, R: R{i}, between: [n{i - 1}, m{i}]}}",
            f"  - {{type: inductor, name: L{i}, L: L{i}, between: [m{i}, n{i}]}}",
            f"  - {{type: capacitor, name: C{i}, C: C{i}, between: [n{i}, ground]}}",
        ]
    lines += ["outputs:", f"  y: {{value: v_C{n}, description: output voltage}}"]
    return "\n".join(lines) + "\n"


def write_spec(folder: str, kind: str, n: int) -> str:
    """Write the ``kind`` ('chain' or 'ladder') spec of size n into folder; return its path."""
    text = {"chain": chain_yaml, "ladder": ladder_yaml}[kind](n)
    path = os.path.join(folder, f"{kind}_{n}.yaml")
    with open(path, "w", encoding="utf-8", newline="\n") as stream:
        stream.write(text)
    return path


# Answers to the mass-spring-damper (models/mass_spring_damper.yaml), each with whether it is
# right: the correct forms a student writes (plain, solved for q'', LaTeX) and the typical
# mistakes (a sign error, a missing term, swapped derivatives, a wrong order or class).
MSD_ANSWERS: dict[str, tuple[tuple[str, bool], ...]] = {
    "ode": (
        ("m*q'' + b*q' + k*q = u + d", True),
        ("q'' = (u + d - b*q' - k*q)/m", True),
        ("m \\ddot{q} + b \\dot{q} + k q = u + d", True),
        ("m*q'' + b*q' - k*q = u + d", False),
        ("m*q'' + k*q = u + d", False),
        ("m*q'' + b*q' + k*q = u", False),
        ("m*q'' + b*q + k*q' = u + d", False),
    ),
    "A": (
        ("[[0, 1], [-k/m, -b/m]]", True),
        ("[[0, 1], [k/m, -b/m]]", False),
        ("[[0, 1], [-k, -b]]", False),
        ("[[1, 0], [-k/m, -b/m]]", False),
    ),
    "B": (("[[0], [1/m]]", True), ("[[1/m], [0]]", False), ("[[0], [1]]", False)),
    "classification": (
        ("LTI", True),
        ("linear, time-invariant", True),
        ("nonlinear, time-invariant", False),
        ("linear, time-varying", False),
    ),
    "order": (("2", True), ("second", True), ("1", False), ("3", False)),
    "initial_conditions": (("q(0), q'(0)", True), ("q(0)", False), ("q(0), q'(0), q''(0)", False)),
    "output": (("y = x1", True), ("y = x2", False)),
}
_ALWAYS = ("ode", "A", "classification", "order")
_FIFTH = ("B", "initial_conditions", "output")


def write_submissions(folder: str, count: int, seed: int = 8) -> dict[str, dict[str, bool]]:
    """Write ``count`` answers files of 5 answers each to the mass-spring-damper into folder;
    return, per file name, whether each answer kind is right. About 60% of answers are right."""
    import random

    import yaml

    rng = random.Random(seed)  # a fixed seed: the same submissions on every run
    expected: dict[str, dict[str, bool]] = {}
    for index in range(count):
        kinds = (*_ALWAYS, _FIFTH[index % len(_FIFTH)])
        answers: dict[str, str] = {}
        truth: dict[str, bool] = {}
        for kind in kinds:
            pool = MSD_ANSWERS[kind]
            right = [item for item in pool if item[1]]
            wrong = [item for item in pool if not item[1]]
            text, ok = rng.choice(right if rng.random() < 0.6 else wrong)
            answers[kind] = text
            truth[kind] = ok
        name = f"student_{index:04d}.yaml"
        with open(os.path.join(folder, name), "w", encoding="utf-8", newline="\n") as stream:
            stream.write(
                yaml.safe_dump(
                    {"student": f"s{index:04d}", **answers}, sort_keys=False, allow_unicode=True
                )
            )
        expected[name] = truth
    return expected


# --- what the generated specs must give (the runner checks every result it times) ----------


def _nonzeros(matrix: Any) -> tuple[tuple[int, int], dict[tuple[int, int], str]]:
    """A JSON matrix, dense (rows of strings) or sparse ({shape, nonzeros}), as shape and
    nonzero entries."""
    if isinstance(matrix, dict):
        entries = {(i, j): value for i, j, value in matrix["nonzeros"]}
        return (matrix["shape"][0], matrix["shape"][1]), entries
    entries = {
        (i, j): value for i, row in enumerate(matrix) for j, value in enumerate(row) if value != "0"
    }
    return (len(matrix), len(matrix[0]) if matrix else 0), entries


def _state_space(
    path: str, n: int, a_nonzeros: int, b: dict[tuple[int, int], str], c: dict[tuple[int, int], str]
) -> None:
    """A (2n x 2n, with x_odd' = x_even and ``a_nonzeros`` nonzeros), B, C as given, D = 0."""
    with open(path, encoding="utf-8") as stream:
        form = json.load(stream)["state_space"]
    shape, got = _nonzeros(form["A"])
    assert shape == (2 * n, 2 * n), f"A is {shape}, not {2 * n}x{2 * n}"
    assert len(got) == a_nonzeros, f"A has {len(got)} nonzeros, not {a_nonzeros}"
    assert all(got.get((2 * i, 2 * i + 1)) == "1" for i in range(n)), "A lacks x_odd' = x_even"
    for name, want, rows, cols in (("B", b, 2 * n, 1), ("C", c, 1, 2 * n), ("D", {}, 1, 1)):
        shape, got = _nonzeros(form[name])
        assert shape == (rows, cols) and got == want, f"{name} is {shape}: {got}"


def check_chain_json(path: str, n: int) -> None:
    """The chain's A: the n rows x_odd' = x_even, and per body its own k and b (2), the
    previous body's (2, not body 1) and the next one's (2, not body n): 7n - 4 nonzeros;
    B = e_2n / m_n (F on the last body); y = x_n."""
    _state_space(path, n, 7 * n - 4, {(2 * n - 1, 0): f"1/m{n}"}, {(0, 2 * n - 2): "1"})


def check_ladder_json(path: str, n: int) -> None:
    """The ladder in mesh charges: A has the n rows q_i' = x_even, and per mesh its own charge
    and current terms (2) and the neighbouring meshes' charges (2, not at the ends): 5n - 2
    nonzeros; B = e_2 / L1 (the source is in mesh 1); y = q_n / C_n."""
    _state_space(path, n, 5 * n - 2, {(1, 0): "1/L1"}, {(0, 2 * n - 2): f"1/C{n}"})


def check_chain_latex(path: str, n: int) -> None:
    """The LaTeX holds the ODE of the last body and its state equation."""
    with open(path, encoding="utf-8") as stream:
        text = stream.read()
    assert f"m_{{{n}}} \\ddot{{x}}_{{{n}}}" in text, f"no ODE of body {n}"
    # States are z1, z2, ... when the coordinates already take x1 ... xN (default_state_names).
    assert f"\\dot{{z}}_{{{2 * n}}} &=" in text, f"no state equation of z{2 * n}"


def check_grades(path: str, expected: dict[str, dict[str, bool]]) -> None:
    """Every answer of every submission got the verdict it was generated with."""
    with open(path, encoding="utf-8") as stream:
        report = json.load(stream)
    seen = 0
    for submission in report["submissions"]:
        name = os.path.basename(submission["source"])
        assert submission["error"] is None, f"{name}: {submission['error']}"
        truth = expected[name]
        got = {a["kind"]: a["verdict"] == "correct" for a in submission["answers"]}
        assert got == truth, f"{name}: graded {got}, expected {truth}"
        seen += 1
    assert seen == len(expected), f"{seen} of {len(expected)} submissions graded"


def imports_sympy(importtime: str) -> bool:
    """Whether ``python -X importtime`` output lists the sympy package."""
    return any(line.rsplit("|", 1)[-1].strip() == "sympy" for line in importtime.splitlines())


# --- a class for `modelgen grade` (issue 17) -------------------------------------------------
GRADE_ITEMS = (
    "ode",
    "state",
    "output",
    "A",
    "B",
    "C",
    "D",
    "classification",
    "order",
    "initial_conditions",
)
_STATE_PAIRS: tuple[tuple[tuple[str, str], float], ...] = (
    (("x1' = x2", "x2' = (u + d - b*x2 - k*x1)/m"), 1.0),
    (("x1' = x2", "x2' = -k/m*x1 - b/m*x2 + u/m + d/m"), 1.0),
    (("x1' = x2", "x2' = (u + d - b*x2 + k*x1)/m"), 0.5),
    (("x1' = x1", "x2' = (u + d - b*x2 - k*x1)/m"), 0.5),
)
_MORE: dict[str, tuple[tuple[str, bool], ...]] = {
    "C": (("[[1, 0]]", True), ("[[0, 1]]", False)),
    "D": (("[[0]]", True), ("[[1]]", False)),
}


def write_class(folder: str, count: int, seed: int = 17) -> tuple[str, dict[str, list[float]]]:
    """An assignment of 10 one-point items on the mass-spring-damper and ``count`` students
    answering all ten (about 60% right); return the assignment's path and, per student, the
    points each item must earn."""
    import random

    import yaml

    assignment = os.path.join(folder, "assignment.yaml")
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    spec = os.path.join(root, "models", "mass_spring_damper.yaml")
    with open(assignment, "w", encoding="utf-8") as stream:
        yaml.safe_dump(
            {
                "title": "bench",
                "problems": {"msd": {"spec": spec, "items": dict.fromkeys(GRADE_ITEMS, 1)}},
            },
            stream,
            sort_keys=False,
        )
    students = os.path.join(folder, "class")
    os.mkdir(students)
    rng = random.Random(seed)
    pools = {**MSD_ANSWERS, **_MORE}
    expected: dict[str, list[float]] = {}
    for index in range(count):
        answers: dict[str, Any] = {}
        earned: list[float] = []
        for kind in GRADE_ITEMS:
            if kind == "state":
                pair, points = rng.choice(_STATE_PAIRS)
                answers[kind] = list(pair)
                earned.append(points)
                continue
            right = [item for item in pools[kind] if item[1]]
            wrong = [item for item in pools[kind] if not item[1]]
            text, ok = rng.choice(right if rng.random() < 0.6 else wrong)
            answers[kind] = text
            earned.append(1.0 if ok else 0.0)
        name = f"s{index:04d}"
        with open(os.path.join(students, f"{name}.yaml"), "w", encoding="utf-8") as stream:
            stream.write(yaml.safe_dump({"msd": answers}, sort_keys=False, allow_unicode=True))
        expected[name] = earned
    return assignment, expected


def check_gradebook(path: str, expected: dict[str, list[float]]) -> None:
    """The Canvas gradebook has one row per student with the points each item must earn."""
    import csv

    with open(path, encoding="utf-8", newline="") as stream:
        rows = list(csv.reader(stream))
    assert len(rows) == 2 + len(expected), f"{len(rows) - 2} rows for {len(expected)} students"
    assert rows[1][0].strip() == "Points Possible"
    for row in rows[2:]:
        want = expected[row[0]]
        got = [float(cell) for cell in row[5:-1]]
        assert got == want, f"{row[0]}: earned {got}, expected {want}"
        assert float(row[-1]) == sum(want), f"{row[0]}: total {row[-1]}"
