"""Carry out what the dialog decided on the `world.sim` arm, and say what happened.

Each function takes the sim and returns a `Done`: the sentence for the user, the events
for the Reply and the transcript, how many undoable sim actions it made (so that one
"undo" takes back one whole instruction), and whether it worked. A refused or failed
action says why, and the sim has already left the world as it was.
"""

from __future__ import annotations

import re
from dataclasses import dataclass
from typing import Any

from chatbot.dialog import placement
from chatbot.dialog.events import Event, Failed, Picked, Placed, Pointed, Refused
from world.outcome import TARGET_OCCUPIED, TOO_CLOSE, ActionResult
from world.scene import Scene, SceneObject


@dataclass(frozen=True)
class Done:
    """What an action did: `text` for the user, `events`, `n_actions` undoable sim steps, `ok`."""

    text: str
    events: tuple[Event, ...] = ()
    n_actions: int = 0
    ok: bool = True
    highlight: int | None = None
    summary: str = ""
    pointing: bool = False  # the sim keeps points on its undo stack; "undo" skips them


def name(obj: SceneObject) -> str:
    """'the small red block (3)': how replies name an object, with the id the map shows."""
    label = f" labelled '{obj.label}'" if obj.label else ""
    return f"the {obj.describe()}{label} ({obj.id})"


# The world's own restatement of the act ("cannot put 3 (red block) in 7 (green bowl): ..."): the reply has
# said what it tried, so only the reason after it is kept.
_RESTATED = re.compile(r"^(?:cannot|can't|could not)\s+(?:pick|put|place|stack|point)\b[^:]*:\s*(?=\S)")


def _failed(what: str, obj: SceneObject, result: ActionResult) -> Done:
    """`what` is the whole attempted act: 'pick up the red block (3)'."""
    why = _RESTATED.sub("", (result.message or result.reason or "the simulator gave no reason").rstrip("."))
    return Done(f"I couldn't {what}: {why}. Nothing changed.",
                (Failed(result.action, obj.id, result.reason or why),),
                ok=False, highlight=obj.id, summary=result.summary)


def pick(sim: Any, scene: Scene, obj_id: int, prefix: str = "") -> Done:
    obj = scene.by_id(obj_id)
    result = sim.pick(obj_id)
    if not result.ok:
        return _failed(f"pick up {name(obj)}", obj, result)
    return Done(f"{prefix}I picked up {name(obj)}.", (Picked(obj_id),), 1,
                highlight=obj_id, summary=result.summary)


def place_on(sim: Any, scene: Scene, obj_id: int, landmark_id: int) -> Done:
    obj, landmark = scene.by_id(obj_id), scene.by_id(landmark_id)
    result = sim.place_on(obj_id, landmark_id)
    into = "in" if landmark.kind == "bowl" else "on"
    if not result.ok:
        return _failed(f"put {name(obj)} {into} {name(landmark)}", obj, result)
    return Done(f"I put {name(obj)} {into} {name(landmark)}.",
                (Placed(obj_id, landmark_id, _pos(result)),), 1,
                highlight=obj_id, summary=result.summary)


def place_at(sim: Any, scene: Scene, obj_id: int, spots: list[tuple[float, float]], where: str) -> Done:
    """Put the object down at the first of `spots` the sim accepts (a failed try leaves the world as it was).

    `where` completes "I put the red block (3) ...": "down next to the blue mug (2)".
    """
    obj = scene.by_id(obj_id)
    if not spots:
        return Done(f"There's no free spot {where.removeprefix('down ')} that I can reach for {name(obj)}. "
                    "Try another place.", (Refused("no room"),), ok=False)
    result = None
    for xy in spots:
        result = sim.place(obj_id, (float(xy[0]), float(xy[1])))
        if result.ok or result.reason not in (TOO_CLOSE, TARGET_OCCUPIED):
            break
    if not result.ok:
        return _failed(f"put {name(obj)} {where}", obj, result)
    return Done(f"I put {name(obj)} {where}.",
                (Placed(obj_id, None, _pos(result)),), 1,
                highlight=obj_id, summary=result.summary)


def place_by(sim: Any, scene: Scene, obj_id: int, relation: str, landmark_id: int, user: str,
             frame: str | None, later: tuple[int, ...] = ()) -> Done:
    """Place the object `relation` ("left of", "next to", ...) the landmark, on a free spot (one that
    leaves room there for `later`, the objects the plan puts there next, where one does)."""
    obj, landmark = scene.by_id(obj_id), scene.by_id(landmark_id)
    spots = placement.beside_leaving_room(scene, obj, landmark, relation, user, frame,
                                          [scene.by_id(k) for k in later if k in scene.ids], placement.BESIDE_TRIES)
    words = {"next to": "next to", "left of": "to the left of", "right of": "to the right of",
             "in front of": "in front of", "behind": "behind"}.get(relation, relation)
    if frame == "robot" and relation in ("left of", "right of"):
        words = words.replace("the ", "your ")
    return place_at(sim, scene, obj_id, spots, f"down {words} {name(landmark)}")


def point(sim: Any, scene: Scene, obj_id: int, text: str | None = None) -> Done:
    obj = scene.by_id(obj_id)
    result = sim.point(obj_id)
    if not result.ok:
        return _failed(f"point at {name(obj)}", obj, result)
    return Done(text or f"That's {name(obj)}: I'm pointing at it.", (Pointed(obj_id),), 1,
                highlight=obj_id, summary=result.summary, pointing=True)


def _pos(result: ActionResult) -> tuple[float, ...] | None:
    pos = result.final_position or result.target
    return tuple(round(float(v), 4) for v in pos) if pos is not None else None


__all__ = ["Done", "name", "pick", "place_on", "place_at", "place_by", "point"]
