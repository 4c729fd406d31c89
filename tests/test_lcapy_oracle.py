"""lcapy as an oracle (the bench extra; skipped without it): the node voltages and transfer
functions of circuits with op-amps, transformers, coupled coils and controlled sources equal
lcapy's, both evaluated exactly at the same rational parameter values and frequency."""

from __future__ import annotations

import warnings

import pytest
import sympy

from modelgen.api import model_of
from modelgen.spec.load import load_spec_tree
from modelgen.spec.yamltree import load_tree
from tests.conftest import model_path

lcapy = pytest.importorskip("lcapy")
pytestmark = pytest.mark.bench

S = sympy.Rational(7, 3)  # the frequency both transfer functions are evaluated at
VALUES = {
    "R": 3, "R1": 2, "R2": 5, "R3": 7, "Ri": 2, "Rf": 9, "RL": 4,
    "C": sympy.Rational(1, 2), "C1": sympy.Rational(1, 3), "C2": sympy.Rational(2, 5),
    "Cf": sympy.Rational(1, 7), "L1": 4, "L2": 9, "k": sympy.Rational(1, 2),
    "M": 3, "n": 3, "A": 11, "g": sympy.Rational(3, 4), "mu": 5, "r": 6, "beta": 2,
}  # fmt: skip


def ours(text: str) -> dict[str, sympy.Expr]:
    """Each node voltage over the input, C (sI - A)^-1 B + D, at S and VALUES."""
    model = model_of(load_spec_tree(load_tree(text, "circuit.yaml"), "circuit.yaml"))
    form = model.state_space
    meanings = [state.meaning for state in form.states]
    matrices = {k: v.dense() for k, v in form.matrices.items()}  # type: ignore[union-attr]
    resolvent = (S * sympy.eye(len(meanings)) - matrices["A"]).inv() * matrices["B"]
    result = {}
    for name, values in model.derivation.quantities.items():
        if not name.startswith("v_") or name[2:] not in _nodes(model):
            continue
        value = sympy.expand(values[0])
        row = sympy.Matrix([[value.coeff(m, 1) for m in meanings]])
        inputs = [value.coeff(u, 1) for u in form.inputs]
        result[name[2:]] = _numeric(row * resolvent + sympy.Matrix([inputs]))[0]
    for name in (n for n in _nodes(model) if f"v_{n}" not in model.derivation.quantities):
        state = next(i for i, m in enumerate(meanings) if m.name == f"v_{name}")
        result[name] = _numeric(resolvent)[state, 0]
    return result


def _nodes(model) -> set[str]:  # type: ignore[no-untyped-def]
    return {
        entry.base[2:]
        for entry in model.spec.namespace.entries.values()
        if entry.kind in ("node voltage", "coordinate") and entry.base.startswith("v_")
    } - {"in"}


def _numeric(expr):  # type: ignore[no-untyped-def]
    return expr.xreplace({s: VALUES[s.name] for s in expr.free_symbols if s.name in VALUES})


def theirs(netlist: str, nodes: dict[str, str], limit: str = "") -> dict[str, sympy.Expr]:
    """lcapy's node voltages for a unit (impulse) source: each is the transfer function."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        circuit = lcapy.Circuit(netlist)
        result = {}
        for ours_name, their_name in nodes.items():
            value = circuit[their_name].V(lcapy.s).sympy
            if limit:
                value = sympy.limit(value, sympy.Symbol(limit, positive=True), sympy.oo)
            s = next((x for x in value.free_symbols if x.name == "s"), None)
            value = value.xreplace({s: S}) if s is not None else value
            result[ours_name] = sympy.nsimplify(
                value.xreplace({x: VALUES[x.name] for x in value.free_symbols if x.name in VALUES})
            )
    return result


def bundled(name: str) -> str:
    with open(model_path(name), encoding="utf-8") as handle:
        return handle.read()


CASES = {
    "sallen_key_lowpass (ideal op-amp, limit A -> oo)": (
        bundled("sallen_key_lowpass"),
        "V1 in 0 s 1\nRa in a R1\nRb a b R2\nCa a out C1\nCb b 0 C2\nE1 out 0 opamp b out A\n",
        {"a": "a", "b": "b", "out": "out"},
        "A",
    ),
    "inverting_amplifier (finite gain A)": (
        bundled("inverting_amplifier"),
        "V1 in 0 s 1\nR1 in n Ri\nR2 n out Rf\nC1 n out Cf\nE1 out 0 opamp 0 n A\n",
        {"n": "n", "out": "out"},
        "",
    ),
    "ideal_transformer": (
        bundled("ideal_transformer"),
        "V1 in 0 s 1\nRa in p R1\nTF1 o 0 p 0 n\nRb o 0 R2\nC1 o 0 C\n",
        {"p": "p", "o": "o"},
        "",
    ),
    "transformer_coupled (k = M/sqrt(L1 L2))": (
        bundled("transformer_coupled")
        .replace("M: M}", "k: k}")
        .replace("M: {description: mutual inductance, unit: H}", "k: {description: coupling}"),
        "V1 in 0 s 1\nRp in p R1\nLp p 0 L1\nLs s 0 L2\nK1 Lp Ls k\nRs s o R2\nCl o 0 C\n",
        {"p": "p", "s": "s", "o": "o"},
        "",
    ),
    "controlled sources (vccs, vcvs, ccvs, cccs)": (
        "name: cs\ndomain: electrical\nvariables: node\n"
        "parameters: {R1: r, R2: r, R3: r, C1: c, g: g, mu: m, r: r, beta: b}\n"
        "inputs: {u: v}\nelements:\n"
        "  - {type: voltage_source, name: V1, value: u, between: [in, ground]}\n"
        "  - {type: resistor, name: Ra, R: R1, between: [in, a]}\n"
        "  - {type: capacitor, name: Ca, C: C1, between: [a, ground]}\n"
        "  - {type: vccs, name: G1, between: [ground, b], sense: [a, ground], gain: g}\n"
        "  - {type: resistor, name: Rb, R: R2, between: [b, ground]}\n"
        "  - {type: vcvs, name: E1, between: [c, ground], sense: [b, ground], gain: mu}\n"
        "  - {type: resistor, name: Rc, R: R3, between: [c, m]}\n"
        "  - {type: voltage_source, name: Vm, value: 0, between: [m, ground]}\n"
        "  - {type: ccvs, name: H1, between: [d, ground], sense: Vm, gain: r}\n"
        "  - {type: resistor, name: Rd, R: R2, between: [d, ground]}\n"
        "  - {type: cccs, name: F1, between: [e, ground], sense: Vm, gain: beta}\n"
        "  - {type: resistor, name: Re, R: R1, between: [e, ground]}\n",
        "V1 in 0 s 1\nRa in a R1\nCa a 0 C1\nG1 b 0 a 0 g\nRb b 0 R2\nE1 c 0 b 0 mu\n"
        "Rc c m R3\nVm m 0 0\nH1 d 0 Vm r\nRd d 0 R2\nF1 e 0 Vm beta\nRe e 0 R1\n",
        {"a": "a", "b": "b", "c": "c", "d": "d", "e": "e"},
        "",
    ),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_node_voltages_equal_lcapys(case: str) -> None:
    text, netlist, nodes, limit = CASES[case]
    mine = ours(text)
    reference = theirs(netlist, nodes, limit)
    assert {n: mine[n] for n in nodes} == reference
