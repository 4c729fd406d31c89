"""The fast paths of issue 19, each against the slow computation it replaces: the collected
coefficient without factor_terms, the Laplace rows in one pass, and the poles of a long numeric
transfer function as eigenvalues of A (against high-precision roots of its denominator)."""

from __future__ import annotations

import random
import re
import sys
from pathlib import Path

import pytest
import sympy

from modelgen.analysis.terms import _collected, _no_common_factor
from modelgen.analysis.transfer import NUMERIC_ROOT_DEGREE, _laplace_row, s, transfer_functions
from modelgen.api import build
from modelgen.cli import app
from modelgen.expr import symbols

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "benchmarks"))
import specs


def _factor_terms_way(total: sympy.Expr) -> sympy.Expr:
    """_collected's answer for a sum with no negative power, always through factor_terms."""
    common = sympy.factor_terms(total)
    return common if common.is_Mul and not common.as_coeff_Mul()[0] < 0 else total


def test_no_common_factor_agrees_with_factor_terms() -> None:
    names = sympy.symbols("a b c d", positive=True)
    draw = random.Random(19)
    checked = 0
    for _ in range(3000):
        terms = []
        for _ in range(draw.randint(2, 4)):
            term = sympy.Integer(draw.choice([1, -1, 2, -2, 3, -3, 4, 6]))
            for name in draw.sample(names, draw.randint(1, 3)):
                term *= name ** draw.choice([1, 1, 2])
            terms.append(term)
        total = sympy.Add(*terms)
        if not total.is_Add:
            continue
        if _no_common_factor(total.args):
            checked += 1
            assert _factor_terms_way(total) == total, total
        assert _collected(list(total.args)) == _factor_terms_way(total), total
    assert checked > 500  # the fast path is taken, and agrees each time


def test_common_factors_still_come_out() -> None:
    m1, m2, l1 = (symbols.parameter(n) for n in ("m1", "m2", "l1"))
    assert not _no_common_factor((m1 * l1**2, m2 * l1**2))
    assert _collected([m1 * l1**2, m2 * l1**2]) == (m1 + m2) * l1**2
    assert not _no_common_factor((2 * m1, 4 * m2))
    assert str(_collected([2 * m1, 4 * m2])) == "2*(m1 + 2*m2)"
    assert _no_common_factor((m1, -m2))
    assert _collected([m1, -m2]) == m1 - m2


def test_laplace_row_reads_each_signal_and_its_derivatives() -> None:
    m, b, k, g = (symbols.parameter(n) for n in ("m", "b", "k", "g"))
    q, q1, q2 = (symbols.signal("q", order) for order in range(3))
    y, y1 = symbols.signal("y"), symbols.signal("y", 1)
    force = symbols.signal("F")
    expr = m * q2 + b * q1 + k * q - b * y1 - k * y - force + g
    assert _laplace_row(expr, ["q", "y", "F", "absent"]) == [
        m * s**2 + b * s + k,
        -b * s - k,
        sympy.S(-1),
        sympy.S.Zero,
    ]


def _valued_chain(tmp_path: Path, n: int) -> Path:
    """The N-body chain with a number for every parameter (1, 2 or 3)."""
    text = re.sub(
        r"(  ([mkb])(\d+): \{description: [^,]+, unit: [^}]+)\}",
        lambda found: f"{found.group(1)}, value: {1 + int(found.group(3)) % 3}}}",
        specs.chain_yaml(n),
    )
    path = tmp_path / f"chain{n}.yaml"
    path.write_text(text, encoding="utf-8")
    return path


def test_long_numeric_poles_are_the_roots_of_the_denominator(tmp_path: Path) -> None:
    pytest.importorskip("numpy")
    import mpmath

    model = build(str(_valued_chain(tmp_path, 15)))
    values = {p.symbol: sympy.Integer(p.value) for p in model.spec.parameters}
    (found,) = transfer_functions(model, values=values)
    assert found.denominator.degree() == 30 > NUMERIC_ROOT_DEGREE
    assert found.eigen is not None and found.eigen.digits == 6
    assert found.factored_poles == (found.eigen.values, ())
    assert found.poles == found.eigen.values
    # The same poles as the denominator's roots found at 60 digits (a different method).
    with mpmath.workdps(60):
        coefficients = [mpmath.mpf(int(c)) for c in found.denominator.all_coeffs()]
        roots = mpmath.polyroots(coefficients, maxsteps=400, extraprec=600)
    exact = sorted((complex(r) for r in roots), key=lambda v: (v.real, v.imag))
    assert len(found.eigen.values) == 30
    for mine, theirs in zip(found.eigen.values, exact):
        assert abs(complex(mine) - theirs) <= 1e-9 * abs(theirs)
    # Zeros of a numerator past the degree stay the roots of the polynomial.
    assert found.factored_zeros[0] == () and len(found.factored_zeros[1]) == 1


def test_long_numeric_poles_say_their_precision(tmp_path: Path) -> None:
    pytest.importorskip("numpy")
    from typer.testing import CliRunner

    path = str(_valued_chain(tmp_path, 15))
    text = CliRunner().invoke(app, ["tf", path, "--plain"])
    assert text.exit_code == 0, text.output
    (poles,) = [line for line in text.output.splitlines() if line.startswith("  poles: ")]
    assert poles.endswith(" (eigenvalues of A in double precision, 6 significant digits)")
    assert poles.startswith("  poles: -3.16132, -3.04907, -2.88132, -2.70487, -1.63662 - 0.771179j")
    assert "roots of" not in poles
    done = CliRunner().invoke(app, ["tf", path, "--format", "json"])
    assert done.exit_code == 0, done.output
    assert '"precision": "eigenvalues of A in double precision, 6 significant digits"' in (
        done.output
    )


def test_without_numpy_long_poles_stay_the_roots_of_the_polynomial(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setitem(sys.modules, "numpy", None)  # import numpy raises ImportError
    model = build(str(_valued_chain(tmp_path, 13)))
    values = {p.symbol: sympy.Integer(p.value) for p in model.spec.parameters}
    (found,) = transfer_functions(model, values=values)
    assert found.eigen is None
    assert found.factored_poles == ((), (found.denominator,))
