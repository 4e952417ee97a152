"""The chat screen: routes typed lines into `chatbot.commands.Session` (and so into the
DialogManager) in thread workers and shows what comes back; it decides nothing itself.

Startup paints first, then a worker builds the scene, the DialogManager and its models
(torch, weights, the pybullet arm) behind a progress bar. Every turn runs in a thread worker,
one at a time; lines typed meanwhile wait in `pending`, marked `(queued)` in the log (at most
`MAX_PENDING`, beyond which they are refused with a message, never dropped silently); each
reply goes under its own line. `/help` (the help screen) and `/quit` run at once. The layout
follows the terminal (chat.tcss): the map column takes about half the width, a short terminal
gets a one-row input, and one narrower than 80 columns a map that scrolls sideways.
"""

from __future__ import annotations

import time
from collections import deque
from dataclasses import replace
from typing import Any

from textual import on, work
from textual.app import ComposeResult
from textual.containers import Horizontal, Vertical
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
    Turn,
    held_ids,
    last_target,
)

LOADING_NOTE = "Loading the grounders and the simulated arm... type away: your lines wait until it is ready."


class ChatScreen(Screen):
    """Conversation log and input on the left, the map and the belief on the right."""

    CSS_PATH = "chat.tcss"
    MAX_PENDING = 20
    VERTICAL_BREAKPOINTS = [(0, "-short"), (32, "-tall")]  # below 32 rows the input loses its border
    HORIZONTAL_BREAKPOINTS = [(0, "-narrow"), (80, "-normal")]  # below 80 columns the map scrolls sideways

    def __init__(self, config: StartConfig, scene: Any = None, factory: Any = None) -> None:
        super().__init__()
        self.config = config
        self.factory = factory
        self.start_scene = scene
        self.session: Session | None = None
        self.busy = False
        self.failed = False
        self.pending: deque[tuple[str, Turn]] = deque()  # (line, its echo in the log)
        self.replying_to: Turn | None = None  # the echo of the line now running: replies go under it
        self.labels: dict[int, str] = {}
        self.scene: Any = None  # the dialog's scene after the last turn (the map panel redraws it)
        self.transcript: str | None = None

    def compose(self) -> ComposeResult:
        with Horizontal(id="main"):
            yield ConversationLog(id="log")
            with Vertical(id="side"):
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
        self.app.call_later(self.app.release_early_input)  # the input has focus now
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
            self.post_message(SceneShown(scene_map(scene), scene.name, scene))
            from world.load_notes import load_notes  # here, off the screen's thread: it loads pybullet

            for note in load_notes(scene):
                self.post_message(Note(f"Scene: {note}."))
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
        self.scene = message.scene
        self.query_one(ScenePanel).show(message.map_text, scene=message.scene)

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
        self.scene = _scene(self.session) or self.scene
        self.labels = _labels(self.scene)
        self.query_one(ProgressBar).display = False
        state = self.session.dialog.state
        self.transcript = state.get("transcript") or self.transcript
        self.query_one(StatusLine).show(state, "ready")
        first_waiting = self.pending[0][1] if self.pending else None  # the note goes above the lines it frees
        self.query_one(ConversationLog).say("note", f"Ready (models loaded in {message.seconds:.1f} s). "
                                                    "Say what to do, or /help.", before=first_waiting)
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
        self.submit(event.value)  # the input has already cleared itself and remembered the line

    def submit(self, line: str) -> None:
        """Take one line as if typed: run it now, queue it, or refuse it with a reason."""
        line = cut_line(line)  # bounded as the console bounds it: what the dialog answers is what it records
        log = self.query_one(ConversationLog)
        echo = log.say("user", line)
        if command_name(line) == "help":
            self.app.action_help()
            return
        if not line.strip() or command_name(line) in INSTANT:
            # Without the dialog: it may be busy in a worker (and in another process), and these
            # lines must answer at once.
            outcome = Session(None).run(line)
            if outcome.quit and self.transcript:
                outcome = replace(outcome, text=f"{outcome.text} The transcript is in {self.transcript}.")
            self._show(outcome)
            return
        if self.failed:
            log.say("error", "The dialog did not start, so I cannot do that; see the message above.")
        elif self.session is None or self.busy:
            if len(self.pending) >= self.MAX_PENDING:
                log.say("note", f"{len(self.pending)} lines are already waiting, so I did not take "
                                f"{printable(line, 60)!r}; press up to get it back once I catch up.")
                return
            self.pending.append((line, echo))
            echo.set_queued(True)
        else:
            self._begin(line, echo)

    def _begin(self, line: str, echo: Turn) -> None:
        echo.set_queued(False)
        self.replying_to = echo
        self.busy = True
        self.query_one(StatusLine).show(activity=f"working on {printable(line, 40)!r}")
        self._turn(line)

    @work(thread=True, group="dialog", exit_on_error=False)
    def _turn(self, line: str) -> None:
        assert self.session is not None
        outcome = self.session.run(line)  # never raises
        scene = _scene(self.session)
        self.post_message(TurnDone(line, outcome, _labels(scene), scene))

    def on_turn_done(self, message: TurnDone) -> None:
        self.busy = False
        self.labels = message.labels
        self.scene = message.scene if message.scene is not None else self.scene
        self._show(message.outcome, under=self.replying_to)
        self.replying_to = None
        self.query_one(StatusLine).show(activity="ready")
        self.app.report("turn")
        self._next()

    def _next(self) -> None:
        if self.pending and not self.busy and self.session is not None:
            self._begin(*self.pending.popleft())

    def _show(self, outcome: Outcome, under: Turn | None = None) -> None:
        """Show what a line did: its replies go under `under` (its echo), or at the end."""
        log = self.query_one(ConversationLog)
        last = under
        for turn in outcome.turns:
            last = log.say("user", turn.user, after=last)
            last = log.say("robot", turn.reply.text, after=last)
            if not turn.ok:
                last = log.say("error", turn.problem, after=last)
        log.say("robot" if outcome.ok else "error", outcome.text, after=last)
        reply = outcome.reply or (outcome.turns[-1].reply if outcome.turns else None)
        if reply is not None:
            state = reply.state or {}
            target = last_target(reply)
            if reply.scene_ascii:
                self.query_one(ScenePanel).show(reply.scene_ascii, target, held_ids(state), self.labels, self.scene)
            self.query_one(BeliefPanel).show(state.get("belief") or {}, self.labels,
                                             clarifying=state.get("mode") == "clarifying", asking=target)
            self.query_one(StatusLine).show(state)
            self.transcript = state.get("transcript") or self.transcript
        if outcome.quit:
            self.app.exit(0)


def _scene(session: Session) -> Any:
    """The dialog's scene now (read in the worker, where the dialog is quiet); None if it cannot say."""
    try:
        return session.dialog.scene
    except Exception:  # noqa: BLE001 - the map panel then shows the dialog's own map as it came
        return None


def _labels(scene: Any) -> dict[int, str]:
    """id -> 'small red block' for the panels."""
    try:
        return {o.id: o.describe() for o in scene.objects}
    except Exception:  # noqa: BLE001 - labels are decoration; the panels show bare ids without them
        return {}


__all__ = ["ChatScreen"]
