"""Every slash command and the bad inputs of the issue, typed into the real app."""

from __future__ import annotations

import shutil
from pathlib import Path

from textual import events

from chatbot.dialog import DialogManager
from chatbot.tui.app import RobochatApp

SIZE = (130, 42)


def last(app, speaker: str | None = None) -> str:
    turns = [t for t in app.chat.query_one("#log").turns() if speaker is None or t.speaker == speaker]
    return turns[-1].text


async def say(pilot, line: str, settle) -> str:
    """Put `line` in the input and press a real enter (the other tests type every key; typing
    every key of every command here would cost ~70 ms a key on a busy two-core machine)."""
    prompt = pilot.app.chat.query_one("#prompt")
    prompt.value = line
    await pilot.press("enter")
    await settle(pilot)
    turns = [t for t in pilot.app.chat.query_one("#log").turns() if t.speaker in ("robot", "error")]
    return turns[-1].text


async def test_scene_load_save_reset_undo(config, settle, tmp_path, data_dir, monkeypatch):
    monkeypatch.chdir(tmp_path)  # short relative paths: the pilot types every character
    shutil.copy(data_dir / "scenes" / "four_front.json", "four.json")
    Path("bad.json").write_text("{not json")
    app = RobochatApp(config, factory=DialogManager)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        dialog = app.chat.session.dialog
        await say(pilot, "/scene blocks 5 6", settle)
        assert len(dialog.scene.objects) == 6
        assert "/load reads scene JSON" in await say(pilot, "/load x.yaml", settle)
        assert "no such scene file" in await say(pilot, "/load missing.json", settle)
        assert "bad JSON" in await say(pilot, "/load bad.json", settle)
        assert len(dialog.scene.objects) == 6  # a bad /load changes nothing
        await say(pilot, "/load four.json", settle)
        assert sorted(dialog.scene.ids) == [1, 2, 3, 4]
        assert "Saved the current scene" in await say(pilot, "/save s.json", settle)
        assert "already exists" in await say(pilot, "/save s.json", settle)
        assert "Saved the transcript" in await say(pilot, "/save d.yaml", settle)
        assert "version: 1" in Path("d.yaml").read_text()
        before = app.chat.query_one("#scene").map_text
        await say(pilot, "pick up the red block", settle)
        assert app.chat.query_one("#scene").map_text != before
        await say(pilot, "/undo", settle)
        assert dialog.state["held"] in (None, [], ())
        await say(pilot, "pick up the blue block", settle)
        await say(pilot, "/reset", settle)
        assert dialog.state["held"] in (None, [], ())


async def test_policy_grounder_user(config, settle):
    app = RobochatApp(config, factory=DialogManager)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        status = app.chat.query_one("#status")
        await say(pilot, "/policy heuristic", settle)
        await say(pilot, "/grounder auto", settle)
        await say(pilot, "/user left", settle)
        assert "policy heuristic" in status.text and "user left" in status.text
        assert "grounder auto" in status.text
        assert "unknown policy 'telepathy'" in await say(pilot, "/policy telepathy", settle)
        assert "unknown user position" in await say(pilot, "/user ceiling", settle)


async def test_bad_input_gets_a_clear_reply_and_nothing_is_lost(config, settle):
    app = RobochatApp(config, factory=DialogManager)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        assert "Nothing typed" in await say(pilot, "", settle)
        assert "unknown command '/frobnicate'" in await say(pilot, "/frobnicate", settle)
        prompt = app.chat.query_one("#prompt")
        prompt.post_message(events.Paste("pick up \x1b[31mthe\x07 red block"))
        await pilot.pause()
        await pilot.press("enter")
        await settle(pilot)
        assert "\\x1b" in last(app, "user") and last(app)
        prompt.post_message(events.Paste("pick up the " + "very " * 2000 + "red block\nsecond line"))
        await pilot.pause()
        await settle(pilot)  # the finished first line ran as a turn; the unfinished one waits
        assert prompt.value == "second line"
        assert "more characters" in last(app, "user")
        assert last(app) and app.chat.session is not None
        await say(pilot, "/undo", settle)
        assert "[bold]" in await say(pilot, "/load [bold]", settle)  # markup shows as typed


async def test_quit_leaves_the_transcript_on_disk(config, settle):
    app = RobochatApp(config, factory=DialogManager)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        await say(pilot, "what do you see", settle)
        await pilot.press(*"/quit", "enter")
        await pilot.pause()
    assert app.return_code == 0
    assert "what do you see" in Path(config.transcript).read_text()


TRANSCRIPT = """\
version: 1
scene: {file: four.json}
grounder: adcg
policy: pomdp
turns:
  - user: pick up the red block
    expect: {picks: 1}
  - set: {policy: generic}
  - user: put it down
  - user: pick up the yellow block
    expect: {picks: 2}
"""


async def test_replay_plays_turns_into_the_log_and_reports_mismatches(config, settle, tmp_path, data_dir,
                                                                       monkeypatch):
    monkeypatch.chdir(tmp_path)
    shutil.copy(data_dir / "scenes" / "four_front.json", "four.json")
    Path("script.yaml").write_text(TRANSCRIPT)
    Path("evil.yaml").write_text("version: 1\nscene: !!python/object/apply:os.system ['touch pwned']\nturns: []\n")
    app = RobochatApp(config, factory=DialogManager)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        verdict = await say(pilot, "/replay script.yaml", settle)
        assert "1 of 4 turns differ (turn 4)" in verdict
        users = [t.text for t in app.chat.query_one("#log").turns("user")]
        assert users[-4:] == ["pick up the red block", "/policy generic", "put it down", "pick up the yellow block"]
        errors = [t.text for t in app.chat.query_one("#log").turns("error")]
        assert any("expected a pick of object 2, got picked 4" in e for e in errors)
        assert "policy generic" in app.chat.query_one("#status").text
        assert "no such transcript" in await say(pilot, "/replay missing.yaml", settle)
        assert "Could not replay" in await say(pilot, "/replay evil.yaml", settle)
    assert not Path("pwned").exists()
