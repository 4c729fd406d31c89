"""Peer-tool benchmarks: how long do other symbolic tools take on models modelgen derives?

Each measurement runs the peer in a fresh child interpreter (this file re-invoked with
``_child``), so that its wall time, its peak RSS (``ru_maxrss`` from ``os.wait4``) and a
hard time limit all apply to that run alone. Wall time includes interpreter start-up and
the peer's imports; ``sympy_import_floor`` measures the ``import sympy`` part of that.

Peers (install with the ``bench`` extra):

* ``mechanics_chain(n, timeout)`` -- sympy.physics.mechanics: a chain of n point masses on
  a line, mass i tied to mass i-1 (the first to ground) by a spring k_i and a damper b_i,
  force F on the last; ``KanesMethod.kanes_equations`` then ``linearize(A_and_B=True)``.
* ``lcapy_ladder(n, timeout)`` -- lcapy: an n-section ladder (series R_i, series L_i, shunt
  C_i to ground) driven by a voltage source V1; ``Circuit.ss`` gives A, B, C, D, with the
  output taken as the last capacitor's voltage.

Both return ``{"tool", "n", "seconds", "peak_mb", "ok", "error"}``; ``peak_mb`` is MiB.

Usage::

    python benchmarks/peers.py              # default suite, one JSON line per run
    python benchmarks/peers.py selftest     # check A (and B, C, D) against hand results
    python -c "from benchmarks.peers import mechanics_chain; print(mechanics_chain(10, 60))"
"""

from __future__ import annotations

import json
import os
import signal
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

_THIS = str(Path(__file__).resolve())
_POLL_S = 0.005


def _peak_mb(maxrss: int) -> float:
    # ru_maxrss is KiB on Linux but bytes on macOS.
    return maxrss / (1024 * 1024) if sys.platform == "darwin" else maxrss / 1024


def _run_child(args: list[str], timeout: float) -> tuple[float, float, int | None, str]:
    """Run ``python args...``; return (wall s, peak MiB, exit code or None on timeout, stderr)."""
    # stderr goes to a file, not a pipe: we block in wait4 without reading, and a full
    # pipe would deadlock a chatty child.
    with tempfile.TemporaryFile() as err:
        start = time.perf_counter()
        # A new session makes the child a process-group leader, so a timeout kills the
        # whole group, including anything it spawned.
        proc = subprocess.Popen(
            [sys.executable, *args],
            stdin=subprocess.DEVNULL,
            stdout=subprocess.DEVNULL,
            stderr=err,
            start_new_session=True,
        )
        deadline = start + timeout
        timed_out = False
        # Reap with os.wait4 ourselves (Popen.wait would discard the child's rusage).
        # Polling, rather than a killer thread, means the pid is never killed after it
        # has been reaped and possibly reused.
        while True:
            pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
            if pid:
                break
            if time.perf_counter() >= deadline:
                timed_out = True
                os.killpg(proc.pid, signal.SIGKILL)
                pid, status, usage = os.wait4(proc.pid, 0)
                break
            time.sleep(_POLL_S)
        wall = time.perf_counter() - start
        proc.returncode = os.waitstatus_to_exitcode(status)  # tell Popen it is reaped
        err.seek(0)
        stderr = err.read().decode(errors="replace")
    return wall, _peak_mb(usage.ru_maxrss), None if timed_out else proc.returncode, stderr


def _measure(tool: str, kind: str, n: int, timeout: float) -> dict[str, Any]:
    wall, peak, code, stderr = _run_child([_THIS, "_child", kind, str(n)], timeout)
    if code is None:
        error: str | None = f"timeout after {timeout:g}s"
    elif code != 0:
        lines = stderr.strip().splitlines()
        error = lines[-1] if lines else f"exit code {code}"
    else:
        error = None
    return {
        "tool": tool,
        "n": n,
        "seconds": round(wall, 3),
        "peak_mb": round(peak, 1),
        "ok": error is None,
        "error": error,
    }


def mechanics_chain(n: int, timeout: float) -> dict[str, Any]:
    """Time sympy.physics.mechanics on an n-mass spring-damper chain (Kane + linearize)."""
    return _measure("sympy.physics.mechanics", "mechanics", n, timeout)


def lcapy_ladder(n: int, timeout: float) -> dict[str, Any]:
    """Time lcapy's state-space model of an n-section RLC ladder."""
    return _measure("lcapy", "lcapy", n, timeout)


def sympy_import_floor(runs: int) -> float:
    """Median wall seconds of ``python -c "import sympy"`` over ``runs`` runs."""
    times = []
    for _ in range(runs):
        start = time.perf_counter()
        subprocess.run([sys.executable, "-c", "import sympy"], check=True)
        times.append(time.perf_counter() - start)
    return statistics.median(times)


# --- work done inside the child (peer imports stay in here) -------------------------------


def lean_chain(n: int) -> tuple[Any, Any, list[Any]]:
    """The floor for the chain: the same A, B (states [x1, v1, ..., xn, vn], input [F]) and the
    n force balances, assembled by hand the leanest way sympy allows: each balance an ``Add`` of
    coefficient-monomial products built once, A and B from per-row coefficient dicts. No
    parsing, no checking, no canonical form, no printing: what any tool must at least do."""
    import sympy as sm

    x = [sm.Symbol(f"x{i}") for i in range(1, n + 1)]
    v = [sm.Symbol(f"x{i}'") for i in range(1, n + 1)]
    a = [sm.Symbol(f"x{i}''") for i in range(1, n + 1)]
    m = [sm.Symbol(f"m{i}", positive=True) for i in range(1, n + 1)]
    k = [sm.Symbol(f"k{i}", positive=True) for i in range(1, n + 1)]
    b = [sm.Symbol(f"b{i}", positive=True) for i in range(1, n + 1)]
    F = sm.Symbol("F")
    column = {s: 2 * i for i, s in enumerate(x)} | {s: 2 * i + 1 for i, s in enumerate(v)}
    balances: list[Any] = []
    a_rows: dict[tuple[int, int], Any] = {}
    for i in range(n):
        coefficients: dict[Any, Any] = {x[i]: k[i], v[i]: b[i]}
        if i:
            coefficients[x[i - 1]] = -k[i]
            coefficients[v[i - 1]] = -b[i]
        if i + 1 < n:
            coefficients[x[i]] = coefficients[x[i]] + k[i + 1]
            coefficients[v[i]] = coefficients[v[i]] + b[i + 1]
            coefficients[x[i + 1]] = -k[i + 1]
            coefficients[v[i + 1]] = -b[i + 1]
        terms = [sm.Mul(m[i], a[i])]
        terms += [sm.Mul(c, s) for s, c in coefficients.items()]
        if i == n - 1:
            terms.append(-F)
        balances.append(sm.Add(*terms, evaluate=False))
        a_rows[(2 * i, 2 * i + 1)] = sm.S.One
        for symbol, c in coefficients.items():
            a_rows[(2 * i + 1, column[symbol])] = -c / m[i]
    A = sm.SparseMatrix(2 * n, 2 * n, a_rows)
    B = sm.SparseMatrix(2 * n, 1, {(2 * n - 1, 0): 1 / m[-1]})
    return A, B, balances


def _mechanics_build(n: int) -> tuple[Any, Any]:
    """A and B of the linearized chain, states ordered [q1..qn, u1..un], input [F]."""
    import sympy as sm
    import sympy.physics.mechanics as me

    q = me.dynamicsymbols(f"q1:{n + 1}")
    u = me.dynamicsymbols(f"u1:{n + 1}")
    m = sm.symbols(f"m1:{n + 1}")
    k = sm.symbols(f"k1:{n + 1}")
    b = sm.symbols(f"b1:{n + 1}")
    F = me.dynamicsymbols("F")  # a dynamicsymbol, so linearize treats it as an input

    N = me.ReferenceFrame("N")
    O = me.Point("O")
    O.set_vel(N, 0)
    points = []
    for i in range(n):
        P = O.locatenew(f"P{i + 1}", q[i] * N.x)
        P.set_vel(N, u[i] * N.x)
        points.append(P)
    particles = [me.Particle(f"p{i + 1}", points[i], m[i]) for i in range(n)]

    # One net force per point: element i pulls mass i and pushes back on mass i-1.
    force = [0 * N.x for _ in range(n)]
    for i in range(n):
        stretch = q[i] - (q[i - 1] if i else 0)
        rate = u[i] - (u[i - 1] if i else 0)
        f = -(k[i] * stretch + b[i] * rate) * N.x
        force[i] += f
        if i:
            force[i - 1] -= f
    force[-1] += F * N.x
    loads = list(zip(points, force))

    kane = me.KanesMethod(N, q_ind=q, u_ind=u, kd_eqs=[qi.diff() - ui for qi, ui in zip(q, u)])
    kane.kanes_equations(particles, loads)
    A, B, _ = kane.linearize(A_and_B=True)
    return A, B


def _lcapy_build(n: int) -> tuple[Any, Any, Any, Any, list[str]]:
    """A, B, C, D (C, D: last capacitor voltage only) as sympy matrices, plus state names."""
    from lcapy import Circuit

    # Nodes: 1 = source; section i runs node 2i-1 -R-> 2i -L-> 2i+1, with C_i at 2i+1.
    lines = ["V1 1 0"]
    for i in range(1, n + 1):
        a = 2 * i - 1
        lines += [f"R{i} {a} {a + 1}", f"L{i} {a + 1} {a + 2}", f"C{i} {a + 2} 0"]
    ss = Circuit("\n".join(lines)).ss

    # lcapy's outputs are every node voltage and branch current; keep the row for the
    # last node's voltage, which is the last capacitor's voltage.
    outputs = [str(y) for y in ss.y]
    row = outputs.index(f"v_{2 * n + 1}(t)")
    C = ss.C.sympy[row, :]
    D = ss.D.sympy[row, :]
    return ss.A.sympy, ss.B.sympy, C, D, [str(x) for x in ss.x]


def _child(kind: str, n: int) -> None:
    if kind == "mechanics":
        A, B = _mechanics_build(n)
        assert A.shape == (2 * n, 2 * n) and B.shape == (2 * n, 1), (A.shape, B.shape)
    elif kind == "lcapy":
        A, B, C, D, _ = _lcapy_build(n)
        assert A.shape == (2 * n, 2 * n) and B.shape == (2 * n, 1), (A.shape, B.shape)
        assert C.shape == (1, 2 * n) and D.shape == (1, 1), (C.shape, D.shape)
    else:
        raise SystemExit(f"unknown peer {kind!r}")


def _same(got: Any, want: Any) -> bool:
    import sympy as sm

    return bool(sm.simplify(sm.Matrix(got) - sm.Matrix(want)) == sm.zeros(*want.shape))


def _by_name(*mats: Any) -> dict[str, Any]:
    # lcapy's symbols carry assumptions (positive=True), so build the hand results from
    # the tools' own symbols rather than from fresh ones that would not compare equal.
    return {s.name: s for mat in mats for s in mat.free_symbols}


def selftest() -> None:
    """Check both peers' n=1 and n=2 matrices against hand-derived ones (runs in-process)."""
    import sympy as sm

    A, B = _mechanics_build(1)
    s = _by_name(A, B)
    m1, k1, b1 = s["m1"], s["k1"], s["b1"]
    assert _same(A, sm.Matrix([[0, 1], [-k1 / m1, -b1 / m1]])), A
    assert _same(B, sm.Matrix([0, 1 / m1])), B

    A, B = _mechanics_build(2)
    s = _by_name(A, B)
    m1, m2, k1, k2, b1, b2 = (s[x] for x in ("m1", "m2", "k1", "k2", "b1", "b2"))
    want = sm.Matrix(
        [
            [0, 0, 1, 0],
            [0, 0, 0, 1],
            [-(k1 + k2) / m1, k2 / m1, -(b1 + b2) / m1, b2 / m1],
            [k2 / m2, -k2 / m2, b2 / m2, -b2 / m2],
        ]
    )
    assert _same(A, want), A
    assert _same(B, sm.Matrix([0, 0, 0, 1 / m2])), B

    # lcapy orders states as inductor currents, then capacitor voltages.
    A, B, C, D, x = _lcapy_build(1)
    assert x == ["i_L1(t)", "v_C1(t)"], x
    s = _by_name(A, B)
    R1, L1, C1 = s["R1"], s["L1"], s["C1"]
    assert _same(A, sm.Matrix([[-R1 / L1, -1 / L1], [1 / C1, 0]])), A
    assert _same(B, sm.Matrix([1 / L1, 0])), B
    assert _same(C, sm.Matrix([[0, 1]])) and _same(D, sm.Matrix([[0]])), (C, D)

    A, B, C, D, x = _lcapy_build(2)
    assert x == ["i_L1(t)", "i_L2(t)", "v_C1(t)", "v_C2(t)"], x
    s = _by_name(A, B)
    R1, R2, L1, L2, C1, C2 = (s[x] for x in ("R1", "R2", "L1", "L2", "C1", "C2"))
    want = sm.Matrix(
        [
            [-R1 / L1, 0, -1 / L1, 0],
            [0, -R2 / L2, 1 / L2, -1 / L2],
            [1 / C1, -1 / C1, 0, 0],
            [0, 1 / C2, 0, 0],
        ]
    )
    assert _same(A, want), A
    assert _same(B, sm.Matrix([1 / L1, 0, 0, 0])), B
    assert _same(C, sm.Matrix([[0, 0, 0, 1]])) and _same(D, sm.Matrix([[0]])), (C, D)


def _main(argv: list[str]) -> None:
    if argv[:1] == ["_child"]:
        _child(argv[1], int(argv[2]))
    elif argv[:1] == ["selftest"]:
        selftest()
        print("selftest ok")
    else:
        print(json.dumps({"sympy_import_floor_s": round(sympy_import_floor(5), 3)}), flush=True)
        for n in (10, 50, 100):
            print(json.dumps(mechanics_chain(n, 300.0)), flush=True)
        for n in (5, 10, 20):
            print(json.dumps(lcapy_ladder(n, 300.0)), flush=True)


if __name__ == "__main__":
    _main(sys.argv[1:])
