"""`TurnContext`: what one turn reads and writes, handed from stage to stage.

A turn runs read -> find -> ask -> act -> reply (chatbot/dialog/manager.py draws it). Every
stage is a function of a `TurnContext`: the sim and its scene snapshot, the dialog state,
the router, the policy, the frame the words were said in, and the events so far. The
scene is taken from the sim once, on first use, and again only after `changed()` says the
world moved (a pick, place, point, undo or reset), so a turn rebuilds it once or twice,
not on every read.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from chatbot.dialog.reply import Reply
from chatbot.dialog.state import DialogState
from grounders.router import Router
from world.scene import Scene


@dataclass
class TurnContext:
    """One turn's inputs and outputs (see the module docstring).

    Args:
        sim: the `world.sim.Sim` (None before it starts: then `base` is the scene).
        base: the scene to use while there is no sim.
        user: where the user stands now; the snapshot is seen from there.
        st: the dialog's memory, mutated by the stages.
        router: picks and runs the grounder for a phrase.
        policy: the clarification policy's name.
        status: builds Reply.state from the context (the manager knows the transcript and settings).
        frame: the frame the words were said in (perspective.resolve), None for the default.
        events: what happened this turn, in order; every Reply carries them all.
        target_success: the success target P (`/target`): the clarification acts only at belief >= P.
    """

    sim: Any
    base: Scene
    user: str
    st: DialogState
    router: Router
    policy: str
    status: Callable[[TurnContext], dict[str, Any]]
    frame: str | None = None
    events: list[Any] = field(default_factory=list)
    snapshot: Scene | None = None
    target_success: float | None = None

    @property
    def scene(self) -> Scene:
        """The table now, seen from where the user stands (taken once until the world changes)."""
        if self.snapshot is None:
            scene = self.sim.scene() if self.sim is not None else self.base
            self.snapshot = scene if scene.user == self.user else scene.with_user(self.user)
        return self.snapshot

    def changed(self) -> None:
        """The world moved (or the user walked round): the next `scene` is taken afresh."""
        self.snapshot = None

    def move_user(self, position: str) -> None:
        self.user = position
        self.changed()

    @property
    def held(self) -> int | None:
        return getattr(self.sim, "held", None) if self.sim is not None else None

    def reply(self, text: str, *events: Any, highlight: int | None = None, summary: str = "") -> Reply:
        """The reply stage: `text` with every event of the turn, the map after it and the state."""
        self.events.extend(events)
        return Reply(text=text, scene_ascii=self.map(highlight, summary), events=tuple(self.events),
                     state=self.status(self), held=self.held, highlight=highlight)

    def map(self, highlight: int | None = None, summary: str = "") -> str:
        try:
            from world.ascii import render_map
        except ImportError:
            return ""
        return render_map(self.scene, held=self.held, highlight=highlight, summary=summary or None)


__all__ = ["TurnContext"]
