"""world/space.py: each relation's yes/no test agrees with its graded score, the thresholds sit
where their names say, and the spots it offers are free and on the named side."""

import math

import pytest

from world import space
from world.frames import user_coords
from world.scene import Scene, SceneObject

USERS = ("front", "behind", "left", "right")


def _obj(i, x, y, z=0.025, kind="block"):
    return SceneObject(i, kind, "red", (x, y, z))


def _pairs():
    """Landmark at the table centre, targets on a grid around it (and some stacked)."""
    lm = _obj(1, *space.TABLE_CENTRE)
    out = []
    for dx in (-0.25, -0.12, -0.05, -0.01, 0.0, 0.01, 0.05, 0.12, 0.25):
        for dy in (-0.25, -0.19, -0.05, 0.0, 0.02, 0.05, 0.19, 0.21):
            for z in (0.025, 0.075):
                out.append((_obj(2, lm.position[0] + dx, lm.position[1] + dy, z), lm))
    return out


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("relation", space.RELATIONS)
def test_yes_no_and_graded_agree(relation, user):
    for a, b in _pairs():
        score = space.relation_score(relation, a, b, user)
        assert 0.0 <= score <= 1.0
        assert space.relation_holds(relation, a, b, user) == (score > space.HOLD_SCORE), (relation, a.position)


def test_next_to_threshold_is_where_it_says():
    lm = _obj(1, 0.5, 0.0)
    inside, outside = _obj(2, 0.5, space.NEXT_TO_MAX - 1e-4), _obj(3, 0.5, space.NEXT_TO_MAX + 1e-4)
    assert space.relation_holds(space.NEXT_TO, inside, lm, "front")
    assert not space.relation_holds(space.NEXT_TO, outside, lm, "front")
    at = _obj(4, 0.5, space.NEXT_TO_MAX)
    assert space.relation_score(space.NEXT_TO, at, lm, "front") == pytest.approx(space.HOLD_SCORE)


def test_sides_follow_the_users_frame():
    lm = _obj(1, 0.5, 0.0)
    for user in USERS:
        for relation, (dl, dn) in space.SIDE_OF.items():
            # a point 5 cm toward that side as this user sees it
            from world.frames import user_to_robot

            dx, dy = user_to_robot(dl * 0.05, dn * 0.05, user)
            a = _obj(2, 0.5 + dx, dy)
            assert space.relation_holds(relation, a, lm, user)
            assert space.side_lead(a, lm, relation, user) == pytest.approx(0.05)
            assert not space.relation_holds(relation, lm, a, user)


def test_on_and_under_need_the_stack_and_the_heights():
    low, high = _obj(1, 0.5, 0.0, 0.025), _obj(2, 0.5, space.ON_XY_MAX - 1e-3, 0.075)
    assert space.relation_holds(space.ON, high, low, "front") and not space.relation_holds(space.ON, low, high, "front")
    assert space.relation_holds(space.UNDER, low, high, "front")
    off = _obj(3, 0.5, space.ON_XY_MAX + 1e-3, 0.075)
    assert not space.relation_holds(space.ON, off, low, "front")
    assert space.on_top(_obj(4, 0.5, space.STACK_XY - 1e-3, 0.075), low)
    assert not space.on_top(_obj(5, 0.5, space.STACK_XY + 1e-3, 0.075), low)


def test_unknown_relation_is_refused_by_name():
    a, b = _obj(1, 0.5, 0.0), _obj(2, 0.5, 0.1)
    with pytest.raises(ValueError, match="'above'"):
        space.relation_holds("above", a, b, "front")


def test_table_centre_is_the_middle_of_the_reach_and_regions_split_there():
    from world.scene import REACH_X, REACH_Y

    assert space.TABLE_CENTRE == ((REACH_X[0] + REACH_X[1]) / 2, (REACH_Y[0] + REACH_Y[1]) / 2)
    for user in USERS:
        c = space.table_centre(user)
        assert c == pytest.approx(user_coords((*space.TABLE_CENTRE, 0.0), user))
        for region in ("left", "right", "front", "back", "middle"):
            x, y = space.region_point(region, user, "user", space.REGION_PLACE_OFFSET)
            spot = _obj(9, x, y)
            assert space.in_region(spot, region, user), (region, user)
            if region != "middle":
                assert not space.in_region(spot, "middle", user)
    middle = _obj(9, space.TABLE_CENTRE[0] + space.MIDDLE_HALF_WIDTH - 1e-3, space.TABLE_CENTRE[1])
    assert space.in_region(middle, "middle", "front")
    assert not space.in_region(_obj(9, space.TABLE_CENTRE[0] + space.MIDDLE_HALF_WIDTH + 1e-3, 0.0), "middle", "front")


def test_describer_words_come_from_the_named_margins():
    assert space.table_place(_obj(1, *space.TABLE_CENTRE), "front") == ("", "")
    # front user: left is -y, near is +x
    far_left = _obj(2, space.TABLE_CENTRE[0] - space.REGION_SAY_MARGIN - 0.01, -space.REGION_SAY_MARGIN - 0.01)
    assert space.table_place(far_left, "front") == ("back", "left")
    lm = _obj(3, 0.5, 0.0)
    assert space.plain_relation(_obj(4, 0.5, -(space.NEXT_TO_CLOSE - 0.01)), lm, "front") == space.NEXT_TO
    assert space.plain_relation(_obj(4, 0.5, -(space.NEXT_TO_CLOSE + 0.01)), lm, "front") == space.LEFT_OF


def test_closeness_is_one_touching_and_one_over_e_at_its_decay():
    assert space.closeness(-0.01, space.GAP_DECAY) == 1.0
    assert space.closeness(space.GAP_DECAY, space.GAP_DECAY) == pytest.approx(math.exp(-1))


def test_spots_beside_are_free_on_the_named_side():
    lm, mover = _obj(1, 0.5, 0.0), _obj(2, 0.4, 0.25)
    scene = Scene((lm, mover), user="front")
    for relation in space.SIDE_OF:
        spots = space.spots_beside(scene, mover, lm, relation, "front", None, 6)
        assert spots
        for x, y in spots:
            assert space.is_free(scene, mover, (x, y))
            assert space.relation_holds(relation, _obj(3, x, y), lm, "front")
    spots = space.spots_beside(scene, mover, lm, space.NEXT_TO, "front", None, 6)
    assert spots and all(space.relation_holds(space.NEXT_TO, _obj(3, x, y), lm, "front") for x, y in spots)


def test_spots_between_stay_near_the_midpoint():
    a, b, mover = _obj(1, 0.5, -0.15), _obj(2, 0.5, 0.15), _obj(3, 0.65, 0.25)
    scene = Scene((a, b, mover), user="front")
    spots = space.spots_between(scene, mover, a, b, 6)
    assert spots[0] == pytest.approx((0.5, 0.0))
    assert all(math.dist(s, (0.5, 0.0)) <= 0.3 / space.BETWEEN_RADIUS_DIVISOR + 1e-9 for s in spots)
