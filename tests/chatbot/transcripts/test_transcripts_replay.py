"""Every transcript in transcripts/ replays green on the real grounders and the real sim, deterministically."""

from pathlib import Path

import pytest

from chatbot.dialog import shared_grounder
from chatbot.transcripts.format import load_transcript
from chatbot.transcripts.replay import replay, report

TRANSCRIPTS = sorted((Path(__file__).parents[3] / "transcripts").glob("*.yaml"))


@pytest.fixture(scope="session")
def real_grounders():
    """Both real grounders, loaded once per test session (the neural weights are the slow part).

    A grounder that cannot load fails loudly here, naming the command that rebuilds it: the
    transcripts are only meaningful on both.
    """
    return {"adcg": shared_grounder("adcg"), "neural": shared_grounder("neural")}


@pytest.fixture(scope="module")
def sim():
    """One physics client for every replay: a reset costs a third of a fresh start."""
    from world.sim import Sim

    sim = Sim(load_transcript(TRANSCRIPTS[0]).scene)
    yield sim
    sim.close()


def test_there_are_enough_transcripts():
    assert len(TRANSCRIPTS) >= 15


@pytest.mark.parametrize("path", TRANSCRIPTS, ids=[p.stem for p in TRANSCRIPTS])
def test_transcript_replays(path, real_grounders, sim):
    result = replay(load_transcript(path), real_grounders, sim)
    assert result.ok, report(result)


def test_replays_are_identical(real_grounders, sim):
    """Same transcript, same replies, same events, same final world digest, on a fresh or a reused sim."""
    transcript = load_transcript(TRANSCRIPTS[0].parent / "place_relations.yaml")
    first, second = replay(transcript, real_grounders), replay(transcript, real_grounders, sim)
    assert [(t.reply, t.events, t.digest) for t in first.turns] == [(t.reply, t.events, t.digest) for t in second.turns]
    assert first.digest == second.digest
