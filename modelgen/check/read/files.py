"""The one place where a batch touches the file system: which entries of a submissions folder
are read, and reading one without following it anywhere it should not go.

Only regular files are read. A symbolic link is followed only when it stays inside the folder
being graded; FIFOs, sockets and devices are skipped with a note (opening a FIFO would block
the batch). A file is opened without following a final link and without blocking, and checked
again once open, so it cannot be swapped for something else between the listing and the read.
"""

from __future__ import annotations

import os
import stat
from dataclasses import dataclass

from modelgen.check.read.answers import ANSWERS_LIMITS
from modelgen.errors import Location, ModelgenError, SpecError
from modelgen.files import note_input
from modelgen.spec.yamltree import YNode, decode, load_tree

MAX_BYTES, MAX_NODES = ANSWERS_LIMITS  # an answers or assignment file is a few KB

ANSWER_SUFFIXES = (".yaml", ".yml")


@dataclass(frozen=True)
class Entry:
    """An entry of a submissions folder that will be read: an answers file or a folder."""

    path: str
    name: str  # the entry's name without the .yaml suffix (a student's or a problem's name)
    folder: bool


@dataclass(frozen=True)
class Listing:
    entries: tuple[Entry, ...]
    notes: tuple[str, ...]  # entries skipped, and why


def _inside(path: str, root: str) -> bool:
    real, top = os.path.realpath(path), os.path.realpath(root)
    return real == top or real.startswith(top.rstrip(os.sep) + os.sep)


def _kind(mode: int) -> str:
    if stat.S_ISFIFO(mode):
        return "a FIFO"
    if stat.S_ISSOCK(mode):
        return "a socket"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    return "not a regular file"


def list_folder(
    directory: str, root: str | None = None, folders: bool = False, hint: str = ""
) -> Listing:
    """The answers files (*.yaml, *.yml) of ``directory``, sorted by name, and with
    ``folders`` its sub-folders too; not recursive. ``root`` is the folder links must stay in;
    ``hint`` follows "is not a folder" (what to give instead)."""
    if not os.path.isdir(directory):
        raise ModelgenError(
            "no such folder" if not os.path.exists(directory) else "is not a folder" + hint,
            Location.whole(directory),
        )
    root = directory if root is None else root
    entries: list[Entry] = []
    notes: list[str] = []
    try:
        names = sorted(os.listdir(directory))
    except OSError as error:
        raise ModelgenError(
            f"cannot read the folder: {error.strerror}", Location.whole(directory)
        ) from None
    for name in names:
        if name.startswith("."):
            continue
        path = os.path.join(directory, name)
        answers = name.endswith(ANSWER_SUFFIXES)
        try:
            link = os.lstat(path)
            info = os.stat(path)
        except OSError:
            if answers:
                notes.append(f"{path}: skipped: a broken link")
            continue
        if not answers and not (folders and stat.S_ISDIR(info.st_mode)):
            continue
        if stat.S_ISLNK(link.st_mode) and not _inside(path, root):
            notes.append(f"{path}: skipped: a link that leads outside {root}")
            continue
        if stat.S_ISDIR(info.st_mode):
            if folders:
                entries.append(Entry(path, name, True))
            continue
        if not stat.S_ISREG(info.st_mode):
            notes.append(f"{path}: skipped: {_kind(info.st_mode)}, not an answers file")
            continue
        stem = name.rsplit(".", 1)[0]
        note_input(path)  # no report may be written over it
        entries.append(Entry(path, stem, False))
    return Listing(tuple(entries), tuple(notes))


def read_regular(path: str) -> bytes:
    """A regular file's bytes (at most MAX_BYTES + 1); never blocks on a FIFO or a device."""
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_NOFOLLOW", 0)
    try:
        # A link the listing let through (it stays in the folder) is opened where it leads.
        handle = os.open(os.path.realpath(path), flags)
    except FileNotFoundError:
        raise SpecError("no such file", Location.whole(path)) from None
    except OSError as error:
        raise SpecError(f"cannot read file: {error.strerror}", Location.whole(path)) from None
    try:
        mode = os.fstat(handle).st_mode
        if not stat.S_ISREG(mode):
            raise SpecError(f"{_kind(mode)}, not an answers file", Location.whole(path))
        chunks, size = [], 0
        while size <= MAX_BYTES:
            chunk = os.read(handle, MAX_BYTES + 1 - size)
            if not chunk:
                break
            chunks.append(chunk)
            size += len(chunk)
        return b"".join(chunks)
    finally:
        os.close(handle)


def read_yaml(path: str) -> YNode:
    """An answers or assignment file, read safely into a located YAML tree."""
    data = read_regular(path)
    if len(data) > MAX_BYTES:
        raise SpecError(f"file is larger than {MAX_BYTES} bytes, the limit", Location.whole(path))
    return load_tree(decode(data, path, MAX_BYTES), path, MAX_NODES)
