"""The ways in: the command line, the plain console, the typed slash commands and startup.

    cli.py             `robochat` / `python -m chatbot.cli`: subcommands and flags
    console.py         the line-by-line console (no Textual)
    commands.py        Session: typed lines and /commands, shared by the console and the TUI
    startup.py         StartConfig -> scene and DialogManager (or DialogProcess)
    dialog_process.py  DialogProcess: a DialogManager in a child process, same API

The TUI (chatbot/tui/) is the other skin over the same Session.
"""

from __future__ import annotations

from typing import Any

__all__ = ["main"]


def __getattr__(name: str) -> Any:
    """`main` loads on first use (PEP 562): the TUI imports chatbot.app.startup without the CLI."""
    if name != "main":
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    from chatbot.app.cli import main

    return main
