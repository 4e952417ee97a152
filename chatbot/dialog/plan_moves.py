"""Turning a grounded plan's steps into moves (`Move`: an object and where it goes): stacks in size or
said order, rows laid round each other, swaps through a spot aside, put-backs in an order that frees
each spot before it is needed, "do the same" with the last command's destination."""

from __future__ import annotations

import math
import re
from typing import Any

from chatbot.dialog import actions, layouts, rows, tower_room
from chatbot.dialog.context import TurnContext
from chatbot.dialog.events import Refused
from chatbot.dialog.plan_slots import fill_kind, singular
from chatbot.dialog.plan_state import Move, PlanRun
from chatbot.dialog.reply import Reply
from chatbot.dialog.steps import Step
from chatbot.dialog.towers import tower_of
from grounders.router import words_of
from world import space
from world.frames import user_coords
from world.scene import SIZE_RANK


def _stack_top(scene, base: int, moving: set[int]) -> int:
    """The top of the stack `base` stands in, leaving out the objects about to move."""
    stack = [k for k in tower_of(scene, base) if k not in moving]
    above = stack[stack.index(base) + 1:] if base in stack else []
    return above[-1] if above and all(scene.by_id(k).kind == "block" for k in above) else base


def moves_of(ctx: TurnContext, run: PlanRun) -> list[Move] | Reply:
    scene, st = ctx.scene, ctx.st
    out: list[Move] = []
    tops: dict[Any, int] = {}  # a landmark (or ("built", step)) stacked on earlier in this plan -> its top now
    laid = scene  # the table as this plan's rows will leave it
    for i, step in enumerate(run.steps):
        f = run.found
        objs = f.get((i, "set")) or ([f[(i, "target")]] if (i, "target") in f else []) or \
            [f[(i, f"level{j}")] for j in range(len(step.order)) if (i, f"level{j}") in f]
        cmd = step.command
        if step.kind == "pick":
            out.extend(Move(o, ("hold",)) for o in objs)
        elif step.kind == "put_down":
            if ctx.held is not None or out:
                out.append(Move(out[-1].obj if out else ctx.held, ("down",)))
        elif step.kind == "give":
            out.extend(Move(o, ("give",)) for o in objs)
        elif step.kind == "put_back":
            out.extend(_back_in_turn(ctx, objs))
        elif step.kind == "swap":
            a, b = (objs[0], objs[1]) if step.plural else (f[(i, "target")], f[(i, "other")])
            out.extend([Move(a, ("aside", b)), Move(b, ("pose_of", a)), Move(a, ("pose_of", b))])
        elif step.kind == "stack":
            objs = [k for k in objs if k != f.get((i, "base"))]  # "stack the front row on the black block" (in it)
            order = sorted(objs, key=lambda k: (-SIZE_RANK.get(scene.by_id(k).size, 1), -scene.by_id(k).radius,
                                                scene.by_id(k).position[2]))
            if step.largest_on_top:
                order.reverse()
            if step.sweep:  # "from left to right": the first side's object at the bottom
                order = _swept(scene, objs, step.sweep)
            elif step.target is None and step.order:
                order = list(dict.fromkeys(objs))  # each level grounded on its own, bottom first
            elif step.order and len(step.order) <= len(objs):
                said = _said_order(ctx, objs, step)
                if said is None:
                    return ctx.reply("I couldn't tell which block you meant at each level of the tower. Nothing moved.",
                                     Refused("stack order"))
                order = said + [k for k in order if k not in said]
            base = order[0]
            if not out:  # the table as it stands: members the growing tower would box in go aside first
                on = f[(i, "base")] if (i, "base") in f else order[0]
                climbing = order if (i, "base") in f else order[1:]
                for k in tower_room.boxed_in(scene, on, climbing):
                    out.append(Move(k, ("clear", on, tuple(climbing[:climbing.index(k)]))))
            if (i, "base") in f:
                out.append(Move(order[0], ("on", f[(i, "base")])))
            for below, above in zip(order, order[1:]):
                out.append(Move(above, ("on", below)))
            tops[("built", i)] = order[-1]
            if not out:
                return ctx.reply(f"A tower needs two or more objects; I found only {actions.name(scene.by_id(base))}.",
                                 Refused("too few"))
        elif step.kind == "row" and step.region == "apart":
            tower = sorted(objs, key=lambda k: -scene.by_id(k).position[2])
            out.extend(Move(k, ("table_near", tower[-1])) for k in tower[:-1])
        elif step.kind == "row" and (i, "landmarks") in f:
            marks = [k for k in f[(i, "landmarks")] if k not in objs]
            out.extend(Move(k, ("xy", xy, None)) for k, xy in rows.beside(scene, objs, marks,
                                                                           step.command.relation or "behind"))
        elif step.kind == "row":
            spots = layouts.row_spots(laid, objs, step.region or "front")
            out.extend(Move(k, ("row", xy)) for k, xy in spots)
            # a later row of the same command is laid round this one, where its blocks will stand
            where = dict(spots)
            laid = laid.with_objects(tuple(o.moved((*where[o.id], o.height / 2)) if o.id in where else o
                                           for o in laid.objects))
        elif step.kind == "same":
            last = st.last_move
            if not last:
                if step.region == "there":
                    return ctx.reply("Where is 'there'? Say where, e.g. 'put it next to the mug'.",
                                     Refused("no destination"))
                return ctx.reply("Do the same as what? I haven't moved anything yet.", Refused("nothing to repeat"))
            how = last["how"]
            if how[0] == "hold" and step.region == "there":  # "put it over there" with no place said yet
                return ctx.reply("Where is 'there'? Say where, e.g. 'put it next to the mug'.", Refused("no destination"))
            if how[0] == "on" and len(how) == 2 and isinstance(how[1], int) and how[1] in scene.ids \
                    and scene.by_id(how[1]).kind == "block":
                # "put it on the tower" then "do the same with X": X goes on what now tops that stack
                below = tops.get(how[1], _stack_top(scene, how[1], set(objs)))
                for o in objs:
                    out.append(Move(o, ("on", below)))
                    below = o
                tops[how[1]] = below
                continue
            out.extend(Move(o, how) for o in objs)
        else:  # move
            dest = f.get((i, "destination"))
            if step.each_on:
                for o in objs:
                    below = _each_landmark(scene, o, objs, *step.each_on)
                    if below is None:
                        return ctx.reply(f"I can't find a {step.each_on[0]} {step.each_on[1]} "
                                         f"{actions.name(scene.by_id(o))}. Nothing moved.", Refused("nothing fits"))
                    out.append(Move(o, ("on", below)))
            elif cmd.relation in ("on", "in") and isinstance(dest, tuple) and dest[0] == "same colour":
                for o in objs:
                    obj = scene.by_id(o)
                    fits = [x for x in scene.objects if x.id != o and x.color == obj.color and
                            (not dest[1] or x.kind in words_of(singular(dest[1])))]
                    if len(fits) == 1:
                        out.append(Move(o, ("on", fits[0].id)))
                    elif len(fits) > 1:
                        return ctx.reply(f"I can't tell which {dest[1] or 'object'} is the same colour as "
                                         f"{actions.name(obj)}. Nothing moved.", Refused("nothing fits"))
                if not out:
                    return ctx.reply(f"No {dest[1] or 'object'} has the colour of any of them. Nothing moved.",
                                     Refused("nothing fits"))
            elif cmd.relation in ("on", "in") and isinstance(dest, tuple) and dest[0] == "group":
                out.extend(Move(o, ("group", dest[1])) for o in objs)
            elif cmd.relation == "end":
                row = f[(i, "row")]  # the row's ids, or ("stood", ids, spacing): what is left of the row at the start
                ids, spacing = (row[1], row[2]) if isinstance(row, tuple) and row[:1] == ("stood",) else (row, None)
                out.extend(Move(o, ("end", tuple(ids), step.region, spacing)) for o in objs)
            elif cmd.relation == "where":
                other = f[(i, "other")]
                start = ctx.st.start_positions.get(other) if step.rest else None
                out.extend(Move(o, ("xy", tuple(start[:2]), None) if start else ("pose_of", other)) for o in objs)
            elif cmd.relation in ("on", "in") and isinstance(dest, tuple) and dest[0] == "built":
                below = tops.get(dest)
                if below is None:
                    return ctx.reply("I can't tell which tower you mean. Nothing moved.", Refused("nothing fits"))
                for o in objs:
                    out.append(Move(o, ("on", below)))
                    below = o
                tops[dest] = below
            elif cmd.relation in ("on", "in"):
                container = scene.by_id(dest).kind == "bowl"
                below = tops.get(dest, dest)  # "the purple one and then the orange one on the other tower"
                for o in objs:
                    out.append(Move(o, ("on", below)))
                    below = dest if container else o
                if not container:
                    tops[dest] = below
            elif cmd.relation == "between":
                out.extend(Move(o, ("between", f[(i, "pair0")], f[(i, "pair1")])) for o in objs)
            elif cmd.relation == "next to" and isinstance(dest, tuple) and dest[0] == "group":
                out.extend(Move(o, ("group", dest[1])) for o in objs)  # "next to the green ones": touching them
            elif cmd.relation in ("left of", "right of", "in front of", "behind") and isinstance(dest, tuple) \
                    and dest[0] == "group":  # "behind the red ones": behind the one farthest that way
                side = {"left of": "left", "right of": "right", "in front of": "front", "behind": "back"}[cmd.relation]
                lead = max(dest[1], key=lambda k: space.axis_value(scene.by_id(k), side, scene.user))
                out.extend(Move(o, ("by", cmd.relation, lead)) for o in objs)
            elif cmd.relation in ("next to", "left of", "right of", "in front of", "behind"):
                out.extend(Move(o, ("by", cmd.relation, dest)) for o in objs)
            elif cmd.relation == "table":
                out.extend(Move(o, ("down",)) for o in objs)
            elif cmd.relation == "region":
                frame = "robot" if cmd.region_frame == "your" else "user" if cmd.region_frame == "my" else None
                out.extend(Move(o, ("region", cmd.region or "middle", frame)) for o in objs)
            else:
                return ctx.reply(f"Where should I put {actions.name(scene.by_id(objs[0]))}? Nothing moved.",
                                 Refused("no destination"))
    return out


def _swept(scene, objs: list[int], side: str) -> list[int]:
    """`objs` from the `side` the person names (left / right / front / back, as they see the table) across."""
    def along(k: int) -> float:
        leftness, nearness = user_coords(scene.by_id(k).position, scene.user)
        return {"left": -leftness, "right": leftness, "front": -nearness, "back": nearness}[side]
    return sorted(objs, key=along)


def _each_landmark(scene, obj_id: int, members: list[int], kind: str, relation: str) -> int | None:
    """The nearest `kind` (not one of the members moving) that stands `relation` the member, as the person sees it."""
    obj = scene.by_id(obj_id)
    fits = [o for o in scene.objects if o.id not in members and (kind in ("one", "thing", "object") or o.kind == kind)
            and space.relation_holds(relation, o, obj, scene.user)]
    return min(fits, key=lambda o: space.distance(o, obj)).id if fits else None


def _back_in_turn(ctx: TurnContext, objs: list[int]) -> list[Move]:
    """Put-back moves in an order that frees each spot before it is needed: an object whose old spot
    another of them now holds goes after that one; two that took each other's spots (a swap) need
    one of them aside first."""
    scene, origins = ctx.scene, ctx.st.origins
    left, out = [k for k in objs if k in scene.ids], []

    def blocker(k: int) -> int | None:
        if k not in origins:
            return None
        spot = origins[k][0][:2]
        return next((b for b in left if b != k and math.dist(scene.by_id(b).position[:2], spot) <
                     scene.by_id(b).radius + scene.by_id(k).radius), None)

    while left:
        free = next((k for k in left if blocker(k) is None), None)
        if free is None:  # a cycle: the first one waits aside until its spot is free
            k = left[0]
            out.append(Move(k, ("aside_back", blocker(k))))
            left.remove(k)
            left.append(k)
            free = next((j for j in left if j != k and blocker(j) in (None, k)), None)
            if free is None:
                break
        out.append(Move(free, ("back",)))
        left.remove(free)
    seen = {m.obj for m in out if m.how[0] == "back"}
    return out + [Move(k, ("back",)) for k in objs if k not in seen and k in scene.ids]


def _said_order(ctx: TurnContext, objs: list[int], step: Step) -> list[int] | None:
    """The stack's members in the order the words named them ("the one nearest me", "the middle one", ...)."""
    scene = ctx.scene
    kind = scene.by_id(objs[0]).kind
    left, out = list(objs), []
    for phrase in step.order:
        words = re.sub(r"\bone\b", f"{kind}", fill_kind(phrase))
        route = ctx.router.route(words, scene)
        probs = dict(route.grounding.probabilities) if route is not None else {}
        for r in (route.grounding.referents if route is not None else ()):
            probs[r] = probs.get(r, 0.0) + 1.0
        best = max(left, key=lambda k: (probs.get(k, 0.0), -k)) if left else None
        if best is None or probs.get(best, 0.0) <= 0.0:
            return None
        out.append(best)
        left.remove(best)
    return out


__all__ = ["moves_of"]
