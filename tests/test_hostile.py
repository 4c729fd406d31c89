"""The hostile-input corpus: every case in tests/hostile/ runs the CLI in its own process, under
500 MB and 5 s of CPU (60 s of wall time as a backstop: the machine may be shared), and must fail cleanly (exit 2, one located error) or, for the few cases that
must succeed (a UTF-8 BOM, LaTeX injection that comes out escaped), succeed safely.

Categories (the file names say which): code injection in every place an expression goes (spec
values, element fields, laws, inertias, outputs, equations, every `check` option and answers
file), YAML tags, alias and merge-key bombs, duplicate keys, deep nesting, node counts, bytes
and encodings (NUL, invalid UTF-8, UTF-16/32 BOMs, 10 MB), Unicode look-alikes and reserved
names, LaTeX injection, physically meaningless specs, huge numbers and enormous answers.

A case is ``NNN_name.expected`` plus, unless the input is given on the command line, a sibling
input file ``NNN_name.<ext>`` (a spec or an answers file, kept byte for byte). ``.expected``
holds ``key: value`` lines, then ``stderr:`` and the exact standard error, with ``{path}`` for
the input's path:

    args: check {models}/mass_spring_damper.yaml --ode "q^1000000 = u"   (shlex-split)
    exit: 2                       (default 2)
    generate: pad N               (pad the input with comment lines to N bytes: 10 MB files)
    generate: expand              (<<<N*TEXT>>> in the input stands for TEXT repeated N times)
    env: NAME=VALUE               (repeatable)
    stdout-has: REGEX             (repeatable; for the cases that must succeed)
    stdout-lacks: REGEX           (repeatable)
    setup: mkdir NAME             (repeatable: a folder in the case's folder, before the run)
    setup: file NAME TEXT         (a file holding TEXT; \\n for a line end)
    setup: copy NAME FROM         (a copy of FROM: {path}, {models}/...)
    setup: symlink NAME TARGET    (a symbolic link NAME -> TARGET)
    setup: hardlink NAME TARGET   (a second name for TARGET)
    setup: fifo NAME              (a named pipe nobody reads or writes)
    xfail: REASON                 (a known defect, reported; the expected text is the fix's)
    stderr:
    {path}:3:12: error: ...

Each case runs in its own empty folder, which must hold nothing but the input and what its
`setup:` lines made afterwards, each byte for byte and of the same kind (no file written or
replaced, no link or FIFO turned into a file, no payload run), without a traceback. The cases run once per session, WORKERS at
a time, as children forked from one interpreter that has imported modelgen (the same code path
as `python -m modelgen`, without a second of imports per case); `test_cold_start` runs two
cases as real `python -m modelgen` processes to show that the two agree.
"""

from __future__ import annotations

import contextlib
import importlib
import io
import json
import os
import re
import resource
import runpy
import shlex
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import traceback
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest

ROOT = Path(__file__).resolve().parent.parent
CORPUS = ROOT / "tests" / "hostile"
MODELS = ROOT / "models"
TIME_LIMIT = 5.0  # CPU seconds a case may take
WALL_LIMIT = 60.0  # a backstop in wall time, for a case that sleeps or blocks
MEMORY_LIMIT = 500 * 2**20
WORKERS = max(2, min(4, os.cpu_count() or 2))
_REPEATABLE = {"env", "stdout-has", "stdout-lacks", "setup"}


@dataclass(frozen=True)
class Case:
    name: str
    input_file: Path | None
    args: str
    exit_code: int
    stderr: str
    generate: str = ""
    env: tuple[str, ...] = ()
    stdout_has: tuple[str, ...] = ()
    stdout_lacks: tuple[str, ...] = ()
    xfail: str = ""
    setup: tuple[str, ...] = ()


@dataclass
class Outcome:
    path: str
    folder_files: list[str]
    changed: list[str]
    code: int | None
    stdout: str
    stderr: str
    seconds: float


def read_case(expected: Path) -> Case:
    header, _, stderr = expected.read_text(encoding="utf-8").partition("stderr:\n")
    values: dict[str, list[str]] = {}
    for line in header.split("\n"):  # not splitlines: \x1c in an argument is no line end
        if line.strip() and not line.startswith("#"):
            key, _, value = line.partition(": ")
            values.setdefault(key.strip(), []).append(value)
    unknown = set(values) - {"args", "exit", "generate", "xfail", *_REPEATABLE}
    assert not unknown, f"{expected.name}: unknown keys {unknown}"
    inputs = [p for p in expected.parent.glob(expected.stem + ".*") if p.suffix != ".expected"]
    assert len(inputs) <= 1, f"{expected.name}: several input files"
    return Case(
        name=expected.stem,
        input_file=inputs[0] if inputs else None,
        args=values["args"][0],
        exit_code=int(values.get("exit", ["2"])[0]),
        stderr=stderr,
        generate=values.get("generate", [""])[0],
        env=tuple(values.get("env", [])),
        stdout_has=tuple(values.get("stdout-has", [])),
        stdout_lacks=tuple(values.get("stdout-lacks", [])),
        xfail=values.get("xfail", [""])[0],
        setup=tuple(values.get("setup", [])),
    )


CASES = [read_case(path) for path in sorted(CORPUS.glob("*.expected"))]


_REPEAT = re.compile(rb"<<<(\d+)\*(.*?)>>>", re.DOTALL)


def _generate(case: Case, path: Path) -> None:
    """Build a large input from its small committed form (10 MB files are not committed)."""
    kind, _, argument = case.generate.partition(" ")
    data = path.read_bytes()
    if kind == "pad":  # comment lines up to the given size in bytes
        size = int(argument)
        line = b"# " + b"x" * 97 + b"\n"
        data = (data + line * ((size - len(data)) // len(line) + 1))[: size - 1] + b"\n"
    elif kind == "expand":  # <<<N*TEXT>>> stands for TEXT repeated N times
        data = _REPEAT.sub(lambda match: match.group(2) * int(match.group(1)), data)
    else:
        raise AssertionError(f"{case.name}: unknown generator {kind!r}")
    path.write_bytes(data)


@dataclass(frozen=True)
class Job:
    """One case ready to run: its own folder, the input placed in it, the command line, and
    what the folder holds before the run (name -> kind and bytes or link target)."""

    case: Case
    folder: str
    path: str
    args: tuple[str, ...]
    before: dict[str, tuple[str, bytes]]


def _substitute(text: str, values: dict[str, str]) -> str:
    for key, value in values.items():
        text = text.replace("{" + key + "}", value)
    return text


def _set_up(line: str, folder: Path, values: dict[str, str]) -> None:
    kind, name, *rest = _substitute(line, values).split(" ", 2)
    target = folder / name
    argument = rest[0] if rest else ""
    if kind == "mkdir":
        target.mkdir()
    elif kind == "file":
        target.write_text(argument.replace("\\n", "\n"), encoding="utf-8")
    elif kind == "copy":
        shutil.copyfile(argument, target)
    elif kind == "symlink":
        target.symlink_to(argument)
    elif kind == "hardlink":
        os.link(folder / argument, target)
    elif kind == "fifo":
        os.mkfifo(target)
    else:
        raise AssertionError(f"unknown setup {kind!r}")


def snapshot(folder: Path) -> dict[str, tuple[str, bytes]]:
    """Every entry of the folder (one level into sub-folders): its kind and content."""
    found: dict[str, tuple[str, bytes]] = {}
    for entry in sorted(folder.rglob("*")):
        name = os.fspath(entry.relative_to(folder))
        if name.count(os.sep) > 1:
            continue
        if entry.is_symlink():
            found[name] = ("symlink", os.fsencode(os.readlink(entry)))
        elif entry.is_fifo():
            found[name] = ("fifo", b"")
        elif entry.is_dir():
            found[name] = ("folder", b"")
        else:
            info = entry.stat()
            found[name] = (f"file {info.st_mode:o} {info.st_ino}", entry.read_bytes())
    return found


def prepare(case: Case, root: Path) -> Job:
    folder = root / case.name
    folder.mkdir()
    path = ""
    if case.input_file is not None:
        target = folder / f"input{case.input_file.suffix}"
        shutil.copyfile(case.input_file, target)
        if case.generate:
            _generate(case, target)
        path = os.fspath(target)
    values = {"path": path, "models": os.fspath(MODELS), "tmp": os.fspath(folder)}
    for setup in case.setup:
        _set_up(setup, folder, values)
    line = _substitute(case.args, values)
    return Job(case, os.fspath(folder), path, tuple(shlex.split(line)), snapshot(folder))


# ----- the runner: one interpreter imports modelgen once, then forks a child per case --------
# A fresh `python -m modelgen` costs a second of imports; forking a warm interpreter keeps a
# real process per case (its own memory limit, exit code, file descriptors and folder) at a
# few milliseconds each, so the corpus runs in seconds on two cores.
def _child(job: dict[str, Any]) -> None:
    code = 1
    try:
        os.chdir(job["cwd"])
        os.environ.update(job["env"])
        resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))
        for fd, name in ((1, "stdout"), (2, "stderr")):
            handle = os.open(job[name], os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
            os.dup2(handle, fd)
            os.close(handle)
        sys.stdout = io.TextIOWrapper(io.FileIO(1, "w", closefd=False), encoding="utf-8")
        sys.stderr = io.TextIOWrapper(io.FileIO(2, "w", closefd=False), encoding="utf-8")
        sys.stdin = open(os.devnull, encoding="utf-8")  # noqa: SIM115 - the child's stdin
        sys.argv = ["modelgen", *job["args"]]
        try:
            runpy.run_module("modelgen", run_name="__main__", alter_sys=True)
            code = 0
        except SystemExit as done:
            if done.code is None or isinstance(done.code, int):
                code = done.code or 0
            else:
                sys.stderr.write(f"{done.code}\n")
        except BaseException:
            traceback.print_exc()
    finally:
        for stream in (sys.stdout, sys.stderr):
            with contextlib.suppress(Exception):  # a closed stream: the exit code still counts
                stream.flush()
        os._exit(code)


def serve(jobs: list[dict[str, Any]]) -> dict[str, dict[str, Any]]:
    """Run every job in a forked child, WORKERS at a time, each killed after TIME_LIMIT."""
    from typer.testing import CliRunner

    from modelgen.cli import app

    for module in (
        "modelgen.api",
        "modelgen.check.checker",
        "modelgen.render.latex_document",
        "modelgen.render.text",
        "modelgen.render.json_output",
        "modelgen.analysis.simulate.response",  # numpy and scipy, for the simulate cases
        "scipy.integrate",
        "modelgen.render.plot",
    ):
        with contextlib.suppress(Exception):  # a module that fails to import fails its cases
            importlib.import_module(module)
    # One real command imports what typer loads lazily when it parses arguments.
    CliRunner().invoke(app, ["validate", os.fspath(MODELS / "mass_spring_damper.yaml")])
    pending = list(jobs)
    running: dict[int, tuple[dict[str, Any], float]] = {}
    results: dict[str, dict[str, Any]] = {}
    while pending or running:
        while pending and len(running) < WORKERS:
            job = pending.pop(0)
            pid = os.fork()
            if pid == 0:
                _child(job)
            running[pid] = (job, time.perf_counter())
        pid, status, usage = os.wait4(-1, os.WNOHANG)
        now = time.perf_counter()
        if pid:
            job, started = running.pop(pid)
            results[job["name"]] = {
                "code": os.waitstatus_to_exitcode(status),
                "seconds": usage.ru_utime + usage.ru_stime,
            }
            continue
        for pid, (job, started) in list(running.items()):
            cpu = _cpu_seconds(pid)
            if cpu > TIME_LIMIT or now - started > WALL_LIMIT:
                os.kill(pid, signal.SIGKILL)
                os.waitpid(pid, 0)
                running.pop(pid)
                results[job["name"]] = {"code": None, "seconds": max(cpu, TIME_LIMIT)}
        time.sleep(0.002)
    return results


def _cpu_seconds(pid: int) -> float:
    """CPU seconds (user + system) a running child has used, from /proc: the limit is on the
    work a case costs, not on how loaded the shared machine is."""
    try:
        fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    except OSError:
        return 0.0
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def run_all(cases: list[Case]) -> dict[str, Outcome]:
    root = Path(tempfile.mkdtemp(prefix="hostile-"))
    captures = Path(tempfile.mkdtemp(prefix="hostile-out-"))
    try:
        prepared = [prepare(case, root) for case in cases]
        env = {"NO_COLOR": "1", "COLUMNS": "100"}
        jobs = [
            {
                "name": job.case.name,
                "cwd": job.folder,
                "args": list(job.args),
                "env": {**env, **dict(item.split("=", 1) for item in job.case.env)},
                "stdout": os.fspath(captures / f"{job.case.name}.out"),
                "stderr": os.fspath(captures / f"{job.case.name}.err"),
            }
            for job in prepared
        ]
        done = subprocess.run(
            [sys.executable, __file__, "--serve"],
            input=json.dumps(jobs),
            capture_output=True,
            text=True,
            timeout=600,
            check=False,
            cwd=root,
            env={**os.environ, "PYTHONHASHSEED": "0"},
        )
        assert done.returncode == 0, done.stderr[-3000:]
        results = json.loads(done.stdout)
        outcomes = {}
        for job in prepared:
            name = job.case.name
            result = results[name]
            after = snapshot(Path(job.folder))
            outcomes[name] = Outcome(
                job.path,
                sorted(os.listdir(job.folder)),
                sorted(k for k in {*job.before, *after} if job.before.get(k) != after.get(k)),
                result["code"],
                (captures / f"{name}.out").read_text(encoding="utf-8", errors="replace"),
                (captures / f"{name}.err").read_text(encoding="utf-8", errors="replace"),
                result["seconds"],
            )
        return outcomes
    finally:
        shutil.rmtree(root, ignore_errors=True)
        shutil.rmtree(captures, ignore_errors=True)


@pytest.fixture(scope="session")
def outcomes() -> dict[str, Outcome]:
    return run_all(CASES)


def test_corpus_size() -> None:
    assert len(CASES) >= 60


COLD = ("bytes_10mb", "answer_expands_to_thousands")


def _limit_memory() -> None:
    resource.setrlimit(resource.RLIMIT_AS, (MEMORY_LIMIT, MEMORY_LIMIT))


@pytest.mark.parametrize("suffix", COLD)
def test_cold_start(suffix: str, outcomes: dict[str, Outcome], tmp_path: Path) -> None:
    """A fresh `python -m modelgen` (imports included) gives the forked run's result in time."""
    case = next(case for case in CASES if case.name.endswith(suffix))
    job = prepare(case, tmp_path)
    started = time.perf_counter()
    done = subprocess.run(
        [sys.executable, "-m", "modelgen", *job.args],
        cwd=job.folder,
        capture_output=True,
        text=True,
        timeout=TIME_LIMIT,
        check=False,
        preexec_fn=_limit_memory,
        env={**os.environ, "NO_COLOR": "1"},
    )
    assert time.perf_counter() - started < TIME_LIMIT
    forked = outcomes[case.name]
    assert (done.returncode, done.stdout) == (forked.code, forked.stdout)
    assert done.stderr.replace(job.path, "{path}") == forked.stderr.replace(forked.path, "{path}")


@pytest.mark.parametrize(
    "case",
    [
        pytest.param(
            case, id=case.name, marks=[pytest.mark.xfail(reason=case.xfail)] if case.xfail else []
        )
        for case in CASES
    ],
)
def test_hostile(case: Case, outcomes: dict[str, Outcome]) -> None:
    outcome = outcomes[case.name]
    assert outcome.code is not None, f"no answer within {TIME_LIMIT} s"
    assert "Traceback" not in outcome.stderr
    assert outcome.seconds < TIME_LIMIT
    expected = case.stderr.replace("{path}", outcome.path)
    assert (outcome.code, outcome.stderr) == (case.exit_code, expected), outcome.stdout[-2000:]
    # Nothing written beside the input: no output file, no payload's 'pwned'; nothing the
    # folder held (the input, a link, a FIFO, a hard link) replaced or changed.
    assert outcome.changed == []
    if case.exit_code == 2:
        assert outcome.stdout == ""
        lines = expected.splitlines()
        # FILE:LINE:COL, or FILE alone for an error of the whole file (too large, missing).
        assert re.match(r"\S+(:\d+:\d+)?: error: ", lines[0]), lines[0]
        # One error, with at most the answer's source line and caret under it.
        assert len(lines) in (1, 3) and all(line.startswith("    ") for line in lines[1:])
    for pattern in case.stdout_has:
        assert re.search(pattern, outcome.stdout), pattern
    for pattern in case.stdout_lacks:
        found = re.search(pattern, outcome.stdout)
        assert found is None, f"{pattern} matched {found.group() if found else ''!r}"


if __name__ == "__main__" and sys.argv[1:] == ["--serve"]:
    sys.stdout.write(json.dumps(serve(json.load(sys.stdin))))
