"""What stands in a bowl is in it, however low its centre sits: a small ball's centre is as low as
the bowl's (world/scene.py settles it on the floor, world/space.py and ADCG's "on"/"in" features
read it as in). Scenes written here, as a person would write them (no z)."""

import pytest

from world import space
from world.scene import scene_from_dict


def _table(user: str):
    return scene_from_dict({"version": 1, "user": user, "objects": [
        {"id": 1, "kind": "bowl", "color": "white", "position": [0.5, 0.1]},
        {"id": 2, "kind": "ball", "color": "red", "size": "small", "position": [0.5, 0.1]},
        {"id": 3, "kind": "ball", "color": "red", "size": "small", "position": [0.45, -0.15]},
        {"id": 4, "kind": "ball", "color": "blue", "size": "large", "position": [0.62, -0.05]},
        {"id": 5, "kind": "bowl", "color": "green", "size": "large", "position": [0.62, 0.22]},
        {"id": 6, "kind": "lego", "color": "yellow", "position": [0.62, 0.22]}]}, "bowls")


def test_a_small_ball_settled_in_a_bowl_is_on_it_in_space():
    scene = _table("front")
    ball, bowl = scene.by_id(2), scene.by_id(1)
    assert ball.position[2] == pytest.approx(bowl.position[2])  # 0.006 floor + 0.024 radius = the bowl's 0.03
    assert space.relation_holds("on", ball, bowl, "front")
    assert space.relation_score("on", ball, bowl, "front") > space.HOLD_SCORE
    assert not space.relation_holds("on", scene.by_id(3), bowl, "front")


@pytest.mark.parametrize("user", ["front", "left"])
@pytest.mark.parametrize("text, oid", [
    ("the ball in the bowl", 2),
    ("take the red ball out of the bowl", 2),
    ("grab the red ball that's in the white bowl", 2),
    ("the red ball sitting inside the bowl", 2),
    ("lift the ball from the bowl", 2),
    ("the red ball that is not in the bowl", 3),
    ("the lego in the green bowl", 6),
    ("pick the lego out of the big bowl", 6),
])
def test_what_is_in_a_bowl_is_found_there(grounder, user, text, oid):
    g = grounder.ground(text, _table(user))
    assert g.referents == (oid,), (text, g.notes)
