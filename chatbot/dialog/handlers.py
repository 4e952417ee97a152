"""What the dialog does for each kind of command.

`CommandHandlers` is the half of `DialogManager` that acts: it has the objects a command
names found (chatbot/finding.py: grounding, kinds, pronouns; asking through a
`chatbot.clarify` session when the grounding is ambiguous: chatbot/asking.py), then picks,
places or points with the sim (chatbot/actions.py). DialogManager supplies `_sim`, `_st`, `_router`,
`_policy`, `_frame`, `scene`, `_reply` and `_held`.
"""

from __future__ import annotations

import math
import re
from dataclasses import replace
from typing import Any

from chatbot.dialog import actions, placement, scene_questions
from chatbot.dialog.asking import HELP
from chatbot.dialog.finding import ObjectFinding
from chatbot.dialog.intent import Command
from chatbot.dialog.reply import Reply
from chatbot.dialog.state import Pending
from world.checks import reach_problem

MAX_UNDO = 30  # the sim keeps 32 undo steps; an instruction takes at most two
LANDMARK_RELATIONS = ("on", "in", "next to", "left of", "right of", "in front of", "behind")
_NO = re.compile(r"^(?:no|nope|nah|wrong(?:\s+one)?|not\s+(?:that|this)(?:\s+one)?|that'?s\s+(?:wrong|not\s+it)|"
                 r"not\s+it)\b[\s,.!]*(?:(?:i\s+meant?|i\s+said|pick\s+up|take|get)\s+)?(?P<rest>.*)$", re.I)
_ANSWER_WORDS = re.compile(r"^(?:yes|yeah|yep|no|nope|neither|none|cancel|never\s*mind|sure|ok|okay)\b", re.I)


class CommandHandlers(ObjectFinding):
    """Mixin: command handling for DialogManager (see the module docstring)."""

    _sim: Any
    _st: Any
    _router: Any
    _policy: str
    _frame: str | None

    # ----- dispatch ----------------------------------------------------------------------------------

    def _dispatch(self, cmd: Command, prefix: str) -> Reply:
        if cmd.kind == "help":
            return self._reply(prefix + HELP)
        if cmd.kind == "look":
            return self._reply(prefix + self._look())
        if cmd.kind in scene_questions.KINDS:
            return self._reply(prefix + scene_questions.answer(cmd, self.scene, self._held()))
        if cmd.kind == "undo":
            return self._do_undo(prefix)
        if cmd.kind == "reset":
            return self._do_reset(prefix)
        if cmd.kind in ("put_down", "put_back"):
            return self._put_down(prefix, back=cmd.kind == "put_back")
        if cmd.kind in ("pick", "point", "place"):
            return self._proceed(Pending(cmd, frame=self._frame), prefix)
        return self._unknown(cmd, prefix)

    def _unknown(self, cmd: Command, prefix: str) -> Reply:
        correction = _NO.match(cmd.text)
        if correction and self._st.last_pick_turn == self._st.turn and self._held() == self._st.last_referent:
            return self._correct(correction.group("rest").strip(), prefix)
        if _ANSWER_WORDS.match(cmd.text):
            return self._reply(f"{prefix}I haven't asked anything just now. Tell me what to do, e.g. "
                               "'pick up the red block'.", {"type": "refused", "reason": "no question open"})
        phrase = self._bare_noun_phrase(cmd.target or cmd.text)
        if phrase:  # "the bottle next to the teddy bear", "yellow mug": an instruction to pick it up
            return self._proceed(Pending(Command("pick", cmd.text, target=phrase), frame=self._frame), prefix)
        if cmd.target or cmd.pronoun:  # "the red one", "the robot": no object kind, no verb
            np = cmd.target or cmd.pronoun
            return self._reply(f"{prefix}What should I do with {np}? Say 'pick up {np}', 'point at {np}' or "
                               f"'put {np} on ...'.", {"type": "refused", "reason": "no verb"})
        if not cmd.text.strip():  # only greetings and courtesies ("hello", "thanks", "ok please")
            return self._reply(f"{prefix}I'm listening: tell me what to do, e.g. 'pick up the red block', 'what do you see' "
                               "or 'help'.", {"type": "refused", "reason": "no instruction"})
        shown = cmd.text if len(cmd.text) <= 60 else cmd.text[:57] + "..."
        return self._reply(f"{prefix}I didn't understand '{shown}'. Try 'pick up the red block', 'put it on the "
                           "blue mug', 'point at the duck', 'what do you see' or 'help'.",
                           {"type": "refused", "reason": "not understood"})

    # ----- a command, once its objects are found --------------------------------------------------

    def _proceed(self, p: Pending, prefix: str) -> Reply:
        """Resolve what `p` still lacks (target, landmark), asking where needed, then act."""
        cmd, held = p.command, self._held()
        if cmd.kind == "pick" and held is not None and p.target is None:
            early = self._holding_refusal(cmd, held, prefix)
            if early is not None:
                return early
        if p.target is None:
            found = self._find(cmd.target, cmd.pronoun, p, "target", prefix)
            if isinstance(found, Reply):
                return found
            p.target = found
        self._st.last_referent = p.target
        if cmd.kind == "pick":
            return self._do_pick(p.target, prefix)
        if cmd.kind == "point":
            return self._do_point(p.target, prefix)
        if held is not None and held != p.target:
            return self._reply(f"{prefix}I'm holding {actions.name(self.scene.by_id(held))}; I'll need to put it "
                               "down before I can move another object. Say 'put it down' or where to put it.",
                               {"type": "refused", "reason": "hand full"})
        if cmd.relation is None:
            return self._reply(f"{prefix}Where should I put {actions.name(self.scene.by_id(p.target))}? Say e.g. "
                               "'put it on the blue block' or 'put it down'.", {"type": "refused", "reason": "no destination"})
        if cmd.relation == "between" and len(p.pair) < 2:
            found = self._find_pair(p, prefix)
            if isinstance(found, Reply):
                return found
        if cmd.relation in LANDMARK_RELATIONS and p.landmark is None:
            found = self._find(cmd.destination, None, p, "destination", prefix)
            if isinstance(found, Reply):
                return found
            p.landmark = found
        return self._do_place(p, prefix)

    def _holding_refusal(self, cmd: Command, held: int, prefix: str) -> Reply | None:
        if cmd.pronoun in ("it", "that", "this", "that one", "this one") and self._st.last_referent == held:
            return self._reply(f"{prefix}I'm already holding {actions.name(self.scene.by_id(held))}.",
                               {"type": "refused", "reason": "already held"})
        return self._reply(f"{prefix}I'm already holding {actions.name(self.scene.by_id(held))} and can hold one "
                           "thing at a time. Say 'put it down', 'put it back', or where to put it first.",
                           {"type": "refused", "reason": "hand full"})

    # ----- acting ------------------------------------------------------------------------------------

    def _finish(self, done: actions.Done, prefix: str) -> Reply:
        self._remember(done)
        return self._reply(prefix + done.text, *done.events, highlight=done.highlight, summary=done.summary)

    def _remember(self, done: actions.Done) -> None:
        """Keep how many sim steps `done` took, so that one 'undo' takes back one instruction."""
        if done.ok and done.n_actions:
            self._st.groups.append((done.n_actions, done.pointing))
            del self._st.groups[:-MAX_UNDO]

    def _undo_last_change(self) -> list[Any] | None:
        """Undo the newest instruction that moved something (and any points after it); None if none."""
        groups = self._st.groups
        if not any(not pointing for _, pointing in groups):
            return None
        results = []
        while groups:
            n, pointing = groups.pop()
            for _ in range(n):
                results.append(self._sim.undo())
            if not pointing:
                break
        return results

    def _do_pick(self, obj_id: int, prefix: str) -> Reply:
        scene = self.scene
        done = actions.pick(self._sim, scene, obj_id)
        if done.ok:
            self._st.picked_from[obj_id] = scene.by_id(obj_id).position
            self._st.last_pick_turn = self._st.turn + 1
        return self._finish(done, prefix)

    def _do_point(self, obj_id: int, prefix: str) -> Reply:
        return self._finish(actions.point(self._sim, self.scene, obj_id), prefix)

    def _do_place(self, p: Pending, prefix: str) -> Reply:
        cmd, scene = p.command, self.scene
        n_before = 0
        if self._held() != p.target:
            got = actions.pick(self._sim, scene, p.target)
            if not got.ok:
                return self._finish(got, prefix)
            self._st.picked_from[p.target] = scene.by_id(p.target).position
            self._events.extend(got.events)
            n_before, scene = 1, self.scene
        if cmd.relation in ("on", "in"):
            done = actions.place_on(self._sim, scene, p.target, p.landmark)
        elif cmd.relation == "between":
            a, b = (scene.by_id(i) for i in p.pair)
            spots = placement.between(scene, scene.by_id(p.target), a, b)
            done = actions.place_at(self._sim, scene, p.target, spots, f"down between {actions.name(a)} and {actions.name(b)}")
        elif cmd.relation in LANDMARK_RELATIONS:
            done = actions.place_by(self._sim, scene, p.target, cmd.relation, p.landmark, scene.user, p.frame)
        else:
            frame = "robot" if cmd.region_frame == "your" else "user" if cmd.region_frame == "my" else p.frame
            region = cmd.region or "middle"
            spots = placement.region(scene, scene.by_id(p.target), region, scene.user, frame)
            if cmd.relation == "table":
                return self._put_down(prefix, back=False, n_before=n_before)
            where = "down in the middle" if region in ("middle", "centre", "center") else f"down on the {region}"
            done = actions.place_at(self._sim, scene, p.target, spots, where)
        if not done.ok and n_before:
            self._sim.undo()  # the place failed: put back what this turn picked, so nothing changed
            self._events.append({"type": "undone", "actions": 1})
            return self._reply(prefix + done.text, *done.events, highlight=done.highlight)
        return self._finish(_plus(done, n_before), prefix)

    def _put_down(self, prefix: str, back: bool, n_before: int = 0) -> Reply:
        held, scene = self._held(), self.scene
        if held is None:
            return self._reply(f"{prefix}I'm not holding anything.", {"type": "refused", "reason": "not holding"})
        obj = scene.by_id(held)
        origin = self._st.picked_from.get(held, obj.position)
        spots = placement.near(scene, obj, origin[:2], exact_first=True)
        done = actions.place_at(self._sim, scene, held, spots, "back where it was" if back else "down")
        if done.ok:
            pos = next(e["position"] for e in done.events if e["type"] == "placed")
            if pos and math.dist(pos[:2], origin[:2]) > 0.02:
                done = replace(done, text=done.text.replace("back where it was", "down near where it was")
                               .replace(" down.", " down near where it was (its old spot is taken)."))
        elif n_before:
            self._sim.undo()  # this turn's pick: nothing changed after all
            self._events.append({"type": "undone", "actions": 1})
            return self._reply(prefix + done.text, *done.events)
        return self._finish(_plus(done, n_before), prefix)

    def _do_undo(self, prefix: str) -> Reply:
        st = self._st
        st.clear_question()
        results = self._undo_last_change()
        if results is None:
            return self._reply(f"{prefix}There's nothing to undo.", {"type": "refused", "reason": "nothing to undo"})
        st.last_pick_turn = None
        bad = [r for r in results if not r.ok]
        if bad:
            return self._reply(f"{prefix}I couldn't undo that: {bad[0].message or bad[0].reason}.",
                               {"type": "failed", "action": "undo", "reason": bad[0].reason})
        said = [r.summary for r in results if r.summary and "pointing" not in r.summary]
        text = "; ".join(said) or "the last action"
        return self._reply(f"{prefix}Undone: {text}.", {"type": "undone", "actions": len(results)})

    def _do_reset(self, prefix: str) -> Reply:
        self._sim.reset()
        self._st.forget_scene()
        return self._reply(f"{prefix}The table is back as it was at the start.", {"type": "reset"})

    def _correct(self, rest: str, prefix: str) -> Reply:
        """'no, the other one' right after a pick: put the wrong one back, then take the right one."""
        st = self._st
        wrong = st.last_referent
        results = self._undo_last_change() or []
        self._events.append({"type": "undone", "actions": len(results)})
        st.last_pick_turn = None
        prefix += f"Sorry, I put {actions.name(self.scene.by_id(wrong))} back. "
        if not rest or re.search(r"\bother\b", rest):
            return self._proceed(Pending(Command("pick", "pick up the other one", pronoun="the other one")), prefix)
        kind = self.scene.by_id(wrong).kind
        target = re.sub(r"\bone\b", kind, rest) if not any(k in rest for k in (kind,)) else rest
        return self._proceed(Pending(Command("pick", f"pick up {target}", target=target), frame=self._frame), prefix)

    # ----- words ---------------------------------------------------------------------------------------

    def _inventory(self) -> str:
        objs = self.scene.objects
        if not objs:
            return "The table is empty."
        held = self._held()
        # A knocked-off object is still in the scene (on the floor): say so rather than list it as on the table.
        fallen = [o for o in objs if o.id != held and reach_problem(o.position, table_only=True) is not None]
        on = [o for o in objs if o not in fallen]
        shown = ", ".join(actions.name(o) for o in on[:12])
        more = f" and {len(on) - 12} more" if len(on) > 12 else ""
        text = f"I can see {shown}{more}." if on else "Nothing is left on the table."
        if fallen:
            names = ", ".join(actions.name(o) for o in fallen)
            text += (f" {names[0].upper()}{names[1:]} {'has' if len(fallen) == 1 else 'have'} fallen off the table, out of my reach; "
                     "'reset' puts everything back.")
        return text

    def _look(self) -> str:
        held = self._held()
        holding = f" I'm holding {actions.name(self.scene.by_id(held))}." if held is not None else ""
        return f"{self._inventory()}{holding} You're standing {_where(self.scene.user)}."


def _plus(done: actions.Done, n_before: int) -> actions.Done:
    if not n_before:
        return done
    return actions.Done(done.text, done.events, done.n_actions + n_before if done.ok else n_before, done.ok,
                        done.highlight, done.summary)


def _where(user: str) -> str:
    return {"front": "in front of me", "behind": "behind me", "left": "at my left", "right": "at my right"}[user]


__all__ = ["CommandHandlers"]
