"""Lines typed while a turn runs are queued in order and none is lost (a gated test fake holds
the turn open; everything else in this folder drives the real DialogManager)."""

from __future__ import annotations

from chatbot.tui.app import RobochatApp
from chatbot.tui.screens import HelpScreen
from world.generate import generate


async def test_lines_typed_while_busy_queue_and_all_run(config, gated, settle, monkeypatch):
    monkeypatch.setattr("chatbot.tui.screens.chat.scene_map", lambda scene: "fake map")
    app = RobochatApp(config, scene=generate("blocks", seed=1, n_objects=4), factory=gated)
    async with app.run_test(size=(120, 40)) as pilot:
        for line in ("first", "second", "third"):
            await pilot.press(*line, "enter")
        await pilot.pause(0.1)
        log = app.chat.query_one("#log")
        assert [t.queued for t in log.turns("user")] == [False, True, True]
        await pilot.press(*"/help", "enter")  # answered at once, though the dialog is busy
        await pilot.pause(0.1)
        assert isinstance(app.screen, HelpScreen) and app.chat.busy
        await pilot.press("escape")
        gated.gate.set()
        await settle(pilot)
        robot = [t.text for t in log.turns("robot")]
        assert robot[-3:] == ["did first", "did second", "did third"]
        said = [t.text for t in log.turns() if t.speaker in ("user", "robot")]
        assert said[-7:] == ["first", "did first", "second", "did second", "third", "did third", "/help"]
        assert not any(t.queued for t in log.turns("user"))
        assert app.chat.session.dialog.handled == ["first", "second", "third"]
        assert "map after 3" in app.chat.query_one("#scene").map_text


async def test_the_log_keeps_at_most_max_turns(config, gated, settle, monkeypatch):
    """A long conversation keeps the screen's memory flat: the oldest turns leave the log."""
    monkeypatch.setattr("chatbot.tui.screens.chat.scene_map", lambda scene: "fake map")
    monkeypatch.setattr("chatbot.tui.widgets.conversation.ConversationLog.MAX_TURNS", 6)
    gated.gate.set()
    app = RobochatApp(config, scene=generate("blocks", seed=1, n_objects=4), factory=gated)
    async with app.run_test(size=(120, 40)) as pilot:
        await settle(pilot)
        for i in range(5):
            app.chat.submit(f"line {i}")
            await settle(pilot)
        turns = app.chat.query_one("#log").turns()
        assert len(turns) == 6
        assert turns[-1].text == "did line 4"
