"""Relation words people use and chains said with a restatement, on scenes laid here (issue 13, "chains").

Each class is said many ways on its own scene, with the person at different sides of the table:
touching a landmark ("up against", "flush against", "pressed against") is next to it; a side said as a
comparison ("further back than X", "closer to me than X") is that side of X; a side left open ("across
from", "opposite", "facing", "level with", "abreast of") is the side where one object of the description
stands straight out from X, across the gap from X's own line; a description that opens on its relation
("left of the one behind the black block") means the one standing there; a dash and a restatement after a
chain ("- so two steps left from the yellow") leave the chain's reading; "right in the centre" names no
side; a letter label ending the line after a relation ("behind A") is the label.
"""

import pytest

from grounders.discourse import restated
from world.frames import user_to_robot
from world.scene import Scene, SceneObject

CENTRE = (0.5, 0.0)


def laid(user: str, items) -> Scene:
    """A scene from (id, kind, colour, rightward, nearness) offsets from the table centre, in `user`'s view."""
    objs = []
    for oid, kind, colour, right, near, *label in items:
        dx, dy = user_to_robot(-right, near, user)
        z = {"block": 0.025, "can": 0.06, "mug": 0.045}[kind]
        objs.append(SceneObject(oid, kind, colour, (CENTRE[0] + dx, CENTRE[1] + dy, z), size="medium",
                                label=label[0] if label else None))
    return Scene(objects=tuple(objs), user=user)


def facing(user: str) -> Scene:
    """Two lines across the person's view, a gap between them, unevenly spaced and a little skewed: the far
    line red, blue, green, yellow (1-4, left to right); the near line white, black, white, purple (5-8).
    A red can far to the left (9) with an orange block touching its right side (10); a green mug at the
    front right, apart (11)."""
    far = [(1, "red", -0.10), (2, "blue", -0.03), (3, "green", 0.045), (4, "yellow", 0.11)]
    near = [(5, "white", -0.10), (6, "black", -0.025), (7, "white", 0.04), (8, "purple", 0.115)]
    items = [(i, "block", c, x, -0.09 + 0.008 * k) for k, (i, c, x) in enumerate(far)]
    items += [(i, "block", c, x, 0.09 + 0.008 * k) for k, (i, c, x) in enumerate(near)]
    items += [(9, "can", "red", -0.30, 0.0), (10, "block", "orange", -0.238, 0.0), (11, "mug", "green", 0.28, 0.17)]
    return laid(user, items)


def columns(user: str) -> Scene:
    """Two columns running toward the person: on their left red, green, blue, yellow from far to near
    (1-4); on their right four white blocks (5-8), each level with its neighbour across."""
    left = [(1, "red", -0.13), (2, "green", -0.05), (3, "blue", 0.035), (4, "yellow", 0.12)]
    items = [(i, "block", c, -0.07, n) for i, c, n in left]
    items += [(i + 4, "block", "white", 0.07 + 0.005 * k, n + 0.004) for k, (i, _, n) in enumerate(left)]
    return laid(user, items)


def grid(user: str) -> Scene:
    """Three rows of three: far row green, blue, yellow (1-3); middle row white, red, black (4-6);
    near row purple, orange, white (7-9), left to right."""
    colours = ["green", "blue", "yellow", "white", "red", "black", "purple", "orange", "white"]
    return laid(user, [(k + 1, "block", c, -0.08 + 0.08 * (k % 3), -0.08 + 0.08 * (k // 3))
                       for k, c in enumerate(colours)])


def lettered(user: str) -> Scene:
    """A 2x3 block grid lettered A-C on the far row and D-F on the near row, left to right."""
    return laid(user, [(k + 1, "block", "white", -0.07 + 0.07 * (k % 3), -0.05 + 0.1 * (k // 3), "ABCDEF"[k])
                       for k in range(6)])


USERS = ("front", "left", "behind")


def _one(grounder, text, scene, gold):
    g = grounder.ground(text, scene)
    assert g.referents == (gold,) and not g.ambiguous and not g.reason, (text, g.referents, g.reason, g.notes)


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text", [
    "the block up against the can",
    "grab the orange cube that's flush against the can",
    "the cube pressed against the can",
    "block right up against the can",
    "the one pushed against the red can",
    "take the block snug against the can",
    "pick up the block butting up against the can",
    "the block touching the can",
])
def test_touching_a_landmark_is_next_to_it(grounder, user, text):
    _one(grounder, text, facing(user), 10)


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, gold", [
    ("the block further back than the black one", 2),
    ("grab the cube that's farther away than the purple block", 4),
    ("the one a little further from me than the black block", 2),
    ("the block closer to me than the blue one", 6),
    ("pick up the block nearer me than the yellow one", 8),
    ("the cube that is closer than the green block", 7),
    ("the white block further right than the black one", 7),
    ("the block more to the left than the red one", 10),
])
def test_a_side_said_as_a_comparison(grounder, user, text, gold):
    _one(grounder, text, facing(user), gold)


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, gold", [
    ("the white block across from the green one", 7),
    ("the block opposite the red block", 5),
    ("take the cube directly opposite the yellow one", 8),
    ("grab the block facing the blue one", 6),
    ("the block straight across from the black block", 2),
    ("the one across the gap from the purple block", 4),
    ("whichever block is opposite to the white one on the far left", 1),
    ("the block left of the one across from the green block", 6),  # an open side inside a chain
])
def test_across_is_over_the_gap(grounder, user, text, gold):
    _one(grounder, text, facing(user), gold)


@pytest.mark.parametrize("user", ("left", "right", "front"))
@pytest.mark.parametrize("text, gold", [
    ("the white block level with the green one", 6),
    ("the white cube even with the blue block", 7),
    ("grab the white one that's abreast of the yellow one", 8),
    ("the white block side by side with the red one", 5),
    ("the block across from the blue one", 7),
    ("take the white block alongside the green block", 6),
    ("the block level with the yellow one in the other column", 8),
    ("the block in front of the one level with the red block", 6),
])
def test_level_with_is_the_same_distance_from_me(grounder, user, text, gold):
    _one(grounder, text, columns(user), gold)


def test_an_open_side_with_two_answers_asks(grounder):
    # the mug stands apart: a block straight out from it on no side, or on none clearly more than another
    g = grounder.ground("the block level with the black one", facing("front"))
    assert g.ambiguous or g.referents != (5,), g


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, gold", [
    ("left of the blue block", 1),
    ("grab behind the black one", 2),
    ("take in front of the green block", 7),
    ("right of the one behind the black block", 3),
    ("pick up left of the one in front of the yellow block", 7),
    ("just behind the purple one", 4),
    ("next to the can", 10),
    ("point at left of the green one", 2),
])
def test_a_description_that_opens_on_its_relation(grounder, user, text, gold):
    _one(grounder, text, facing(user), gold)


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, gold", [
    ("the block left of the block left of the yellow one - so two steps left from the yellow", 2),
    ("take the one in front of the blue block - in front meaning toward me", 6),
    ("grab the block right of the red one \u2013 so one step right from the red", 2),
    ("the cube behind the purple one - from where I am", 4),
    ("the block left of the one behind the purple block - follow it along to the left", 3),
    ("the white block across from the green one - that is, the one facing it", 7),
    ("the block behind the black one \u2014 i.e. the blue one", 2),
    ("the one right of the one right of the red block - two steps over from the red", 3),
])
def test_a_restatement_after_a_chain(grounder, user, text, gold):
    _one(grounder, text, facing(user), gold)


@pytest.mark.parametrize("text, split", [
    ("the block left of the yellow one - so one step left", ("the block left of the yellow one", "so one step left")),
    ("the one above the 8 \u2014 above meaning farther from me", ("the one above the 8", "above meaning farther from me")),
    ("the red block - no, the blue one", None),  # a repair, not a restatement
    ("the block behind the mug", None),
    ("the cube - the one by the can - behind it", None),
])
def test_what_counts_as_a_restatement(text, split):
    assert restated(text) == split


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, gold", [
    ("find the red block right in the centre; now take the block just beyond it", 2),
    ("the block right in the middle of the grid", 5),
    ("the block on the right in the middle row", 6),
    ("the cube sitting dead in the centre", 5),
    ("the one right in the centre", 5),
    ("locate the red one smack in the middle, then grab the one just past it", 2),
    ("first find the block right in the middle; then pick up the one left of it", 4),
    ("the block right in the centre of the near row", 8),
])
def test_right_in_the_centre_names_no_side(grounder, user, text, gold):
    _one(grounder, text, grid(user), gold)


@pytest.mark.parametrize("user", ("front", "right"))
@pytest.mark.parametrize("text, gold", [
    ("the one behind the one in front of A", 1),
    ("the block in front of A", 4),
    ("right of the one in front of A", 5),
    ("the one left of the one right of B", 2),
])
def test_a_letter_label_after_its_relation(grounder, user, text, gold):
    _one(grounder, text, lettered(user), gold)


def yard(user: str) -> Scene:
    """A row of four blocks at the back (1-4, left to right); in front of its right end a tower of three
    (5 bottom, 6, 7 top), in front of its left end a tower of two (8 bottom, 9 top)."""
    items = [(k + 1, "block", c, -0.12 + 0.08 * k, -0.1) for k, c in enumerate(["red", "blue", "green", "yellow"])]
    items += [(5 + k, "block", c, 0.2, 0.08) for k, c in enumerate(["white", "black", "purple"])]
    items += [(8 + k, "block", c, -0.2, 0.08) for k, c in enumerate(["orange", "white"])]
    scene = laid(user, items)
    stacked = {6: 1, 7: 2, 9: 1}
    return Scene(objects=tuple(SceneObject(o.id, o.kind, o.color, (*o.position[:2], 0.025 + 0.05 * stacked.get(o.id, 0)),
                                           size=o.size) for o in scene.objects), user=user)


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, gold", [
    ("find the taller tower first, and then take the block from the row that is closest to it", 4),
    ("spot the short stack, then grab the block in the row nearest to it", 1),
    ("look at the tall tower; now take the block in the row closest to it", 4),
    ("first find the shorter tower, and then give me the block of the row that's nearest to it", 1),
    ("you'll see a short tower; grab the block in the row nearest to it", 1),
    ("check out the tall stack - take the block in the row that is closest to it", 4),
    ("find the tall pile and then pick up the block along the row that's nearest to it", 4),
    ("find the tall tower, then take its top block", 7),  # its members: framing's, as before
])
def test_a_structure_set_up_then_named_as_a_landmark(grounder, user, text, gold):
    _one(grounder, text, yard(user), gold)


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, gold", [
    ("the block between the red and the green", 2),
    ("grab the block between the red and green blocks", 2),
    ("the block between the red block and the one left of the yellow block", 2),
    ("take the cube between the green one and the block on the far left of the back row", 2),
    ("the block in between the blue and the yellow", 3),
    ("pick up the block between the black one and the one in front of the yellow block", 7),
    ("the white block between the black and the purple", 7),
    ("the block between the one behind the white block on the left and the green one", 2),
])
def test_between_landmarks_that_are_described(grounder, user, text, gold):
    _one(grounder, text, facing(user), gold)


def test_between_two_neighbours_is_nothing(grounder):
    g = grounder.ground("the block between the black one and the one right of the black one", facing("front"))
    assert g.ambiguous or g.reason or g.referents != (3,), g


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, gold", [
    ("the block above the black one - above meaning farther from me", 2),
    ("the block above the one left of the purple block \u2014 above meaning further away from me", 3),
    ("grab the cube over the white one on the right, over meaning further back", 3),
    ("the block below the blue one - below meaning closer to me", 6),
    ("the one under the green block (under meaning nearer to me)", 7),
    ("take the block beneath the yellow one, beneath as in toward me", 8),
    ("the block left of the one above the purple one - above meaning away from me", 3),
    ("the block above the black one, with above meaning further from where i am", 2),
])
def test_a_height_word_glossed_as_a_side(grounder, user, text, gold):
    _one(grounder, text, facing(user), gold)


def tins(user: str) -> Scene:
    """A red can (1) with a green block touching its right side (2); behind that block a blue one (3), in
    front of it a yellow one (4), right of it a white one (5); another white block far right (6) and a
    mug at the back right (7)."""
    return laid(user, [(1, "can", "red", -0.2, 0.0), (2, "block", "green", -0.142, 0.0), (3, "block", "blue", -0.142, -0.09),
                       (4, "block", "yellow", -0.142, 0.09), (5, "block", "white", -0.05, 0.005), (6, "block", "white", 0.15, 0.0),
                       (7, "mug", "green", 0.2, -0.14)])


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, gold", [
    ("the cube just behind the one that's touching the can", 3),
    ("the block in front of the block touching the can", 4),
    ("grab the block right of the one that touches the can", 5),
    ("the block behind the one up against the can", 3),
    ("the one in front of the cube that's flush against the can", 4),
    ("take the block to the right of the block abutting the can", 5),
    ("the block touching the red can", 2),
    ("the white block nearest the one touching the can", 5),
])
def test_touching_inside_a_chain(grounder, user, text, gold):
    _one(grounder, text, tins(user), gold)
