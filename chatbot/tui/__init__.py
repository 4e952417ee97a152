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
def quiet_stdout() -> Iterator[None]:
    """Point file descriptor 1 at /dev/null while the app runs. Textual draws on stderr; pybullet's
    C code prints banners and warnings straight to fd 1, which would scribble over the screen."""
    try:
        saved = os.dup(1)
    except OSError:  # no stdout at all: nothing to protect
        yield
        return
    sys.stdout.flush()
    devnull = os.open(os.devnull, os.O_WRONLY)
    os.dup2(devnull, 1)
    try:
        yield
    finally:
        os.dup2(saved, 1)
        os.close(saved)
        os.close(devnull)


def run_app(args: argparse.Namespace) -> int:
    """Open the TUI. A bad --scene file raises SceneError before the screen opens (exit 2 in cli)."""
    from chatbot.startup import StartConfig, StartError, build_scene, check_start
    from chatbot.tui.app import RobochatApp

    config = StartConfig.from_args(args)
    try:
        check_start(config)
    except StartError as exc:
        print(f"robochat: {exc}", file=sys.stderr)
        return 2
    scene = build_scene(config) if config.scene_file else None  # fail fast, with the file's own error
    app = RobochatApp(config, scene=scene)
    try:
        with quiet_stdout():
            app.run()
    finally:
        app.close_dialog()
    return app.return_code or 0


__all__ = ["run_app", "quiet_stdout"]
