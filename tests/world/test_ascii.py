"""The ASCII map: a fixed scene against its expected text, held objects, stacks, the picture
turning with the user, and the width limit."""

import pytest

from world.ascii import render_map, stacks
from world.frames import user_coords
from world.generate import generate
from world.scene import USER_POSITIONS, Scene, SceneObject

EXPECTED = """\
+----------------------------R-----------------------------+
|                                                          |
|                                                          |
|                                                          |
|                                                          |
|                                                          |
|                                                          |
|                                                          |
|                    *b1*                                  |
|                                                          |
|                                                          |
|                                                          |
|                                     .....                |
|                                    ...m2..               |
|           b4^2                      .....                |
|                                                          |
|                                                          |
|                                                          |
|                                                          |
|                                                          |
|                                                          |
+----------------------------------------------------------+
                            ^ you
you (user front): bottom edge.  R robot: top edge, across
      the table.
gripper: holding c5 (white can).  robot frame on the map: +x
      down, +y right.
last: picked 5 (white can) from 0.35, 0.25
legend (b block, m mug, c can; at = robot x, y in m):
   b1 red    small  block  at 0.45, -0.10  <- last target
   m2 blue   medium mug    at 0.60, +0.15
   b3 green  small  block  at 0.62, -0.22  stack (1/2)
   b4 yellow small  block  at 0.62, -0.22  stack (2/2)
   c5 white  medium can    at 0.35, +0.25  held"""


def fixed_scene(user="front"):
    objs = (SceneObject(1, "block", "red", (0.45, -0.10, 0.02), "small"),
            SceneObject(2, "mug", "blue", (0.60, 0.15, 0.045)),
            SceneObject(3, "block", "green", (0.62, -0.22, 0.02), "small"),
            SceneObject(4, "block", "yellow", (0.62, -0.22, 0.06), "small"),
            SceneObject(5, "can", "white", (0.35, 0.25, 0.055)))
    return Scene(objects=objs, user=user)


def map_rows(text):
    """The rows inside the border, without the frame."""
    lines = text.splitlines()
    end = next(i for i in range(1, len(lines)) if lines[i].startswith("+"))
    return [line[1:-1] for line in lines[1:end]]


def find(text, label):
    """(row, centre column) of a label on the map."""
    for r, row in enumerate(map_rows(text)):
        start = row.find(label)
        while start >= 0:
            after = row[start + len(label): start + len(label) + 1]
            if not after.isdigit():  # b1 must not match b12
                return r, start + len(label) / 2
            start = row.find(label, start + 1)
    raise AssertionError(f"{label} not on the map:\n{text}")


def test_fixed_scene_matches_expected_text():
    got = render_map(fixed_scene(), held=5, highlight=1, summary="picked 5 (white can) from 0.35, 0.25", width=60)
    assert got == EXPECTED


def test_held_object_leaves_the_table_and_is_named():
    text = render_map(fixed_scene(), held=2)
    assert "m2" not in "\n".join(map_rows(text))
    assert "holding m2" in text
    assert any(line.strip().startswith("m2 ") and line.rstrip().endswith("held") for line in text.splitlines())
    assert "c5" in "\n".join(map_rows(render_map(fixed_scene(), held=2)))


def test_stack_shows_its_height_and_top():
    text = render_map(fixed_scene())
    assert "b4^2" in text and "b3" not in "\n".join(map_rows(text))
    assert [[o.id for o in pile] for pile in stacks(fixed_scene()) if len(pile) > 1] == [[3, 4]]
    tower = generate("tower", seed=4, n_objects=9)
    text = render_map(tower)
    for ids in tower.structures["tower"]:
        assert f"b{ids[-1]}^{len(ids)}" in text


def test_highlight_is_starred_once():
    text = render_map(fixed_scene(), highlight=2)
    assert "*m2*" in text and text.count("*") == 2
    assert "<- last target" in text


@pytest.mark.parametrize("user", USER_POSITIONS)
def test_each_user_position_turns_the_picture(user):
    """Left on the map is the user's left and the bottom is the user's side, for every position."""
    scene = fixed_scene(user)
    text = render_map(scene, width=72)
    (r1, c1), (r2, c2) = find(text, "b1"), find(text, "m2")
    (l1, n1), (l2, n2) = user_coords(scene.by_id(1).position, user), user_coords(scene.by_id(2).position, user)
    assert (c1 < c2) == (l1 > l2), "the one more to the user's left is drawn further left"
    assert (r1 < r2) == (n1 < n2), "the one nearer the user is drawn lower"
    assert f"(user {user})" in text


def test_robot_marker_sits_on_its_real_edge():
    edges = {}
    for user in USER_POSITIONS:
        lines = render_map(fixed_scene(user)).splitlines()
        rows = map_rows("\n".join(lines))
        if "R" in lines[0]:
            edges[user] = "top"
        elif "R" in lines[len(rows) + 1]:
            edges[user] = "bottom"
        else:
            edges[user] = "left" if any(line.startswith("R") for line in lines) else "right"
    assert edges == {"front": "top", "behind": "bottom", "left": "right", "right": "left"}


@pytest.mark.parametrize("width", [40, 72, 100, 300])
def test_forty_objects_fit_the_width_and_every_object_is_listed(width):
    scene = generate("mixed", seed=1, n_objects=40)
    text = render_map(scene, width=width, summary="placed 7 (red block) on 12 " * 6)
    assert max(len(line) for line in text.splitlines()) <= min(width, 100)
    assert text.isascii()
    legend = text.split("legend (")[1]
    for o in scene.objects:
        assert f" b{o.id} " in legend


def test_structures_are_named_in_the_legend():
    scene = generate("row", seed=2, n_objects=6)
    first_row = scene.structures["row"][0]
    text = render_map(scene)
    line = next(x for x in text.splitlines() if x.strip().startswith(f"b{first_row[0]} "))
    assert f"row 1 (1/{len(first_row)})" in line


def test_empty_table_and_unknown_ids_still_draw():
    text = render_map(Scene(objects=()), held=3, highlight=9, width=40)
    assert "legend: no objects" in text and "holding 3" in text
    assert max(len(line) for line in text.splitlines()) <= 40


def test_text_from_outside_is_kept_ascii():
    scene = Scene(objects=(SceneObject(1, "can", "red", (0.5, 0.0, 0.055), label="caf\u00e9"),))
    text = render_map(scene, summary="picked 1 (red can \u2014 caf\u00e9)")
    assert text.isascii() and "label 'caf?'" in text and "last: picked 1 (red can ? caf?)" in text
