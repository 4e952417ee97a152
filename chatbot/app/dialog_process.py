"""`DialogProcess`: a DialogManager in a child process behind the same API, so that what holds the
GIL there (pybullet renders and steps, first-time corpus loads) cannot freeze the screen here.

The TUI's thread workers call it exactly as they would call a `DialogManager`; each call is one
message over a pipe and blocks only the calling worker thread, which waits with the GIL released.
The child is started with `spawn` (a fresh interpreter: no forked pybullet or torch state), stops
when the pipe closes, and a child that dies (even in C code) becomes a RuntimeError naming its
exit code, never a dead screen.

Errors:
    DialogProcessError    the child could not start or stopped; the message says how.
    (any exception the DialogManager raises, e.g. FileExistsError, arrives as itself)
"""

from __future__ import annotations

import contextlib
import multiprocessing
import os
import sys
import threading
from collections.abc import Callable, Iterator
from multiprocessing.connection import Connection
from typing import Any

ATTRIBUTES = ("scene", "state", "transcript_path", "models_ready", "policy")  # read-only properties
METHODS = ("handle", "set_policy", "set_grounder", "set_target", "set_user", "new_scene", "reset", "undo",
           "save_transcript", "load_models", "close")
START_TIMEOUT_S = 120  # a cold interpreter importing the dialog on a busy machine
CLOSE_TIMEOUT_S = 15  # how long quitting waits for a turn in flight before it kills the child


class DialogProcessError(RuntimeError):
    """The dialog's child process could not start, or stopped; the message says how."""


def _serve(conn: Connection, scene: Any, settings: dict[str, Any]) -> None:
    """The child: build the DialogManager, then answer (name, args, kwargs) calls until EOF."""
    from chatbot.dialog import DialogManager

    try:
        dialog = DialogManager(scene, **settings)
    except Exception as exc:  # noqa: BLE001 - sent to the parent, which raises it there
        conn.send(("error", exc))
        return
    conn.send(("ok", None))
    while True:
        try:
            name, args, kwargs = conn.recv()
        except (EOFError, OSError):
            break
        try:
            if name in ATTRIBUTES:
                result = getattr(dialog, name)
            elif name == "load_models":
                result = dialog.load_models(progress=lambda message: conn.send(("progress", message)))
            else:
                result = getattr(dialog, name)(*args, **kwargs)
            conn.send(("ok", result))
        except Exception as exc:  # noqa: BLE001 - the parent re-raises it as itself
            conn.send(("error", exc))
        if name == "close":
            break
    dialog.close()


@contextlib.contextmanager
def _stderr_with_a_descriptor() -> Iterator[None]:
    """multiprocessing hands `sys.stderr.fileno()` to its resource tracker; under Textual
    sys.stderr is a capture object without one, so lend it /dev/null for the start."""
    try:
        ok = sys.stderr.fileno() >= 0
    except (AttributeError, OSError, ValueError):
        ok = False
    if ok:
        yield
        return
    saved = sys.stderr
    with open(os.devnull, "w") as devnull:
        sys.stderr = devnull
        try:
            yield
        finally:
            sys.stderr = saved


class DialogProcess:
    """Same constructor and API as `chatbot.dialog.DialogManager`; the real one runs in a child."""

    def __init__(self, scene: Any, **settings: Any) -> None:
        context = multiprocessing.get_context("spawn")
        self._conn, child = context.Pipe()
        self._process = context.Process(target=_serve, args=(child, scene, settings), daemon=True,
                                        name="robochat-dialog")
        with _stderr_with_a_descriptor():
            self._process.start()
        child.close()
        self._lock = threading.Lock()  # one call at a time on the pipe
        self._progress: Callable[[str], None] | None = None
        if not self._conn.poll(START_TIMEOUT_S):
            self._process.kill()
            raise DialogProcessError(f"the dialog process did not start within {START_TIMEOUT_S} s")
        self._receive()

    def _receive(self) -> Any:
        while True:
            try:
                kind, payload = self._conn.recv()
            except (EOFError, OSError):
                self._process.join(timeout=5)
                raise DialogProcessError(f"the dialog process stopped (exit code {self._process.exitcode}); "
                                         "restart robochat: the transcript so far is on disk") from None
            if kind == "progress":
                if self._progress is not None:
                    self._progress(payload)
                continue
            if kind == "error":
                raise payload
            return payload

    def _call(self, name: str, *args: Any, **kwargs: Any) -> Any:
        with self._lock:
            try:
                self._conn.send((name, args, kwargs))
            except (OSError, ValueError):
                raise DialogProcessError("the dialog process is gone; restart robochat") from None
            return self._receive()

    def __getattr__(self, name: str) -> Any:
        if name in ATTRIBUTES:
            return self._call(name)
        if name in METHODS:
            return lambda *args, **kwargs: self._call(name, *args, **kwargs)
        raise AttributeError(f"DialogProcess has no attribute {name!r}")

    def load_models(self, progress: Callable[[str], None] | None = None) -> None:
        """Load the child's models; `progress(message)` hears each step, here in the caller's thread."""
        self._progress = progress
        try:
            self._call("load_models")
        finally:
            self._progress = None

    def close(self, timeout: float = CLOSE_TIMEOUT_S) -> None:
        """Close the dialog (its transcript file and simulator) and let the child exit. A turn still
        running gets `timeout` seconds to finish (its turn then reaches the transcript); after that
        the child is killed: every earlier turn is already on disk."""
        if self._process.is_alive() and self._lock.acquire(timeout=timeout):
            try:
                self._conn.send(("close", (), {}))
                if self._conn.poll(timeout):
                    self._conn.recv()
            except (OSError, EOFError, ValueError):
                pass  # already gone: nothing left to close
            finally:
                self._lock.release()
        self._conn.close()
        self._process.join(timeout=timeout)
        if self._process.is_alive():
            self._process.kill()
            self._process.join(timeout=5)


__all__ = ["DialogProcess", "DialogProcessError"]
