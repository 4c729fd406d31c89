"""Writes that cannot destroy (modelgen.files.write_output): never onto an input, through
devices, FIFOs, symlinks and standard output, the mode and the hard links of a file kept, every
operating-system error a located message naming the flag; and output to any stream encoding."""

from __future__ import annotations

import os
import stat
import subprocess
import sys
from pathlib import Path

import pytest

from modelgen import files
from modelgen.files import OutputError, write_output

ROOT = Path(__file__).resolve().parent.parent
MSD = os.fspath(ROOT / "models" / "mass_spring_damper.yaml")


def test_new_file_gets_0666_less_the_umask(tmp_path: Path) -> None:
    old = os.umask(0o027)
    try:
        write_output(os.fspath(tmp_path / "a.txt"), "x\n")
    finally:
        os.umask(old)
    assert stat.S_IMODE((tmp_path / "a.txt").stat().st_mode) == 0o640
    assert [p.name for p in tmp_path.iterdir()] == ["a.txt"]  # no temporary file left


def test_existing_file_keeps_its_mode_and_is_replaced_atomically(tmp_path: Path) -> None:
    target = tmp_path / "a.txt"
    target.write_text("old\n")
    target.chmod(0o604)
    inode = target.stat().st_ino
    write_output(os.fspath(target), "new\n")
    assert target.read_text() == "new\n"
    assert stat.S_IMODE(target.stat().st_mode) == 0o604
    assert target.stat().st_ino != inode  # a rename: a reader never sees half a file


def test_symlink_is_followed_and_stays_a_link(tmp_path: Path) -> None:
    (tmp_path / "real.txt").write_text("old\n")
    (tmp_path / "link.txt").symlink_to("real.txt")
    write_output(os.fspath(tmp_path / "link.txt"), "new\n")
    assert (tmp_path / "link.txt").is_symlink()
    assert (tmp_path / "real.txt").read_text() == "new\n"


def test_hard_linked_file_is_written_in_place(tmp_path: Path) -> None:
    (tmp_path / "a.txt").write_text("old\n")
    os.link(tmp_path / "a.txt", tmp_path / "b.txt")
    write_output(os.fspath(tmp_path / "a.txt"), "new\n")
    assert (tmp_path / "b.txt").read_text() == "new\n"
    assert (tmp_path / "a.txt").stat().st_ino == (tmp_path / "b.txt").stat().st_ino


def test_character_device_is_written_through() -> None:
    before = os.stat("/dev/null")
    write_output("/dev/null", "x\n")
    after = os.stat("/dev/null")
    assert stat.S_ISCHR(after.st_mode) and after.st_ino == before.st_ino


def test_fifo_is_written_through(tmp_path: Path) -> None:
    fifo = tmp_path / "pipe"
    os.mkfifo(fifo)
    reader = os.open(fifo, os.O_RDONLY | os.O_NONBLOCK)
    try:
        write_output(os.fspath(fifo), "through\n")
        assert os.read(reader, 100) == b"through\n"
    finally:
        os.close(reader)
    assert stat.S_ISFIFO(fifo.stat().st_mode)


@pytest.mark.parametrize(
    "path, reason",
    [
        ("{tmp}", "it is a folder; give a file name"),
        ("{tmp}/no/x.txt", "its folder does not exist"),
        ("{tmp}/" + "n" * 300, "the file name is too long"),
        ("/dev/full", "no space left on the device"),
        ("{tmp}/pipe", "no process is reading the FIFO"),
    ],
)
def test_os_errors_name_the_flag(tmp_path: Path, path: str, reason: str) -> None:
    os.mkfifo(tmp_path / "pipe")
    path = path.replace("{tmp}", os.fspath(tmp_path))
    with pytest.raises(OutputError) as caught:
        write_output(path, "x\n", "--csv")
    assert caught.value.render() == f"--csv: error: cannot write {files.shown(path)}: {reason}"


@pytest.mark.skipif(not os.path.isdir("/proc/self"), reason="needs Linux /proc")
def test_a_folder_that_takes_no_new_file_is_not_called_missing() -> None:
    # /proc exists, but creating a file in it fails with ENOENT; the message must not say
    # that the folder does not exist.
    for path in ("/proc/x.svg", "/proc/version"):
        with pytest.raises(OutputError) as caught:
            write_output(path, "x\n", "--output")
        assert caught.value.render() == (
            f"--output: error: cannot write {path}: no new file can be made in /proc"
        )


def test_never_onto_an_input_even_by_another_name(tmp_path: Path) -> None:
    spec = tmp_path / "s.yaml"
    spec.write_text("name: x\n")
    os.link(spec, tmp_path / "hard.txt")
    (tmp_path / "soft.txt").symlink_to("s.yaml")
    for name in ("s.yaml", "hard.txt", "soft.txt"):
        with pytest.raises(OutputError, match=r"the input"):
            write_output(os.fspath(tmp_path / name), "gone\n", "-o", [os.fspath(spec)])
    assert spec.read_text() == "name: x\n"


def test_shown_escapes_and_cuts() -> None:
    assert files.shown("a\x1b]0;x\x07b") == "a\\x1b]0;x\\x07b"
    assert files.shown("x" * 500) == "x" * 117 + "..."


def _modelgen(*args: str, **popen: object) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "NO_COLOR": "1", **popen.pop("env", {})}  # type: ignore[dict-item]
    return subprocess.run(
        [sys.executable, "-m", "modelgen", *args],
        capture_output=True,
        text=True,
        timeout=60,
        check=False,
        env=env,
        **popen,  # type: ignore[arg-type]
    )


def test_ascii_stream_gets_ascii_notation() -> None:
    done = _modelgen(
        "derive", os.fspath(ROOT / "models" / "pendulum.yaml"), env={"PYTHONIOENCODING": "ascii"}
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout.isascii()
    assert "theta" in done.stdout and "\\u" not in done.stdout


def test_closed_stdout_is_an_error_not_a_crash() -> None:
    done = subprocess.run(
        [sys.executable, "-m", "modelgen", "classify", MSD],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
        timeout=60,
        check=False,
        preexec_fn=lambda: os.close(1),
    )
    assert (done.returncode, done.stderr) == (
        2,
        "error: standard output is closed; redirect it or give -o FILE\n",
    )


def test_broken_pipe_is_quiet() -> None:
    reader, writer = os.pipe()
    os.close(reader)
    done = subprocess.run(
        [sys.executable, "-m", "modelgen", "derive", MSD],
        stdout=writer,
        stderr=subprocess.PIPE,
        text=True,
        timeout=60,
        check=False,
    )
    os.close(writer)
    assert (done.returncode, done.stderr) == (0, "")


_STDOUT = "to write to standard output"


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (
            ["derive", MSD, "-o", ""],
            f"--output: error: the file name is empty; give a file name, or leave out --output {_STDOUT}",
        ),
        (
            ["latex", MSD, "--output", " "],
            f"--output: error: the file name is empty; give a file name, or leave out --output {_STDOUT}",
        ),
        (
            ["draw", MSD, "-o", ""],
            "--output: error: the file name is empty; give a file name, or leave out --output to write the SVG to standard output",
        ),
        (
            ["new", "starter", "-o", ""],
            "--output: error: the file name is empty; give a file name, or leave out --output to write NAME.yaml",
        ),
        (
            ["new", "starter", "--from", ""],
            "--from: error: the spec name is empty; give a spec name, or leave out --from to start from mass_spring_damper",
        ),
        (
            ["tf", MSD, "-o", ""],
            f"--file: error: the file name is empty; give a file name, or leave out --file {_STDOUT}",
        ),
        (
            ["schema", "-o", ""],
            f"--output: error: the file name is empty; give a file name, or leave out --output {_STDOUT}",
        ),
        (
            ["check", MSD, "--order", "2", "--report", ""],
            "--report: error: the file name is empty; give a file name, or leave out --report for no report",
        ),
        (
            ["check", MSD, "--answers", ""],
            "--answers: error: the file name is empty; give a file name, or leave out --answers and give the answers as flags (--ode ...)",
        ),
        (
            ["check", MSD, "--answers-dir", ""],
            "--answers-dir: error: the folder name is empty; give a folder name, or leave out --answers-dir and give the answers as flags (--ode ...)",
        ),
        (
            ["simulate", MSD, "--csv", ""],
            f"--csv: error: the file name is empty; give a file name, or leave out --csv {_STDOUT}",
        ),
        (
            ["simulate", MSD, "--plot", ""],
            "--plot: error: the file name is empty; give a file name, or leave out --plot for no plot",
        ),
        (
            ["fit", MSD, "data.csv", "--write-values", ""],
            "--write-values: error: the file name is empty; give a file name, or leave out --write-values to write no spec",
        ),
        (
            ["derive", ""],
            "SPEC: error: the spec's name is empty; give a spec file or a bundled model's name (see 'modelgen models')",
        ),
    ],
)
def test_error_an_empty_file_name(
    run, tmp_path: Path, monkeypatch, args: list[str], message: str
) -> None:
    # An empty name (a shell variable that expanded to nothing) is refused, not taken as "no
    # flag": the run would otherwise print to standard output or write the default file.
    monkeypatch.chdir(tmp_path)
    result = run(*args)
    assert (result.exit_code, result.stdout, result.stderr) == (2, "", message + "\n")
    assert list(tmp_path.iterdir()) == []
