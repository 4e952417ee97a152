"""Replay transcripts through the dialog core and compare what happened with what they expect.

`replay(transcript, grounders)` runs every turn through a fresh DialogManager on the
transcript's scene and checks each turn's `expect` (asks, says, picks, places, refuses,
grounder), its recorded `robot` reply (exactly) and `digest` (the world's state).
`replay_files(paths)` is `robochat replay`: a report per file, expected vs got per
mismatching turn, exit status 1 on any mismatch or unreadable file.
"""

from __future__ import annotations

import math
import sys
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, TypeVar

from chatbot.dialog.events import Asked, Event, Failed, Grounded, Picked, Placed, Refused, Undone
from chatbot.dialog.reply import Reply
from chatbot.transcripts.format import AFTER_PAIRS, Expect, Transcript, TranscriptError, Turn, load_transcript
from world import space
from world.checks import standing_on

NEAR_M = space.PLACE_CHECK_TOLERANCE  # `places: {near: [x, y, z]}` holds within 3 cm (DESIGN.md)
MOVED_M = 0.01  # `after: moved / unmoved`: more / less than 1 cm from where it stood when the transcript began
TABLE_CONTACT_M = 0.01  # `after: on_table`: its bottom within this of the table top


E = TypeVar("E", bound=Event)


@dataclass(frozen=True)
class TurnResult:
    """One replayed turn: what was said, what came back, and each mismatch as a sentence."""

    index: int
    line: int
    user: str
    reply: str
    problems: tuple[str, ...] = ()
    digest: str | None = None
    events: tuple[Event, ...] = ()


@dataclass(frozen=True)
class ReplayResult:
    """A whole transcript's replay. `ok` when no turn had a problem."""

    path: str
    turns: tuple[TurnResult, ...]
    digest: str | None = None
    problems: tuple[str, ...] = field(default_factory=tuple)

    @property
    def ok(self) -> bool:
        return not self.problems and all(not t.problems for t in self.turns)


def _of(reply: Reply, kind: type[E]) -> list[E]:
    return [e for e in reply.events if isinstance(e, kind)]


def check_turn(expect: Expect, reply: Reply) -> list[str]:
    """Every way `reply` differs from `expect`, as 'expected ..., got ...' sentences."""
    problems = []
    asked = bool(_of(reply, Asked))
    if expect.asks is not None and expect.asks != asked:
        problems.append(f"expected {'a question' if expect.asks else 'no question'}, got "
                        f"{'a question' if asked else 'no question'}")
    for text in expect.says:
        if text.lower() not in reply.text.lower():
            problems.append(f"expected the reply to say {text!r}")
    picked = [e.object for e in _of(reply, Picked)]
    if isinstance(expect.picks, tuple):
        if not _in_order(expect.picks, picked):
            problems.append(f"expected picks of objects {', '.join(map(str, expect.picks))} in that order, got "
                            f"{_ids(picked, 'picked')}")
    elif expect.picks is not None and expect.picks not in picked:
        problems.append(f"expected a pick of object {expect.picks}, got {_ids(picked, 'picked')}")
    if isinstance(expect.places, tuple):
        problems.extend(_check_place_list(expect.places, _of(reply, Placed)))
    elif expect.places is not None:
        problems.extend(_check_places(expect.places, _of(reply, Placed)))
    refused = bool(_of(reply, Refused) or _of(reply, Failed))
    if expect.refuses is not None and expect.refuses != refused:
        problems.append(f"expected {'a refusal' if expect.refuses else 'no refusal'}, got "
                        f"{'a refusal' if refused else 'no refusal'}")
    if expect.refuses and (picked or _of(reply, Placed)) and not _of(reply, Undone):
        problems.append("expected a refusal with nothing moved, but something moved")
    grounded = [e.grounder for e in _of(reply, Grounded)]
    if expect.grounder is not None and expect.grounder not in grounded:
        problems.append(f"expected grounder {expect.grounder}, got {', '.join(grounded) or 'no grounding'}")
    return problems


def _in_order(want: tuple[int, ...], got: list[int]) -> bool:
    """`want` appears in `got` in this order (other ids may come between)."""
    it = iter(got)
    return all(any(g == w for g in it) for w in want)


def _check_place_list(want: tuple[dict[str, Any], ...], placed: list[Placed]) -> list[str]:
    """Each wanted place, in order: the first place of that object after the previous match must fit it."""
    at = 0
    for w in want:
        idx = next((i for i in range(at, len(placed)) if placed[i].object == w["object"]), None)
        if idx is None:
            return [f"expected object {w['object']} placed (in the order listed), got "
                    f"{_ids([e.object for e in placed], 'placed')}"]
        problems = _check_places(w, [placed[idx]])
        if problems:
            return problems
        at = idx + 1
    return []


def check_after(after: dict[str, Any] | None, scene: Any, held: int | None,
                start: dict[int, tuple[float, ...]]) -> list[str]:
    """Every `after:` fact that does not hold in `scene` (the world after the turn, as the user sees it).

    `start`: each object's position when the transcript began (for moved / unmoved)."""
    if not after:
        return []
    problems = []
    ids = set(scene.ids)
    for key, value in after.items():
        named = [value] if key == "held" and value is not None else \
            [i for pair in value for i in pair] if key in AFTER_PAIRS else [] if key == "held" else list(value)
        missing = sorted({i for i in named if i not in ids})
        if missing:
            problems.append(f"after: {key} names object {', '.join(map(str, missing))}, which the scene does not have")
            continue
        if key == "held":
            if held != value:
                problems.append(f"after: expected {'an empty hand' if value is None else f'object {value} held'}, got "
                                f"{'an empty hand' if held is None else f'object {held} held'}")
        elif key == "rests_on":
            for a, b in value:
                if a == held or a not in resting_ids(scene, b):
                    problems.append(f"after: expected object {a} resting on object {b}, got {_where(scene, a, held)}")
        elif key == "on_table":
            for a in value:
                if a == held or not on_table(scene.by_id(a)):
                    problems.append(f"after: expected object {a} on the table, got {_where(scene, a, held)}")
        elif key in ("moved", "unmoved"):
            for a in value:
                d = math.dist(scene.by_id(a).position, start[a]) if a in start else 0.0
                if (d > MOVED_M) != (key == "moved"):
                    problems.append(f"after: expected object {a} {'moved' if key == 'moved' else 'unmoved'} (more / less "
                                    f"than {MOVED_M} m from where it began), got {d:.3f} m")
        else:
            relation = key.replace("_", " ")
            for a, b in value:
                if not space.relation_holds(relation, scene.by_id(a), scene.by_id(b), scene.user):
                    problems.append(f"after: expected object {a} {relation} object {b} (as you see it), got "
                                    f"{_where(scene, a, held)}")
    return problems


def resting_ids(scene: Any, support: int) -> list[int]:
    """Ids of the objects standing directly on (or in) `support` (world.checks.resting_on)."""
    return standing_on(scene, support)


def on_table(obj: Any) -> bool:
    return obj.position[2] - obj.height / 2 < TABLE_CONTACT_M


def _where(scene: Any, a: int, held: int | None) -> str:
    if a == held:
        return "it is held"
    obj = scene.by_id(a)
    under = [o.id for o in scene.objects if a in resting_ids(scene, o.id)]
    at = "(" + ", ".join(f"{v:.2f}" for v in obj.position) + ")"
    return f"it stands on object {under[0]} at {at}" if under else \
        f"it is on the table at {at}" if on_table(obj) else f"it is at {at}"


def _ids(ids: list[int], verb: str) -> str:
    return f"{verb} {', '.join(map(str, ids))}" if ids else f"{verb} nothing"


def _check_places(want: dict[str, Any], placed: list[Placed]) -> list[str]:
    mine = [e for e in placed if e.object == want["object"]]
    if not mine:
        return [f"expected object {want['object']} placed, got {_ids([e.object for e in placed], 'placed')}"]
    e = mine[-1]
    if "onto" in want and e.onto != want["onto"]:
        onto = "the table" if e.onto is None else e.onto
        return [f"expected object {want['object']} placed onto {want['onto']}, got onto {onto}"]
    if "near" in want:
        pos = list(e.position) if e.position is not None else None
        if pos is None:
            return [f"expected object {want['object']} near {want['near']}, got no position"]
        d = math.dist(pos[: len(want["near"])], want["near"])
        if d > NEAR_M:
            return [f"expected object {want['object']} within {NEAR_M} m of {want['near']}, got {pos} ({d:.3f} m away)"]
    return []


def _run_turn(dm: Any, turn: Turn) -> Reply:
    if turn.settings is None:
        return dm.handle(turn.user)
    reply = None
    for key, value in turn.settings.items():
        reply = {"policy": dm.set_policy, "grounder": dm.set_grounder, "user": dm.set_user,
                 "target": dm.set_target}[key](value)
    return reply


def replay(transcript: Transcript, grounders: Mapping[str, Any] | None = None, sim: Any = None) -> ReplayResult:
    """Run `transcript` through a fresh DialogManager (no autosave) and check every turn.

    `sim`: a world.sim.Sim to reuse (reset onto the transcript's scene, left open);
    by default the replay builds its own and closes it.
    """
    from chatbot.dialog import DialogManager

    dm = DialogManager(transcript.scene, grounder=transcript.grounder, policy=transcript.policy,
                       user=transcript.user_position, transcript=False, grounders=grounders)
    if sim is not None:
        dm.attach_sim(sim)
    results = []
    try:
        dm.load_models(warm=False)
        before = dm.state_digest()
        start = {o.id: o.position for o in dm.scene.objects}
        for i, turn in enumerate(transcript.turns):
            reply = _run_turn(dm, turn)
            problems = check_turn(turn.expect, reply)
            if turn.expect.after:
                problems.extend(check_after(turn.expect.after, dm.scene, reply.held, start))
            after = dm.state_digest()
            if turn.expect.refuses and before is not None and after != before:
                problems.append("expected a refusal with nothing moved, but the world changed")
            if turn.robot is not None and turn.robot != reply.text:
                problems.append(f"expected the reply {turn.robot!r}")
            if turn.digest is not None and after is not None and turn.digest != after:
                problems.append(f"expected world digest {turn.digest}, got {after}")
            results.append(TurnResult(i + 1, turn.line, turn.user or f"set {turn.settings}", reply.text,
                                      tuple(problems), after, reply.events))
            before = after
        final = dm.state_digest()
    finally:
        if sim is not None:
            dm.detach_sim()
        dm.close()
    return ReplayResult(str(transcript.path or "<transcript>"), tuple(results), final)


def report(result: ReplayResult, verbose: bool = False) -> str:
    """The text `robochat replay` prints for one transcript."""
    lines = [f"{'PASS' if result.ok else 'FAIL'} {result.path} ({len(result.turns)} turns)"]
    for t in result.turns:
        if t.problems or verbose:
            lines.append(f"  turn {t.index} (line {t.line}): {t.user!r}")
            lines.append(f"    got: {t.reply!r}")
            lines.extend(f"    {p}" for p in t.problems)
    lines.extend(f"  {p}" for p in result.problems)
    return "\n".join(lines)


def replay_files(files: list[str], verbose: bool = False, grounders: Mapping[str, Any] | None = None) -> int:
    """Replay each file and print a report; 0 when every turn of every file matched, else 1."""
    from world.sim import Sim

    failed, sim = 0, None
    for name in files:
        try:
            transcript = load_transcript(Path(name))
        except TranscriptError as exc:
            print(f"FAIL {exc}", flush=True)
            failed += 1
            continue
        sim = sim or Sim(transcript.scene)  # one physics client for every file: a reset is cheaper
        result = replay(transcript, grounders, sim)
        print(report(result, verbose), flush=True)
        failed += not result.ok
    if sim is not None:
        sim.close()
    print(f"{len(files) - failed} of {len(files)} transcripts replayed as expected", file=sys.stderr)
    return 1 if failed else 0


__all__ = ["NEAR_M", "MOVED_M", "TurnResult", "ReplayResult", "check_turn", "check_after", "resting_ids", "on_table", "replay", "report", "replay_files"]
