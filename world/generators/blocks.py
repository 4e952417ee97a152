"""Block arrangements: rows (left to right as the user sees them), columns (near to far),
towers (bottom to top), loose groups, scatter, and mixed scenes holding several at once.

Offsets come from the user's frame (`world.frames.user_to_robot`), so a row for a user in
front runs along the robot's y axis and a row for a user at the side runs along x.

`by_hand=True` lays the structures out as a person does (issue 13; `hand.py`): uneven
spacing, a skew or bend, blocks off the line, touching rows, towers stacked off-centre.
The default draws nothing extra, so default scenes stay byte-identical.
"""

from __future__ import annotations

import math
import random

from world.frames import user_to_robot
from world.generators.cluster import group_unit
from world.generators.hand import hand_line, hand_tower_offsets
from world.generators.layout import generate_with_retries
from world.generators.placer import object_height
from world.generators.units import STRUCTURE_TYPES, Member, Unit, pick_palette
from world.scene import KIND_DIMENSIONS, SIZE_SCALE, SIZES, SceneError

# Face-to-face spacing inside rows and columns: 1..3 cm, 1 cm the most common (groups: cluster.py).
BLOCK_GAPS = (0.01, 0.01, 0.015, 0.02, 0.025, 0.03)
LENGTHS = {"row": (3, 7), "column": (3, 6), "tower": (2, 5), "group": (3, 6)}
# Clearance between separate units, loosened when a crowded scene does not fit.
UNIT_GAPS = (0.05, 0.04, 0.03, 0.025, 0.02)
SCATTER_GAPS = (0.05, 0.04, 0.03, 0.025, 0.02)
MAX_BLOCKS = 40


def _half(size: str) -> float:
    return KIND_DIMENSIONS["block"][0] * SIZE_SCALE[size]


def _sizes(rng: random.Random, count: int, level: int) -> list[str]:
    """Block sizes for one unit: usually all alike; smaller ones once a scene proves crowded."""
    choices = SIZES[: max(1, len(SIZES) - level)]
    if rng.random() < 0.75:
        return [rng.choice(choices)] * count
    return [rng.choice(choices) for _ in range(count)]


def _colors(rng: random.Random, palette: tuple[str, ...], count: int) -> list[str]:
    if rng.random() < 0.4:
        return [rng.choice(palette)] * count
    return [rng.choice(palette) for _ in range(count)]


def line_unit(structure: str, rng: random.Random, palette, count: int, user: str, level: int,
              by_hand: bool = False) -> Unit:
    """A row (first member leftmost as the user sees it) or a column (first member nearest)."""
    sizes, colors = _sizes(rng, count, level), _colors(rng, palette, count)
    gap = rng.choice(BLOCK_GAPS)
    if by_hand:
        halves = [_half(size) for size in sizes]
        placed = hand_line(rng, structure, halves, gap, user)
        return Unit(structure, tuple(Member(dx, dy, h, "block", size, color, yaw)
                                     for (dx, dy, yaw), h, size, color in zip(placed, halves, sizes, colors)))
    along, members = 0.0, []
    for i, (size, color) in enumerate(zip(sizes, colors)):
        if i:
            along += _half(sizes[i - 1]) + _half(size) + gap
        # Left and near both count positive in the user's frame, so walking the negative way
        # goes left -> right along a row and near -> far along a column.
        dx, dy = user_to_robot(-along, 0.0, user) if structure == "row" else user_to_robot(0.0, -along, user)
        members.append(Member(dx, dy, _half(size), "block", size, color))
    return Unit(structure, tuple(members))


def tower_unit(rng: random.Random, palette, count: int, level: int, by_hand: bool = False) -> Unit:
    """Blocks stacked bottom to top, each resting on the one below; never wider than below."""
    sizes = sorted(_sizes(rng, count, level), key=SIZES.index, reverse=True)
    colors = _colors(rng, palette, count)
    offsets = hand_tower_offsets(rng, [_half(s) for s in sizes]) if by_hand else [(0.0, 0.0, 0.0)] * count
    z, members = 0.0, []
    for size, color, (dx, dy, yaw) in zip(sizes, colors, offsets):
        height = object_height("block", size)
        members.append(Member(dx, dy, z + height / 2, "block", size, color, yaw))
        z += height
    return Unit("tower", tuple(members))


def stray_unit(rng: random.Random, palette, level: int) -> Unit:
    size = _sizes(rng, 1, level)[0]
    return Unit(None, (Member(0.0, 0.0, _half(size), "block", size, rng.choice(palette),
                              round(rng.uniform(0.0, math.pi / 2), 3)),))


def structure_unit(kind: str, rng, palette, count: int, user: str, level: int, by_hand: bool = False) -> Unit:
    if kind in ("row", "column"):
        return line_unit(kind, rng, palette, count, user, level, by_hand)
    if kind == "tower":
        return tower_unit(rng, palette, count, level, by_hand)
    return group_unit(rng, _sizes(rng, count, level), _colors(rng, palette, count), level)


def plan(rng: random.Random, n: int, kinds: tuple[str, ...], level: int = 0) -> list[tuple[str, int]]:
    """Split n blocks into structures of the given kinds (cycled) plus a few strays.

    Crowded scenes (a higher `level`) get bigger groups: fewer clearances between clusters.
    """
    strays = rng.randint(0, min(3, n // 5)) if n >= 5 else 0
    remaining, pieces, order = n - strays, [], []
    while remaining >= 2:
        if not order:
            order = list(kinds)
            rng.shuffle(order)
        kind = order.pop()
        lo, hi = LENGTHS[kind]
        hi += level if kind == "group" else 0
        count = rng.randint(min(lo, remaining), min(hi, remaining))
        if remaining - count == 1 and count > 2 and rng.random() < 0.5:
            count -= 1  # give the odd block to the next structure, not always a stray
        pieces.append((kind, count))
        remaining -= count
    return pieces + [("stray", 1)] * (strays + remaining)


def _check_count(label: str, n: int) -> None:
    if not isinstance(n, int) or isinstance(n, bool) or not 2 <= n <= MAX_BLOCKS:
        raise SceneError(f"generator {label!r} makes 2..{MAX_BLOCKS} blocks; got n_objects={n!r}")


def arrangement(label: str, kinds: tuple[str, ...], seed: int, n_objects: int, user: str, by_hand: bool = False):
    """A scene of blocks built from structures of `kinds` (empty: scatter only); `by_hand`: laid as a person does."""
    _check_count(label, n_objects)

    def make_units(rng: random.Random, level: int) -> list[Unit]:
        palette = pick_palette(rng)
        pieces = plan(rng, n_objects, kinds, level) if kinds else [("stray", 1)] * n_objects
        return [stray_unit(rng, palette, level) if kind == "stray"
                else structure_unit(kind, rng, palette, count, user, level, by_hand) for kind, count in pieces]

    name = f"hand_{label}" if by_hand else label
    return generate_with_retries(name, seed, user, n_objects, make_units, UNIT_GAPS if kinds else SCATTER_GAPS)


def row(seed: int = 0, n_objects: int = 8, user: str = "front", by_hand: bool = False):
    """Rows of 3..7 blocks running left to right as the user sees them, plus a few strays."""
    return arrangement("row", ("row",), seed, n_objects, user, by_hand)


def column(seed: int = 0, n_objects: int = 8, user: str = "front", by_hand: bool = False):
    """Columns of 3..6 blocks running near to far from the user, plus a few strays."""
    return arrangement("column", ("column",), seed, n_objects, user, by_hand)


def tower(seed: int = 0, n_objects: int = 8, user: str = "front", by_hand: bool = False):
    """Towers 2..5 blocks high, plus a few strays."""
    return arrangement("tower", ("tower",), seed, n_objects, user, by_hand)


def group(seed: int = 0, n_objects: int = 8, user: str = "front", by_hand: bool = False):
    """Loose clusters of 3..6 blocks, plus a few strays."""
    return arrangement("group", ("group",), seed, n_objects, user, by_hand)


def scatter(seed: int = 0, n_objects: int = 8, user: str = "front", by_hand: bool = False):
    """Blocks standing apart, in no structure."""
    return arrangement("scatter", (), seed, n_objects, user, by_hand)


def mixed(seed: int = 0, n_objects: int = 8, user: str = "front", by_hand: bool = False):
    """Rows, columns, towers and groups at once, plus strays."""
    return arrangement("mixed", STRUCTURE_TYPES, seed, n_objects, user, by_hand)


ARRANGEMENTS = {"row": row, "column": column, "tower": tower, "group": group, "scatter": scatter, "mixed": mixed}


def blocks(seed: int = 0, n_objects: int = 8, user: str = "front", by_hand: bool = False):
    """One arrangement drawn by the seed (row, column, tower, group, scatter or mixed)."""
    _check_count("blocks", n_objects)
    name = random.Random(f"blocks:{seed}").choice(sorted(ARRANGEMENTS))
    return ARRANGEMENTS[name](seed=seed, n_objects=n_objects, user=user, by_hand=by_hand)
