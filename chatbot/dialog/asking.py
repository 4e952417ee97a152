"""The ask stage: an ambiguous grounding becomes a `chatbot.clarify` session, and answers feed it.

`clarify` starts a session over the grounder's candidates (questions worded by that
grounder's describe functions, checked against the world model) and asks its first
question; it points the arm while asking where the policy points (the generic baseline).
`answer` passes each reply on with a re-grounding callback for corrective descriptions
("no, the red one"). When the session chooses, `clarify` gives the object id back to the
find stage, and `answer` gives back a `Resume` that the act stage carries on with
(chatbot/dialog/handlers.py); so this module never calls the act stage itself.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, replace

from chatbot.clarify.checked_describer import CheckedDescriber
from chatbot.clarify.claims import read_claims
from chatbot.dialog import actions
from chatbot.dialog.context import TurnContext
from chatbot.dialog.events import Asked, Cancelled, Event, Refused, UnclearAnswer
from chatbot.dialog.reply import Reply
from chatbot.dialog.state import Pending, belief_of
from grounders.router import ADCG, Route

WORLD_MODEL_GROUNDER = ADCG  # reads question wording against true attributes (chatbot/clarify/checked_describer.py)
_LEADING_NO = re.compile(r"^(?:no|nope|nah)\b[\s,.!]*(?:i\s+meant?\s+|i\s+want\s+)?", re.I)
MAX_CANDIDATES = 6  # INGRESS keeps at most 5 relevant regions; one more leaves room for a tie
HELP = ("I can pick up, put down and point at the objects on the table. Try:\n"
        "  pick up the red block / grab the blue mug / give me the duck\n"
        "  put it on the green block / move the cup next to the bowl / put it to the left of the can\n"
        "  put it down / put it back / point at the teddy bear / what do you see\n"
        "  how many red blocks are there? / is there a mug? / what are you holding?\n"
        "  undo / reset / 'I'm standing behind you' / 'the block on my left' / 'on your right'\n"
        "When I ask 'do you mean ...?', answer yes, no, 'no, the red one', 'the small one', 'the one closest to me',\n"
        "  'the other one', 'either', 'both', 'neither' or 'cancel' (or 'the red one, and put it in the bowl').")


# "the red one, and put it in the bowl": the answer, then a command said in the same line
_THEN = re.compile(r"[\s,;.]+(?:and\s+then|and|then)\s+(?=(?:put|place|move|drop|set|give|pick|grab|take|point|"
                   r"hand|bring|stack|lift|show)\b)|[,;.]\s*(?=(?:put|place|move|drop|set|give|point|hand|bring|stack)\b)",
                   re.I)


@dataclass(frozen=True)
class Resume:
    """The question is settled (or replaced): carry on with `pending`, the reply starting with `prefix`.

    `more`: the same action for further objects ("both"); `then`: a command said after the answer
    in the same line, run once this one is done."""

    pending: Pending
    prefix: str
    more: tuple[Pending, ...] = ()
    then: str = ""


def split_answer(text: str) -> tuple[str, str]:
    """'the red one, and put it in the bowl' -> ('the red one', 'put it in the bowl'); else (text, '')."""
    m = _THEN.search(text)
    if m is None or not text[:m.start()].strip():
        return text, ""
    return text[:m.start()].strip(), text[m.end():].strip()


def clarify(ctx: TurnContext, route: Route, probs: dict[int, float], p: Pending, role: str,
            prefix: str) -> int | Reply:
    """Ask which of `probs` the phrase for `role` means; the id when it is clear at once, else a question."""
    from chatbot.clarify import Clarifier, ClarifyConfig

    ranked = sorted(probs.items(), key=lambda kv: (-kv[1], kv[0]))
    top = ranked[0][1]
    cands = dict((i, v) for i, v in ranked[:MAX_CANDIDATES] if v >= 0.1 * top)
    if len(cands) == 1:
        return next(iter(cands))
    p.role, p.grounder, p.candidates = role, route.grounder, tuple(cands)
    st = ctx.st
    describer = CheckedDescriber(ctx.router.get(route.grounder), ctx.router.get(WORLD_MODEL_GROUNDER))
    config = ClarifyConfig(target_success=ctx.target_success)
    st.session = Clarifier(ctx.policy, config).start(cands, ctx.scene, describer, lambda text: reground(ctx, text))
    if role == "destination" and p.target is not None and p.target in ctx.scene.ids:
        st.session.it = ctx.scene.by_id(p.target)  # "the one next to it": the object being moved
    st.pending, st.mode = p, "clarifying"
    return next_step(ctx, prefix)


def next_step(ctx: TurnContext, prefix: str) -> int | Reply:
    """The session's next move: a question (Reply), the chosen id, or giving up (Reply)."""
    st = ctx.st
    step = st.session.next()
    kind = type(step).__name__
    if kind == "Ask":
        events: list[Event] = []
        highlight = step.object_id  # the asked object is marked on the map under every policy
        if getattr(step, "pointing", False):
            done = actions.point(ctx.sim, ctx.scene, step.object_id, text="")
            ctx.changed()
            if done.ok:
                st.remember(done.n_actions, done.pointing)
            events.extend(done.events)
        st.question = step.text
        return ctx.reply(prefix + step.text, *events, Asked(step.object_id, getattr(step, "kind", ""), step.text),
                         highlight=highlight)
    p = st.pending
    if kind == "Choose":
        st.last_candidates, st.last_belief = p.candidates, belief_of(st.session)
        st.clear_question()
        return step.object_id
    if kind == "ChooseAll":
        st.last_candidates, st.last_belief = p.candidates, belief_of(st.session)
        st.clear_question()
        return step.object_ids
    reason = getattr(step, "reason", "")
    st.last_candidates = p.candidates
    st.clear_question()
    return ctx.reply(f"{prefix}OK, I'll stop asking: {reason or 'I still cannot tell which one you mean'}. "
                     "Nothing moved.", Refused("gave up"))


def answer(ctx: TurnContext, text: str, prefix: str) -> Reply | Resume:
    """Read `text` as the answer to the open question (a command after it is passed on in `then`)."""
    st = ctx.st
    text, then = split_answer(text)
    replaced = new_request(ctx, text)
    if replaced is not None:
        st.clear_question()
        return Resume(replaced, f"{prefix}OK, leaving that question. ")
    p = st.pending
    got = st.session.answer(text, lambda words: reground(ctx, words))
    kind = getattr(got, "kind", "unknown")
    if kind == "cancel":
        st.clear_question()
        return ctx.reply(f"{prefix}OK, never mind. Nothing moved.", Cancelled())
    if kind == "unknown":
        return ctx.reply(f"{prefix}Sorry, I didn't get that. {st.question} Say yes or no, describe it, or say 'cancel'.",
                         UnclearAnswer())
    note = getattr(got, "note", "")
    prefix += f"{note} " if note else ""
    step = next_step(ctx, prefix)
    if isinstance(step, Reply):
        return step
    ids = step if isinstance(step, tuple) else (step,)
    more = tuple(replace(p, target=i) if p.role != "destination" else replace(p, landmark=i) for i in ids[1:])
    if p.role == "destination":
        p.landmark = ids[0]
    else:
        p.target = ids[0]
    return Resume(p, prefix, more, then)


def new_request(ctx: TurnContext, text: str) -> Pending | None:
    """The pending action redone for another object when the answer names a kind none of the
    candidates is but the table has ("the second can from my left" asked about mugs), else None."""
    p, scene = ctx.st.pending, ctx.scene
    phrase = _LEADING_NO.sub("", text).strip()
    kinds = read_claims(phrase).head.kinds
    asked = {scene.by_id(i).kind for i in p.candidates if i in scene.ids}
    if not kinds or kinds & asked or not any(o.kind in kinds for o in scene.objects):
        return None
    changed = {"destination": phrase} if p.role == "destination" else {"target": phrase, "pronoun": None}
    return Pending(replace(p.command, **changed), target=p.target if p.role == "destination" else None,
                   frame=p.frame)


def reground(ctx: TurnContext, text: str) -> dict[int, float]:
    """A corrective description ("the red one", kind filled in by the session) grounded as any
    utterance is: through the router, so that the grounder best at these words reads them."""
    route = ctx.router.route(text, ctx.scene)
    return dict(route.grounding.probabilities) if route is not None else {}


__all__ = ["HELP", "MAX_CANDIDATES", "Resume", "answer", "clarify", "new_request", "next_step", "reground"]
