"""The Textual app over the dialog core: `run_app(args) -> int` (what `robochat` opens).

The only package that imports Textual. Layout after Textual's examples and elia: `app.py`
(the app, its bindings and command-palette entries), `screens/chat.py` (+ `chat.tcss`),
`widgets/` (conversation log, scene panel, belief panel, status line, input with history),
`messages.py` (what the workers post back).
"""

from __future__ import annotations

import argparse
import contextlib
import os
import sys
from collections.abc import Iterator


@contextlib.contextmanager
def private_terminal() -> Iterator[None]:
    """Give Textual the terminal on a private descriptor and point fds 1 and 2 at /dev/null.

    Textual draws on `sys.__stderr__`; pybullet's C code prints its banner and warnings straight
    to fd 2 (and fd 1), which would scribble over the screen. The app must be created inside
    this block (it notes `sys.__stderr__` when constructed). Outside a terminal: no change.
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
    try:
        yield
    finally:
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        sys.__stderr__, sys.stderr = real, python_stderr
        screen.close()
        for fd in (*saved, devnull):
            os.close(fd)


def run_app(args: argparse.Namespace) -> int:
    """Open the TUI. A bad --scene file raises SceneError before the screen opens (exit 2 in cli)."""
    from chatbot.app.startup import StartConfig, StartError, build_scene, check_start
    from chatbot.text_safety import safe_text
    from chatbot.tui.app import RobochatApp

    config = StartConfig.from_args(args)
    try:
        check_start(config)
    except StartError as exc:
        print(f"robochat: {safe_text(exc)}", file=sys.stderr)
        return 2
    scene = build_scene(config) if config.scene_file else None  # fail fast, with the file's own error
    with private_terminal():
        app = RobochatApp(config, scene=scene)
        try:
            app.run()
        finally:
            app.close_dialog()
    return app.return_code or 0


__all__ = ["run_app", "private_terminal"]
