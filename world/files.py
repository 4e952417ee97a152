"""Bounded reads of files a person names: open first, then check what was opened.

Every reader of a scene, transcript, weights or data file goes through `read_bytes_limited` (or
`read_limited` for UTF-8 text). The file is opened with O_NONBLOCK, so a named pipe never
blocks the open, and (where the caller asks) O_NOFOLLOW, so a link planted at the path is
refused; then `fstat` on the descriptor says what was really opened. There is no gap between
a check and the open in which the path could be swapped for a FIFO, a device or a link.

Errors (the messages name the path and what to do):
    FileNotFoundError     nothing at the path (the caller names the file it wanted)
    ValueError            a directory, a device, a pipe or a socket; a link where none may
                          be; a file over the size bound
    OSError               anything else the OS refuses (permissions, I/O errors)
    UnicodeDecodeError    `read_limited` only: the bytes are not UTF-8
"""

from __future__ import annotations

import errno
import os
import stat
from pathlib import Path

_CHUNK = 1 << 20


def _kind(mode: int) -> str:
    if stat.S_ISDIR(mode):
        return "a directory"
    if stat.S_ISFIFO(mode):
        return "not a regular file (a named pipe)"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "not a regular file (a device)"
    if stat.S_ISSOCK(mode):
        return "not a regular file (a socket)"
    return "not a regular file"


def open_regular(path: str | Path, flags: int = os.O_RDONLY, follow_links: bool = True, mode: int = 0o644) -> int:
    """A descriptor for the regular file at `path`, opened without blocking and checked by `fstat`.

    Args:
        path: the file.
        flags: os.open flags (O_RDONLY, or O_WRONLY | O_APPEND | O_CREAT ... for a writer).
        follow_links: False adds O_NOFOLLOW: a symbolic link at `path` is refused.
        mode: permissions for a file that O_CREAT makes.

    Returns:
        The open descriptor (the caller closes it), blocking mode restored.

    Raises:
        ValueError: not a regular file, or a link where `follow_links` is False.
        FileNotFoundError, OSError: as os.open raises them.
    """
    path = Path(path)
    flags |= os.O_NONBLOCK | getattr(os, "O_CLOEXEC", 0)
    if not follow_links:
        flags |= os.O_NOFOLLOW
    try:
        fd = os.open(path, flags, mode)
    except OSError as exc:
        if exc.errno == errno.ELOOP and not follow_links:
            raise ValueError(f"{path}: is a symbolic link; robochat does not follow links here, "
                             "name the file itself") from None
        if exc.errno == errno.EISDIR:
            raise ValueError(f"{path}: is a directory; name a file") from None
        if exc.errno == errno.ENXIO:  # a FIFO opened for writing with no reader
            raise ValueError(f"{path}: is not a regular file (a named pipe); name a file") from None
        raise
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise ValueError(f"{path}: is {_kind(st.st_mode)}; name a file")
        os.set_blocking(fd, True)
    except BaseException:
        os.close(fd)
        raise
    return fd


def read_bytes_limited(path: str | Path, limit: int, what: str, follow_links: bool = True) -> bytes:
    """The bytes of a regular file of at most `limit` bytes.

    Checked on the opened descriptor: its type (a directory, device, pipe or socket is refused
    unread) and its size (refused before reading when fstat shows it too large, and again while
    reading, for a file that grows).

    Raises:
        ValueError naming the path and `what` it should have been; FileNotFoundError; OSError.
    """
    path = Path(path)
    try:
        fd = open_regular(path, os.O_RDONLY, follow_links=follow_links)
    except ValueError as exc:
        raise ValueError(f"{exc} ({what} expected)") from None
    with os.fdopen(fd, "rb") as f:
        size = os.fstat(fd).st_size
        if size > limit:
            raise ValueError(f"{path}: the file is {size} bytes, over {limit}; a {what} is at most {limit} bytes")
        chunks, total = [], 0
        while total <= limit:
            chunk = f.read(min(_CHUNK, limit + 1 - total))
            if not chunk:
                break
            chunks.append(chunk)
            total += len(chunk)
    if total > limit:
        raise ValueError(f"{path}: the file is over {limit} bytes; a {what} is at most {limit} bytes")
    return b"".join(chunks)


def read_limited(path: str | Path, limit: int, what: str, follow_links: bool = True) -> str:
    """The UTF-8 text of a regular file of at most `limit` bytes (see `read_bytes_limited`)."""
    return read_bytes_limited(path, limit, what, follow_links).decode("utf-8")


__all__ = ["open_regular", "read_bytes_limited", "read_limited"]
