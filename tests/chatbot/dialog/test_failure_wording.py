"""How a put is said: a bowl is "in", anything else "on". How a failed act is said (chatbot/dialog/actions.py): what was tried once, then the world's reason,
without the world's own restatement of the act ("cannot put 3 (red block) in 7 (green bowl): ...")."""

from chatbot.dialog import actions
from world.outcome import ActionResult, Reason, fail
from world.scene import Scene, SceneObject

BLOCK = SceneObject(3, "block", "red", (0.5, 0.1, 0.025))
BOWL = SceneObject(7, "bowl", "green", (0.6, -0.1, 0.03))
MUG = SceneObject(5, "mug", "white", (0.6, 0.15, 0.045))
SCENE = Scene((BLOCK, BOWL, MUG))


class _RefusingSim:
    def __init__(self, message: str):
        self.message = message

    def place_on(self, obj_id: int, other_id: int):
        return fail("place_on", obj_id, Reason.TARGET_OCCUPIED, self.message)


def test_the_worlds_restatement_is_left_out():
    done = actions.place_on(_RefusingSim("cannot put 3 (red block) in 7 (green bowl): no room left beside 8 (yellow "
                                         "ball) in it"), SCENE, 3, 7)
    assert not done.ok
    assert done.text == ("I couldn't put the medium red block (3) in the medium green bowl (7): no room left beside "
                         "8 (yellow ball) in it. Nothing changed.")


def test_a_reason_that_is_only_a_restatement_is_kept_and_on_stays_on():
    done = actions.place_on(_RefusingSim("cannot place 3 (red block) on 5 (white mug)"), SCENE, 3, 5)
    assert done.text == ("I couldn't put the medium red block (3) on the medium white mug (5): cannot place 3 (red "
                         "block) on 5 (white mug). Nothing changed.")


class _PlacingSim:
    def place_on(self, obj_id: int, other_id: int):
        return ActionResult(ok=True, action="place_on", object_id=obj_id, final_position=(0.6, -0.1, 0.04))


def test_a_put_into_a_bowl_is_said_in_and_onto_a_mug_on():
    assert actions.place_on(_PlacingSim(), SCENE, 3, 7).text == "I put the medium red block (3) in the medium green bowl (7)."
    assert actions.place_on(_PlacingSim(), SCENE, 3, 5).text == "I put the medium red block (3) on the medium white mug (5)."
