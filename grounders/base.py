"""The grounder contract: `Grounding` (what a grounder returns) and the `Grounder` protocol.

A grounder maps an utterance and the robot's view of a scene to which object(s) it
means. It knows nothing of dialog or screens; `chatbot` decides what to do with it.

Errors:
    GrounderError         a grounder that cannot run at all (missing weights, ...);
    |                     the message says what to do next. Bad *input* never raises:
    |                     it comes back as a Grounding with `reason` set.
    +-- GroundingFailed   a grounder that broke on one utterance (a bug, not "nothing
                          found"): logged with its traceback by the grounder, then raised
                          with the grounder's name and the text. Callers catch it.
"""

from __future__ import annotations

import json
import logging
from dataclasses import dataclass, field
from typing import Any, Protocol, runtime_checkable

from world.scene import Scene, SceneObject

ACTIONS = ("pick", "place", "point", None)
# The grounder names, the keys of grounders.GROUNDERS. Defined here, not in the package
# __init__, so that a grounder module can name itself without importing its own registry.
ADCG = "adcg"
NEURAL = "neural"


class GrounderError(RuntimeError):
    """A grounder that cannot run (e.g. missing weights); the message names the fix."""


class GroundingFailed(GrounderError):
    """A grounder raised while grounding `text`: a fault in the grounder, never an answer.

    Attributes:
        grounder: the grounder's name ("adcg", "neural").
        text: the utterance it was grounding (at most 200 characters).
        cause: what went wrong, in one line ("KeyError: 'x'").
    """

    def __init__(self, grounder: str, text: str, cause: BaseException) -> None:
        self.grounder, self.text = grounder, str(text)[:200]
        self.cause = " ".join(f"{type(cause).__name__}: {cause}".split())
        super().__init__(f"the {grounder} grounder failed on {self.text!r} ({type(cause).__name__}: {cause}); "
                         "this is a bug in the grounder, logged with its traceback")


def failed(grounder: str, text: object, cause: BaseException) -> GroundingFailed:
    """Log `cause` with its traceback (logger `grounders.<grounder>`) and return the error to raise."""
    logging.getLogger(f"grounders.{grounder}").error("grounding %r failed", str(text)[:200], exc_info=cause)
    return GroundingFailed(grounder, str(text), cause)


@dataclass(frozen=True)
class PhraseGrounding:
    """One phrase of the parse with what it grounded to (for --explain and tests)."""

    label: str  # phrase category, e.g. NP, PP
    text: str  # the words it spans
    span: tuple[int, int]  # token span, end exclusive
    grounding: str  # human-readable grounding, e.g. "object 3", "row(4,5,6)", "region:left"
    probability: float
    children: tuple[PhraseGrounding, ...] = ()

    def to_dict(self) -> dict[str, Any]:
        return {"label": self.label, "text": self.text, "span": list(self.span), "grounding": self.grounding,
                "probability": round(self.probability, 4), "children": [c.to_dict() for c in self.children]}


ASKS_DESTINATION = "destination"  # Grounding.asks: the object is clear, the place to put it is not
ASKS_REFERENT = "referent"  # Grounding.asks: which object is meant


@dataclass(frozen=True)
class Grounding:
    """What a grounder made of one utterance.

    `probabilities` is a distribution over object ids for the referent (sums to <= 1);
    `referents` the chosen id(s): one for "the red cup", several for a plural ("the two
    blocks on the left"), empty when nothing fits (then `reason` says why). `ambiguous`
    means the dialog should ask; `asks` says about what: "destination" where the moved object is clear
    and only the place is not ("which one is 'the red', to put it on?"), "referent" otherwise, None when
    nothing is asked. `destination` is None, {"object": id} or {"position": [x, y, z]} for a place, with
    `relation` ("on", "next to", "left of", ...).
    """

    text: str
    grounder: str
    referents: tuple[int, ...] = ()
    probabilities: dict[int, float] = field(default_factory=dict)
    action: str | None = None
    destination: dict[str, Any] | None = None
    relation: str | None = None
    ambiguous: bool = False
    reason: str | None = None
    confidence: float = 0.0  # calibrated probability that `referents` is right, for routing
    seconds: float = 0.0
    phrases: PhraseGrounding | None = None
    notes: tuple[str, ...] = ()  # e.g. "parser fell back to a flat noun phrase"
    asks: str | None = None  # ASKS_DESTINATION or ASKS_REFERENT when `ambiguous`

    def to_dict(self) -> dict[str, Any]:
        """The public `robochat ground --json` object (see DESIGN.md)."""
        out: dict[str, Any] = {
            "text": self.text, "grounder": self.grounder, "action": self.action,
            "referents": list(self.referents),
            "probabilities": {str(k): round(v, 4) for k, v in sorted(self.probabilities.items(), key=lambda kv: -kv[1])},
            "destination": self.destination, "ambiguous": self.ambiguous, "seconds": round(self.seconds, 4),
        }
        if self.relation is not None:
            out["relation"] = self.relation
        if self.reason is not None:
            out["reason"] = self.reason
        if self.ambiguous and self.asks is not None:
            out["asks"] = self.asks
        if self.notes:
            out["notes"] = list(self.notes)
        return out

    def to_json(self) -> str:
        return json.dumps(self.to_dict())

    def ranked(self) -> list[tuple[int, float]]:
        """(id, probability) best first."""
        return sorted(self.probabilities.items(), key=lambda kv: (-kv[1], kv[0]))


@runtime_checkable
class Grounder(Protocol):
    """`ground(text, scene) -> Grounding`; `describe` and `describe_relation` for questions;
    `vocabulary()` for the words it reads.

    `scene.user` says where the person stands; directions without "your"/"my" are theirs.
    `ground` raises GroundingFailed (logged) when the grounder itself breaks; bad input is a
    Grounding with `reason`.
    """

    name: str

    def ground(self, text: str, scene: Scene) -> Grounding: ...

    def vocabulary(self) -> frozenset[str]:
        """The lower-case words this grounder reads as known (no markers such as '<unk>')."""
        ...

    def describe(self, obj: SceneObject, scene: Scene) -> str: ...

    def describe_relation(self, obj: SceneObject, other: SceneObject | None, scene: Scene) -> str: ...


__all__ = ["ACTIONS", "ADCG", "NEURAL", "ASKS_DESTINATION", "ASKS_REFERENT", "GrounderError", "GroundingFailed", "failed", "PhraseGrounding", "Grounding", "Grounder"]
