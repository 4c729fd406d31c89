"""Speed of ``modelgen fit`` (issue 21): the targets are 3 parameters of an LTI 2-state model
(the mass-spring-damper) fitted to 2,000 samples in under 2 s, and 5 parameters of a 10-state
chain (benchmarks/specs.chain_yaml(5): five bodies, the stiffnesses estimated, the masses and
dampers known) in under 20 s.

    python benchmarks/fit.py [--json FILE]

Each case derives the model, makes its data (the model's own exact response to a force step,
plus seeded Gaussian noise of 0.1 % of the response's range), then times the fit alone and the
whole (derive + fit) in this process. The MSD starts from the default guesses (1); the chain
from a rough guess of every stiffness (20 N/m, the truth being 15 to 35 N/m), as a user who
knows the order of magnitude would give. Exit 0 when both targets pass, 1 otherwise.
"""

from __future__ import annotations

import json
import os
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
sys.path.insert(0, str(HERE))
sys.path.insert(0, str(ROOT))

import numpy
import specs

from modelgen.analysis.fit.data import Measured
from modelgen.analysis.fit.estimate import fit
from modelgen.analysis.fit.predictor import Predictor, Start
from modelgen.analysis.substitute import settings_map
from modelgen.api import build


def case(
    path: str,
    truth: dict[str, float],
    known: dict[str, float],
    samples: int,
    guesses: dict[str, float] | None = None,
) -> dict:
    started = time.perf_counter()
    model = build(path)
    form = model.state_space
    values = settings_map(model.spec, [f"{k}={v!r}" for k, v in {**truth, **known}.items()], "x")
    times = numpy.linspace(0.0, 10.0, samples)
    signals = numpy.zeros((samples, len(form.inputs) + len(form.disturbances)))
    signals[times >= 1.0, 0] = 1.0
    start = Start(dict.fromkeys(range(len(form.states)), 0.0), {}, ())
    clean = Predictor(model, [], values, times, signals, [0], numpy.zeros(1), start, "zoh")
    y = clean.predict(numpy.array([]))[:, 0]
    noise = 1e-3 * (y.max() - y.min())
    y = y + numpy.random.default_rng(21).normal(0.0, noise, samples)
    names = [s.name for s in (*form.inputs, *form.disturbances)]
    measured = Measured(
        "benchmark",
        tuple(times),
        {name: tuple(signals[:, j]) for j, name in enumerate(names)},
        {form.outputs[0]: tuple(y)},
        (),
    )
    given = settings_map(model.spec, [f"{k}={v!r}" for k, v in known.items()], "x")
    initial = {s.meaning: 0.0 for s in form.states}
    begin = time.perf_counter()
    result = fit(model, measured, list(truth), params=given, initial=initial, guesses=guesses)
    fitted = time.perf_counter() - begin
    if "-v" in sys.argv:
        print([(e.name, e.value, e.low, e.high) for e in result.estimates], result.notes)
    covered = all(e.low is not None and e.low <= truth[e.name] <= e.high for e in result.estimates)
    return {
        "states": len(form.states),
        "parameters": len(truth),
        "samples": samples,
        "fit_s": round(fitted, 3),
        "total_s": round(time.perf_counter() - started, 3),
        "evaluations": result.evaluations,
        "path": result.path,
        "identifiable": result.identifiability.identifiable,
        "intervals_cover_truth": covered,
    }


def main(argv: list[str]) -> int:
    with tempfile.TemporaryDirectory() as folder:
        chain = os.path.join(folder, "chain_5.yaml")
        Path(chain).write_text(specs.chain_yaml(5), encoding="utf-8")
        chain_truth = {f"k{i}": 10.0 + 5 * i for i in range(1, 6)}
        chain_known = {f"m{i}": 1.0 for i in range(1, 6)} | {f"b{i}": 0.8 for i in range(1, 6)}
        results = {
            "msd_3_parameters_2000_samples": case(
                os.fspath(ROOT / "models" / "mass_spring_damper.yaml"),
                {"m": 2.0, "b": 3.0, "k": 20.0},
                {},
                2000,
            )
            | {"target_s": 2.0},
            "chain_10_states_5_parameters": case(
                chain, chain_truth, chain_known, 2000, dict.fromkeys(chain_truth, 20.0)
            )
            | {"target_s": 20.0},
        }
    ok = True
    for name, row in results.items():
        passed = row["fit_s"] < row["target_s"] and row["identifiable"]
        ok &= passed
        print(
            f"{name}: fit {row['fit_s']:.3f} s (derive + fit {row['total_s']:.3f} s), "
            f"{row['evaluations']} evaluations, target {row['target_s']:g} s: "
            f"{'pass' if passed else 'FAIL'}; intervals cover the truth: "
            f"{row['intervals_cover_truth']}"
        )
    if "--json" in argv:
        Path(argv[argv.index("--json") + 1]).write_text(json.dumps(results, indent=2) + "\n")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
