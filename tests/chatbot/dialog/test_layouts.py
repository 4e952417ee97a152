"""chatbot/dialog/layouts.py: a row planned on a crowded generated table stands in a line in its
region with room for the hand at every spot, laid in an order where each spot is free when its
move runs; a swap's parking spot keeps clear of both places."""

import math

from chatbot.dialog import layouts
from world import room, space
from world.generate import generate


def _laid(scene, plan):
    """Replay the plan's moves on the geometry alone; the problems found."""
    problems = []
    for k, xy in plan:
        obj = scene.by_id(k)
        if not space.is_free(scene, obj, xy, space.TIGHT_CLEARANCE):
            problems.append(f"{k}'s spot is taken when its move runs")
        scene = scene.with_objects(tuple(o.moved((*xy, o.height / 2)) if o.id == k else o for o in scene.objects))
    return problems, scene


def test_rows_on_crowded_tables_stand_in_a_line_in_their_region():
    checked = 0
    for seed in range(8):
        scene = generate("tabletop", seed=seed, n_objects=10)
        blocks = [o.id for o in scene.objects if o.kind in ("block", "lego", "can")][:3]
        if len(blocks) < 2:
            continue
        region = ("front", "back", "left", "right")[seed % 4]
        plan = layouts.row_spots(scene, blocks, region)
        assert sorted(k for k, _ in plan) == sorted(blocks)
        problems, after = _laid(scene, plan)
        if problems:  # the plain line, when no line works: the sim then refuses the spot
            continue
        checked += 1
        for k, _xy in plan:
            assert space.region_margin(after.by_id(k), region, scene.user) >= layouts.ROW_REGION_MARGIN - 1e-9
        xs = [space.axis_value(after.by_id(k), "front" if region in ("front", "back") else "left", scene.user)
              for k, _ in plan]
        assert max(xs) - min(xs) < 1e-6, "the spots are not on one line"
    assert checked >= 4


def test_a_parked_object_keeps_clear_of_both_places():
    for seed in range(6):
        scene = generate("tabletop", seed=seed, n_objects=8)
        a, b = scene.objects[0], scene.objects[1]
        for xy in layouts.park_spots(scene, a.id, b.id, 4):
            assert math.dist(xy, a.position[:2]) >= a.radius + b.radius + space.TIGHT_CLEARANCE
            assert math.dist(xy, b.position[:2]) >= 2 * a.radius + space.TIGHT_CLEARANCE
            lifted = scene.with_objects(tuple(o for o in scene.objects if o.id != a.id))
            assert room.spot_fits(lifted, a, xy)


def test_a_row_of_tall_bottles_that_box_each_other_in_is_still_laid_in_its_region():
    # Two white bottles on a crowded generated table (the plain line was returned before, and the sim
    # refused it): the row found lays, members at most taking one another's hand room.
    scene = generate("tabletop", seed=113, n_objects=10)
    bottles = [o.id for o in scene.objects if o.kind == "bottle" and o.color == "white"]
    assert len(bottles) == 2
    plan = layouts.row_spots(scene, bottles, "front")
    spots = dict(plan)
    assert layouts.lay_order(scene, spots, spare_members=True) == [k for k, _ in plan]
    problems, after = _laid(scene, plan)
    assert not problems
    for k in bottles:
        assert space.region_margin(after.by_id(k), "front", scene.user) >= layouts.ROW_REGION_MARGIN - 1e-9


def test_sparing_a_neighbour_only_lifts_that_neighbours_own_room():
    scene = generate("tabletop", seed=113, n_objects=10)
    obj = scene.by_id(6)
    flipped = 0
    for other in scene.objects:
        if other.id == obj.id:
            continue
        for xy in space.spots_near(scene, obj, other.position[:2], 12, max_radius=0.2):
            strict = room.spot_fits(scene, obj, xy)
            assert room.spot_fits(scene, obj, xy, spare=(obj.id,)) == strict  # not a neighbour: no change
            spared = room.spot_fits(scene, obj, xy, spare=(other.id,))
            assert spared or not strict  # sparing never refuses more
            flipped += spared and not strict
            if spared and not strict:  # it was this neighbour's room, nobody else's
                assert room.spot_fits(scene, obj, xy, spare=tuple(o.id for o in scene.objects if o.id != other.id)) is False
    assert flipped
