"""Answer parsing: words, never substrings (INGRESS matched "me" in "metal", "our" in "four")."""

import pytest

from chatbot.clarify import parse_answer


@pytest.mark.parametrize("text, kind, description", [
    ("yes", "yes", ""),
    ("Yeah!", "yes", ""),
    ("yep, that's it", "yes", ""),
    ("that's right", "yes", ""),
    ("yes, the red one", "yes", "the red one"),
    ("no", "no", ""),
    ("Nope.", "no", ""),
    ("not that one", "no", ""),
    ("no, the red one", "correct", "the red one"),
    ("no the cup on the left", "correct", "the cup on the left"),
    ("the red one", "describe", "the red one"),
    ("the left one", "describe", "the left one"),
    ("the one on the right", "describe", "the one on the right"),
    ("the other one", "other", ""),
    ("no, the other one", "other", ""),
    ("the other red one", "correct", "the red one"),
    ("neither", "none", ""),
    ("none of them", "none", ""),
    ("not the blue one, the red one", "correct", "the red one"),
    ("no, not that one, the one on the left", "correct", "the one on the left"),
    ("nope, the big one on the left", "correct", "the big one on the left"),
    ("no I meant the second one", "correct", "the second one"),
    ("the one in the right row", "describe", "the one in the right row"),  # structures describe too
    ("no, the top one of the stack", "correct", "the top one of the stack"),
    ("that's the one", "yes", ""),
    ("yes please", "yes", ""),
    ("cancel", "cancel", ""),
    ("never mind", "cancel", ""),
    ("stop", "cancel", ""),
    ("the read one", "describe", "the red one"),  # dictated (grounders/homophones.py)
    ("no the blew one", "correct", "the blue one"),
    ("read one on the write", "describe", "red one on the right"),
])
def test_answer_kinds(text, kind, description):
    answer = parse_answer(text)
    assert (answer.kind, answer.description) == (kind, description)


@pytest.mark.parametrize("text, kind", [
    ("the metal one", "describe"),  # "me" inside "metal" is not a word
    ("the four one", "describe"),  # nor "our" inside "four"
    ("the one by the snowman", "unknown"),  # "no" inside "snowman": not a no
    ("I don't know", "unknown"),  # "no" inside "know"
    ("my eyes hurt", "unknown"),  # "yes" inside "eyes"
    ("yesterday's mug", "describe"),  # "yes" inside "yesterday": a description, not a yes
    ("nonetheless the blue one", "describe"),  # "none" inside "nonetheless"
    ("stopwatch", "unknown"),  # "stop" inside "stopwatch": not a cancel
])
def test_words_not_substrings(text, kind):
    assert parse_answer(text).kind == kind


@pytest.mark.parametrize("text", ["", "   ", "asdf qwer", "\x00\x1b[2J", "x" * 10_000, "yes no"])
def test_bad_input_is_unknown_with_a_note(text):
    answer = parse_answer(text)
    assert answer.kind == "unknown" and answer.note


def test_non_text_is_unknown():
    assert parse_answer(None).kind == "unknown"  # type: ignore[arg-type]


def test_scene_labels_count_as_description_words():
    assert parse_answer("the adidas one").kind == "unknown"
    assert parse_answer("the adidas one", {"adidas"}).kind == "describe"
