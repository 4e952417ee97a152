"""From units to a scene: pack them (loosening the clearance when they do not fit), then move
lone objects until the gripper can take every object that is free on top.

Every try draws from a `random.Random` seeded by the generator's name, seed, count, user,
level and attempt, so a scene repeats exactly.
"""

from __future__ import annotations

import math
import random

from world.generators.pickable import REACH_OF_HAND, blocked_by
from world.generators.placer import Placer
from world.generators.units import PackingError, Unit, assemble, place_units, shuffled_ids
from world.scene import Scene, SceneError

PACKING_ATTEMPTS = 3  # tries at one clearance before loosening it
ATTEMPTS = 6  # tries at a clearance that fits, looking for a layout where every free object is takeable
REPAIR_MOVES = 12  # moves of lone objects per layout
TIGHT_LEVEL = 2  # from this level on: tight packing, and no search for a takeable layout

Placed = list[tuple[Unit, float, float]]


def generate_with_retries(label: str, seed: int, user: str, n_objects: int, make_units, gaps) -> Scene:
    """Build units and pack them, loosening the clearance after a few failed tries.

    Of the layouts that fit at a clearance, up to ATTEMPTS are tried (each repaired, see
    `repair`) and the first where the gripper can take every free object wins; failing that,
    the one with the fewest boxed in. Crowded scenes (from TIGHT_LEVEL on) take the first fit.

    Args:
        label: the generator's name; with `seed` it seeds every try, so results repeat exactly.
        make_units: `(rng, level) -> list[Unit]`; `level` counts the loosenings so far, and a
            generator may pick smaller objects as it grows.
        gaps: clearances between units to try, loosest layout last (metres).

    Raises:
        SceneError: nothing fitted even with the last clearance.
    """
    name = f"{label}-s{seed}-n{n_objects}"
    for level, gap in enumerate(gaps):
        best: tuple[int, Scene] | None = None
        for attempt in range(ATTEMPTS):
            if attempt >= PACKING_ATTEMPTS and best is None:
                break  # nothing fits at this clearance: loosen it
            rng = random.Random(f"{label}:{seed}:{n_objects}:{user}:{level}:{attempt}")
            units = make_units(rng, level)
            try:
                placed = place_units(units, rng, gap, tight=level >= TIGHT_LEVEL)
            except PackingError:
                continue
            ids = shuffled_ids(n_objects, rng)
            if level >= TIGHT_LEVEL:
                return assemble(placed, ids, user, name)
            scene, n_blocked = repair(placed, ids, gap, rng, user, name)
            if best is None or n_blocked < best[0]:
                best = (n_blocked, scene)
            if n_blocked == 0:
                break
        if best is not None:
            return best[1]
    raise SceneError(f"generator {label!r}: could not fit {n_objects} objects inside the arm's reach "
                     f"(seed {seed}); try fewer objects")


def repair(placed: Placed, ids: list[int], gap: float, rng: random.Random, user: str,
           name: str) -> tuple[Scene, int]:
    """Move lone objects that are boxed in, or that box another in, to free spots; keep a move
    only when fewer objects are left boxed in. Structures stay where they are.

    Returns:
        The scene and how many objects free on top still have no clear grasp.
    """
    scene = assemble(placed, ids, user, name)
    stuck = blocked_by(scene.objects)
    owner = _owners(placed, ids)
    for _ in range(REPAIR_MOVES):
        if not stuck:
            break
        victim = rng.choice(sorted(stuck))
        movable = [i for i in (victim, *stuck[victim]) if len(placed[owner[i]][0].members) == 1]
        if not movable:
            continue
        k = owner[rng.choice(movable)]
        placer = Placer(rng)
        for j, (unit, ax, ay) in enumerate(placed):
            if j != k:
                placer.occupy(unit.footprints(), (ax, ay))
        anchor = placer.place(placed[k][0].footprints(), gap)
        if anchor is None:
            continue
        trial = placed[:k] + [(placed[k][0], *anchor)] + placed[k + 1:]
        trial_scene = assemble(trial, ids, user, name)
        # Only objects near the old or the new spot (a lone object's centre) can change: look at those alone.
        spots = [(placed[k][1], placed[k][2]), anchor]
        near = {o.id for o in trial_scene.objects
                if min(math.dist(o.position[:2], spot) for spot in spots) < REACH_OF_HAND}
        trial_stuck = {i: by for i, by in stuck.items() if i not in near}
        trial_stuck.update(blocked_by(trial_scene.objects, only=near))
        if len(trial_stuck) < len(stuck):
            placed, scene, stuck = trial, trial_scene, trial_stuck
    return scene, len(stuck)


def _owners(placed: Placed, ids: list[int]) -> dict[int, int]:
    """Object id -> index of its unit in `placed` (ids are handed out in unit order)."""
    owner, next_id = {}, iter(ids)
    for k, (unit, _, _) in enumerate(placed):
        for _ in unit.members:
            owner[next(next_id)] = k
    return owner
