"""`RobochatApp`: the Textual app, its key bindings (shown in the footer) and its command-palette
entries; every action goes through the chat screen as the slash command it stands for. It draws
on the real terminal's size (`terminal.driver_class`) and ends cleanly on SIGTERM, SIGHUP, SIGINT
and Ctrl+C: Textual restores the terminal, and the transcript (written turn by turn) is closed."""

from __future__ import annotations

import asyncio
import signal
import time
from collections.abc import Callable, Iterable
from functools import partial
from typing import Any

from textual import events
from textual.app import App, SystemCommand
from textual.binding import Binding
from textual.driver import Driver
from textual.screen import Screen

from chatbot.app.commands import SPECS
from chatbot.app.startup import StartConfig
from chatbot.clarify.policies import POLICIES
from chatbot.tui.screens import ChatScreen, HelpScreen
from chatbot.tui.terminal import catch_exit_signals, driver_class, release_exit_signals
from grounders.router import MODES
from world.scene import USER_POSITIONS

Observer = Callable[[str, float], None]


class RobochatApp(App[int]):
    """The robochat TUI. `observer(event, seconds)` hears "paint", "ready" and "failed", timed from
    the app's creation (the benchmark listens). `factory` builds the dialog (DialogManager's
    arguments); by default a `chatbot.dialog_process.DialogProcess`."""

    TITLE = "robochat"
    BINDINGS = [
        Binding("f1", "help", "Help", priority=True),
        Binding("ctrl+n", "line('/scene')", "New scene", priority=True),
        Binding("ctrl+z", "line('/undo')", "Undo", priority=True),
        Binding("ctrl+r", "line('/reset')", "Reset", priority=True),
        Binding("ctrl+q", "line('/quit')", "Quit", priority=True),
        # Textual's own ctrl+c only says "press ctrl+q"; here it quits the same way (selected text
        # in the input is copied instead, as Input does).
        Binding("ctrl+c", "interrupt", "Quit (with text selected in the input: copy it)", show=False,
                priority=True),
    ]
    SYSTEM_TITLES_REPLACED = ("Quit",)  # Textual's palette entry would exit without /quit's goodbye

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
        self.signalled: signal.Signals | None = None
        self._caught: list[signal.Signals] = []
        # Keys and pastes that come before the chat screen's input has focus (typed while Python
        # was still starting) wait here; otherwise Textual would hand them to a screen that drops them.
        self._early_input: list[events.Event] | None = []

    def get_driver_class(self) -> type[Driver]:
        return driver_class(super().get_driver_class())

    def on_mount(self) -> None:
        # Pushed, not returned from get_default_screen: only a pushed screen loads its CSS_PATH.
        self.push_screen(self.chat)
        if not self.is_headless:
            self._caught = catch_exit_signals(asyncio.get_running_loop(), self._exit_on_signal)

    def on_unmount(self) -> None:
        release_exit_signals(asyncio.get_running_loop(), self._caught)

    async def on_event(self, event: events.Event) -> None:
        if self._early_input is not None and isinstance(event, (events.Key, events.Paste)):
            self._early_input.append(event)
            return
        await super().on_event(event)

    async def release_early_input(self) -> None:
        """The input has focus: handle the keys and pastes that waited, in the order they came
        (this runs as one app callback, so later keys queue behind them)."""
        waiting, self._early_input = self._early_input or [], None
        for event in waiting:
            await super().on_event(event)

    def _exit_on_signal(self, sig: signal.Signals) -> None:
        """SIGTERM, SIGHUP, SIGINT: leave as /quit does (the shell's convention: exit 128 + n)."""
        self.signalled = sig
        self.exit(return_code=128 + int(sig))

    @property
    def transcript_path(self) -> str | None:
        """Where this session's transcript is (None before the dialog said, or without one)."""
        return self.chat.transcript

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

    def action_help(self) -> None:
        """Open the help screen (every command and key); when it is open, close it."""
        if isinstance(self.screen, HelpScreen):
            self.screen.dismiss()
        else:
            self.push_screen(HelpScreen(SPECS, self._key_rows()))

    def action_interrupt(self) -> None:
        """Ctrl+C: copy the input's selection if there is one, else quit as /quit does."""
        focused = self.focused
        selected = getattr(focused, "selected_text", "")
        if selected:
            self.copy_to_clipboard(selected)
            return
        self.action_line("/quit")

    def _key_rows(self) -> list[tuple[str, str]]:
        """(key, what it does) for the help screen: the app's bindings, then the input's and Textual's."""
        rows = [(self.get_key_display(b), b.description) for b in self.BINDINGS if isinstance(b, Binding)]
        return rows + [
            ("ctrl+p", "command palette: every command, policy, grounder and user position"),
            ("up / down", "walk through the lines typed before"),
            ("tab / shift+tab", "move between the input, the conversation and the map (arrows scroll)"),
            ("paste", "one turn per pasted line; a last line without a newline waits in the input"),
        ]

    def action_prefill(self, text: str) -> None:
        """Put `text` in the input for the user to finish (commands that need a file name)."""
        prompt = self.chat.query_one("#prompt")
        prompt.value = text
        prompt.cursor_position = len(text)
        prompt.focus()

    def get_system_commands(self, screen: Screen) -> Iterable[SystemCommand]:
        for command in super().get_system_commands(screen):
            if command.title not in self.SYSTEM_TITLES_REPLACED:
                yield command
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
