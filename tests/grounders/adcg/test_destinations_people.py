"""Destinations as people say them (issue 13 item 7): requests that wrap the move, the place said
first, softened places ("a little to the right of"), a side touched ("up against its left"),
"between it and me", landmarks said bare, rough rulers (a hand's width), a line's end named after it,
"extend the row with X", and remarks about what the move makes. Every phrasing is written here, on
two tables of our own, and each is grounded for all four places the user can stand: the tables are
laid in the user's frame (leftness, nearness off the table centre), so the answer is the same spot
in that frame. A block is 5 cm wide, a mug 9 cm; "beside" is touching plus a centimetre."""

import math

import pytest

from grounders.move_forms import command
from tests.grounders.adcg.as_seen import obj as _obj
from world import space
from world.frames import user_coords
from world.scene import Scene

USERS = ("front", "behind", "left", "right")
TOL = 0.025  # metres: the spot the grounder reports, in the user's frame




def open_table(user):
    """A red block in the middle, a blue block 16 cm to its right, a white mug to its left, a row of three
    green blocks at the back, a yellow tower of two at the front right, and an orange block at the front. Every
    spot asked for stays inside the reach whichever side the user stands on (0.195 m off the centre)."""
    objs = (_obj(1, "block", "red", 0.0, 0.0, user), _obj(2, "block", "blue", -0.16, 0.0, user),
            _obj(3, "mug", "white", 0.16, 0.03, user, 0.045),
            _obj(4, "block", "green", -0.06, -0.16, user), _obj(5, "block", "green", 0.0, -0.16, user),
            _obj(6, "block", "green", 0.06, -0.16, user),
            _obj(7, "block", "yellow", -0.22, 0.13, user), _obj(8, "block", "yellow", -0.22, 0.13, user, 0.075),
            _obj(9, "block", "orange", 0.02, 0.16, user))
    return Scene(objects=objs, user=user)


def lined_table(user):
    """A slightly skewed row of four blue blocks at the back, a column of three green ones on the left, a
    clump of three red ones at the front right, a yellow tower of two in the middle front, a white block
    alone on the right and a white mug at the front left."""
    objs = (_obj(1, "block", "blue", 0.06, -0.15, user), _obj(2, "block", "blue", 0.0, -0.14, user),
            _obj(3, "block", "blue", -0.06, -0.13, user), _obj(4, "block", "blue", -0.12, -0.125, user),
            _obj(5, "block", "green", 0.16, -0.04, user), _obj(6, "block", "green", 0.16, 0.02, user),
            _obj(7, "block", "green", 0.165, 0.08, user),
            _obj(8, "block", "red", -0.12, 0.06, user), _obj(9, "block", "red", -0.17, 0.08, user),
            _obj(10, "block", "red", -0.13, 0.12, user),
            _obj(11, "block", "yellow", 0.0, 0.1, user), _obj(12, "block", "yellow", 0.0, 0.1, user, 0.075),
            _obj(13, "block", "white", -0.18, 0.0, user), _obj(14, "mug", "white", 0.1, 0.18, user, 0.045))
    return Scene(objects=objs, user=user)


def _spot(g, scene):
    """The destination in the user's frame, off the table centre."""
    assert g.action == "place" and g.destination, g
    d = g.destination
    xy = scene.by_id(d["object"]).position[:2] if d.get("object") is not None else d["position"][:2]
    (left, near), (cl, cn) = user_coords(xy, scene.user), user_coords(space.TABLE_CENTRE, scene.user)
    return left - cl, near - cn


def check_all_users(grounder, table, text, moved, spot, tol=TOL):
    for user in USERS:
        scene = table(user)
        g = grounder.ground(text, scene)
        assert g.referents == (moved,) and not g.ambiguous, (user, text, g)
        got = _spot(g, scene)
        assert math.dist(got, spot) <= tol, (user, text, got, spot, g.notes)


def check_on(grounder, table, text, moved, target):
    for user in USERS:
        g = grounder.ground(text, table(user))
        assert g.referents == (moved,) and not g.ambiguous and g.action == "place", (user, text, g)
        assert g.destination == {"object": target}, (user, text, g.destination)


# --- a move wrapped in a request: left of the red block, touching plus a centimetre -----------------
@pytest.mark.parametrize("text", [
    "would you mind moving the orange block over to the left of the red block",
    "could you mind putting the orange block left of the red one",
    "how about sliding the orange block to the left of the red block",
    "i need the orange block moved to the left of the red block",
    "I'd like the orange cube put on the left side of the red cube",
    "the orange block, i want it to the left of the red block",
    "ok so the orange one, i'd like it moved left of the red one",
    "the orange block should go to the left of the red block",
    "the orange block needs to go on the red block's left",
    "we need the orange block placed left of the red block please",
])
def test_a_request_is_the_move_it_asks_for(grounder, text):
    check_all_users(grounder, open_table, text, 9, (0.06, 0.0))


@pytest.mark.parametrize("text", [
    "let's have the orange block on top of the yellow tower",
    "the orange block should go on top of the yellow tower",
    "could you have the orange block put on the tower",
    "i'd like the orange cube moved onto the yellow stack",
    "the orange one goes on top of the tower",
    "on top of the yellow tower, put the orange block please",
    "would you mind popping the orange block on top of the tower",
])
def test_a_request_onto_a_tower_is_its_top(grounder, text):
    check_on(grounder, open_table, text, 9, 8)


@pytest.mark.parametrize("text", [
    "i need the red block",
    "i'd like the block on the tower",
    "i need the block sitting next to the mug",
    "can i have the green one behind the red block",
    "on second thought, put the red block on the mug",
    "in the end, put the red one on the mug",
])
def test_a_request_with_no_move_in_it_stays_as_said(text):
    assert command(text) == (text, ())


# --- the place said first ------------------------------------------------------------------------
@pytest.mark.parametrize("text, spot", [
    ("behind the red block, put the orange block", (0.0, -0.06)),
    ("next to the blue block on its left, set the orange one down", (-0.10, 0.0)),
    ("two spaces right of the red block, place the orange block", (-0.11, 0.0)),
    ("at the left end of the green row, put the orange block", (0.12, -0.16)),
    ("in front of the blue block, pop the orange cube", (-0.16, 0.06)),
    ("to the left of the red one, slide the orange one", (0.06, 0.0)),
    ("between the red block and the blue block, drop the orange block", (-0.08, 0.0)),
    ("just right of the red block, stick the orange block please", (-0.06, 0.0)),
])
def test_the_place_said_first(grounder, text, spot):
    check_all_users(grounder, open_table, text, 9, spot)


# --- a place softened: "a little to the right of" is the careful spot there ----------------------
@pytest.mark.parametrize("text", [
    "pop the orange block a little to the right of the red block",
    "put the orange block slightly to the right of the red one",
    "set the orange cube a bit to the right of the red cube",
    "place the orange block just a little right of the red block",
    "move the orange block a tad to the right of the red block",
    "put orange block a little bit right of red block",
    "the orange block goes a touch to the right of the red block",
    "park the orange block a wee bit to the right of the red one",
])
def test_a_little_beside_a_landmark(grounder, text):
    check_all_users(grounder, open_table, text, 9, (-0.06, 0.0))


@pytest.mark.parametrize("text", [
    "move the orange block a little to the left",
    "slide the orange block a bit to the left",
    "nudge the orange cube slightly left",
    "shift the orange block a tiny bit to the left",
    "push the orange block a little further left",
    "move the orange block just a touch to my left",
    "scoot the orange one a smidge to the left",
    "slide the orange block a little bit more to the left",
])
def test_a_little_from_where_it_stands(grounder, text):
    check_all_users(grounder, open_table, text, 9, (0.05, 0.16), tol=0.012)


@pytest.mark.parametrize("text, spot", [
    ("set the orange block behind the red block and a little to the left", (0.0, -0.06)),
    ("put the orange block in front of the red block, slightly to the left", (0.0, 0.06)),
    ("put the orange one beside the blue block on its left and a bit forward", (-0.10, 0.0)),
])
def test_a_small_offset_after_a_landmark_keeps_the_landmark(grounder, text, spot):
    check_all_users(grounder, open_table, text, 9, spot)


# --- a side touched: "up against its left" ---------------------------------------------------------
@pytest.mark.parametrize("text", [
    "put the orange block against the left side of the red block",
    "put the orange block up against the red block on its left",
    "set the orange block right up against the left of the red block",
    "slide the orange block up against the red one's left side",
    "put the orange block touching the red block on its left",
    "place the orange cube next to the red cube to its left",
    "the orange block goes up against the left hand side of the red block",
    "move the orange block so it's touching the red block on the left side",
])
def test_against_a_side(grounder, text):
    check_all_users(grounder, open_table, text, 9, (0.06, 0.0), tol=0.015)


# --- "between it and me" is in front of it ---------------------------------------------------------
@pytest.mark.parametrize("text", [
    "put the orange block between the blue block and me",
    "set the orange block down in front of the blue block, between it and me",
    "place the orange one between me and the blue block",
    "move the orange cube right in front of the blue cube between it and me",
    "drop the orange block between the blue one and me",
    "put orange block in front of blue block between them and me",
    "stick the orange block just in front of the blue block, between that one and me",
    "slide the orange block between the blue block and myself",
])
def test_between_it_and_me(grounder, text):
    check_all_users(grounder, open_table, text, 9, (-0.16, 0.06))


@pytest.mark.parametrize("text", [
    "put the orange block between the blue block and you",
    "set the orange block between the blue block and the robot",
])
def test_between_it_and_the_robot_is_behind_it(grounder, text):
    check_all_users(grounder, open_table, text, 9, (-0.16, -0.06))


# --- distances: a landmark said bare, "where it is", rough rulers -----------------------------------
@pytest.mark.parametrize("text, spot", [
    ("put the orange block 1 space right of red block", (-0.06, 0.0)),
    ("put orange block one space to the right of red block", (-0.06, 0.0)),
    ("move the orange block 2 spaces right of where it is", (-0.08, 0.16)),
    ("move the orange block two block widths to the right of where it is now", (-0.08, 0.16)),
    ("slide the orange block one block width further over to my right", (-0.03, 0.16)),
    ("move the orange block to a spot two blocks left of the red block", (0.11, 0.0)),
    ("put the orange block in the place one space behind the red block", (0.0, -0.06)),
    ("shift the orange block one further away from me", (0.02, 0.11)),
    ("move the orange block one further right", (-0.03, 0.16)),
])
def test_distances_as_typed(grounder, text, spot):
    check_all_users(grounder, open_table, text, 9, spot)


@pytest.mark.parametrize("text, spot", [
    ("put the orange block a hand's width left of the red block", (0.115, 0.0)),
    ("put the orange block a hand width to the left of the red one", (0.115, 0.0)),
    ("place the orange block about a hand's breadth left of the red block", (0.115, 0.0)),
    ("set the orange block a hand's width behind the red block", (0.0, -0.115)),
    ("move the orange block a finger's width to the left", (0.04, 0.16)),
    ("slide the orange block a finger width to the right", (0.0, 0.16)),
    ("move the orange block a hand's width away from me", (0.02, 0.07)),
    ("nudge the orange one one finger's width left", (0.04, 0.16)),
])
def test_a_hand_and_a_finger_are_rulers(grounder, text, spot):
    check_all_users(grounder, open_table, text, 9, spot)


# --- a line's end named after it ---------------------------------------------------------------------
@pytest.mark.parametrize("text", [
    "put the white block at the end of the column nearest me",
    "put the white block at the end of the green column closest to me",
    "place the white block on the end of the column that's nearest to me",
    "set the white block at the end of the column near me",
    "add the white block to the end of the column closer to me",
    "white block goes at the end of the green column nearest me",
    "at the end of the column nearest me, put the white block",
    "put the white block at the near end of the green column",
])
def test_the_end_of_a_column_nearest_me(grounder, text):
    check_all_users(grounder, lined_table, text, 13, (0.17, 0.14), tol=0.02)


@pytest.mark.parametrize("text", [
    "put the white block at the end of the column farthest from me",
    "put the white block at the end of the green column furthest away from me",
])
def test_the_end_of_a_column_farthest_from_me(grounder, text):
    check_all_users(grounder, lined_table, text, 13, (0.16, -0.10), tol=0.02)


@pytest.mark.parametrize("text", [
    "extend the blue row with the white block",
    "extend the row with the white block on the right",
    "continue the blue row with the white block",
    "continue the row with the white block at the right end",
    "lengthen the blue row with the white block",
    "put the white block at the end of the row on the right",
    "add the white block to the right end of the blue row",
    "stick the white block on the right end of the row of blue blocks",
])
def test_extend_the_row_with_it(grounder, text):
    check_all_users(grounder, lined_table, text, 13, (-0.18, -0.12), tol=0.02)


# --- "between A and B" that the fallback parse read as one of the pair --------------------------------
@pytest.mark.parametrize("text", [
    "put the white block between the tower and the mug",
    "set the white block down between the yellow tower and the white mug",
    "place the white block in between the tower and the mug",
    "move the white block so it sits between the tower and the mug",
    "the white block goes between the mug and the yellow tower",
    "drop the white block halfway between the tower and the mug",
    "between the tower and the mug, put the white block",
    "put the white block in the gap between the yellow stack and the mug",
])
def test_between_a_tower_and_a_mug(grounder, text):
    check_all_users(grounder, lined_table, text, 13, (0.05, 0.14))


# --- remarks about what the move makes, and gaps it leaves --------------------------------------------
@pytest.mark.parametrize("text", [
    "put the orange block on top of the yellow tower, make it three high",
    "put the orange one on the tower, make it three",
    "stack the orange block on the yellow stack and make it three tall",
    "pop the orange block onto the tower, make the tower three high",
])
def test_what_the_move_makes(grounder, text):
    check_on(grounder, open_table, text, 9, 8)


@pytest.mark.parametrize("text, spot", [
    ("slide the orange block one block over to my left, so there's a gap", (0.07, 0.16)),
    ("move the orange block two spaces to my left, that's two block widths, not more", (0.12, 0.16)),
    ("move the orange block one space left and no further", (0.07, 0.16)),
    ("slide the orange block one block further over to the left so that there is a small gap", (0.07, 0.16)),
])
def test_remarks_after_a_distance(grounder, text, spot):
    check_all_users(grounder, open_table, text, 9, spot)


# --- a careful writer's words for the plain places ------------------------------------------------------
@pytest.mark.parametrize("text, spot", [
    ("put the orange block adjacent to the red block on its right side", (-0.06, 0.0)),
    ("place the orange block directly adjacent to the blue block, on its left", (-0.10, 0.0)),
    ("put the orange block so it is flush against the right side of the red block", (-0.06, 0.0)),
    ("set the orange block flush with the red block's left side", (0.06, 0.0)),
    ("place the orange block to the immediate left of the red block", (0.06, 0.0)),
    ("position the orange block to the immediate right of the red block", (-0.06, 0.0)),
    ("put the orange block at the midpoint between the red block and the blue block", (-0.08, 0.0)),
    ("move the orange block to the exact midpoint of the red block and the blue block", (-0.08, 0.0)),
    ("place the orange block at the halfway point between the red and blue blocks", (-0.08, 0.0)),
    ("position the orange block immediately behind the blue block", (-0.16, -0.06)),
])
def test_a_careful_writers_words(grounder, text, spot):
    check_all_users(grounder, open_table, text, 9, spot, tol=0.015)


@pytest.mark.parametrize("text", [
    "put the white block in with the red ones",
    "drop the white block among the red blocks",
    "set the white block down amongst the red ones",
    "put the white block in among the red blocks",
    "the white block goes in with the red blocks",
    "place the white block together with the red ones",
    "i need the white block moved in with the red ones",
    "pop the white block along with the red blocks",
])
def test_in_with_a_clump_is_beside_it(grounder, text):
    for user in USERS:
        scene = lined_table(user)
        g = grounder.ground(text, scene)
        assert g.referents == (13,) and not g.ambiguous, (user, text, g)
        got = _spot(g, scene)
        nearest = min(math.dist(got, (-0.12, 0.06)), math.dist(got, (-0.17, 0.08)), math.dist(got, (-0.13, 0.12)))
        assert 0.045 <= nearest <= 0.075, (user, text, got)  # touching plus about a centimetre from a member


# --- a hesitant request and the politeness after it ------------------------------------------------------
@pytest.mark.parametrize("text", [
    "i was wondering if you could put the orange block behind the red block",
    "would it be possible to move the orange block behind the red one",
    "if you could slide the orange block behind the red block that would be great",
    "um, could you maybe put the orange block behind the red one?",
    "er, the orange one, could you put it behind the red one, if that's ok",
    "i guess put the orange block behind the red block, if you don't mind",
    "do you think you could set the orange cube down behind the red cube",
    "hmm, maybe you could park the orange block behind the red block please",
    "is it possible to place the orange block behind the red block, thanks",
])
def test_a_hesitant_request(grounder, text):
    check_all_users(grounder, open_table, text, 9, (0.0, -0.06))


@pytest.mark.parametrize("text", ["i think the red one", "maybe the red block", "i guess the one on the left"])
def test_a_hedge_before_no_move_stays(text):
    assert command(text) == (text, ())


# --- a side said as "the side toward me", and texters' words --------------------------------------------
@pytest.mark.parametrize("text, spot", [
    ("put the orange block next to the blue block, on the side toward me", (-0.16, 0.06)),
    ("set the orange block beside the blue one on the side nearest me", (-0.16, 0.06)),
    ("place the orange block by the blue block, on the side closest to me", (-0.16, 0.06)),
    ("move the orange cube next to the blue cube on the side facing me", (-0.16, 0.06)),
    ("put the orange block next to the blue block, on the side away from me", (-0.16, -0.06)),
    ("put the orange block beside the blue block on the side toward you", (-0.16, -0.06)),
    ("set the orange block by the blue block on the side facing the robot", (-0.16, -0.06)),
    ("slide the orange block next to the blue block on the side farthest from me", (-0.16, -0.06)),
])
def test_the_side_toward_me(grounder, text, spot):
    check_all_users(grounder, open_table, text, 9, spot)


@pytest.mark.parametrize("text, spot", [
    ("chuck the orange block behind the red one", (0.0, -0.06)),
    ("bung the orange block left of the red block", (0.06, 0.0)),
    ("plop the orange one in front of the blue one", (-0.16, 0.06)),
    ("mv orange blk 2 spaces left", (0.12, 0.16)),
    ("move the orange block so its right of the red block", (-0.06, 0.0)),
    ("slide the orange block so its behind the red block lol", (0.0, -0.06)),
    ("put the orange block at the left end of the green row, like the next slot over", (0.12, -0.16)),
    ("add the orange block to the left end of the row in the next spot", (0.12, -0.16)),
])
def test_texters_words(grounder, text, spot):
    check_all_users(grounder, open_table, text, 9, spot)


@pytest.mark.parametrize("text", [
    "move the orange block onto the tower, like right on top of the yellow one",
    "pop the orange one on the yellow stack like just on top of the yellow block",
])
def test_a_stack_said_again_with_like(grounder, text):
    check_on(grounder, open_table, text, 9, 8)


# --- a rough place, then the side of it ("over by the blue block, like behind it") ------------------------
@pytest.mark.parametrize("text, spot", [
    ("move the orange block over by the blue block, like behind it", (-0.16, -0.06)),
    ("put the orange block near the blue block, i mean behind it, farther from me", (-0.16, -0.06)),
    ("could you move the orange one over to the blue one? like in front of it, closer to me", (-0.16, 0.06)),
    ("the orange block, could you put it by the blue block, more like to the left of it", (-0.10, 0.0)),
    ("slide the orange block towards the blue block, just in front of it", (-0.16, 0.06)),
    ("set the orange block next to the blue block so behind it", (-0.16, -0.06)),
    ("put the orange cube beside the blue cube like left of it", (-0.10, 0.0)),
    ("drop the orange block by the red block like behind that one", (0.0, -0.06)),
])
def test_a_rough_place_then_its_side(grounder, text, spot):
    check_all_users(grounder, open_table, text, 9, spot)


@pytest.mark.parametrize("text", [
    "the block a little to the left",
    "pick up the mug slightly to my left",
    "the one a bit behind the red block",
    "grab the cube a tad to the right of the mug",
    "the block that goes next to the mug",
    "which block is a little further back",
    "the green one slightly in front of the others",
    "show me the block a touch to the right",
])
def test_a_description_keeps_its_softened_place(text):
    assert command(text) == (text, ())
