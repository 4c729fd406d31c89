"""Issue 16, the property: random linear chains and ladders answered in random valid
formulations (scaled, rearranged, in an output's name, in the mesh charges before reduction)
are all correct; each single perturbation (one sign, one coefficient, one dropped term, one
added (t)) is wrong with the fault kind that matches it."""

from __future__ import annotations

import re
from functools import cache

import sympy
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from modelgen.api import build
from modelgen.check.checker import Checker
from modelgen.check.read.answers import from_options
from modelgen.expr.printer import to_text
from tests.ladder import ladder_yaml

PROPERTY = settings(max_examples=40, deadline=None, suppress_health_check=list(HealthCheck))
FAULT_OF = {
    "sign": "sign_error",
    "coefficient": "wrong_coefficient",
    "drop": "missing_term",
    "time": "time_dependence",
}


def chain_yaml(bodies: int) -> str:
    lines = ["name: chain", "domain: translational", "parameters:"]
    for i in range(1, bodies + 1):
        lines += [f"  m{i}: mass", f"  k{i}: stiffness", f"  b{i}: damping"]
    lines += ["inputs: {u: force}", "coordinates:"]
    lines += [f"  x{i}: {{body: body{i}, inertia: m{i}}}" for i in range(1, bodies + 1)]
    lines.append("elements:")
    for i in range(1, bodies + 1):
        other = "ground" if i == 1 else f"x{i - 1}"
        lines += [
            f"  - {{type: spring, k: k{i}, between: [x{i}, {other}]}}",
            f"  - {{type: damper, b: b{i}, between: [x{i}, {other}]}}",
        ]
    lines += [f"  - {{type: force, value: u, on: x{bodies}}}", "outputs:", f"  y: x{bodies}"]
    return "\n".join(lines) + "\n"


@cache
def checker(kind: str, size: int) -> Checker:
    import tempfile
    from pathlib import Path

    folder = Path(tempfile.mkdtemp(prefix="check-properties-"))
    spec = folder / f"{kind}{size}.yaml"
    spec.write_text(chain_yaml(size) if kind == "chain" else ladder_yaml(size), encoding="utf-8")
    return Checker(build(str(spec)), time_limit=None)


def model_residuals(kind: str, size: int) -> list[sympy.Expr]:
    """The chain's own equations; the ladder's Kirchhoff loops in its mesh charges (modelgen
    reduces those to capacitor charges and currents)."""
    model = checker(kind, size).ref.model
    if kind == "chain":
        return [ode.lhs_expr - ode.rhs_expr for ode in model.odes]
    balances = model.derivation.balances
    return [b.inertia_term - sum((f.value for f in b.forces), sympy.S.Zero) for b in balances]


def written(
    residual: sympy.Expr,
    scale: sympy.Expr,
    sides: list[bool],
    change: tuple[str, int] | None = None,
    parameters: frozenset[str] = frozenset(),
) -> str:
    """``residual = 0`` as text, each term scaled and put on the left (True) or right."""
    terms = list(sympy.Add.make_args(sympy.expand(residual * scale)))
    left, right = [], []
    for index, term in enumerate(terms):
        text = None
        if change is not None and index == change[1] % len(terms):
            what = change[0]
            if what == "drop":
                continue
            if what == "sign":
                term = -term
            elif what == "coefficient":
                term = 2 * term
            elif what == "time":
                names = sorted(s.name for s in term.free_symbols if s.name in parameters)
                if not names:
                    return ""
                text = re.sub(rf"\b{names[0]}\b", f"{names[0]}(t)", to_text(term), count=1)
        on_left = sides[index % len(sides)]
        shown = text if text is not None else to_text(term if on_left else -term)
        if text is not None and not on_left:
            shown = f"-({text})"
        (left if on_left else right).append(f"({shown})")
    return f"{' + '.join(left) or '0'} = {' + '.join(right) or '0'}"


def grade(kind: str, size: int, odes: list[str]):  # type: ignore[no-untyped-def]
    return checker(kind, size).check(from_options({"ode": odes})).results


scales = st.sampled_from([sympy.S.One, sympy.S.NegativeOne, sympy.Integer(3), sympy.Rational(1, 2)])
sides = st.lists(st.booleans(), min_size=1, max_size=6)
systems = st.sampled_from([("chain", 1), ("chain", 2), ("ladder", 1), ("ladder", 2)])


@PROPERTY
@given(systems, st.lists(scales, min_size=3, max_size=3), sides, st.randoms())
def test_valid_formulations_are_correct(system, factors, placed, chooser) -> None:  # type: ignore[no-untyped-def]
    kind, size = system
    residuals = model_residuals(kind, size)
    odes = [written(r, f, placed, None) for r, f in zip(residuals, factors)]
    if kind == "chain" and chooser.random() < 0.5:
        odes = [ode.replace(f"x{size}", "y") for ode in odes]  # the output's name for x_N
    chooser.shuffle(odes)
    results = grade(kind, size, odes)
    assert [(r.verdict, r.answer) for r in results if r.verdict != "correct"] == []


@PROPERTY
@given(
    systems,
    st.sampled_from(sorted(FAULT_OF)),
    st.integers(0, 20),
    st.integers(0, 5),
    sides,
)
def test_single_perturbation_is_wrong_with_its_fault(system, what, term, equation, placed) -> None:  # type: ignore[no-untyped-def]
    kind, size = system
    residuals = model_residuals(kind, size)
    which = equation % len(residuals)
    parameters = frozenset(p.name for p in checker(kind, size).ref.model.spec.parameters)
    odes = [
        written(r, sympy.S.One, placed, (what, term) if i == which else None, parameters)
        for i, r in enumerate(residuals)
    ]
    if not odes[which]:
        return  # no parameter in that term to write with (t)
    results = grade(kind, size, odes)
    perturbed = next(r for r in results if r.answer == odes[which])
    assert perturbed.verdict == "wrong", (odes, perturbed)
    assert FAULT_OF[what] in {f.kind for f in perturbed.faults}, (odes, perturbed.faults)
