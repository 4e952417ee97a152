"""The conversation itself: one utterance in, one Reply out, in stages over a per-turn context.

    manager.py          DialogManager: the public API (handle, settings, sim, transcript)
    context.py          TurnContext: what one turn reads and writes; the scene snapshot; reply()
    reading.py          read stage: clean, resolve "my left" / "I'm behind you", parse a Command
    intent.py           words -> Command (pick / place / point / undo / reset / look / ...)
    perspective.py      "my left", "I'm behind you" -> the grounder's frame and the user's place
    handlers.py         act stage: HANDLERS, the one {kind: handler} table; proceed()
    finding.py          find stage: a phrase or pronoun -> an object id (through chatbot/router.py)
    asking.py           ask stage: an ambiguous grounding -> a chatbot.clarify session, and its answers
    actions.py          picking, placing and pointing on the sim, said in words
    placement.py        where on the table an object may go ("next to", "between", "the left")
    scene_questions.py  "what do you see", "how many mugs?": answered, nothing moves
    events.py           one frozen dataclass per event type (Reply.events)
    reply.py            Reply, the record the TUI and console receive
    state.py            what the dialog remembers between turns
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Any

# Loaded on first use (PEP 562), so that `from chatbot.dialog.reply import Reply` or the events
# do not start the whole dialog (grounders, clarification, nltk).
_HOMES = {"DialogManager": "manager", "shared_grounder": "manager", "Reply": "reply", "TurnContext": "context"}
__all__ = ["DialogManager", "shared_grounder", "Reply", "TurnContext"]

if TYPE_CHECKING:
    from chatbot.dialog.context import TurnContext
    from chatbot.dialog.manager import DialogManager, shared_grounder
    from chatbot.dialog.reply import Reply


def __getattr__(name: str) -> Any:
    if name not in _HOMES:
        raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
    return getattr(importlib.import_module(f"{__name__}.{_HOMES[name]}"), name)
