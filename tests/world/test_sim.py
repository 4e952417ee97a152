"""The pybullet world: real picks and places of every kind, each failure mode, undo, determinism."""

from __future__ import annotations

import math

import pytest

from world import outcome
from world.arm import ArmConfig
from world.scene import KINDS, Scene, SceneObject, load_scene
from world.sim import Sim, SimConfig


def on_table(oid: int, kind: str, x: float, y: float, size: str = "medium", color: str = "red") -> SceneObject:
    obj = SceneObject(id=oid, kind=kind, color=color, size=size, position=(x, y, 0.0))
    return obj.moved((x, y, obj.height / 2))


def two_objects(kind: str, size: str = "medium") -> Scene:
    return Scene((on_table(1, kind, 0.5, 0.1, size), on_table(2, "block", 0.45, -0.15, color="blue")))


@pytest.fixture
def blocks_sim():
    sim = Sim(Scene((on_table(1, "block", 0.5, 0.1), on_table(2, "block", 0.5, -0.1, color="blue"),
                     on_table(3, "can", 0.62, 0.0, color="green"))))
    yield sim
    sim.close()


@pytest.mark.parametrize("size", ["medium", "large"])
@pytest.mark.parametrize("kind", KINDS)
def test_pick_and_place_every_kind(kind, size):  # every kind fits the 8 cm hand at every size
    with Sim(two_objects(kind, size)) as sim:
        picked = sim.pick(1)
        assert picked.ok, picked.message
        assert sim.held == 1
        assert sim.pose(1)[0][2] > sim.scene().by_id(1).height / 2 + 0.05  # off the table
        assert picked.summary.startswith("picked 1 (red ")
        placed = sim.place(1, (0.58, -0.05))
        assert placed.ok, placed.message
        assert sim.held is None
        pos, _, tilt = sim.pose(1)
        assert math.dist(pos[:2], (0.58, -0.05)) <= 0.015 and placed.error_m <= 0.015
        assert tilt < 0.2
        assert math.dist(sim.pose(2)[0], (0.45, -0.15, 0.025)) < 0.01


@pytest.mark.parametrize("grasp", ["friction", "constraint"])
def test_held_object_moves_with_the_gripper(blocks_sim, grasp):
    with Sim(blocks_sim.scene(), SimConfig(grasp=grasp)) as sim:
        assert sim.pick(1).ok
        z0 = sim.pose(1)[0][2]
        assert sim.point(3).ok  # carry it over to the can
        pos = sim.pose(1)[0]
        assert math.dist(pos[:2], (0.62, 0.0)) < 0.03 and abs(pos[2] - z0) < 0.15
        assert sim.held == 1
        assert sim.place(1, (0.4, -0.25)).ok


@pytest.mark.parametrize("kind", ["block", "bottle", "bowl", "teddy"])
def test_constraint_grasp_picks_and_places(kind):
    with Sim(two_objects(kind), SimConfig(grasp="constraint")) as sim:
        assert sim.pick(1).ok
        placed = sim.place(1, (0.58, -0.05))
        assert placed.ok, placed.message
        assert placed.error_m <= 0.015


def test_weak_grip_slips_and_the_world_is_restored():
    scene = two_objects("can")
    with Sim(scene, SimConfig(arm=ArmConfig(grip_force=0.05))) as sim:
        start = sim.state_digest()
        r = sim.pick(1)
        assert not r.ok and r.reason == outcome.GRASP_SLIPPED and "slipped" in r.message
        assert sim.held is None and sim.state_digest() == start


def test_fallen_object_is_reported_off_the_table():
    scene = Scene((on_table(1, "block", 0.95, 0.0), on_table(2, "block", 0.45, -0.2)))
    with Sim(scene) as sim:
        assert sim.pose(1)[0][2] < -0.1  # it fell off the table edge when the world was built
        r = sim.pick(1)
        assert r.reason == outcome.OFF_TABLE and "fallen" in r.message
        assert sim.place(2, (0.5, 0.1)).ok  # the fallen block is not blamed on this place


def test_knocking_an_object_off_the_table_fails_and_restores(blocks_sim, monkeypatch):
    start = blocks_sim.state_digest()
    arm, real_grip = blocks_sim.arm, blocks_sim.arm.grip

    def grip_and_knock(opening, n_steps=30):  # the closing fingers "knock" block 2 over the table edge
        if opening == 0.0:
            blocks_sim.teleport(2, (0.92, -0.1, 0.03))
        real_grip(opening, n_steps)

    monkeypatch.setattr(arm, "grip", grip_and_knock)
    r = blocks_sim.pick(1)
    assert r.reason == outcome.OFF_TABLE and "2 (blue block)" in r.message
    assert blocks_sim.state_digest() == start and blocks_sim.held is None


def test_out_of_reach():
    scene = Scene((on_table(1, "block", 0.85, 0.0),))
    with Sim(scene) as sim:
        r = sim.pick(1)
        assert not r.ok and r.reason == outcome.OUT_OF_REACH and "0.85" in r.message
        assert sim.pick(1).reason == outcome.OUT_OF_REACH


def test_place_out_of_reach_and_off_table(blocks_sim):
    assert blocks_sim.pick(1).ok
    before = blocks_sim.state_digest()
    assert blocks_sim.place(1, (0.85, 0.0)).reason == outcome.OUT_OF_REACH
    assert blocks_sim.place(1, (1.5, 0.0)).reason == outcome.OFF_TABLE
    assert blocks_sim.place(1, ("a", None)).reason == outcome.BAD_TARGET
    assert blocks_sim.state_digest() == before and blocks_sim.held == 1


def test_occupied_and_too_close_targets(blocks_sim):
    assert blocks_sim.pick(1).ok
    r = blocks_sim.place(1, (0.5, -0.1))
    assert r.reason == outcome.TARGET_OCCUPIED and "2 (blue block)" in r.message
    r = blocks_sim.place(1, (0.5, -0.045))
    assert r.reason == outcome.TOO_CLOSE
    assert blocks_sim.held == 1


def test_not_graspable_too_wide(monkeypatch):
    import world.grasp

    monkeypatch.setattr(world.grasp, "MAX_OPENING", 0.06)  # a hand narrower than the large ball (7.2 cm)
    with Sim(two_objects("ball", "large")) as sim:
        r = sim.pick(1)
        assert r.reason == outcome.NOT_GRASPABLE and "too wide" in r.message
        assert sim.held is None


def test_hand_full_and_not_held(blocks_sim):
    assert blocks_sim.pick(1).ok
    r = blocks_sim.pick(2)
    assert r.reason == outcome.HAND_FULL and "1 (red block)" in r.message
    r = blocks_sim.place(2, (0.4, 0.25))
    assert r.reason == outcome.NOT_HELD and "not 2 (blue block)" in r.message
    assert blocks_sim.place_on(2, 3).reason == outcome.NOT_HELD
    assert blocks_sim.pick(99).reason == outcome.NO_SUCH_OBJECT


def test_place_picks_first_when_the_hand_is_empty(blocks_sim):
    r = blocks_sim.place(2, (0.4, 0.25))
    assert r.ok, r.message
    assert math.dist(blocks_sim.pose(2)[0][:2], (0.4, 0.25)) < 0.015


def test_undo_restores_the_world(blocks_sim):
    start = blocks_sim.state_digest()
    assert blocks_sim.undo().reason == outcome.NOTHING_TO_UNDO
    assert blocks_sim.pick(1).ok
    picked = blocks_sim.state_digest()
    assert blocks_sim.place(1, (0.4, 0.25)).ok
    assert blocks_sim.undo().ok
    assert blocks_sim.state_digest() == picked and blocks_sim.held == 1
    assert blocks_sim.undo().ok
    assert blocks_sim.state_digest() == start and blocks_sim.held is None
    assert blocks_sim.pick(2).ok  # the world still works after restores


@pytest.mark.parametrize("x, y, yaw", [(0.32, 0.0, 1.2), (0.32, -0.15, 0.8), (0.36, -0.14, 0.7), (0.6, -0.33, 1.2)])
def test_turned_blocks_near_the_reach_limits(x, y, yaw):
    # Near the base (or the far corner) the wrist has no turn left for one of a grasp's two wrist angles.
    block = on_table(1, "block", x, y)
    with Sim(Scene((block.moved(block.position, yaw=yaw),))) as sim:
        r = sim.pick(1)
        assert r.ok, r.message
        assert sim.place(1, (0.5, 0.1)).ok


def test_middle_of_a_row_one_cm_apart():
    row = Scene(tuple(on_table(i, "block", 0.5, -0.1 + 0.05 * i, size="small") for i in range(5)))
    with Sim(row) as sim:
        r = sim.pick(2)
        assert r.ok, r.message
        assert all(d <= 0.01 for d in r.moved.values())
        assert sim.place(2, (0.65, 0.25)).ok


def test_top_of_a_tower_and_stacking(data_dir):
    scene = load_scene(data_dir / "scenes" / "structures_front.json")
    with Sim(scene) as sim:
        r = sim.pick(7)
        assert r.reason == outcome.NOT_GRASPABLE and "on top" in r.message
        assert sim.pick(9).ok
        assert sim.place_on(9, 3).ok
        pos = sim.pose(9)[0]
        assert math.dist(pos[:2], sim.pose(3)[0][:2]) < 0.015 and pos[2] > 0.05
        r = sim.place_on(1, 3)
        assert r.reason == outcome.TARGET_OCCUPIED
        assert sim.place_on(8, 1).ok


@pytest.mark.parametrize("yaw", [0.0, 1.2])
def test_place_turns_the_hand_for_room_and_the_held_offset_with_it(yaw):
    # A bowl is held by its rim, off-centre; the bottle leaves no room for the hand's first yaw.
    scene = Scene((on_table(1, "bowl", 0.45, -0.22), on_table(2, "bottle", 0.52, -0.12, color="green")))
    scene = scene.with_objects([scene.objects[0].moved(scene.objects[0].position, yaw=yaw), scene.objects[1]])
    with Sim(scene) as sim:
        r = sim.place(1, (0.6, 0.0))
        assert r.ok, r.message
        assert r.error_m <= 0.015


def test_place_on_refuses_round_tops():
    scene = Scene((on_table(1, "block", 0.5, 0.1), on_table(2, "ball", 0.5, -0.1, size="small")))
    with Sim(scene) as sim:
        assert sim.place_on(1, 2).reason == outcome.NOT_STACKABLE
        assert sim.place_on(1, 1).reason == outcome.BAD_TARGET


def test_scene_reads_poses_and_digest_is_deterministic(blocks_sim):
    def run(sim):
        sim.pick(1)
        sim.place(1, (0.4, 0.25))
        sim.place_on(2, 3)
        sim.undo()
        sim.place_on(2, 3)
        sim.home()
        return sim.state_digest()

    with Sim(blocks_sim.scene()) as other:
        first = run(blocks_sim)
        assert first == run(other)
        other.reset()  # a rebuilt world replays the same way
        assert run(other) == first
    moved = blocks_sim.scene()
    assert moved.ids == [1, 2, 3]
    assert math.dist(moved.by_id(1).position[:2], (0.4, 0.25)) < 0.015


def test_reset_restores_the_scene(blocks_sim):
    start = blocks_sim.state_digest()
    assert blocks_sim.pick(1).ok
    blocks_sim.reset()
    assert blocks_sim.state_digest() == start and blocks_sim.held is None


@pytest.mark.slow
def test_bench_smoke():
    from world.bench import run_bench

    result = run_bench(episodes=4)
    assert result["picks"] >= 8
    assert result["pick_success"] >= 0.9 and result["place_success"] >= 0.9


@pytest.fixture(scope="module")
def untouched_sim():
    """One world for the bad-input tests: nothing they do may move it."""
    sim = Sim(Scene((on_table(1, "block", 0.5, 0.1), on_table(2, "block", 0.5, -0.1, color="blue"))))
    yield sim
    sim.close()


@pytest.mark.parametrize("bad", ["3", None, 3.0, -1, 10**9, True, [1], float("nan")])
def test_bad_ids_come_back_as_results(untouched_sim, bad):
    blocks_sim = untouched_sim
    for result in (blocks_sim.pick(bad), blocks_sim.point(bad), blocks_sim.place(bad, (0.5, 0.1)),
                   blocks_sim.place_on(bad, 1), blocks_sim.place_on(1, bad)):
        assert not result.ok and result.reason == outcome.NO_SUCH_OBJECT and repr(bad) in result.message


@pytest.mark.parametrize("bad", ["abc", None, (float("nan"), 0), (1e308, 0), (0.5,), (0.5, 0.1, 0.2, 0.3),
                                 [0.5, "x"], (float("inf"), 0)])
def test_bad_positions_come_back_as_results(untouched_sim, bad):
    start = untouched_sim.state_digest()
    result = untouched_sim.place(1, bad)
    assert not result.ok and result.reason in (outcome.BAD_TARGET, outcome.OFF_TABLE) and result.message
    assert untouched_sim.state_digest() == start


def test_a_cube_upside_down_counts_as_upright():
    from world.checks import upright_tilt

    assert upright_tilt("block", math.pi) == pytest.approx(0.0)  # found by world.bench, 100 episodes
    assert upright_tilt("block", math.pi / 2) == pytest.approx(math.pi / 2)  # on its side its yaw is lost
    assert upright_tilt("mug", math.pi) == math.pi and upright_tilt("ball", 1.0) == 0.0
