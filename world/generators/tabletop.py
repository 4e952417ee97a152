"""Household clutter: 2..20 objects of the design's kinds, several of a kind in different
colours and sizes (and sometimes two alike, so that a bare "the red mug" is ambiguous).
"""

from __future__ import annotations

import math
import random

from world.generators.layout import generate_with_retries
from world.generators.placer import object_height
from world.generators.units import Member, Unit, pick_palette
from world.scene import COLORS, KINDS, SIZES, SceneError

MAX_OBJECTS = 20
# Wide kinds crowd the reachable area; a scene holds only a few of them.
WIDE_KINDS = ("bowl", "teddy")
# Clearance between objects: room for the gripper's fingers, loosened for crowded scenes.
TABLETOP_GAPS = (0.04, 0.03, 0.025, 0.02)


def _kinds(rng: random.Random, n: int) -> list[str]:
    """n kinds from a few distinct ones, so most scenes hold duplicates of a kind."""
    distinct = rng.sample(KINDS, rng.randint(max(1, math.ceil(n / 3)), min(len(KINDS), n)))
    kinds = distinct + [rng.choice(distinct) for _ in range(n - len(distinct))]
    wide_cap = max(2, n // 5)
    for i, kind in enumerate(kinds):
        if kind in WIDE_KINDS and sum(k in WIDE_KINDS for k in kinds[:i]) >= wide_cap:
            kinds[i] = rng.choice([k for k in distinct if k not in WIDE_KINDS] or ["block"])
    return kinds


def _looks(rng: random.Random, kinds: list[str], level: int) -> list[tuple[str, str]]:
    """(colour, size) per object: a repeat of a kind mostly differs from the ones before it."""
    palette = pick_palette(rng)
    sizes = SIZES[: max(1, len(SIZES) - level)] if len(kinds) > 10 or level else SIZES
    looks: list[tuple[str, str]] = []
    for i, kind in enumerate(kinds):
        taken = {look for k, look in zip(kinds[:i], looks) if k == kind}
        look = (rng.choice(palette), rng.choice(sizes))
        if look in taken and rng.random() < 0.7:
            fresh = [(c, s) for c in COLORS for s in sizes if (c, s) not in taken]
            look = rng.choice(fresh) if fresh else look
        looks.append(look)
    return looks


def tabletop(seed: int = 0, n_objects: int = 8, user: str = "front"):
    """A cluttered table of household objects, all standing upright inside the arm's reach."""
    if not isinstance(n_objects, int) or isinstance(n_objects, bool) or not 2 <= n_objects <= MAX_OBJECTS:
        raise SceneError(f"generator 'tabletop' makes 2..{MAX_OBJECTS} objects; got n_objects={n_objects!r}")

    def make_units(rng: random.Random, level: int) -> list[Unit]:
        kinds = _kinds(rng, n_objects)
        units = []
        for kind, (color, size) in zip(kinds, _looks(rng, kinds, level)):
            yaw = round(rng.uniform(-math.pi, math.pi), 3)
            units.append(Unit(None, (Member(0.0, 0.0, object_height(kind, size) / 2, kind, size, color, yaw),)))
        return units

    return generate_with_retries("tabletop", seed, user, n_objects, make_units, TABLETOP_GAPS)
