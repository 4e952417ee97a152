"""The real terminal under the app: a private descriptor for the screen (C-level prints from
pybullet go to /dev/null), a driver that reads the size from that descriptor, the signals
(SIGTERM, SIGHUP, SIGINT) that end the app cleanly instead of leaving the terminal raw, and the
threads a terminal closed mid-quit leaves behind.
"""

from __future__ import annotations

import contextlib
import os
import signal
import sys
import threading
import time
from collections.abc import Callable, Iterator

from textual.driver import Driver

EXIT_SIGNALS = (signal.SIGTERM, signal.SIGHUP, signal.SIGINT)


@contextlib.contextmanager
def private_terminal() -> Iterator[None]:
    """Give Textual the terminal on a private descriptor and point fds 1 and 2 at /dev/null.

    Textual draws on `sys.__stderr__`; pybullet's C code prints its banner and warnings straight
    to fd 2 (and fd 1), which would scribble over the screen. The app must be created inside
    this block (it notes `sys.__stderr__` when constructed). Outside a terminal: no change.
    With fd 1 on /dev/null, `shutil.get_terminal_size()` falls back to 80x24, so the app must
    ask the private descriptor for the size: `driver_class()` gives the driver that does. For the
    same reason $COLUMNS and $LINES are hidden inside the block: Rich (under Textual) would take
    them as the screen's size, fixed at whatever the shell last exported.
    """
    real, python_stderr = sys.__stderr__, sys.stderr
    if real is None or not real.isatty():
        yield
        return
    for stream in (sys.stdout, sys.stderr):
        stream.flush()
    saved = (os.dup(1), os.dup(2))
    screen = os.fdopen(os.dup(real.fileno()), "w", encoding=real.encoding, errors="replace")
    devnull = os.open(os.devnull, os.O_WRONLY)
    sys.__stderr__ = sys.stderr = screen  # Python-level errors (a crash report) still reach the terminal
    os.dup2(devnull, 1)
    os.dup2(devnull, 2)
    sizes = {name: os.environ.pop(name) for name in ("COLUMNS", "LINES") if name in os.environ}
    try:
        yield
    finally:
        os.environ.update(sizes)
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        sys.__stderr__, sys.stderr = real, python_stderr
        screen.close()
        for fd in (*saved, devnull):
            os.close(fd)


def terminal_size(fds: tuple[int, ...], fallback: tuple[int, int] = (80, 24)) -> tuple[int, int]:
    """(columns, rows) of the first of `fds` that is a terminal; `fallback` when none is.

    Unlike `shutil.get_terminal_size` this ignores $COLUMNS/$LINES (they would pin the size and
    hide every resize) and never looks at fd 1 unless asked.
    """
    for fd in fds:
        try:
            size = os.get_terminal_size(fd)
        except (OSError, ValueError):
            continue
        if size.columns > 0 and size.lines > 0:
            return size.columns, size.lines
    return fallback


def driver_class(default: type[Driver]) -> type[Driver]:
    """`default` (Textual's own driver) with its size read from the descriptor it draws on, then
    stdin; a driver without `_get_terminal_size` (Windows, headless) is returned unchanged."""
    if not hasattr(default, "_get_terminal_size"):
        return default

    class ScreenSizeDriver(default):  # type: ignore[misc, valid-type]
        def _get_terminal_size(self) -> tuple[int, int]:
            fds = []
            for stream in (getattr(self, "_file", None), sys.__stdin__):
                with contextlib.suppress(AttributeError, OSError, ValueError):
                    fds.append(stream.fileno())
            return terminal_size(tuple(fds), fallback=super()._get_terminal_size())

    ScreenSizeDriver.__name__ = f"ScreenSize{default.__name__}"
    return ScreenSizeDriver


def catch_exit_signals(loop, on_signal: Callable[[signal.Signals], None]) -> list[signal.Signals]:
    """Make SIGTERM, SIGHUP and SIGINT call `on_signal(sig)` on `loop` (which should end the app
    the normal way, so that Textual restores the terminal and the dialog closes its transcript)
    instead of killing the process mid-frame. Returns the signals caught, for `release_exit_signals`;
    where the loop cannot take signal handlers (not the main thread), none."""
    caught = []
    for sig in EXIT_SIGNALS:
        try:
            loop.add_signal_handler(sig, on_signal, sig)
        except (NotImplementedError, RuntimeError, ValueError):
            continue
        caught.append(sig)
    return caught


def release_exit_signals(loop, caught: list[signal.Signals]) -> None:
    """Give the signals `catch_exit_signals` took back their default handling."""
    for sig in caught:
        with contextlib.suppress(Exception):
            loop.remove_signal_handler(sig)


def lingering_threads(grace_s: float = 3.0) -> list[threading.Thread]:
    """The non-daemon threads other than this one still running after `grace_s` seconds.

    When the terminal goes away while the app is quitting (the window closed just after ctrl+q),
    Textual's input thread never hears that it should stop: it spins on the hung-up descriptor,
    reading end-of-file for ever, and the interpreter waits for it at exit, so the process would
    stay, busy, with nothing on screen. `run_app` ends the process itself when this is not empty.
    """
    deadline = time.monotonic() + grace_s
    for thread in threading.enumerate():
        if thread is not threading.current_thread() and not thread.daemon:
            thread.join(max(0.0, deadline - time.monotonic()))
    return [t for t in threading.enumerate() if t is not threading.current_thread() and not t.daemon and t.is_alive()]


__all__ = ["private_terminal", "terminal_size", "driver_class", "catch_exit_signals", "release_exit_signals",
           "lingering_threads", "EXIT_SIGNALS"]
