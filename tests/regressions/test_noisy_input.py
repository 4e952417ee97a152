"""Noise around and inside words (found by `python -m chatbot.stress`): a stray control character
inside a word became a space ("put it ba\\x9bck" -> "I don't know the words 'ba', 'ck'"), and quotes or
punctuation before the words hid the command ("...give me the duck", '"take the cup', "?!from where
I stand, the left block --" were not understood), and "pick up" looked for an object called "up".
chatbot/dialog/intent.py `clean_input` and `_object`.
"""

from __future__ import annotations

import pytest

from chatbot.dialog.intent import clean_input, parse_command


@pytest.mark.parametrize("noisy,clean", [
    ("put it ba\x9bck", "put it back"),
    ("pi\x00ck up the red\u200b block", "pick up the red block"),
    ("pick\tup\nthe\u2028red block", "pick up the red block"),
    ("...give me the duck", "give me the duck"),
    ('"take the cup!!!', "take the cup!!!"),
    ("?!from where I stand, the left block", "from where I stand, the left block"),
    ("pick up the red block';", "pick up the red block"),
    ("\ud800pick up the block", "pick up the block"),
    ("?!from where I stand, the left block -- ", "from where I stand, the left block"),
])
def test_noise_goes_words_stay(noisy, clean):
    assert clean_input(noisy) == (clean, None)


@pytest.mark.parametrize("text,kind", [("...give me the duck", "pick"), ("put it ba\x9bck", "put_back"),
                                       ('"point at the mug"', "point")])
def test_noisy_commands_parse(text, kind):
    assert parse_command(clean_input(text)[0]).kind == kind


def test_pick_up_alone_names_no_object():
    cmd = parse_command("pick up")
    assert (cmd.kind, cmd.target, cmd.pronoun) == ("pick", None, None)  # the dialog asks "Which object?"


def test_only_controls_is_still_refused():
    text, problem = clean_input("\x00\x01\x1b[31m")
    assert text == "" and "control characters" in problem
