"""The input line with history: up and down walk through what was typed. Every line becomes
exactly one `Input.Submitted`, in order, however fast the keys come: enter and the other editing
keys act inside the input's own key handler, in the order typed, and the value is taken and
cleared there, before the next key can add to it. A pasted text with
newlines is split: each finished line is submitted as if typed, and a last line without a newline
waits in the input."""

from __future__ import annotations

import re

from textual import events
from textual.binding import Binding
from textual.widgets import Input

NEWLINE = re.compile(r"\r\n|\r|\n")  # terminals send pasted line ends as CR; files carry LF


class HistoryInput(Input):
    """An `Input` that remembers submitted lines (at most `MAX_HISTORY`)."""

    MAX_HISTORY = 200
    BINDINGS = [
        Binding("up", "history(-1)", "Previous line", show=False),
        Binding("down", "history(1)", "Next line", show=False),
        # A line typed before the app took the terminal out of cooked mode ends in LF, not CR.
        Binding("ctrl+j", "submit", "Submit", show=False),
    ]

    def __init__(self, **kwargs) -> None:
        super().__init__(**kwargs)
        self.history: list[str] = []
        self._index = 0  # == len(history) when editing a fresh line
        self._draft = ""

    def remember(self, line: str) -> None:
        if line.strip() and (not self.history or self.history[-1] != line):
            self.history.append(line)
            del self.history[: -self.MAX_HISTORY]
        self._index, self._draft = len(self.history), ""

    def action_history(self, step: int) -> None:
        if not self.history:
            return
        if self._index == len(self.history):
            self._draft = self.value
        self._index = min(max(self._index + step, 0), len(self.history))
        self.value = self._draft if self._index == len(self.history) else self.history[self._index]
        self.cursor_position = len(self.value)

    async def _on_key(self, event: events.Key) -> None:
        # Textual runs a widget's own bindings (enter, backspace, left, ...) only once the key has
        # bubbled up to the app, while printable keys typed after it are inserted here first:
        # fast typing would submit "put it backwhat are you holding?". So the input's bindings
        # run here, in key order. (Priority bindings, ctrl+q and the like, ran before this.)
        if event.is_printable:
            return  # Input's own _on_key inserts it
        for binding in self._bindings.key_to_bindings.get(event.key, ()):
            if not binding.priority and await self.app.run_action(binding.action, self):
                event.stop()
                event.prevent_default()
                return

    async def action_submit(self) -> None:
        self._submit_line(self.value)
        self.value = ""

    def _submit_line(self, line: str) -> None:
        # Textual's Input posts the value and leaves it in place; whoever clears it later (the
        # screen, on the message) would wipe or merge the keys that came in between.
        self.remember(line)
        self.post_message(self.Submitted(self, line))

    def _on_paste(self, event: events.Paste) -> None:
        # Input's own _on_paste keeps the first line only and would run after this one.
        event.prevent_default()
        event.stop()
        if not event.text:
            return
        if not self.selection.is_empty:
            self.delete_selection()
        before, after = self.value[: self.cursor_position], self.value[self.cursor_position:]
        *finished, rest = NEWLINE.split(before + event.text)
        for line in finished:
            if line.strip():  # blank lines between pasted commands are spacing, not turns
                self._submit_line(line)
        self.value = rest + after
        self.cursor_position = len(rest)
