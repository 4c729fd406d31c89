"""Writing output files so that no write can destroy anything: not an input of the run, not a
device, a FIFO or a symlink, not a file's mode or its other hard links.

``write_output(path, text, flag, inputs)`` is the one way modelgen writes a file:

- ``-``, ``/dev/stdout`` (and ``/dev/fd/1``, ``/proc/self/fd/1``) write to standard output;
- a character device or a FIFO (``/dev/null``, ``/dev/tty``, a named pipe) is written directly,
  never replaced by a regular file (a FIFO nobody reads is an error, not a hang);
- a symlink is followed, and its target is replaced atomically (the link stays a link);
- a regular file is replaced atomically (a temporary file in its folder, then a rename) and
  keeps its permission bits; a new file gets 0666 less the umask, as ``open`` would give it;
- a regular file with other hard links (``st_nlink > 1``) is rewritten in place, so that every
  name still shows the same file (at the price of atomicity: an interrupted write leaves it
  truncated);
- a path that is, or resolves to, an input of the run (the spec, an answers file, compared with
  ``os.path.samefile``) is refused, as is a folder;
- every operating-system error becomes an OutputError naming the flag (exit 2, no traceback).

Standard library only: the CLI uses it before sympy is imported.
"""

from __future__ import annotations

import contextlib
import errno
import os
import stat
import sys
import tempfile
from collections.abc import Iterable

from modelgen.errors import Location, ModelgenError, printable

STDOUT_NAMES = frozenset({"-", "/dev/stdout", "/dev/fd/1", "/proc/self/fd/1"})
_SHOWN = 120  # characters of a path shown in a message


class OutputError(ModelgenError):
    """An output file that cannot (or must not) be written."""


_inputs: list[str] = []  # every file this run has read (the spec, answers files)


def note_input(path: str) -> None:
    """Remember a file the run reads: no output of the run may be written onto it."""
    if path not in _inputs:
        _inputs.append(path)


def inputs_read() -> tuple[str, ...]:
    return tuple(_inputs)


def forget_inputs() -> None:
    """A new run (the CLI calls this first): no file read by an earlier one counts."""
    _inputs.clear()


def shown(text: str, limit: int = _SHOWN) -> str:
    """User text made safe to echo on one line: control characters escaped, long text cut."""
    safe = printable(text if len(text) <= 4 * limit else text[: 4 * limit])
    if len(safe) > limit or len(text) > 4 * limit:
        safe = safe[: limit - 3] + "..."
    return safe


def _error(flag: str, path: str, reason: str) -> OutputError:
    return OutputError(f"cannot write {shown(path)}: {reason}", Location.whole(flag))


_REASONS = {
    errno.ENOENT: "its folder does not exist",
    errno.ENOTDIR: "a part of its folder path is not a folder",
    errno.EISDIR: "it is a folder; give a file name",
    errno.EACCES: "permission denied",
    errno.EPERM: "permission denied",
    errno.EROFS: "the file system is read-only",
    errno.ENAMETOOLONG: "the file name is too long",
    errno.ENOSPC: "no space left on the device",
    errno.EDQUOT: "the disk quota is exceeded",
    errno.ELOOP: "too many levels of symbolic links",
    errno.ENXIO: "no process is reading the FIFO",
    errno.EFBIG: "the file is too large",
    errno.EIO: "an input/output error",
}


def _reason(error: OSError, folder: str = "") -> str:
    if error.errno == errno.ENOENT and folder and os.path.isdir(folder):
        # The folder is there but refuses a new file (/proc, /sys): ENOENT does not mean missing.
        return f"no new file can be made in {shown(folder)}"
    return _REASONS.get(error.errno or 0, (error.strerror or str(error)).lower())


def _umask() -> int:
    mask = os.umask(0o022)
    os.umask(mask)
    return mask


def same_file(path: str, inputs: Iterable[str]) -> str | None:
    """The input that ``path`` is (by name or by inode), if any."""
    for given in inputs:
        if not given or given in STDOUT_NAMES:
            continue
        with contextlib.suppress(OSError, ValueError):
            if os.path.samefile(path, given):
                return given
    return None


def refuse_inputs(path: str, inputs: Iterable[str], flag: str) -> None:
    """An OutputError if writing ``path`` would overwrite one of the run's inputs."""
    if path in STDOUT_NAMES:
        return
    given = same_file(path, [*_inputs, *inputs])
    if given is not None:
        which = "" if given == path else f" {shown(given)}"
        raise _error(flag, path, f"it is the input{which} this run reads; choose another file")


def check_writable(path: str, flag: str, inputs: Iterable[str] = ()) -> None:
    """Refuse, before the work, an output path that can never be written: an input of the run,
    a folder, or a file in a folder that does not exist (the write still checks the rest)."""
    if path in STDOUT_NAMES:
        return
    refuse_inputs(path, inputs, flag)
    target = os.path.realpath(path)
    if os.path.isdir(target):
        raise _error(flag, path, "it is a folder; give a file name")
    if not os.path.isdir(os.path.dirname(target) or "."):
        raise _error(flag, path, "its folder does not exist")


def write_output(
    path: str, text: str | bytes, flag: str = "--output", inputs: Iterable[str] = ()
) -> None:
    """Write ``text`` (UTF-8, LF line ends; or bytes as they are) to ``path`` without
    destroying anything; see the module docstring for what happens to each kind of path."""
    if path in STDOUT_NAMES:
        if isinstance(text, bytes):
            raise OutputError(
                "a binary file cannot go to standard output; give a file name", Location.whole(flag)
            )
        write_stdout(text)
        return
    if not path:
        raise OutputError("the file name is empty", Location.whole(flag))
    if "\0" in path:
        raise _error(flag, path, "the file name contains a NUL character")
    refuse_inputs(path, inputs, flag)
    data = text if isinstance(text, bytes) else text.encode("utf-8")
    target = path
    try:
        target = os.path.realpath(path)
        info = _stat(target)
        if info is not None and stat.S_ISDIR(info.st_mode):
            raise _error(flag, path, "it is a folder; give a file name")
        if info is not None and not stat.S_ISREG(info.st_mode):
            _write_special(target, info, data)
        elif info is not None and info.st_nlink > 1:
            _write_in_place(target, data)
        else:
            _replace(target, info, data)
    except OSError as error:
        raise _error(flag, path, _reason(error, os.path.dirname(target))) from None


def _stat(path: str) -> os.stat_result | None:
    try:
        return os.stat(path)
    except FileNotFoundError:
        return None


def _write_all(handle: int, data: bytes) -> None:
    view = memoryview(data)
    while view:
        written = os.write(handle, view)
        view = view[written:]


def _write_special(target: str, info: os.stat_result, data: bytes) -> None:
    """A device, FIFO or socket: written through, never replaced."""
    flags = os.O_WRONLY | getattr(os, "O_NOCTTY", 0)
    fifo = stat.S_ISFIFO(info.st_mode)
    if fifo:  # fails at once (ENXIO) instead of hanging when nobody reads it
        flags |= os.O_NONBLOCK
    handle = os.open(target, flags)
    try:
        if fifo:
            os.set_blocking(handle, True)
        _write_all(handle, data)
    finally:
        os.close(handle)


def _write_in_place(target: str, data: bytes) -> None:
    """A file with several hard links: rewritten through the same inode."""
    handle = os.open(target, os.O_WRONLY | os.O_TRUNC)
    try:
        _write_all(handle, data)
        os.fsync(handle)
    finally:
        os.close(handle)


def _replace(target: str, info: os.stat_result | None, data: bytes) -> None:
    """A regular file (or none yet): a temporary file beside it, then an atomic rename."""
    folder = os.path.dirname(target) or "."
    mode = stat.S_IMODE(info.st_mode) if info is not None else 0o666 & ~_umask()
    handle, temporary = tempfile.mkstemp(prefix=".modelgen-", dir=folder)
    try:
        try:
            _write_all(handle, data)
            os.fchmod(handle, mode)
            if info is not None and hasattr(os, "fchown"):
                with contextlib.suppress(OSError):  # only root may give a file away
                    os.fchown(handle, info.st_uid, info.st_gid)
            os.fsync(handle)
        finally:
            os.close(handle)
        os.replace(temporary, target)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(temporary)
        raise


def write_stdout(text: str) -> None:
    """Text to standard output in any encoding it has: what the stream cannot encode is
    written in ASCII notation (theta for θ, x' for ẋ), never a UnicodeEncodeError."""
    stream = sys.stdout
    if stream is None or getattr(stream, "closed", False):
        raise OutputError("standard output is closed; redirect it or give -o FILE", None)
    stream.write(encodable(text, stream))
    stream.flush()


def encodable(text: str, stream: object) -> str:
    """``text``, or its ASCII notation if the stream's encoding cannot take it."""
    encoding = getattr(stream, "encoding", None) or "utf-8"
    try:
        text.encode(encoding)
        return text
    except (UnicodeEncodeError, LookupError):
        from modelgen.ascii_notation import to_ascii

        fallback = to_ascii(text)
        try:
            fallback.encode(encoding)
            return fallback
        except (UnicodeEncodeError, LookupError):
            return fallback.encode("ascii", "backslashreplace").decode("ascii")
