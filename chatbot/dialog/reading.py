"""The read stage: the typed line -> a Command, with the speaker's viewpoint taken out of the words.

`read` cleans the input (control characters, length), corrects typos in command words and drops
hesitations (chatbot/dialog/wording.py), resolves perspective ("my left",
"I'm standing behind you": chatbot/dialog/perspective.py), moves the user when the words
say they moved, and parses what is left (chatbot/dialog/intent.py). A line that says only
where the user stands, or that cannot be read, is answered here.
"""

from __future__ import annotations

from dataclasses import dataclass

from chatbot.dialog.context import TurnContext
from chatbot.dialog.events import Refused, UserMoved
from chatbot.dialog.finding import known_words
from chatbot.dialog.intent import Command, clean_input, parse_command
from chatbot.dialog.perspective import resolve
from chatbot.dialog.remarks import exclamation_lead, question_part
from chatbot.dialog.reply import Reply
from chatbot.dialog.wording import tidy

WHERE_WORDS = {"front": "in front of me, across the table", "behind": "behind me, sharing my view",
               "left": "at my left side", "right": "at my right side"}


@dataclass(frozen=True)
class Reading:
    """What the line asks (`command`), its words without the viewpoint phrases (`text`), and what
    the reply starts with (`prefix`: "OK: you're standing behind me. ")."""

    command: Command
    text: str
    prefix: str


def read(ctx: TurnContext, text: str) -> Reading | Reply:
    """Read `text`; sets ctx.frame and moves ctx.user when the words say so. A Reply when nothing is left to do."""
    clean, problem = clean_input(text)
    if problem:
        return ctx.reply(problem, Refused("bad input"))
    labels = {o.label: o.kind for o in ctx.scene.objects if o.label}
    view = resolve(tidy(clean, known_words(ctx), labels))  # typos in command words, hesitations
    prefix = ""
    if view.user and view.user != ctx.user:
        ctx.move_user(view.user)
        ctx.events.append(UserMoved(view.user))
        prefix = f"OK: you're standing {WHERE_WORDS[view.user]}. "
    elif view.user:
        prefix = f"Yes, you're standing {WHERE_WORDS[view.user]}. "
    if not view.text:
        again = f" {ctx.st.question}" if ctx.st.mode == "clarifying" else ""
        return ctx.reply((prefix.strip() or "OK.") + again)
    ctx.frame = view.frame
    asked = question_part(view.text)  # "ok first q, how many ...", "excuse me, could you tell me what ..."
    text = asked if asked is not None else view.text
    cmd = parse_command(text)
    called = exclamation_lead(text)  # "AS YOU WERE! PUT THE TOP BLOCK BACK ...": the call asks nothing
    if cmd.kind == "unknown" and called != text and parse_command(called).kind != "unknown":
        text, cmd = called, parse_command(called)
    return Reading(cmd, text, prefix)


__all__ = ["WHERE_WORDS", "Reading", "read"]
