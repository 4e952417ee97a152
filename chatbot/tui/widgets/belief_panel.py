"""The belief panel: while the robot is clarifying, each candidate with its probability as a bar
(the bar and names shrink to the panel's width; a narrow terminal keeps every row on one line)."""

from __future__ import annotations

from typing import Any

from rich.bar import Bar
from rich.table import Table
from rich.text import Text
from textual.widgets import Static

from chatbot.text_safety import safe_text


class BeliefPanel(Static):
    """Hidden while idle; while clarifying, one row per candidate: id, name, bar, probability."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(markup=False, **kwargs)
        self.belief: dict[int, float] = {}
        self.display = False
        self._shown: tuple = ({}, None, True, None)

    def show(self, belief: dict[Any, float], labels: dict[int, str] | None = None, clarifying: bool = True,
             asking: int | None = None) -> None:
        """List `belief` best first; `asking` (the object the question is about) is marked."""
        self._shown = (belief, labels, clarifying, asking)
        self.belief = {int(k): float(v) for k, v in (belief or {}).items()}
        self.display = bool(clarifying and self.belief)
        if not self.display:
            self.update("")
            return
        bar = 16 if self.size.width == 0 or self.size.width >= 50 else 6
        table = Table.grid(padding=(0, 1))
        table.add_column(justify="right", no_wrap=True)
        table.add_column(no_wrap=True, overflow="ellipsis")
        table.add_column(width=bar)
        table.add_column(justify="right", no_wrap=True)
        table.add_column(no_wrap=True)
        for obj, p in sorted(self.belief.items(), key=lambda kv: (-kv[1], kv[0])):
            name = safe_text((labels or {}).get(obj, ""))
            mark = Text("<- asking" if bar == 16 else "<-", style="bold") if obj == asking else Text("")
            table.add_row(str(obj), Text(name), Bar(1.0, 0.0, p, width=bar, color="green", bgcolor="grey23"), f"{p:.2f}", mark)
        self.update(table)

    def on_resize(self) -> None:
        if self.display:
            self.show(*self._shown)
