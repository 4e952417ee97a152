"""The status line: grounder (and why it was routed), policy, user position, scene, transcript
path, and whether the models are still loading or a turn is running."""

from __future__ import annotations

from typing import Any

from rich.text import Text
from textual.widgets import Static

from chatbot.text_safety import safe_text


def describe_state(state: dict[str, Any]) -> str:
    """One line from a Reply's `state`: 'grounder auto -> adcg (counts) | policy pomdp | ...'."""
    grounder = str(state.get("grounder_setting") or state.get("grounder", "?"))
    routed = state.get("grounder")  # who grounded the last phrase (the setting when nobody has yet)
    reason = state.get("route_reason")
    part = f"grounder {grounder}" + (f" -> {routed}" if routed and routed != grounder else "")
    if reason:
        part += f" ({reason})"
    parts = [part, f"policy {state.get('policy', '?')}", f"user {state.get('user', '?')}",
             f"scene {state.get('scene', '?')}"]
    if state.get("transcript"):
        parts.append(f"transcript {state['transcript']}")
    if state.get("transcript_error"):
        parts.append("AUTOSAVE NOT WRITTEN (see the reply; /save FILE keeps everything)")
    return " | ".join(parts)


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
            self.activity = safe_text(activity)
        line = Text(f"[{self.activity}] " if self.activity else "", style="bold")
        line.append(safe_text(describe_state(self.state)) if self.state else "starting")
        self.update(line)

    @property
    def text(self) -> str:
        return (f"[{self.activity}] " if self.activity else "") + describe_state(self.state)
