"""Plans on the real sim (chatbot/dialog/plans.py): grounded once, asked about before anything moves,
each move verified, a failure keeps the finished moves, one undo for the whole command."""

import math

from chatbot.dialog.events import Asked, Failed, Picked, Placed
from chatbot.transcripts.replay import check_after, resting_ids


def placed(reply):
    return [(e.object, e.onto) for e in reply.events if isinstance(e, Placed)]


def test_a_sequence_runs_every_step(dm):
    r = dm.handle("put the blue block on the small red block, then put the green block on the blue block")
    assert placed(r) == [(2, 3), (6, 2)] and dm.state["held"] is None
    assert 2 in resting_ids(dm.scene, 3) and 6 in resting_ids(dm.scene, 2)


def test_an_ambiguous_step_asks_before_anything_moves(dm):
    start = {o.id: o.position for o in dm.scene.objects}
    r = dm.handle("put the blue block on the mug then put the red block on the blue block")
    assert any(isinstance(e, Asked) for e in r.events) and not placed(r)
    assert check_after({"unmoved": (1, 2, 3, 4, 5, 6)}, dm.scene, None, start) == []
    r = dm.handle("the small one")
    assert placed(r) == [(2, 4), (3, 2)]


def test_undo_takes_back_the_whole_command_and_says_so(dm):
    start = {o.id: o.position for o in dm.scene.objects}
    dm.handle("put the duck next to the mug")
    dm.handle("put the blue block on the small red block and the green block on the blue block")
    r = dm.handle("undo")
    assert "whole command (2 moves)" in r.text
    assert check_after({"unmoved": (2, 3, 6)}, dm.scene, None, start) == []
    assert check_after({"moved": (5,)}, dm.scene, None, start) == []
    dm.handle("undo")
    assert check_after({"unmoved": (1, 2, 3, 4, 5, 6)}, dm.scene, None, start) == []


def test_a_failed_step_stops_and_keeps_the_finished_ones(dm):
    r = dm.handle("put the blue block on the small red block, then put the green block on the duck")
    assert "Then I stopped" in r.text and "1 of 2 moves" in r.text
    assert "the one left is not done" in r.text  # one move left: said in the singular
    assert any(isinstance(e, Failed) for e in r.events)
    assert 2 in resting_ids(dm.scene, 3) and dm.state["held"] is None


def test_stack_and_on_the_tower(dm):
    r = dm.handle("stack the red blocks")
    assert placed(r) == [(3, 1)]
    r = dm.handle("put the blue block on the tower")
    assert placed(r) == [(2, 3)]
    assert "small red block (3)" in dm.handle("what's under the blue block?").text


def test_swap_puts_each_where_the_other_stood(dm):
    before = {o.id: o.position for o in dm.scene.objects}
    r = dm.handle("swap the blue block and the green block")
    assert "I'll make 3 moves" in r.text
    now = dm.scene
    assert math.dist(now.by_id(2).position[:2], before[6][:2]) < 0.02
    assert math.dist(now.by_id(6).position[:2], before[2][:2]) < 0.02


def test_put_back_returns_a_block_to_its_tower(dm):
    dm.handle("put the small red block on the red block")
    assert 3 in resting_ids(dm.scene, 1)
    r = dm.handle("pick up the small red block")
    assert any(isinstance(e, Picked) for e in r.events)
    r = dm.handle("put it back")
    assert placed(r) == [(3, 1)]


def test_do_the_same_repeats_the_destination(dm):
    dm.handle("put the blue block next to the mug")
    r = dm.handle("do the same with the green block")
    assert [o for o, _ in placed(r)] == [6]
    assert check_after({"next_to": ((6, 4), (2, 4))}, dm.scene, None, {}) == []


def test_quantified_move_and_a_count_mismatch(dm):
    r = dm.handle("put the three red blocks next to the mug")
    assert "You said 3, but I see 2" in r.text and not placed(r)
    r = dm.handle("put both red blocks next to the mug")
    assert sorted(o for o, _ in placed(r)) == [1, 3]


def test_relation_questions_move_nothing(dm):
    start = {o.id: o.position for o in dm.scene.objects}
    from world import space

    scene = dm.scene
    left = [o.id for o in scene.objects if o.kind == "block"
            and space.relation_holds("left of", o, scene.by_id(4), scene.user)]
    assert 0 < len(left) < 4  # the relation is read: not every block, not none
    assert f"That's {len(left)}." in dm.handle("how many blocks are to the left of the mug?").text
    text = dm.handle("which block is closest to the duck?").text
    assert "closest" in text
    assert check_after({"unmoved": (1, 2, 3, 4, 5, 6)}, dm.scene, None, start) == []
