"""Time and memory bounds for a whole command, so that no input can hang a run or exhaust memory.

``bounded(action)`` runs a command under a wall-clock limit (SIGALRM, main thread only) and an
address-space cap (RLIMIT_AS), set by ``MODELGEN_TIME_LIMIT`` (seconds, default 60, 0 for none,
at most a week) and ``MODELGEN_MEMORY_LIMIT_MB`` (default 2000, 0 for none, at least 200). Both
turn into ModelgenErrors (exit 2) instead of a stall or a crash.

Limits nest: the run has one deadline, and every inner bound (``time_limit`` inside it: an
answer, a file of a batch, a solve for equilibria) ends at the earlier of its own and the run's,
so no code path can extend or reset the run's timer (nothing else may use SIGALRM or
ITIMER_REAL). ``remaining()`` is what is left of the run, for bounds that are not timers (a
batch's per-file hard limit). When the run's limit passes, the message names and locates what
was being done (``activity``): the answer, the file being read, the model of the spec.
Standard library only: the CLI imports it before sympy.
"""

from __future__ import annotations

import math
import os
import signal
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager, suppress
from typing import TypeVar

from modelgen.errors import Location, ModelgenError

TIME_VARIABLE = "MODELGEN_TIME_LIMIT"
MEMORY_VARIABLE = "MODELGEN_MEMORY_LIMIT_MB"
DEFAULT_TIME_LIMIT = 60.0
DEFAULT_MEMORY_LIMIT_MB = 2000
MAX_TIME_LIMIT = 7 * 24 * 3600.0  # a week: more is a typo (and overflows the timer)
MIN_MEMORY_LIMIT_MB = 200  # below this, Python and sympy cannot even be imported
MAX_MEMORY_LIMIT_MB = 1 << 30  # a petabyte
_MB = 1 << 20

Result = TypeVar("Result")


class LimitExceeded(ModelgenError):
    """A run stopped by one of its bounds (exit 2, like any input too large to handle)."""


class TimeLimitExceeded(LimitExceeded):
    """The wall-clock limit passed before the computation finished."""


class MemoryLimitExceeded(LimitExceeded):
    """An allocation failed under the memory cap."""


def _number(variable: str, default: float, low: float, high: float, unit: str) -> float:
    text = os.environ.get(variable, "").strip()
    if not text:
        return default
    shown = text if len(text) <= 40 else text[:37] + "..."
    value = math.nan
    if text.isascii():  # float() would also read full-width and Arabic-Indic digits
        with suppress(ValueError):
            value = float(text)
    if not math.isfinite(value) or value < 0:
        raise ModelgenError(
            f"must be a number of {unit} >= 0 (0 for no limit), not {shown!r}",
            Location.whole(variable),
        )
    if value and not low <= value <= high:
        raise ModelgenError(
            f"{shown} is out of range: give {low:g} to {high:g} {unit} (0 for no limit)",
            Location.whole(variable),
        )
    return value


def time_limit_seconds() -> float:
    """The configured time limit in seconds (0: none)."""
    return _number(TIME_VARIABLE, DEFAULT_TIME_LIMIT, 0.001, MAX_TIME_LIMIT, "seconds")


def memory_limit_mb() -> float:
    """The configured memory cap in MB (0: none)."""
    return _number(
        MEMORY_VARIABLE, DEFAULT_MEMORY_LIMIT_MB, MIN_MEMORY_LIMIT_MB, MAX_MEMORY_LIMIT_MB, "MB"
    )


def _seconds_text(seconds: float) -> str:
    return f"{seconds:g}"


# Deadlines of the enclosing time_limit blocks, outermost first: a nested block (a per-answer
# limit inside a whole-run limit) must not cancel the outer timer when it ends.
_deadlines: list[tuple[float, float, str, type[TimeLimitExceeded], Location | None]] = []
# What the run is doing, innermost last, with where it is written: named when the run's own
# limit passes ("--ode:1:1: error: answer is too large ...", not always "the model").
_activities: list[tuple[str, Location | None]] = []
_subject: list[Location] = []  # the spec of the run, once read: where "the model" is written
_RUN = "\0run"  # the `what` of bounded()'s own block: names its innermost activity


def _message(what: str, seconds: float) -> str:
    if "{seconds}" in what:
        return what.replace("{seconds}", _seconds_text(seconds))
    return f"{what} is too large to decide within {_seconds_text(seconds)} s"


def _expire(signum: int, frame: object) -> None:
    now = time.monotonic()
    # The outermost expired block names the limit the user configured for the whole run.
    for due, seconds, what, error, location in _deadlines:
        if now >= due - 1e-3:
            if what == _RUN:
                what, location = _run_activity()
            raise error(_message(what, seconds), location)
    if _deadlines:  # woken early (timer granularity): wait for the nearest deadline
        nearest = min(entry[0] for entry in _deadlines)
        signal.setitimer(signal.ITIMER_REAL, max(nearest - now, 1e-3))


def _run_activity() -> tuple[str, Location | None]:
    """What the run was doing when its own limit passed, and where that is written."""
    if _activities:
        return _activities[-1]
    if _subject:
        return "the model", _subject[-1]
    return (
        "the run did not finish within {seconds} s (the limit MODELGEN_TIME_LIMIT sets)",
        Location.whole(TIME_VARIABLE),
    )


def _usable() -> bool:
    return hasattr(signal, "setitimer") and threading.current_thread() is threading.main_thread()


def remaining() -> float | None:
    """Seconds left before the earliest enclosing time limit (None: no limit is running)."""
    if not _deadlines:
        return None
    return max(0.0, min(entry[0] for entry in _deadlines) - time.monotonic())


def within(seconds: float | None) -> float | None:
    """The smaller of ``seconds`` (None or 0: none) and what is left of the enclosing limits."""
    own = seconds if seconds and seconds > 0 and math.isfinite(seconds) else None
    left = remaining()
    if own is None:
        return left
    return own if left is None else min(own, left)


def about(location: Location) -> None:
    """Say which spec the run is about (the spec loader calls this): a run that passes its
    limit without a more precise activity is located there."""
    _subject[:] = [location]


@contextmanager
def activity(what: str, location: Location | None = None) -> Iterator[None]:
    """Name what the block does, for the message when the run's own limit passes inside it:
    WHAT "is too large to decide within N s", or WHAT itself if it holds "{seconds}"."""
    entry = (what, location)
    _activities.append(entry)
    try:
        yield
    finally:
        _activities.remove(entry)


@contextmanager
def time_limit(
    seconds: float | None,
    what: str = "the model",
    error: type[TimeLimitExceeded] = TimeLimitExceeded,
    location: Location | None = None,
) -> Iterator[None]:
    """Raise ``error`` ("WHAT is too large to decide within N s", at ``location``) inside the
    block once ``seconds`` have passed.

    Works in the main thread on Unix (elsewhere the block runs unbounded). Blocks nest: the
    previous SIGALRM handler and any enclosing timer are restored afterwards, less the time
    spent here, so a per-answer limit inside a whole-run limit keeps both; an enclosing limit
    that passes first raises its own error. More than a week counts as no limit of its own.
    """
    if not seconds or seconds <= 0 or not _usable():
        yield
        return
    seconds = min(seconds, MAX_TIME_LIMIT) if math.isfinite(seconds) else MAX_TIME_LIMIT
    started = time.monotonic()
    previous_handler = signal.signal(signal.SIGALRM, _expire)
    due = started + seconds
    outer_remaining, outer_interval = signal.getitimer(signal.ITIMER_REAL)
    entry = (due, seconds, what, error, location)
    _deadlines.append(entry)
    nearest = min(other[0] for other in _deadlines)
    if outer_remaining > 0:
        nearest = min(nearest, started + outer_remaining)
    signal.setitimer(signal.ITIMER_REAL, max(nearest - started, 1e-3))
    try:
        if what == _RUN:
            yield
        else:
            with activity(what, location):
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


def bounded(action: Callable[[], Result], seconds: float | None = None) -> Result:
    """Run ``action`` under the configured time limit (or ``seconds``: a batch's run limit
    scales with its files, 0 for none) and memory cap; when the limit passes, the message names
    the innermost ``activity`` (else "the model")."""
    seconds = time_limit_seconds() if seconds is None else seconds
    megabytes = memory_limit_mb()
    if megabytes:
        in_use = _memory_in_use_mb()
        if in_use is not None and megabytes < in_use + 64:
            raise ModelgenError(
                f"{megabytes:g} MB is less than modelgen needs: it already uses "
                f"{in_use:.0f} MB; give at least {in_use + 200:.0f} (0 for no limit)",
                Location.whole(MEMORY_VARIABLE),
            )
    _subject.clear()
    with memory_cap(megabytes), time_limit(seconds, _RUN):
        return action()


def _memory_in_use_mb() -> float | None:
    """The address space this process already takes, in MB (None where /proc is absent)."""
    try:
        with open("/proc/self/statm") as handle:
            pages = int(handle.read().split()[0])
        return pages * os.sysconf("SC_PAGE_SIZE") / _MB
    except (OSError, ValueError, AttributeError):
        return None
