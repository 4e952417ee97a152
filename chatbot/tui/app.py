"""`RobochatApp`: the Textual app, its key bindings (shown in the footer) and its command-palette
entries; every action goes through the chat screen as the slash command it stands for."""

from __future__ import annotations

import time
from collections.abc import Callable, Iterable
from functools import partial
from typing import Any

from textual.app import App, SystemCommand
from textual.binding import Binding
from textual.screen import Screen

from chatbot.app.commands import SPECS
from chatbot.app.startup import StartConfig
from chatbot.clarify.policies import POLICIES
from chatbot.tui.screens import ChatScreen
from grounders.router import MODES
from world.scene import USER_POSITIONS

Observer = Callable[[str, float], None]


class RobochatApp(App[int]):
    """The robochat TUI. `observer(event, seconds)` hears "paint", "ready" and "failed", timed from
    the app's creation (the benchmark listens). `factory` builds the dialog (DialogManager's
    arguments); by default a `chatbot.dialog_process.DialogProcess`."""

    TITLE = "robochat"
    BINDINGS = [
        Binding("f1", "line('/help')", "Help", priority=True),
        Binding("ctrl+n", "line('/scene')", "New scene", priority=True),
        Binding("ctrl+z", "line('/undo')", "Undo", priority=True),
        Binding("ctrl+r", "line('/reset')", "Reset", priority=True),
        Binding("ctrl+q", "line('/quit')", "Quit", priority=True),
    ]

    def __init__(self, config: StartConfig | None = None, scene: Any = None, observer: Observer | None = None,
                 factory: Callable[..., Any] | None = None) -> None:
        super().__init__()
        self.created = time.perf_counter()
        self.config = config or StartConfig()
        if factory is None:  # the dialog in its own process: its GIL-holding renders never freeze the screen
            from chatbot.app.dialog_process import DialogProcess as factory
        self.chat = ChatScreen(self.config, scene, factory)
        self.observer = observer
        self.events: dict[str, float] = {}

    def on_mount(self) -> None:
        # Pushed, not returned from get_default_screen: only a pushed screen loads its CSS_PATH.
        self.push_screen(self.chat)

    def report(self, event: str) -> None:
        """Record when `event` happened (first time only) and tell the observer."""
        if event not in self.events:
            self.events[event] = time.perf_counter() - self.created
            if self.observer is not None:
                self.observer(event, self.events[event])

    def close_dialog(self) -> None:
        """Release the transcript file and the simulator (every turn is already on disk)."""
        session = self.chat.session
        close = getattr(session.dialog, "close", None) if session is not None else None
        if close is not None:
            close()

    def action_line(self, line: str) -> None:
        """Run `line` as if typed (bindings and palette entries come here)."""
        self.chat.query_one("#prompt").remember(line)
        self.chat.submit(line)

    def action_prefill(self, text: str) -> None:
        """Put `text` in the input for the user to finish (commands that need a file name)."""
        prompt = self.chat.query_one("#prompt")
        prompt.value = text
        prompt.cursor_position = len(text)
        prompt.focus()

    def get_system_commands(self, screen: Screen) -> Iterable[SystemCommand]:
        yield from super().get_system_commands(screen)
        for spec in SPECS:
            if spec.min_args == 0:
                yield SystemCommand(spec.name.capitalize(), f"{spec.usage}: {spec.help}",
                                    partial(self.action_line, f"/{spec.name}"))
            elif spec.name not in ("policy", "grounder", "user"):
                yield SystemCommand(f"{spec.name.capitalize()} a file...", f"{spec.usage}: {spec.help}",
                                    partial(self.action_prefill, f"/{spec.name} "))
        for what, names in (("policy", POLICIES), ("grounder", MODES), ("user", USER_POSITIONS)):
            for name in names:
                yield SystemCommand(f"{what.capitalize()}: {name}", f"/{what} {name}",
                                    partial(self.action_line, f"/{what} {name}"), discover=False)


__all__ = ["RobochatApp"]
