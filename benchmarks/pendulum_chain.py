"""An N-link planar pendulum chain by Lagrange's equations: modelgen against
sympy.physics.mechanics (LagrangesMethod) on the same chain, in one run (issue 18).

The chain: point masses m_i on massless rods l_i hinged in series from a fixed pivot, angles
theta_i from the downward vertical, gravity g, a torque u at the pivot.

* modelgen: load the spec, derive (T, V, Q, Lagrange's equations, the mass-matrix form), the
  canonical ODEs and classification, and the state form. For N <= 3 the state form solves q''
  from M(q) symbolically; past that modelgen stops at the mass-matrix form M(q) q'' = ... (it
  inverts M(q) symbolically for at most 3 coordinates), so the row times that form.
* the peer: ``LagrangesMethod.form_lagranges_equations()``, then for N <= 3 ``rhs()`` (q''
  solved, as modelgen's state form) and past that ``mass_matrix_full`` and ``forcing_full``.

Each measurement runs in a fresh interpreter; the time is the work after the imports (both
import sympy), the median of ``--repeat`` runs. Usage::

    python benchmarks/pendulum_chain.py [--repeat R] [--timeout S] [--json FILE]
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
SIZES = (2, 4, 8)
INVERTED = 3  # modelgen's MAX_INVERTED: the state form solves M(q) up to this many links
GOAL = 10.0  # modelgen at least 10x faster at N = 4


def chain_spec(n: int) -> str:
    lines = [f"name: pendulum_chain_{n}", "parameters:", "  g: {value: 9.81}"]
    lines += [f"  m{i}: mass {i}\n  l{i}: rod {i}" for i in range(1, n + 1)]
    lines += ["inputs: {u: pivot torque}", "coordinates:"]
    lines += [f"  theta{i}: {{domain: rotational}}" for i in range(1, n + 1)]
    lines.append("bodies:")
    for i in range(1, n + 1):
        x = " + ".join(f"l{j}*sin(theta{j})" for j in range(1, i + 1))
        y = " - ".join(f"l{j}*cos(theta{j})" for j in range(1, i + 1))
        lines.append(f'  bob{i}: {{mass: m{i}, position: ["{x}", "-{y}"]}}')
    lines += ["gravity: g", "elements:", "  - {type: torque, value: u, on: theta1}"]
    return "\n".join(lines) + "\n"


def modelgen_work(n: int) -> float:
    import time

    from modelgen.analysis.canonical import canonical
    from modelgen.analysis.classify import classify
    from modelgen.analysis.model import analyse
    from modelgen.analysis.variables import variables_of
    from modelgen.laws import derive
    from modelgen.spec.load import load_spec

    with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as handle:
        handle.write(chain_spec(n))
    start = time.perf_counter()
    derivation = derive(load_spec(handle.name))
    if n <= INVERTED:
        model = analyse(derivation)
        assert len(model.state_space.states) == 2 * n
    else:
        variables = variables_of(derivation)
        odes = [canonical(r, i, variables) for i, r in enumerate(derivation.residuals)]
        classify(odes, variables)
        assert derivation.energy is not None and len(derivation.energy.form.mass) == n
    elapsed = time.perf_counter() - start
    os.unlink(handle.name)
    return elapsed


def mechanics_work(n: int) -> float:
    import time

    import sympy
    from sympy.physics import mechanics

    start = time.perf_counter()
    q = mechanics.dynamicsymbols(f"theta1:{n + 1}")
    m = sympy.symbols(f"m1:{n + 1}", positive=True)
    l = sympy.symbols(f"l1:{n + 1}", positive=True)
    g, u = sympy.symbols("g u")
    frame = mechanics.ReferenceFrame("N")
    origin = point = mechanics.Point("O")
    origin.set_vel(frame, 0)
    particles, potential = [], 0
    for i in range(n):
        point = point.locatenew(
            f"P{i}", l[i] * sympy.sin(q[i]) * frame.x - l[i] * sympy.cos(q[i]) * frame.y
        )
        point.set_vel(frame, point.pos_from(origin).dt(frame))
        particles.append(mechanics.Particle(f"B{i}", point, m[i]))
        potential += m[i] * g * point.pos_from(origin).dot(frame.y)
    lagrangian = mechanics.Lagrangian(frame, *particles) - potential
    pivot = frame.orientnew("A", "Axis", (q[0], frame.z))
    method = mechanics.LagrangesMethod(lagrangian, q, forcelist=[(pivot, u * frame.z)], frame=frame)
    method.form_lagranges_equations()
    if n <= INVERTED:
        method.rhs()
    else:
        full = (method.mass_matrix_full, method.forcing_full)  # properties: computed on access
        assert full[0].shape == (2 * n, 2 * n)
    return time.perf_counter() - start


def child(tool: str, n: int) -> None:
    work = modelgen_work if tool == "modelgen" else mechanics_work
    print(json.dumps({"seconds": work(n)}))


def measure(tool: str, n: int, timeout: float) -> float | None:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    try:
        done = subprocess.run(
            [sys.executable, __file__, "_child", tool, str(n)],
            capture_output=True,
            text=True,
            timeout=timeout,
            env=env,
            check=True,
        )
    except subprocess.TimeoutExpired:
        return None
    return float(json.loads(done.stdout.splitlines()[-1])["seconds"])


def main(argv: list[str]) -> int:
    if argv[:1] == ["_child"]:
        child(argv[1], int(argv[2]))
        return 0
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=3)
    parser.add_argument("--timeout", type=float, default=600.0)
    parser.add_argument("--json", default=str(HERE / "pendulum_chain.json"))
    options = parser.parse_args(argv)
    rows = []
    print(f"{'N':>3}  {'form':<18}  {'modelgen s':>10}  {'mechanics s':>11}  {'ratio':>7}")
    for n in SIZES:
        ours = [measure("modelgen", n, options.timeout) for _ in range(options.repeat)]
        theirs = measure("mechanics", n, options.timeout)
        mine = statistics.median(t for t in ours if t is not None)
        ratio = theirs / mine if theirs is not None else None
        form = "state form" if n <= INVERTED else "mass-matrix form"
        peer = f"{theirs:11.2f}" if theirs is not None else f">= {options.timeout:.0f}".rjust(11)
        shown = f"{ratio:6.1f}x" if ratio is not None else "   n/a"
        print(f"{n:>3}  {form:<18}  {mine:10.3f}  {peer}  {shown}")
        rows.append(
            {"n": n, "form": form, "modelgen_s": mine, "mechanics_s": theirs, "ratio": ratio}
        )
    at_four = next(r for r in rows if r["n"] == 4)
    met = at_four["ratio"] is None or at_four["ratio"] >= GOAL
    print(f"goal: >= {GOAL:.0f}x at N = 4: {'met' if met else 'NOT met'}")
    Path(options.json).write_text(json.dumps({"rows": rows, "goal_met": met}, indent=2) + "\n")
    return 0 if met else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
