"""Grounding and running a plan: the steps of one command (chatbot/dialog/steps.py) on the sim.

`start(ctx, steps, prefix)` grounds every phrase of every step first (`_ground`), asking
before the first step moves anything when a phrase is ambiguous (the question's Pending
holds the plan, and `resume` carries on once it is answered). Then the steps become
moves (`Move`: an object and where it goes) and run one by one, each a real pick and
place verified by the sim. A plan of three or more moves is said before it runs. On a
failed move the robot stops, says what was done and what failed, and the finished moves
stay; the whole command is one undo.

Modules: chatbot/dialog/plan_state.py (Move, PlanRun, origins), plan_slots.py (grounding each
phrase), towers.py (towers the words name), plan_moves.py (steps into moves), carry_out.py (one move
on the sim). This module starts, resumes and runs a plan and says what happened.
"""

from __future__ import annotations

from chatbot.dialog import actions
from chatbot.dialog.carry_out import do_move
from chatbot.dialog.context import TurnContext
from chatbot.dialog.events import Failed, Refused
from chatbot.dialog.intent import Command
from chatbot.dialog.plan_moves import moves_of
from chatbot.dialog.plan_order import blockers_first, room_first
from chatbot.dialog.plan_slots import ground_slot, roles, unknown_words
from chatbot.dialog.plan_state import Move, PlanRun
from chatbot.dialog.reply import Reply
from chatbot.dialog.state import Pending
from chatbot.dialog.steps import Step
from world.scene import Scene

ANNOUNCE_AT = 3  # a plan of this many moves or more is said before it runs


def start(ctx: TurnContext, steps: list[Step], prefix: str) -> Reply:
    unknown = next((s for s in steps if s.kind == "unknown"), None)
    if unknown is not None or not steps:
        said = unknown.command.text if unknown is not None else ""
        return ctx.reply(f"{prefix}I read part of that as steps, but not '{said}'{unknown_words(ctx, said)}. "
                         "Nothing moved; say the steps "
                         "again, e.g. 'put the red block on the blue block, then the green block on the red block'.",
                         Refused("plan not understood"))
    run = PlanRun(steps)
    return _ground(ctx, run, Pending(Command("plan", "plan"), frame=ctx.frame), prefix)



def resume(ctx: TurnContext, p: Pending, prefix: str) -> Reply:
    """A question about one of the plan's phrases was answered: note the answer and carry on."""
    run: PlanRun | None = getattr(p, "plan", None)
    if run is None or run.asking is None:
        return ctx.reply(f"{prefix}I lost track of that command; please say it again.", Refused("plan lost"))
    value = p.landmark if run.asking[1] in ("destination", "pair0", "pair1", "base") else p.target
    if run.asking[1] == "landmarks":
        value = [p.landmark]
    run.found[run.asking] = value
    run.asking, p.target, p.landmark = None, None, None
    return _ground(ctx, run, p, prefix)


def _ground(ctx: TurnContext, run: PlanRun, p: Pending, prefix: str) -> Reply:
    p.plan = run
    for i, step in enumerate(run.steps):
        for role in roles(step):
            if (i, role) in run.found:
                continue
            got = ground_slot(ctx, run, i, step, role, p, prefix)
            if isinstance(got, Reply):
                if ctx.st.mode == "clarifying":
                    run.asking = (i, role)
                return got
            run.found[(i, role)] = got
    return _run(ctx, run, prefix)



def _run(ctx: TurnContext, run: PlanRun, prefix: str) -> Reply:
    st = ctx.st
    st.clear_question()
    moves = moves_of(ctx, run)
    if isinstance(moves, Reply):
        return moves
    if not moves:
        return ctx.reply(f"{prefix}There's nothing to do.", Refused("empty plan"))
    if ctx.held is None:
        moves = room_first(ctx.scene, blockers_first(ctx.scene, moves), ctx.frame)
    if ctx.held is not None and moves[0].obj != ctx.held:
        return ctx.reply(f"{prefix}I'm holding {actions.name(ctx.scene.by_id(ctx.held))}; I'll need to put it down "
                         "before I can move another object. Say 'put it down' or where to put it.", Refused("hand full"))
    if _held_together(moves, ctx.held):  # "pick up the blue blocks and put them in the bowl": each move picks
        moves = [m for j, m in enumerate(moves) if m.how[0] != "hold" or not any(n.obj == m.obj for n in moves[j + 1:])]
        held_together = _held_together(moves, ctx.held)
        if held_together:
            return ask_where(ctx, held_together, prefix)
    if moves[-1].how[0] in ("on", "by", "between", "region", "give", "hold"):
        st.last_move = {"how": moves[-1].how}  # "do the same with X" repeats what was asked, done or not
    said: list[str] = []
    if len(moves) >= ANNOUNCE_AT:
        objs = list(dict.fromkeys(m.obj for m in moves))
        names = [actions.name(ctx.scene.by_id(k)) for k in objs]
        plural = _kinds_word(ctx.scene, objs)
        said.append(f"I'll make {len(moves)} moves with {len(objs)} {plural}: {_listed(names)}.")
    total, done_texts, moved = 0, [], []
    # "take it off again and put it back": back where it was before this command, not where it was just taken from
    going_back = {m.obj for m in moves if m.how[0] == "back"}
    for n, move in enumerate(moves):
        later = tuple(m.obj for m in moves[n + 1:] if m.how == move.how) if move.how[0] == "by" else ()
        got = do_move(ctx, move, first=move.obj not in moved and not (move.how[0] == "hold" and move.obj in going_back),
                      later=later)
        if isinstance(got, str):  # failed: this move is taken back; the finished ones stay
            if total:
                st.remember(total, False)
                if n > 1:
                    st.plan_steps[len(st.groups)] = n
            st.last_plan_objects = tuple(dict.fromkeys(moved))
            done = " ".join(done_texts)
            kept = f"{done} " if done else ""
            left = len(moves) - n
            if len(moves) == 1:
                what = f"{got} Nothing changed."
            else:
                what = (f"{kept}Then I stopped: {got} I did {n} of {len(moves)} moves; {'the one left is' if left == 1 else f'the {left} left are'} not done"
                        f"{' and the finished ones stay' if n else ''}.")
            return ctx.reply(prefix + " ".join(said + [what]), Failed("plan", move.obj, "step failed"),
                             highlight=move.obj)
        steps, text = got
        total += steps
        done_texts.append(text)
        moved.append(move.obj)
    st.remember(total, False)
    if len(moves) > 1:
        st.plan_steps[len(st.groups)] = len(moves)
    st.last_plan_objects = tuple(dict.fromkeys(moved))
    st.last_referent = moves[-1].obj
    last = moves[-1]
    return ctx.reply(prefix + " ".join(said + done_texts), highlight=last.obj)


def _held_together(moves: list[Move], held: int | None) -> list[int]:
    """The objects a plan would pick up while the hand still holds another ("pick up both"), else []."""
    holds = [m.obj for m in moves if m.how[0] == "hold"]
    for m in moves:
        if held is not None and m.obj != held:
            return list(dict.fromkeys(holds))
        held = m.obj if m.how[0] == "hold" else None
    return []


def ask_where(ctx: TurnContext, objs: list[int], prefix: str) -> Reply:
    """More objects to pick up than the one hand holds: say so and ask where they go; the answer ("in the
    bowl", "put them next to the duck") moves them one by one. Nothing moves now."""
    st = ctx.st
    st.clear_question()
    st.last_plan_objects = tuple(objs)
    st.where_for = tuple(objs)
    names = _listed([actions.name(ctx.scene.by_id(k)) for k in objs])
    return ctx.reply(f"{prefix}I can hold only one thing at a time, so I can't pick up {names} together. Where "
                     f"should I put them? Say e.g. 'in the bowl' or 'next to the {_landmark_hint(ctx, objs)}' and I'll "
                     "move them there one by one, or name the one to pick up. Nothing moved.",
                     Refused("one hand"), highlight=objs[0])


def _landmark_hint(ctx: TurnContext, objs: list[int]) -> str:
    others = [o for o in ctx.scene.objects if o.id not in objs and o.kind not in (ctx.scene.by_id(objs[0]).kind, "bowl")]
    return (others[0].kind if others else "table").replace("teddy", "teddy bear")


def _kinds_word(scene: Scene, objs: list[int]) -> str:
    kinds = {scene.by_id(k).kind for k in objs}
    if len(kinds) == 1:
        kind = kinds.pop()
        return kind + ("s" if len(objs) > 1 else "") if kind != "teddy" else "teddies" if len(objs) > 1 else kind
    return "objects" if len(objs) > 1 else "object"


def _listed(names: list[str]) -> str:
    return names[0] if len(names) == 1 else ", ".join(names[:-1]) + " and " + names[-1]



__all__ = ["ANNOUNCE_AT", "ask_where", "resume", "start"]
