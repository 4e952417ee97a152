"""The input line with history: up and down walk through what was typed; a multi-line paste is
kept whole (joined with spaces) rather than cut at its first line."""

from __future__ import annotations

from textual import events
from textual.binding import Binding
from textual.widgets import Input


class HistoryInput(Input):
    """An `Input` that remembers submitted lines (at most `MAX_HISTORY`)."""

    MAX_HISTORY = 200
    BINDINGS = [
        Binding("up", "history(-1)", "Previous line", show=False),
        Binding("down", "history(1)", "Next line", show=False),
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

    def _on_paste(self, event: events.Paste) -> None:
        if event.text:
            joined = " ".join(part for part in event.text.splitlines() if part.strip())
            if self.selection.is_empty:
                self.insert_text_at_cursor(joined)
            else:
                self.replace(joined, *self.selection)
        event.stop()
