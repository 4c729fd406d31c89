"""Time and memory bounds for a whole command, so that no input can hang a run or exhaust memory.

``bounded(action)`` runs a command under a wall-clock limit (SIGALRM, main thread only) and an
address-space cap (RLIMIT_AS), set by ``MODELGEN_TIME_LIMIT`` (seconds, default 60, 0 for none)
and ``MODELGEN_MEMORY_LIMIT_MB`` (default 2000, 0 for none). Both turn into ModelgenErrors
(exit 2) instead of a stall or a crash. Standard library only: the CLI imports it before sympy.
"""

from __future__ import annotations

import math
import os
import signal
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import TypeVar

from modelgen.errors import ModelgenError

TIME_VARIABLE = "MODELGEN_TIME_LIMIT"
MEMORY_VARIABLE = "MODELGEN_MEMORY_LIMIT_MB"
DEFAULT_TIME_LIMIT = 60.0
DEFAULT_MEMORY_LIMIT_MB = 2000
_MB = 1 << 20

Result = TypeVar("Result")


class LimitExceeded(ModelgenError):
    """A run stopped by one of its bounds (exit 2, like any input too large to handle)."""


class TimeLimitExceeded(LimitExceeded):
    """The wall-clock limit passed before the computation finished."""


class MemoryLimitExceeded(LimitExceeded):
    """An allocation failed under the memory cap."""


def _number(variable: str, default: float) -> float:
    text = os.environ.get(variable, "").strip()
    if not text:
        return default
    try:
        value = float(text)
    except ValueError:
        value = math.nan
    if not math.isfinite(value) or value < 0:
        raise ModelgenError(f"{variable} must be a number >= 0 (0 for no limit), not {text!r}")
    return value


def time_limit_seconds() -> float:
    """The configured time limit in seconds (0: none)."""
    return _number(TIME_VARIABLE, DEFAULT_TIME_LIMIT)


def memory_limit_mb() -> float:
    """The configured memory cap in MB (0: none)."""
    return _number(MEMORY_VARIABLE, DEFAULT_MEMORY_LIMIT_MB)


def _seconds_text(seconds: float) -> str:
    return f"{seconds:g}"


# Deadlines of the enclosing time_limit blocks, innermost last: a nested block (a per-answer
# limit inside a whole-run limit) must not cancel the outer timer when it ends.
_deadlines: list[tuple[float, float, str, type[TimeLimitExceeded]]] = []


def _expire(signum: int, frame: object) -> None:
    now = time.monotonic()
    # The outermost expired block names the limit the user configured for the whole run.
    for due, seconds, what, error in _deadlines:
        if now >= due - 1e-3:
            raise error(f"{what} is too large to decide within {_seconds_text(seconds)} s")
    if _deadlines:  # woken early (timer granularity): wait for the nearest deadline
        nearest = min(entry[0] for entry in _deadlines)
        signal.setitimer(signal.ITIMER_REAL, max(nearest - now, 1e-3))


def _usable() -> bool:
    return hasattr(signal, "setitimer") and threading.current_thread() is threading.main_thread()


@contextmanager
def time_limit(
    seconds: float | None,
    what: str = "the model",
    error: type[TimeLimitExceeded] = TimeLimitExceeded,
) -> Iterator[None]:
    """Raise ``error`` ("WHAT is too large to decide within N s") inside the block once
    ``seconds`` have passed.

    Works in the main thread on Unix (elsewhere the block runs unbounded). Blocks nest: the
    previous SIGALRM handler and any enclosing timer are restored afterwards, less the time
    spent here, so a per-answer limit inside a whole-run limit keeps both.
    """
    if not seconds or seconds <= 0 or not _usable():
        yield
        return
    started = time.monotonic()
    previous_handler = signal.signal(signal.SIGALRM, _expire)
    due = started + seconds
    outer_remaining, outer_interval = signal.getitimer(signal.ITIMER_REAL)
    entry = (due, seconds, what, error)
    _deadlines.append(entry)
    nearest = min(other[0] for other in _deadlines)
    if outer_remaining > 0:
        nearest = min(nearest, started + outer_remaining)
    signal.setitimer(signal.ITIMER_REAL, max(nearest - started, 1e-3))
    try:
        yield
    finally:
        try:
            signal.setitimer(signal.ITIMER_REAL, 0)
        finally:
            # Nested so that an alarm arriving just as the block ends cannot skip the restore.
            _deadlines.remove(entry)
            signal.signal(signal.SIGALRM, previous_handler)
            if outer_remaining > 0:
                left = outer_remaining - (time.monotonic() - started)
                # An outer timer that would have fired meanwhile fires at once.
                signal.setitimer(signal.ITIMER_REAL, max(left, 1e-3), outer_interval)


@contextmanager
def memory_cap(megabytes: float | None) -> Iterator[None]:
    """Cap the address space at ``megabytes`` in the block; a failed allocation inside it
    becomes MemoryLimitExceeded. The cap only ever lowers the current limit, and is lifted
    (back to the previous soft limit) afterwards."""
    try:
        import resource
    except ImportError:  # not on Unix: no cap
        resource = None  # type: ignore[assignment]
    if not megabytes or megabytes <= 0 or resource is None:
        yield
        return
    soft, hard = resource.getrlimit(resource.RLIMIT_AS)
    wanted = int(megabytes * _MB)
    if hard != resource.RLIM_INFINITY:
        wanted = min(wanted, hard)
    lowered = soft == resource.RLIM_INFINITY or wanted < soft
    if lowered:
        resource.setrlimit(resource.RLIMIT_AS, (wanted, hard))
    try:
        yield
    except MemoryError:
        raise MemoryLimitExceeded(
            f"the model is too large to decide within {megabytes:g} MB of memory"
        ) from None
    finally:
        if lowered:
            resource.setrlimit(resource.RLIMIT_AS, (soft, hard))


def bounded(
    action: Callable[[], Result], what: str = "the model", seconds: float | None = None
) -> Result:
    """Run ``action`` under the configured time limit (or ``seconds``: a batch's limit scales
    with it, 0 for none) and memory cap."""
    seconds = time_limit_seconds() if seconds is None else seconds
    megabytes = memory_limit_mb()
    with memory_cap(megabytes), time_limit(seconds, what):
        return action()
