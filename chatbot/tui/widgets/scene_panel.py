"""The scene panel: the ASCII map after every action, the last target highlighted and held
objects marked."""

from __future__ import annotations

import re
from typing import Any

from rich.text import Text
from textual.widgets import Static

from chatbot.dialog.events import about
from chatbot.dialog.reply import Reply

TARGET_STYLE = "bold reverse"


def last_target(reply: Reply) -> int | None:
    """The object the reply marks (`highlight`: the one asked about), else the one its last event was about."""
    if getattr(reply, "highlight", None) is not None:
        return reply.highlight
    for event in reversed(reply.events):
        obj = about(event)
        if obj is not None:
            return obj
    return None


def held_ids(state: dict[str, Any]) -> list[int]:
    held = state.get("held")
    if held is None or held == []:
        return []
    return [h for h in (held if isinstance(held, (list, tuple)) else [held]) if isinstance(h, int)]


class ScenePanel(Static):
    """Shows `map_text` (world/ascii.py's map, which stars the last target `*b3*` and marks it
    `<- last target` in the legend); those marks are drawn reversed, and a held object the map
    does not name gets a `held:` line."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(markup=False, **kwargs)
        self.map_text = ""
        self.target: int | None = None

    def show(self, map_text: str, target: int | None = None, held: list[int] | None = None,
             labels: dict[int, str] | None = None) -> None:
        text = Text(map_text.rstrip("\n"), no_wrap=True, overflow="crop")  # a wrapped map is unreadable
        # The map stars the last target itself; the panel only makes that mark stand out. A reply
        # that starred nothing (a question) still has a target: the object asked about.
        if re.search(r"\*[a-z]\d+\*", map_text):
            text.highlight_regex(r"\*[a-z]\d+\*|[^\n]*<- last target[^\n]*", TARGET_STYLE)
        elif target is not None:
            text.highlight_regex(rf"(?<![A-Za-z0-9])[a-z]{target}(?![0-9])", TARGET_STYLE)
        text.highlight_regex(r"\bheld\b|holding [a-z]\d+", "bold")
        if not re.search(r"\bheld\b|holding", map_text):
            for obj in held or []:
                name = (labels or {}).get(obj, "")
                text.append(f"\nheld: {obj}" + (f" ({name})" if name else ""), style="bold")
        self.map_text, self.target = map_text, target
        self.update(text)
