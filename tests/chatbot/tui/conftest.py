"""Fixtures for the TUI tests: a started app on a small real scene, and a helper that waits for
the chat screen to finish every queued turn."""

from __future__ import annotations

import threading
import time

import pytest

from chatbot.app.startup import StartConfig
from chatbot.dialog.reply import Reply


async def _settle(pilot, timeout: float = 60.0) -> None:
    """Wait until the screen has run every line it was given and painted the result."""
    screen = pilot.app.chat
    deadline = time.monotonic() + timeout
    while not screen.idle:
        if time.monotonic() > deadline:
            raise AssertionError(f"the chat screen was still busy after {timeout} s "
                                 f"(pending {list(screen.pending)}, busy {screen.busy})")
        await pilot.app.workers.wait_for_complete()
        await pilot.pause(0.02)
    await pilot.pause()


@pytest.fixture
def settle():
    return _settle


@pytest.fixture
def config(tmp_path, data_dir) -> StartConfig:
    """Four small blocks (red, blue, green, yellow), the user in front; ADCG so no torch loads."""
    return StartConfig(scene_file=str(data_dir / "scenes" / "four_front.json"), grounder="adcg", policy="pomdp",
                       transcript=str(tmp_path / "t.yaml"))


class GatedDialog:
    """Test fake: a dialog whose `handle` blocks until the test opens `gate`, so that lines typed
    meanwhile can be seen to queue. Only the busy-queue test uses it; the rest drive the real one."""

    gate = threading.Event()

    def __init__(self, scene, **settings):
        self.scene = scene
        self.transcript_path = settings.get("transcript")
        self.state = {"mode": "idle", "grounder": "adcg", "policy": "pomdp", "user": "front", "scene": "fake"}
        self.handled: list[str] = []

    def load_models(self, progress=None):
        if progress:
            progress(1.0, "nothing to load")

    def handle(self, text):
        self.gate.wait(10)
        self.handled.append(text)
        return Reply(f"did {text}", scene_ascii=f"map after {len(self.handled)}", state=self.state)


@pytest.fixture
def gated():
    GatedDialog.gate = threading.Event()
    yield GatedDialog
    GatedDialog.gate.set()

