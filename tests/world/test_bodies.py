"""Bodies built from a scene: sizes, colours and poses match the scene; the Panda loads."""

import math

import pybullet
import pytest

from world import bodies
from world.scene import COLOR_RGBA, KINDS, SIZES, SceneObject


@pytest.fixture
def client():
    cid = pybullet.connect(pybullet.DIRECT)
    yield cid
    pybullet.disconnect(cid)


@pytest.mark.parametrize("size", SIZES)
@pytest.mark.parametrize("kind", KINDS)
def test_object_fits_its_footprint_and_height(client, kind, size):
    obj = SceneObject(id=1, kind=kind, color="green", size=size, position=(0.5, 0.1, 0.0), yaw=0.7)
    obj = obj.moved((0.5, 0.1, obj.height / 2))
    body = bodies.load_object(client, obj)
    lo, hi = pybullet.getAABB(body, physicsClientId=client)
    assert hi[2] - lo[2] == pytest.approx(obj.height, abs=0.006)  # collision margins add a few mm
    assert hi[2] == pytest.approx(obj.height, abs=0.006)  # standing on the table top (z = 0)
    pos, orn = pybullet.getBasePositionAndOrientation(body, physicsClientId=client)
    assert math.dist(pos, obj.position) < 1e-6
    assert pybullet.getEulerFromQuaternion(orn)[2] == pytest.approx(0.7)
    flat = bodies.load_object(client, obj.moved((0.5, -0.2, obj.height / 2), yaw=0.0))
    lo, hi = pybullet.getAABB(flat, physicsClientId=client)
    assert max(hi[0] - 0.5, 0.5 - lo[0], hi[1] + 0.2, -0.2 - lo[1]) <= obj.radius + 0.006  # inside the footprint
    colours = {tuple(round(c, 3) for c in v[7]) for v in pybullet.getVisualShapeData(body, physicsClientId=client)}
    assert colours == {tuple(round(c, 3) for c in COLOR_RGBA["green"])}


def test_table_top_is_at_zero_and_arm_has_nine_joints(client):
    table = bodies.load_table(client)
    lo, hi = pybullet.getAABB(table, physicsClientId=client)
    assert hi[2] == pytest.approx(0.0, abs=0.002)
    arm = bodies.load_arm(client)
    movable = [j for j in range(pybullet.getNumJoints(arm, physicsClientId=client))
               if pybullet.getJointInfo(arm, j, physicsClientId=client)[2] != pybullet.JOINT_FIXED]
    assert len(movable) == 9
