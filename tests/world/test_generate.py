"""Generator invariants: determinism, exact counts, no overlap, reach, and recorded structures
that really are rows (left to right for the user), columns (near to far) and towers."""

import json
import math
import os
import subprocess
import sys
from functools import cache

import pybullet
import pytest

from world.bodies import load_scene_bodies, load_table
from world.frames import user_coords
from world.generate import GENERATORS, UNIT_SEPARATION, generate, strays, structure_kinds, structures_of
from world.generators.pickable import blocked, covered
from world.generators.placer import RADIAL_MAX, REACH_MARGIN, bounding_radius
from world.scene import REACH_X, REACH_Y, USER_POSITIONS, SceneError, scene_from_dict

BLOCK_GENERATORS = [g for g in GENERATORS if g != "tabletop"]
CASES = [(2, 1), (11, 2), (40, 3)]  # (n_objects, seed)


@cache
def scene(generator, seed, n, user):
    return generate(generator, seed=seed, n_objects=n, user=user)


def cases(generator):
    return [(min(n, 20) if generator == "tabletop" else n, seed) for n, seed in CASES]


def surface_gap(a, b):
    """Distance between two yaw-0 blocks' faces along the line joining their centres."""
    return math.dist(a.position[:2], b.position[:2]) - a.radius - b.radius


@pytest.mark.parametrize("generator", list(GENERATORS))
def test_same_arguments_same_scene_and_seeds_differ(generator):
    first = generate(generator, seed=5, n_objects=9)
    again = generate(generator, seed=5, n_objects=9)
    other = generate(generator, seed=6, n_objects=9)
    assert first.to_dict() == again.to_dict()
    assert first.to_dict() != other.to_dict()


@pytest.mark.parametrize("user", USER_POSITIONS)
@pytest.mark.parametrize("generator", list(GENERATORS))
def test_counts_reach_no_overlap_round_trip(generator, user):
    for n, seed in cases(generator):
        s = scene(generator, seed, n, user)
        assert len(s.objects) == n and sorted(s.ids) == list(range(1, n + 1))
        assert s.user == user
        assert scene_from_dict(s.to_dict()).to_dict() == s.to_dict()
        for o in s.objects:
            x, y, _ = o.position
            assert REACH_X[0] + REACH_MARGIN - 1e-6 <= x <= REACH_X[1] - REACH_MARGIN + 1e-6, o
            assert REACH_Y[0] + REACH_MARGIN - 1e-6 <= y <= REACH_Y[1] - REACH_MARGIN + 1e-6, o
            assert math.hypot(x, y) <= RADIAL_MAX + 1e-6, o
        for i, a in enumerate(s.objects):
            for b in s.objects[i + 1:]:
                if math.dist(a.position[:2], b.position[:2]) < 1e-6:
                    continue  # a tower: checked by test_towers_stack
                # Turned blocks need their circumscribed circles clear; aligned ones their faces.
                aligned = a.yaw == 0 and b.yaw == 0 and a.kind == b.kind == "block"
                need = a.radius + b.radius if aligned else bounding_radius(a.kind, a.size) + bounding_radius(b.kind, b.size)
                assert math.dist(a.position[:2], b.position[:2]) >= need + 0.009, (a, b)


@pytest.mark.parametrize("user", USER_POSITIONS)
@pytest.mark.parametrize("generator", ["row", "mixed", "blocks"])
def test_rows_run_left_to_right_for_the_user(generator, user):
    checked = 0
    for n, seed in cases(generator) + [(8, 11), (14, 12)]:
        s = scene(generator, seed, n, user)
        for ids in s.structures["row"]:
            objs = [s.by_id(i) for i in ids]
            coords = [user_coords(o.position, user) for o in objs]
            assert max(c[1] for c in coords) - min(c[1] for c in coords) < 1e-3, "a row shares one nearness"
            assert all(a[0] > b[0] for a, b in zip(coords, coords[1:])), "ordered left to right"
            assert all(0.009 <= surface_gap(a, b) <= 0.031 for a, b in zip(objs, objs[1:]))
            checked += 1
    assert generator != "row" or checked >= 3


@pytest.mark.parametrize("user", USER_POSITIONS)
@pytest.mark.parametrize("generator", ["column", "mixed"])
def test_columns_run_near_to_far_for_the_user(generator, user):
    checked = 0
    for n, seed in cases(generator) + [(8, 11), (14, 12)]:
        s = scene(generator, seed, n, user)
        for ids in s.structures["column"]:
            objs = [s.by_id(i) for i in ids]
            coords = [user_coords(o.position, user) for o in objs]
            assert max(c[0] for c in coords) - min(c[0] for c in coords) < 1e-3, "a column shares one leftness"
            assert all(a[1] > b[1] for a, b in zip(coords, coords[1:])), "ordered near to far"
            assert all(0.009 <= surface_gap(a, b) <= 0.031 for a, b in zip(objs, objs[1:]))
            checked += 1
    assert generator != "column" or checked >= 3


@pytest.mark.parametrize("generator", ["tower", "mixed"])
def test_towers_stack(generator):
    heights = set()
    for n, seed in cases(generator) + [(8, 11), (14, 12), (20, 13)]:
        s = scene(generator, seed, n, "front")
        for ids in s.structures["tower"]:
            objs = [s.by_id(i) for i in ids]
            heights.add(len(objs))
            assert objs[0].position[2] == pytest.approx(objs[0].height / 2, abs=1e-4), "the bottom rests on the table"
            for low, high in zip(objs, objs[1:]):
                assert high.position[:2] == pytest.approx(low.position[:2], abs=1e-6)
                assert high.position[2] - low.position[2] == pytest.approx((low.height + high.height) / 2, abs=1e-4)
                assert high.radius <= low.radius
    assert heights <= {2, 3, 4, 5} and len(heights) >= 2


@pytest.mark.parametrize("user", ["front", "left"])
def test_groups_are_loose_clusters(user):
    for n, seed in cases("group"):
        s = scene("group", seed, n, user)
        assert s.structures["group"]
        for ids in s.structures["group"]:
            objs = [s.by_id(i) for i in ids]
            for o in objs:
                # Each member stands within 3 cm (circle to circle) of another member.
                nearest = min(math.dist(o.position[:2], p.position[:2]) - bounding_radius(o.kind, o.size)
                              - bounding_radius(p.kind, p.size) for p in objs if p is not o)
                assert nearest <= 0.031


@pytest.mark.parametrize("generator", BLOCK_GENERATORS)
def test_structures_are_disjoint_and_only_blocks(generator):
    for n, seed in cases(generator):
        s = scene(generator, seed, n, "front")
        members = [i for groups in s.structures.values() for ids in groups for i in ids]
        assert len(members) == len(set(members))
        assert set(strays(s)) == set(s.ids) - set(members)
        assert all(o.kind == "block" for o in s.objects)
        for i in members:
            assert len(structures_of(s, i)) == 1


def test_each_generator_records_its_structure():
    assert structure_kinds(generate("row", seed=1, n_objects=8)) [:1] == ["row"]
    assert "column" in structure_kinds(generate("column", seed=1, n_objects=8))
    assert "tower" in structure_kinds(generate("tower", seed=1, n_objects=8))
    assert "group" in structure_kinds(generate("group", seed=1, n_objects=8))
    assert structure_kinds(generate("scatter", seed=1, n_objects=8)) == []
    assert structure_kinds(generate("tabletop", seed=1, n_objects=8)) == []
    assert max(len(structure_kinds(generate("mixed", seed=s, n_objects=12))) for s in range(5)) >= 3
    assert len({generate("blocks", seed=s, n_objects=10).name.split("-")[0] for s in range(12)}) >= 4


def test_some_rows_are_one_centimetre_apart():
    gaps = []
    for seed in range(8):
        s = generate("row", seed=seed, n_objects=10)
        for ids in s.structures["row"]:
            objs = [s.by_id(i) for i in ids]
            gaps += [round(surface_gap(a, b), 3) for a, b in zip(objs, objs[1:])]
    assert 0.01 in gaps and max(gaps) > 0.015


def test_tabletop_clutter_has_duplicates_and_ambiguity_varies():
    ambiguous = 0
    for seed in range(10):
        s = generate("tabletop", seed=seed, n_objects=10)
        kinds = [o.kind for o in s.objects]
        assert len(set(kinds)) < len(kinds), "several of a kind"
        looks = [(o.kind, o.color) for o in s.objects]
        ambiguous += len(set(looks)) < len(looks)
        assert {o.kind for o in s.objects} - {"block"}, "household objects, not only blocks"
    assert 0 < ambiguous < 10, "some scenes hold two alike, others not"


@pytest.mark.parametrize("generator,n", [("tabletop", 21), ("tabletop", 1), ("row", 41), ("mixed", 50),
                                         ("blocks", 0), ("scatter", -3), ("tower", 2.5)])
def test_impossible_counts_are_clear_errors(generator, n):
    with pytest.raises(ValueError, match=r"n_objects=") as err:
        generate(generator, seed=0, n_objects=n)
    assert isinstance(err.value, SceneError)
    assert generator in str(err.value)


def test_unknown_generator_and_user_are_clear_errors():
    with pytest.raises(SceneError, match="unknown generator 'pyramid'; choose one of tabletop"):
        generate("pyramid")
    with pytest.raises(SceneError, match="unknown user position 'above'"):
        generate("row", user="above")


def test_scenes_repeat_across_processes():
    """No hash-seeded or global randomness: another interpreter builds the very same scene."""
    code = "from world.generate import generate; print(generate('mixed', seed=7, n_objects=15, user='left').to_json())"
    env = dict(os.environ, PYTHONHASHSEED="123")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env=env, check=True).stdout
    assert out.strip() == generate("mixed", seed=7, n_objects=15, user="left").to_json()


def settle(scene, steps=480):
    """Largest drift (m) and tilt (degrees) of any object after `steps` physics steps (2 s)."""
    cid = pybullet.connect(pybullet.DIRECT)
    try:
        pybullet.setGravity(0, 0, -9.81, physicsClientId=cid)
        load_table(cid)
        bodies = load_scene_bodies(cid, scene)
        for _ in range(steps):
            pybullet.stepSimulation(physicsClientId=cid)
        drift = tilt = 0.0
        for o in scene.objects:
            p, q = pybullet.getBasePositionAndOrientation(bodies[o.id], physicsClientId=cid)
            drift = max(drift, math.dist(p, o.position))
            tilt = max(tilt, math.degrees(math.acos(max(-1.0, min(1.0, 1 - 2 * (q[0] ** 2 + q[1] ** 2))))))
        return drift, tilt
    finally:
        pybullet.disconnect(cid)


@pytest.mark.parametrize("generator", list(GENERATORS))
def test_generated_scenes_stand_still_in_physics(generator):
    """Real pybullet: towers rest, nothing interpenetrates, nothing tips (centres at the right z)."""
    drift, tilt = settle(generate(generator, seed=1, n_objects=10))
    assert drift < 0.005 and tilt < 3.0


@pytest.mark.slow
@pytest.mark.parametrize("user", USER_POSITIONS)
@pytest.mark.parametrize("generator", list(GENERATORS))
def test_crowded_scenes_stand_still_in_physics(generator, user):
    drift, tilt = settle(generate(generator, seed=2, n_objects=20 if generator == "tabletop" else 40, user=user))
    assert drift < 0.005 and tilt < 3.0


@pytest.mark.parametrize("generator", ["mixed", "row", "column", "scatter"])
def test_separate_units_stand_apart_from_rows_and_columns(generator):
    """Blocks of different units are >= 3.5 cm apart (face to face along the centre line), blocks
    next to each other in a row or column 1..3 cm: geometry alone tells where a row ends."""
    for n, seed in cases(generator) + [(20, 14)]:
        s = scene(generator, seed, n, "front")
        unit_of = {}
        for kind, groups in s.structures.items():
            for k, ids in enumerate(groups):
                unit_of.update({i: (kind, k) for i in ids})
        for i, a in enumerate(s.objects):
            for b in s.objects[i + 1:]:
                if unit_of.get(a.id, a.id) != unit_of.get(b.id, b.id):
                    assert surface_gap(a, b) >= UNIT_SEPARATION - 1e-4, (a, b)


@pytest.mark.parametrize("user", ["front", "left"])
@pytest.mark.parametrize("generator", list(GENERATORS))
def test_every_free_object_has_a_clear_grasp(generator, user):
    """Uncrowded scenes leave room for the fingers and palm (world/grasp.py's planner) around every
    object with nothing on top: a block in a row 1 cm apart, a group's blocks, a tower's top."""
    for n, seed in [(6, 21), (12, 22)]:
        s = scene(generator, seed, n, user)
        assert blocked(s.objects) == [], s.to_json()


@pytest.mark.slow
@pytest.mark.parametrize("generator", list(GENERATORS))
def test_layouts_never_box_an_object_in_for_the_real_arm(generator):
    """The real arm in pybullet tries each object with nothing on top (and undoes the pick): the
    layout's part is that none is refused for want of room, or reach. Slips are the sim's to
    count (python -m world.bench), and objects wider than the open gripper no layout can help."""
    from world.outcome import OUT_OF_REACH, TOO_CLOSE
    from world.sim import Sim

    s = generate(generator, seed=31, n_objects=10)
    picked = tried = 0
    with Sim(s) as sim:
        for o in s.objects:
            if covered(o, s.objects):
                continue
            tried += 1
            result = sim.pick(o.id)
            assert result.reason not in (TOO_CLOSE, OUT_OF_REACH), (o, result)
            if result.ok:
                picked += 1
                sim.undo()
    assert picked >= 0.75 * tried > 0


@pytest.mark.slow
def test_generator_bench_prints_one_json_line(capsys):
    from world.generators.bench import main

    assert main(["--json", "--seeds", "1"]) == 0
    line = capsys.readouterr().out.strip()
    result = json.loads(line)
    assert "\n" not in line and result["scenes"] == len(GENERATORS) * 3 * len(USER_POSITIONS)
    assert result["boxed_in_share_8"] <= 0.01
