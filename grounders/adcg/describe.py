"""Words for an object, for the dialog's questions: the attributes that set it apart, then where
it stands as the user sees it ("the red block on the left"), and its relation to another
object ("the red block next to the blue mug"). The inverse of grounding, by the same
conventions: directions in the user's frame, containers from the scene's structures.
"""

from __future__ import annotations

import math

from world.frames import frame_coords
from world.scene import Scene, SceneObject

RELATION_WORDS = {"left": "to the left of", "right": "to the right of", "front": "in front of", "back": "behind"}


def _words(o: SceneObject, size: bool, color: bool) -> str:
    kind = "teddy bear" if o.kind == "teddy" else o.kind
    return " ".join(w for w, on in ((o.size, size), (o.color, color), (kind, True)) if on)


def _coords(o: SceneObject, scene: Scene) -> tuple[float, float]:
    return frame_coords(o.position, "user", scene.user)


def _side(o: SceneObject, pool: list[SceneObject], scene: Scene) -> str | None:
    """'on the left' (etc.) when o is clearly the extreme of `pool` that way, else None."""
    tests = (("on the left", 0, 1), ("on the right", 0, -1), ("at the front", 1, 1), ("at the back", 1, -1))
    for phrase, axis, sign in tests:
        mine = sign * _coords(o, scene)[axis]
        others = [sign * _coords(p, scene)[axis] for p in pool if p.id != o.id]
        if others and mine - max(others) >= 0.03:
            return phrase
    return None


def _on_top(o: SceneObject, scene: Scene) -> SceneObject | None:
    below = [p for p in scene.objects if p.id != o.id and math.dist(p.position[:2], o.position[:2]) < 0.015
             and p.position[2] < o.position[2]]
    return max(below, key=lambda p: p.position[2]) if below else None


def describe(obj: SceneObject, scene: Scene) -> str:
    """The shortest description that singles `obj` out, e.g. 'the red block on the left'."""
    for size, color in ((False, False), (False, True), (True, True)):
        same = [p for p in scene.objects if _words(p, size, color) == _words(obj, size, color)]
        if len(same) == 1:
            return f"the {_words(obj, size, color)}"
    same = [p for p in scene.objects if p.kind == obj.kind and p.color == obj.color]
    base = f"the {_words(obj, False, True)}"
    side = _side(obj, same, scene)
    if side:
        return f"{base} {side}"
    below = _on_top(obj, scene)
    if below is not None:
        return f"{base} on the {_words(below, False, True)}"
    return f"{base} {_table_place(obj, scene)}"


def _table_place(o: SceneObject, scene: Scene) -> str:
    left, near = _coords(o, scene)
    cx, cy = 0.525, 0.0
    c_left, c_near = frame_coords((cx, cy, 0.0), "user", scene.user)
    horiz = "left" if left > c_left + 0.05 else "right" if left < c_left - 0.05 else ""
    depth = "front" if near > c_near + 0.05 else "back" if near < c_near - 0.05 else ""
    if horiz and depth:
        return f"at the {depth} {horiz}"
    if horiz or depth:
        return f"on the {horiz}" if horiz else f"at the {depth}"
    return "in the middle"


def describe_relation(obj: SceneObject, other: SceneObject | None, scene: Scene) -> str:
    """'the red block next to the blue mug'; with no `other`, where it stands on the table."""
    base = f"the {_words(obj, False, True)}"
    if other is None:
        return f"{base} {_table_place(obj, scene)} of the table"
    ref = describe(other, scene)
    if math.dist(obj.position[:2], other.position[:2]) < 0.015:
        return f"{base} {'on' if obj.position[2] > other.position[2] else 'under'} {ref}"
    (lo, no), (lr, nr) = _coords(obj, scene), _coords(other, scene)
    dl, dn = lo - lr, no - nr
    if math.hypot(dl, dn) < 0.12:
        return f"{base} next to {ref}"
    if abs(dl) >= abs(dn):
        return f"{base} {RELATION_WORDS['left' if dl > 0 else 'right']} {ref}"
    return f"{base} {RELATION_WORDS['front' if dn > 0 else 'back']} {ref}"


__all__ = ["describe", "describe_relation"]
