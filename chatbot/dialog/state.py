"""The dialog's memory between turns: what is pending, what "it" and "the other one" mean.

`DialogState` is owned and mutated by `DialogManager` alone; everything that leaves the
dialog (Reply.state, the transcript) is a plain dict built from it by `snapshot`.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from chatbot.dialog.intent import Command
from world.config import SimConfig

MAX_UNDO = 30  # instructions kept for undo
UNDO_STEPS = SimConfig().history  # the sim's undo steps: only instructions whose steps all fit are kept


@dataclass
class Pending:
    """An action waiting for its object (role "target") or its landmark (role "destination").

    `target` is the object once known; `grounder` and `frame` say how the phrase was read,
    so that the destination and corrective answers are grounded the same way.
    """

    command: Command
    role: str = "target"
    target: int | None = None
    landmark: int | None = None
    grounder: str | None = None
    frame: str | None = None
    candidates: tuple[int, ...] = ()
    pair: tuple[int, ...] = ()  # "between A and B": the landmarks found so far, in the words' order
    plan: Any = None  # a chatbot.dialog.plans.PlanRun while one of a plan's phrases is asked about
    point: tuple[float, float] | None = None  # a destination only the grounder read ("two spaces left of X")
    where: str = ""  # ...in the user's words, for the reply ("two spaces left of the mug")


@dataclass
class DialogState:
    """Mutable conversation state (see the module docstring)."""

    mode: str = "idle"  # "idle" | "clarifying"
    session: Any = None  # a chatbot.clarify session while clarifying
    pending: Pending | None = None
    question: str = ""  # the last question asked, to repeat after an unclear answer
    last_referent: int | None = None  # "it", "that one"
    last_candidates: tuple[int, ...] = ()  # what "the other one" chooses from
    last_belief: dict[int, float] = field(default_factory=dict)
    last_pick_turn: int | None = None  # the turn whose pick a "no, the other one" corrects
    picked_from: dict[int, tuple[float, float, float]] = field(default_factory=dict)  # "put it back"
    groups: list[tuple[int, bool]] = field(default_factory=list)  # (sim steps, only pointing) per instruction
    undone_moves: int = 0  # the moves of the plan the last undo took back (0: not a plan)
    plan_steps: dict[int, int] = field(default_factory=dict)  # len(groups) after a plan -> its moves
    origins: dict[int, tuple[Any, int | None]] = field(default_factory=dict)  # before its last move: (xyz, support)
    last_plan_objects: tuple[int, ...] = ()  # what the last plan moved ("the rest", "that tower")
    start_positions: dict[int, Any] = field(default_factory=dict)  # where each object stood at the start
    last_move: dict[str, Any] | None = None  # the last place's destination, for "do the same with X"
    last_shown: int | None = None  # the one object the last question's answer named ("that red one" next)
    where_for: tuple[int, ...] = ()  # asked "where should I put them?": a bare destination next turn moves these
    grounder: str | None = None  # who grounded the last phrase
    route_reason: str = ""
    turn: int = 0

    def remember(self, n_actions: int, pointing: bool) -> None:
        """One instruction took `n_actions` sim steps: one 'undo' takes them all back."""
        if n_actions:
            self.groups.append((n_actions, pointing))
            if len(self.groups) > MAX_UNDO or sum(n for n, _ in self.groups) > UNDO_STEPS:
                dropped = 0
                while len(self.groups) > 1 and (len(self.groups) > MAX_UNDO or
                                                sum(n for n, _ in self.groups) > UNDO_STEPS):
                    del self.groups[0]
                    dropped += 1
                # plan_steps is keyed by len(groups) after each plan: the keys move with the dropped ones
                self.plan_steps = {k - dropped: v for k, v in self.plan_steps.items() if k - dropped > 0}

    def clear_question(self) -> None:
        self.mode, self.session, self.pending, self.question = "idle", None, None, ""

    def forget_scene(self) -> None:
        """After a reset or a new scene nothing said before refers to anything."""
        self.clear_question()
        self.last_referent, self.last_candidates, self.last_belief = None, (), {}
        self.last_pick_turn = None
        self.picked_from.clear()
        self.groups.clear()
        self.plan_steps.clear()
        self.origins.clear()
        self.last_plan_objects, self.last_move, self.where_for, self.last_shown = (), None, (), None


def belief_of(session: Any) -> dict[int, float]:
    """The clarification session's belief as {id: probability}, rounded for display."""
    belief = getattr(session, "belief", None) or {}
    if hasattr(belief, "items"):
        items = belief.items()
    else:
        items = getattr(belief, "probabilities", {}).items()
    return {int(k): round(float(v), 4) for k, v in items}


__all__ = ["MAX_UNDO", "Pending", "DialogState", "belief_of"]
