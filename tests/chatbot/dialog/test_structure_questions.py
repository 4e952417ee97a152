"""Counting questions whose landmark is a structure or a kind, and the hand-over and beside-row spots
(chatbot/dialog/scene_questions.py, handover.py, rows.py), on small scenes written for these tests."""

from __future__ import annotations

from chatbot.dialog import handover, rows
from chatbot.dialog.intent import parse_command
from chatbot.dialog.scene_questions import answer
from world import space
from world.scene import scene_from_dict


def _scene(user, objects):
    return scene_from_dict({"version": 1, "user": user, "objects": [
        {"id": i, "kind": k, "color": c, "size": "medium", "position": list(p)} for i, k, c, p in objects]})


# a tower of three boxes (1 under 2 under 3), two tins on one side of it, a bowl with a pen in front
TOWER = _scene("front", [
    (1, "block", "white", (0.5, 0.0, 0.025)), (2, "block", "red", (0.5, 0.0, 0.075)),
    (3, "block", "blue", (0.5, 0.0, 0.125)), (4, "can", "red", (0.5, 0.22, 0.055)),
    (5, "can", "green", (0.42, 0.25, 0.055)), (6, "bowl", "white", (0.65, -0.2, 0.036)),
    (7, "mug", "red", (0.72, -0.05, 0.045)), (8, "block", "green", (0.4, -0.2, 0.025)),
])


def ask(scene, text, grounded):
    return answer(parse_command(text), scene, None, ground=lambda phrase: grounded[phrase])


def test_a_side_of_a_structure_counts_against_every_member():
    # the person stands in front (x grows toward them), so +y is their right
    got = ask(TOWER, "how many cans are to the right of the tower?", {"the tower": [1, 2, 3]})
    assert "That's 2" in got
    assert ask(TOWER, "how many cans are to the left of the tower?", {"the tower": [1, 2, 3]}).startswith("None")


def test_in_front_of_is_not_in():
    got = ask(TOWER, "how many mugs are in front of the bowl?", {"the bowl": [6]})
    assert "That's 1" in got and "red mug" in got


def test_stacked_on_counts_the_whole_pile_and_on_only_the_next():
    assert "That's 2" in ask(TOWER, "how many blocks are stacked on the white block?", {"the white block": [1]})
    assert "That's 1" in ask(TOWER, "how many blocks are on the white block?", {"the white block": [1]})


def test_how_many_tall_and_still_on_the_table():
    assert "That's 3" in ask(TOWER, "how many blocks tall is the tower?", {"the tower": [1, 2, 3]})
    got = ask(TOWER, "how many blocks are still on the table?", {})
    assert "That's 2" in got and "white block" in got and "green block" in got


def test_directly_under_is_a_what_question():
    assert parse_command("what's directly under the blue block").kind == "what"
    assert parse_command("what is sitting right on the red block").kind == "what"


def test_a_hand_over_finds_room_along_the_persons_edge():
    # the middle of the person's edge (user on the robot's left: +y) is taken; its ends are free
    crowded = _scene("left", [(1, "mug", "red", (0.52, 0.31, 0.045)), (2, "mug", "blue", (0.52, 0.2, 0.045)),
                              (3, "can", "green", (0.45, -0.1, 0.055))])
    spots = handover.spots(crowded, crowded.by_id(3), "left")
    assert spots and all(space.is_free(crowded, crowded.by_id(3), xy) for xy in spots)
    assert spots[0][1] > 0.25  # at the person's edge, not back toward the robot's side


def test_a_row_beside_two_landmarks_lies_on_that_side_of_both():
    scene = _scene("front", [(1, "can", "red", (0.55, 0.06, 0.055)), (2, "can", "green", (0.55, -0.06, 0.055)),
                             (3, "lego", "red", (0.68, 0.25, 0.015)), (4, "lego", "blue", (0.68, -0.25, 0.015))])
    moves = rows.beside(scene, [3, 4], [1, 2], "behind")
    assert sorted(k for k, _ in moves) == [3, 4]
    for _, (x, _) in moves:
        assert x < 0.55 - 0.05  # behind, as the person in front sees it: farther from them than both cans


def test_a_row_beside_landmarks_slides_along_to_where_the_hand_can_let_go_of_each():
    # A tall bottle behind one can: the centred row is free by the footprints, but the wrist would meet
    # the bottle letting go of a lego there; the row slides along the cans to where each release fits.
    from chatbot.dialog import layouts

    scene = _scene("front", [(1, "can", "red", (0.55, 0.06, 0.055)), (2, "can", "green", (0.55, -0.06, 0.055)),
                             (3, "lego", "red", (0.68, 0.25, 0.015)), (4, "lego", "blue", (0.68, -0.25, 0.015)),
                             (5, "bottle", "white", (0.3, -0.12, 0.1))])
    centred = {3: (0.43, 0.0475), 4: (0.43, -0.0475)}
    assert all(space.is_free(scene, scene.by_id(k), xy) for k, xy in centred.items())
    assert layouts.lay_order(scene, centred) is None
    moves = rows.beside(scene, [3, 4], [1, 2], "behind")
    assert layouts.lay_order(scene, dict(moves)) == [k for k, _ in moves]
    for _, (x, _) in moves:
        assert x < 0.55 - 0.05


def test_a_hand_over_on_a_crowded_edge_takes_a_tight_spot_the_hand_has_room_for():
    # three ducks and two blocks fill the person's edge (user on the robot's left): no spot there is
    # space.CLEARANCE clear, but one is clear enough for the grasp planner; the real place succeeds there
    from world import room
    from world.sim import Sim

    scene = _scene("left", [(1, "mug", "red", (0.45, -0.2, 0.045)), (2, "duck", "yellow", (0.40, 0.25, 0.036)),
                            (3, "duck", "green", (0.55, 0.26, 0.036)), (4, "duck", "blue", (0.68, 0.22, 0.036)),
                            (5, "block", "red", (0.47, 0.17, 0.025)), (6, "block", "blue", (0.62, 0.15, 0.025))])
    mug = scene.by_id(1)
    spots = handover.spots(scene, mug, "left")
    assert spots and not any(space.is_free(scene, mug, xy) for xy in spots)
    assert all(space.is_free(scene, mug, xy, space.TIGHT_CLEARANCE) and room.fits_for(scene, mug, neighbours=False)(xy)
               for xy in spots)
    assert spots[0][1] > 0.25  # still at the person's edge
    with Sim(scene) as sim:
        assert sim.pick(1).ok
        placed = sim.place(1, spots[0])
        assert placed.ok, placed.message
