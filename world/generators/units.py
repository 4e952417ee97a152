"""Units (a stray object or a whole structure, as offsets from an anchor) and their assembly
into a validated `Scene` with shuffled ids and the recorded structures.
"""

from __future__ import annotations

import random
from dataclasses import dataclass

from world.generators.placer import Footprint, Placer, bounding_radius
from world.scene import COLORS, Scene, SceneError, SceneObject, scene_from_dict

STRUCTURE_TYPES = ("row", "column", "tower", "group")


class PackingError(SceneError):
    """No free, reachable spot is left for a unit; the generator retries with a looser layout."""


@dataclass(frozen=True)
class Member:
    """One object of a unit: offset from the anchor (robot frame), centre height, what it is."""

    dx: float
    dy: float
    z: float
    kind: str
    size: str
    color: str
    yaw: float = 0.0


@dataclass(frozen=True)
class Unit:
    """Objects placed together; `structure` is row/column/tower/group, or None for a stray."""

    structure: str | None
    members: tuple[Member, ...]

    def footprints(self) -> list[Footprint]:
        # A tower's members share one footprint; the widest one (the bottom) stands for all.
        seen: dict[tuple[float, float], float] = {}
        for m in self.members:
            key = (round(m.dx, 6), round(m.dy, 6))
            seen[key] = max(seen.get(key, 0.0), bounding_radius(m.kind, m.size))
        return [Footprint(dx, dy, r) for (dx, dy), r in seen.items()]


def pick_palette(rng: random.Random) -> tuple[str, ...]:
    """Colours a scene draws from: a few (so duplicates and ambiguity are common) or all ten."""
    if rng.random() < 0.5:
        return tuple(rng.sample(COLORS, rng.randint(2, 4)))
    return COLORS


def place_units(units: list[Unit], rng: random.Random, gap: float,
                tight: bool = False) -> list[tuple[Unit, float, float]]:
    """Place the units, biggest first, each clearing everything before it by `gap` (`tight`: hugging).

    Raises:
        PackingError: a unit found no free spot.
    """
    placer = Placer(rng)
    order = sorted(range(len(units)), key=lambda i: -sum(f.radius ** 2 for f in units[i].footprints()))
    placed: dict[int, tuple[float, float]] = {}
    for i in order:
        anchor = placer.place(units[i].footprints(), gap, tight)
        if anchor is None:
            raise PackingError(f"no free spot for a {units[i].structure or 'single object'} "
                               f"of {len(units[i].members)} with {gap:.3f} m clearance")
        placed[i] = anchor
    return [(units[i], *placed[i]) for i in range(len(units))]


def shuffled_ids(n: int, rng: random.Random) -> list[int]:
    """Ids 1..n in a random order, handed out unit by unit: an id carries no hint of its structure."""
    ids = list(range(1, n + 1))
    rng.shuffle(ids)
    return ids


def assemble(placed: list[tuple[Unit, float, float]], ids: list[int], user: str, name: str) -> Scene:
    """Objects (ids handed out in unit order), the structures in order, validated like a loaded file."""
    objects: list[SceneObject] = []
    structures: dict[str, list[list[int]]] = {t: [] for t in STRUCTURE_TYPES}
    next_id = iter(ids)
    for unit, ax, ay in placed:
        group_ids = []
        for m in unit.members:
            oid = next(next_id)
            group_ids.append(oid)
            objects.append(SceneObject(id=oid, kind=m.kind, color=m.color, size=m.size, yaw=round(m.yaw, 4),
                                       position=(round(ax + m.dx, 4), round(ay + m.dy, 4), round(m.z, 4))))
        if unit.structure is not None:
            structures[unit.structure].append(group_ids)
    objects.sort(key=lambda o: o.id)
    scene = Scene(objects=tuple(objects), user=user, structures=structures, name=name)
    # The same checks a hand-written file gets: a generator bug fails here, loudly.
    return scene_from_dict(scene.to_dict() | {"name": name}, f"<generated {name}>")
