"""Whose side, said again after the description ("the green one on the left - your left, not mine",
"the tower on your left, robot's left, I mean", "on my left, not yours", "your left, not mine: the tower on
that side"), and a pair named by no side of its own, then its member ("of the green pair, the one on your
left"). Read by grounders/viewpoint.py (`_owned_again`, `_NOT_MINE`) and grounders/adcg/pair_units.py
(`_the_only_pair`); issue 13. Scenes and phrasings written here, for each place the person stands; the
expected object is worked out from the frames, not written in."""

import pytest

from tests.grounders.adcg.as_seen import at
from world.frames import ROBOT_LEFT, user_coords
from world.scene import Scene, SceneObject

USERS = ("front", "behind", "left", "right")


def _b(i: int, color: str, x: float, y: float, z: float = 0.025) -> SceneObject:
    return SceneObject(i, "block", color, (x, y, z))


def _two_green(user: str) -> Scene:
    """Two green blocks apart on both axes (1 on the robot's left and nearer it, 2 on its right and
    farther), other colours around, and a two-high tower on the robot's right."""
    return Scene(objects=(_b(1, "green", 0.40, 0.14), _b(2, "green", 0.56, -0.10), _b(3, "red", 0.66, 0.22),
                          _b(4, "blue", 0.34, -0.22), _b(5, "red", 0.62, -0.25), _b(6, "yellow", 0.62, -0.25, 0.075)),
                 user=user)


def _towers(user: str) -> Scene:
    """A tower of three on the robot's left (7 red, 8 yellow, 9 blue on top), one of two on its right
    (10 white, 11 black on top), a green block and a red one on the table."""
    return Scene(objects=(_b(7, "red", 0.55, 0.2), _b(8, "yellow", 0.55, 0.2, 0.075), _b(9, "blue", 0.55, 0.2, 0.125),
                          _b(10, "white", 0.5, -0.2), _b(11, "black", 0.5, -0.2, 0.075), _b(12, "green", 0.4, 0.0),
                          _b(13, "red", 0.68, 0.0)), user=user)


def _greens(scene: Scene) -> list[SceneObject]:
    return [o for o in scene.objects if o.color == "green"]


def _robot_left(objs) -> int:
    return max(objs, key=lambda o: o.position[0] * ROBOT_LEFT[0] + o.position[1] * ROBOT_LEFT[1]).id


def _my_left(objs, user: str) -> int:
    return max(objs, key=lambda o: user_coords(o.position, user)[0]).id


def _my_right(objs, user: str) -> int:
    return min(objs, key=lambda o: user_coords(o.position, user)[0]).id


ROBOT_LEFT_SAID = [
    "the green block on the left, your left, not mine",
    "the left green one - the robot's left",
    "grab the green cube on the left (your left, not mine)",
    "of the two green blocks, the left one - your left, I mean",
    "the green block on your left - your left, not mine",
    "pick up the green one on the left... your left, robot, not mine",
    "green block, leftmost - robot's left",
    "the green cube to the left; i mean your left",
]


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text", ROBOT_LEFT_SAID)
def test_the_robots_side_said_again_after_the_description(grounder, user, text):
    scene = _two_green(user)
    g = grounder.ground(text, scene)
    assert g.referents == (_robot_left(_greens(scene)),) and not g.ambiguous, g


MY_SIDE_SAID = [
    ("the green one on my left, not yours", _my_left),
    ("the leftmost green block - my left, not the robot's", _my_left),
    ("take the green block on the right - my right, not yours", _my_right),
    ("the green block on the left, my left, not yours", _my_left),
    ("the green cube to my right - not the robot's", _my_right),
    ("grab the green one on your left - no, my left, not yours", _my_left),
    ("the right green block (my right, not the robot's)", _my_right),
    ("the green block on the left - i mean my left", _my_left),
]


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, side", MY_SIDE_SAID)
def test_the_persons_own_side_said_again(grounder, user, text, side):
    scene = _two_green(user)
    g = grounder.ground(text, scene)
    assert g.referents == (side(_greens(scene), user),) and not g.ambiguous, g


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text", [
    "the green block nearest to me, not you",
    "the green block nearest me - me, not you",
    "the green one closest to me, not the robot",
])
def test_whose_nearness_said_again(grounder, user, text):
    scene = _two_green(user)
    g = grounder.ground(text, scene)
    near = max(_greens(scene), key=lambda o: user_coords(o.position, user)[1]).id
    assert g.referents == (near,) and not g.ambiguous, g


TOWER_ON_ROBOTS_LEFT = [
    "the tower on your left, robot's left, I mean, the top block",
    "the top block of the tower on your left - the robot's left",
    "your left, robot, not mine: the tower on that side - take its top block",
    "top block of the tower to your left (your left, not mine)",
    "the top one on the stack on your left, your left not mine",
    "the robot's left: the tower on that side, its top block",
    "grab the top block off the left tower - your left, I mean",
    "on the left, the tower - robot's left - the block on top",
]


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text", TOWER_ON_ROBOTS_LEFT)
def test_a_tower_on_the_robots_side_said_again(grounder, user, text):
    g = grounder.ground(text, _towers(user))
    assert g.referents == (9,) and not g.ambiguous, g


def _green_pair(user: str) -> Scene:
    """Two green blocks touching along the person's left-right axis (and off the robot's axis), the only
    pair on the table; single blocks of other colours around."""
    a, b = at(0.03, 0.0, user), at(-0.025, 0.0, user)
    return Scene(objects=(_b(1, "green", *a), _b(2, "green", *b), _b(3, "red", *at(0.22, 0.15, user)),
                          _b(4, "blue", *at(-0.2, -0.16, user)), _b(5, "yellow", *at(0.2, -0.18, user))), user=user)


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, side", [
    ("of the green pair, the one on my left", _my_left),
    ("the left cube of the pair", _my_left),
    ("in the pair, the block on my right", _my_right),
    ("of the pair the one on the left", _my_left),
    ("the green pair - the right one", _my_right),
    ("from the pair, take the left block", _my_left),
    ("the rightmost block of the green pair", _my_right),
    ("the pair, the one to my left", _my_left),
])
def test_a_pair_named_by_no_side_then_its_member(grounder, user, text, side):
    scene = _green_pair(user)
    g = grounder.ground(text, scene)
    assert g.referents == (side(_greens(scene), user),) and not g.ambiguous, g


def _yellow_slant(user: str) -> Scene:
    """Four yellow blocks on a slant (1 nearest the robot base, 4 farthest), so each place the person
    stands sees them at four nearnesses; a purple mug nearer the robot than any, a red and a blue block."""
    objs = [_b(1 + k, "yellow", 0.38 + 0.09 * k, 0.20 - 0.09 * k) for k in range(4)]
    objs += [SceneObject(5, "mug", "purple", (0.33, -0.12, 0.045)), _b(6, "red", 0.62, -0.22), _b(7, "blue", 0.5, 0.3)]
    return Scene(objects=tuple(objs), user=user)


def _nearest_me(scene: Scene, user: str) -> int:
    return max((o for o in scene.objects if o.color == "yellow"), key=lambda o: user_coords(o.position, user)[1]).id


def _farthest_me(scene: Scene, user: str) -> int:
    return min((o for o in scene.objects if o.color == "yellow"), key=lambda o: user_coords(o.position, user)[1]).id


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, which", [
    ("the one closest to you, of the yellow ones", lambda s, u: 1),
    ("grab the one farthest from you, uh, of the yellow ones", lambda s, u: 4),
    ("the one nearest to me - of the yellow blocks", _nearest_me),
    ("pick up the one furthest from me, out of the yellow cubes", _farthest_me),
    ("the yellow block further from me than the rest", _farthest_me),
    ("the yellow one closer to you than the other ones", lambda s, u: 1),
    ("the yellow block that is nearer to me than all the others", _nearest_me),
    ("the yellow cube farther from the robot than the rest are", lambda s, u: 4),
    ("take the one that's nearest you, among the yellow ones", lambda s, u: 1),
])
def test_the_set_said_last_and_a_comparison_with_the_rest(grounder, user, text, which):
    scene = _yellow_slant(user)
    g = grounder.ground(text, scene)
    assert g.referents == (which(scene, user),) and not g.ambiguous, g


def _near_me(objs, user: str) -> int:
    return max(objs, key=lambda o: user_coords(o.position, user)[1]).id


def _far_me(objs, user: str) -> int:
    return min(objs, key=lambda o: user_coords(o.position, user)[1]).id


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, which", [
    ("closest to me the green one", _near_me),
    ("nearest me, the green block", _near_me),
    ("furthest from you: the green cube", lambda objs, u: 2),
    ("closest to you, robot - take the green one", lambda objs, u: 1),
    ("the nearest to me, the green block please", _near_me),
    ("nearest to the robot grab the green one", lambda objs, u: 1),
    ("farthest away from me the green one", _far_me),
    ("furthest from me - pick up the green cube", _far_me),
])
def test_the_superlative_said_before_its_noun(grounder, user, text, which):
    scene = _two_green(user)
    g = grounder.ground(text, scene)
    assert g.referents == (which(_greens(scene), user),) and not g.ambiguous, g


@pytest.mark.parametrize("user", USERS)
@pytest.mark.parametrize("text, which", [
    ("which yellow block is closest to you, would you say?", lambda s, u: 1),
    ("the yellow block nearest you, wouldn't you say", lambda s, u: 1),
    ("the yellow one nearest you, don't you think?", lambda s, u: 1),
    ("the yellow block closest to you, you reckon?", lambda s, u: 1),
    ("which yellow block is nearest to you, would you agree", lambda s, u: 1),
    ("the yellow block farthest from you, if you ask me", lambda s, u: 4),
    ("the yellow cube nearest to me - don't you agree?", _nearest_me),
    ("the yellow block farthest from me, do you think?", _farthest_me),
])
def test_a_tag_question_asking_the_robot_to_agree(grounder, user, text, which):
    scene = _yellow_slant(user)
    g = grounder.ground(text, scene)
    assert g.referents == (which(scene, user),) and not g.ambiguous, g
