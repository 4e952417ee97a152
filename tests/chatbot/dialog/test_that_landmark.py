"""'that mug' after a move or an answer that named a mug as a place: the landmark of the last move
("put the block next to the white mug", then "point at that mug"), or what the object last named
stands in ("where's the ball?" - "in the mug") is the one meant among look-alikes
(chatbot/dialog/finding.py `_said_landmarks`)."""

from __future__ import annotations

import math

import pytest

from world import space
from world.scene import Scene, SceneObject

TABLE = Scene((
    SceneObject(1, "block", "red", (0.62, 0.18, 0.025)),
    SceneObject(2, "block", "blue", (0.40, -0.22, 0.025)),
    SceneObject(3, "duck", "yellow", (0.66, -0.2, 0.035)),
    SceneObject(4, "mug", "green", (0.40, 0.12, 0.045)),
    SceneObject(7, "mug", "white", (0.56, -0.04, 0.045)),
    SceneObject(8, "block", "green", (0.70, 0.02, 0.025), size="small"),
), user="right", name="two-mugs")


@pytest.fixture
def mugs_dm(shared_dm):
    shared_dm.new_scene(TABLE)
    return shared_dm


@pytest.mark.parametrize("text", ["point at that mug", "show me that mug", "now point to this mug",
                                  "point at that mug please"])
def test_that_mug_is_the_last_moves_landmark(mugs_dm, text):
    first = mugs_dm.handle("put the red block next to the white mug")
    assert "next to" in first.text and "white mug" in first.text, first.text
    reply = mugs_dm.handle(text)
    assert "white mug" in reply.text and "?" not in reply.text, reply.text


@pytest.mark.parametrize("text, mover", [("put the blue block next to that mug", 2),
                                         ("move the duck beside this mug", 3),
                                         ("now put the duck next to that mug", 3),
                                         ("put the small block by that mug", 8)])
def test_a_place_by_that_mug_goes_by_the_one_just_named(mugs_dm, text, mover):
    mugs_dm.handle("put the red block next to the white mug")
    reply = mugs_dm.handle(text)
    scene = mugs_dm.scene
    assert "white mug" in reply.text, reply.text
    assert math.dist(scene.by_id(mover).position[:2], scene.by_id(7).position[:2]) < space.NEXT_TO_MAX


def test_with_nothing_named_before_that_mug_still_asks(mugs_dm):
    reply = mugs_dm.handle("point at that mug")
    assert "?" in reply.text and mugs_dm.state["mode"] == "clarifying", reply.text
