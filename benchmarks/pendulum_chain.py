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

Each measurement runs in a fresh interpreter; the time is the work after the imports, wall
and CPU (the machine is shared: CPU time is what load does not inflate), the median of
``--repeat`` runs of each tool (the peer once at N = 8: about 30 s a run). Both children
start from the same sympy modules: the peer's ``import sympy.physics.mechanics`` loads
sympy.tensor, which sympy's Add otherwise imports on its first call (about 0.1 s, inside the
first tool's clock), so the modelgen child imports it before its clock too. Usage::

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


Times = tuple[float, float]  # (wall, CPU) seconds


def modelgen_work(n: int) -> Times:
    import time

    import sympy.tensor.tensor  # noqa: F401  (what the peer's import loads: see the docstring)

    from modelgen.analysis.canonical import canonical
    from modelgen.analysis.classify import classify
    from modelgen.analysis.model import analyse
    from modelgen.analysis.variables import variables_of
    from modelgen.laws import derive
    from modelgen.spec.load import load_spec

    with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as handle:
        handle.write(chain_spec(n))
    start, cpu = time.perf_counter(), time.process_time()
    derivation = derive(load_spec(handle.name))
    if n <= INVERTED:
        model = analyse(derivation)
        assert len(model.state_space.states) == 2 * n
    else:
        variables = variables_of(derivation)
        odes = [canonical(r, i, variables) for i, r in enumerate(derivation.residuals)]
        classify(odes, variables)
        assert derivation.energy is not None and len(derivation.energy.form.mass) == n
    elapsed = time.perf_counter() - start, time.process_time() - cpu
    os.unlink(handle.name)
    return elapsed


def mechanics_work(n: int) -> Times:
    import time

    import sympy
    from sympy.physics import mechanics

    start, cpu = time.perf_counter(), time.process_time()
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
    return time.perf_counter() - start, time.process_time() - cpu


def child(tool: str, n: int) -> None:
    work = modelgen_work if tool == "modelgen" else mechanics_work
    wall, cpu = work(n)
    print(json.dumps({"seconds": wall, "cpu_seconds": cpu}))


def measure(tool: str, n: int, timeout: float) -> Times | None:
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
    found = json.loads(done.stdout.splitlines()[-1])
    return float(found["seconds"]), float(found["cpu_seconds"])


def median(runs: list[Times | None]) -> Times | None:
    done = [run for run in runs if run is not None]
    if len(done) < len(runs):
        return None  # a run timed out
    return statistics.median(r[0] for r in done), statistics.median(r[1] for r in done)


def _shown(seconds: float | None, width: int, timeout: float) -> str:
    text = f">= {timeout:.0f}" if seconds is None else f"{seconds:.3f}"
    return text.rjust(width)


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
    print(
        f"{'N':>3}  {'form':<16}  {'modelgen s':>10}  {'mechanics s':>11}  {'ratio':>6}"
        f"  {'modelgen CPU':>12}  {'mechanics CPU':>13}  {'CPU ratio':>9}"
    )
    for n in SIZES:
        ours = median([measure("modelgen", n, options.timeout) for _ in range(options.repeat)])
        peer_runs = options.repeat if n <= 4 else 1
        theirs = median([measure("mechanics", n, options.timeout) for _ in range(peer_runs)])
        assert ours is not None, f"modelgen timed out at N = {n}"
        peer_wall, peer_cpu = (None, None) if theirs is None else theirs
        wall = None if peer_wall is None else peer_wall / ours[0]
        cpu = None if peer_cpu is None else peer_cpu / ours[1]
        form = "state form" if n <= INVERTED else "mass-matrix form"

        print(
            f"{n:>3}  {form:<16}  {ours[0]:10.3f}  {_shown(peer_wall, 11, options.timeout)}"
            f"  {'n/a' if wall is None else f'{wall:.1f}x':>6}  {ours[1]:12.3f}"
            f"  {_shown(peer_cpu, 13, options.timeout)}  {'n/a' if cpu is None else f'{cpu:.1f}x':>9}"
        )
        rows.append(
            {
                "n": n,
                "form": form,
                "modelgen_s": ours[0],
                "mechanics_s": peer_wall,
                "ratio": wall,
                "modelgen_cpu_s": ours[1],
                "mechanics_cpu_s": peer_cpu,
                "cpu_ratio": cpu,
                "modelgen_runs": options.repeat,
                "mechanics_runs": peer_runs,
            }
        )
    at_four = next(r for r in rows if r["n"] == 4)
    met = at_four["ratio"] is None or at_four["ratio"] >= GOAL
    cpu_met = at_four["cpu_ratio"] is None or at_four["cpu_ratio"] >= GOAL
    load = os.getloadavg()[0]
    print(f"goal: >= {GOAL:.0f}x at N = 4: {'met' if met else 'NOT met'} in wall time, ", end="")
    print(f"{'met' if cpu_met else 'NOT met'} in CPU time (load average {load:.1f})")
    result = {"rows": rows, "goal_met": met, "cpu_goal_met": cpu_met, "load_average": load}
    Path(options.json).write_text(json.dumps(result, indent=2) + "\n")
    return 0 if met else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
