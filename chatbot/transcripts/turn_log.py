"""An append-only transcript file written one whole turn at a time, or not at all.

`TurnLog.create(path, header)` makes the file (O_CREAT | O_EXCL | O_NOFOLLOW: never an existing
file, never through a link) and remembers which file it made (device and inode, from `fstat` on
the descriptor). `append(text)` reopens it without following links, checks that it is still the
same regular file, writes the text, flushes and fsyncs; if any of that fails (disk full, a
file-size limit, a link swapped in for the file) the file is cut back to the length it had, so
it always ends on a whole turn and always parses, and a TurnLogError says why. Nothing stays
open between turns.

`write_new(path, text, overwrite)` writes a whole file the same careful way (for `/save`).

Errors:
    TurnLogError (OSError)   nothing was added; the file is as it was. The message names the path.
"""

from __future__ import annotations

import errno
import os
import stat
from pathlib import Path

from chatbot.text_safety import safe_name

_CREATE = os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_NOFOLLOW | os.O_CLOEXEC | os.O_NONBLOCK
_APPEND = os.O_WRONLY | os.O_APPEND | os.O_NOFOLLOW | os.O_CLOEXEC | os.O_NONBLOCK


class TurnLogError(OSError):
    """A write that did not happen; the file (if any) is as it was before it. `str()` is the message."""


def _why(exc: OSError) -> str:
    if exc.errno == errno.ELOOP:
        return "it has been replaced by a symbolic link (robochat does not write through links)"
    if exc.errno in (errno.ENOSPC, errno.EDQUOT):
        return "the disk is full"
    if exc.errno == errno.ENXIO:
        return "it is a named pipe, not a file"
    if exc.errno == errno.EFBIG:
        return "the file-size limit was reached"
    return exc.strerror or str(exc)


def _write_all(fd: int, data: bytes) -> None:
    view = memoryview(data)
    while view:
        n = os.write(fd, view)
        if n <= 0:
            raise OSError(errno.EIO, "the write made no progress")
        view = view[n:]


def _sync(fd: int, sync: bool) -> None:
    if not sync:
        return
    try:
        os.fsync(fd)
    except OSError as exc:
        if exc.errno not in (errno.EINVAL, errno.ENOTSUP):  # a file system that cannot sync
            raise


def _check_regular(fd: int, path: Path) -> os.stat_result:
    st = os.fstat(fd)
    if not stat.S_ISREG(st.st_mode):
        raise TurnLogError(f"{safe_name(path)} is not a regular file; nothing written")
    os.set_blocking(fd, True)
    return st


class TurnLog:
    """One transcript file being written turn by turn (see the module docstring)."""

    def __init__(self, path: Path, identity: tuple[int, int], size: int, sync: bool) -> None:
        self.path, self._identity, self.size, self.sync = path, identity, size, sync

    @classmethod
    def create(cls, path: str | Path, header: str, sync: bool = True) -> TurnLog:
        """A new file holding `header`.

        Raises:
            FileExistsError: something (a file, a link) is already at `path`.
            TurnLogError: it could not be created or written (nothing is left behind).
        """
        path = Path(path)
        try:
            fd = os.open(path, _CREATE, 0o644)
        except FileExistsError:
            raise FileExistsError(f"{safe_name(path)} already exists; choose another transcript file name") from None
        except OSError as exc:
            raise TurnLogError(f"could not create {safe_name(path)}: {_why(exc)}") from None
        data = header.encode("utf-8")
        try:
            st = _check_regular(fd, path)
            _write_all(fd, data)
            _sync(fd, sync)
        except OSError as exc:
            os.close(fd)
            _unlink(path)
            raise TurnLogError(f"could not write {safe_name(path)}: {_why(exc)}") from None
        os.close(fd)
        return cls(path, (st.st_dev, st.st_ino), len(data), sync)

    def append(self, text: str) -> None:
        """Add `text` (whole turns) to the end of the file, or nothing.

        Raises:
            TurnLogError: nothing was added; the message says why (disk full, size limit,
                the file replaced or turned into a link).
        """
        data = text.encode("utf-8")
        try:
            fd = os.open(self.path, _APPEND)
        except OSError as exc:
            raise TurnLogError(f"{safe_name(self.path)} not written: {_why(exc)}") from None
        try:
            st = _check_regular(fd, self.path)
            # Same device and inode and the length this log left it at: an inode number can be
            # reused at once by a file made in its place, the length then differs.
            if (st.st_dev, st.st_ino) != self._identity or st.st_size != self.size:
                raise TurnLogError(f"{safe_name(self.path)} not written: it was replaced or changed by "
                                   "something else since the conversation began")
            before = st.st_size
            try:
                _write_all(fd, data)
                _sync(fd, self.sync)
            except OSError as exc:
                _cut_back(fd, before)
                raise TurnLogError(f"{safe_name(self.path)} not written: {_why(exc)}") from None
            self.size = before + len(data)
        finally:
            os.close(fd)


def _cut_back(fd: int, size: int) -> None:
    """Leave the file at `size` bytes (a half-written turn made the whole file unreadable)."""
    try:
        os.ftruncate(fd, size)
        os.fsync(fd)
    except OSError:
        pass  # the truncate shrinks the file, so it cannot fail for space; nothing more to try


def _unlink(path: Path) -> None:
    try:
        os.unlink(path)
    except OSError:
        pass


def write_new(path: str | Path, text: str, overwrite: bool = False) -> Path:
    """Write `text` as the whole of the file at `path`: opened without following links and checked
    to be a regular file on the descriptor before it is truncated; never through a link planted
    after any check. A failed write of a new file leaves no file.

    Raises:
        FileExistsError: `path` exists and `overwrite` is False.
        TurnLogError: a link, not a regular file, or the write failed (the message says why).
    """
    path = Path(path)
    flags = os.O_WRONLY | os.O_CREAT | os.O_NOFOLLOW | os.O_CLOEXEC | os.O_NONBLOCK | (0 if overwrite else os.O_EXCL)
    try:
        fd = os.open(path, flags, 0o644)
    except FileExistsError:
        raise
    except OSError as exc:
        raise TurnLogError(f"could not write {safe_name(path)}: {_why(exc)}; nothing written") from None
    created = not overwrite
    try:
        _check_regular(fd, path)
        os.ftruncate(fd, 0)  # only now: a FIFO or device at the path was refused untouched
        _write_all(fd, text.encode("utf-8"))
        _sync(fd, True)
    except OSError as exc:
        os.close(fd)
        if created:
            _unlink(path)
        if isinstance(exc, TurnLogError):
            raise
        raise TurnLogError(f"could not write {safe_name(path)}: {_why(exc)}") from None
    os.close(fd)
    return path


__all__ = ["TurnLog", "TurnLogError", "write_new"]
