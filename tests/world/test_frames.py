"""The direction convention (DESIGN.md): whose left, whose near side, for each place the user stands."""

import json

import pytest

from world.frames import LEFT, NEAR, frame_coords, user_coords, user_to_robot
from world.scene import load_scene


def _cases(data_dir):
    return [json.loads(line) for line in (data_dir / "conventions.jsonl").read_text().splitlines() if line.strip()]


@pytest.mark.parametrize("user", ["front", "behind", "left", "right"])
def test_frames_are_orthonormal_and_invertible(user):
    lx, ly = LEFT[user]
    nx, ny = NEAR[user]
    assert lx * nx + ly * ny == 0
    point = (0.55, -0.12)
    assert user_to_robot(*user_coords(point, user), user) == pytest.approx(point)


def test_convention_cases_follow_from_frames(data_dir):
    """The single-object direction cases of conventions.jsonl, re-derived from world.frames."""
    checked = 0
    for case in _cases(data_dir):
        scene = load_scene(data_dir / case["scene"])
        text = case["text"]
        frame = "robot" if " your " in f" {text} " or text.endswith("you") else "user"
        coords = {o.id: frame_coords(o.position, frame, scene.user) for o in scene.objects}
        if "row" in text or "column" in text or "tower" in text:
            continue
        if text.endswith("left"):
            pick = max(coords, key=lambda i: coords[i][0])
        elif text.endswith("right"):
            pick = min(coords, key=lambda i: coords[i][0])
        elif "closest to" in text:
            pick = max(coords, key=lambda i: coords[i][1])
        elif "back" in text:
            pick = min(coords, key=lambda i: coords[i][1])
        else:
            continue
        assert [pick] == case["gold_referents"], case["id"]
        checked += 1
    assert checked == 14
