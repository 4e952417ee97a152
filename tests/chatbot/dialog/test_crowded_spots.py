"""Spots on crowded hand-laid tables, on scenes written for these tests: the gap between two objects
takes spots closer than the usual margin when the hand check accepts them (world/space.py
`spots_between`), and a swap parks its first object where the second still has the hand's room
with the parked one landed a few millimetres off (chatbot/dialog/layouts.py `park_spots`)."""

from __future__ import annotations

import math

import pytest

from chatbot.dialog import layouts
from chatbot.dialog.events import Placed
from world import room, space
from world.scene import Scene, SceneObject

# two mugs 38 cm apart with three legos scattered round their midpoint; a tall bottle off to one side
GAP = Scene((
    SceneObject(1, "mug", "white", (0.47, 0.19, 0.045)),
    SceneObject(2, "mug", "pink", (0.47, -0.19, 0.045)),
    SceneObject(3, "lego", "yellow", (0.52, 0.01, 0.015)),
    SceneObject(4, "lego", "red", (0.40, 0.05, 0.015)),
    SceneObject(5, "lego", "blue", (0.41, -0.06, 0.015)),
    SceneObject(6, "bottle", "blue", (0.68, 0.22, 0.1)),
), user="behind", name="crowded-gap")


def test_a_crowded_gap_still_offers_tight_spots_the_hand_accepts():
    bottle, a, b = GAP.by_id(6), GAP.by_id(1), GAP.by_id(2)
    mid = (0.47, 0.0)
    radius = space.distance(a, b) / space.BETWEEN_RADIUS_DIVISOR
    assert space.spots_near(GAP, bottle, mid, 6, max_radius=radius, fits=room.fits_tiers(GAP, bottle)) == []
    spots = space.spots_between(GAP, bottle, a, b, 6, room.fits_tiers(GAP, bottle))
    assert spots
    fits = room.fits_for(GAP, bottle, neighbours=False)
    for xy in spots:
        assert math.dist(xy, mid) <= radius + 1e-9 and fits(xy)
        assert space.is_free(GAP, bottle, xy, space.TIGHT_CLEARANCE)


@pytest.mark.parametrize("text", [
    "put the bottle between the white mug and the pink mug",
    "stand the bottle in between the pink mug and the white mug",
    "place the blue bottle between the white mug and the pink one",
    "set the bottle down between the pink mug and the white mug",
    "bottle between the white mug and the pink mug please",
    "could you move the bottle between the white mug and the pink mug",
    "put the bottle on the table between the pink mug and the white one",
    "now put the blue bottle between the white mug and the pink mug, thanks",
])
def test_the_bottle_goes_between_the_mugs_on_a_crowded_table(shared_dm, text):
    shared_dm.new_scene(GAP)
    r = shared_dm.handle(text)
    placed = [e for e in r.events if isinstance(e, Placed) and e.object == 6]
    assert placed, r.text
    # the person stands behind the robot: between the mugs is between their y, near the line joining them
    x, y = placed[0].position[:2]
    assert -0.19 < y < 0.19 and abs(x - 0.47) < 0.13


# a large mug beside a tall bottle, a ball and a bowl round them: the mug and the bottle trade places
SWAP = Scene((
    SceneObject(1, "mug", "white", (0.42, 0.08, 0.054), size="large"),
    SceneObject(2, "bottle", "green", (0.68, 0.0, 0.1)),
    SceneObject(3, "bowl", "green", (0.6, 0.16, 0.036), size="large"),
    SceneObject(4, "ball", "orange", (0.66, -0.24, 0.024), size="small"),
    SceneObject(5, "mug", "blue", (0.60, -0.10, 0.045)),
), user="left", name="swap-crowded")


def _toward(xy, to, metres):
    d = math.dist(xy, to)
    return (xy[0] + (to[0] - xy[0]) * metres / d, xy[1] + (to[1] - xy[1]) * metres / d)


def test_a_parked_object_leaves_room_even_landed_a_little_nearer():
    spots = layouts.park_spots(SWAP, 2, 1, 6)
    assert spots
    bottle_xy = SWAP.by_id(2).position[:2]
    lifted = SWAP.with_objects(tuple(o for o in SWAP.objects if o.id != 1))
    for xy in spots:
        if math.dist(xy, bottle_xy) >= 0.3:
            continue
        near = _toward(xy, bottle_xy, room.LANDING_MARGIN)
        landed = lifted.with_objects(tuple(o.moved((*near, o.height / 2)) if o.id == 2 else o for o in lifted.objects))
        assert room.spot_fits(landed, SWAP.by_id(1), bottle_xy), xy
