"""Transfer functions past 10 states (issue 19): the symbolic G(s) of a 5-body chain and of a
5-section ladder (10 states each), checked against C (sI - A)^-1 B + D computed another way, at
exact rational points; the sparse determinant against sympy's; the term budget's refusal."""

from __future__ import annotations

import os
import random
import sys
from pathlib import Path

import pytest
import sympy

from modelgen.analysis.determinant import polynomial_ring, sparse_det, to_ring
from modelgen.analysis.transfer import TransferError, s, transfer_functions
from modelgen.api import build
from modelgen.expr import symbols

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "benchmarks"))
import specs


def _built(tmp_path: Path, kind: str, n: int):  # type: ignore[no-untyped-def]
    path = tmp_path / f"{kind}{n}.yaml"
    path.write_text(getattr(specs, f"{kind}_yaml")(n), encoding="utf-8")
    return build(str(path))


def _reference(model, point: dict[sympy.Symbol, sympy.Rational], at: sympy.Rational):  # type: ignore[no-untyped-def]
    """C (sI - A)^-1 B + D at one point, by an exact rational linear solve (not a determinant)."""
    form = model.state_space
    a = form.matrices["A"].dense().xreplace(point)
    b = form.matrices["B"].dense().xreplace(point)
    c = form.matrices["C"].dense().xreplace(point)
    d = form.matrices["D"].dense().xreplace(point)
    x = (at * sympy.eye(a.rows) - a).LUsolve(b)
    return (c * x + d)[0, 0]


@pytest.mark.parametrize("kind", ["chain", "ladder"])
def test_ten_states_symbolic_equals_the_state_space_reference(tmp_path: Path, kind: str) -> None:
    model = _built(tmp_path, kind, 5)
    assert len(model.state_space.states) == 10
    (found,) = transfer_functions(model)
    assert found.denominator.degree() == 10
    names = sorted(found.expr.free_symbols - {s}, key=str)
    draw = random.Random(19)
    for _ in range(3):
        point = {n: sympy.Rational(draw.randint(1, 9), draw.randint(1, 5)) for n in names}
        at = sympy.Rational(draw.randint(1, 7), draw.randint(1, 3))
        mine = found.expr.xreplace(point).xreplace({s: at})
        assert mine == _reference(model, point, at)


def test_chain_denominator_is_the_product_of_masses_at_the_top(tmp_path: Path) -> None:
    (found,) = transfer_functions(_built(tmp_path, "chain", 5))
    masses = sympy.prod(symbols.parameter(f"m{i}") for i in range(1, 6))
    assert found.denominator.LC() == masses
    # The DC gain of x5 under F on x5 is the sum of the compliances.
    gain = sum(1 / symbols.parameter(f"k{i}") for i in range(1, 6))
    assert sympy.cancel(found.dc_gain - gain) == 0
    # Large symbolic polynomials are not factored: the poles are the denominator's roots.
    assert found.poles is None and found.factored_poles == ((), (found.denominator,))


def test_sparse_determinant_equals_sympy_on_a_banded_matrix() -> None:
    x, y, z = sympy.symbols("x y z")
    matrix = sympy.Matrix(
        [
            [s + x, -y, 0, 0],
            [-y, s**2 + y, -z, 0],
            [0, -z, s + z, -x],
            [0, 0, -x, x * s + 1],
        ]
    )
    polys = polynomial_ring(list(matrix), s)
    rows = [
        {j: to_ring(matrix[i, j], polys) for j in range(4) if matrix[i, j] != 0} for i in range(4)
    ]
    assert sympy.expand(sparse_det(rows, polys, 10_000).as_expr() - matrix.det()) == 0


def test_error_term_budget(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from modelgen.analysis import transfer

    monkeypatch.setattr(transfer, "TERM_BUDGET", 100)
    with pytest.raises(TransferError) as caught:
        transfer_functions(_built(tmp_path, "chain", 5))
    assert caught.value.message == (
        "the transfer function's expanded polynomials would have more than 100 terms, too many "
        "to read; give the parameters values (--set or value: in the spec) for a numeric "
        "transfer function"
    )


@pytest.mark.slow
def test_ten_thousand_bodies_derive_within_the_default_memory_and_size_limits(
    tmp_path: Path,
) -> None:
    """The 10,000-body chain as a user runs it: one process, the default memory cap and spec
    size limits, every state in the JSON. The time limit is lifted: the chain takes about 50 s of
    CPU today (issue 19's 30 s target is not met), too close to the default 60 s of wall time
    on a shared machine for a test that must not be flaky."""
    import json
    import subprocess

    path = tmp_path / "chain10000.yaml"
    path.write_text(specs.chain_yaml(10_000), encoding="utf-8")
    env = {k: v for k, v in os.environ.items() if not k.startswith("MODELGEN_")}  # the defaults
    env["MODELGEN_TIME_LIMIT"] = "0"
    done = subprocess.run(
        [sys.executable, "-m", "modelgen", "state", "--format", "json", str(path)],
        capture_output=True,
        text=True,
        check=False,
        env=env,
        timeout=600,
    )
    assert done.returncode == 0, done.stderr
    found = json.loads(done.stdout)
    assert len(found["state_space"]["states"]) == 20_000
