"""A knocked-off object was listed as on the table (found by the stress work on physics faults):
"what do you see" named the mug on the floor among the objects on the table, and the map left it
out without a word (chatbot/dialog/scene_questions.py `inventory`). Now the reply says it has fallen.
"""

from __future__ import annotations

from chatbot.dialog import DialogManager
from tests.chatbot.dialog.test_physics_faults import _knock_off
from tests.chatbot.dialog_support import SCENE, ScriptedGrounder


def test_fallen_object_is_reported_not_listed():
    dm = DialogManager(SCENE, grounders={"adcg": ScriptedGrounder("adcg")}, grounder="adcg", transcript=False)
    try:
        dm.load_models()
        _knock_off(dm, 5)
        text = dm.handle("what do you see").text
        seen, _, rest = text.partition(". ")
        assert "duck" not in seen and "green mug" in seen
        assert rest.startswith("The medium yellow duck (5) has fallen off the table")
        assert "reset" in rest
    finally:
        dm.close()
