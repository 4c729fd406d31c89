"""Per-phase CPU time of the whole pipeline on the N-body chain, in one process, and the growth
exponent of each phase between two sizes, so that a quadratic phase shows by name (issue 19).

    python benchmarks/phases.py [N ...]          # default: 1000 10000
    python benchmarks/phases.py --floor N ...    # also the lean sparse-assembly floor (peers.py)
    python benchmarks/phases.py --general N ...  # also each N with modelgen/expr/fast.py off

The phases: yaml (events -> located tree), spec (the spec pass), law (Newton), canonical,
classify, state (state form and A..F), json (rendering and json text). Each is timed with
``time.process_time`` (CPU of this process), so a loaded machine changes the figures less than
wall time would. The run's limits are lifted: this measures the work, not the guard.
"""

from __future__ import annotations

import argparse
import gc
import math
import os
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

HERE = Path(__file__).resolve().parent
sys.path.insert(0, str(HERE.parent))
sys.path.insert(0, str(HERE))

PHASES = ("yaml", "spec", "law", "canonical", "classify", "state", "json")


def tune_gc() -> None:
    """As the CLI runs (cli/app.guarded): imports frozen, the young generation collected less
    often."""
    gc.freeze()
    gc.set_threshold(100_000, 50, 1000)


def measure(n: int, general: bool = False) -> dict[str, float]:
    """CPU seconds per phase for the chain of ``n`` bodies; ``general``: with the direct
    construction of sums and products (modelgen/expr/fast.py) switched off, as a comparison
    in the same run."""
    from modelgen.expr import fast

    if general:
        with fast.general():
            return measure(n)
    tune_gc()
    import specs

    from modelgen.analysis.canonical import canonical
    from modelgen.analysis.classify import classify
    from modelgen.analysis.model import Model
    from modelgen.analysis.statespace import state_space
    from modelgen.analysis.variables import variables_of
    from modelgen.laws import derive
    from modelgen.render.json_output import state_json
    from modelgen.spec.load import load_spec_tree
    from modelgen.spec.yamltree import read_tree

    text = specs.chain_yaml(n)
    with tempfile.TemporaryDirectory() as folder:
        path = os.path.join(folder, f"chain{n}.yaml")
        Path(path).write_text(text, encoding="utf-8")
        times: dict[str, float] = {}

        def timed(phase: str, work: Any) -> Any:
            started = time.process_time()
            result = work()
            times[phase] = time.process_time() - started
            return result

        tree = timed("yaml", lambda: read_tree(path))
        spec = timed("spec", lambda: load_spec_tree(tree, path))
        derivation = timed("law", lambda: derive(spec))
        variables = variables_of(derivation)
        odes = timed(
            "canonical",
            lambda: tuple(canonical(r, i, variables) for i, r in enumerate(derivation.residuals)),
        )
        classification = timed("classify", lambda: classify(odes, variables))
        taken = frozenset(spec.namespace.names()) | frozenset(derivation.unknowns)
        form = timed(
            "state",
            lambda: state_space(
                odes,
                variables,
                derivation.outputs,
                spec.state_names,
                taken=taken,
                lti=classification.lti,
            ),
        )
        model = Model(derivation, variables, odes, classification, form)
        timed("json", lambda: state_json(model))
    return times


def floor(n: int) -> float:
    """CPU seconds of the lean hand-rolled sparse assembly of the same A, B (peers.py)."""
    import peers

    started = time.process_time()
    peers.lean_chain(n)
    return time.process_time() - started


def growth(small: float, large: float, n_small: int, n_large: int) -> float:
    if small <= 0 or large <= 0:
        return float("nan")
    return math.log(large / small) / math.log(n_large / n_small)


def table(
    sizes: list[int],
    runs: dict[int, dict[str, float]],
    general: dict[int, dict[str, float]] | None = None,
) -> str:
    """The per-phase table; with ``general``, a column per N of the same phases measured with
    expr/fast.py off."""
    head = ["phase", *(f"N={n} s" for n in sizes)]
    if len(sizes) >= 2:
        head.append(f"growth {sizes[0]}->{sizes[-1]}")
    head += [f"N={n} general s" for n in sizes if general]
    rows = [head]
    for phase in (*PHASES, "total"):
        values = [runs[n][phase] if phase != "total" else sum(runs[n].values()) for n in sizes]
        row = [phase, *(f"{v:.3f}" for v in values)]
        if len(sizes) >= 2:
            row.append(f"N^{growth(values[0], values[-1], sizes[0], sizes[-1]):.2f}")
        for n in sizes if general else ():
            before = general[n][phase] if phase != "total" else sum(general[n].values())
            row.append(f"{before:.3f}")
        rows.append(row)
    widths = [max(len(r[i]) for r in rows) for i in range(len(head))]
    return "\n".join("  ".join(c.ljust(w) for c, w in zip(r, widths)).rstrip() for r in rows)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sizes", nargs="*", type=int, default=[1000, 10000])
    parser.add_argument("--floor", action="store_true", help="also time the lean floor")
    parser.add_argument(
        "--general", action="store_true", help="also time each N with expr/fast.py off"
    )
    args = parser.parse_args()
    import sympy  # noqa: F401  (imports are not a phase)

    runs: dict[int, dict[str, float]] = {}
    general: dict[int, dict[str, float]] = {}
    if args.general:
        measure(10)  # sympy's first-call imports (sympy.tensor), paid by neither column
    for n in args.sizes:
        if args.general:
            general[n] = measure(n, general=True)
        runs[n] = measure(n)
    print(table(args.sizes, runs, general))
    if args.floor:
        for n in args.sizes:
            lean = floor(n)
            total = sum(runs[n].values())
            print(f"floor N={n}: {lean:.3f} s; pipeline / floor = {total / lean:.2f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
