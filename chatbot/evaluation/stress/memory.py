"""A long conversation with flat memory: `run_long_conversation(turns)` talks to one DialogManager on
the real simulator for `turns` turns and measures the process's resident memory (psutil RSS).

The script cycles through what a person does in a long session: picks and put-downs of each
object by its words, undo, a look around, pointing, an ambiguous request with its question
answered (or cancelled), gibberish, an answer out of turn, and now and then a reset. Memory is
measured after a warm-up (the first tenth of the turns, at least 20: caches, allocator pools and
the sim's first contacts settle there) and again at the end; `growth_mb` is the difference.
"""

from __future__ import annotations

import gc
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from typing import Any

import psutil

from chatbot.clarify.policies import DEFAULT_POLICY
from grounders.router import ADCG


@dataclass
class MemoryResult:
    """RSS at the end of the warm-up and of the conversation (MB), samples along the way, fault counts."""

    turns: int = 0
    baseline_mb: float = 0.0
    final_mb: float = 0.0
    samples_mb: list[float] = field(default_factory=list)
    faults: int = 0
    seconds: float = 0.0

    @property
    def growth_mb(self) -> float:
        return round(self.final_mb - self.baseline_mb, 1)


def _rss_mb() -> float:
    gc.collect()
    return psutil.Process().memory_info().rss / 2**20


def script(scene: Any) -> Iterator[str]:
    """The endless turn cycle for `scene` (see the module docstring)."""
    kinds: dict[str, int] = {}
    for o in scene.objects:
        kinds[o.kind] = kinds.get(o.kind, 0) + 1
    plural = next((k for k, n in kinds.items() if n > 1), scene.objects[0].kind)
    round_no = 0
    while True:
        for o in scene.objects:
            words = f"{o.color} {o.kind}"
            yield f"pick up the {words}"
            yield "put it down" if round_no % 2 == 0 else "put it back"
            yield "undo"
            yield "what do you see"
            yield f"point at the {words}"
            yield f"pick up the {plural}"
            yield ("no, the other one", "cancel", "yes", "the left one")[round_no % 4]
            yield "put it down"
            yield "blorp zzzt " * (1 + round_no % 5)
            yield "yes"
        yield "reset"
        round_no += 1


def run_long_conversation(turns: int = 1000, progress: Callable[[str], None] | None = None,
                          grounder: str = ADCG) -> MemoryResult:
    """Talk for `turns` turns on a generated table and measure memory growth after the warm-up."""
    from chatbot.dialog import DialogManager
    from chatbot.dialog.events import Error
    from world.generate import generate

    say = progress or (lambda _m: None)
    scene = generate("tabletop", seed=3, n_objects=10)
    result = MemoryResult()
    warmup = max(20, turns // 10)
    dm = DialogManager(scene, grounder=grounder, policy=DEFAULT_POLICY, transcript=False)
    start = time.perf_counter()
    try:
        for i, text in zip(range(turns), script(scene)):
            reply = dm.handle(text)
            result.turns += 1
            result.faults += any(isinstance(e, Error) for e in reply.events)
            if i + 1 == warmup:
                result.baseline_mb = _rss_mb()
            if (i + 1) % 100 == 0:
                result.samples_mb.append(round(_rss_mb(), 1))
                say(f"conversation: {i + 1}/{turns} turns, rss {result.samples_mb[-1]:.0f} MB, "
                    f"{time.perf_counter() - start:.0f} s")
        result.final_mb = _rss_mb()
        if result.baseline_mb == 0.0:
            result.baseline_mb = result.final_mb
    finally:
        dm.close()
    result.seconds = round(time.perf_counter() - start, 1)
    return result


__all__ = ["MemoryResult", "run_long_conversation", "script"]
