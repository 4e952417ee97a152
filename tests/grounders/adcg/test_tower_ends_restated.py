"""A tower's top or bottom block named with how it stands and its end said again (issue 13): "the block
which stays on the top of the tower", "the bottom block, underneath all the others", "the very bottom
of it, sort of the base" (structure_words.restated_end, lexicon.POSTURE_VERBS).

Our table, seen from every side: a tower of four purple blocks (1 at the bottom .. 4 on top), each a
little off the one below as a hand stacks them, and a red block (5) standing alone beside it."""

import pytest

from grounders import GROUNDERS
from grounders.adcg.structure_words import restated_end
from world.frames import user_to_robot
from world.scene import Scene, SceneObject


def table(user: str) -> Scene:
    objs = []
    for k, (dl, dn) in enumerate(((0.0, 0.0), (0.008, -0.005), (0.002, 0.009), (-0.01, 0.004))):
        dx, dy = user_to_robot(0.1 + dl, 0.02 + dn, user)
        objs.append(SceneObject(k + 1, "block", "purple", (0.5 + dx, dy, 0.025 + 0.05 * k)))
    dx, dy = user_to_robot(-0.12, -0.05, user)
    objs.append(SceneObject(5, "block", "red", (0.5 + dx, dy, 0.025)))
    return Scene(objects=tuple(objs), user=user)


@pytest.fixture(scope="module")
def adcg():
    return GROUNDERS["adcg"]()


SAID = [
    ("hello, can you pick the block which stays on the top of the tower", 4),
    ("the block that sits at the very top of the purple stack", 4),
    ("now if you would, the purple tower's bottom block, underneath all the others", 1),
    ("the stack, the block at the very bottom of it, sort of the base", 1),
    ("take the top block of the tower - the one on top of all the rest", 4),
    ("grab the lowest block in the pile, below all the other ones", 1),
    ("the top one of the purple tower, kind of above the others", 4),
    ("the block resting at the bottom of the tower, the foundation", 1),
    ("the cube standing on top of the stack", 4),
    ("the top block of the tower, which kinda hangs off the one below a bit", 4),
    ("the block at the top of the purple pile that juts out a little", 4),
]


@pytest.mark.parametrize("user", ("front", "behind", "left", "right"))
@pytest.mark.parametrize("text, want", SAID)
def test_a_tower_end_said_with_its_posture_or_again(adcg, user, text, want):
    g = adcg.ground(text, table(user))
    assert g.referents == (want,) and not g.ambiguous, (text, user, g.referents, g.reason, g.notes)


def test_a_restatement_needs_an_end_said_first():
    assert restated_end("the block, underneath all the others") == "the block, underneath all the others"
    assert restated_end("the bottom block, underneath all the others") == "the bottom block"
