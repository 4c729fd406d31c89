"""Generate the synthetic lab data sets in models/data/ from known parameters, with stated
noise, for ``modelgen fit`` (its tests, docs/fit.md and the tutorial).

Each response is integrated from equations written out here by hand (not from modelgen's
derivation, so that a fit that recovers the parameters checks the derivation too), by scipy's
solve_ivp at rtol 1e-10, sampled, and given Gaussian noise of the stated standard deviation from
a seeded generator: the same files on every run. Run from the repository root:

    python scripts/make_fit_data.py            # writes models/data/*.csv
    python scripts/make_fit_data.py --check    # fails if a file differs from what it would write

``DATASETS`` also serves the tests (``dataset(name, seed)`` draws a new noise realisation).
"""

from __future__ import annotations

import itertools
import math
import sys
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy
from scipy.integrate import solve_ivp

ROOT = Path(__file__).resolve().parent.parent
FOLDER = ROOT / "models" / "data"


@dataclass(frozen=True)
class Dataset:
    name: str  # the file models/data/<name>.csv
    spec: str  # the bundled model it is data of
    truth: dict[str, float]  # the parameters it was made with
    known: dict[str, float]  # the ones a fit is told (--param); the rest are estimated
    noise: dict[str, float]  # standard deviation of the noise on each output column
    t_end: float
    samples: int
    x0: tuple[float, ...]
    rhs: Callable[[float, object, dict[str, float]], list[float]]
    inputs: dict[str, Callable[[float], float]]  # columns of the signals, as functions of t
    outputs: dict[str, Callable[[object, dict[str, float]], float]]
    seed: int
    uneven: bool = False  # jittered sample times
    breaks: tuple[float, ...] = ()  # where an input jumps: a sample and a restart there
    note: str = ""


def _step(amplitude: float, start: float) -> Callable[[float], float]:
    return lambda t: amplitude if t >= start else 0.0


def _stairs(t: float) -> float:
    return -2.0 if t >= 2.5 else 3.0 if t >= 1.0 else 0.0


def _msd(t: float, x: object, p: dict[str, float], u: Callable[[float], float]) -> list[float]:
    q, v = x  # type: ignore[misc]
    return [v, (u(t) - p["b"] * v - p["k"] * q) / p["m"]]


def _motor(t: float, x: object, p: dict[str, float]) -> list[float]:
    i, w = x  # type: ignore[misc]
    volts = 12.0 if t >= 0.2 else 0.0
    return [(volts - p["R"] * i - p["Ke"] * w) / p["L"], (p["Kt"] * i - p["b"] * w) / p["J"]]


def _rc(t: float, x: object, p: dict[str, float]) -> list[float]:
    (v,) = x  # type: ignore[misc]
    return [(5.0 - v) / (p["R"] * p["C"])]


def _coulomb(t: float, x: object, p: dict[str, float]) -> list[float]:
    q, v = x  # type: ignore[misc]
    if v == 0.0 and abs(p["k"] * q) <= p["F0"]:
        return [0.0, 0.0]  # stuck: static friction holds the spring
    return [v, (-p["k"] * q - p["F0"] * math.copysign(1.0, v)) / p["m"]]


def _pendulum(t: float, x: object, p: dict[str, float]) -> list[float]:
    theta, w = x  # type: ignore[misc]
    return [w, (-p["b"] * w - p["m"] * 9.81 * p["l"] * math.sin(theta)) / p["J"]]


MSD = {"m": 2.0, "b": 3.0, "k": 20.0}
DATASETS = {
    d.name: d
    for d in (
        Dataset(
            "msd_step",
            "mass_spring_damper",
            MSD,
            {},
            {"y": 0.002},
            5.0,
            501,
            (0.0, 0.0),
            lambda t, x, p: _msd(t, x, p, _step(5.0, 0.5)),
            {"u": _step(5.0, 0.5)},
            {"y": lambda x, p: x[0]},
            seed=1,
            breaks=(0.5,),
            note="a 5 N step of the control force u at t = 0.5 s, the mass at rest at q = 0",
        ),
        Dataset(
            "msd_free",
            "mass_spring_damper",
            MSD,
            {},
            {"y": 0.0005},
            5.0,
            501,
            (0.1, 0.0),
            lambda t, x, p: _msd(t, x, p, lambda s: 0.0),
            {"u": lambda t: 0.0},
            {"y": lambda x, p: x[0]},
            seed=2,
            note="released from rest at q = 0.1 m, no force applied (u = 0)",
        ),
        Dataset(
            "msd_step_validation",
            "mass_spring_damper",
            MSD,
            {},
            {"y": 0.002},
            4.0,
            301,
            (0.0, 0.0),
            lambda t, x, p: _msd(t, x, p, _stairs),
            {"u": _stairs},
            {"y": lambda x, p: x[0]},
            seed=3,
            uneven=True,
            breaks=(1.0, 2.5),
            note="held-out data: u = 3 N from t = 1 s, -2 N from t = 2.5 s; sampled unevenly",
        ),
        Dataset(
            "dc_motor_speed",
            "dc_motor",
            {"R": 1.0, "L": 0.5, "Ke": 0.05, "Kt": 0.05, "J": 0.01, "b": 0.01},
            {"R": 1.0, "L": 0.5, "J": 0.01},
            {"y": 0.02},
            3.0,
            601,
            (0.0, 0.0),
            _motor,
            {"V": _step(12.0, 0.2)},
            {"y": lambda x, p: x[1]},
            seed=14,
            breaks=(0.2,),
            note="a 12 V armature step at t = 0.2 s; R, L (measured on the bench) and J "
            "(from the data sheet) known",
        ),
        Dataset(
            "rc_charging",
            "rc_lowpass",
            {"R": 10e3, "C": 100e-6},
            {"C": 100e-6},
            {"v_out": 0.02},
            5.0,
            251,
            (0.0,),
            _rc,
            {"v_in": lambda t: 5.0},
            {"v_out": lambda x, p: x[0]},
            seed=5,
            note="charging through R from 0 V to a 5 V source; C = 100 uF known",
        ),
        Dataset(
            "coulomb_stop",
            "coulomb_friction",
            {"m": 1.0, "k": 4.0, "F0": 0.5},
            {"m": 1.0},
            {"y": 0.002},
            4.5,
            451,
            (0.6, 0.0),
            _coulomb,
            {"u": lambda t: 0.0},
            {"y": lambda x, p: x[0]},
            seed=6,
            note="released at q = 0.6 m; the oscillation decays linearly and the mass stops "
            "before the spring can pull it back; m known",
        ),
        Dataset(
            "pendulum_swing",
            "pendulum",
            {"J": 0.045, "b": 0.01, "m": 0.5, "l": 0.3},
            {"m": 0.5, "l": 0.3},
            {"y": 0.002},
            6.0,
            601,
            (1.2, 0.0),
            _pendulum,
            {"u": lambda t: 0.0},
            {"y": lambda x, p: x[0]},
            seed=7,
            note="a free swing released at 1.2 rad (far from linear); m and l known",
        ),
    )
}


def times_of(data: Dataset) -> numpy.ndarray:
    times = numpy.linspace(0.0, data.t_end, data.samples)
    if data.uneven:
        rng = numpy.random.default_rng(data.seed + 1000)
        step = data.t_end / (data.samples - 1)
        times[1:-1] += rng.uniform(-0.4, 0.4, data.samples - 2) * step
        for at in data.breaks:  # an input's jump falls on a sample
            times[numpy.argmin(numpy.abs(times - at))] = at
    return times


def response(data: Dataset, truth: dict[str, float] | None = None) -> tuple[numpy.ndarray, ...]:
    """The noise-free samples: times and each output column."""
    p = truth or data.truth
    times = times_of(data)
    states = _integrate(data, p, times)
    columns = [[data.outputs[name](x, p) for x in states] for name in data.outputs]
    return (times, *map(numpy.array, columns))


def _integrate(data: Dataset, p: dict[str, float], times: numpy.ndarray) -> list[object]:
    if data.name != "coulomb_stop":
        states: list[object] = []
        edges = [0.0, *data.breaks, data.t_end]
        state = numpy.array(data.x0, dtype=float)
        for k, (left, right) in enumerate(itertools.pairwise(edges)):
            last = k == len(edges) - 2
            inside = times[(times >= left) & ((times <= right) if last else (times < right))]
            # Inside a piece the input is the piece's own (a jump at its end is the next one's).
            before = right if last else right - 1e-9

            def rhs(t: float, x: object, p: dict[str, float], end: float = before) -> list[float]:
                return data.rhs(min(t, end), x, p)

            solution = solve_ivp(
                rhs,
                (left, right),
                state,
                args=(p,),
                t_eval=inside if last else [*inside, right],
                rtol=1e-11,
                atol=1e-13,
                method="DOP853",
            )
            states.extend(solution.y.T[: len(inside)])
            state = solution.y[:, -1]
        return states
    # Stick-slip by hand: integrate each half-swing to the velocity's zero, then stop when the
    # spring cannot overcome F0 (static friction holds it there).
    result: list[object] = []
    state, start = numpy.array(data.x0, dtype=float), 0.0
    while len(result) < len(times):
        sign = -math.copysign(1.0, state[0])  # the mass moves towards q = 0

        def rhs(t: float, x: object, p: dict[str, float], s: float = sign) -> list[float]:
            q, v = x  # type: ignore[misc]
            return [v, (-p["k"] * q - p["F0"] * s) / p["m"]]

        def stop(
            t: float, x: object, p: dict[str, float], s: float = sign, at: float = start
        ) -> float:
            return x[1] * s + (1.0 if t == at else 0.0)  # type: ignore[index]

        stop.terminal, stop.direction = True, -1  # type: ignore[attr-defined]
        wanted = times[len(result) :]
        solution = solve_ivp(
            rhs,
            (start, data.t_end),
            state,
            args=(p,),
            t_eval=wanted,
            events=stop,
            rtol=1e-12,
            atol=1e-14,
        )
        result.extend(solution.y.T)
        if solution.status != 1:
            break
        start = float(solution.t_events[0][0])
        state = numpy.array([solution.y_events[0][0][0], 0.0])
        if abs(p["k"] * state[0]) <= p["F0"]:
            result.extend(state.copy() for _ in times[len(result) :])
    return result


def dataset(data: Dataset, seed: int | None = None) -> str:
    """The CSV text: a comment block saying how it was made, a header, the samples."""
    times, *clean = response(data)
    rng = numpy.random.default_rng(data.seed if seed is None else seed)
    noisy = [c + rng.normal(0.0, data.noise[name], len(c)) for c, name in zip(clean, data.outputs)]
    truth = ", ".join(f"{k} = {v:g}" for k, v in data.truth.items())
    noise = ", ".join(f"{k} {v:g}" for k, v in data.noise.items())
    lines = [
        f"# {data.name}: synthetic data of models/{data.spec}.yaml, made by scripts/make_fit_data.py",
        f"# {data.note}",
        f"# true parameters: {truth}",
        f"# noise: Gaussian, standard deviation {noise} (seed {data.seed if seed is None else seed})",
        ",".join(["t", *data.inputs, *data.outputs]),
    ]
    for k, t in enumerate(times):
        cells = [t, *(f(t) for f in data.inputs.values()), *(c[k] for c in noisy)]
        lines.append(",".join(f"{v:.10g}" for v in cells))
    return "\n".join(lines) + "\n"


def main(argv: list[str]) -> int:
    check = "--check" in argv
    FOLDER.mkdir(exist_ok=True)
    stale = []
    for data in DATASETS.values():
        path = FOLDER / f"{data.name}.csv"
        text = dataset(data)
        if check:
            if not path.exists() or path.read_text() != text:
                stale.append(path.name)
        else:
            path.write_text(text)
    if stale:
        print(f"stale: {', '.join(stale)} (run python scripts/make_fit_data.py)")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
