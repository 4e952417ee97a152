"""`Reply`: what the dialog says back for one utterance (the record crossing chatbot -> TUI)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from chatbot.dialog.events import Event


@dataclass(frozen=True)
class Reply:
    """`text` is the robot's sentence; `scene_ascii` the map after the turn; `events` what
    happened, in order (chatbot/dialog/events.py: Picked(3), Asked(...), ...); `held` the
    object in the gripper after the turn, or None; `state` a small dict the TUI shows:
    {"mode": "idle"|"clarifying", "grounder", "route_reason", "policy", "user", "scene",
     "held", "belief": {id: p}, "transcript": path}; `highlight` the object the turn is about
    (the one a question asks about, under every policy: starred on the map, marked in the belief panel)."""

    text: str
    scene_ascii: str = ""
    events: tuple[Event, ...] = ()
    state: dict[str, Any] = field(default_factory=dict)
    held: int | None = None
    highlight: int | None = None


__all__ = ["Reply"]
