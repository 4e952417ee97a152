"""Vocabulary, perspective rewriting and instruction parsing: the neural grounder's words."""

import json

import pytest

from grounders.neural.language import is_relational, parse_instruction, self_part
from grounders.neural.perspective import to_camera, to_speaker
from grounders.neural.vocab import Vocab, tokenize


def test_vocab_has_specials_and_unknowns():
    vocab = Vocab.build(["the blue cup", "the red block"])
    assert vocab.words[:4] == ("<pad>", "<bos>", "<eos>", "<unk>")
    ids = vocab.encode("The BLUE teapot!")
    assert ids[-1] == vocab.eos and ids[2] == vocab.unk
    assert vocab.decode(ids) == "the blue"  # the unknown word decodes to nothing
    assert vocab.unknown("the blue teapot teapot") == ["teapot"]
    assert tokenize("pick up, the cup.") == ["pick", "up", "the", "cup"]


@pytest.mark.parametrize("text, user, camera", [
    ("the block on the left", "front", "the block on the right"),  # a front user's left is the robot's right
    ("the block on your left", "front", "the block on the left"),  # "your" is the robot's
    ("the block on my right", "front", "the block on the left"),
    ("the thing on the far right", "front", "the thing on the left"),
    ("the cup on your far left side", "front", "the cup on the left"),
    ("the block on the left", "behind", "the block on the left"),  # behind shares the robot's view
    ("the block on the left", "left", "the block at the back"),  # user at +y facing -y: their left is +x
    ("the block on the left", "right", "the block in front"),
    ("the block closest to me", "front", "the farthest block"),
    ("the block closest to you", "front", "the closest block"),
    ("the block closest to me", "left", "the leftmost block"),
    ("the leftmost block", "front", "the rightmost block"),
    ("the cup to the left of the bowl", "front", "the cup right of the bowl"),
    ("the cup in front of the teddy", "front", "the cup behind the teddy"),
    ("the cup closest to the bowl", "front", "the cup near the bowl"),
    ("the front block", "left", "the left block"),  # nearest a user at +y: the robot's left
    ("the back cup", "front", "the front cup"),  # farthest from a user across the table: nearest the robot
    ("the front block", "behind", "the front block"),
])
def test_directions_are_rewritten_into_the_camera_frame(text, user, camera):
    assert to_camera(text, user) == camera


@pytest.mark.parametrize("user", ["front", "behind", "left", "right"])
def test_speaker_and_camera_frames_are_inverse(user):
    for text in ["the cup on the left", "the leftmost block", "the cup behind the bowl", "the closest duck",
                 "the front block", "the back red cup", "the left cup"]:
        assert to_camera(to_speaker(text, user), user) == text


def test_conventions_directions_agree_with_the_scene_files(data_dir):
    """For every direction case of the conventions file, the camera-frame word points at the gold object."""
    from world.scene import load_scene

    checked = 0
    for line in (data_dir / "conventions.jsonl").read_text().splitlines():
        case = json.loads(line)
        scene = load_scene(data_dir / case["scene"])
        camera = to_camera(case["text"], scene.user)
        axis = {"leftmost": (1, 1), "on the left": (1, 1), "rightmost": (1, -1), "on the right": (1, -1),
                "farthest": (0, 1), "at the back": (0, 1), "closest": (0, -1), "in front": (0, -1)}
        hit = [(k, v) for k, v in axis.items() if k in camera]
        if not hit or "row" in camera or "column" in camera or len(case["gold_referents"]) != 1:
            continue
        dim, sign = hit[0][1]
        best = max(scene.objects, key=lambda o: sign * o.position[dim])  # camera left = +y, back = +x
        assert best.id == case["gold_referents"][0], (case["id"], camera)
        checked += 1
    assert checked >= 10


@pytest.mark.parametrize("text, action, expression, destination", [
    ("pick up the blue cup", "pick", "the blue cup", None),
    ("put the red block on the green block", "place", "the red block", "the green block"),
    ("no, the red one", None, "the red one", None),
    ("point at the duck", "point", "the duck", None),
    ("put it on top of the blue bowl", "place", "it", "the blue bowl"),
    ("give me the red cup next to the teddy bear", "pick", "the red cup next to the teddy bear", None),
])
def test_instructions_split_into_action_expression_and_destination(text, action, expression, destination):
    inst = parse_instruction(text)
    assert (inst.action, inst.expression, inst.destination) == (action, expression, destination)


def test_self_part_drops_relations_and_directions():
    assert self_part("the red cup left of the blue bowl") == "the red cup"
    assert self_part("the leftmost red block") == "the red block"
    assert self_part("the cup on the left") == "the cup"
    assert is_relational("the cup on the left") and not is_relational("the red one")
