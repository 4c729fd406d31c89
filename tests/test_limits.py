"""modelgen.limits: the time limit (SIGALRM) and memory cap (RLIMIT_AS) that bound every run."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import threading
import time
from pathlib import Path

import pytest

from modelgen import limits
from modelgen.errors import ModelgenError

ROOT = Path(__file__).resolve().parent.parent


def spin(seconds: float) -> None:
    """Busy Python code (a signal interrupts it between bytecodes, as it would sympy)."""
    end = time.monotonic() + seconds
    while time.monotonic() < end:
        pass


def test_time_limit_stops_a_long_computation() -> None:
    started = time.monotonic()
    with pytest.raises(limits.TimeLimitExceeded) as caught, limits.time_limit(0.2):
        spin(5)
    assert 0.19 < time.monotonic() - started < 1.5
    assert caught.value.render() == "error: the model is too large to decide within 0.2 s"
    assert isinstance(caught.value, ModelgenError)


def test_time_limit_names_what_it_bounds() -> None:
    with (
        pytest.raises(
            limits.TimeLimitExceeded,
            match=r"^error: the answer is too large to decide within 0\.1 s$",
        ),
        limits.time_limit(0.1, "the answer"),
    ):
        spin(5)


def test_time_limit_restores_handler_and_timer() -> None:
    def mine(signum: int, frame: object) -> None:
        raise AssertionError("the previous handler must not run")

    previous = signal.signal(signal.SIGALRM, mine)
    try:
        with limits.time_limit(5):
            pass
        assert signal.getsignal(signal.SIGALRM) is mine
        assert signal.getitimer(signal.ITIMER_REAL) == (0.0, 0.0)
        with pytest.raises(limits.TimeLimitExceeded), limits.time_limit(0.05):
            spin(2)
        assert signal.getsignal(signal.SIGALRM) is mine
        assert signal.getitimer(signal.ITIMER_REAL) == (0.0, 0.0)
    finally:
        signal.signal(signal.SIGALRM, previous)


def test_finished_block_leaves_no_alarm() -> None:
    with limits.time_limit(0.1):
        result = sum(range(1000))
    spin(0.25)  # the alarm was cancelled: nothing fires after the block
    assert result == 499500


def test_nested_limit_keeps_the_outer_one() -> None:
    """A per-answer limit inside a whole-run limit must not cancel the run's timer."""
    started = time.monotonic()
    with (
        pytest.raises(
            limits.TimeLimitExceeded, match=r"the run is too large to decide within 0\.4 s"
        ),
        limits.time_limit(0.4, "the run"),
    ):
        with limits.time_limit(5, "the answer"):
            spin(0.1)
        spin(5)
    assert time.monotonic() - started < 1.5


def test_outer_limit_cuts_a_longer_inner_one() -> None:
    started = time.monotonic()
    with (
        pytest.raises(limits.TimeLimitExceeded, match="the run is too large"),
        limits.time_limit(0.2, "the run"),
        limits.time_limit(30, "the answer"),
    ):
        spin(5)
    assert time.monotonic() - started < 1.5


def test_inner_limit_fires_first_and_outer_continues() -> None:
    with limits.time_limit(5, "the run"):
        with (
            pytest.raises(limits.TimeLimitExceeded, match="the answer is too large"),
            limits.time_limit(0.1, "the answer"),
        ):
            spin(5)
        remaining = signal.getitimer(signal.ITIMER_REAL)[0]
        assert 3.5 < remaining <= 5
    assert signal.getitimer(signal.ITIMER_REAL) == (0.0, 0.0)


@pytest.mark.parametrize("seconds", [0, None, -1])
def test_no_limit(seconds: float | None) -> None:
    with limits.time_limit(seconds):
        spin(0.05)
    assert signal.getitimer(signal.ITIMER_REAL) == (0.0, 0.0)


def test_outside_the_main_thread_runs_unbounded() -> None:
    outcome: list[str] = []

    def work() -> None:
        with limits.time_limit(0.05):
            spin(0.15)
        outcome.append("done")

    thread = threading.Thread(target=work)
    thread.start()
    thread.join()
    assert outcome == ["done"]


@pytest.mark.parametrize(
    "variable, value, expected",
    [
        ("MODELGEN_TIME_LIMIT", "", 60.0),
        ("MODELGEN_TIME_LIMIT", "2.5", 2.5),
        ("MODELGEN_TIME_LIMIT", "0", 0.0),
        ("MODELGEN_MEMORY_LIMIT_MB", "", 2000.0),
        ("MODELGEN_MEMORY_LIMIT_MB", " 750 ", 750.0),
    ],
)
def test_configuration(
    monkeypatch: pytest.MonkeyPatch, variable: str, value: str, expected: float
) -> None:
    monkeypatch.setenv(variable, value)
    read = (
        limits.time_limit_seconds if variable == "MODELGEN_TIME_LIMIT" else limits.memory_limit_mb
    )
    assert read() == expected


@pytest.mark.parametrize("value", ["abc", "-1", "inf", "nan", "1e999"])
def test_error_bad_configuration(monkeypatch: pytest.MonkeyPatch, value: str) -> None:
    monkeypatch.setenv("MODELGEN_TIME_LIMIT", value)
    with pytest.raises(ModelgenError) as caught:
        limits.bounded(lambda: None)
    assert caught.value.render() == (
        f"MODELGEN_TIME_LIMIT: error: must be a number of seconds >= 0 (0 for no limit), "
        f"not {value!r}"
    )


def test_bounded_returns_the_result(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("MODELGEN_TIME_LIMIT", "5")
    monkeypatch.setenv("MODELGEN_MEMORY_LIMIT_MB", "0")
    assert limits.bounded(lambda: 42) == 42
    assert signal.getitimer(signal.ITIMER_REAL) == (0.0, 0.0)


def test_bounded_stops_a_large_derivation(tmp_path: Path) -> None:
    """A real derivation (a 400-body chain takes seconds) is cut at the configured limit.

    In a child process: pytest's plugins (Hypothesis) register gc callbacks, and an alarm that
    fires inside one is swallowed by the interpreter, which no modelgen process has."""
    done = _python(
        f"""
        import os, sys, time
        sys.path.insert(0, {os.fspath(ROOT / "benchmarks")!r})
        import specs
        from modelgen import limits
        from modelgen.api import build
        path = {os.fspath(tmp_path / "chain.yaml")!r}
        with open(path, "w", encoding="utf-8") as handle:
            handle.write(specs.chain_yaml(400))
        started = time.process_time()
        try:
            limits.bounded(lambda: build(path))
        except limits.TimeLimitExceeded as error:
            print(error.render())
        print(time.process_time() - started < 2)
        """,
        MODELGEN_TIME_LIMIT="0.3",
        MODELGEN_MEMORY_LIMIT_MB="0",
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout == (
        f"{tmp_path / 'chain.yaml'}:1:1: error: the model is too large to decide within 0.3 s\n"
        "True\n"
    )


def _python(script: str, **env: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(
        [sys.executable, "-c", textwrap.dedent(script)],
        capture_output=True,
        text=True,
        timeout=60,
        cwd=ROOT,
        check=False,
        env={**os.environ, **env},
    )


def test_memory_cap_turns_exhaustion_into_an_error() -> None:
    """In a child process: the cap applies to the whole process, and is lifted afterwards."""
    done = _python("""
        import resource
        from modelgen import limits
        before = resource.getrlimit(resource.RLIMIT_AS)
        try:
            with limits.memory_cap(400):
                block = bytearray(600 * 2**20)
        except limits.MemoryLimitExceeded as error:
            print(error.render())
        assert resource.getrlimit(resource.RLIMIT_AS) == before
        block = bytearray(600 * 2**20)  # the cap is gone
        print("allocated", len(block) >> 20)
    """)
    assert done.returncode == 0, done.stderr
    assert done.stdout == (
        "error: the model is too large to decide within 400 MB of memory\nallocated 600\n"
    )


def test_memory_cap_never_raises_a_lower_limit() -> None:
    done = _python("""
        import resource
        from modelgen import limits
        resource.setrlimit(resource.RLIMIT_AS, (300 * 2**20, resource.RLIM_INFINITY))
        with limits.memory_cap(2000):
            print(resource.getrlimit(resource.RLIMIT_AS)[0] >> 20)
        print(resource.getrlimit(resource.RLIMIT_AS)[0] >> 20)
    """)
    assert done.returncode == 0, done.stderr
    assert done.stdout == "300\n300\n"


def test_bounded_applies_the_configured_memory_cap() -> None:
    done = _python(
        """
        from modelgen import limits
        try:
            limits.bounded(lambda: bytearray(900 * 2**20))
        except limits.MemoryLimitExceeded as error:
            print(error.render())
    """,
        MODELGEN_MEMORY_LIMIT_MB="500",
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout == "error: the model is too large to decide within 500 MB of memory\n"


def _guarded_is_bounded() -> bool:
    import importlib
    import inspect

    return "bounded" in inspect.getsource(importlib.import_module("modelgen.cli.app").guarded)


@pytest.mark.skipif(
    not _guarded_is_bounded(),
    reason="modelgen/cli/app.py:guarded does not apply modelgen.limits.bounded yet",
)
def test_cli_reports_the_time_limit(tmp_path: Path) -> None:
    sys.path.insert(0, os.fspath(ROOT / "benchmarks"))
    try:
        import specs
    finally:
        sys.path.remove(os.fspath(ROOT / "benchmarks"))
    path = tmp_path / "chain.yaml"
    path.write_text(specs.chain_yaml(400), encoding="utf-8")
    done = subprocess.run(
        [sys.executable, "-m", "modelgen", "derive", os.fspath(path), "--plain"],
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
        env={**os.environ, "MODELGEN_TIME_LIMIT": "0.5"},
    )
    # Located at the spec once it is being read; before that (a busy machine can spend the
    # half second importing sympy) at the limit itself.
    assert (done.returncode, done.stdout) == (2, "")
    assert done.stderr in (
        f"{path}:1:1: error: the model is too large to decide within 0.5 s\n",
        "MODELGEN_TIME_LIMIT: error: the run did not finish within 0.5 s (the limit "
        "MODELGEN_TIME_LIMIT sets)\n",
    )


def test_time_limit_raises_a_given_error_class() -> None:
    """check's per-answer Deadline can be its own subclass and still nest in the run's limit."""

    class Deadline(limits.TimeLimitExceeded):
        pass

    with (
        limits.time_limit(5, "the run"),
        pytest.raises(Deadline, match=r"^error: answer is too large to decide within 0\.05 s$"),
        limits.time_limit(0.05, "answer", Deadline),
    ):
        spin(5)


@pytest.mark.parametrize(
    "variable, value, message",
    [
        (
            "MODELGEN_TIME_LIMIT",
            "99999999999",
            "99999999999 is out of range: give 0.001 to 604800 seconds (0 for no limit)",
        ),
        (
            "MODELGEN_TIME_LIMIT",
            "\uff15",  # a full-width 5: float() reads it, a limit must not
            "must be a number of seconds >= 0 (0 for no limit), not '\uff15'",
        ),
        (
            "MODELGEN_MEMORY_LIMIT_MB",
            "1",
            "1 is out of range: give 200 to 1.07374e+09 MB (0 for no limit)",
        ),
        (
            "MODELGEN_MEMORY_LIMIT_MB",
            "x" * 100,
            f"must be a number of MB >= 0 (0 for no limit), not '{'x' * 37}...'",
        ),
    ],
)
def test_out_of_range_configuration(
    monkeypatch: pytest.MonkeyPatch, variable: str, value: str, message: str
) -> None:
    monkeypatch.setenv(variable, value)
    with pytest.raises(ModelgenError) as caught:
        limits.bounded(lambda: None)
    assert caught.value.render() == f"{variable}: error: {message}"


def test_zero_keeps_its_meaning(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("MODELGEN_TIME_LIMIT", "0")
    monkeypatch.setenv("MODELGEN_MEMORY_LIMIT_MB", "0")
    assert limits.bounded(limits.remaining) is None  # no deadline is running


def test_inner_bounds_take_what_is_left_of_the_run() -> None:
    assert limits.within(5) == 5 and limits.within(None) is None
    with limits.time_limit(1.0, "the run"):
        left = limits.within(30)
        assert left is not None and 0.9 < left <= 1.0
        assert limits.within(0.2) == 0.2
        unbounded = limits.within(float("inf"))
        assert unbounded is not None and 0.8 < unbounded <= 1.0  # inf: the run's rest


def test_the_run_names_what_it_was_doing() -> None:
    """When the run's own limit passes, the message names and locates the innermost activity."""
    from modelgen.errors import Location

    with pytest.raises(limits.TimeLimitExceeded) as caught:  # noqa: SIM117 - the order matters
        with limits.time_limit(0.2, limits._RUN), limits.activity("answer", Location("--ode")):
            spin(5)
    assert caught.value.render() == "--ode:1:1: error: answer is too large to decide within 0.2 s"


def test_no_module_touches_the_alarm_but_limits() -> None:
    """One timer for the run: nothing else may set SIGALRM or ITIMER_REAL (and reset it)."""
    offenders = [
        os.fspath(path.relative_to(ROOT))
        for path in (ROOT / "modelgen").rglob("*.py")
        if path.name != "limits.py"
        and any(word in path.read_text() for word in ("signal.alarm", "setitimer", "SIGALRM"))
    ]
    assert offenders == []
