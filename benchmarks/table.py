"""The benchmark table: one row per measurement, with the issue's targets judged PASS/FAIL."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import asdict, dataclass
from typing import Any

Run = dict[str, Any]  # {seconds, peak_mb, ok, error, ...} from run.py's measurements


@dataclass(frozen=True)
class Row:
    bench: str
    n: str = ""
    seconds: str = ""  # modelgen's wall time (for a floor row, that command's)
    peak_mb: str = ""
    peer_s: str = ""
    peer_mb: str = ""
    ratio: str = ""  # peer / modelgen, or the margin over a floor
    target: str = ""
    # PASS, FAIL, ERROR (a crash or a wrong result), SKIP (--quick), UNKNOWN (the peer timed
    # out and the lower bound does not reach the target), blank: the row has no target.
    result: str = ""


HEADER = Row("benchmark", "N", "modelgen s", "MB", "peer s", "peer MB", "ratio", "target", "result")


def render(rows: list[Row]) -> str:
    cells = [list(asdict(row).values()) for row in [HEADER, *rows]]
    widths = [max(len(line[i]) for line in cells) for i in range(len(cells[0]))]
    lines = [
        "  ".join(cell.ljust(width) for cell, width in zip(line, widths)).rstrip() for line in cells
    ]
    lines.insert(1, "  ".join("-" * width for width in widths))
    return "\n".join(lines)


def _s(run: Run | None) -> str:
    if run is None:
        return "skipped"
    # An error is cut short here to keep the table readable; the JSON holds it in full.
    return f"{run['seconds']:.2f}" if run["ok"] else f"error: {run['error']}"[:40]


def _mb(run: Run | None) -> str:
    return f"{run['peak_mb']:.0f}" if run and run["ok"] else ""


def _verdict(passed: bool, *runs: Run) -> str:
    return "PASS" if passed else "FAIL" if all(run["ok"] for run in runs) else "ERROR"


def _timed_out(run: Run | None) -> bool:
    return run is not None and not run["ok"] and (run["error"] or "").startswith("timeout")


def _peer_row(
    name: str,
    n: int,
    peer: Run | None,
    mine: Run,
    timeout: float,
    target: str,
    meets: Callable[[float], bool] | None,
) -> Row:
    """The ratio peer / modelgen; a peer that timed out counts as ``timeout`` seconds, so its
    ratio is a lower bound ('>= ...')."""
    bound = _timed_out(peer)
    peer_time = timeout if bound else peer["seconds"] if peer and peer["ok"] else None
    ratio = peer_time / mine["seconds"] if peer_time is not None and mine["ok"] else None
    result = ""
    if meets is not None:
        if peer is None:
            result = "SKIP"
        elif ratio is None:
            result = "ERROR"
        else:
            result = "PASS" if meets(ratio) else "UNKNOWN" if bound else "FAIL"
    return Row(
        name,
        str(n),
        _s(mine),
        _mb(mine),
        f">= {timeout:g}" if bound else _s(peer),
        _mb(peer),
        "" if ratio is None else f"{'>= ' if bound else ''}{ratio:.1f}x",
        target if meets else "",
        result,
    )


def _growth(small: Run, large: Run, key: str) -> float | None:
    if not (small["ok"] and large["ok"]):
        return None
    return math.log(large[key] / small[key]) / math.log(10)


def _chain(chain: dict[str, Any]) -> list[Row]:
    rows = []
    for n, run in chain["cli"].items():
        big = n == 1000
        ok = run["ok"] and run["seconds"] < 10 and run["peak_mb"] < 1024
        rows.append(
            Row(
                "chain: derive --format json",
                str(n),
                _s(run),
                _mb(run),
                target="< 10 s, < 1024 MB" if big else "",
                result=_verdict(ok, run) if big else "",
            )
        )
    for n, run in chain["api"].items():
        work = f" (work {run['work_seconds']:.2f} s)" if run["ok"] else ""
        rows.append(Row("chain: API build + derive_json" + work, str(n), _s(run), _mb(run)))
    # The target is end to end (the process); the growth of the work alone, without
    # the fixed cost of start-up and imports, is shown beside it as a guide.
    for label, key, source in (
        ("process", "seconds", chain["cli"]),
        ("API work, no imports", "work_seconds", chain["api"]),
    ):
        exponent = _growth(source[100], source[1000], key)
        primary = key == "seconds"
        rows.append(
            Row(
                f"chain: growth 100 -> 1000 ({label})",
                "",
                f"N^{exponent:.2f}" if exponent is not None else "error",
                target="<= N^1.3" if primary else "(guide)",
                result=_verdict(exponent is not None and exponent <= 1.3, source[100], source[1000])
                if primary
                else "",
            )
        )
    for n, run in chain["latex"].items():
        rows.append(Row("chain: latex", str(n), _s(run), _mb(run)))
    return rows


def _startup(start: dict[str, Any]) -> list[Row]:
    floor, sympy_ = start["python -c pass"], start["import sympy"]
    rows = [
        Row("start-up: python -c pass", "", _s(floor), _mb(floor)),
        Row("start-up: python -c 'import sympy'", "", _s(sympy_), _mb(sympy_)),
    ]
    for name, base, margin, over in (
        ("modelgen --help", floor, 0.15, "pass, no sympy"),
        ("modelgen derive MSD", sympy_, 0.5, "import sympy"),
    ):
        run = start[name]
        delta = run["seconds"] - base["seconds"] if run["ok"] and base["ok"] else None
        clean = name != "modelgen --help" or not start["help_imports_sympy"]
        rows.append(
            Row(
                f"start-up: {name}",
                "",
                _s(run),
                _mb(run),
                ratio=f"{delta:+.2f} s" if delta is not None else "",
                target=f"<= +{margin} s over {over}",
                result=_verdict(delta is not None and delta <= margin and clean, run, base),
            )
        )
    return rows


def grade_row(grade: dict[str, Any]) -> Row:
    """`modelgen grade`: 2,000 students x 10 items with the gradebook, < 60 s and < 1 GB."""
    return Row(
        "grade: 2000 x 10 items, gradebook, --jobs 2",
        str(grade["students"]),
        _s(grade),
        _mb(grade),
        target="< 60 s, < 1 GB",
        result=_verdict(grade["ok"] and grade["seconds"] < 60 and grade["peak_mb"] < 1024, grade),
    )


def targets(
    results: dict[str, Any], timeout: float, mechanics_n: tuple[int, ...], lcapy_n: tuple[int, ...]
) -> list[Row]:
    chain, ladder, peers = results["chain"], results["ladder"], results["peers"]
    rows = _chain(chain)
    rows += [
        _peer_row(
            "chain vs sympy.physics.mechanics",
            n,
            peers["mechanics"].get(n),
            chain["cli"][n],
            timeout,
            ">= 50x",
            (lambda r: r >= 50) if n == 100 else None,
        )
        for n in mechanics_n
    ]
    for n, run in ladder.items():
        ok = run["ok"] and run["seconds"] < 5
        rows.append(
            Row(
                "ladder: state --format json",
                str(n),
                _s(run),
                _mb(run),
                target="< 5 s" if n == 100 else "",
                result=_verdict(ok, run) if n == 100 else "",
            )
        )
    rows += [
        _peer_row(
            "ladder vs lcapy Circuit.ss",
            n,
            peers["lcapy"].get(n),
            ladder[n],
            timeout,
            "> 1x (faster)",
            lambda r: r > 1,
        )
        for n in lcapy_n
    ]
    rows += _startup(results["startup"])
    if "grade" in results:
        rows.append(grade_row(results["grade"]))
    check = results["check"]
    rows.append(
        Row(
            "check: 500 x 5 answers, --jobs 2",
            str(check["submissions"]),
            _s(check),
            _mb(check),
            target="< 60 s",
            result=_verdict(check["ok"] and check["seconds"] < 60, check),
        )
    )
    return rows


def scale_rows(table: list[dict[str, Any]]) -> list[Row]:
    """Issue 19's rows from benchmarks/scale.py: what was measured (CPU seconds, a ratio or a
    growth exponent) in the ratio column, judged against the target."""
    return [
        Row(f"scale: {row['row']}", ratio=row["value"], target=row["target"], result=row["verdict"])
        for row in table
    ]
