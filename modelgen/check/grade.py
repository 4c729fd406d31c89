"""Grade a folder of submissions on every core: each file in isolation, under a time limit, so
one bad or hostile file cannot stop (or stall) the batch.

Workers are forked after the model is built, so each inherits it instead of re-deriving it.
The parent hands out one file at a time over a pipe, and kills and replaces a worker whose file
runs past the hard limit (the soft, per-answer limit inside the worker catches nearly all).
"""

from __future__ import annotations

import multiprocessing
import os
import time
from collections import deque
from collections.abc import Callable
from dataclasses import dataclass
from multiprocessing.connection import Connection, wait

from modelgen.check.checker import Checker
from modelgen.check.read.answers import link_outside, read_answers, submission_files
from modelgen.check.verdict import Grade
from modelgen.errors import ModelgenError
from modelgen.limits import remaining

Progress = Callable[[int, int], None]
MEMORY_LIMIT = 2 * 1024**3  # extra address space a worker may take, in bytes
_CHECKER: Checker | None = None  # set in the parent before forking


@dataclass(frozen=True)
class Batch:
    spec: str
    grades: tuple[Grade, ...]
    seconds: float
    jobs: int

    @property
    def all_right(self) -> bool:
        return bool(self.grades) and all(g.all_right for g in self.grades)


def grade_file(checker: Checker, path: str, latex: bool = False) -> Grade:
    """One submission; any failure becomes the grade's error, never an exception."""
    try:
        return checker.check(read_answers(path, latex))
    except ModelgenError as error:
        return Grade(path, error=error.render().splitlines()[0])
    except MemoryError:
        return Grade(path, error="too large to grade (out of memory)")
    except RecursionError:
        return Grade(path, error="nested too deeply to grade")
    except Exception as error:
        return Grade(path, error=f"internal error: {type(error).__name__}: {error}")


def grade_folder(
    checker: Checker,
    spec: str,
    directory: str,
    latex: bool = False,
    jobs: int = 2,
    progress: Progress | None = None,
    hard_limit: float | None = None,
) -> Batch:
    """Grade every answers file of ``directory``; ``hard_limit`` (seconds per file, default
    ten answers' time limits plus 10 s) is when a worker is killed and replaced."""
    started = time.perf_counter()
    paths = []
    refused = []
    for path in submission_files(directory):
        reason = link_outside(directory, path)
        if reason:
            refused.append(Grade(path, error=reason))
        else:
            paths.append(path)
    jobs = max(1, min(jobs, len(paths), cores()))
    if jobs == 1 or "fork" not in multiprocessing.get_all_start_methods():
        grades = []
        for index, path in enumerate(paths):
            if run_over():
                grades += [Grade(p, error=NOT_GRADED) for p in paths[index:]]
                break
            grades.append(grade_file(checker, path, latex))
            if progress:
                progress(index + 1, len(paths))
    else:
        limit = checker.time_limit or 0.0
        hard = hard_limit if hard_limit is not None else (10 * limit + 10 if limit else None)
        grades = _parallel(checker, paths, latex, jobs, progress, hard)
    ordered = tuple(sorted([*grades, *refused], key=lambda g: g.source))
    return Batch(spec, ordered, time.perf_counter() - started, jobs)


NOT_GRADED = "not graded: the run's time limit (MODELGEN_TIME_LIMIT) ran out first"
_MARGIN = 0.5  # seconds before the run's deadline at which the batch stops, to report


def run_over() -> bool:
    """Whether the run's time limit is (nearly) over: the batch stops and reports."""
    left = remaining()
    return left is not None and left <= _MARGIN


def cores() -> int:
    """The cores this process may run on: --jobs is capped there (-j 3000 is not 3000 forks)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


def _serve(connection: Connection, latex: bool) -> None:
    _limit_memory()
    assert _CHECKER is not None
    while True:
        task = connection.recv()
        if task is None:
            return
        connection.send(grade_file(_CHECKER, task, latex))


def _limit_memory() -> None:
    """A worker may take MEMORY_LIMIT more than it holds at the fork, and never more than the
    run's own cap (MODELGEN_MEMORY_LIMIT_MB, inherited through fork): the cap only lowers."""
    try:
        import resource

        with open("/proc/self/statm") as handle:
            pages = int(handle.read().split()[0])
        used = pages * os.sysconf("SC_PAGE_SIZE")
        soft, hard = resource.getrlimit(resource.RLIMIT_AS)
        wanted = used + MEMORY_LIMIT
        if soft != resource.RLIM_INFINITY:
            wanted = min(wanted, soft)
        resource.setrlimit(resource.RLIMIT_AS, (wanted, hard))
    except (OSError, ValueError, ImportError, AttributeError):
        pass  # no /proc or no rlimit: the time limits still bound the work


class _Worker:
    def __init__(self, context: multiprocessing.context.BaseContext, latex: bool) -> None:
        self.connection, child = context.Pipe()
        self.process = context.Process(target=_serve, args=(child, latex), daemon=True)  # type: ignore[attr-defined]
        self.process.start()
        child.close()
        self.task: str | None = None
        self.since = 0.0

    def give(self, path: str) -> None:
        self.task, self.since = path, time.monotonic()
        self.connection.send(path)

    def stop(self, kill: bool = False) -> None:
        if kill:
            self.process.kill()
        else:
            try:
                self.connection.send(None)
            except OSError:
                pass
        self.process.join(timeout=5)
        self.connection.close()


def _parallel(
    checker: Checker,
    paths: list[str],
    latex: bool,
    jobs: int,
    progress: Progress | None,
    hard: float | None,
) -> list[Grade]:
    global _CHECKER
    _CHECKER = checker
    context = multiprocessing.get_context("fork")
    workers = [_Worker(context, latex) for _ in range(jobs)]
    pending = deque(paths)
    grades: list[Grade] = []
    try:
        while pending or any(w.task for w in workers):
            if run_over():
                unfinished = [w.task for w in workers if w.task] + list(pending)
                grades += [Grade(path, error=NOT_GRADED) for path in unfinished]
                break
            for worker in workers:
                if worker.task is None and pending:
                    worker.give(pending.popleft())
            busy = {w.connection: w for w in workers if w.task}
            left = remaining()
            pause = 0.5 if left is None else max(0.01, min(0.5, left - _MARGIN))
            for connection in wait(list(busy), timeout=pause):
                worker = busy[connection]  # type: ignore[index]
                try:
                    grades.append(worker.connection.recv())
                except (EOFError, OSError):
                    grades.append(Grade(worker.task or "", error="the grader crashed on this file"))
                    workers[workers.index(worker)] = _replace(worker, context, latex)
                    if progress:
                        progress(len(grades), len(paths))
                    continue
                worker.task = None
                if progress:
                    progress(len(grades), len(paths))
            for index, worker in enumerate(workers):
                if worker.task and hard and time.monotonic() - worker.since > hard:
                    grades.append(Grade(worker.task, error=f"too large to grade within {hard:g} s"))
                    workers[index] = _replace(worker, context, latex)
                    if progress:
                        progress(len(grades), len(paths))
    finally:
        for worker in workers:
            worker.stop(kill=worker.task is not None)
        _CHECKER = None
    return grades


def _replace(worker: _Worker, context: multiprocessing.context.BaseContext, latex: bool) -> _Worker:
    worker.stop(kill=True)
    return _Worker(context, latex)
