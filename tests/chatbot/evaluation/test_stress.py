"""`python -m chatbot.stress`: a small run must find nothing; the generators are deterministic and
really hostile; the judges catch what they should. The full-size run is in the slow tier."""

from __future__ import annotations

import json
import random

import pytest

from chatbot.evaluation.stress.__main__ import main
from chatbot.evaluation.stress.bad_scenes import SCENE_FAMILIES, Case, scene_cases
from chatbot.evaluation.stress.bad_transcripts import TRANSCRIPT_FAMILIES, transcript_cases
from chatbot.evaluation.stress.malformed import cases, clear
from chatbot.evaluation.stress.utterances import KIND_WEIGHTS, utterances

KEYS = ["utterances", "crashes", "malformed_files", "unclear_errors", "replays", "replays_identical",
        "memory_growth_mb", "autosaves", "autosaves_replayed", "escape_leaks", "hangs", "peak_rss_mb",
        "disk_full_turns_lost"]


def _last_json(capsys) -> dict:
    out = capsys.readouterr().out.strip().splitlines()
    return json.loads(out[-1])


def test_small_stress_run_finds_nothing(capsys):
    code = main(["--json", "--utterances", "300", "--files", "60", "--replays", "3", "--turns", "50", "--lines", "60",
                 "--subprocess", "0", "--no-other-process", "--hostile", "0"])
    summary = _last_json(capsys)
    assert list(summary)[: len(KEYS)] == KEYS
    assert summary["utterances"] >= 300 and summary["malformed_files"] == 60 and summary["replays"] == 3
    assert summary["crashes"] == 0 and summary["unclear_errors"] == 0, summary["examples"]
    assert summary["not_sentences"] == 0 and summary["refusal_changed_state"] == 0, summary["examples"]
    assert summary["unclear_replies"] == 0, summary["examples"]
    assert summary["replays_identical"] == 3 and summary["conversation_turns"] == 50
    assert summary["slash_lines"] == 60 and summary["recordings_replay"] is True
    assert summary["memory_growth_mb"] <= 50 and code == 0


def test_utterances_are_deterministic_and_varied():
    a, b = list(utterances(7, 400)), list(utterances(7, 400))
    assert a == b and a != list(utterances(8, 400))
    assert {k for k, _ in a} == {k for k, _ in KIND_WEIGHTS}
    texts = [t for _, t in a]
    assert any(len(t) > 5000 for t in texts) and any(any(ord(c) < 32 for c in t) for t in texts)
    assert any(any(0xD800 <= ord(c) <= 0xDFFF for c in t) for t in texts)  # lone surrogates too


def test_every_file_family_is_drawn_and_invalid():
    drawn = list(cases(seed=3, n=2 * (len(SCENE_FAMILIES) + len(TRANSCRIPT_FAMILIES) + 2)))
    assert {c.family for c in drawn if c.suffix == ".json"} == set(SCENE_FAMILIES) | {"special file"}
    assert {c.family for c in drawn if c.suffix == ".yaml"} == set(TRANSCRIPT_FAMILIES) | {"special file"}
    assert [c.content for c in cases(3, 40)] == [c.content for c in cases(3, 40)]
    assert all(c.problem_words for c in drawn)


def test_scene_and_transcript_cases_cycle_families():
    rng = random.Random(1)
    assert len({c.family for c in scene_cases(rng, len(SCENE_FAMILIES) + 1)}) == len(SCENE_FAMILIES) + 1
    assert len({c.family for c in transcript_cases(rng, len(TRANSCRIPT_FAMILIES) + 1)}) == len(TRANSCRIPT_FAMILIES) + 1


@pytest.mark.parametrize("message,lacks", [
    ("/tmp/x/bad-0001-nan.json: object 1: field 'position' must be finite", None),
    ("field 'position' must be finite", "the file"),
    ("/tmp/x/bad-0001-nan.json: something is off", "the problem"),
    ("Traceback (most recent call last): ... /tmp/x/bad-0001-nan.json position", "a traceback"),
])
def test_clear_judge(tmp_path, message, lacks):
    case = Case("nan", ".json", b"", ("position",))
    verdict = clear(message, tmp_path / "bad-0001-nan.json", case)
    assert (verdict is None) if lacks is None else (lacks in verdict)


@pytest.mark.slow
def test_hostile_sessions_leak_nothing_and_every_autosave_replays():
    from chatbot.evaluation.stress.hostile import run_hostile

    result = run_hostile(1)
    assert result.sessions >= 6 and result.autosaves >= 4, result.examples
    assert result.autosaves_replayed == result.autosaves and result.escape_leaks == 0, result.examples
    assert result.hangs == 0 and result.disk_full_turns_lost == 0 and result.peak_rss_mb <= 1000, result.examples
    assert result.disk_full_turns_reported > 0  # the file-size limit was really reached


@pytest.mark.slow
def test_full_stress_run(capsys):
    code = main(["--json"])
    summary = _last_json(capsys)
    assert summary["utterances"] >= 10_000 and summary["malformed_files"] >= 500
    assert summary["replays"] >= 100 and summary["conversation_turns"] == 1000
    assert summary["crashes"] == 0 and summary["unclear_errors"] == 0, summary["examples"]
    assert summary["replays_identical"] == summary["replays"], summary["examples"]  # names the transcript that differed
    assert summary["memory_growth_mb"] <= 50
    assert summary["autosaves"] > 0 and summary["autosaves_replayed"] == summary["autosaves"]
    assert summary["escape_leaks"] == summary["hangs"] == summary["disk_full_turns_lost"] == 0
    assert summary["peak_rss_mb"] <= 1000
    assert code == 0, summary["examples"]
