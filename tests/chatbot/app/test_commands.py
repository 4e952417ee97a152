"""Slash-command parsing and execution (`chatbot.app.commands`), on the real DialogManager."""

from __future__ import annotations

import json
import os

import pytest

from chatbot.app.commands import COMMANDS, help_text, parse_command, printable
from chatbot.transcripts.saving import SaveRefused, save_scene
from world.scene import load_scene


def test_parse_known_command_with_quoted_file():
    cmd = parse_command('/load "my scenes/a b.json"')
    assert (cmd.name, cmd.args, cmd.error) == ("load", ("my scenes/a b.json",), None)


@pytest.mark.parametrize("line, words", [
    ("/frobnicate", ["unknown command '/frobnicate'", "/help"]),
    ("/hepl", ["did you mean /help"]),
    ("/load", ["/load takes 1 argument", "usage: /load FILE"]),
    ("/reset now", ["/reset takes no arguments"]),
    ('/load "unclosed', ["check the quotes"]),
    ("/", ["lone '/'"]),
])
def test_parse_errors_say_what_and_what_next(line, words):
    cmd = parse_command(line)
    assert cmd.error is not None
    for word in words:
        assert word in cmd.error


def test_help_lists_every_command():
    text = help_text()
    for name in COMMANDS:
        assert f"/{name}" in text


def test_printable_spells_out_control_characters_and_shortens():
    assert printable("a\x1b[31mb\x07") == "a\\x1b[31mb\\x07"
    long = printable("x" * 10_000)
    assert len(long) < 400 and "+9700 more characters" in long


@pytest.fixture
def scene():
    from world.generate import generate

    return generate("blocks", seed=2, n_objects=4)


def test_save_scene_writes_only_the_named_file(tmp_path, scene):
    target = tmp_path / "out.json"
    assert save_scene(scene, target) == target
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.json"]
    assert load_scene(target).ids == scene.ids


def test_save_scene_never_overwrites_unasked(tmp_path, scene):
    target = tmp_path / "out.json"
    target.write_text("precious")
    with pytest.raises(SaveRefused, match="already exists; nothing written.*--overwrite"):
        save_scene(scene, target)
    assert target.read_text() == "precious"
    save_scene(scene, target, overwrite=True)
    assert json.loads(target.read_text())["version"] == 1


@pytest.mark.parametrize("case", ["symlink", "directory", "no-folder"])
def test_save_refuses_links_directories_and_missing_folders(tmp_path, scene, case):
    victim = tmp_path / "victim.txt"
    victim.write_text("precious")
    target = {"symlink": tmp_path / "link.json", "directory": tmp_path,
              "no-folder": tmp_path / "nowhere" / "x.json"}[case]
    if case == "symlink":
        os.symlink(victim, target)
    with pytest.raises(SaveRefused, match="nothing written"):
        save_scene(scene, target)
    assert victim.read_text() == "precious"
    assert not (tmp_path / "nowhere").exists()


def test_session_commands_on_the_real_dialog(data_dir, tmp_path):
    from chatbot.app.startup import StartConfig, start_session

    session = start_session(StartConfig(scene_file=str(data_dir / "scenes" / "four_front.json"), grounder="adcg",
                                        transcript=str(tmp_path / "t.yaml")))
    try:
        assert "unknown generator 'volcano'" in session.run("/scene volcano").text
        assert "whole numbers" in session.run("/scene blocks seven").text
        assert "2 to 40 objects, not 99" in session.run("/scene blocks 1 99").text
        assert sorted(session.dialog.scene.ids) == [1, 2, 3, 4]  # refused /scene lines changed nothing
        outcome = session.run("/scene blocks 4 5")
        assert outcome.ok and len(session.dialog.scene.objects) == 5 and outcome.reply.scene_ascii
        assert session.run("/scene").ok and session.seed == 5  # the next seed of the same generator
        assert "only one flag, --overwrite" not in session.run(f"/save {tmp_path / 's.json'}").text
        assert "knows one flag" in session.run(f"/save {tmp_path / 's.json'} --force").text
        assert "already exists" in session.run(f"/save {tmp_path / 's.json'}").text
        assert session.run(f"/save {tmp_path / 's.json'} --overwrite").ok
        quit_ = session.run("/quit")
        assert quit_.quit and str(tmp_path) in quit_.text
    finally:
        session.dialog.close()
