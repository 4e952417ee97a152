"""The conversation log: one `Turn` per line typed or said, user and robot styled apart, kept
scrolled to the bottom as replies arrive, oldest turns dropped past `MAX_TURNS` (flat memory).
A line typed while the robot is busy shows `(queued)` until it runs, and its reply goes right
under it, so the log always reads line, reply, line, reply."""

from __future__ import annotations

from rich.text import Text
from textual.containers import VerticalScroll
from textual.widgets import Static

from chatbot.app.commands import printable
from chatbot.text_safety import safe_text

SPEAKERS = {"user": "you", "robot": "robot", "note": "", "error": "robot"}


class Turn(Static):
    """One entry of the log. `speaker` is user, robot, note (the app's own remarks) or error."""

    def __init__(self, speaker: str, text: str) -> None:
        super().__init__(classes=f"turn {speaker}", markup=False)
        self.speaker = speaker
        self.text = text
        self.queued = False
        self._paint()

    def set_queued(self, queued: bool) -> None:
        """Mark (or unmark) a user line as waiting for the robot."""
        self.queued = queued
        self.set_class(queued, "queued")
        self._paint()

    def _paint(self) -> None:
        label = SPEAKERS[self.speaker]
        # Text, not markup: a typed '[bold]' or '[/]' must show as typed, never restyle the log.
        # safe_text: a label or a file name from a file may hold ESC, BEL or U+202E; shown escaped.
        self.update(Text.assemble((f"{label}> " if label else "", "bold"), safe_text(self.text, multiline=True),
                                  ("  (queued)" if self.queued else "", "italic")))


class ConversationLog(VerticalScroll, can_focus=True):
    """Scrolling log of turns; `say` appends one and keeps the view at the bottom."""

    MAX_TURNS = 500

    def on_mount(self) -> None:
        self.anchor()  # stay at the bottom while new turns arrive, unless the user scrolls up

    def say(self, speaker: str, text: str, after: Turn | None = None, before: Turn | None = None) -> Turn:
        """Append a turn, or put it right under `after` (or above `before`) when that is still in
        the log (the user's own line is echoed printable and shortened)."""
        shown = printable(text) if speaker == "user" else text
        turn = Turn(speaker, shown)
        if after is not None and after.parent is self:
            self.mount(turn, after=after)
        elif before is not None and before.parent is self:
            self.mount(turn, before=before)
        else:
            self.mount(turn)
        extra = len(self.children) - self.MAX_TURNS
        if extra > 0:
            for old in list(self.children)[:extra]:
                old.remove()
        return turn

    def turns(self, speaker: str | None = None) -> list[Turn]:
        """The turns shown, oldest first (only one speaker's when given)."""
        return [t for t in self.query(Turn) if speaker is None or t.speaker == speaker]
