"""Words for an object, for the dialog's questions: its label if it carries one ("block 6"), else the attributes that set it apart, then where
it stands as the user sees it ("the red block on the left"), and its relation to another
object ("the red block next to the blue mug"). The inverse of grounding, by the same
conventions: directions in the user's frame, containers from the scene's structures.
"""

from __future__ import annotations

from grounders.labels import label_name
from grounders.lexicon import EXTREME_PHRASES, SIDE_WORDING
from world import space
from world.scene import Scene, SceneObject


def _words(o: SceneObject, size: bool, color: bool) -> str:
    kind = "teddy bear" if o.kind == "teddy" else o.kind
    return " ".join(w for w, on in ((o.size, size), (o.color, color), (kind, True)) if on)


def _side(o: SceneObject, pool: list[SceneObject], scene: Scene) -> str | None:
    """'on the left' (etc.) when o is clearly the extreme of `pool` that way, else None."""
    for phrase, word in EXTREME_PHRASES:
        mine = space.axis_value(o, word, scene.user)
        others = [space.axis_value(p, word, scene.user) for p in pool if p.id != o.id]
        if others and mine - max(others) >= space.EXTREME_SAY_ADCG:
            return phrase
    return None


def _on_top(o: SceneObject, scene: Scene) -> SceneObject | None:
    below = [p for p in scene.objects if p.id != o.id and space.on_top(o, p)]
    return max(below, key=lambda p: p.position[2]) if below else None


def _named(obj: SceneObject, scene: Scene) -> str | None:
    """'block 6' / 'the adidas block' when `obj` carries a label no other object carries."""
    if obj.label and sum(1 for p in scene.objects if p.label and p.label.lower() == obj.label.lower()) == 1:
        return label_name(obj)
    return None


def describe(obj: SceneObject, scene: Scene) -> str:
    """The shortest description that singles `obj` out: its label ('block 6', 'the adidas
    block') if it has one, else e.g. 'the red block on the left'."""
    named = _named(obj, scene)
    if named:
        return named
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
    depth, horiz = space.table_place(o, scene.user)
    if horiz and depth:
        return f"at the {depth} {horiz}"
    if horiz or depth:
        return f"on the {horiz}" if horiz else f"at the {depth}"
    return "in the middle"


def describe_relation(obj: SceneObject, other: SceneObject | None, scene: Scene) -> str:
    """'the red block next to the blue mug'; with no `other`, where it stands on the table."""
    base = _named(obj, scene) or f"the {_words(obj, False, True)}"
    if other is None:
        return f"{base} {_table_place(obj, scene)} of the table"
    ref = describe(other, scene)
    if space.distance(obj, other) < space.STACK_XY:
        return f"{base} {'on' if obj.position[2] > other.position[2] else 'under'} {ref}"
    relation = space.plain_relation(obj, other, scene.user)
    return f"{base} {SIDE_WORDING.get(relation, relation)} {ref}"

__all__ = ["describe", "describe_relation"]
