"""Beside a tall neighbour the hand's room to let go depends on the grasp the object is carried by,
which the spot search does not know: a bowl held by its rim found the six spots nearest a bottle in
a corner of the reach all refused and the twelfth fine, so `place_by` offers BESIDE_TRIES spots
(each refusal comes before anything moves)."""

from __future__ import annotations

import math

import pytest

from chatbot.dialog import actions, placement
from world import space
from world.scene import scene_from_dict
from world.sim import Sim

# a bottle in the near corner of the reach with blocks and legos round it; a small bowl across the table
TABLE = [(1, "bowl", "red", "small", (0.60, 0.05), 2.495), (2, "lego", "pink", "small", (0.44, -0.18), -0.057),
         (3, "bottle", "red", "medium", (0.32, -0.29), -1.185), (4, "lego", "red", "medium", (0.69, -0.11), -2.559),
         (5, "block", "pink", "medium", (0.66, 0.25), -1.188), (6, "block", "brown", "medium", (0.33, -0.17), 0.961),
         (7, "bowl", "brown", "large", (0.38, 0.22), 1.926), (8, "lego", "brown", "large", (0.36, -0.03), 2.893),
         (9, "block", "pink", "large", (0.54, -0.12), -0.535), (10, "block", "yellow", "medium", (0.63, -0.31), 0.843)]


def _scene(mirror: bool = False, bowl_yaw: float | None = None, user: str = "front"):
    objs = [{"id": i, "kind": k, "color": c, "size": s, "position": [x, -y if mirror else y, 0.0],
             "yaw": (bowl_yaw if bowl_yaw is not None and i == 1 else (-w if mirror else w))}
            for i, k, c, s, (x, y), w in TABLE]
    return scene_from_dict({"version": 1, "user": user, "objects": objs})


def _put_by_bottle(scene):
    with Sim(scene) as sim:
        assert sim.pick(1).ok
        now = scene.with_objects(tuple(o.moved(sim.positions()[o.id]) for o in scene.objects))
        got = actions.place_by(sim, now, 1, "next to", 3, scene.user, None)
        return got, sim.positions()[1]


CASES = [(mirror, yaw, user) for mirror in (False, True) for yaw, user in
         ((None, "front"), (2.495, "left"), (0.9, "right"), (-0.6, "behind"))]


@pytest.mark.parametrize("mirror, bowl_yaw, user", CASES)
def test_a_bowl_goes_next_to_a_bottle_in_a_corner(mirror, bowl_yaw, user):
    scene = _scene(mirror, bowl_yaw, user)
    got, pos = _put_by_bottle(scene)
    assert got.ok, got.text
    assert math.dist(pos[:2], scene.by_id(3).position[:2]) < space.NEXT_TO_MAX


@pytest.mark.parametrize("tries, posed, ok", [(None, True, True), (None, False, True), (placement.MAX_TRIES, False, False)])
def test_the_six_nearest_spots_alone_were_all_refused(tries, posed, ok, monkeypatch):
    """With the surveyed arm table alone judging releases (`posed` off; world/placing.py now also asks
    the posed arm, which clears the nearest spot here), six spots were all refused, eighteen are not."""
    from chatbot.dialog import DialogManager
    from chatbot.evaluation.tasks import episodes
    from world import placing
    scene = episodes(56)[55].scene  # the seeded table of chatbot.tasks the layout above was read from
    assert scene.by_id(1).kind == "bowl" and scene.by_id(3).kind == "bottle"
    if tries is not None:
        monkeypatch.setattr(placement, "BESIDE_TRIES", tries)
    if not posed:
        monkeypatch.setattr(placing, "_posed_arm_clears", lambda *a: False)
    with Sim(scene) as sim:
        dm = DialogManager(scene, transcript=False)
        dm.attach_sim(sim)
        dm.load_models(warm=False)
        reply = dm.handle("put the red bowl next to the red bottle")
        assert ("I put the small red bowl (1) down next to" in reply.text) == ok, reply.text
        assert (math.dist(dm.scene.by_id(1).position[:2], scene.by_id(3).position[:2]) < space.NEXT_TO_MAX) == ok
        dm.detach_sim()
        dm.close()


def test_more_spots_beside_keep_the_nearest_six_first():
    scene = _scene()
    bowl, bottle = scene.by_id(1), scene.by_id(3)
    six = placement.beside(scene, bowl, bottle, "next to", "front", None)
    more = placement.beside(scene, bowl, bottle, "next to", "front", None, placement.BESIDE_TRIES)
    assert len(more) > len(six) and more[:len(six)] == six
