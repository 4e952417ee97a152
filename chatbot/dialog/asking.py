"""Asking which one: an ambiguous grounding becomes a `chatbot.clarify` session, and answers feed it.

`Clarifying` is the part of DialogManager that runs a clarification (INGRESS section 5):
it starts a session over the grounder's candidates (questions worded by that grounder's
describe functions), points the arm while asking where the policy points (the generic
baseline), passes each answer on with a re-grounding callback for corrective descriptions
("no, the red one"), and resumes the pending action once the session chooses an object.
"""

from __future__ import annotations

import re
from dataclasses import replace
from typing import Any

from chatbot.dialog import actions, scene_questions
from chatbot.clarify.claims import read_claims
from chatbot.clarify.checked_describer import CheckedDescriber
from chatbot.dialog.intent import Command
from chatbot.dialog.reply import Reply
from chatbot.router import Route
from chatbot.dialog.state import Pending, belief_of

WORLD_MODEL_GROUNDER = "adcg"  # reads question wording against true attributes (chatbot/describer.py)
_LEADING_NO = re.compile(r"^(?:no|nope|nah)\b[\s,.!]*(?:i\s+meant?\s+|i\s+want\s+)?", re.I)
MAX_CANDIDATES = 6  # INGRESS keeps at most 5 relevant regions; one more leaves room for a tie
HELP = ("I can pick up, put down and point at the objects on the table. Try:\n"
        "  pick up the red block / grab the blue mug / give me the duck\n"
        "  put it on the green block / move the cup next to the bowl / put it to the left of the can\n"
        "  put it down / put it back / point at the teddy bear / what do you see\n"
        "  how many red blocks are there? / is there a mug? / what are you holding?\n"
        "  undo / reset / 'I'm standing behind you' / 'the block on my left' / 'on your right'\n"
        "When I ask 'do you mean ...?', answer yes, no, 'no, the red one', 'the other one', 'neither' or 'cancel'.")


class Clarifying:
    """Mixin: clarification for DialogManager (which supplies _st, _router, _policy, _sim, scene, _reply)."""

    _st: Any
    _router: Any
    _policy: str
    _sim: Any

    def _while_clarifying(self, cmd: Command, text: str, prefix: str) -> Reply | None:
        """Answer the open question, or None when `cmd` is a new command that replaces it."""
        if cmd.kind == "help":
            return self._reply(f"{prefix}{HELP}\n{self._st.question}")
        if cmd.kind == "look":
            return self._reply(f"{prefix}{self._look()}\n{self._st.question}")
        if cmd.kind in scene_questions.KINDS:
            return self._reply(f"{prefix}{scene_questions.answer(cmd, self.scene, self._held())}\n{self._st.question}")
        if cmd.kind != "unknown" and (cmd.target or cmd.pronoun or cmd.kind not in ("pick", "point")):
            return None
        return self._answer(text, prefix)  # a bare "grab" is no new instruction: the question stays

    # ----- clarification -----------------------------------------------------------------------------

    def _clarify(self, route: Route, probs: dict[int, float], p: Pending, role: str, prefix: str) -> int | Reply:
        from chatbot.clarify import Clarifier

        ranked = sorted(probs.items(), key=lambda kv: (-kv[1], kv[0]))
        top = ranked[0][1]
        cands = dict((i, v) for i, v in ranked[:MAX_CANDIDATES] if v >= 0.1 * top)
        if len(cands) == 1:
            return next(iter(cands))
        p.role, p.grounder, p.candidates = role, route.grounder, tuple(cands)
        st = self._st
        describer = CheckedDescriber(self._router.get(route.grounder), self._router.get(WORLD_MODEL_GROUNDER))
        st.session = Clarifier(self._policy).start(cands, self.scene, describer, self._reground)
        st.pending, st.mode = p, "clarifying"
        return self._next_step(prefix)

    def _next_step(self, prefix: str) -> Reply:
        st = self._st
        step = st.session.next()
        kind = type(step).__name__
        if kind == "Ask":
            events: list[dict[str, Any]] = []
            highlight = None
            if getattr(step, "pointing", False):
                done = actions.point(self._sim, self.scene, step.object_id, text="")
                self._remember(done)
                events.extend(done.events)
                highlight = step.object_id
            st.question = step.text
            return self._reply(prefix + step.text, *events, {"type": "asked", "object": step.object_id,
                                                             "kind": getattr(step, "kind", ""), "question": step.text},
                               highlight=highlight)
        p = st.pending
        if kind == "Choose":
            st.last_candidates, st.last_belief = p.candidates, belief_of(st.session)
            st.clear_question()
            if p.role == "destination":
                p.landmark = step.object_id
            else:
                p.target = step.object_id
            return self._proceed(p, prefix)
        reason = getattr(step, "reason", "")
        st.last_candidates = p.candidates
        st.clear_question()
        return self._reply(f"{prefix}OK, I'll stop asking: {reason or 'I still cannot tell which one you mean'}. "
                           "Nothing moved.", {"type": "refused", "reason": "gave up"})

    def _answer(self, text: str, prefix: str) -> Reply:
        st = self._st
        replaced = self._new_request(text)
        if replaced is not None:
            st.clear_question()
            return self._proceed(replaced, f"{prefix}OK, leaving that question. ")
        answer = st.session.answer(text, self._reground)
        kind = getattr(answer, "kind", "unknown")
        if kind == "cancel":
            st.clear_question()
            return self._reply(f"{prefix}OK, never mind. Nothing moved.", {"type": "cancelled"})
        if kind == "unknown":
            return self._reply(f"{prefix}Sorry, I didn't get that. {st.question} Say yes or no, describe it, or say 'cancel'.",
                               {"type": "unclear_answer"})
        note = getattr(answer, "note", "")
        return self._next_step(prefix + (f"{note} " if note else ""))

    def _new_request(self, text: str) -> Pending | None:
        """The pending action redone for another object when the answer names a kind none of the
        candidates is but the table has ("the second can from my left" asked about mugs), else None."""
        p = self._st.pending
        phrase = _LEADING_NO.sub("", text).strip()
        kinds = read_claims(phrase).head.kinds
        asked = {self.scene.by_id(i).kind for i in p.candidates if i in self.scene.ids}
        if not kinds or kinds & asked or not any(o.kind in kinds for o in self.scene.objects):
            return None
        changed = {"destination": phrase} if p.role == "destination" else {"target": phrase, "pronoun": None}
        return Pending(replace(p.command, **changed), target=p.target if p.role == "destination" else None,
                       frame=p.frame)

    def _reground(self, text: str) -> dict[int, float]:
        """A corrective description ("the red one", kind filled in by the session) grounded as any
        utterance is: through the router, so that the grounder best at these words reads them."""
        route = self._router.route(text, self.scene)
        return dict(route.grounding.probabilities) if route is not None else {}



__all__ = ["Clarifying", "HELP", "MAX_CANDIDATES"]
