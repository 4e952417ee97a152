"""Words people use for an object standing alone, for a side said with "toward", and for an object
with nothing printed on it (issue 13, over-asking): each reads, so a clear request acts, while a
request those words leave open still asks. Scenes and phrasings are written here."""

import pytest

from world.scene import Scene, SceneObject

from .conftest import block


def _stack(first: int, x: float, y: float, colors: list[str]) -> list[SceneObject]:
    return [block(first + k, c, x, y, 0.025 + 0.05 * k) for k, c in enumerate(colors)]


@pytest.fixture(scope="module", params=["front", "right", "behind"])
def loner_scene(request) -> Scene:
    """A tower (green on red on blue), a slightly skewed line of four (one green), and one green block
    standing by itself (9); the user stands where the parameter says."""
    objs = _stack(1, 0.42, 0.17, ["blue", "red", "green"])
    objs += [block(3 + k + 1, c, 0.63 + 0.006 * k, -0.16 + 0.065 * k) for k, c in enumerate(["yellow", "green", "white", "yellow"])]
    objs += [block(9, "green", 0.40, -0.20), block(10, "blue", 0.55, 0.30)]
    return Scene(objects=tuple(objs), user=request.param)


@pytest.mark.parametrize("text", [
    "the lone green block",
    "grab the stray green one",
    "pick up the solitary green cube",
    "green block, the loose one",
    "the isolated green block please",
    "take that lonely green cube",
    "the separate green block",
    "gimme the singel green block sitting off on its own",
    "the only green block by itself",
    "could you get the soltary green block",
])
def test_a_loner_adjective_reads_as_on_its_own(grounder, loner_scene, text):
    g = grounder.ground(text, loner_scene)
    assert g.referents == (9,) and not g.ambiguous, g


@pytest.mark.parametrize("text", ["the lone yellow block", "the stray yellow one"])
def test_a_loner_word_that_fits_nothing_alone_still_asks(grounder, loner_scene, text):
    g = grounder.ground(text, loner_scene)  # both yellow blocks stand in the line: no yellow loner to act on
    assert g.ambiguous or g.referents != (4,) and g.referents != (7,), g


def test_the_spacing_of_a_structure_stays_its_spacing(grounder, loner_scene):
    g = grounder.ground("the lone block of the line", loner_scene)  # a member apart, not a loner of the table
    assert 9 not in g.referents, g


@pytest.fixture(scope="module")
def toward_scene() -> Scene:
    """The user at the robot's left (+y side, facing -y: their right is toward the robot, -x): a red block
    toward their right (1) and one toward their left (2); a blue block near them (3), one by the robot (4)."""
    return Scene(objects=(block(1, "red", 0.36, 0.05), block(2, "red", 0.66, 0.02),
                          block(3, "blue", 0.50, 0.28), block(4, "blue", 0.50, -0.22)), user="left")


@pytest.mark.parametrize("text, gold", [
    ("the red block toward my right", 1),
    ("the red one towards my left", 2),
    ("grab the red cube that sits toward my right side", 1),
    ("red block towards the left", 2),
    ("the blue block toward me", 3),
    ("the blue one that's towards you", 4),
    ("pick up the blue cube toward the robot", 4),
    ("take the blue block sitting towards me, please", 3),
])
def test_toward_a_side_or_a_person_is_that_side(grounder, toward_scene, text, gold):
    g = grounder.ground(text, toward_scene)
    assert g.referents == (gold,) and not g.ambiguous, g


@pytest.mark.parametrize("text", [
    "the column that comes toward me, its nearest block",
    "the column which runs towards me - the block nearest me",
    "in the column that goes toward me take the nearest one",
])
def test_how_a_column_runs_picks_nothing_out(grounder, text):
    """A column of three running toward a person in front (+x), the nearest is 3; a red block beside it."""
    scene = Scene(objects=(block(1, "white", 0.40, 0.1), block(2, "white", 0.48, 0.1), block(3, "white", 0.56, 0.1),
                           block(4, "red", 0.45, -0.2)), user="front")
    g = grounder.ground(text, scene)
    assert g.referents == (3,) and not g.ambiguous, g


def test_a_move_toward_me_keeps_its_distance(grounder, toward_scene):
    g = grounder.ground("slide the red block one block toward me", toward_scene)
    assert g.action == "place" and g.destination is not None, g


def _labelled(i: int, color: str, x: float, y: float, label: str | None) -> SceneObject:
    return SceneObject(id=i, kind="block", color=color, position=(x, y, 0.025), label=label)


@pytest.fixture(scope="module")
def labelled_scene() -> Scene:
    """Red blocks printed 2 and 5 and one with nothing on it (3), a plain blue and a blue printed A."""
    return Scene(objects=(_labelled(1, "red", 0.45, -0.2, "2"), _labelled(2, "red", 0.45, -0.1, "5"),
                          _labelled(3, "red", 0.47, 0.02, None), _labelled(4, "blue", 0.62, 0.1, "A"),
                          _labelled(5, "blue", 0.64, -0.15, None)), user="behind")


@pytest.mark.parametrize("text, gold", [
    ("the plain red block", 3),
    ("grab the unlabelled red one", 3),
    ("the blank red cube please", 3),
    ("pick up the red block with no number on it", 3),
    ("red block without a label", 3),
    ("the unmarked blue block", 5),
    ("the blue one that has no letter on it", 5),
    ("the unnumbered red cube", 3),
    ("the plain red next to the red 5", 3),
])
def test_an_object_with_nothing_printed_on_it(grounder, labelled_scene, text, gold):
    g = grounder.ground(text, labelled_scene)
    assert g.referents == (gold,) and not g.ambiguous, g


def test_plain_among_two_plain_ones_still_asks(grounder):
    scene = Scene(objects=(_labelled(1, "red", 0.45, -0.2, None), _labelled(2, "red", 0.45, 0.1, None),
                           _labelled(3, "red", 0.6, 0.0, "7")), user="front")
    assert grounder.ground("the plain red block", scene).ambiguous


def test_an_unknown_word_in_the_description_still_asks(grounder, labelled_scene):
    g = grounder.ground("the striped red block", labelled_scene)
    assert g.ambiguous, g


@pytest.fixture(scope="module", params=["behind", "front"])
def towers_scene(request) -> Scene:
    """Two stacks side by side across the table (y -0.18 and +0.18), each of three, and a row of three far
    back. Behind the robot the person's right is -y; in front of it, +y."""
    right_y = -0.18 if request.param == "behind" else 0.18
    objs = _stack(1, 0.47, right_y, ["white", "red", "blue"]) + _stack(4, 0.49, -right_y, ["green", "yellow", "white"])
    objs += [block(7 + k, "pink", 0.66 + 0.01 * k, -0.08 + 0.07 * k) for k in range(3)]
    return Scene(objects=tuple(objs), user=request.param)


@pytest.mark.parametrize("text, gold", [
    ("stack on my right, middle one", 2),
    ("stack on my right - middle block", 2),
    ("stack on my right, top block", 3),
    ("stack on my left, the bottom one please", 4),
    ("tower on my left, top cube", 6),
    ("right stack, bottom one", 1),
    ("the pile on my right, top", 3),
    ("from the stack on my left, middle one", 5),
])
def test_a_member_said_after_its_structure_without_articles(grounder, towers_scene, text, gold):
    g = grounder.ground(text, towers_scene)
    assert g.referents == (gold,) and not g.ambiguous, g


@pytest.mark.parametrize("text, gold", [
    ("the block in the stack on my right, uh, top of it", 3),
    ("the cube in the left stack, the bottom of it", 4),
    ("the block in the far row, middle of it", 8),
    ("the block in the stack on my left, erm, top of it", 6),
    ("the cube in the pile on my right - the bottom of it", 1),
])
def test_a_place_of_it_after_a_member_in_a_structure_is_the_structure_s(grounder, towers_scene, text, gold):
    g = grounder.ground(text, towers_scene)
    assert g.referents == (gold,) and not g.ambiguous, g


def test_stack_as_a_verb_still_moves(grounder, towers_scene):
    g = grounder.ground("stack the red block on the pink one", towers_scene)
    assert g.action == "place", g


@pytest.fixture(scope="module")
def two_reds() -> Scene:
    """A person in front (their left is -y): two red blocks, 1 on their left and nearer the robot, 2 on their
    right; a blue block and a green one around them."""
    return Scene(objects=(block(1, "red", 0.42, -0.12), block(2, "red", 0.60, 0.14), block(3, "blue", 0.50, 0.0),
                          block(4, "green", 0.66, -0.22)), user="front")


@pytest.mark.parametrize("text, gold", [
    ("of those same two red blocks, grab whichever is closer to you", 1),
    ("of the very two red ones, the one nearer you", 1),
    ("on my left, robot - of the two red blocks, the one that's more to my left", 1),
    ("ok so, of the two red cubes, take the one on my right", 2),
    ("hmm - of those two red blocks: the one further from you", 2),
    ("now then, among the two red blocks, the one more to your left", 2),
    ("of these same red blocks, pick the one on the right", 2),
    ("listen - out of the two red ones, the one closer to me", 2),
])
def test_a_set_named_first_even_after_an_opening_clause(grounder, two_reds, text, gold):
    g = grounder.ground(text, two_reds)
    assert g.referents == (gold,) and not g.ambiguous, g


@pytest.mark.parametrize("text", ["Closest stack to you, robot - I want its bottom block.",
                                  "nearest tower to me - give me its top block"])
def test_a_member_said_after_its_structure_reads_once(grounder, towers_scene, text):
    """The member's reading of a structure said first never reads itself again (it recursed once)."""
    g = grounder.ground(text, towers_scene)
    assert len(g.referents) == 1, g


def test_a_discourse_word_said_as_a_clause_still_ends_the_chain():
    """'..., well, closest to it': 'it' may be the landmark (the mug), so no back-reference is read;
    only a hesitation ('uh', 'erm') is passed over."""
    from grounders.antecedents import said_in_steps
    text = "the blue cube in the near row that lines up with the bowl, well, nearest to it"
    assert said_in_steps(text)[0] == text
    assert said_in_steps("the cube in the near row, erm, middle of it")[0] == "the middle of the near row"
