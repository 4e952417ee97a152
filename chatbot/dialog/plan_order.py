"""The order in which a plan's put-backs run: "put both of them back" names a set, not a sequence,
so an object whose grasp a fellow put-back blocks (a can boxed in by the bottle set down beside
it) goes after that one. Pure geometry over the scene (world/grasp.py's planner, as the sim's own
refusal uses it); every move stays a real pick and place the sim verifies."""

from __future__ import annotations

from chatbot.dialog.plan_state import Move
from world.grasp import NoGrasp, plan_grasp
from world.scene import Scene


def _blockers(scene: Scene, obj_id: int) -> set[int]:
    """The objects that leave the hand no room to grasp `obj_id` where it stands now."""
    obj = scene.by_id(obj_id)
    others = [(o, o.position) for o in scene.objects if o.id != obj_id]
    plan = plan_grasp(obj, obj.position, obj.yaw, others)
    return set(plan.by) if isinstance(plan, NoGrasp) and plan.why == "blocked" else set()


def blockers_first(scene: Scene, moves: list[Move]) -> list[Move]:
    """`moves` with a run of put-backs ("back") reordered so that a put-back whose grasp another
    put-back of the run blocks comes after it; everything else keeps its order."""
    backs = [m for m in moves if m.how[0] == "back"]
    if len(backs) < 2 or len({m.obj for m in backs}) != len(backs) or any(m.how[0] != "back" for m in moves):
        return moves
    ids = {m.obj for m in backs}
    waits = {m.obj: _blockers(scene, m.obj) & ids for m in backs}
    if not any(waits.values()):
        return moves
    ordered: list[Move] = []
    left = list(backs)
    while left:  # the first whose blockers have all gone; a cycle keeps the said order
        ready = next((m for m in left if not waits[m.obj] - {o.obj for o in ordered}), left[0])
        ordered.append(ready)
        left.remove(ready)
    return ordered


__all__ = ["blockers_first"]
