"""The TUI driven with real keys through `App.run_test()`, on the real DialogManager and the real
pybullet arm: first paint, an instruction, a clarification round trip, history, the palette.

The first two tests run the app as shipped (the dialog in its own process); the rest put the
same DialogManager in a thread of the test process, which saves a process start each."""

from __future__ import annotations

import re

from chatbot.dialog import DialogManager
from chatbot.tui.app import RobochatApp
from chatbot.tui.capture import screen_text
from chatbot.tui.screens import HelpScreen
from chatbot.tui.screens.chat import LOADING_NOTE

SIZE = (130, 42)


def robot_says(app) -> list[str]:
    return [t.text for t in app.chat.query_one("#log").turns() if t.speaker in ("robot", "error")]


async def type_line(pilot, line: str) -> None:
    await pilot.press(*line, "enter")


async def test_first_paint_comes_before_the_models_and_says_so(config, settle):
    app = RobochatApp(config)  # as shipped: the dialog in its own process
    async with app.run_test(size=SIZE) as pilot:
        notes = [t.text for t in app.chat.query_one("#log").turns("note")]
        assert notes[0] == LOADING_NOTE
        await settle(pilot)
        assert app.events["paint"] < app.events["ready"]
        status = app.chat.query_one("#status").text
        assert "policy pomdp" in status and "user front" in status
        assert config.transcript in status


async def test_an_instruction_picks_and_the_map_changes(config, settle):
    app = RobochatApp(config)  # as shipped: the dialog in its own process
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        before = app.chat.query_one("#scene").map_text
        await type_line(pilot, "pick up the red block")
        await settle(pilot)
        assert "red block" in robot_says(app)[-1]
        panel = app.chat.query_one("#scene")
        assert panel.map_text != before
        assert panel.target == 1
        assert app.chat.session.dialog.state["held"] in (1, [1])


async def test_a_clarification_round_trip(config, settle):
    app = RobochatApp(config, factory=DialogManager)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        await type_line(pilot, "pick up the block")
        await settle(pilot)
        assert robot_says(app)[-1].rstrip().endswith("?")
        belief = app.chat.query_one("#belief")
        assert belief.display and len(belief.belief) >= 2
        await type_line(pilot, "no, the blue one")
        await settle(pilot)
        assert app.chat.session.dialog.state["held"] in (2, [2]), robot_says(app)[-2:]
        assert not belief.display


async def test_up_and_down_walk_the_input_history(config, settle):
    app = RobochatApp(config, factory=DialogManager)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        await type_line(pilot, "/help")
        assert isinstance(app.screen, HelpScreen)
        await pilot.press("escape")
        await type_line(pilot, "what do you see")
        await settle(pilot)
        prompt = app.chat.query_one("#prompt")
        await pilot.press("d", "r", "a", "f", "t", "up")
        assert prompt.value == "what do you see"
        await pilot.press("up")
        assert prompt.value == "/help"
        await pilot.press("down", "down")
        assert prompt.value == "draft"


async def test_the_command_palette_and_keys_run_commands(config, settle):
    app = RobochatApp(config, factory=DialogManager)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        await pilot.press("ctrl+p")
        await pilot.press(*"policy: generic")
        await pilot.pause(0.3)
        await pilot.press("enter")
        await settle(pilot)
        assert "policy generic" in app.chat.query_one("#status").text
        await pilot.press("f1")
        await pilot.pause()
        assert isinstance(app.screen, HelpScreen)
        help_text = screen_text(app)
        assert "/replay FILE" in help_text and "ctrl+p" in help_text
        await pilot.press("f1")
        await pilot.pause()
        assert app.screen is app.chat


async def test_the_palette_lists_each_command_once(config, settle):
    from textual.command import CommandPalette

    app = RobochatApp(config, factory=DialogManager)
    async with app.run_test(size=SIZE) as pilot:
        titles = [c.title for c in app.get_system_commands(app.chat)]
        assert len(titles) == len(set(titles)), sorted(t for t in titles if titles.count(t) > 1)
        assert "Quit" in titles and "Help" in titles
        await pilot.press("ctrl+p")
        await pilot.pause()
        assert isinstance(app.screen, CommandPalette)


async def test_text_and_svg_captures_show_log_map_belief_and_keys(config, settle):
    """Our own snapshot test (pytest-textual-snapshot pins pytest < 9): the screen as text, checked
    for the parts a person must see, and the SVG export of the same screen."""
    app = RobochatApp(config, factory=DialogManager)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        await type_line(pilot, "pick up the block")
        await settle(pilot)
        text = screen_text(app)
        svg = app.export_screenshot(title="robochat")
    assert "you> pick up the block" in text and "robot> Do you mean" in text
    assert "which one do you mean? (belief)" in text and "█" in text and "<- asking" in text
    assert re.search(r"\+-{20,}R-{20,}\+", text)  # the map's top edge, unwrapped
    assert "policy pomdp" in text
    for key in ("^q Quit", "f1 Help", "^n New scene", "^z Undo", "^r Reset", "^p palette"):
        assert key in text
    assert svg.startswith("<svg") and "pick&#160;up&#160;the&#160;block" in svg


async def test_without_a_dialog_process_the_dialog_runs_in_a_thread_and_says_so(config, settle, monkeypatch):
    from chatbot.app.dialog_process import DialogProcess, DialogProcessError

    def refuse(self, *args, **kwargs):
        raise DialogProcessError("no processes in this sandbox")

    monkeypatch.setattr(DialogProcess, "__init__", refuse)
    app = RobochatApp(config)
    async with app.run_test(size=SIZE) as pilot:
        await settle(pilot)
        notes = [t.text for t in app.chat.query_one("#log").turns("note")]
        assert any("no processes in this sandbox" in n for n in notes)
        await type_line(pilot, "pick up the red block")
        await settle(pilot)
        assert "red block" in robot_says(app)[-1]
        assert isinstance(app.chat.session.dialog, DialogManager)
