"""Setting a block down beside a tall tower: the surveyed arm table (links 2-6, the least over every
yaw) refused releases that the arm posed for the release itself clears (world/placing.py asks
world/arm_cast.py, as picks do), and a block boxed in on one side is taken with the pads slid along
its faces (world/grasp.py's offset grips)."""

from __future__ import annotations

import math

import pytest

from world import placing
from world.grasp import HAND, SCENE_HAND, NoGrasp, offset_candidates, plan_grasp
from world.scene import scene_from_dict
from world.sim import Sim

HEIGHTS = {"large": 0.06, "medium": 0.05, "small": 0.04}


def _scene(tower_xy, start, levels=4, extra=()):
    objs = [{"id": 1, "kind": "block", "color": "green", "size": "medium", "position": [*start, 0.025]}]
    z, sizes = 0.0, ("large", "medium", "medium", "medium", "small")
    for k in range(levels):
        h = HEIGHTS[sizes[k]]
        objs.append({"id": 2 + k, "kind": "block", "color": "red", "size": sizes[k], "position": [*tower_xy, z + h / 2]})
        z += h
    objs.extend(extra)
    return scene_from_dict({"version": 1, "objects": objs})


# (spot, tower): a four-block tower (21 cm) 13-15 cm from the spot, to either side of the arm's line
BESIDE = [((0.60, 0.18), (0.52, 0.29)), ((0.60, -0.18), (0.52, -0.29)), ((0.62, 0.10), (0.52, 0.21)),
          ((0.58, -0.06), (0.48, -0.17)), ((0.64, 0.02), (0.55, 0.14)), ((0.56, 0.20), (0.47, 0.30)),
          ((0.66, 0.14), (0.56, 0.25)), ((0.50, 0.10), (0.42, 0.21)), ((0.68, -0.05), (0.58, -0.16)),
          ((0.55, 0.00), (0.45, 0.10))]


@pytest.mark.parametrize("spot, tower", BESIDE)
def test_a_release_the_survey_refuses_is_asked_of_the_posed_arm(spot, tower, monkeypatch):
    scene = _scene(tower, (0.66, -0.25) if tower[1] > -0.1 else (0.66, 0.25))
    with Sim(scene) as sim:
        assert sim.pick(1).ok
        before = sim.positions()
        with monkeypatch.context() as m:  # the survey alone: refused before anything moves
            m.setattr(placing, "_posed_arm_clears", lambda *a: False)
            refused = sim.place(1, spot)
        assert not refused.ok and "let go" in refused.message
        got = sim.place(1, spot)
        assert got.ok, got.message
        after = sim.positions()
        assert math.dist(after[1][:2], spot) < 0.015
        assert all(math.dist(before[k], after[k]) < 0.01 for k in before if k != 1)  # the tower stands


def test_a_tower_on_the_arms_line_still_refuses_the_release():
    # five blocks straight between the base and the spot: the forearm comes down into them
    scene = _scene((0.54, 0.0), (0.66, -0.25), levels=5)
    with Sim(scene) as sim:
        assert sim.pick(1).ok
        got = sim.place(1, (0.66, 0.0))
        assert not got.ok


def _boxed(block_xy, tower_xy, side="large"):
    """A medium block with a three-block tower beside it along one axis, 7 cm centre to centre."""
    objs = [{"id": 1, "kind": "block", "color": "blue", "size": "medium", "position": [*block_xy, 0.025]}]
    for k in range(3):
        objs.append({"id": 2 + k, "kind": "block", "color": "red", "size": "medium",
                     "position": [*tower_xy, 0.025 + 0.05 * k]})
    return scene_from_dict({"version": 1, "objects": objs})


def test_offset_grips_slide_the_pads_along_the_faces_only():
    block = _boxed((0.5, 0.0), (0.5, 0.2)).by_id(1)
    slid = offset_candidates(block, block.position, 0.0)
    assert slid and all(abs(w - 2 * block.radius) < 1e-9 for _, _, w in slid)
    for (x, y), yaw, _ in slid:  # across the closing axis, never along it
        along = (x - 0.5) * math.cos(yaw) + y * math.sin(yaw)
        assert abs(along) < 1e-9 and 0.0 < math.hypot(x - 0.5, y) <= block.radius


def test_the_scene_generators_hand_keeps_centred_grasps():
    # seeded scenes (which transcripts replay) were made with the hand that never slid its pads
    assert not SCENE_HAND.offset_grips and HAND.offset_grips


# (block, tower): a three-block tower 8-9 cm off along either axis, where only a slid grasp keeps the
# hand and wrist flange clear of it
SLID = [((0.55, 0.0), (0.63, 0.0)), ((0.55, 0.0), (0.55, -0.085)), ((0.62, 0.10), (0.62, 0.19)),
        ((0.48, -0.12), (0.565, -0.12)), ((0.66, -0.05), (0.58, -0.05)), ((0.45, 0.15), (0.45, 0.065)),
        ((0.58, 0.20), (0.58, 0.115)), ((0.52, -0.2), (0.61, -0.2))]


@pytest.mark.parametrize("block_xy, tower_xy", SLID)
def test_a_block_boxed_in_on_one_side_is_taken_by_a_slid_grasp(block_xy, tower_xy):
    scene = _boxed(block_xy, tower_xy)
    block = scene.by_id(1)
    near = [(o, o.position) for o in scene.objects if o.id != 1]
    plain = plan_grasp(block, block.position, 0.0, near, HAND.__class__(offset_grips=False))
    got = plan_grasp(block, block.position, 0.0, near)
    assert isinstance(plain, NoGrasp)  # no centred grasp has room
    assert not isinstance(got, NoGrasp)
    assert math.dist(got.point, block.position[:2]) > 0.005  # slid away from the centre
    with Sim(scene) as sim:
        before = sim.positions()
        res = sim.pick(1)
        assert res.ok, res.message
        after = sim.positions()
        assert all(math.dist(before[k], after[k]) < 0.01 for k in before if k != 1)
