"""What happened in a turn: one frozen dataclass per kind of event, carried by `Reply.events`.

Consumers (replay, the recorder, the scene panel, the benchmarks) match on the classes;
`to_dict()` gives the plain form the transcripts and JSON lines have always shown,
{"type": "picked", "object": 3}, with the keys in the same order. An event's `TYPE` is
that "type" string; these classes are its only home.
"""

from __future__ import annotations

from dataclasses import dataclass, fields
from typing import Any, ClassVar


@dataclass(frozen=True)
class Event:
    """The base of every event. `OPTIONAL` names fields left out of `to_dict()` when None."""

    TYPE: ClassVar[str] = ""
    OPTIONAL: ClassVar[frozenset[str]] = frozenset()

    def to_dict(self) -> dict[str, Any]:
        out: dict[str, Any] = {"type": self.TYPE}
        for f in fields(self):
            value = getattr(self, f.name)
            if value is None and f.name in self.OPTIONAL:
                continue
            out[f.name] = list(value) if isinstance(value, tuple) else value
        return out


@dataclass(frozen=True)
class Refused(Event):
    """Nothing was done, and `reason` says why ("hand full", "nothing fits", "bad input", ...)."""

    TYPE: ClassVar[str] = "refused"
    reason: str


@dataclass(frozen=True)
class Failed(Event):
    """The sim tried `action` and failed for `reason` (world.outcome's strings); `object` None for an undo."""

    TYPE: ClassVar[str] = "failed"
    OPTIONAL: ClassVar[frozenset[str]] = frozenset({"object"})
    action: str
    object: int | None
    reason: str


@dataclass(frozen=True)
class Error(Event):
    """An internal fault, answered with a sentence; `error` is the exception's class name."""

    TYPE: ClassVar[str] = "error"
    error: str


@dataclass(frozen=True)
class NewScene(Event):
    TYPE: ClassVar[str] = "new_scene"
    objects: int


@dataclass(frozen=True)
class Setting(Event):
    """A setting changed outside the words (/policy, /grounder, /user): {"type": "setting", key: value}."""

    TYPE: ClassVar[str] = "setting"
    key: str
    value: str

    def to_dict(self) -> dict[str, Any]:
        return {"type": self.TYPE, self.key: self.value}


@dataclass(frozen=True)
class Picked(Event):
    TYPE: ClassVar[str] = "picked"
    object: int


@dataclass(frozen=True)
class Placed(Event):
    """`object` put down at `position` (x, y, z; None when the sim gave none), on `onto` when stacked."""

    TYPE: ClassVar[str] = "placed"
    OPTIONAL: ClassVar[frozenset[str]] = frozenset({"onto"})
    object: int
    onto: int | None
    position: tuple[float, ...] | None


@dataclass(frozen=True)
class Pointed(Event):
    TYPE: ClassVar[str] = "pointed"
    object: int


@dataclass(frozen=True)
class Undone(Event):
    """`actions` sim steps were taken back."""

    TYPE: ClassVar[str] = "undone"
    actions: int


@dataclass(frozen=True)
class Reset(Event):
    TYPE: ClassVar[str] = "reset"


@dataclass(frozen=True)
class Grounded(Event):
    """A phrase for `role` ("target" or "destination") was grounded by `grounder`, chosen for `reason`."""

    TYPE: ClassVar[str] = "grounded"
    role: str
    grounder: str
    reason: str
    referents: tuple[int, ...]
    ambiguous: bool


@dataclass(frozen=True)
class UserMoved(Event):
    TYPE: ClassVar[str] = "user_moved"
    user: str


@dataclass(frozen=True)
class Asked(Event):
    """A clarifying question about `object`; `kind` is the question's kind (the policy's word)."""

    TYPE: ClassVar[str] = "asked"
    object: int | None
    kind: str
    question: str


@dataclass(frozen=True)
class Cancelled(Event):
    TYPE: ClassVar[str] = "cancelled"


@dataclass(frozen=True)
class UnclearAnswer(Event):
    TYPE: ClassVar[str] = "unclear_answer"


@dataclass(frozen=True)
class TranscriptNotWritten(Event):
    """The autosave could not take this turn (disk full, a size limit, a link swapped in); `error`
    is the sentence shown. Only on the reply shown, never recorded: a replay writes no file."""

    TYPE: ClassVar[str] = "transcript_error"
    error: str


EVENT_TYPES: dict[str, type[Event]] = {cls.TYPE: cls for cls in (
    Refused, Failed, Error, NewScene, Setting, Picked, Placed, Pointed, Undone, Reset, Grounded, UserMoved, Asked,
    Cancelled, UnclearAnswer, TranscriptNotWritten)}


def about(event: Event) -> int | None:
    """The object an event is about (picked, placed, pointed at, asked about), else None."""
    obj = getattr(event, "object", None)
    return obj if isinstance(obj, int) and not isinstance(obj, bool) else None


__all__ = ["EVENT_TYPES", "Event", "Refused", "Failed", "Error", "NewScene", "Setting", "Picked", "Placed", "Pointed",
           "Undone", "Reset", "Grounded", "UserMoved", "Asked", "Cancelled", "UnclearAnswer",
           "TranscriptNotWritten", "about"]
