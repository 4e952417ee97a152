"""DialogManager: one utterance in, one Reply out; owns the dialog state, the sim and the transcript.

    handle(text): a TurnContext (context.py) goes through the stages
      read     reading.read: clean the input, resolve "my left" / "I'm behind you",
               parse a Command                                  -> or a refusal / "OK"
      act      handlers.dispatch: HANDLERS[command.kind], the one table for idle and
               clarifying turns (an open question takes the words as its answer unless
               they are a new command)
        find   finding.find: phrase or pronoun -> object id, through the router
        ask    asking.clarify / asking.answer: an ambiguous grounding -> a question
      reply    TurnContext.reply: the text, every event of the turn, the map, the state
      every turn is appended to the transcript file before the Reply goes back

No Textual here: the TUI (chatbot/tui/) and the console are thin skins over this class.
`handle` never raises: an internal fault comes back as a sentence and the state stays.
"""

from __future__ import annotations

import logging
import threading
import time
from collections.abc import Callable, Mapping
from dataclasses import replace
from pathlib import Path
from typing import Any

from chatbot.clarify.policies import DEFAULT_POLICY, POLICIES
from chatbot.dialog.context import TurnContext
from chatbot.dialog.events import Error, NewScene, Refused, Setting, TranscriptNotWritten
from chatbot.dialog.handlers import dispatch
from chatbot.dialog.line_bounds import cut_line
from chatbot.dialog.reading import WHERE_WORDS, read
from chatbot.dialog.reply import Reply
from chatbot.dialog.state import DialogState, belief_of
from chatbot.transcripts.format import header_text
from chatbot.transcripts.recorder import Recorder
from grounders.base import Grounder
from grounders.router import AUTO, DEFAULT_MODE, GROUNDER_NAMES, MODES, Router
from world.scene import USER_POSITIONS, Scene

log = logging.getLogger(__name__)

_SHARED: dict[str, Grounder] = {}  # grounders built once per process: loading weights is the slow part
_SHARED_LOCK = threading.Lock()


def shared_grounder(name: str) -> Grounder:
    """The process-wide instance of grounder `name` (built on first use, thread-safe)."""
    with _SHARED_LOCK:
        if name not in _SHARED:
            from grounders import GROUNDERS

            _SHARED[name] = GROUNDERS[name]()
        return _SHARED[name]


def _check(name: str, value: str, allowed: tuple[str, ...]) -> None:
    if value not in allowed:
        raise ValueError(f"unknown {name} {value!r}; choose one of {', '.join(allowed)}")


class DialogManager:
    """The conversation with the robot (see the module docstring).

    Args:
        scene: the table to start on.
        grounder: one of grounders.router.MODES: "auto" (route per utterance) or a grounder's name (forced).
        policy: clarification policy, one of chatbot.clarify.policies.POLICIES.
        user: where the user stands (front, behind, left, right); None keeps the scene's.
        transcript: where to autosave; None for a timestamped file under $ROBOCHAT_HOME,
            False for no autosave (the turns then go to a private temporary file, so that
            save_transcript still works and memory stays flat).
        grounders: name -> Grounder (or factory) to use instead of the process-wide ones.
        sim_config: a world.sim.SimConfig; None for the defaults.

    Raises:
        ValueError: an unknown grounder, policy or user position.
        FileExistsError: `transcript` names a file that already exists.
    """

    def __init__(self, scene: Scene, *, grounder: str = DEFAULT_MODE, policy: str = DEFAULT_POLICY, user: str | None = None,
                 transcript: str | Path | None | bool = None, grounders: Mapping[str, Any] | None = None,
                 sim_config: Any = None, target_success: float | None = None):
        _check("grounder", grounder, MODES)
        _check("policy", policy, POLICIES)
        if user is not None:
            _check("user position", user, USER_POSITIONS)
            scene = scene.with_user(user)
        self._initial = scene
        self._scene_cache = scene
        self._user = scene.user
        self._policy = policy
        self._target = parse_target(target_success) if target_success is not None else None
        sources = dict(grounders) if grounders is not None else {n: (lambda n=n: shared_grounder(n)) for n in GROUNDER_NAMES}
        self._router = Router(grounder, sources)
        self._sim: Any = None
        self._sim_config = sim_config
        self._lock = threading.RLock()
        self._st = DialogState()
        self._turn: TurnContext | None = None  # the turn in progress (its events go into a fault's reply)
        self._ready = False
        self._recorder = Recorder(transcript, self._header())

    # ----- public API --------------------------------------------------------------------------------

    @property
    def models_ready(self) -> bool:
        return self._ready

    @property
    def transcript_path(self) -> Path | None:
        return self._recorder.path

    @property
    def scene(self) -> Scene:
        """The table as it is now (from the sim once it runs), seen from where the user stands."""
        if self._sim is not None:
            self._scene_cache = self._sim.scene()
        if self._scene_cache.user != self._user:
            self._scene_cache = self._scene_cache.with_user(self._user)
        return self._scene_cache

    @property
    def state(self) -> dict[str, Any]:
        return self._snapshot(self._user)

    @property
    def policy(self) -> str:
        return self._policy

    def state_digest(self) -> str | None:
        """The world's state digest now (world.sim.Sim.state_digest); None while no sim runs."""
        return self._sim.state_digest() if self._sim is not None else None

    def load_models(self, progress: Callable[[str], None] | None = None, warm: bool = True) -> None:
        """Load the grounders this conversation may use and start the simulator (slow, idempotent).

        `warm` also runs one throwaway grounding per grounder (handle() loads lazily without it)."""
        say = progress or (lambda _msg: None)
        with self._lock:
            if self._ready:
                return
            for name in self._router.needed():
                say(f"loading the {name} grounder")
                if self._router.get(name) is None:
                    say(self._router.unavailable.get(name, f"{name} grounder unavailable"))
            if self._sim is None:
                say("starting the simulator")
                self._start_sim(self._initial)
            if warm:
                self._warm_up(say)
            self._ready = True
            say("ready")

    def _warm_up(self, say: Callable[[str], None]) -> None:
        """One throwaway grounding per loaded grounder: the first pays for torch's first call
        and the first render of the table, so the user's first instruction does not."""
        for name in self._router.available():
            say(f"warming up the {name} grounder")
            try:
                self._router.get(name).ground("the object", self.scene)
            except Exception as exc:  # noqa: BLE001 - a failed warm-up only costs speed later
                log.warning("warm-up of %s failed: %s", name, exc)

    def attach_sim(self, sim: Any) -> None:
        """Use an existing `world.sim.Sim`, reset onto this conversation's scene (replays share one)."""
        with self._lock:
            if self._sim is not None and self._sim is not sim:
                self._sim.close()
            sim.reset(self._initial)
            self._sim = sim
            self._scene_cache = sim.scene()
            self._st.start_positions = {o.id: o.position for o in self._scene_cache.objects}

    def detach_sim(self) -> Any:
        """Hand the sim back (the caller closes it); this conversation then has none until the next turn."""
        with self._lock:
            sim, self._sim, self._ready = self._sim, None, False
            return sim

    def handle(self, text: str) -> Reply:
        """Answer one utterance. Never raises; the turn is in the transcript before this returns."""
        if isinstance(text, str):
            text = cut_line(text)  # what is answered is what is recorded: a replay gives the same reply
        with self._lock:
            self._turn = None
            try:
                self.load_models(warm=False)
                reply = self._handle(text)
            except Exception as exc:  # noqa: BLE001 - the promise is: no traceback reaches the user
                log.exception("dialog fault on %r", text)
                ctx = self._turn or self._context()
                ctx.changed()
                self._user = ctx.user
                reply = ctx.reply(f"Something went wrong inside me ({type(exc).__name__}: {exc}). The "
                                    "conversation and its transcript are intact; try again, or say 'reset'.",
                                    Error(type(exc).__name__))
            return self._record({"user": text if isinstance(text, str) else repr(text)}, reply)

    def set_policy(self, name: str) -> Reply:
        with self._lock:
            if name not in POLICIES:
                return self._context().reply(f"There's no policy {name!r}; choose one of {', '.join(POLICIES)}.",
                                   Refused("unknown policy"))
            self._policy = name
            return self._setting("policy", name, f"Clarification policy is now {name}.")

    def set_target(self, value: str | float | None) -> Reply:
        """The success target P ('0.95'), or 'off': clarification acts only when its belief reaches P."""
        with self._lock:
            try:
                target = parse_target(value)
            except ValueError as exc:
                return self._context().reply(str(exc), Refused("bad target"))
            self._target = target
            if target is None:
                return self._setting("target", "off", "No success target: the policy decides when to act.")
            return self._setting("target", f"{target:g}", f"Success target is now {target:g}: I'll act only when "
                                 f"I'm at least {target:.0%} sure, and ask otherwise.")

    def set_grounder(self, name: str) -> Reply:
        with self._lock:
            if name not in MODES:
                return self._context().reply(f"There's no grounder {name!r}; choose one of {', '.join(MODES)}.",
                                   Refused("unknown grounder"))
            self._router.mode = name
            self._ready = False  # a newly allowed grounder loads on the next turn
            what = "chosen per instruction" if name == AUTO else f"{name} for every instruction"
            return self._setting("grounder", name, f"Grounder is now {what}.")

    def set_user(self, position: str) -> Reply:
        with self._lock:
            if position not in USER_POSITIONS:
                return self._context().reply(f"There's no position {position!r}; choose one of {', '.join(USER_POSITIONS)}.",
                                   Refused("unknown position"))
            self._move_user(position)
            return self._setting("user", position, f"OK: you're standing {WHERE_WORDS[position]}.")

    def new_scene(self, scene: Scene) -> Reply:
        """Start over on another table; the transcript continues in a new file (one scene per file)."""
        with self._lock:
            try:
                if self._sim is None:
                    self._start_sim(scene)
                else:
                    self._sim.reset(scene)
            except Exception as exc:  # noqa: BLE001 - a scene the physics refuses is a reply, not a crash
                log.exception("new scene refused")
                if self._sim is not None:
                    self._sim.reset(self._initial)  # back to the table we had
                return self._context().reply(f"I couldn't set up that table ({type(exc).__name__}: {exc}); the old one "
                                   "is still here.", Error(type(exc).__name__))
            self._initial = scene
            self._user = scene.user
            self._st.forget_scene()
            self._st.start_positions = {o.id: o.position for o in self.scene.objects}
            self._recorder.rotate(self._header())
            return self._context().reply(f"New table with {len(scene.objects)} objects. What should I do?",
                               NewScene(len(scene.objects)))

    def reset(self) -> Reply:
        return self.handle("reset")

    def undo(self) -> Reply:
        return self.handle("undo")

    def save_transcript(self, path: str | Path, overwrite: bool = False) -> Path:
        """Write the transcript so far to exactly `path`.

        Raises:
            FileExistsError: `path` exists and `overwrite` is False (the message names it).
        """
        path = Path(path).expanduser()
        with self._lock:
            if path.is_dir():
                raise IsADirectoryError(f"{path} is a directory; name a file such as {path / 'dialog.yaml'}")
            try:  # from memory, the whole conversation, opened without following links
                return self._recorder.save(path, overwrite=overwrite)
            except FileExistsError:
                raise FileExistsError(f"{path} already exists; nothing written. Choose another name, or "
                                      "ask to overwrite it explicitly.") from None

    def close(self) -> None:
        with self._lock:
            self._recorder.close()
            if self._sim is not None and hasattr(self._sim, "close"):
                self._sim.close()
                self._sim = None
            self._ready = False

    # ----- turn machinery ----------------------------------------------------------------------------

    def _handle(self, text: str) -> Reply:
        ctx = self._turn = self._context()
        got = read(ctx, text)
        if isinstance(got, Reply):
            reply = got
        else:
            reply = dispatch(ctx, got.command, got.text, got.prefix)
        self._user = ctx.user
        return reply

    def _context(self) -> TurnContext:
        """A fresh context for one turn (or for the reply to a setting)."""
        return TurnContext(sim=self._sim, base=self._scene_cache, user=self._user, st=self._st, router=self._router,
                           policy=self._policy, status=lambda ctx: self._snapshot(ctx.user),
                           target_success=self._target)

    def _start_sim(self, scene: Scene) -> None:
        from world.sim import Sim, SimConfig

        self._sim = Sim(scene, self._sim_config if self._sim_config is not None else SimConfig())
        self._scene_cache = self._sim.scene()
        self._st.start_positions = {o.id: o.position for o in self._scene_cache.objects}

    def _move_user(self, position: str) -> None:
        """The person walked round the table: the same objects, another viewpoint."""
        self._user = position

    def _held(self) -> int | None:
        return getattr(self._sim, "held", None) if self._sim is not None else None

    def _snapshot(self, user: str) -> dict[str, Any]:
        st = self._st
        belief = belief_of(st.session) if st.session is not None else {}
        return {"mode": st.mode, "grounder": st.grounder or self._router.mode, "grounder_setting": self._router.mode,
                "route_reason": st.route_reason, "policy": self._policy, "user": user,
                "scene": self._initial.name or f"{len(self._initial.objects)} objects", "held": self._held(),
                "belief": belief, "question": st.question, "turn": st.turn, "models_ready": self._ready,
                "unavailable": dict(self._router.unavailable),
                "transcript": str(self._recorder.path) if self._recorder.path else None}

    # ----- transcript --------------------------------------------------------------------------------

    def _header(self) -> str:
        """The transcript's top as things stand now (taken when a transcript file starts)."""
        return header_text(self._initial.with_user(self._user), self._router.mode, self._policy, None,
                           time.strftime("%Y-%m-%dT%H:%M:%S%z"))

    def _setting(self, key: str, value: str, text: str) -> Reply:
        reply = self._context().reply(text, Setting(key, value))
        return self._record({"set": {key: value}}, reply)

    def _record(self, turn: dict[str, Any], reply: Reply) -> Reply:
        """Record the turn; the reply shown, with a sentence added when the autosave failed (the
        recorded reply never has it: a replay of the file would not fail to write)."""
        self._st.turn += 1
        digest = self._sim.state_digest() if self._sim is not None else None
        problem = self._recorder.record(turn, reply, digest)
        if problem is None:
            return reply
        return replace(reply, text=f"{reply.text}\n{problem}",
                       events=reply.events + (TranscriptNotWritten(problem),),
                       state={**reply.state, "transcript_error": problem})


def parse_target(value: str | float | None) -> float | None:
    """'0.95' -> 0.95; 'off' / None -> None. Raises ValueError naming the value unless 0 < P < 1."""
    if value is None or (isinstance(value, str) and value.strip().lower() in ("off", "none", "")):
        return None
    try:
        target = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"a success target is a probability like 0.95 (or 'off'), got {value!r}") from None
    if not 0.0 < target < 1.0:
        raise ValueError(f"a success target must lie between 0 and 1 (e.g. 0.95), got {value!r}")
    return target


__all__ = ["DialogManager", "parse_target", "shared_grounder"]
