"""What makes the screen fit a real terminal, piece by piece: the size read from the terminal's
own descriptor, the map split into picture and notes and redrawn to the panel, the one-line
status, and pasted text split into turns."""

from __future__ import annotations

import fcntl
import os
import pty
import struct
import termios

from textual import events
from textual.app import App

from chatbot.dialog import DialogManager
from chatbot.tui.app import RobochatApp
from chatbot.tui.capture import screen_text
from chatbot.tui.terminal import terminal_size
from chatbot.tui.widgets.scene_panel import order_notes, split_map
from chatbot.tui.widgets.status_line import StatusLine
from world.ascii import render_map
from world.scene import load_scene


def test_the_size_comes_from_the_terminal_descriptor_not_fd_1_or_the_environment(monkeypatch):
    leader, follower = pty.openpty()
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        fcntl.ioctl(follower, termios.TIOCSWINSZ, struct.pack("HHHH", 45, 140, 0, 0))
        monkeypatch.setenv("COLUMNS", "80")
        monkeypatch.setenv("LINES", "24")
        assert terminal_size((devnull, follower)) == (140, 45)
        fcntl.ioctl(follower, termios.TIOCSWINSZ, struct.pack("HHHH", 24, 80, 0, 0))  # a resize
        assert terminal_size((follower,)) == (80, 24)
        assert terminal_size((devnull,), fallback=(1, 2)) == (1, 2)
    finally:
        for fd in (leader, follower, devnull):
            os.close(fd)


def test_the_map_splits_into_picture_and_notes_legend_first(data_dir):
    scene = load_scene(data_dir / "scenes" / "four_front.json")
    picture, notes = split_map(render_map(scene, held=1, summary="picked 1 (red block) from 0.50, +0.15", width=40))
    assert picture[0].startswith("+") and picture[-2].startswith("+") and picture[-1].strip() == "^ you"
    assert all(len(line) <= 40 for line in picture)
    ordered = order_notes(notes)
    assert ordered[0].startswith("gripper: holding b1") and ordered[1].startswith("legend (")
    assert [n.split()[0] for n in ordered[-3:]] == ["last:", "you", "robot"]
    assert " b3 green  small  block  at 0.65, +0.00" in ordered  # a plain legend entry fits 40 columns
    assert split_map("map after 3") == ([], ["map after 3"])  # not a world/ascii map: shown as it came


async def test_the_status_line_is_one_line_with_a_long_transcript_path(tmp_path):
    long_path = str(tmp_path / ("deep" * 10) / "2026-12-17-10-00-00-12345.yaml")
    state = {"grounder": "adcg", "grounder_setting": "auto", "route_reason": "a scene of blocks only",
             "policy": "pomdp", "user": "front", "scene": "four_front", "transcript": long_path}

    class Only(App):
        def compose(self):
            yield StatusLine(id="status")

    app = Only()
    async with app.run_test(size=(100, 24)) as pilot:
        status = app.query_one(StatusLine)
        status.show(state, "ready")
        await pilot.pause()
        rows = screen_text(app).split("\n")
        assert rows[0].endswith("| 2026-12-17-10-00-00-12345.yaml") and "four_front" in rows[0], rows[0]
        assert not rows[1].strip()  # nothing wrapped onto a second row
        await pilot.resize_terminal(80, 24)
        await pilot.pause()
        rows = screen_text(app).split("\n")
        assert len(rows[0]) == 80 and rows[0].endswith("…") and "four_front" in rows[0], rows[0]
        assert not rows[1].strip()
        assert status.text.endswith(long_path)  # the full path is still there for whoever asks


async def test_at_80x24_the_map_is_redrawn_to_fit_and_the_legend_shows(config, settle):
    app = RobochatApp(config, factory=DialogManager)
    async with app.run_test(size=(80, 24)) as pilot:
        await settle(pilot)
        text = screen_text(app)
        panel = app.chat.query_one("#scene")
        assert panel.picture_width == 40
        assert all(len(line) <= 80 for line in text.split("\n"))
        assert "legend (b block" in text and "gripper: empty." in text, text
        await pilot.resize_terminal(150, 50)
        await pilot.pause(0.2)
        assert panel.picture_width > 60
        assert "b4 yellow small  block" in screen_text(app)


async def test_a_multi_line_paste_is_one_turn_per_line_and_keeps_the_unfinished_one(config, settle):
    app = RobochatApp(config, factory=DialogManager)
    async with app.run_test(size=(130, 42)) as pilot:
        await settle(pilot)
        prompt = app.chat.query_one("#prompt")
        prompt.value = "pick up "
        prompt.cursor_position = len(prompt.value)
        prompt.post_message(events.Paste("the red block\r\n\r\nput it down\rpick up the bl"))
        await pilot.pause()
        await settle(pilot)
        users = [t.text for t in app.chat.query_one("#log").turns("user")]
        assert users == ["pick up the red block", "put it down"]
        assert prompt.value == "pick up the bl" and prompt.history[-2:] == ["pick up the red block", "put it down"]
        await pilot.press(*"ue block", "enter")
        await settle(pilot)
        assert app.chat.session.dialog.state["held"] in (2, [2])
