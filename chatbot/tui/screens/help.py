"""The help screen: a modal over the chat listing every slash command (from `chatbot.commands`'
registry, so it never drifts from what the dialog accepts), every key, and a few things to say.
Esc, F1 or q closes it; the conversation underneath keeps running."""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from rich.table import Table
from rich.text import Text
from textual.app import ComposeResult
from textual.binding import Binding
from textual.containers import VerticalScroll
from textual.screen import ModalScreen
from textual.widgets import Static

from chatbot.app.commands import EXAMPLES


def _table(rows: Sequence[tuple[str, str]], heading: str) -> Table:
    table = Table.grid(padding=(0, 2))
    table.add_column(style="bold", no_wrap=True)
    table.add_column(ratio=1)
    table.title = heading
    table.title_justify = "left"
    table.title_style = "bold underline"
    for left, right in rows:
        table.add_row(Text(left), Text(right))
    return table


class HelpScreen(ModalScreen[None]):
    """Commands (usage and what each does), keys, and example instructions, in one scrolling box."""

    CSS_PATH = "help.tcss"
    BINDINGS = [
        Binding("escape,f1,q", "dismiss", "Close help", priority=True),
    ]

    def __init__(self, specs: Sequence[Any], keys: Sequence[tuple[str, str]]) -> None:
        super().__init__()
        self.specs = specs
        self.keys = keys

    def compose(self) -> ComposeResult:
        with VerticalScroll(id="help-box"):
            yield Static(_table([(s.usage, s.help) for s in self.specs], "Commands"), id="help-commands")
            yield Static(_table(self.keys, "Keys"), id="help-keys")
            yield Static(_table([(f"'{e}'", "") for e in EXAMPLES], "Things to say"), id="help-examples")
            yield Static(Text("Esc, F1 or q closes this help.", style="italic"), id="help-close")

    def on_mount(self) -> None:
        box = self.query_one("#help-box")
        box.border_title = "robochat help"
        box.focus()


__all__ = ["HelpScreen"]
