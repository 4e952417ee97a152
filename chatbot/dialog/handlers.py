"""The act stage: one `{kind: handler}` table for every turn, idle or with a question open.

`HANDLERS` maps a command kind to a `Handler`. A handler that only says something
(help, look, questions about the table) keeps an open question open: its answer is
followed by the question again. Any other handler replaces an open question when the
command names something new ("pick up the duck" while asked about mugs); otherwise the
words are the answer (chatbot/dialog/asking.py). `proceed` has what a pick, point or place
still lacks found (chatbot/dialog/finding.py) and then acts with the sim
(chatbot/dialog/actions.py), telling the context each time the world changed.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Any

from chatbot.dialog import actions, asking, placement, plan_slots, plan_state, plans, scene_questions, steps
from chatbot.dialog.asking import HELP, Resume
from chatbot.dialog.context import TurnContext
from chatbot.dialog.events import Failed, Placed, Refused, Reset, Undone
from chatbot.dialog.finding import bare_noun_phrase, find, find_pair, find_place
from chatbot.dialog.intent import Command, parse_command
from chatbot.dialog.reading import read
from chatbot.dialog.reply import Reply
from chatbot.dialog.state import Pending
from grounders.base import GroundingFailed
from world import space
from world.checks import standing_on

LANDMARK_RELATIONS = ("on", "in", "next to", "left of", "right of", "in front of", "behind")
DESTINATION_PRONOUNS = ("it", "that", "this", "that one", "this one")
_NO = re.compile(r"^(?:no|nope|nah|wrong(?:\s+one)?|not\s+(?:that|this)(?:\s+one)?|that'?s\s+(?:wrong|not\s+it)|"
                 r"not\s+it)\b[\s,.!]*(?:(?:i\s+meant?|i\s+said|pick\s+up|take|get)\s+)?(?P<rest>.*)$", re.I)
_ANSWER_WORDS = re.compile(r"^(?:yes|yeah|yep|no|nope|neither|none|cancel|never\s*mind|sure|ok|okay)\b", re.I)


@dataclass(frozen=True)
class Handler:
    """What a command kind does. `says` handlers return text (or text and an object id for the map to
    mark) and move nothing (a question stays open); the others return the turn's Reply."""

    run: Callable[[TurnContext, Command, str], Any]
    says: bool = False


def dispatch(ctx: TurnContext, cmd: Command, text: str, prefix: str) -> Reply:
    """Run the handler for `cmd` (the words `text`), or read them as the answer to the open question.

    A grounder that fails on the way (GroundingFailed) is said as such: nothing found is not
    what happened, and the state stays as it was (an open question stays open)."""
    try:
        return _dispatch(ctx, cmd, text, prefix)
    except GroundingFailed as exc:
        ctx.changed()
        return ctx.reply(f"{prefix}The {exc.grounder} grounder failed on '{exc.text}' ({exc.cause}), so I can't "
                         "tell what you mean. Try again, or say it another way.",
                         Failed("ground", None, "grounder failed"))


_NOT_PLANS = ("help", "look", "undo", "reset", *scene_questions.KINDS)


def _dispatch(ctx: TurnContext, cmd: Command, text: str, prefix: str) -> Reply:
    st = ctx.st
    waiting, st.where_for = st.where_for, ()
    if waiting and st.mode != "clarifying" and cmd.kind == "unknown":  # "where should I put them?" "in the bowl"
        put = parse_command(f"put them {cmd.text}")
        if put.kind == "place" and put.relation is not None and put.pronoun == "them":
            st.last_plan_objects = waiting
            text = put.text
            cmd = put
    labels = [o.label for o in ctx.scene.objects if o.label]
    plan = steps.parse_plan(text, labels) if cmd.kind not in _NOT_PLANS and not scene_questions.is_question(text) \
        else None
    if plan and len(plan) == 1 and cmd.kind == "place" and not plan[0].each_on and plan[0].kind not in ("stack", "row") \
            and not plan[0].plural \
            and (placement.grounded_move(text) is not None or placement.plain_words(text) != _plain(text)):
        plan = None  # one move to a place only the grounder reads ("one block toward me"): finding.find_place
    if plan and (st.mode != "clarifying" or len(plan) > 1 or plan[0].plural or plan[0].kind not in ("move", "pick")
                 or _new_move(plan[0], cmd)):
        if st.mode == "clarifying":
            prefix += "OK, forget my question. "
            st.clear_question()
        return plans.start(ctx, plan, prefix)
    handler = HANDLERS.get(cmd.kind, HANDLERS["unknown"])
    if st.mode == "clarifying":
        if handler.says:
            said, shown = _say(ctx, handler, cmd, prefix)
            return ctx.reply(f"{prefix}{said}\n{st.question}", highlight=shown)
        head, then = asking.split_answer(text)
        if then and not _replaces_question(parse_command(head)):  # "the red one, and put it in the bowl"
            return _resume(ctx, asking.answer(ctx, text, prefix))
        if not _replaces_question(cmd):  # a bare "grab" is no new instruction: the question stays
            return _resume(ctx, asking.answer(ctx, text, prefix))
        prefix += "OK, forget my question. "
        st.clear_question()
    if handler.says:
        said, shown = _say(ctx, handler, cmd, prefix)
        return ctx.reply(prefix + said, highlight=shown)
    return handler.run(ctx, cmd, prefix)


def _say(ctx: TurnContext, handler: Handler, cmd: Command, prefix: str) -> tuple[str, int | None]:
    """A `says` handler's text, and the object its answer names for the map to mark (or None)."""
    got = handler.run(ctx, cmd, prefix)
    return got if isinstance(got, tuple) else (got, None)


def _plain(text: str) -> str:
    return " ".join(re.sub(r"[,;.!?]", " ", text.lower()).split())


def _new_move(step: steps.Step, cmd: Command) -> bool:
    """During a question, a move whose place the plan reader rewords ("on the far side of the mug" is
    behind it) is a new command read as the plan reader reads it, not the words' plain reading."""
    return step.kind == "move" and step.command.relation is not None and cmd.kind == "place" \
        and _replaces_question(cmd) and (step.command.relation, step.command.destination) != (cmd.relation,
                                                                                             cmd.destination)


def _replaces_question(cmd: Command) -> bool:
    return cmd.kind != "unknown" and bool(cmd.target or cmd.pronoun or cmd.kind not in ("pick", "point"))


def _resume(ctx: TurnContext, got: Reply | Resume) -> Reply:
    """Carry on after an answer: the action, then the same for each further object ("both"), then
    a command said in the same line ("the red one, and put it in the bowl")."""
    if not isinstance(got, Resume):
        return got
    if got.more and got.pending.command.kind == "pick":  # "both" to a pick: one hand, so where do they go?
        ids = [got.pending.target, *(p.target for p in got.more)]
        if not got.then:
            return plans.ask_where(ctx, ids, got.prefix)
        ctx.st.last_plan_objects = tuple(ids)  # "both, and put them in the bowl"
        reading = read(ctx, got.then)
        return reading if isinstance(reading, Reply) else dispatch(ctx, reading.command, reading.text, got.prefix)
    reply = proceed(ctx, got.pending, got.prefix)
    for pending in got.more:
        if ctx.st.mode == "clarifying":
            break
        reply = proceed(ctx, pending, reply.text + " ")
    if got.then and ctx.st.mode != "clarifying":
        reading = read(ctx, got.then)
        if isinstance(reading, Reply):
            return reading
        reply = dispatch(ctx, reading.command, reading.text, reply.text + " ")
    return reply


def _act(ctx: TurnContext, cmd: Command, prefix: str) -> Reply:
    return proceed(ctx, Pending(cmd, frame=ctx.frame), prefix)


def _unknown(ctx: TurnContext, cmd: Command, prefix: str) -> Reply:
    correction = _NO.match(cmd.text)
    if correction and ctx.st.last_pick_turn == ctx.st.turn and ctx.held == ctx.st.last_referent:
        return _correct(ctx, correction.group("rest").strip(), prefix)
    if _ANSWER_WORDS.match(cmd.text):
        return ctx.reply(f"{prefix}I haven't asked anything just now. Tell me what to do, e.g. "
                           "'pick up the red block'.", Refused("no question open"))
    phrase = bare_noun_phrase(ctx, cmd.target or cmd.text)
    if phrase:  # "the bottle next to the teddy bear", "yellow mug": an instruction to pick it up
        return proceed(ctx, Pending(Command("pick", cmd.text, target=phrase), frame=ctx.frame), prefix)
    if cmd.target or cmd.pronoun:  # "the red one", "the robot": no object kind, no verb
        np = cmd.target or cmd.pronoun
        return ctx.reply(f"{prefix}What should I do with {np}? Say 'pick up {np}', 'point at {np}' or "
                           f"'put {np} on ...'.", Refused("no verb"))
    if not cmd.text.strip():  # only greetings and courtesies ("hello", "thanks", "ok please")
        return ctx.reply(f"{prefix}I'm listening: tell me what to do, e.g. 'pick up the red block', 'what do you see' "
                           "or 'help'.", Refused("no instruction"))
    shown = cmd.text if len(cmd.text) <= 60 else cmd.text[:57] + "..."
    return ctx.reply(f"{prefix}I didn't understand '{shown}'. Try 'pick up the red block', 'put it on the "
                       "blue mug', 'point at the duck', 'what do you see' or 'help'.",
                       Refused("not understood"))


# ----- a command, once its objects are found --------------------------------------------------


def proceed(ctx: TurnContext, p: Pending, prefix: str) -> Reply:
    """Resolve what `p` still lacks (target, landmark), asking where needed, then act."""
    cmd, held = p.command, ctx.held
    if cmd.kind == "plan":  # a question about one phrase of a plan was answered
        return plans.resume(ctx, p, prefix)
    if cmd.kind == "pick" and held is not None and p.target is None:
        early = _holding_refusal(ctx, cmd, held, prefix)
        if early is not None:
            return early
    before = ctx.st.last_referent  # "put the yellow block on it": the object talked about before this one
    if cmd.kind == "place":
        grounded = find_place(ctx, p, prefix)  # a destination only the grounder reads ("two spaces left of X")
        if grounded is not None:
            return grounded
        cmd = p.command  # read again in plain words when remarks hid the destination
    if p.target is None:
        found = find(ctx, cmd.target, cmd.pronoun, p, "target", prefix)
        if isinstance(found, Reply):
            return found
        p.target = found
    ctx.st.last_referent = p.target
    if cmd.destination in DESTINATION_PRONOUNS and p.landmark is None and before is not None \
            and before != p.target and before in ctx.scene.ids:
        p.landmark = before
    if cmd.kind == "pick":
        return _do_pick(ctx, p.target, prefix)
    if cmd.kind == "point":
        return _do_point(ctx, p.target, prefix, where=p.command.text.startswith("where "))
    if held is not None and held != p.target:
        return ctx.reply(f"{prefix}I'm holding {actions.name(ctx.scene.by_id(held))}; I'll need to put it "
                           "down before I can move another object. Say 'put it down' or where to put it.",
                           Refused("hand full"))
    if cmd.relation is None and p.point is None:
        return ctx.reply(f"{prefix}Where should I put {actions.name(ctx.scene.by_id(p.target))}? Say e.g. "
                           "'put it on the blue block' or 'put it down'.", Refused("no destination"))
    if p.point is not None:
        return _do_place(ctx, p, prefix)
    if cmd.relation == "between" and len(p.pair) < 2:
        found = find_pair(ctx, p, prefix)
        if isinstance(found, Reply):
            return found
    if cmd.relation in LANDMARK_RELATIONS and p.landmark is None:
        found = find(ctx, cmd.destination, None, p, "destination", prefix)
        if isinstance(found, Reply):
            return found
        p.landmark = found
    return _do_place(ctx, p, prefix)


def _holding_refusal(ctx: TurnContext, cmd: Command, held: int, prefix: str) -> Reply | None:
    if cmd.pronoun in ("it", "that", "this", "that one", "this one") and ctx.st.last_referent == held:
        return ctx.reply(f"{prefix}I'm already holding {actions.name(ctx.scene.by_id(held))}.",
                           Refused("already held"))
    return ctx.reply(f"{prefix}I'm already holding {actions.name(ctx.scene.by_id(held))} and can hold one "
                       "thing at a time. Say 'put it down', 'put it back', or where to put it first.",
                       Refused("hand full"))


# ----- acting ------------------------------------------------------------------------------------


def _finish(ctx: TurnContext, done: actions.Done, prefix: str) -> Reply:
    if done.ok:  # one 'undo' takes back the whole instruction
        ctx.st.remember(done.n_actions, done.pointing)
    return ctx.reply(prefix + done.text, *done.events, highlight=done.highlight, summary=done.summary)


def _undo_last_change(ctx: TurnContext) -> list[Any] | None:
    """Undo the newest instruction that moved something (and any points after it); None if none.
    `ctx.st.undone_moves` says how many moves it had when it was a plan (else 0)."""
    groups = ctx.st.groups
    ctx.st.undone_moves = 0
    if not any(not pointing for _, pointing in groups):
        return None
    results = []
    while groups:
        ctx.st.undone_moves = ctx.st.plan_steps.pop(len(groups), 0)
        n, pointing = groups.pop()
        for _ in range(n):
            results.append(ctx.sim.undo())
        ctx.changed()
        if not pointing:
            break
    return results


def _do_pick(ctx: TurnContext, obj_id: int, prefix: str) -> Reply:
    scene = ctx.scene
    origin = plan_state.origin_of(scene, obj_id)
    done = actions.pick(ctx.sim, scene, obj_id)
    ctx.changed()
    if done.ok:
        plan_state.note_origin(ctx.st, obj_id, origin)
    if done.ok:
        ctx.st.picked_from[obj_id] = scene.by_id(obj_id).position
        ctx.st.last_pick_turn = ctx.st.turn + 1
        ctx.st.last_move = {"how": ("hold",)}  # "now the red one": pick that one up too
    return _finish(ctx, done, prefix)


def _do_point(ctx: TurnContext, obj_id: int, prefix: str, where: bool = False) -> Reply:
    """Point at `obj_id`; asked where it is ("where has the ball got to?"), also say what it stands in or on."""
    scene = ctx.scene
    support = next((o for o in scene.objects if o.id != obj_id and obj_id in standing_on(scene, o.id)), None)
    text = None
    if where and support is not None:
        text = (f"{actions.name(scene.by_id(obj_id))} is {'in' if support.kind == 'bowl' else 'on'} "
                f"{actions.name(support)}: I'm pointing at it.")
        text = text[0].upper() + text[1:]
    done = actions.point(ctx.sim, scene, obj_id, text=text)
    ctx.changed()
    return _finish(ctx, done, prefix)


def _do_place(ctx: TurnContext, p: Pending, prefix: str) -> Reply:
    cmd, scene = p.command, ctx.scene
    n_before = 0
    if p.point is None:  # a point read by the grounder is no destination to do again
        ctx.st.last_move = {"how": _how(cmd, p)}  # "do the same with X" repeats what was asked, done or not
    if ctx.held != p.target:
        origin = plan_state.origin_of(scene, p.target)
        got = actions.pick(ctx.sim, scene, p.target)
        ctx.changed()
        if not got.ok:
            return _finish(ctx, got, prefix)
        plan_state.note_origin(ctx.st, p.target, origin)
        ctx.st.picked_from[p.target] = scene.by_id(p.target).position
        ctx.events.extend(got.events)
        n_before, scene = 1, ctx.scene
    if p.point is not None:
        done = actions.place_at(ctx.sim, scene, p.target, placement.at_point(scene, scene.by_id(p.target), p.point),
                                f"down {p.where}")
    elif cmd.relation in ("on", "in"):
        done = actions.place_on(ctx.sim, scene, p.target, p.landmark)
    elif cmd.relation == "between":
        a, b = (scene.by_id(i) for i in p.pair)
        spots = placement.between(scene, scene.by_id(p.target), a, b)
        done = actions.place_at(ctx.sim, scene, p.target, spots, f"down between {actions.name(a)} and {actions.name(b)}")
    elif cmd.relation in LANDMARK_RELATIONS:
        done = actions.place_by(ctx.sim, scene, p.target, cmd.relation, p.landmark, scene.user, p.frame)
    else:
        frame = "robot" if cmd.region_frame == "your" else "user" if cmd.region_frame == "my" else p.frame
        region = cmd.region or "middle"
        spots = placement.region(scene, scene.by_id(p.target), region, scene.user, frame)
        if cmd.relation == "table":
            return _put_down(ctx, prefix, back=False, n_before=n_before)
        where = "down in the middle" if region in ("middle", "centre", "center") else f"down on the {region}"
        done = actions.place_at(ctx.sim, scene, p.target, spots, where)
    ctx.changed()
    if not done.ok and n_before:
        ctx.sim.undo()  # the place failed: put back what this turn picked, so nothing changed
        ctx.changed()
        ctx.events.append(Undone(1))
        return ctx.reply(prefix + done.text, *done.events, highlight=done.highlight)
    return _finish(ctx, _plus(done, n_before), prefix)


def _how(cmd: Command, p: Pending) -> tuple:
    """The destination of a finished place, as a plan's move says it (for "do the same with X")."""
    if cmd.relation in ("on", "in"):
        return ("on", p.landmark)
    if cmd.relation == "between":
        return ("between", *p.pair)
    if cmd.relation in LANDMARK_RELATIONS:
        return ("by", cmd.relation, p.landmark)
    if cmd.relation == "table":
        return ("down",)
    frame = "robot" if cmd.region_frame == "your" else "user" if cmd.region_frame == "my" else None
    return ("region", cmd.region or "middle", frame)


def _put_back(ctx: TurnContext, cmd: Command, prefix: str) -> Reply:
    """'put it back': to its exact pose before it was last moved, onto what it stood on (a tower) when
    that is free; an object not held is fetched first when it has moved."""
    st, held = ctx.st, ctx.held
    named = cmd.target is not None or cmd.pronoun not in (None, "it", "that", "this")
    which = held if held is not None and not named else st.last_referent if not named else None
    origin = st.origins.get(which) if which is not None else None
    if not named and (origin is None or (held is not None and origin[1] is None)):
        return _put_down(ctx, prefix, back=True)
    step = steps.Step("put_back", cmd, target=cmd.target, pronoun=None if cmd.target else (cmd.pronoun or "it"))
    return plans.start(ctx, [step], prefix)


def _put_down(ctx: TurnContext, prefix: str, back: bool, n_before: int = 0) -> Reply:
    held, scene = ctx.held, ctx.scene
    if held is None:
        return ctx.reply(f"{prefix}I'm not holding anything.", Refused("not holding"))
    obj = scene.by_id(held)
    origin = ctx.st.picked_from.get(held, obj.position)
    spots = placement.near(scene, obj, origin[:2], exact_first=True)
    done = actions.place_at(ctx.sim, scene, held, spots, "back where it was" if back else "down")
    ctx.changed()
    if done.ok:
        pos = next(e.position for e in done.events if isinstance(e, Placed))
        if pos and math.dist(pos[:2], origin[:2]) > space.MOVED_TOLERANCE:
            done = replace(done, text=done.text.replace("back where it was", "down near where it was")
                           .replace(" down.", " down near where it was (its old spot is taken)."))
    elif n_before:
        ctx.sim.undo()  # this turn's pick: nothing changed after all
        ctx.changed()
        ctx.events.append(Undone(1))
        return ctx.reply(prefix + done.text, *done.events)
    return _finish(ctx, _plus(done, n_before), prefix)


def _do_undo(ctx: TurnContext, prefix: str) -> Reply:
    st = ctx.st
    st.clear_question()
    results = _undo_last_change(ctx)
    if results is None:
        return ctx.reply(f"{prefix}There's nothing to undo.", Refused("nothing to undo"))
    st.last_pick_turn = None
    bad = [r for r in results if not r.ok]
    if bad:
        return ctx.reply(f"{prefix}I couldn't undo that: {bad[0].message or bad[0].reason}.",
                           Failed("undo", None, bad[0].reason))
    said = [r.summary for r in results if r.summary and "pointing" not in r.summary]
    text = "; ".join(said) or "the last action"
    if st.undone_moves:
        return ctx.reply(f"{prefix}Undone the whole command ({st.undone_moves} move{'s' if st.undone_moves > 1 else ''}): "
                         f"{text}.", Undone(len(results)))
    return ctx.reply(f"{prefix}Undone: {text}.", Undone(len(results)))


def _do_reset(ctx: TurnContext, prefix: str) -> Reply:
    ctx.sim.reset()
    ctx.changed()
    ctx.st.forget_scene()
    return ctx.reply(f"{prefix}The table is back as it was at the start.", Reset())


def _correct(ctx: TurnContext, rest: str, prefix: str) -> Reply:
    """'no, the other one' right after a pick: put the wrong one back, then take the right one."""
    st = ctx.st
    wrong = st.last_referent
    results = _undo_last_change(ctx) or []
    ctx.events.append(Undone(len(results)))
    st.last_pick_turn = None
    prefix += f"Sorry, I put {actions.name(ctx.scene.by_id(wrong))} back. "
    if not rest or re.search(r"\bother\b", rest):
        return proceed(ctx, Pending(Command("pick", "pick up the other one", pronoun="the other one")), prefix)
    kind = ctx.scene.by_id(wrong).kind
    target = re.sub(r"\bone\b", kind, rest) if not any(k in rest for k in (kind,)) else rest
    return proceed(ctx, Pending(Command("pick", f"pick up {target}", target=target), frame=ctx.frame), prefix)


def _plus(done: actions.Done, n_before: int) -> actions.Done:
    if not n_before:
        return done
    return actions.Done(done.text, done.events, done.n_actions + n_before if done.ok else n_before, done.ok,
                        done.highlight, done.summary)


def _say_help(ctx: TurnContext, cmd: Command, prefix: str) -> str:
    return HELP


def _say_look(ctx: TurnContext, cmd: Command, prefix: str) -> str:
    return scene_questions.look(ctx.scene, ctx.held)


def _say_scene_answer(ctx: TurnContext, cmd: Command, prefix: str) -> tuple[str, int | None]:
    """The answer, with the first object it names marked on the map ("what's left of the mug?")."""
    shown: list[int] = []
    text = scene_questions.answer(cmd, ctx.scene, ctx.held, ground=lambda phrase: plan_slots.ground_words(ctx, phrase),
                                  shown=shown)
    ctx.st.last_shown = shown[0] if len(set(shown)) == 1 else None
    return text, (shown[0] if shown else None)


HANDLERS: dict[str, Handler] = {
    "help": Handler(_say_help, says=True),
    "look": Handler(_say_look, says=True),
    **{kind: Handler(_say_scene_answer, says=True) for kind in scene_questions.KINDS},
    "undo": Handler(lambda ctx, cmd, prefix: _do_undo(ctx, prefix)),
    "reset": Handler(lambda ctx, cmd, prefix: _do_reset(ctx, prefix)),
    "put_down": Handler(lambda ctx, cmd, prefix: _put_down(ctx, prefix, back=False)),
    "put_back": Handler(_put_back),
    "pick": Handler(_act),
    "point": Handler(_act),
    "place": Handler(_act),
    "unknown": Handler(_unknown),
}


__all__ = ["HANDLERS", "LANDMARK_RELATIONS", "Handler", "dispatch", "proceed"]
