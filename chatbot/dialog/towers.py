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
    bare = re.fullmatch(r"(?:the|that|this|my)\s+(?:tower|stack|pile)", phrase.strip())
    if bare:
        built = [k for k in ctx.st.last_plan_objects if k in scene.ids and k not in exclude]
        for tower in towers:
            if built and tower[-1] in built:
                return tower[-1]
        if len(towers) == 1:
            return towers[0][-1]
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
        others = [t for t in towers if not used & set(t)]
        if len(others) == 1:
            return others[0][-1]
    route = ctx.router.route(phrase, scene)
    ids = [r for r in (route.grounding.referents if route else ()) if r in scene.ids and r not in exclude]
    if ids:
        return max(ids, key=lambda k: scene.by_id(k).position[2])
    return None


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
