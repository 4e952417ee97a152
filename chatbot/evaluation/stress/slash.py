"""Fuzzing the typed-line entry point the screens share, `chatbot.app.commands.Session.run`, with slash
commands (known, misspelt, with odd arguments, quotes, flags) mixed with instructions, and recording
the conversation to check that its own transcript loads and replays (a recording is a test).

Everything runs inside a temporary folder (the working directory and $ROBOCHAT_HOME): `/save` names
only bare file names there, so the fuzz never writes anywhere else. A line whose outcome is the
catch-all "Something went wrong inside robochat" counts as a crash.
"""

from __future__ import annotations

import os
import random
import tempfile
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

from chatbot.evaluation.stress.fuzz import is_sentence
from chatbot.evaluation.stress.utterances import utterances
from grounders.router import ADCG

NAMES = ("help", "scene", "load", "save", "reset", "undo", "policy", "grounder", "user", "replay", "hepl", "sav",
         "SCENE", "Undo", "quit", "", "scene!", "lo ad")
ARGS = ("tabletop", "blocks", "row", "tower", "forest", "7", "-1", "99999999999999999999", "0", "41", "2", "x",
        "pomdp", "generic", "greedy", "auto", "neural", "adcg", "front", "behind", "north", "--overwrite", "--force",
        '"unclosed', "'a b.json'", "scene.json", "dialog.yaml", "missing.json", "missing.yaml", "dir", "🤖", "\x00",
        "..", "a" * 300)


@dataclass
class SlashResult:
    """Counts from the slash fuzz and the record-and-replay check."""

    lines: int = 0
    crashes: int = 0
    not_sentences: int = 0
    recording_files: int = 0
    recording_turns: int = 0
    recording_replays: bool = False
    examples: dict[str, list[str]] = field(default_factory=dict)

    def note(self, what: str, text: str) -> None:
        shown = self.examples.setdefault(what, [])
        if len(shown) < 5:
            shown.append(text[:200])


def slash_lines(seed: int, n: int) -> Iterator[str]:
    """`n` typed lines: two in three a slash command with random arguments, the rest fuzzed words."""
    rng = random.Random(seed)
    words = utterances(seed + 1000, n)
    for _ in range(n):
        if rng.random() < 0.34:
            yield next(words)[1]
            continue
        name = rng.choice(NAMES)
        if name == "quit":
            name = "help"  # /quit ends the loop of a real screen; here it would only be said once
        args = [rng.choice(ARGS) for _ in range(rng.choice((0, 1, 1, 2, 3)))]
        yield " ".join([rng.choice(("/", "/", " /", "//")) + name, *args])


def run_slash(n: int, seed: int = 0, progress: Callable[[str], None] | None = None) -> SlashResult:
    """`n` lines through Session.run on a recording DialogManager, then replay the recording."""
    from chatbot.app.commands import Session
    from chatbot.dialog import DialogManager
    from chatbot.transcripts.format import TranscriptError, load_transcript
    from chatbot.transcripts.replay import replay
    from world.generate import generate

    say = progress or (lambda _m: None)
    result = SlashResult()
    old_cwd, old_home = Path.cwd(), os.environ.get("ROBOCHAT_HOME")
    with tempfile.TemporaryDirectory(prefix="robochat-slash-") as tmp:
        os.chdir(tmp)
        os.environ["ROBOCHAT_HOME"] = str(Path(tmp) / "home")
        (Path(tmp) / "dir").mkdir()
        generate("row", seed=1, n_objects=6).save(Path(tmp) / "scene.json")
        dm = DialogManager(generate("tabletop", seed=5, n_objects=8), grounder=ADCG, transcript=Path(tmp) / "rec.yaml")
        session = Session(dm)
        try:
            for i, line in enumerate(slash_lines(seed, n)):
                outcome = session.run(line)
                result.lines += 1
                if "went wrong inside" in outcome.text:
                    result.crashes += 1
                    result.note("crashes", f"{line!r} -> {outcome.text}")
                elif not outcome.text.strip():
                    result.not_sentences += 1
                    result.note("empty outcomes", repr(line))
                elif outcome.reply is not None and not is_sentence(outcome.reply.text):
                    result.not_sentences += 1
                    result.note("not sentences", f"{line!r} -> {outcome.reply.text[-80:]!r}")
                if (i + 1) % 100 == 0:
                    say(f"slash: {i + 1}/{n} lines, {result.crashes} crashes")
            dm.close()
            result.recording_replays = True
            for path in sorted(Path(tmp).glob("rec*.yaml")):  # /scene and /load start a new file per table
                recording = load_transcript(path)
                result.recording_files += 1
                result.recording_turns += len(recording.turns)
                replayed = replay(recording)
                result.recording_replays &= replayed.ok
                for t in [t for t in replayed.turns if t.problems][:3]:
                    result.note("recording mismatch", f"{path.name} turn {t.index} {t.user!r}: {'; '.join(t.problems)}")
        except TranscriptError as exc:
            result.note("recording unreadable", str(exc))
        finally:
            dm.close()
            os.chdir(old_cwd)
            if old_home is None:
                os.environ.pop("ROBOCHAT_HOME", None)
            else:
                os.environ["ROBOCHAT_HOME"] = old_home
    return result


__all__ = ["SlashResult", "run_slash", "slash_lines"]
