"""The chat screen: routes typed lines into `chatbot.commands.Session` (and so into the
DialogManager) in thread workers and shows what comes back; it decides nothing itself.

Startup paints first, then a worker builds the scene, the DialogManager and its models
(torch, weights, the pybullet arm) behind a progress bar. Every turn runs in a thread worker,
one at a time; lines typed meanwhile wait in `pending` (at most `MAX_PENDING`, beyond which
they are refused with a message, never dropped silently). `/help` and `/quit` run at once.
"""

from __future__ import annotations

import time
from collections import deque
from dataclasses import replace
from typing import Any

from textual import on, work
from textual.app import ComposeResult
from textual.containers import Horizontal, VerticalScroll
from textual.screen import Screen
from textual.widgets import Footer, Input, ProgressBar

from chatbot.app.commands import INSTANT, Outcome, Session, command_name, printable
from chatbot.app.startup import StartConfig, build_scene, build_session, scene_map
from chatbot.dialog.line_bounds import cut_line
from chatbot.tui.messages import ModelsProgress, Note, SceneShown, SessionReady, StartupFailed, TurnDone
from chatbot.tui.widgets import (
    BeliefPanel,
    ConversationLog,
    HistoryInput,
    ScenePanel,
    StatusLine,
    held_ids,
    last_target,
)

LOADING_NOTE = "Loading the grounders and the simulated arm... type away: your lines wait until it is ready."


class ChatScreen(Screen):
    """Conversation log and input on the left, the map and the belief on the right."""

    CSS_PATH = "chat.tcss"
    MAX_PENDING = 20

    def __init__(self, config: StartConfig, scene: Any = None, factory: Any = None) -> None:
        super().__init__()
        self.config = config
        self.factory = factory
        self.start_scene = scene
        self.session: Session | None = None
        self.busy = False
        self.failed = False
        self.pending: deque[str] = deque()
        self.labels: dict[int, str] = {}

    def compose(self) -> ComposeResult:
        with Horizontal(id="main"):
            yield ConversationLog(id="log")
            with VerticalScroll(id="side"):
                yield BeliefPanel(id="belief")
                yield ScenePanel(id="scene")
        yield ProgressBar(id="loading", total=None, show_eta=False)
        yield StatusLine(id="status")
        yield HistoryInput(id="prompt", placeholder="Say what to do, e.g. 'pick up the red block' (/help lists commands)")
        yield Footer()

    def on_mount(self) -> None:
        self.query_one(ConversationLog).border_title = "conversation"
        self.query_one(ScenePanel).border_title = "table (as you see it)"
        self.query_one(BeliefPanel).border_title = "which one do you mean? (belief)"
        self.query_one(ConversationLog).say("note", LOADING_NOTE)
        self.query_one(StatusLine).show(activity="loading models")
        self.query_one(ScenePanel).show("(building the scene...)")
        self.query_one(HistoryInput).focus()
        self.call_after_refresh(self._painted)

    def _painted(self) -> None:
        # The slow imports (torch, pybullet) start only now: a worker thread importing them would
        # hold the GIL and push the first paint back.
        self.app.report("paint")
        self._start()

    def on_unmount(self) -> None:
        self.app.close_dialog()  # the transcript file, the simulator, and the dialog's process if it has one

    @property
    def idle(self) -> bool:
        """Nothing running and nothing waiting (tests and the bench wait for this)."""
        return (self.session is not None or self.failed) and not self.busy and not self.pending

    # -- startup -------------------------------------------------------------------------------

    @work(thread=True, group="startup", exit_on_error=False)
    def _start(self) -> None:
        try:
            scene = self.start_scene or build_scene(self.config)
            self.post_message(SceneShown(scene_map(scene), scene.name))
            started = time.perf_counter()
            session = self._build(scene)
        except Exception as exc:  # noqa: BLE001 - shown in the log; the app stays up for /help and /quit
            self.post_message(StartupFailed(f"Could not start the dialog ({type(exc).__name__}: {exc}). "
                                            "Check the message, then restart robochat (/quit leaves)."))
            return
        self.post_message(SessionReady(session, time.perf_counter() - started))

    def _build(self, scene: Any) -> Session:
        """The session on `scene`; when the dialog's own process cannot start (no process support,
        a sandbox), the same dialog in a thread of this process, with a note saying so."""
        from chatbot.app.dialog_process import DialogProcess, DialogProcessError

        try:
            return build_session(self.config, scene, progress=self._progress, factory=self.factory)
        except (DialogProcessError, OSError) as exc:
            if self.factory is not DialogProcess or isinstance(exc, FileExistsError):
                raise
            self.post_message(Note(f"The dialog's own process did not start ({exc}); running it in this one, "
                                   "so the screen may pause while the robot renders its view."))
            return build_session(self.config, scene, progress=self._progress)

    def _progress(self, fraction: float | None, text: str) -> None:
        self.post_message(ModelsProgress(fraction, text))

    def on_note(self, message: Note) -> None:
        self.query_one(ConversationLog).say("note", message.text)

    def on_scene_shown(self, message: SceneShown) -> None:
        self.query_one(ScenePanel).show(message.map_text)

    def on_models_progress(self, message: ModelsProgress) -> None:
        bar = self.query_one(ProgressBar)
        if message.fraction is None:
            bar.update(total=None)  # the dialog says what it loads, not how far along: a pulsing bar
            done = ""
        else:
            bar.update(total=1.0, progress=message.fraction)
            done = f" {message.fraction:.0%}"
        self.query_one(StatusLine).show(activity=f"loading models{done}: {message.text}")

    def on_session_ready(self, message: SessionReady) -> None:
        self.session = message.session
        self.labels = _labels(self.session)
        self.query_one(ProgressBar).display = False
        self.query_one(StatusLine).show(self.session.dialog.state, "ready")
        self.query_one(ConversationLog).say("note", f"Ready (models loaded in {message.seconds:.1f} s). "
                                                    "Say what to do, or /help.")
        self.app.report("ready")
        self._next()

    def on_startup_failed(self, message: StartupFailed) -> None:
        self.failed = True
        self.query_one(ProgressBar).display = False
        self.query_one(StatusLine).show(activity="failed")
        self.query_one(ConversationLog).say("error", message.error)
        self.app.report("failed")

    # -- turns ---------------------------------------------------------------------------------

    @on(Input.Submitted, "#prompt")
    def _submitted(self, event: Input.Submitted) -> None:
        prompt = self.query_one(HistoryInput)
        prompt.remember(event.value)
        prompt.value = ""
        self.submit(event.value)

    def submit(self, line: str) -> None:
        """Take one line as if typed: run it now, queue it, or refuse it with a reason."""
        line = cut_line(line)  # bounded as the console bounds it: what the dialog answers is what it records
        log = self.query_one(ConversationLog)
        log.say("user", line)
        if not line.strip() or command_name(line) in INSTANT:
            # Without the dialog: it may be busy in a worker (and in another process), and these
            # lines must answer at once.
            outcome = Session(None).run(line)
            where = self.query_one(StatusLine).state.get("transcript")
            if outcome.quit and where:
                outcome = replace(outcome, text=f"{outcome.text} The transcript is in {where}.")
            self._show(outcome)
            return
        if self.failed:
            log.say("error", "The dialog did not start, so I cannot do that; see the message above.")
        elif self.session is None or self.busy:
            if len(self.pending) >= self.MAX_PENDING:
                log.say("note", f"{len(self.pending)} lines are already waiting, so I did not take "
                                f"{printable(line, 60)!r}; press up to get it back once I catch up.")
                return
            self.pending.append(line)
            log.say("note", "Queued until the models are ready." if self.session is None
                    else "Queued: I will do this as soon as the current turn finishes.")
        else:
            self._begin(line)

    def _begin(self, line: str) -> None:
        self.busy = True
        self.query_one(StatusLine).show(activity=f"working on {printable(line, 40)!r}")
        self._turn(line)

    @work(thread=True, group="dialog", exit_on_error=False)
    def _turn(self, line: str) -> None:
        assert self.session is not None
        outcome = self.session.run(line)  # never raises
        self.post_message(TurnDone(line, outcome, _labels(self.session)))

    def on_turn_done(self, message: TurnDone) -> None:
        self.busy = False
        self.labels = message.labels
        self._show(message.outcome)
        self.query_one(StatusLine).show(activity="ready")
        self.app.report("turn")
        self._next()

    def _next(self) -> None:
        if self.pending and not self.busy and self.session is not None:
            self._begin(self.pending.popleft())

    def _show(self, outcome: Outcome) -> None:
        log = self.query_one(ConversationLog)
        for turn in outcome.turns:
            log.say("user", turn.user)
            log.say("robot", turn.reply.text)
            if not turn.ok:
                log.say("error", turn.problem)
        log.say("robot" if outcome.ok else "error", outcome.text)
        reply = outcome.reply or (outcome.turns[-1].reply if outcome.turns else None)
        if reply is not None:
            state = reply.state or {}
            target = last_target(reply)
            if reply.scene_ascii:
                self.query_one(ScenePanel).show(reply.scene_ascii, target, held_ids(state), self.labels)
            self.query_one(BeliefPanel).show(state.get("belief") or {}, self.labels,
                                             clarifying=state.get("mode") == "clarifying", asking=target)
            self.query_one(StatusLine).show(state)
        if outcome.quit:
            self.app.exit(0)


def _labels(session: Session) -> dict[int, str]:
    """id -> 'small red block' for the panels (read in the worker, where the dialog is quiet)."""
    try:
        return {o.id: o.describe() for o in session.dialog.scene.objects}
    except Exception:  # noqa: BLE001 - labels are decoration; the panels show bare ids without them
        return {}


__all__ = ["ChatScreen"]
