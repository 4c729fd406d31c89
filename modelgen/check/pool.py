"""Run a batch's files on every core, each in isolation, so that one bad or hostile file cannot
stop (or stall) the batch, and whatever has been graded is kept when the run is stopped.

Workers are forked after the models are built, so each inherits them instead of re-deriving
them. The parent hands out one task at a time over a pipe, and kills and replaces a worker
whose task runs past the hard limit (the soft, per-file limit inside the worker catches nearly
all), or that crashes. Each worker has its own memory cap. Ctrl-C or the run's own time limit
stop the batch: the tasks not done come back as ``failed(task, reason)``, never lost.
"""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import signal
import time
from collections import deque
from collections.abc import Callable
from multiprocessing.connection import Connection, wait
from typing import Any, Generic, TypeVar

from modelgen.limits import LimitExceeded, remaining

Task = TypeVar("Task")
Done = TypeVar("Done")
Progress = Callable[[int, int], None]
DEFAULT_MEMORY_MB = 1500.0  # address space a worker may add to what it inherits
RUN_OVER = "not graded: the run's time limit (MODELGEN_TIME_LIMIT) ran out first"
_MARGIN = 0.5  # seconds before the run's deadline at which the batch stops, to report
# The work of the running batch, set in the parent before forking (the workers inherit it).
_WORK: dict[str, Callable[[Any], Any]] = {}


def usable_cores() -> int:
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


def run_over() -> bool:
    """Whether the run's time limit is (nearly) over: the batch stops and reports what it did."""
    left = remaining()
    return left is not None and left <= _MARGIN


def worker_count(jobs: int, tasks: int) -> int:
    """-j capped at the cores this process may use (more workers only contend) and the tasks."""
    return max(1, min(jobs, usable_cores(), tasks))


class Stopped(Generic[Done]):
    """What a batch did: the results in task order, and why it stopped early ("" if it did not)."""

    def __init__(self, results: list[Done], reason: str) -> None:
        self.results = results
        self.reason = reason


def run(
    tasks: list[Task],
    work: Callable[[Task], Done],
    failed: Callable[[Task, str], Done],
    jobs: int = 2,
    progress: Progress | None = None,
    hard_limit: float | None = None,
    memory_mb: float | None = DEFAULT_MEMORY_MB,
) -> Stopped[Done]:
    """``work(task)`` for every task (it must not raise); ``failed(task, reason)`` stands in for
    a task that crashed, ran past ``hard_limit`` seconds, or was never reached."""
    jobs = worker_count(jobs, len(tasks))
    if jobs == 1 or "fork" not in multiprocessing.get_all_start_methods():
        return _serial(tasks, work, failed, progress)
    return _parallel(tasks, work, failed, jobs, progress, hard_limit, memory_mb)


def _reason(error: BaseException) -> str:
    if isinstance(error, KeyboardInterrupt):
        return "interrupted"
    return f"not graded: {getattr(error, 'message', str(error))}"


def _serial(
    tasks: list[Task],
    work: Callable[[Task], Done],
    failed: Callable[[Task, str], Done],
    progress: Progress | None,
) -> Stopped[Done]:
    results: list[Done] = []
    try:
        for task in tasks:
            if run_over():
                results += [failed(t, RUN_OVER) for t in tasks[len(results) :]]
                return Stopped(results, RUN_OVER)
            results.append(work(task))
            if progress:
                progress(len(results), len(tasks))
    except (KeyboardInterrupt, LimitExceeded) as error:
        reason = _reason(error)
        results += [failed(task, reason) for task in tasks[len(results) :]]
        return Stopped(results, reason)
    return Stopped(results, "")


def _serve(connection: Connection, memory_mb: float | None) -> None:
    # Ctrl-C reaches the whole process group: the parent decides, and stops the workers.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    _limit_memory(memory_mb)
    work = _WORK["work"]
    while True:
        task = connection.recv()
        if task is None:
            return
        index, payload = task
        connection.send((index, work(payload)))


def _limit_memory(memory_mb: float | None) -> None:
    if not memory_mb:
        return
    try:
        import resource

        with open("/proc/self/statm") as handle:
            pages = int(handle.read().split()[0])
        cap = pages * os.sysconf("SC_PAGE_SIZE") + int(memory_mb * 1024**2)
        soft, hard = resource.getrlimit(resource.RLIMIT_AS)
        # Never above the run's own cap (MODELGEN_MEMORY_LIMIT_MB, inherited): it only lowers.
        if soft != resource.RLIM_INFINITY:
            cap = min(cap, soft)
        resource.setrlimit(resource.RLIMIT_AS, (cap, hard))
    except (OSError, ValueError, ImportError, AttributeError):
        pass  # no /proc or no rlimit: the time limits still bound the work


class _Worker:
    def __init__(self, context: Any, memory_mb: float | None) -> None:
        self.connection, child = context.Pipe()
        self.process = context.Process(target=_serve, args=(child, memory_mb), daemon=True)
        self.process.start()
        child.close()
        self.task: int | None = None
        self.since = 0.0

    def give(self, index: int, payload: Any) -> None:
        self.task, self.since = index, time.monotonic()
        self.connection.send((index, payload))

    def stop(self, kill: bool = False) -> None:
        if kill:
            self.process.kill()
        else:
            with contextlib.suppress(OSError):
                self.connection.send(None)
        self.process.join(timeout=5)
        self.connection.close()


def _parallel(
    tasks: list[Task],
    work: Callable[[Task], Done],
    failed: Callable[[Task, str], Done],
    jobs: int,
    progress: Progress | None,
    hard: float | None,
    memory_mb: float | None,
) -> Stopped[Done]:
    _WORK["work"] = work
    context = multiprocessing.get_context("fork")
    workers: list[_Worker] = []
    pending = deque(range(len(tasks)))
    done: dict[int, Done] = {}
    reason = ""

    def record(index: int, result: Done) -> None:
        done[index] = result
        if progress:
            progress(len(done), len(tasks))

    try:
        workers = [_Worker(context, memory_mb) for _ in range(jobs)]
        while pending or any(w.task is not None for w in workers):
            if run_over():
                reason = RUN_OVER
                break
            for worker in workers:
                if worker.task is None and pending:
                    index = pending.popleft()
                    worker.give(index, tasks[index])
            busy = {w.connection: w for w in workers if w.task is not None}
            left = remaining()
            pause = 0.5 if left is None else max(0.01, min(0.5, left - _MARGIN))
            for connection in wait(list(busy), timeout=pause):
                worker = busy[connection]
                given = worker.task
                assert given is not None
                try:
                    _, result = worker.connection.recv()
                except (EOFError, OSError):
                    record(given, failed(tasks[given], "the grader crashed on this file"))
                    workers[workers.index(worker)] = _replace(worker, context, memory_mb)
                    continue
                worker.task = None
                record(given, result)
            for position, worker in enumerate(workers):
                running = worker.task
                if running is not None and hard and time.monotonic() - worker.since > hard:
                    record(running, failed(tasks[running], f"too large to grade within {hard:g} s"))
                    workers[position] = _replace(worker, context, memory_mb)
    except (KeyboardInterrupt, LimitExceeded) as error:
        reason = _reason(error)
    finally:
        for worker in workers:
            worker.stop(kill=worker.task is not None or bool(reason))
        _WORK.clear()
    results = [
        done[index] if index in done else failed(tasks[index], reason)
        for index in range(len(tasks))
    ]
    return Stopped(results, reason)


def _replace(worker: _Worker, context: Any, memory_mb: float | None) -> _Worker:
    worker.stop(kill=True)
    return _Worker(context, memory_mb)
