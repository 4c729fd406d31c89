"""Shared parts of the fuzz targets: the namespace, the allowed errors, the per-input time limit.

Run by the fuzzers only (``fuzz_*.py``, ``common.py``): pytest collects ``test_*.py`` and
``tests/conftest.py`` ignores this folder.
"""

from __future__ import annotations

import os
import sys
import time
from collections.abc import Callable

sys.setrecursionlimit(10_000)
sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__)))))

from modelgen.errors import ModelgenError
from modelgen.expr.namespace import Namespace, parameter_entry, signal_entry

# An input slower than this is a defect too (the CLI bounds would turn it into an error, but
# the parser and loader must be fast on their own).
SLOW_SECONDS = float(os.environ.get("FUZZ_SLOW_SECONDS", "5"))


def timed(run: Callable[[], None]) -> float:
    """Seconds ``run`` takes, ignoring the modelgen errors it raises."""
    started = time.perf_counter()
    try:
        run()
    except Exception as error:
        if not tolerated(error):
            raise
    return time.perf_counter() - started


def check_fast(run: Callable[[], None], limit: float, what: str) -> None:
    """Fail on an input slower than ``limit`` twice in a row (once may be a busy machine)."""
    if timed(run) > limit and (elapsed := timed(run)) > limit:
        raise AssertionError(f"{elapsed:.1f} s on {what}")


def namespace() -> Namespace:
    """The names of the mass-spring-damper and the pendulum, with a varying parameter."""
    space = Namespace()
    for name in ("m", "b", "k", "g", "l", "k1", "k3", "R", "L", "C"):
        space.add(name, parameter_entry(name))
    space.add("c", parameter_entry("c", varying=True))
    space.add("q", signal_entry("coordinate", "q", 9))
    space.add("theta", signal_entry("coordinate", "theta", 9))
    space.add("v", signal_entry("coordinate", "v", 9, base="q", order=1))
    space.add("x1", signal_entry("state", "x1", 1))
    space.add("x2", signal_entry("state", "x2", 1))
    space.add("u", signal_entry("input", "u", 2))
    space.add("d", signal_entry("disturbance", "d", 2))
    return space


def tolerated(error: BaseException) -> bool:
    """modelgen's own errors are the only acceptable way to refuse an input."""
    return isinstance(error, ModelgenError)
