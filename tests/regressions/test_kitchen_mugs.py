"""Found by hand on transcripts/scenes/kitchen.json (a red and a blue mug), with the real grounders:

- "pick up the mug on the table" picked the red mug without asking: "on the table" went to the
  grounders as a landmark neither knows (chatbot/dialog/intent.py now drops it: everything is on the table);
- with the neural grounder, "pick up the mug" picked the red mug without asking: the blue mug is
  captioned "the medium cup", and METEOR without WordNet did not know cup = mug
  (grounders/neural/meteor.py);
- "pick up the thing on the far right" picked the can on the far left: "far right" was not rotated
  into the camera frame, and the neural grounder's certainty about the words it read ("on the") beat
  ADCG's reading of all of them (grounders/neural/perspective.py, resolve.py).
"""

from __future__ import annotations

from pathlib import Path

import pytest

from chatbot.dialog import DialogManager
from world.scene import load_scene

KITCHEN = load_scene(Path(__file__).parents[2] / "transcripts" / "scenes" / "kitchen.json")


@pytest.fixture(scope="module")
def managers():
    dms = {mode: DialogManager(KITCHEN, grounder=mode, transcript=False) for mode in ("auto", "neural")}
    for dm in dms.values():
        dm.load_models()
    yield dms
    for dm in dms.values():
        dm.close()


@pytest.mark.parametrize("mode, text", [("auto", "pick up the mug on the table"), ("auto", "pick up the mug"),
                                        ("neural", "pick up the mug"), ("neural", "grab the mug on the table")])
def test_two_mugs_are_asked_about(managers, mode, text):
    dm = managers[mode]
    dm.new_scene(KITCHEN)
    reply = dm.handle(text)
    assert dm.state["mode"] == "clarifying" and "mug" in reply.text and dm.state["held"] is None, reply.text


def test_the_far_right_is_the_users_right(managers):
    dm = managers["auto"]
    dm.new_scene(KITCHEN)
    reply = dm.handle("pick up the thing on the far right")
    assert dm.state["held"] == 9, reply.text  # the lego, rightmost from the front (the can is far left)
