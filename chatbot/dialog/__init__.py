"""The conversation itself: one utterance in, one Reply out, in stages over a per-turn context.

    manager.py          DialogManager: the public API (handle, settings, sim, transcript)
    intent.py           words -> Command (pick / place / point / undo / reset / look / ...)
    perspective.py      "my left", "I'm behind you" -> the grounder's frame and the user's place
    finding.py          a phrase or pronoun -> an object id (grounding through chatbot/router.py)
    asking.py           an ambiguous grounding -> a chatbot.clarify session, and its answers
    handlers.py         what each kind of command does once its objects are found
    actions.py          picking, placing and pointing on the sim, said in words
    placement.py        where on the table an object may go ("next to", "between", "the left")
    scene_questions.py  "how many mugs?", "is there a red block?": answered, nothing moves
    reply.py            Reply, the record the TUI and console receive
    state.py            what the dialog remembers between turns
"""

from chatbot.dialog.manager import DialogManager, shared_grounder
from chatbot.dialog.reply import Reply

__all__ = ["DialogManager", "Reply", "shared_grounder"]
