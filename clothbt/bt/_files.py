"""Reading tree files safely: regular files only, bounded size, no waiting.

The file is opened non-blocking and checked with fstat() on the open descriptor, so a
FIFO, /dev/stdin or /dev/zero is refused at once instead of blocking or filling memory,
and nothing can swap the file between the check and the read.
"""

from __future__ import annotations

import errno
import os
import stat
from pathlib import Path


class FileProblem(Exception):
    """Why a tree file cannot be read (the message says what to do)."""


def resolve(path: Path) -> Path:
    """The absolute path with symlinks followed; a symlink loop is a FileProblem."""
    try:
        return path.resolve()
    except (RuntimeError, OSError) as exc:  # RuntimeError: symlink loop (Python < 3.13)
        raise FileProblem(f"cannot resolve {path}: a symlink loop ({exc})") from None


def read_tree_file(path: Path, max_bytes: int) -> str:
    """The UTF-8 text of a regular file of at most `max_bytes` bytes."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK | getattr(os, "O_NOCTTY", 0))
    except FileNotFoundError:
        raise FileProblem(f"file not found: {path}") from None
    except OSError as exc:
        if exc.errno == errno.ELOOP:
            raise FileProblem(f"cannot open {path}: a symlink loop") from None
        raise FileProblem(f"cannot open {path}: {exc.strerror or exc}") from None
    try:
        info = os.fstat(fd)
        if not stat.S_ISREG(info.st_mode):
            kind = _kind(info.st_mode)
            raise FileProblem(
                f"{path} is {kind}, not a regular file; a tree file must be a regular file"
            )
        if info.st_size > max_bytes:
            raise FileProblem(
                f"{path} is {info.st_size} bytes, more than the limit of {max_bytes} bytes "
                "for a tree file (LoadLimits.max_file_bytes)"
            )
        with os.fdopen(fd, "rb", closefd=True) as stream:
            fd = -1
            data = stream.read(max_bytes + 1)
    finally:
        if fd >= 0:
            os.close(fd)
    if len(data) > max_bytes:
        raise FileProblem(f"{path} grew past the limit of {max_bytes} bytes while read")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise FileProblem(
            f"{path} is not UTF-8 text (byte {exc.start}: {exc.reason}); save it as UTF-8"
        ) from None


def _kind(mode: int) -> str:
    if stat.S_ISDIR(mode):
        return "a folder"
    if stat.S_ISFIFO(mode):
        return "a FIFO (named pipe)"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a regular file"
