"""Grade a folder of answers files against one spec (``modelgen check --answers-dir``): each
file in isolation, under its own time limit and memory cap (see check/pool.py), so one bad or
hostile file cannot stop or stall the batch.
"""

from __future__ import annotations

import os
import time
from dataclasses import dataclass

from modelgen.check import pool
from modelgen.check.checker import Checker
from modelgen.check.read.answers import answers_of, as_answers_error
from modelgen.check.read.files import list_folder, read_yaml
from modelgen.check.verdict import Grade
from modelgen.errors import ModelgenError, SpecError

Progress = pool.Progress
MEMORY_LIMIT_MB = pool.DEFAULT_MEMORY_MB
NOT_GRADED = pool.RUN_OVER  # a file the batch did not reach before the run's limit


@dataclass(frozen=True)
class Batch:
    spec: str
    grades: tuple[Grade, ...]
    seconds: float
    jobs: int
    notes: tuple[str, ...] = ()  # entries of the folder that were skipped, and why
    stopped: str = ""  # why the batch stopped before the end ("" if it did not)

    @property
    def all_right(self) -> bool:
        return bool(self.grades) and not self.stopped and all(g.all_right for g in self.grades)


def guarded(path: str, action: object) -> Grade:
    """Any failure of grading one file becomes the grade's error, never an exception."""
    try:
        return action()  # type: ignore[operator]
    except SpecError as error:
        return Grade(path, error=as_answers_error(error).render().splitlines()[0])
    except ModelgenError as error:
        return Grade(path, error=error.render().splitlines()[0])
    except MemoryError:
        return Grade(path, error="too large to grade (out of memory)")
    except RecursionError:
        return Grade(path, error="nested too deeply to grade")
    except Exception as error:
        return Grade(path, error=f"internal error: {type(error).__name__}: {error}")


def grade_file(checker: Checker, path: str, latex: bool = False) -> Grade:
    """One submission (only a regular file is read); a failure is the grade's error."""
    return guarded(path, lambda: checker.check(answers_of(read_yaml(path), path, latex)))


def count_files(directory: str) -> int:
    """How many answers files a folder holds (0 if it cannot be listed): what the run's
    overall time limit scales with."""
    try:
        return sum(name.endswith((".yaml", ".yml")) for name in os.listdir(directory))
    except OSError:
        return 0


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
    listing = list_folder(directory, hint=" (grade one answers file with --answers FILE)")
    paths = [entry.path for entry in listing.entries]
    limit = checker.time_limit or 0.0
    hard = hard_limit if hard_limit is not None else (10 * limit + 10 if limit else None)
    done = pool.run(
        paths,
        lambda path: grade_file(checker, path, latex),
        lambda path, reason: Grade(path, error=reason),
        jobs,
        progress,
        hard,
    )
    ordered = tuple(sorted(done.results, key=lambda g: g.source))
    return Batch(
        spec,
        ordered,
        time.perf_counter() - started,
        pool.worker_count(jobs, len(paths)),
        listing.notes,
        done.reason,
    )
