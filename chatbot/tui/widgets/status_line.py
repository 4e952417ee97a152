"""The status line: grounder (and why it was routed), policy, user position, scene, transcript
path, and whether the models are still loading or a turn is running. Always one line: the
transcript path is shortened (~ for the home folder, then only its file name), then the field
names go, and whatever still does not fit ends in an ellipsis."""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

from rich.text import Text
from textual.widgets import Static

from chatbot.text_safety import safe_text


def short_path(path: str) -> str:
    """`path` with the home folder written `~` (what a person would type)."""
    home = str(Path.home())
    if home not in ("", os.sep) and (path == home or path.startswith(home + os.sep)):
        return "~" + path[len(home):]
    return path


def describe_state(state: dict[str, Any], transcript: str | None = None, compact: bool = False) -> str:
    """One line from a Reply's `state`: 'grounder auto -> adcg (counts) | policy pomdp | ...'.
    `transcript` replaces the state's transcript path (a shortened form of it); `compact` drops
    the routing reason and the field names ('auto -> adcg | pomdp | user front | ...')."""
    grounder = str(state.get("grounder_setting") or state.get("grounder", "?"))
    routed = state.get("grounder")  # who grounded the last phrase (the setting when nobody has yet)
    reason = state.get("route_reason")
    part = ("" if compact else "grounder ") + grounder + (f" -> {routed}" if routed and routed != grounder else "")
    if reason and not compact:
        part += f" ({reason})"
    name = (lambda label: "") if compact else (lambda label: label + " ")
    parts = [part, f"{name('policy')}{state.get('policy', '?')}", f"user {state.get('user', '?')}",
             f"{name('scene')}{state.get('scene', '?')}"]
    if state.get("transcript"):
        parts.append(f"{name('transcript')}{transcript or state['transcript']}")
    if state.get("transcript_error"):
        parts.append("AUTOSAVE NOT WRITTEN (see the reply; /save FILE keeps everything)")
    return safe_text(" | ".join(parts))


class StatusLine(Static):
    """`show(state, activity)`: `activity` ('loading models 40%', 'working', 'ready') leads the line."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(markup=False, **kwargs)
        self.state: dict[str, Any] = {}
        self.activity = ""

    def show(self, state: dict[str, Any] | None = None, activity: str | None = None) -> None:
        if state is not None:
            self.state = dict(state)
        if activity is not None:
            self.activity = activity
        self.update(self._line(self.size.width or 10_000))

    def on_resize(self) -> None:
        self.show()

    def _line(self, width: int) -> Text:
        lead = f"[{safe_text(self.activity)}] " if self.activity else ""
        body = describe_state(self.state) if self.state else "starting"
        where = str(self.state.get("transcript") or "")
        shorter = [(short_path(where), False), (Path(where).name, False), (Path(where).name, True)]
        for path, compact in shorter if self.state else ():
            if len(lead) + len(body) <= width:
                break
            body = describe_state(self.state, path or None, compact)
        room = max(1, width - len(lead))
        if len(body) > room:
            body = body[: room - 1] + "…"
        line = Text(lead, style="bold", no_wrap=True, end="")
        line.append(body)
        return line

    @property
    def text(self) -> str:
        """The whole line, transcript path in full (what the tests read)."""
        return (f"[{self.activity}] " if self.activity else "") + describe_state(self.state)
