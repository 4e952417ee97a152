"""Fuzzing the conversation: generated utterances through `DialogManager.handle` on several scenes.

For every utterance it checks the promises of the dialog core:
- nothing raises out of `handle` (`escaped`), and no reply is the catch-all internal-fault
  sentence (`internal_faults`, an "error" event: an exception that `handle` had to swallow);
- every reply is a sentence: non-empty text ending in '.', '?' or '!' (`not_sentences`), and
  none quotes an empty string back ("I didn't understand ''."; `unclear_replies`);
- a turn that only refuses or fails leaves the world exactly as it was (`refusal_changed_state`,
  compared by the sim's state digest).

`crashes` is escaped + internal_faults. Each scene gets its own conversation (real sim, no
autosave), the policy rotates between scenes, and the grounder is ADCG for most scenes (cheap)
and a smaller slice goes through "auto" (the router, and the neural grounder when its weights
exist) on AUTO_SCENES.
"""

from __future__ import annotations

import re
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any

from chatbot.clarify.policies import POLICIES
from chatbot.dialog.events import Error, Failed, NewScene, Picked, Placed, Pointed, Refused, Reset, Undone
from chatbot.evaluation.stress.utterances import utterances
from grounders.router import ADCG

SCENES = (("tabletop", 3, 10), ("blocks", 5, 8), ("row", 2, 9), ("tower", 4, 8), ("tabletop", 11, 14), ("mixed", 1, 30))
AUTO_SCENES = (("tabletop", 7, 7),)  # few objects: the neural grounder captions every pair for a question
NON_TEXT = (None, b"pick up the red block", 42, ["pick"], 3.5)  # callers that break the type contract
QUIET = (Refused, Failed)
MOVES = (Picked, Placed, Undone, Reset, NewScene, Pointed)


@dataclass
class FuzzResult:
    """Counts from one fuzz run, plus up to a few examples of each kind of failure."""

    utterances: int = 0
    escaped: int = 0
    internal_faults: int = 0
    not_sentences: int = 0
    unclear_replies: int = 0
    refusal_changed_state: int = 0
    reached_physics: int = 0
    examples: dict[str, list[str]] = field(default_factory=dict)

    @property
    def crashes(self) -> int:
        return self.escaped + self.internal_faults

    def add(self, other: FuzzResult) -> None:
        """Fold another run's counts (and examples, up to five of each) into this one."""
        for key in ("utterances", "escaped", "internal_faults", "not_sentences", "unclear_replies",
                    "refusal_changed_state", "reached_physics"):
            setattr(self, key, getattr(self, key) + getattr(other, key))
        for what, shown in other.examples.items():
            self.examples.setdefault(what, []).extend(shown[: 5 - len(self.examples.get(what, []))])

    def note(self, what: str, text: Any, detail: str) -> None:
        shown = repr(text)
        shown = shown if len(shown) <= 120 else shown[:117] + "..."
        self.examples.setdefault(what, [])
        if len(self.examples[what]) < 5:
            self.examples[what].append(f"{shown} -> {detail}")


def is_sentence(text: Any) -> bool:
    """Non-empty text whose last visible character ends a sentence."""
    return isinstance(text, str) and text.strip() != "" and text.rstrip()[-1] in ".?!"


_EMPTY_QUOTE = re.compile(r"(?:^|(?<=[\s(]))''(?=[\s.,;:!?]|$)")  # "I didn't understand ''." (not "'')x'")


def unclear(text: str) -> bool:
    """A reply that quotes an empty string back: it names nothing the user can act on."""
    return bool(_EMPTY_QUOTE.search(text))


def _digest(dm: Any) -> str | None:
    return dm.state_digest()


def check_turn(dm: Any, text: Any, result: FuzzResult) -> None:
    """Run one utterance through `dm` and count every broken promise into `result`."""
    result.utterances += 1
    before = _digest(dm)
    try:
        reply = dm.handle(text)
    except Exception as exc:  # noqa: BLE001 - counting escapes is the point
        result.escaped += 1
        result.note("escaped", text, f"{type(exc).__name__}: {exc}")
        return
    if any(isinstance(e, Error) for e in reply.events):
        result.internal_faults += 1
        result.note("internal_faults", text, reply.text)
    if not is_sentence(reply.text):
        result.not_sentences += 1
        result.note("not_sentences", text, repr(reply.text[-80:]))
    elif unclear(reply.text) and not (isinstance(text, str) and "'" in text):  # a quote of quotes is no proof
        result.unclear_replies += 1
        result.note("unclear_replies", text, reply.text[:120])
    if any(isinstance(e, MOVES) for e in reply.events):
        result.reached_physics += 1
    elif any(isinstance(e, QUIET) for e in reply.events) and before is not None and _digest(dm) != before:
        result.refusal_changed_state += 1
        result.note("refusal_changed_state", text, reply.text)


def run_fuzz(n: int, seed: int = 0, scenes: tuple = SCENES, progress: Callable[[str], None] | None = None,
             grounder: str = ADCG, grounders: dict[str, Any] | None = None) -> FuzzResult:
    """`n` generated utterances spread over `scenes` (one conversation each, all with `grounder`, one
    simulator reset from table to table); the first conversation also gets values that are not text."""
    from chatbot.dialog import DialogManager
    from world.generate import generate
    from world.sim import Sim

    say = progress or (lambda _m: None)
    result = FuzzResult()
    per_scene = -(-n // len(scenes))
    stream = utterances(seed, n)
    start = time.perf_counter()
    tables = [generate(g, seed=s, n_objects=k) for g, s, k in scenes]
    sim = Sim(tables[0])
    try:
        for index, table in enumerate(tables):
            dm = DialogManager(table, grounder=grounder, policy=POLICIES[index % len(POLICIES)], transcript=False,
                               grounders=grounders)
            dm.attach_sim(sim)
            try:
                if index == 0 and grounder == ADCG:
                    for odd in NON_TEXT:
                        check_turn(dm, odd, result)
                for i, (_kind, text) in zip(range(per_scene), stream):
                    check_turn(dm, text, result)
                    if (i + 1) % 500 == 0:
                        say(f"fuzz: {result.utterances}/{n} utterances, {result.crashes} crashes, "
                            f"{time.perf_counter() - start:.0f} s")
            finally:
                dm.detach_sim()
                dm.close()
    finally:
        sim.close()
    return result


__all__ = ["FuzzResult", "run_fuzz", "check_turn", "is_sentence", "unclear", "SCENES", "AUTO_SCENES"]
