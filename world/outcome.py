"""What one arm operation did, or why not: `ActionResult` (the record crossing world -> chatbot),
the failure `Reason`s, `fail()` that builds every failed result, and `name()` that words an object."""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import StrEnum

from world.scene import SceneObject


class Reason(StrEnum):
    """Why an operation failed; the values are stable strings other code (and transcripts) match on."""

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


# Module-level names for the reasons, as callers imported them before the enum existed.
OUT_OF_REACH = Reason.OUT_OF_REACH
TARGET_OCCUPIED = Reason.TARGET_OCCUPIED
TOO_CLOSE = Reason.TOO_CLOSE
GRASP_SLIPPED = Reason.GRASP_SLIPPED
NOT_GRASPABLE = Reason.NOT_GRASPABLE
NOT_HELD = Reason.NOT_HELD
HAND_FULL = Reason.HAND_FULL
NO_SUCH_OBJECT = Reason.NO_SUCH_OBJECT
OFF_TABLE = Reason.OFF_TABLE
NOTHING_TO_UNDO = Reason.NOTHING_TO_UNDO
NOT_STACKABLE = Reason.NOT_STACKABLE
BAD_TARGET = Reason.BAD_TARGET


@dataclass(frozen=True)
class ActionResult:
    """Outcome of pick / place / place_on / point / home / undo.

    `ok` False means the world was left as it was before the call (or as consistent as
    physics allows, said in `message`); `reason` is a `Reason` value as a plain string (so
    it serializes as the string) and `message` is a sentence for the user ("cannot reach
    object 4 at 0.82, 0.10: out of reach").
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


def fail(action: str, object_id, reason: Reason | str, message: str, **details) -> ActionResult:
    """The failed ActionResult of `action` on `object_id` (None unless an int) for `reason`.

    Args:
        action: "pick", "place", "place_on", "point", "home" or "undo".
        object_id: the object the action was about; anything but an int is recorded as None.
        reason: a Reason, or its string value.
        message: the sentence for the user.
        details: further ActionResult fields (target, final_position, error_m, moved).

    Raises:
        ValueError: `reason` is not one of the Reason values.
    """
    return ActionResult(ok=False, action=action, object_id=object_id if isinstance(object_id, int) else None,
                        reason=Reason(reason).value, message=message, **details)


def name(obj: SceneObject) -> str:
    """'3 (red block)': how results name an object."""
    return f"{obj.id} ({obj.color} {obj.kind})"


__all__ = ["ActionResult", "Reason", "fail", "name", "OUT_OF_REACH", "TARGET_OCCUPIED", "TOO_CLOSE",
           "GRASP_SLIPPED", "NOT_GRASPABLE", "NOT_HELD", "HAND_FULL", "NO_SUCH_OBJECT", "OFF_TABLE",
           "NOTHING_TO_UNDO", "NOT_STACKABLE", "BAD_TARGET"]
