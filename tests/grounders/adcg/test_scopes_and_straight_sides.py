"""A structure named first scopes the rest, "behind X" is straight behind it, and a place said with its
structure after a landmark is the landmark's (issue 13: "chains"), on scenes written here for each
place the person can stand (the same layout, in their view, turned onto the table for front, behind,
left and right).

- Scope (grounders/adcg/scope.py): "in the clump, the one right of the one closest to me" ranks both
  "closest to me" and "right of" among the clump's blocks; a landmark the rest names outside the
  scope ("in the clump, the one nearest the red block") still counts.
- Straight sides (space.in_side_cone, Geometry.side_rank): of a block straight behind the mug and a
  nearer one behind it but well to one side, "behind the mug" is the straight one.
- Nesting (grounders/adcg/phrases.py): "in front of the one in the middle of the column" and "the
  block in the near row in front of the red one at the left end of the far row".
"""

import pytest

from grounders.adcg import scope
from world.frames import user_to_robot
from world.scene import Scene, SceneObject

USERS = ("front", "behind", "left", "right")
CENTRE = (0.5, 0.0)


def _laid(user: str, spec) -> Scene:
    """Objects given as (id, kind, colour, leftness, nearness) offsets from the table centre in the
    person's view, turned onto the table for a person standing at `user`."""
    objs = []
    for i, kind, color, left, near in spec:
        dx, dy = user_to_robot(left, near, user)
        z = {"block": 0.025, "mug": 0.045}[kind]
        objs.append(SceneObject(i, kind, color, (round(CENTRE[0] + dx, 4), round(CENTRE[1] + dy, 4), z), size="medium"))
    return Scene(objects=tuple(objs), user=user)


# A clump of four white blocks (a nearest me, b to its right, c to its left, d farthest), a row of three
# white blocks nearer me than all of them, and a red block far off to the right.
CLUMP = ((1, "block", "white", 0.12, -0.04), (2, "block", "white", 0.06, -0.10), (3, "block", "white", 0.18, -0.10),
         (4, "block", "white", 0.12, -0.16),
         (5, "block", "white", -0.15, 0.12), (6, "block", "white", -0.07, 0.12), (7, "block", "white", 0.01, 0.12),
         (8, "block", "red", -0.20, -0.22))


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, gold", [
    ("in the clump, the one right of the one closest to me", 2),
    ("big clump, the one to the right of the one nearest me", 2),
    ("In the group, grab the block that's right of the one nearest to me.", 2),
    ("clump: the one left of the one closest to me", 3),
    ("in the clump, the block nearest me", 1),
    ("of the blocks in the clump, the one farthest from me", 4),
    ("looking at the clump, could you take the block in it closest to me", 1),
    ("from the clump take the one in front of the one farthest from me", 1),
    ("in the clump take the block nearest the red block", 2),
    ("within the cluster, pick up the cube that is closest to the red one", 2),
    ("of the four in that clump, the one nearest me", 1),
    ("of the three in the row - the leftmost", 7),
])
def test_a_structure_named_first_scopes_every_part_after_it(grounder, user, text, gold):
    g = grounder.ground(text, _laid(user, CLUMP))
    assert g.referents == (gold,) and not g.ambiguous, g


@pytest.mark.parametrize("text, parts", [
    ("in the big clump, the one right of the one closest to me", ("the big clump", "the one right of the one closest to me")),
    ("of the blocks in the back row - the one left of the red one", ("the blocks in the back row", "the one left of the red one")),
    ("from the short row take the block nearest to the cluster", ("the short row", "take the block nearest to the cluster")),
    ("looking at the column on my right, take the block in it nearest to me",
     ("the column on my right", "take the block nearest to me")),
    ("the tall tower, take its top block", ("the tall tower", "take the top block")),
    ("of the three in that cluster, the one on your left", ("the cluster of three", "the one on your left")),
])
def test_split_finds_the_scope_and_the_rest(text, parts):
    said = scope.split(text)
    assert said is not None and (said.scope, said.rest) == parts


@pytest.mark.parametrize("text", [
    "take the red block, then the blue one",
    "the blocks, all of them",
    "pick up the block in the row, not the red one",
    "put the red block in the row",
    "the red block",
])
def test_split_leaves_what_names_no_scope(text):
    assert scope.split(text) is None


# The red mug in the middle; straight behind it (away from the person) a green block; nearer the mug but
# well off to the left (and so more "left of" than "behind") a blue block; behind it and a little to the
# right, farther off, a yellow block. In front of the mug, straight, a white block; nearer but off to the
# right, a black one.
STREET = ((1, "mug", "red", 0.0, 0.0), (2, "block", "green", -0.01, -0.20), (3, "block", "blue", 0.12, -0.10),
          (4, "block", "yellow", -0.10, -0.15), (5, "block", "white", 0.0, 0.17), (6, "block", "black", -0.11, 0.07))


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, gold", [
    ("the block behind the red mug", 2),
    ("pick up the block straight behind the mug", 2),
    ("grab whatever's directly behind the red mug", 2),
    ("the cube sitting behind the mug", 2),
    ("take the block that is behind the cup", 2),
    ("block behind mug", 2),
    ("get me the one right behind the red mug", 2),
    ("the block in front of the mug", 5),
    ("grab the cube that's straight in front of the red cup", 5),
    ("the one directly in front of the mug please", 5),
])
def test_behind_and_in_front_mean_straight_that_way(grounder, user, text, gold):
    g = grounder.ground(text, _laid(user, STREET))
    assert g.referents == (gold,) and not g.ambiguous, g


# A column of five blue blocks running away from the person; a far row
# (red at its left end, then white, white, red) and a near row of three white blocks, each in front
# of one far-row block.
LINES = ((1, "block", "blue", -0.15, 0.16), (2, "block", "blue", -0.15, 0.10), (3, "block", "blue", -0.15, 0.04),
         (4, "block", "blue", -0.15, -0.02), (5, "block", "blue", -0.15, -0.08),
         (8, "block", "red", 0.20, -0.16), (9, "block", "white", 0.13, -0.16), (10, "block", "white", 0.06, -0.16),
         (11, "block", "red", -0.01, -0.16),
         (12, "block", "yellow", 0.20, -0.02), (13, "block", "yellow", 0.13, -0.02), (14, "block", "yellow", 0.06, -0.02))


@pytest.mark.parametrize("user", ("front", "behind"))
@pytest.mark.parametrize("text, gold", [
    ("the block in the near row in front of the red one at the left end of the far row", 12),
    ("take the block in front of the red one at the left end of the far row", 12),
    ("the block in the near row that's right in front of the red block at the left end of the back row", 12),
    ("grab the one in front of the red block at the right end of the far row", 14),
    ("take the block in front of the one in the middle of the column", 2),
    ("the cube behind the one in middle of the column", 4),
    ("the block behind the yellow one at the left end of the near row", 8),
])
def test_a_place_said_with_its_structure_is_the_landmarks(grounder, user, text, gold):
    g = grounder.ground(text, _laid(user, LINES))
    assert g.referents == (gold,) and not g.ambiguous, g
