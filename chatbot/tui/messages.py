"""Messages the chat screen's workers post back to the UI thread (posting is thread-safe)."""

from __future__ import annotations

from typing import Any

from textual.message import Message

from chatbot.app.commands import Outcome, Session


class SceneShown(Message):
    """The starting scene exists: its map can be painted before the models are ready."""

    def __init__(self, map_text: str, name: str, scene: Any = None) -> None:
        super().__init__()
        self.map_text = map_text
        self.name = name
        self.scene = scene


class ModelsProgress(Message):
    """The dialog's models are loading: `fraction` done (0..1, None when unknown), `text` what is happening."""

    def __init__(self, fraction: float | None, text: str) -> None:
        super().__init__()
        self.fraction = fraction
        self.text = text


class Note(Message):
    """A remark for the log from a worker (e.g. a fallback it took)."""

    def __init__(self, text: str) -> None:
        super().__init__()
        self.text = text


class SessionReady(Message):
    """The DialogManager and its models are ready; queued lines may run now."""

    def __init__(self, session: Session, seconds: float) -> None:
        super().__init__()
        self.session = session
        self.seconds = seconds


class StartupFailed(Message):
    """Building the scene or the dialog failed: `error` is the sentence to show."""

    def __init__(self, error: str) -> None:
        super().__init__()
        self.error = error


class TurnDone(Message):
    """One typed line finished in a worker: what was typed and what it did."""

    def __init__(self, line: str, outcome: Outcome, labels: dict[int, Any], scene: Any = None) -> None:
        super().__init__()
        self.line = line
        self.outcome = outcome
        self.labels = labels  # id -> "red block", read in the worker while the dialog is quiet
        self.scene = scene  # the scene after the turn, for the map panel to redraw at its size
