"""The order in which a set's moves run: "put both of them back" names a set, not a sequence,
so an object whose grasp a fellow put-back blocks (a can boxed in by the bottle set down beside
it) goes after that one; "put both mugs next to the teddy" likewise, so the larger goes first
where the one spot it fits is one the smaller would take, and the smaller fits elsewhere. Pure geometry over the scene (world/grasp.py's planner, as the sim's own
refusal uses it); every move stays a real pick and place the sim verifies."""

from __future__ import annotations

from chatbot.dialog import placement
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


def _all_fit(scene: Scene, objs: list[int], relation: str, landmark: int, frame: str | None) -> bool:
    """Whether `objs`, set down in this order `relation` the landmark, each find a spot there."""
    table = scene
    for n, k in enumerate(objs):
        rest = set(objs[n + 1:])
        here = table.with_objects(tuple(o for o in table.objects if o.id not in rest))
        spots = placement.beside_leaving_room(here, here.by_id(k), here.by_id(landmark), relation, scene.user, frame,
                                              [scene.by_id(j) for j in objs[n + 1:]])
        if not spots:
            return False
        x, y = spots[0]
        table = table.with_objects(tuple(o.moved((x, y, o.position[2])) if o.id == k else o for o in table.objects))
    return True


def room_first(scene: Scene, moves: list[Move], frame: str | None) -> list[Move]:
    """`moves`, where they all put a set "by" one landmark and the said order leaves a later object no
    spot there, larger footprints first when that order fits them all; else as said."""
    if len(moves) < 2 or len({m.how for m in moves}) != 1 or moves[0].how[0] != "by":
        return moves
    _, relation, landmark = moves[0].how
    objs = [m.obj for m in moves]
    if len(set(objs)) != len(objs) or landmark in objs or _all_fit(scene, objs, relation, landmark, frame):
        return moves
    wide = sorted(objs, key=lambda k: -scene.by_id(k).radius)
    return [Move(k, moves[0].how) for k in wide] if _all_fit(scene, wide, relation, landmark, frame) else moves


__all__ = ["blockers_first", "room_first"]
