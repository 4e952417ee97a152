"""Carrying out one move of a plan on the sim: pick the object (unless held) and place it where the
move says (on, by, between, in a region, handed over, back where it was, at a row's end, with a group),
each a real pick and place the sim verifies; a failed place takes its pick back."""

from __future__ import annotations

import math
from typing import Any

from chatbot.dialog import actions, handover, layouts, placement, tower_room
from chatbot.dialog.context import TurnContext
from chatbot.dialog.events import Placed, Refused, Undone
from chatbot.dialog.plan_state import Move, note_origin, origin_of
from world import room, space
from world.checks import standing_on as resting_ids
from world.scene import MIN_GAP, Scene

GROUP_TOUCH = 0.03  # metres of air at most between a spot "in the group" and its nearest member


def do_move(ctx: TurnContext, move: Move, first: bool = True, later: tuple[int, ...] = ()) -> tuple[int, str] | str:
    """Pick `move.obj` (unless held) and place it; (sim steps, sentence) or the failure's sentence
    (with the world as it was before this move). `first`: the plan has not moved it yet, so where
    it stands now is where "put it back" returns it (a swap's stop aside is no place to go back to).
    `later`: the objects the plan's next moves put where this one goes ("by" a landmark)."""
    sim, st = ctx.sim, ctx.st
    scene = ctx.scene
    obj = scene.by_id(move.obj)
    kind = move.how[0]
    picked = 0
    saved = dict(st.origins)  # a move that fails leaves no trace in "where it was"
    if ctx.held != move.obj:
        if kind not in ("back", "aside_back") and first:
            note_origin(st, move.obj, origin_of(scene, move.obj))
        got = actions.pick(sim, scene, move.obj)
        ctx.changed()
        if not got.ok:
            st.origins = saved
            return got.text.replace(" Nothing changed.", "")
        ctx.events.extend(got.events)
        st.picked_from[move.obj] = obj.position
        picked, scene = 1, ctx.scene
    if kind == "hold":
        st.last_pick_turn = st.turn + 1
        return picked, f"I picked up {actions.name(obj)}."
    done = _place(ctx, scene, move, later)
    ctx.changed()
    if not done.ok:
        if picked:
            sim.undo()
            ctx.changed()
            ctx.events.append(Undone(1))
            st.origins = saved
        return done.text.replace(" Nothing changed.", "")
    ctx.events.extend(done.events)
    return picked + done.n_actions, done.text


def _place(ctx: TurnContext, scene: Scene, move: Move, later: tuple[int, ...] = ()) -> actions.Done:
    sim, obj_id, how = ctx.sim, move.obj, move.how
    obj = scene.by_id(obj_id)
    kind = how[0]
    if kind == "on":
        return actions.place_on(sim, scene, obj_id, how[1])
    if kind == "by":
        return actions.place_by(sim, scene, obj_id, how[1], how[2], scene.user, ctx.frame, later)
    if kind == "between":
        a, b = scene.by_id(how[1]), scene.by_id(how[2])
        return actions.place_at(sim, scene, obj_id, placement.between(scene, obj, a, b),
                                f"down between {actions.name(a)} and {actions.name(b)}")
    if kind == "region":
        frame = how[2] if how[2] is not None else ctx.frame
        where = "down in the middle" if how[1] in ("middle", "centre", "center") else f"down on the {how[1]}"
        return actions.place_at(sim, scene, obj_id, placement.region(scene, obj, how[1], scene.user, frame), where)
    if kind == "give":  # the person's edge of the reach, then anywhere in the front region
        spots = handover.spots(scene, obj, scene.user)
        spots += [xy for xy in placement.region(scene, obj, "front", scene.user, None) if xy not in spots]
        return actions.place_at(sim, scene, obj_id, spots, "down in front of you, within your reach")
    if kind == "down":
        origin = ctx.st.picked_from.get(obj_id, obj.position)
        return actions.place_at(sim, scene, obj_id, placement.near(scene, obj, origin[:2]), "down")
    if kind == "table_near":  # beside the tower it came from
        base = scene.by_id(how[1])
        spots = placement.beside(scene, obj, base, "next to", scene.user, None) or \
            placement.near(scene, obj, base.position[:2], max_radius=0.3)
        return actions.place_at(sim, scene, obj_id, spots, "down on the table")
    if kind == "xy":
        spots = [how[1]] + placement.near(scene, obj, how[1], max_radius=0.1)
        return actions.place_at(sim, scene, obj_id, spots, "down in the row")
    if kind == "row":  # a spot layouts.row_spots checked ahead; only a hair off it keeps the line
        spots = [how[1]] + placement.near(scene, obj, how[1], max_radius=space.RING_STEP)
        return actions.place_at(sim, scene, obj_id, spots, "down in the row")
    if kind == "back":
        origin = ctx.st.origins.get(obj_id)
        if origin is None:
            return actions.Done(f"I don't know where {actions.name(obj)} was before; it hasn't moved since the start.",
                                (Refused("no origin"),), ok=False)
        return _to_pose(sim, scene, obj_id, origin, "back where it was")
    if kind == "aside_back":  # not back onto the spot it just left: another one goes back there
        other = scene.by_id(how[1])
        vacated = ctx.st.picked_from.get(obj_id, obj.position)[:2]
        ring = space.spots_near(scene, obj, other.position[:2], 4 * placement.MAX_TRIES, max_radius=0.3,
                                fits=room.fits_tiers(scene, obj))  # the nearest few are all too close: look wider
        spots = [s for s in ring if math.dist(s, vacated) > 0.08 and math.dist(s, other.position[:2]) > 0.08]
        return actions.place_at(sim, scene, obj_id, spots[:placement.MAX_TRIES], "aside for a moment")
    if kind == "aside":  # a swap's first object waits where both places stay usable (chatbot/dialog/layouts.py)
        other = scene.by_id(how[1])
        spots = layouts.park_spots(scene.with_objects(tuple(o.moved(ctx.st.origins[obj_id][0]) if o.id == obj_id else o
                                                            for o in scene.objects)), obj_id, other.id,
                                   placement.MAX_TRIES) or \
            [s for s in placement.near(scene, obj, other.position[:2], max_radius=0.3)
             if math.dist(s, other.position[:2]) > 0.08 and math.dist(s, ctx.st.origins[obj_id][0][:2]) > 0.06]
        return actions.place_at(sim, scene, obj_id, list(dict.fromkeys(spots)), "aside for a moment")
    if kind == "clear":  # out of the way of the tower about to grow beside it (chatbot/dialog/tower_room.py)
        return actions.place_at(sim, scene, obj_id, tower_room.clear_spots(scene, obj_id, how[1], list(how[2]),
                                                                            placement.MAX_TRIES),
                                "aside first, out of the growing tower's way")
    if kind == "group":  # a free spot touching the group
        members = [scene.by_id(k) for k in how[1] if k in scene.ids and k != obj_id]
        cx = sum(m.position[0] for m in members) / len(members)
        cy = sum(m.position[1] for m in members) / len(members)
        ring = space.spots_near(scene, obj, (cx, cy), 60, max_radius=0.25)
        touching = [xy for xy in ring if min(math.dist(xy, m.position[:2]) - m.radius for m in members)
                    < obj.radius + space.CLEARANCE + GROUP_TOUCH]
        return actions.place_at(sim, scene, obj_id, touching[:placement.MAX_TRIES], "down with the group")
    if kind == "end":
        return actions.place_at(sim, scene, obj_id, _row_end(scene, obj, how[1], how[2], how[3]), "down at the end of the row")
    if kind == "pose_of":
        origin = ctx.st.origins.get(how[1]) or (ctx.st.start_positions.get(how[1]), None)
        if origin[0] is None:
            return actions.Done(f"I don't know where {actions.name(scene.by_id(how[1]))} was.", (Refused("no origin"),),
                                ok=False)
        return _to_pose(sim, scene, obj_id, origin, f"where {actions.name(scene.by_id(how[1]))} was")
    raise ValueError(f"unknown move {how!r}")


def _row_end(scene: Scene, obj, row: tuple[int, ...], side: str | None,
             spacing: float | None = None) -> list[tuple[float, float]]:
    """The spot that extends a row by one, in its own spacing (`spacing` when given: the row's before
    some of it left), at the end the words name (the user's left / right / near / far), else at
    whichever end has room."""
    members = [scene.by_id(k) for k in row if k in scene.ids and k != obj.id]
    (ax, ay), (bx, by) = members[0].position[:2], members[-1].position[:2]
    dx, dy = bx - ax, by - ay
    length = math.hypot(dx, dy) or 1.0
    ux, uy = dx / length, dy / length
    along = sorted(members, key=lambda m: m.position[0] * ux + m.position[1] * uy)
    gaps = [math.dist(a.position[:2], b.position[:2]) for a, b in zip(along, along[1:])]
    step = spacing or (sorted(gaps)[len(gaps) // 2] if gaps else 0.08)
    ends = [(along[-1], (ux, uy)), (along[0], (-ux, -uy))]
    if side in ("left", "right", "near", "far", "front", "back"):
        direction = {"near": "front", "far": "back"}.get(side, side)
        ends.sort(key=lambda e: -space.axis_value(e[0], direction, scene.user))
    spots = []
    for end, (vx, vy) in ends:
        xy = (end.position[0] + vx * step, end.position[1] + vy * step)
        spots.extend([xy] + [s for s in placement.near(scene, obj, xy, max_radius=0.03) if s != xy])
        if side:
            break
    return spots[:placement.MAX_TRIES]


def _to_pose(sim: Any, scene: Scene, obj_id: int, origin: tuple, words: str) -> actions.Done:
    """Back onto what it stood on (a tower position), or onto the table at its old spot."""
    xyz, support = origin
    if support is not None and support in scene.ids:
        top = [k for k in resting_ids(scene, support) if k != obj_id]
        if not top:
            done = actions.place_on(sim, scene, obj_id, support)
            if done.ok:
                return actions.Done(done.text.replace(" on ", f" {words}, on ", 1), done.events, done.n_actions,
                                    True, done.highlight, done.summary)
            return done
    obj = scene.by_id(obj_id)
    spots = placement.near(scene, obj, xyz[:2], exact_first=True)
    nudged = space.nudged_clear(scene, obj, tuple(xyz[:2]), MIN_GAP + 0.001)  # a hand-set spot closer than the arm sets
    if nudged is not None and nudged not in spots:
        spots.insert(1, nudged)
    done = actions.place_at(sim, scene, obj_id, spots, words)
    pos = next((e.position for e in done.events if isinstance(e, Placed)), None) if done.ok else None
    if pos and math.dist(pos[:2], xyz[:2]) > space.MOVED_TOLERANCE:
        done = actions.Done(done.text.replace(words, f"down near {words.removeprefix('back ')} (that spot is taken)"),
                            done.events, done.n_actions, True, done.highlight, done.summary)
    return done


__all__ = ["GROUP_TOUCH", "do_move"]
