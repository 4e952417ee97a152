"""Towers as the words name them: "the tower", "the green stack", "the tallest pile" -> its top block,
and the stack an object stands in (bottom first)."""

from __future__ import annotations

import math
import re

from chatbot.clarify.claims import read_claims
from chatbot.dialog.context import TurnContext
from world import space
from world.scene import Scene


def tower_of(scene: Scene, obj_id: int) -> list[int]:
    """The stack `obj_id` stands in, bottom first."""
    obj = scene.by_id(obj_id)
    members = [o for o in scene.objects if math.dist(o.position[:2], obj.position[:2]) < space.ON_XY_MAX]
    return [o.id for o in sorted(members, key=lambda o: o.position[2])]


def structure_top(ctx: TurnContext, phrase: str, exclude: set[int]) -> int | None:
    """"the tower", "that stack", "the green tower": the top block of the structure the words name."""
    scene = ctx.scene
    towers = towers_on(scene, exclude)
    if not towers:
        return None
    bare = re.fullmatch(r"(?:the|that|this|my)\s+(?:(?:new|newly\s+buil[dt]|latest|last)\s+)?(?:tower|stack|pile)", phrase.strip())
    if bare:
        built = [k for k in ctx.st.last_plan_objects if k in scene.ids and k not in exclude]
        for tower in towers:
            if built and tower[-1] in built:
                return tower[-1]
        if len(towers) == 1:
            return towers[0][-1]
    side = _SIDE.match(phrase.strip().lower())
    if side:  # "the left tower", "the tower at the back": the one farthest that way, with what is left of one taken down
        said = (side.group(1) or side.group(2)).split()[0]
        got = _side_tower(scene, towers + _former_bases(ctx, towers, exclude), _SIDE_NAMES.get(said, said))
        if got is not None:
            return got[-1]
    if re.search(r"\b(?:tallest|highest|biggest|largest|tall|taller|high|higher)\b", phrase):
        return max(towers, key=lambda t: (len(t), scene.by_id(t[-1]).position[2]))[-1]
    if re.search(r"\b(?:shortest|smallest|lowest)\b", phrase):
        return min(towers, key=lambda t: (len(t), scene.by_id(t[-1]).position[2]))[-1]
    colours = read_claims(phrase).head.colors
    if colours:
        fits = [t for t in towers if all(scene.by_id(k).color in colours for k in t)] or \
            [t for t in towers if any(scene.by_id(k).color in colours for k in t)]
        if len(fits) == 1:
            return fits[0][-1]
    kinds = read_claims(phrase).head.kinds  # "the lego stack", "the cup tower"
    if kinds:
        fits = [t for t in towers if all(scene.by_id(k).kind in kinds for k in t)]
        if len(fits) == 1:
            return fits[0][-1]
    if re.search(r"\bother\b", phrase):
        used = set(ctx.st.last_plan_objects) | {ctx.st.last_referent}
        # "take the blue block from the left tower and put it on the other tower": not the one it comes from
        used |= {k for e in exclude if e in scene.ids for k in tower_of(scene, e)}
        others = [t for t in towers if not used & set(t)]
        if len(others) == 1:
            return others[0][-1]
    route = ctx.router.route(phrase, scene)
    ids = [r for r in (route.grounding.referents if route else ()) if r in scene.ids and r not in exclude]
    if ids:
        return max(ids, key=lambda k: scene.by_id(k).position[2])
    return None


_SIDE = re.compile(r"^(?:the|that|this)\s+(?:(left|right|front|back|near|far|nearest|farthest|furthest)(?:most)?\s+(?:\w+\s+)?"
                   r"(?:tower|stack|pile)|(?:\w+\s+)?(?:tower|stack|pile)\s+(?:on|at|in|to)\s+(?:the\s+|your\s+|my\s+)?"
                   r"(left|right|front|back|far\s+side|near\s+side)(?:\s+(?:side|end))?)$")
_SIDE_NAMES = {"near": "front", "nearest": "front", "far": "back", "farthest": "back", "furthest": "back",
               "leftmost": "left", "rightmost": "right"}
SIDE_TOWER_LEAD = 0.03  # metres: the tower named by its side must lead the next one that way by this much


def _side_tower(scene: Scene, towers: list[list[int]], side: str) -> list[int] | None:
    """The tower farthest toward `side` (the user's left, right, front or back), if it plainly leads."""
    if len(towers) < 2:
        return None
    ranked = sorted(towers, key=lambda t: -space.axis_value(scene.by_id(t[0]), side, scene.user))
    lead = space.axis_value(scene.by_id(ranked[0][0]), side, scene.user) - \
        space.axis_value(scene.by_id(ranked[1][0]), side, scene.user)
    return ranked[0] if lead >= SIDE_TOWER_LEAD else None


def _former_bases(ctx: TurnContext, towers: list[list[int]], exclude: set[int]) -> list[list[int]]:
    """What is left of towers this dialog took down to one block: a block on the table that something
    taken off it stood on ("how many are left in the left tower?" when one block remains)."""
    scene, standing = ctx.scene, {k for t in towers for k in t}
    bases = {support for _, support in ctx.st.origins.values() if support is not None}
    return [[k] for k in sorted(bases) if k in scene.ids and k not in standing and k not in exclude
            and on_table(scene.by_id(k)) and len(tower_of(scene, k)) == 1]


def towers_on(scene: Scene, exclude: set[int]) -> list[list[int]]:
    """Every stack of two or more objects on the table, bottom first (not counting `exclude`)."""
    seen, out = set(), []
    for o in sorted(scene.objects, key=lambda o: o.position[2]):
        if o.id in seen or o.id in exclude or not on_table(o):
            continue
        tower = [k for k in tower_of(scene, o.id) if k not in exclude]
        seen.update(tower)
        if len(tower) > 1:
            out.append(tower)
    return out


def on_table(obj) -> bool:
    return obj.position[2] - obj.height / 2 < 0.01



__all__ = ["on_table", "structure_top", "tower_of", "towers_on"]
