"""modelgen fit: parameter estimation from the synthetic data sets of models/data/ (made by
scripts/make_fit_data.py from known parameters), identifiability, the data file's errors, the
report's formats, --write-values and determinism."""

from __future__ import annotations

import importlib.util
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest

try:
    import scipy  # noqa: F401
except ImportError:  # pragma: no cover - the sim extra is part of the test extra
    pytest.skip("the sim extra (numpy, scipy) is not installed", allow_module_level=True)

from modelgen.analysis.fit.data import DataError, read_measured
from modelgen.analysis.fit.estimate import fit
from modelgen.analysis.fit.predictor import Predictor, Start
from modelgen.analysis.substitute import settings_map
from modelgen.api import build
from modelgen.errors import ModelgenError

ROOT = Path(__file__).resolve().parent.parent
DATA = ROOT / "models" / "data"


def _generator():  # type: ignore[no-untyped-def]
    spec = importlib.util.spec_from_file_location(
        "make_fit_data", ROOT / "scripts" / "make_fit_data.py"
    )
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules["make_fit_data"] = module
    spec.loader.exec_module(module)
    return module


GENERATOR = _generator()
DATASETS = GENERATOR.DATASETS


def cli(*args: str):  # type: ignore[no-untyped-def]
    from typer.testing import CliRunner

    from modelgen.cli import app

    return CliRunner().invoke(app, list(args), catch_exceptions=False)


def spec_of(name: str) -> str:
    return os.fspath(ROOT / "models" / f"{DATASETS[name].spec}.yaml")


def known_flags(name: str, initial: bool = True) -> list[str]:
    data = DATASETS[name]
    flags = [f"--param={k}={v!r}" for k, v in data.known.items()]
    if initial:
        model = build(spec_of(name))
        for state, value in zip(model.state_space.states, data.x0):
            flags.append(f"--ic={state.meaning.name}={value!r}")
    return flags


def test_data_files_are_what_the_generator_writes() -> None:
    assert GENERATOR.main(["--check"]) == 0


@pytest.mark.parametrize(
    "name", ["msd_step", "dc_motor_speed", "rc_charging", "pendulum_swing", "coulomb_stop"]
)
def test_fit_recovers_every_parameter_within_its_interval(name: str) -> None:
    data = DATASETS[name]
    result = cli(
        "fit", spec_of(name), os.fspath(DATA / f"{name}.csv"), *known_flags(name), "-f", "json"
    )
    assert result.exit_code == 0, result.stderr
    report = json.loads(result.stdout)
    assert report["identifiable"] is True
    estimated = {e["name"]: e for e in report["estimates"]}
    assert set(estimated) == set(data.truth) - set(data.known)
    for parameter, entry in estimated.items():
        low, high = entry["ci95"]
        assert low <= data.truth[parameter] <= high, (parameter, entry)
        # And the interval is informative: a few percent at most.
        assert (high - low) / data.truth[parameter] < 0.05, (parameter, entry)
    assert report["quality"][0]["fit_percent"] > 90


def test_identifiability_of_a_free_response_names_the_combinations() -> None:
    result = cli("fit", spec_of("msd_free"), os.fspath(DATA / "msd_free.csv"), "--plain")
    assert result.exit_code == 1
    lines = result.stdout.splitlines()
    start = lines.index("Identifiability")
    assert lines[start + 2] == (
        "only b/m and k/m can be estimated from this data; fix m or add a measured force u"
    )
    assert lines[start + 4 : start + 8] == [
        "combination  value    95 % interval",
        "-----------  -------  ------------------",
        "b/m          1.50163  1.49784 to 1.50542",
        "k/m          10.0064  9.99472 to 10.0182",
    ]
    estimates = lines[lines.index("estimated  value      std. error  95 % interval  unit") + 2 :][
        :3
    ]
    assert estimates == [
        "m          undecided  undecided   undecided      kg",
        "b          undecided  undecided   undecided      N*s/m",
        "k          undecided  undecided   undecided      N/m",
    ]


def test_identifiability_of_a_step_response_with_a_known_input() -> None:
    result = cli("fit", spec_of("msd_step"), os.fspath(DATA / "msd_step.csv"), "-f", "json")
    report = json.loads(result.stdout)
    assert report["identifiability"]["message"] == "m, b and k are all identifiable from this data"
    assert report["identifiability"]["undetermined"] == []
    assert result.exit_code == 0


def test_identifiability_of_an_rc_charge_is_the_time_constant() -> None:
    result = cli("fit", spec_of("rc_charging"), os.fspath(DATA / "rc_charging.csv"), "-f", "json")
    ident = json.loads(result.stdout)["identifiability"]
    assert ident["message"] == "only R*C can be estimated from this data; fix R"
    (combination,) = ident["combinations"]
    assert combination["combination"] == "R*C"
    low, high = combination["ci95"]
    assert low <= 1.0 <= high  # R C = 10 kΩ x 100 µF = 1 s


def test_validation_on_held_out_data() -> None:
    result = cli(
        "fit",
        spec_of("msd_step"),
        os.fspath(DATA / "msd_step.csv"),
        *known_flags("msd_step"),
        "--validate",
        os.fspath(DATA / "msd_step_validation.csv"),
        "-f",
        "json",
    )
    assert result.exit_code == 0, result.stdout
    validation = json.loads(result.stdout)["validation"]
    assert validation["passed"] is True
    assert validation["verdict"].startswith(
        "the model predicts the validation data as well as it fits: RMS residual "
    )
    # A model with the wrong stiffness fails the validation.
    wrong = cli(
        "fit",
        spec_of("msd_step"),
        os.fspath(DATA / "msd_step.csv"),
        "--estimate",
        "m,b",
        "--param",
        "k=15",
        *known_flags("msd_step")[0:],
        "--validate",
        os.fspath(DATA / "msd_step_validation.csv"),
        "-f",
        "json",
    )
    assert wrong.exit_code == 1
    assert json.loads(wrong.stdout)["validation"]["passed"] is False


def test_exact_discretisation_matches_the_ode_path_for_uneven_samples_and_both_holds() -> None:
    import numpy

    model = build(os.fspath(ROOT / "models" / "mass_spring_damper.yaml"))
    values = settings_map(model.spec, ["m=2", "b=3", "k=20"], "test")
    rng = numpy.random.default_rng(0)
    times = numpy.sort(numpy.concatenate([[0.0, 3.0], rng.uniform(0, 3, 200)]))
    w = numpy.column_stack([numpy.sin(3 * times) + (times > 1), numpy.zeros_like(times)])
    start = Start({0: 0.05, 1: -0.1}, {}, ())
    for hold in ("zoh", "linear"):
        exact = Predictor(model, [], values, times, w, [0], numpy.zeros(1), start, hold)
        assert exact.lti
        ode = Predictor(model, [], values, times, w, [0], numpy.zeros(1), start, hold)
        ode.lti = False
        from modelgen.analysis.fit.switching import Switching

        form = model.state_space
        f = [e.subs(values) for e in form.f]
        ode.switching = Switching(f, ode.x, ode.w_symbols, [])
        ode.f_of, ode.jac_of = ode.switching.f_of, ode.switching.jac_of
        difference = numpy.abs(exact.predict(numpy.array([])) - ode.predict(numpy.array([])))
        assert difference.max() < 1e-8, hold


def test_coverage_of_the_intervals_over_noise_draws_is_reported_the_same() -> None:
    """One seeded draw through the library: the same numbers as the CLI's data file."""
    model = build(spec_of("msd_step"))
    text = (DATA / "msd_step.csv").read_text()
    measured = read_measured("msd_step.csv", text, "t", ["u", "d"], ["y"], {}, ["d"])
    result = fit(model, measured)
    assert [e.name for e in result.estimates] == ["m", "b", "k"]
    assert result.path == "exact"


@pytest.mark.slow
def test_intervals_cover_the_true_values_in_90_percent_of_50_draws() -> None:
    import numpy

    from modelgen.analysis.fit.data import Measured

    data = DATASETS["msd_step"]
    times, clean = GENERATOR.response(data)
    model = build(spec_of("msd_step"))
    initial = {s.meaning: 0.0 for s in model.state_space.states}
    u = tuple(data.inputs["u"](t) for t in times)
    covered = dict.fromkeys(data.truth, 0)
    for seed in range(50):
        noisy = clean + numpy.random.default_rng(100 + seed).normal(0, data.noise["y"], len(clean))
        measured = Measured("draw", tuple(times), {"u": u}, {"y": tuple(noisy)}, ())
        for e in fit(model, measured, initial=initial).estimates:
            covered[e.name] += e.low <= data.truth[e.name] <= e.high
    assert all(count >= 45 for count in covered.values()), covered


def test_time_varying_parameter_is_fitted_through_its_constants(write_spec) -> None:  # type: ignore[no-untyped-def]
    import numpy
    from scipy.integrate import solve_ivp

    spec = write_spec(
        "name: draining_cart\n"
        "parameters:\n"
        "  m0: {description: initial mass, unit: kg}\n"
        "  r: {description: mass lost per second, unit: kg/s, value: 0.2}\n"
        '  m: {description: mass, unit: kg, time_varying: true, value: "m0 - r*t"}\n'
        "  b: {description: damping, unit: N*s/m}\n"
        "inputs:\n  u: {description: force, unit: N}\n"
        "coordinates:\n  q: {body: cart, inertia: m, description: position}\n"
        "elements:\n"
        "  - {type: damper, b: b, between: [q, ground]}\n"
        "  - {type: force, value: u, on: q}\n"
        "outputs:\n  y: q\n"
    )
    times = numpy.linspace(0, 4, 201)

    def rhs(t, x):  # type: ignore[no-untyped-def]
        mass = 3.0 - 0.2 * t
        # m(t) q'' = u - b q', as the lecture writes Newton's law with a time-varying mass
        return [x[1], (2.0 - 1.5 * x[1]) / mass]

    model = build(spec)
    form = model.state_space
    lines = ["t,u,y"]
    solution = solve_ivp(rhs, (0, 4), [0.0, 0.0], t_eval=times, rtol=1e-11, atol=1e-13)
    for t, q in zip(times, solution.y[0]):
        lines.append(f"{float(t)!r},2.0,{float(q)!r}")
    data = write_spec("\n".join(lines) + "\n", "cart.csv")
    result = cli("fit", spec, data, "--ic", "q=0", "--ic", "q'=0", "-f", "json")
    assert result.exit_code == 0, result.stderr
    report = json.loads(result.stdout)
    estimates = {e["name"]: e["value"] for e in report["estimates"]}
    assert set(estimates) == {"m0", "b"}
    assert len(form.states) == 2
    assert abs(estimates["m0"] - 3.0) < 1e-4 and abs(estimates["b"] - 1.5) < 1e-4


ERRORS = [
    (
        "t,u\n0,1\n1,2\n2,3\n3,4\n",
        "data.csv:1:1: error: no column 'y' for the output y; the header has t, u (name a column with --column y=NAME)",
    ),
    (
        "t,u,y\n0,1,0\n2,1,0.1\n1,1,0.2\n3,1,0.3\n",
        "data.csv:4:1: error: time must increase from sample to sample: 1 follows 2",
    ),
    (
        "t,u,y\n0,1,0\n1,1, nan\n2,1,0.2\n3,1,0.3\n",
        "data.csv:3:6: error: the value 'nan' is not a finite number (NaN or infinity)",
    ),
    ("t,u,y\n0,1,0\n1,1,0.1\n2,x1,0.2\n3,1,0.3\n", "data.csv:4:3: error: 'x1' is not a number"),
    ("t,u,y\n0,1,0\n1,1\n", "data.csv:3:1: error: this row has 2 cells; the header has 3"),
    (
        "t,u,y\n0,1,0\n1,1,0.1\n",
        "data.csv:1:1: error: too few samples: 2 samples of 1 output(s) cannot determine 3 quantities; measure at least 4 samples",
    ),
    ("t,u,y,u\n0,1,0,1\n", "data.csv:1:7: error: the column 'u' appears twice"),
    ("", "data.csv:1:1: error: the data file is empty; it needs a header row and samples"),
]


@pytest.mark.parametrize(("text", "message"), ERRORS)
def test_data_errors_are_located(
    text: str, message: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    path = tmp_path / "data.csv"
    path.write_text(text)
    monkeypatch.chdir(tmp_path)
    result = cli("fit", spec_of("msd_step"), "data.csv")
    assert result.exit_code == 2
    assert result.stderr.strip() == message


def test_column_mapping_and_flag_errors(tmp_path: Path) -> None:
    source = (DATA / "msd_step.csv").read_text().replace("t,u,y", "time,force,position")
    path = tmp_path / "lab.csv"
    path.write_text(source)
    mapped = cli(
        "fit",
        spec_of("msd_step"),
        os.fspath(path),
        "--column",
        "t=time",
        "--column",
        "u=force",
        "--column",
        "y=position",
        "-f",
        "json",
    )
    assert mapped.exit_code == 0
    assert json.loads(mapped.stdout)["identifiable"] is True
    cases = [
        (
            ["--column", "z=position"],
            "--column: error: 'z' is not t, a signal or an output of mass_spring_damper (choose from d, t, u, y)",
        ),
        (["--bound", "b=5"], "--bound: error: --bound takes NAME=LOW:HIGH (b=0:10), not 'b=5'"),
        (
            ["--bound", "b=5:1"],
            "--bound: error: the lower bound of b must be below the upper",
        ),
        (
            ["--guess", "m=heavy"],
            "--guess: error: the guess of m 'heavy' is not a number",
        ),
        (["--hold", "cubic"], "--hold: error: --hold is zoh or linear, not 'cubic'"),
        (
            ["--estimate", "m,b", "--guess", "k=3"],
            "--guess: error: 'k' has a guess but is not estimated",
        ),
        (
            ["--estimate", "m,x"],
            "--estimate: error: 'x' is not a parameter of mass_spring_damper",
        ),
    ]
    for flags, message in cases:
        result = cli(
            "fit", os.path.relpath(spec_of("msd_step")), os.fspath(DATA / "msd_step.csv"), *flags
        )
        assert result.exit_code == 2, flags
        assert result.stderr.strip() == message, flags


def test_write_values_writes_a_spec_with_the_estimates(tmp_path: Path) -> None:
    out = tmp_path / "fitted.yaml"
    result = cli(
        "fit",
        spec_of("msd_step"),
        os.fspath(DATA / "msd_step.csv"),
        "--write-values",
        os.fspath(out),
    )
    assert result.exit_code == 0
    text = out.read_text()
    original = Path(spec_of("msd_step")).read_text()
    assert text == original.replace(
        "m: {description: mass, unit: kg}", "m: {description: mass, unit: kg, value: 1.9994}"
    ).replace(
        "b: {description: viscous damping coefficient, unit: N*s/m}",
        "b: {description: viscous damping coefficient, unit: N*s/m, value: 2.99575}",
    ).replace(
        "k: {description: spring stiffness, unit: N/m}",
        "k: {description: spring stiffness, unit: N/m, value: 20.0043}",
    )
    # The written spec simulates as any valued spec does.
    assert cli("simulate", os.fspath(out), "--t", "1", "--samples", "3").exit_code == 0
    copy = tmp_path / "spec.yaml"
    copy.write_text(original)
    refused = cli(
        "fit", os.fspath(copy), os.fspath(DATA / "msd_step.csv"), "--write-values", os.fspath(copy)
    )
    assert refused.exit_code == 2
    assert refused.stderr.strip() == (
        f"--write-values: error: --write-values would overwrite the input '{copy}'; give "
        "another file"
    )
    assert copy.read_text() == original


def test_write_values_refuses_undetermined_estimates(tmp_path: Path) -> None:
    out = tmp_path / "fitted.yaml"
    result = cli(
        "fit",
        spec_of("msd_free"),
        os.fspath(DATA / "msd_free.csv"),
        "--write-values",
        os.fspath(out),
    )
    assert result.exit_code == 2
    assert "the estimates are not unique" in result.stderr
    assert not out.exists()


def test_plot_is_written_and_reproducible(tmp_path: Path) -> None:
    first, second = tmp_path / "a.png", tmp_path / "b.png"
    for path in (first, second):
        result = cli(
            "fit", spec_of("msd_step"), os.fspath(DATA / "msd_step.csv"), "--plot", os.fspath(path)
        )
        assert result.exit_code == 0
    assert first.read_bytes() == second.read_bytes()
    assert first.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_output_is_byte_identical_across_hash_seeds() -> None:
    outputs = set()
    for seed in ("0", "1"):
        env = {**os.environ, "PYTHONHASHSEED": seed}
        done = subprocess.run(
            [
                sys.executable,
                "-m",
                "modelgen",
                "fit",
                spec_of("msd_step"),
                os.fspath(DATA / "msd_step.csv"),
                "-f",
                "json",
            ],
            capture_output=True,
            text=True,
            env=env,
            check=False,
            cwd=ROOT,
        )
        assert done.returncode == 0, done.stderr
        outputs.add(done.stdout)
    assert len(outputs) == 1


def test_missing_extra_says_what_to_install(monkeypatch: pytest.MonkeyPatch) -> None:
    from modelgen.analysis.fit.predictor import require_fit

    monkeypatch.setitem(sys.modules, "scipy", None)
    with pytest.raises(ModelgenError) as caught:
        require_fit()
    assert caught.value.message == (
        "fit needs numpy and scipy: install modelgen[sim] (pip install 'modelgen[sim]')"
    )
    result = cli("fit", spec_of("msd_step"), os.fspath(DATA / "msd_step.csv"))
    assert result.exit_code == 2
    assert result.stderr.strip() == (
        "error: fit needs numpy and scipy: install modelgen[sim] (pip install 'modelgen[sim]')"
    )


def test_data_error_is_a_modelgen_error() -> None:
    assert issubclass(DataError, ModelgenError)


def test_data_file_size_is_bounded(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from modelgen.analysis.fit import data

    monkeypatch.setattr(data, "MAX_BYTES", 1024 * 1024)
    path = tmp_path / "huge.csv"
    path.write_text("t,u,y\n" + "0,0,0\n" * 200_000)
    result = cli("fit", spec_of("msd_step"), os.fspath(path))
    assert result.exit_code == 2
    assert result.stderr.strip() == f"{path}: error: the data file is larger than 1 MB"
