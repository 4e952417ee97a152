"""The generators' by-hand mode (issue 13): deterministic, valid, structures laid as a person does,
and the default output untouched."""

import math

import pytest

from world.frames import frame_coords
from world.generate import generate
from world.scene import SceneError

# sha256 of default scenes as generated before the by-hand mode existed (see the last test).
DEFAULT_DIGEST = "2e4ef4813a9e5cdf8183577274c10e7c37dbe661413ec7d63452e765217249d2"


def _scene_dict(*args, **kw):
    scene = generate(*args, **kw)
    return scene.to_json(), scene.structures, scene.name


@pytest.mark.parametrize("name", ["row", "column", "tower", "mixed", "blocks"])
def test_by_hand_scenes_repeat_exactly(name):
    assert _scene_dict(name, 3, 10, "front", by_hand=True) == _scene_dict(name, 3, 10, "front", by_hand=True)


def test_by_hand_differs_from_the_default_and_leaves_it_alone():
    default = _scene_dict("row", 5, 8, "front")
    assert _scene_dict("row", 5, 8, "front", by_hand=True) != default
    assert _scene_dict("row", 5, 8, "front", by_hand=False) == default


def test_tabletop_has_no_by_hand_mode():
    with pytest.raises(SceneError, match="no by-hand mode"):
        generate("tabletop", 0, 6, by_hand=True)


def _user_xy(scene, ids):
    obj = {o.id: o for o in scene.objects}
    return [frame_coords(obj[i].position, "user", scene.user) for i in ids]


def test_by_hand_lines_are_skewed_or_uneven_but_within_the_bounds():
    skewed = uneven = 0
    for seed in range(12):
        scene = generate("row", seed, 8, "left", by_hand=True)
        for ids in scene.structures["row"]:
            pts = _user_xy(scene, ids)
            (l0, n0), (l1, n1) = pts[0], pts[-1]
            angle = math.degrees(math.atan2(abs(n1 - n0), abs(l1 - l0)))
            assert angle <= 25.0 + 1e-6  # the chord never turns past the by-hand bound
            steps = [math.dist(a, b) for a, b in zip(pts, pts[1:])]
            skewed += angle > 3.0
            uneven += max(steps) - min(steps) > 0.005
    assert skewed and uneven


def test_by_hand_towers_stack_off_centre_by_at_most_a_third():
    off = 0
    for seed in range(8):
        scene = generate("tower", seed, 8, "front", by_hand=True)
        obj = {o.id: o for o in scene.objects}
        for ids in scene.structures["tower"]:
            for a, b in zip(ids, ids[1:]):
                d = math.dist(obj[a].position[:2], obj[b].position[:2])
                assert d <= 2 * min(obj[a].radius, obj[b].radius) / 3 + 1e-9
                off += d > 0.003
    assert off


def test_default_scenes_are_the_ones_generated_before_the_by_hand_mode():
    # The digest of these scenes as generated before by_hand existed: transcripts replay them.
    import hashlib

    from world.generate import GENERATORS
    h = hashlib.sha256()
    for name in GENERATORS:
        for seed in range(4):
            for user in ("front", "left"):
                s = generate(name, seed, 6 if name == "tabletop" else 10, user)
                h.update((s.to_json() + repr(s.structures) + s.name).encode())
    assert h.hexdigest() == DEFAULT_DIGEST
