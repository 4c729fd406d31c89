"""The benchmarks of issue 8: modelgen against its peers; prints one table and writes JSON.

    python benchmarks/run.py [--quick] [--json FILE] [--timeout S] [--repeat R]

Every measurement is a fresh child process (``peers._run_child``: wall time, peak RSS, a hard
time limit). Exit code: 0 when every target passes, 1 when one fails, 2 when a run crashed or
gave a wrong result. See benchmarks/README.md for what each row means.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import asdict
from functools import partial
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))

import peers
import phases
import scale
import specs
from table import Row, grade_row, render, scale_rows, targets

MSD = str(ROOT / "models" / "mass_spring_damper.yaml")
CHAIN_N = (10, 50, 100, 1000)  # 50: the peer's middle size, so every peer N has a ratio
API_N = (10, 100, 1000)
LATEX_N = (10, 100)
LADDER_N = (5, 10, 20, 50, 100)  # 10, 20: lcapy's sizes, so every lcapy N has a ratio
MECHANICS_N = (10, 50, 100)
LCAPY_N = (5, 10, 20)
STARTUP_RUNS = 7
SUBMISSIONS = 500
GRADE_STUDENTS = 2000
MODELGEN_LIMIT = 900.0  # seconds; far beyond any target, so only a hang trips it


def _run(args: list[str], timeout: float, ok_codes: tuple[int, ...] = (0,)) -> dict[str, Any]:
    """One child ``python args``: {seconds, peak_mb, ok, error}."""
    wall, peak, code, stderr = peers._run_child(args, timeout)
    error = None
    if code is None:
        error = f"timeout after {timeout:g}s"
    elif code not in ok_codes:
        lines = stderr.strip().splitlines()
        error = lines[-1] if lines else f"exit code {code}"
    return {
        "seconds": round(wall, 3),
        "peak_mb": round(peak, 1),
        "ok": error is None,
        "error": error,
    }


def _repeated(
    args: list[str], repeat: int, verify: Any = None, ok_codes: tuple[int, ...] = (0,)
) -> dict[str, Any]:
    """Median wall and largest peak over ``repeat`` runs; ``verify()`` checks the output of
    the first successful run (it raises AssertionError on a wrong result)."""
    runs: list[dict[str, Any]] = []
    for _ in range(repeat):
        run = _run(args, MODELGEN_LIMIT, ok_codes)
        if run["ok"] and verify is not None and not runs:
            try:
                verify()
            except AssertionError as fault:
                run.update(ok=False, error=f"wrong result: {fault}")
        runs.append(run)
        if not run["ok"]:
            return run | {"runs": [r["seconds"] for r in runs]}
    return {
        "seconds": round(statistics.median(r["seconds"] for r in runs), 3),
        "peak_mb": max(r["peak_mb"] for r in runs),
        "ok": True,
        "error": None,
        "runs": [r["seconds"] for r in runs],
    }


def modelgen(*args: str) -> list[str]:
    return ["-m", "modelgen", *args]


def chain(folder: str, repeat: int) -> dict[str, Any]:
    out: dict[str, Any] = {"cli": {}, "api": {}, "latex": {}}
    for n in CHAIN_N:
        spec = specs.write_spec(folder, "chain", n)
        result = os.path.join(folder, f"chain_{n}.json")
        out["cli"][n] = _repeated(
            modelgen("derive", spec, "--format", "json", "-o", result),
            repeat,
            partial(specs.check_chain_json, result, n),
        )
        if n in API_N:
            api = os.path.join(folder, f"chain_{n}.api.json")
            run = _repeated(
                [str(HERE / "run.py"), "_api", spec, api],
                repeat,
                partial(specs.check_chain_json, api, n),
            )
            if run["ok"]:
                run["work_seconds"] = float(Path(api + ".time").read_text())
            out["api"][n] = run
        if n in LATEX_N:
            tex = os.path.join(folder, f"chain_{n}.tex")
            out["latex"][n] = _repeated(
                modelgen("latex", spec, "-o", tex), repeat, partial(specs.check_chain_latex, tex, n)
            )
    return out


def ladder(folder: str, repeat: int) -> dict[int, Any]:
    out = {}
    for n in LADDER_N:
        spec = specs.write_spec(folder, "ladder", n)
        result = os.path.join(folder, f"ladder_{n}.json")
        out[n] = _repeated(
            modelgen("state", spec, "--format", "json", "-o", result),
            repeat,
            partial(specs.check_ladder_json, result, n),
        )
    return out


def startup() -> dict[str, Any]:
    """Median of STARTUP_RUNS of each command; the commands take turns, so that a change in
    the machine's load during the runs falls on all of them alike."""
    commands = {
        "python -c pass": ["-c", "pass"],
        "import sympy": ["-c", "import sympy"],
        "modelgen --help": modelgen("--help"),
        "modelgen derive MSD": modelgen("derive", MSD),
    }
    runs: dict[str, list[dict[str, Any]]] = {name: [] for name in commands}
    for _ in range(STARTUP_RUNS):
        for name, args in commands.items():
            runs[name].append(_run(args, MODELGEN_LIMIT))
    out: dict[str, Any] = {}
    for name, done in runs.items():
        failed = [r for r in done if not r["ok"]]
        out[name] = (
            failed[0]
            if failed
            else {
                "seconds": round(statistics.median(r["seconds"] for r in done), 3),
                "peak_mb": max(r["peak_mb"] for r in done),
                "ok": True,
                "error": None,
                "runs": [r["seconds"] for r in done],
            }
        )
    # --help must not import sympy: ask the interpreter which modules it imported.
    _, _, code, stderr = peers._run_child(["-X", "importtime", *modelgen("--help")], 60)
    out["help_imports_sympy"] = code == 0 and specs.imports_sympy(stderr)
    return out


def grading(folder: str) -> dict[str, Any]:
    answers = os.path.join(folder, "answers")
    os.mkdir(answers)
    expected = specs.write_submissions(answers, SUBMISSIONS)
    report = os.path.join(folder, "grades.json")
    # Exit 1 is the checker's verdict "some answer is wrong", which these submissions have.
    run = _repeated(
        modelgen(
            "check",
            MSD,
            "--answers-dir",
            answers,
            "--jobs",
            "2",
            "--format",
            "json",
            "--report",
            report,
        ),
        1,
        partial(specs.check_grades, report, expected),
        ok_codes=(0, 1),
    )
    return run | {"submissions": SUBMISSIONS, "answers": 5 * SUBMISSIONS}


def grade_class(folder: str) -> dict[str, Any]:
    """`modelgen grade` on a class of GRADE_STUDENTS x 10 items, writing the Canvas gradebook."""
    workdir = os.path.join(folder, "grade")
    os.mkdir(workdir)
    assignment, expected = specs.write_class(workdir, GRADE_STUDENTS)
    gradebook = os.path.join(workdir, "gradebook.csv")
    run = _repeated(
        modelgen(
            "grade",
            assignment,
            os.path.join(workdir, "class"),
            "--jobs",
            "2",
            "--report",
            f"canvas={gradebook}",
        ),
        1,
        partial(specs.check_gradebook, gradebook, expected),
        ok_codes=(0, 1),
    )
    return run | {"students": GRADE_STUDENTS, "items": 10 * GRADE_STUDENTS}


def run_peers(quick: bool, timeout: float) -> dict[str, Any]:
    mech = [n for n in MECHANICS_N if not (quick and n == 100)]
    lcap = [n for n in LCAPY_N if not (quick and n == 20)]
    return {
        "mechanics": {n: peers.mechanics_chain(n, timeout) for n in mech},
        "lcapy": {n: peers.lcapy_ladder(n, timeout) for n in lcap},
    }


def _api_child(spec: str, out: str) -> None:
    """In the child: the Python API from import to JSON text; also records the time after
    imports, which gives the growth of the work itself."""
    from modelgen.api import build
    from modelgen.render.json_output import derive_json

    start = time.perf_counter()
    text = derive_json(build(spec))
    work = time.perf_counter() - start
    Path(out).write_text(text, encoding="utf-8")
    Path(out + ".time").write_text(f"{work:.3f}\n", encoding="utf-8")


def machine() -> dict[str, Any]:
    from importlib import metadata

    def version(name: str) -> str | None:
        try:
            return metadata.version(name)
        except metadata.PackageNotFoundError:
            return None

    commit = subprocess.run(
        ["git", "-C", str(ROOT), "describe", "--always", "--dirty"],
        check=False,
        capture_output=True,
        text=True,
    ).stdout.strip()
    return {
        "python": platform.python_version(),
        "platform": platform.platform(),
        "cpus": os.cpu_count(),
        "sympy": version("sympy"),
        "lcapy": version("lcapy"),
        "modelgen": version("modelgen"),
        "commit": commit or None,
        "load_average_start": [round(x, 2) for x in os.getloadavg()],
    }


def _only(name: str, json_path: str) -> int:
    """One row alone, for checking it without the whole run."""
    os.environ["PYTHONPATH"] = os.pathsep.join(
        filter(None, [str(ROOT), os.environ.get("PYTHONPATH")])
    )
    if json_path == str(HERE / "results.json"):
        json_path = str(HERE / f"results_{name}.json")
    import resource

    info = machine()
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    with tempfile.TemporaryDirectory(prefix="modelgen-bench-") as folder:
        result = grade_class(folder)
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    # CPU time of every process of the run: on a shared machine it shows what free cores need.
    result["cpu_seconds"] = round(
        after.ru_utime + after.ru_stime - before.ru_utime - before.ru_stime, 1
    )
    info["load_average_end"] = [round(x, 2) for x in os.getloadavg()]
    row = grade_row(result)
    print(render([row]))
    print(
        f"\n{info['cpus']} cpus, load average {info['load_average_start']} at start, "
        f"{info['load_average_end']} at end; {result['cpu_seconds']} s of CPU in all"
    )
    with open(json_path, "w", encoding="utf-8") as stream:
        json.dump(
            {"machine": info, "results": {name: result}, "table": [asdict(row)]}, stream, indent=2
        )
        stream.write("\n")
    return 0 if row.result == "PASS" else (2 if not result["ok"] else 1)


def main(argv: list[str]) -> int:
    if argv[:1] == ["_api"]:
        _api_child(argv[1], argv[2])
        return 0
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--quick",
        action="store_true",
        help="skip the slow peers (mechanics N=100, lcapy N=20); one run each",
    )
    parser.add_argument(
        "--json",
        default=str(HERE / "results.json"),
        metavar="FILE",
        help="where to write the results (default benchmarks/results.json)",
    )
    parser.add_argument(
        "--timeout",
        type=float,
        default=300.0,
        metavar="S",
        help="time limit per peer run; a timeout gives a lower bound (300)",
    )
    parser.add_argument(
        "--repeat",
        type=int,
        default=None,
        metavar="R",
        help="runs per modelgen measurement, median taken (3; 1 if --quick)",
    )
    parser.add_argument(
        "--only",
        choices=["grade"],
        help="run one row alone (its JSON goes to benchmarks/results_NAME.json unless --json)",
    )
    options = parser.parse_args(argv)
    if options.only:
        return _only(options.only, options.json)
    repeat = options.repeat or (1 if options.quick else 3)
    # The children run this checkout's modelgen, installed or not.
    os.environ["PYTHONPATH"] = os.pathsep.join(
        filter(None, [str(ROOT), os.environ.get("PYTHONPATH")])
    )
    started = time.perf_counter()
    info = machine()
    with tempfile.TemporaryDirectory(prefix="modelgen-bench-") as folder:
        results = {
            "startup": startup(),
            "chain": chain(folder, repeat),
            "ladder": ladder(folder, repeat),
            "check": grading(folder),
            "grade": grade_class(folder),
            "peers": run_peers(options.quick, options.timeout),
        }
    # Issue 19's scale targets (benchmarks/scale.py): each a child process measured in CPU.
    scale_table, per_phase = scale.measure(options.quick)
    results["scale"] = {"rows": scale_table, "phases": {str(n): t for n, t in per_phase.items()}}
    info["load_average_end"] = [round(x, 2) for x in os.getloadavg()]
    info["total_seconds"] = round(time.perf_counter() - started, 1)
    rows: list[Row] = targets(results, options.timeout, MECHANICS_N, LCAPY_N)
    rows += scale_rows(scale_table)
    print(render(rows))
    if per_phase:
        print("\nper-phase CPU seconds of the chain, in process (benchmarks/phases.py):")
        print(phases.table(sorted(per_phase), per_phase))
    print(
        f"\n{info['cpus']} cpus, load average {info['load_average_start']} at start, "
        f"{info['load_average_end']} at end; {info['total_seconds']} s in all"
    )
    document = {
        "machine": info,
        "options": {"quick": options.quick, "repeat": repeat, "timeout": options.timeout},
        "results": results,
        "table": [asdict(row) for row in rows],
    }
    with open(options.json, "w", encoding="utf-8", newline="\n") as stream:
        stream.write(json.dumps(document, indent=2, default=str) + "\n")
    print(f"results written to {options.json}")
    if any(row.result == "ERROR" for row in rows):
        return 2
    return 1 if any(row.result == "FAIL" for row in rows) else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
