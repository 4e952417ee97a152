"""The Textual app over the dialog core: `run_app(args) -> int` (what `robochat` opens).

The only package that imports Textual. Layout after Textual's examples and elia: `app.py`
(the app, its bindings and command-palette entries), `screens/chat.py` (+ `chat.tcss`),
`widgets/` (conversation log, scene panel, belief panel, status line, input with history),
`messages.py` (what the workers post back), `terminal.py` (the real terminal: private screen
descriptor, its size, the signals that end the app cleanly).
"""

from __future__ import annotations

import argparse
import os
import sys

from chatbot.tui.terminal import private_terminal


def run_app(args: argparse.Namespace) -> int:
    """Open the TUI. A bad --scene file raises SceneError before the screen opens (exit 2 in cli)."""
    from chatbot.app.startup import StartConfig, StartError, build_scene, check_start
    from chatbot.text_safety import safe_text

    config = StartConfig.from_args(args)
    try:
        check_start(config)
    except StartError as exc:
        print(f"robochat: {safe_text(exc)}", file=sys.stderr)
        return 2
    from chatbot.tui.terminal import lingering_threads

    scene = build_scene(config) if config.scene_file else None  # fail fast, with the file's own error
    code = 1
    try:
        code = _run_on_screen(config, scene)
        return code
    finally:
        if lingering_threads():
            os._exit(code)  # the transcript is closed: nothing is lost by not waiting for them


def _run_on_screen(config, scene) -> int:
    from chatbot.tui.app import RobochatApp

    with private_terminal():
        app = RobochatApp(config, scene=scene)
        try:
            app.run()
        finally:
            app.close_dialog()
    try:
        if app.transcript_path:
            print(f"robochat: the transcript is in {app.transcript_path}", file=sys.stderr)
            sys.stderr.flush()
    except OSError:  # the terminal is gone (its window closed while the app was quitting)
        pass
    return app.return_code or 0


__all__ = ["run_app", "private_terminal"]
