"""Seeded, deterministic scene generators and the structure helpers built on their records.

`generate(name, seed, n_objects, user)` builds one scene; the same arguments always give the
same scene (every random draw comes from a `random.Random` seeded by them, never global
state). Every scene records its structures: `scene.structures` maps row / column / tower /
group to id lists in order (a row left to right as the user sees it, a column near to far,
a tower bottom to top), so corpora, tests and benchmarks can use the truth.

Generators: tabletop (2..20 household objects), blocks (2..40 blocks in one arrangement
drawn by the seed), row, column, tower, group, scatter and mixed (2..40 blocks each).

Every centre lies inside the arm's reach (2 cm inside REACH_X / REACH_Y, within REACH_RADIUS);
nothing overlaps; and, unless the table is crowded, the gripper (world/grasp.py's planner)
can take every object that has nothing on top. The parts live in `world/generators/`.
"""

from __future__ import annotations

from collections.abc import Callable

from world.generators import GENERATOR_NAMES
from world.generators.blocks import blocks as _blocks
from world.generators.blocks import column, group, mixed, row, scatter, tower
from world.generators.tabletop import tabletop
from world.generators.units import STRUCTURE_TYPES
from world.scene import USER_POSITIONS, Scene, SceneError

# Inside a row or column neighbouring blocks stand this far apart, face to face (metres) ...
STRUCTURE_GAP = (0.01, 0.03)
# ... and blocks of different units (structures, strays) at least this far: geometry alone
# tells where a row ends. Tabletop objects keep at least 2 cm between bounding circles.
UNIT_SEPARATION = 0.035

GENERATORS: dict[str, Callable[..., Scene]] = {
    "tabletop": tabletop,
    "blocks": _blocks,
    "row": row,
    "column": column,
    "tower": tower,
    "group": group,
    "scatter": scatter,
    "mixed": mixed,
}


assert tuple(GENERATORS) == GENERATOR_NAMES, "world/generators/__init__.py names the generators"

HAND_GENERATORS = ("blocks", "row", "column", "tower", "group", "scatter", "mixed")  # those with a by-hand mode


def generate(generator: str, seed: int = 0, n_objects: int = 8, user: str = "front", by_hand: bool = False) -> Scene:
    """Build a generated scene.

    Args:
        generator: one of `GENERATORS` (tabletop, blocks, row, column, tower, group, scatter, mixed).
        seed: any integer; the same arguments always give the same scene.
        n_objects: exactly how many objects the scene holds (tabletop 2..20, blocks 2..40).
        user: where the person stands (front, behind, left, right); rows and columns follow it.
        by_hand: lay the block structures out as a person does (world/generators/hand.py: uneven
            spacing, skew and bend, blocks off the line, touching, off-centre towers); block
            generators only. False (the default) gives exactly the scenes it always gave.

    Returns:
        A validated `Scene` with `structures` recorded.

    Raises:
        SceneError (a ValueError): an unknown generator or user position, or an impossible count.
    """
    if generator not in GENERATORS:
        raise SceneError(f"unknown generator {generator!r}; choose one of {', '.join(GENERATORS)}")
    if user not in USER_POSITIONS:
        raise SceneError(f"unknown user position {user!r}; choose one of {', '.join(USER_POSITIONS)}")
    if not isinstance(seed, int) or isinstance(seed, bool):
        raise SceneError(f"seed must be a whole number, got {seed!r}")
    if by_hand:
        if generator not in HAND_GENERATORS:
            raise SceneError(f"generator {generator!r} has no by-hand mode; choose one of {', '.join(HAND_GENERATORS)}")
        return GENERATORS[generator](seed=seed, n_objects=n_objects, user=user, by_hand=True)
    return GENERATORS[generator](seed=seed, n_objects=n_objects, user=user)


def structure_kinds(scene: Scene) -> list[str]:
    """The structure types present in the scene (non-empty), in the order row, column, tower, group."""
    return [t for t in STRUCTURE_TYPES if scene.structures.get(t)]


def structures_of(scene: Scene, object_id: int) -> list[tuple[str, int, list[int]]]:
    """Every recorded structure holding `object_id`: (type, index of the object in it, the ids)."""
    found = []
    for kind, groups in scene.structures.items():
        for ids in groups:
            if object_id in ids:
                found.append((kind, ids.index(object_id), list(ids)))
    return found


def strays(scene: Scene) -> list[int]:
    """Ids of objects that belong to no recorded structure."""
    members = {i for groups in scene.structures.values() for ids in groups for i in ids}
    return [o.id for o in scene.objects if o.id not in members]


__all__ = ["GENERATORS", "STRUCTURE_GAP", "UNIT_SEPARATION", "generate", "structure_kinds", "structures_of", "strays"]
