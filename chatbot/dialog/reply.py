"""`Reply`: what the dialog says back for one utterance (the record crossing chatbot -> TUI)."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any


@dataclass(frozen=True)
class Reply:
    """`text` is the robot's sentence; `scene_ascii` the map after the turn; `events` what
    happened (e.g. {"type": "picked", "object": 3}); `state` a small dict the TUI shows:
    {"mode": "idle"|"clarifying", "grounder", "route_reason", "policy", "user", "scene",
     "held", "belief": {id: p}, "transcript": path}."""

    text: str
    scene_ascii: str = ""
    events: tuple[dict[str, Any], ...] = ()
    state: dict[str, Any] = field(default_factory=dict)


__all__ = ["Reply"]
