"""Fixtures shared by the dialog tests: one DialogManager per module on the real sim, with scripted grounders."""

from __future__ import annotations

import pytest

from chatbot.dialog import DialogManager
from tests.chatbot.dialog_support import SCENE, ScriptedGrounder


@pytest.fixture(scope="module")
def shared_dm():
    dm = DialogManager(SCENE, grounders={"adcg": ScriptedGrounder("adcg"), "neural": ScriptedGrounder("neural", 0.5)},
                       transcript=False)
    dm.load_models()
    yield dm
    dm.close()


@pytest.fixture
def dm(shared_dm):
    """The module's DialogManager, back on the test scene with a fresh dialog state (a sim reset is fast)."""
    shared_dm.new_scene(SCENE)
    shared_dm.set_policy("pomdp")
    return shared_dm
