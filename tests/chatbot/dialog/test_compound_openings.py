"""Compound commands as people type them (chatbot/dialog/steps.py, step_forms.py, intent.py): "everything back",
polite openings, "X where Y was" inside a sequence, "on the table by Y", "line X up along the front", verbless
places split at commas, "... and then X as well", and a verbless "X at the end of the row". Our own phrasings."""

import pytest

from chatbot.dialog.intent import parse_command
from chatbot.dialog.steps import parse_plan
from chatbot.transcripts.replay import check_after


def kinds(text, labels=()):
    return [(s.kind, s.target, s.command.relation, s.command.destination) for s in parse_plan(text, labels)]


@pytest.mark.parametrize("text", [
    "put everything back",
    "now put everything back the way it was",
    "please put everything back exactly where it was at the start",
    "put it all back where it was",
    "put everything back just how it was before",
    "ok, put all of it back",
    "put everything back where it was to begin with",
    "put the lot back",
])
def test_everything_back_puts_back_every_moved_object(text):
    (step,) = parse_plan(text)
    assert (step.kind, step.pronoun, step.plural) == ("put_back", "everything", True)


def test_everything_back_on_the_sim(dm):
    start = {o.id: o.position for o in dm.scene.objects}
    dm.handle("put the duck next to the mug")
    dm.handle("put the blue block on the small red block")
    dm.handle("put everything back the way it was")
    assert check_after({"unmoved": (1, 2, 3, 4, 5, 6)}, dm.scene, None, start) == []


def test_everything_back_with_nothing_moved_says_so(dm):
    r = dm.handle("put everything back")
    assert "haven't moved anything" in r.text


@pytest.mark.parametrize("text", [
    "Hello. I would like you to pick up the duck and put it in the bowl",
    "Hi, could you please pick up the duck and put it in the bowl?",
    "hi there, can u pick up the duck and put it in the bowl",
    "Good morning! Would you kindly pick up the duck and then put it in the bowl",
    "hey, I'd like you to pick up the duck and put it in the bowl please",
    "Hello there. Could you pick up the duck, then put it in the bowl?",
    "I need you to pick up the duck and put it in the bowl",
])
def test_a_polite_opening_is_not_a_step(text):
    assert [(s.kind, s.target, s.pronoun, s.command.relation) for s in parse_plan(text)] == [
        ("pick", "the duck", None, None), ("move", None, "it", "in")]


@pytest.mark.parametrize("text", [
    "Sorry, I think that was a mistake. Please undo that.",
    "oops, my bad. undo that",
    "no, that's wrong. please undo it",
])
def test_a_remark_before_undo_is_still_undo(text):
    assert parse_command(text).kind == "undo"


@pytest.mark.parametrize("text, obj, other", [
    ("cup next to the bowl, then the duck where the cup was", "the duck", "the cup"),
    ("put the cup by the bowl and then the duck where the cup was", "the duck", "the cup"),
    ("move the can left of the mug, then the ball in the spot where the can was", "the ball", "the can"),
    ("the can behind the mug; after that the red block where the can used to be", "the red block", "the can"),
    ("put the cup on the tray, then the ball back where the cup was", "the ball", "the cup"),
    ("cup in the bowl, and then the duck to where the cup stood", "the duck", "the cup"),
])
def test_where_another_was_inside_a_sequence(text, obj, other):
    last = parse_plan(text)[-1]
    assert (last.kind, last.target, last.command.relation, last.other) == ("move", obj, "where", other)


@pytest.mark.parametrize("text, back", [
    ("both cups back", ("the cups", True)),
    ("the two cans back", ("the cans", True)),
    ("all the blocks back", ("the blocks", True)),
    ("the mug in the bowl, 8 back where it was", ("8", False)),
    ("duck on the tray, the red can back where it was", ("the red can", False)),
    ("the ball next to the mug, then both mugs back", ("the mugs", True)),
])
def test_a_verbless_back_is_a_put_back(text, back):
    step = parse_plan(text, labels=("8",))[-1]
    assert (step.kind, step.target, step.plural) == ("put_back", *back)


@pytest.mark.parametrize("text, dest", [
    ("put it on the table by the mug", "the mug"),
    ("set the duck down on the table next to the bowl", "the bowl"),
    ("place the cup on the table beside the red block", "the red block"),
    ("put the ball on the table near the duck", "the duck"),
    ("move the can onto the table behind the mug", "the mug"),
    ("lay the block on the table in front of the bowl", "the bowl"),
])
def test_on_the_table_by_a_landmark_is_by_the_landmark(text, dest):
    cmd = parse_command(text)
    assert cmd.kind == "place" and cmd.destination == dest and cmd.relation != "on"


@pytest.mark.parametrize("text, region", [
    ("line both mugs up along the front", "front"),
    ("line the cans up at the back", "back"),
    ("line all the blocks up on the left", "left"),
    ("line the three balls up along the right side", "right"),
    ("line the cups up across the front of the table", "front"),
    ("line both ducks up in the middle", "middle"),
])
def test_line_them_up_along_a_side(text, region):
    (step,) = parse_plan(text)
    assert (step.kind, step.plural, step.region) == ("row", True, region)


@pytest.mark.parametrize("text, n", [
    ("red on the blue block, green on the red", 2),
    ("small red on the blue one, green one on it", 2),
    ("cup next to the bowl, duck behind the cup, ball in the bowl", 3),
    ("the can in front of the bottle, the duck on the left of the mug", 2),
    ("yellow nearest me on the green block, the other yellow on top of it", 2),
    ("blue on green, then red on blue", 2),
])
def test_verbless_places_split_at_commas(text, n):
    got = parse_plan(text)
    assert len(got) == n and all(s.kind == "move" and s.command.relation for s in got)


@pytest.mark.parametrize("text", [
    "pile the back row onto the grey block, going from left to right",
    "stack the red blocks on the green block, from the front to the back",
])
def test_a_note_after_a_comma_is_no_step(text):
    assert all(s.kind != "unknown" for s in parse_plan(text) or [])
    assert len(parse_plan(text) or [None]) <= 2


@pytest.mark.parametrize("text", [
    "put the duck in the bowl, and then the ball as well",
    "put the duck in the bowl and the ball too",
    "move the duck into the bowl, then the ball as well",
    "drop the duck in the bowl; the ball too",
    "place the duck inside the bowl and then the ball also",
    "put the duck in the bowl, then do the same with the ball",
])
def test_as_well_repeats_the_step_before(text):
    first, second = parse_plan(text)[:2]
    assert (second.kind, second.target) == ("move", "the ball")
    assert (second.command.relation, second.command.destination) == (first.command.relation, first.command.destination)


def test_as_well_on_the_sim_goes_where_the_step_before_went(dm):
    dm.handle("put the blue block on the small red block")
    r = dm.handle("put the duck next to the mug, and then the green block as well")
    assert check_after({"next_to": ((5, 4), (6, 4))}, dm.scene, None, {}) == [], r.text
    assert check_after({"on_table": (6,)}, dm.scene, None, {}) == [], r.text


@pytest.mark.parametrize("text, side", [
    ("black block at the right end of the row", "right"),
    ("the duck at the left end of the row", "left"),
    ("cup to the far end of the line", "far"),
    ("red block on the end of the row", None),
    ("the ball at the other end of the row", "other"),
    ("green cube onto the near end of the line", "near"),
])
def test_a_verbless_end_of_the_row(text, side):
    (step,) = parse_plan(text)
    assert (step.kind, step.command.relation, step.region) == ("move", "end", side)


@pytest.mark.parametrize("text", [
    "put the small red block next to the mug, then the other red block next to the duck",
    "small red next to the mug, other red next to the duck",
    "the small red block next to the mug and the other red one next to the duck",
    "move the little red block beside the mug, then the other red beside the duck",
    "put the small red cube next to the mug; the other red block next to the duck",
    "place the small red block next to the mug and then put the other red one next to the duck",
])
def test_the_other_one_of_a_kind_is_the_one_not_named_yet(dm, text):
    r = dm.handle(text)
    assert check_after({"next_to": ((3, 4), (1, 5))}, dm.scene, None, {}) == [], r.text


@pytest.mark.parametrize("text", [
    "put the duck next to the big red block and the blue block on the other red block",
    "duck beside the large red block, blue block on the other red one",
    "move the duck next to the big red one, then the blue block onto the other red",
    "the duck by the large red block and then the blue block on top of the other red block",
    "put the duck next to the medium red block; put the blue block on the other red one",
    "set the duck beside the big red block and then the blue block on the other red cube",
])
def test_the_other_one_as_a_destination(dm, text):
    r = dm.handle(text)
    assert check_after({"next_to": ((5, 1),), "rests_on": ((2, 3),)}, dm.scene, None, {}) == [], r.text


@pytest.mark.parametrize("text", [
    "small red on the blue block, green on the small red",
    "put the small red on the blue, then the green on the small red",
    "small red one onto the blue one, and the green onto the small red",
    "stack small red on blue, green on small red",
    "the small red on top of the blue, the green on top of the small red",
    "place small red on the blue block and then green on the little red",
])
def test_a_bare_colour_names_a_block_of_the_plan(dm, text):
    r = dm.handle(text)
    assert check_after({"rests_on": ((3, 2), (6, 3))}, dm.scene, None, {}) == [], r.text
