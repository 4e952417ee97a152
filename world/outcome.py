"""`ActionResult`: what one arm operation did, or why it did not (the record crossing world -> chatbot)."""

from __future__ import annotations

from dataclasses import dataclass, field

# Failure reasons, stable strings other code may match on.
OUT_OF_REACH = "out of reach"
TARGET_OCCUPIED = "target occupied"
TOO_CLOSE = "too close to another object"
GRASP_SLIPPED = "grasp slipped"
NOT_GRASPABLE = "object not graspable"
NOT_HELD = "not holding that object"
HAND_FULL = "already holding an object"
NO_SUCH_OBJECT = "no such object"
OFF_TABLE = "off the table"
NOTHING_TO_UNDO = "nothing to undo"
NOT_STACKABLE = "cannot stack on that object"  # its top is not flat (ball, duck, teddy, bottle) or too small
BAD_TARGET = "bad target"  # a place position that is not (x, y) or (x, y, z) numbers, or onto itself


@dataclass(frozen=True)
class ActionResult:
    """Outcome of pick / place / place_on / point / home / undo.

    `ok` False means the world was left as it was before the call (or as consistent as
    physics allows, said in `message`); `reason` is one of the constants above and
    `message` is a sentence for the user ("cannot reach object 4 at 0.82, 0.10: out of reach").
    """

    ok: bool
    action: str
    object_id: int | None = None
    reason: str | None = None
    message: str = ""
    target: tuple[float, float, float] | None = None  # where a place aimed
    final_position: tuple[float, float, float] | None = None  # where the object ended up
    error_m: float | None = None  # place error: distance from target (metres)
    moved: dict[int, float] = field(default_factory=dict)  # other objects' displacement (metres)
    summary: str = ""  # one line for the map: "picked 3 (red block) from 0.55, 0.10"


__all__ = ["ActionResult", "OUT_OF_REACH", "TARGET_OCCUPIED", "TOO_CLOSE", "GRASP_SLIPPED", "NOT_GRASPABLE",
           "NOT_HELD", "HAND_FULL", "NO_SUCH_OBJECT", "OFF_TABLE", "NOTHING_TO_UNDO", "NOT_STACKABLE", "BAD_TARGET"]
