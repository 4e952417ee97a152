"""What a plan and the dialog remember about moves: `Move` (an object and where it goes), `PlanRun`
(a plan being grounded), and where each moved object stood before ("put it back")."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from chatbot.dialog.context import TurnContext
from chatbot.dialog.steps import Step
from world.checks import standing_on as resting_ids
from world.scene import Scene


@dataclass
class Move:
    """One pick and place: `obj` goes `how` (("on", id), ("by", relation, id), ("between", a, b),
    ("region", region, frame), ("give",), ("table", xy), ("back",), ("xy", (x, y), support), ("row", (x, y)),
    ("end", row ids, side, spacing or None), ("group", ids))."""

    obj: int
    how: tuple


@dataclass
class PlanRun:
    """A plan being grounded: the steps, and what each phrase named (slot -> id or ids)."""

    steps: list[Step]
    found: dict[tuple[int, str], Any] = field(default_factory=dict)
    asking: tuple[int, str] | None = None



def note_origin(st: Any, obj_id: int, origin: tuple) -> None:
    """Where `obj_id` stood before the move now starting; the newest last ("put both of them back")."""
    st.origins.pop(obj_id, None)
    st.origins[obj_id] = origin


def recently_moved(ctx: TurnContext, n: int) -> list[int]:
    """The `n` objects moved last (oldest first), across commands."""
    return [k for k in ctx.st.origins if k in ctx.scene.ids][-n:]


def origin_of(scene: Scene, obj_id: int) -> tuple[tuple[float, float, float], int | None]:
    """Where `obj_id` stands now and what it stands on (for "put it back")."""
    support = next((o.id for o in scene.objects if o.id != obj_id and obj_id in resting_ids(scene, o.id)), None)
    return scene.by_id(obj_id).position, support


__all__ = ["Move", "PlanRun", "note_origin", "origin_of", "recently_moved"]
