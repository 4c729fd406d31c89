"""The scale targets of issue 19 in one run, each measured in its own child process (CPU seconds
and peak memory of that child), printed as one table with PASS/FAIL and written to JSON.

    python benchmarks/scale.py [--json FILE] [--quick]

Rows:
- floor N: the whole pipeline in-process (yaml -> spec -> law -> canonical -> classify -> state
  -> JSON, CPU after imports) against the lean sparse assembly of the same A, B
  (``peers.lean_chain``); target ratio <= 1.5.
- chain N (process): ``modelgen state --format json`` on the N-body chain, CPU and peak memory of
  the whole process; targets: N=1000 under 2 s CPU, N=10000 under 30 s CPU and 500 MB.
- growth: each phase's exponent from N=1000 to N=10000 (benchmarks/phases.py); target <= 1.1.
- tf: the symbolic transfer function of a 5-body chain and a 5-section ladder (10 states each),
  ``modelgen tf`` as a process, target under 10 s CPU; the numeric one of a 100-body chain
  (200 states) with every parameter a number, in-process, target under 2 s CPU.
``--quick`` leaves out N=10000 (its rows say SKIP).
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))

import phases
import specs

LIMIT = 900.0  # seconds for one child: only a hang trips it


def _child(args: list[str], env: dict[str, str] | None = None) -> dict[str, Any]:
    """CPU seconds (user + system) and peak MiB of one child process."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    started = time.perf_counter()
    done = subprocess.run(
        [sys.executable, *args],
        capture_output=True,
        text=True,
        timeout=LIMIT,
        check=False,
        env={**os.environ, "PYTHONPATH": str(ROOT), **(env or {})},
    )
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return {
        "cpu": round(cpu, 3),
        "wall": round(time.perf_counter() - started, 3),
        "peak_mb": round(after.ru_maxrss / 1024, 1),  # the largest child so far, in MiB
        "code": done.returncode,
        "stdout": done.stdout,
        "error": done.stderr.strip().splitlines()[-1] if done.returncode else "",
    }


def _spec(folder: str, kind: str, n: int) -> str:
    path = os.path.join(folder, f"{kind}{n}.yaml")
    Path(path).write_text(getattr(specs, f"{kind}_yaml")(n), encoding="utf-8")
    return path


def _verdict(value: float | None, target: float) -> str:
    if value is None:
        return "SKIP"
    return "PASS" if value <= target else "FAIL"


def run(quick: bool) -> list[dict[str, Any]]:
    return measure(quick)[0]


def measure(quick: bool) -> tuple[list[dict[str, Any]], dict[int, dict[str, float]]]:
    """The rows, and the per-phase CPU seconds at N=1000 and N=10000 (empty with --quick)."""
    rows: list[dict[str, Any]] = []
    per_phase: dict[int, dict[str, float]] = {}
    code = "import json, sys; sys.path.insert(0, 'benchmarks'); import phases; "
    for n in (100, 1000):
        got = _child(["-c", code + f"print(json.dumps([phases.measure({n}), phases.floor({n})]))"])
        times, lean = json.loads(got["stdout"])
        ratio = sum(times.values()) / lean
        rows.append(
            {
                "row": f"floor N={n}",
                "value": f"{sum(times.values()):.2f} s / {lean:.2f} s = {ratio:.2f}x",
                "target": "<= 1.5x",
                "verdict": _verdict(ratio, 1.5),
            }
        )
    sizes = (1000,) if quick else (1000, 10000)
    with tempfile.TemporaryDirectory() as folder:
        for n in (1000, 10000):
            if n not in sizes:
                rows.append({"row": f"chain N={n}", "value": "", "target": "", "verdict": "SKIP"})
                continue
            # The run's time limit is wall time, which a loaded machine stretches: lifted here,
            # since the target is on CPU (the memory cap stays the default).
            got = _child(
                ["-m", "modelgen", "state", "--format", "json", _spec(folder, "chain", n)],
                env={"MODELGEN_TIME_LIMIT": "0"},
            )
            cpu_target, mb_target = (2.0, 1e9) if n == 1000 else (30.0, 500.0)
            ok = got["code"] == 0
            rows.append(
                {
                    "row": f"chain N={n} (process)",
                    "value": f"{got['cpu']:.2f} s CPU, {got['peak_mb']:.0f} MB"
                    if ok
                    else f"ERROR {got['error']}",
                    "target": f"< {cpu_target:g} s" + (f", < {mb_target:g} MB" if n > 1000 else ""),
                    "verdict": (
                        "PASS"
                        if ok and got["cpu"] < cpu_target and got["peak_mb"] < mb_target
                        else "FAIL"
                    ),
                }
            )
        if not quick:
            got = _child(
                ["-c", code + "print(json.dumps([phases.measure(1000), phases.measure(10000)]))"]
            )
            small, large = json.loads(got["stdout"])
            per_phase = {1000: small, 10000: large}
            for phase in phases.PHASES:
                exponent = phases.growth(small[phase], large[phase], 1000, 10000)
                rows.append(
                    {
                        "row": f"growth {phase}",
                        "value": f"{small[phase]:.2f} s -> {large[phase]:.2f} s: N^{exponent:.2f}",
                        "target": "<= N^1.1",
                        "verdict": _verdict(exponent, 1.1),
                    }
                )
        for kind in ("chain", "ladder"):
            got = _child(["-m", "modelgen", "tf", _spec(folder, kind, 5), "--plain"])
            ok = got["code"] == 0 and "(s)/" in got["stdout"]
            rows.append(
                {
                    "row": f"tf symbolic {kind} 5 (10 states)",
                    "value": f"{got['cpu']:.2f} s CPU" if ok else f"ERROR {got['error']}",
                    "target": "< 10 s",
                    "verdict": "PASS" if ok and got["cpu"] < 10 else "FAIL",
                }
            )
    numeric = (
        "import json, sys, time, sympy; sys.path.insert(0, 'benchmarks'); import specs, tempfile; "
        "from modelgen.api import build; from modelgen.analysis.transfer import transfer_functions; "
        "p = tempfile.mktemp(suffix='.yaml'); open(p, 'w').write(specs.chain_yaml(100)); m = build(p); "
        "v = {s: sympy.Integer(1 + int(s.name[1:]) % 3) for r in m.derivation.residuals "
        "for s in r.free_symbols if s.name[0] in 'mkb' and s.name[1:].isdigit()}; "
        "t = time.process_time(); (g,) = transfer_functions(m, values=v); "
        "print(json.dumps([time.process_time() - t, g.denominator.degree()]))"
    )
    got = _child(["-c", numeric])
    seconds, degree = json.loads(got["stdout"]) if got["code"] == 0 else (None, 0)
    rows.append(
        {
            "row": "tf numeric chain 100 (200 states)",
            "value": f"{seconds:.2f} s CPU, degree {degree}" if seconds is not None else "ERROR",
            "target": "< 2 s",
            "verdict": _verdict(seconds, 2.0) if degree == 200 else "FAIL",
        }
    )
    return rows, per_phase


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--json", default=str(HERE / "scale.json"))
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    load = os.getloadavg()[0]
    rows, per_phase = measure(args.quick)
    if per_phase:
        print(phases.table(sorted(per_phase), per_phase), end="\n\n")
    widths = [max(len(str(r[k])) for r in rows) for k in ("row", "value", "target")]
    for r in rows:
        print(
            "  ".join(str(r[k]).ljust(w) for k, w in zip(("row", "value", "target"), widths)),
            r["verdict"],
        )
    print(f"load average {load:.1f} at start, {os.getloadavg()[0]:.1f} at end")
    Path(args.json).write_text(json.dumps({"rows": rows, "load": load}, indent=2) + "\n")
    return 1 if any(r["verdict"] == "FAIL" for r in rows) else 0


if __name__ == "__main__":
    sys.exit(main())
