"""The scene panel: the ASCII map after every action, the last target highlighted and held
objects marked."""

from __future__ import annotations

import re
from typing import Any

from rich.text import Text
from textual.widgets import Static

from chatbot.reply import Reply

TARGET_STYLE = "bold reverse"


def last_target(reply: Reply) -> int | None:
    """The object the last event of `reply` was about (picked, placed, pointed at, asked about)."""
    for event in reversed(reply.events):
        obj = event.get("object")
        if isinstance(obj, int) and not isinstance(obj, bool):
            return obj
    return None


def held_ids(state: dict[str, Any]) -> list[int]:
    held = state.get("held")
    if held is None or held == []:
        return []
    return [h for h in (held if isinstance(held, (list, tuple)) else [held]) if isinstance(h, int)]


class ScenePanel(Static):
    """Shows `map_text`; `target` (an object id) is drawn reversed wherever its number stands."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(markup=False, **kwargs)
        self.map_text = ""
        self.target: int | None = None

    def show(self, map_text: str, target: int | None = None, held: list[int] | None = None,
             labels: dict[int, str] | None = None) -> None:
        text = Text(map_text.rstrip("\n"))
        if target is not None:
            text.highlight_regex(rf"(?<![0-9]){target}(?![0-9])", TARGET_STYLE)
        for obj in held or []:
            if not re.search(rf"held\D{{0,12}}{obj}\b|\b{obj}\D{{0,20}}held", map_text):
                name = (labels or {}).get(obj, "")
                text.append(f"\nheld: {obj}" + (f" ({name})" if name else ""), style="bold")
        self.map_text, self.target = map_text, target
        self.update(text)
