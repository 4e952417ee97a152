"""Perspective: 'my left', 'your right', 'from where I stand', 'I'm standing behind you'."""

import pytest

from chatbot.dialog.perspective import resolve


@pytest.mark.parametrize("text, want, frame", [
    ("pick up the cup on my left", "pick up the cup on the left", "user"),
    ("grab the mug on my right side", "grab the mug on the right side", "user"),
    ("the block on your right", "the block on your right", "robot"),
    ("pick up the block to the robot's left", "pick up the block to your left", "robot"),
    ("pick up the block on the robots right", "pick up the block on your right", "robot"),
    ("from where I stand, pick up the left cup", "pick up the left cup", "user"),
    ("pick up the cup on the left from my point of view", "pick up the cup on the left", "user"),
    ("pick up the cup on the left from your side", "pick up the cup on your left", "robot"),
    ("pick up the leftmost block from where you are", "pick up your leftmost block", "robot"),
    ("put it to the left of the cup", "put it to the left of the cup", None),
    ("the red block", "the red block", None),
])
def test_rewrites_into_the_grounders_frame(text, want, frame):
    view = resolve(text)
    assert view.text == want and view.frame == frame and view.user is None


@pytest.mark.parametrize("text, user, rest", [
    ("I'm standing behind you", "behind", ""),
    ("I am standing behind you, pick up the cup on the left", "behind", "pick up the cup on the left"),
    ("I moved to your left", "left", ""),
    ("i'm on your right side now", "right", ""),
    ("I am across the table from you", "front", ""),
    ("I'm in front of you. pick up the duck", "front", "pick up the duck"),
])
def test_user_position_changes(text, user, rest):
    view = resolve(text)
    assert view.user == user and view.text.strip(". ") == rest


def test_words_not_substrings():
    # "my" inside "mystery", "your" inside "yours truly" must not trigger a frame.
    assert resolve("pick up the mystery block").frame is None
    assert resolve("the leftover cup").text == "the leftover cup"
