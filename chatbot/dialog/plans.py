"""Grounding and running a plan: the steps of one command (chatbot/dialog/steps.py) on the sim.

`start(ctx, steps, prefix)` grounds every phrase of every step first (`_ground`), asking
before the first step moves anything when a phrase is ambiguous (the question's Pending
holds the plan, and `resume` carries on once it is answered). Then the steps become
moves (`Move`: an object and where it goes) and run one by one, each a real pick and
place verified by the sim. A plan of three or more moves is said before it runs. On a
failed move the robot stops, says what was done and what failed, and the finished moves
stay; the whole command is one undo.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from typing import Any

from chatbot.clarify.claims import read_claims
from chatbot.dialog import actions, finding, handover, layouts, placement, rows
from chatbot.dialog.context import TurnContext
from chatbot.dialog.events import Failed, Placed, Refused, Undone
from chatbot.dialog.finding import find
from chatbot.dialog.intent import Command
from chatbot.dialog.reply import Reply
from chatbot.dialog.scene_questions import matching
from chatbot.dialog.state import Pending
from chatbot.dialog.steps import Step
from grounders.router import words_of
from world import room, space
from world.checks import standing_on as resting_ids
from world.scene import Scene

ANNOUNCE_AT = 3  # a plan of this many moves or more is said before it runs
GROUP_TOUCH = 0.03  # metres of air at most between a spot "in the group" and its nearest member
_SIZE_RANK = {"small": 0, "medium": 1, "large": 2}
_STRUCTURE = re.compile(r"\b(?:tower|stack|pile|row|line|column|group|cluster|bunch)\b", re.I)
_SAME_COLOUR = re.compile(r"\b(?:of\s+)?the\s+same\s+colou?r\b", re.I)
_RELATIONAL = re.compile(r"\b(?:on|in|at|of|near|next|beside|left|right|front|behind|back|between|closest|nearest|"
                         r"farthest|furthest|far|middle|top|bottom|row|column|tower|stack|group|first|second|third|last)\b")


@dataclass
class Move:
    """One pick and place: `obj` goes `how` (("on", id), ("by", relation, id), ("between", a, b),
    ("region", region, frame), ("give",), ("table", xy), ("back",), ("xy", (x, y), support), ("row", (x, y)))."""

    obj: int
    how: tuple


@dataclass
class PlanRun:
    """A plan being grounded: the steps, and what each phrase named (slot -> id or ids)."""

    steps: list[Step]
    found: dict[tuple[int, str], Any] = field(default_factory=dict)
    asking: tuple[int, str] | None = None


# ----- grounding -----------------------------------------------------------------------------------


def start(ctx: TurnContext, steps: list[Step], prefix: str) -> Reply:
    unknown = next((s for s in steps if s.kind == "unknown"), None)
    if unknown is not None or not steps:
        said = unknown.command.text if unknown is not None else ""
        return ctx.reply(f"{prefix}I read part of that as steps, but not '{said}'{_unknown_words(ctx, said)}. "
                         "Nothing moved; say the steps "
                         "again, e.g. 'put the red block on the blue block, then the green block on the red block'.",
                         Refused("plan not understood"))
    run = PlanRun(steps)
    return _ground(ctx, run, Pending(Command("plan", "plan"), frame=ctx.frame), prefix)


_COMMAND_WORDS = frozenset("put place set move stack pick up take grab give hand pass bring lift drop lay swap switch "
                           "line make build return point show then and after that it them me down back".split())


def _unknown_words(ctx: TurnContext, said: str) -> str:
    """' (I don't know the word 'wiggle')' for the words of an unread step no reader knows, else ''."""
    known = finding.known_words(ctx) | _COMMAND_WORDS  # what the grounders read, the labels, the verbs
    unknown = [w for w in dict.fromkeys(words_of(said)) if w not in known and not w.isdigit()]
    if not unknown:
        return ""
    return f" (I don't know the word{'s' if len(unknown) > 1 else ''} {', '.join(repr(w) for w in unknown[:3])})"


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
        for role in _roles(step):
            if (i, role) in run.found:
                continue
            got = _ground_slot(ctx, run, i, step, role, p, prefix)
            if isinstance(got, Reply):
                if ctx.st.mode == "clarifying":
                    run.asking = (i, role)
                return got
            run.found[(i, role)] = got
    return _run(ctx, run, prefix)


def _roles(step: Step) -> list[str]:
    if step.kind == "stack":  # a listed tower ("a, b and c, a at the bottom") grounds each level
        levels = [f"level{j}" for j in range(len(step.order))] if step.target is None and step.order else ["set"]
        return levels + (["base"] if step.other else [])
    if step.kind == "row":
        return ["set", "landmarks"] if step.other else ["set"]
    if step.kind == "swap":
        return ["set"] if step.plural else ["target", "other"]
    roles = ["set" if step.plural else "target"]
    if step.kind == "move" and step.command.relation == "where":
        roles.append("other")
    if step.kind == "move" and step.command.relation == "end":
        roles.append("row")
    if step.kind in ("move", "same") and step.command.relation in ("on", "in", "next to", "left of", "right of",
                                                                  "in front of", "behind"):
        roles.append("destination")
    if step.kind == "move" and step.command.relation == "between":
        roles += ["pair0", "pair1"]
    return roles


def _previous_targets(run: PlanRun, i: int) -> list[int]:
    for j in range(i - 1, -1, -1):
        for role in ("target", "set", "other"):
            got = run.found.get((j, role))
            if got is not None:
                return list(got) if isinstance(got, (list, tuple)) else [got]
    return []


def _ground_slot(ctx: TurnContext, run: PlanRun, i: int, step: Step, role: str, p: Pending, prefix: str) -> Any:
    scene, st = ctx.scene, ctx.st
    if role == "set":
        return _ground_set(ctx, run, i, step, prefix)
    if role == "target":
        if step.pronoun is not None and step.target is None:
            before = _previous_targets(run, i)
            if before and "other" in step.pronoun and before[-1] in scene.ids:  # "then the other one"
                kind = scene.by_id(before[-1]).kind
                prior = set(_prior(run, i))
                others = [o for o in scene.objects if o.kind == kind and o.id not in prior]
                alike = [o for o in others if o.color == scene.by_id(before[-1]).color]
                for group in (others, alike):
                    if len(group) == 1:
                        return group[0].id
                return _find_one(ctx, f"the {'teddy bear' if kind == 'teddy' else kind}", p, "target", prefix)
            if before:
                return before[-1]
            if step.kind in ("move", "give", "put_back") and ctx.held is not None:
                return ctx.held
            if st.last_referent is not None and st.last_referent in scene.ids:
                return st.last_referent
            return ctx.reply(f"{prefix}I don't know what '{step.pronoun}' is yet; name the object.",
                             Refused("unknown pronoun"))
        p.target = None
        return _find_one(ctx, _borrow_kind(ctx, run, i, step.target), p, "target", prefix)
    if role == "landmarks":  # a row's landmarks: "the two cans", "the bowl"
        pair = _plural_pair(ctx, step.other, None)
        if pair is not None:
            return list(pair)
        one = _find_one(ctx, step.other, p, "destination", prefix)
        return one if isinstance(one, Reply) else [one]
    if role == "other":
        return _find_one(ctx, _borrow_kind(ctx, run, i, step.other), p, "target", prefix)
    if role.startswith("level"):
        return _find_one(ctx, step.order[int(role[5:])], p, "target", prefix)
    if role == "base":  # the block a said-order tower goes on ("on the orange block", "onto the left tower")
        top = _structure_top(ctx, run, step.other, set()) if _STRUCTURE.search(step.other) else None
        return top if top is not None else _find_one(ctx, step.other, p, "destination", prefix, _prior(run, i))
    if role == "row":
        ids = [k for k in ground_words(ctx, step.command.destination or "") if k != run.found.get((i, "target"))]
        if len(ids) < 2:
            return ctx.reply(f"{prefix}I can't find {step.command.destination} here. Nothing moved.", Refused("nothing fits"))
        return ids
    moving = run.found.get((i, "target"))
    p.target = moving if isinstance(moving, int) else None
    if role in ("pair0", "pair1"):
        parts = [s for s in re.split(r"\s+and\s+", step.command.destination or "", maxsplit=1) if s.strip()]
        if len(parts) != 2:  # "between the two mugs", "between both cans": the pair a plural names
            pair = _plural_pair(ctx, step.command.destination or "", p.target)
            if pair is not None:
                return pair[int(role[-1])]
            return ctx.reply(f"{prefix}Between which two objects?", Refused("no pair"))
        return _find_one(ctx, parts[int(role[-1])], p, "destination", prefix, _prior(run, i))
    dest = step.command.destination or ""
    if _SAME_COLOUR.search(dest):
        return ("same colour", _SAME_COLOUR.sub("", dest).strip())
    if dest in ("there", "over there"):  # "put the red one in there too": where the last move went
        there = _last_destination(ctx, run, i)
        if there is not None:
            return there
    built = next((j for j in range(i - 1, -1, -1) if run.steps[j].kind == "stack"), None)
    if dest in ("them", "it", "that") and built == i - 1:
        return ("built", built)  # "stack the red blocks and put the ball on top of it"
    if dest in ("them", "it", "that", "those", "these", "that one", "each other"):
        before = _previous_targets(run, i)
        if before:
            return before[-1]
    if re.search(r"\b(?:group|cluster|bunch)\b", dest):
        ids = [k for k in ground_words(ctx, dest) if k != p.target]
        if len(ids) >= 2:
            return ("group", tuple(ids))
    if built is not None and re.fullmatch(r"(?:the|that|this|my|your|our|its)\s+(?:new\s+)?(?:tower|stack|pile)", dest):
        return ("built", built)  # "stack the red blocks, then put the blue one on top": the tower step j builds
    if _STRUCTURE.search(dest):
        top = _structure_top(ctx, run, dest, exclude={p.target} if p.target is not None else set())
        if top is not None:
            return top
    return _find_one(ctx, dest, p, "destination", prefix, _prior(run, i))


def _last_destination(ctx: TurnContext, run: PlanRun, i: int) -> int | None:
    """The landmark an earlier step of this plan, or else the last command, put something on or by."""
    for j in range(i - 1, -1, -1):
        got = run.found.get((j, "destination"))
        if isinstance(got, int):
            return got
    how = (ctx.st.last_move or {}).get("how", ())
    landmark = how[1] if how[:1] == ("on",) else how[2] if how[:1] == ("by",) else None
    return landmark if isinstance(landmark, int) and landmark in ctx.scene.ids else None


def _borrow_kind(ctx: TurnContext, run: PlanRun, i: int, phrase: str | None) -> str | None:
    """'the big one' after 'the little duck' in the same command: the big duck."""
    if not phrase or not re.search(r"\bone\b", phrase) or read_claims(phrase).head.kinds:
        return phrase
    before = _previous_targets(run, i)
    if not before or before[-1] not in ctx.scene.ids:
        return phrase
    kind = ctx.scene.by_id(before[-1]).kind
    return re.sub(r"\bone\b", "teddy bear" if kind == "teddy" else kind, phrase, count=1)


def _plural_pair(ctx: TurnContext, phrase: str, moving: int | None) -> tuple[int, int] | None:
    """The two objects 'the two mugs' / 'both cans' names, when exactly two fit."""
    m = re.match(r"^(?:the\s+two|both(?:\s+of\s+the)?|the\s+2)\s+(?P<rest>.+)$", phrase.strip())
    if not m:
        return None
    found = matching(ctx.scene, _singular("the " + m.group("rest")))
    ids = [o.id for o in found or () if o.id != moving]
    return (ids[0], ids[1]) if len(ids) == 2 else None


def _prior(run: PlanRun, i: int) -> tuple[int, ...]:
    """The objects the plan's earlier steps named."""
    out: list[int] = []
    for (j, _), got in run.found.items():
        if j < i:
            out.extend(got if isinstance(got, (list, tuple)) and all(isinstance(g, int) for g in got) else
                       [got] if isinstance(got, int) else [])
    return tuple(out)


def _find_one(ctx: TurnContext, phrase: str | None, p: Pending, role: str, prefix: str,
              prior: tuple[int, ...] = ()) -> int | Reply:
    """A phrase that names one object: attribute words alone ("blue", "the big red") are read directly
    when they fit one object; anything else goes to the find stage (which may ask)."""
    phrase = _fill_kind(phrase or "")
    if phrase and not _RELATIONAL.search(phrase):
        found = matching(ctx.scene, phrase)
        if found is not None:
            found = [o for o in found if o.id != p.target or role != "destination"]
            if len(found) == 1:
                return found[0].id
            named = [o.id for o in found if o.id in prior]
            if len(named) == 1:  # "the green block on the yellow one, then the blue one on the green block"
                return named[0]
            relative = _relative_size(ctx.scene, phrase, p.target if role == "destination" else None)
            if not found and relative is not None:
                return relative
    return find(ctx, phrase, None, p, role, prefix)


def _relative_size(scene: Scene, phrase: str, exclude: int | None) -> int | None:
    """'the big yellow one' when no yellow one is large: the bigger of the yellow ones, if one is."""
    np = read_claims(phrase).head
    if not np.sizes or len(np.sizes) != 1:
        return None
    alike = [o for o in scene.objects if o.id != exclude and (not np.kinds or o.kind in np.kinds)
             and (not np.colors or o.color in np.colors)]
    if len(alike) < 2:
        return None
    rank = sorted(alike, key=lambda o: _SIZE_RANK.get(o.size, 1), reverse="large" in np.sizes)
    if "medium" in np.sizes or _SIZE_RANK[rank[0].size] == _SIZE_RANK[rank[1].size]:
        return None
    return rank[0].id


def ground_words(ctx: TurnContext, phrase: str) -> list[int]:
    """The objects a phrase names, without asking (a question's landmark, "the back row"): attribute
    words alone are matched directly, anything else goes through the router."""
    phrase = _fill_kind(phrase)
    if not _RELATIONAL.search(phrase):
        found = matching(ctx.scene, phrase)
        if found:
            return [o.id for o in found]
    if _STRUCTURE.search(phrase) and re.search(r"\b(?:tower|stack|pile)\b", phrase):
        top = _structure_top(ctx, PlanRun([]), phrase, set())
        if top is not None:
            return _tower_of(ctx.scene, top)
    route = ctx.router.route(phrase, ctx.scene)
    if route is None:
        return []
    ids = [i for i in route.grounding.referents if i in ctx.scene.ids]
    return ids


def _fill_kind(phrase: str) -> str:
    """'blue' -> 'the blue one', 'big yellow' -> 'the big yellow one': words the grounders read."""
    phrase = phrase.strip()
    if not phrase:
        return phrase
    claims = read_claims(phrase).head
    words = words_of(phrase)
    if not claims.kinds and (claims.colors or claims.sizes) and "one" not in words and not _STRUCTURE.search(phrase):
        phrase = f"{phrase} one"
    if not re.match(r"^(?:the|a|an|this|that|these|those|my|your)\b", phrase) and not phrase.startswith("block "):
        phrase = f"the {phrase}"
    return phrase


def _ground_set(ctx: TurnContext, run: PlanRun, i: int, step: Step, prefix: str) -> list[int] | Reply:
    """The objects a plural names ("all the red blocks", "the two mugs", "the tower on the right", "them")."""
    scene = ctx.scene
    phrase = step.target
    if phrase is None:
        ids = _previous_targets(run, i) or list(ctx.st.last_plan_objects)
        wanted = step.count or (2 if step.pronoun in ("them", "those", "these") else 0)
        if len(ids) < wanted:  # "put both of them back" after two commands that moved one each
            ids = recently_moved(ctx, wanted)
        if not ids:
            return ctx.reply(f"{prefix}Which objects do you mean? Name them, e.g. 'the red blocks'.", Refused("plural"))
    elif re.search(r"\b(?:tower|stack|pile)\b", phrase) and _structure_top(ctx, run, phrase, set()) is not None:
        ids = _tower_of(scene, _structure_top(ctx, run, phrase, set()))
    elif _STRUCTURE.search(phrase) and not re.search(r"\b(?:blocks|ones)\b", phrase):
        route = ctx.router.route(phrase, scene)
        ids = [r for r in (route.grounding.referents if route else ()) if r in scene.ids]
        if len(ids) < 2 and ids:
            ids = _tower_of(scene, ids[0])
    else:
        found = matching(scene, _singular(phrase)) if not _RELATIONAL.search(_strip_ones(phrase)) else None
        if found is None:
            route = ctx.router.route(phrase, scene)
            ids = [r for r in (route.grounding.referents if route else ()) if r in scene.ids]
            if len(ids) < 2 and route is not None:
                probs = route.grounding.probabilities
                top = max(probs.values(), default=0.0)
                ids = [k for k, v in probs.items() if k in scene.ids and v >= 0.5 * top] if top else ids
        else:
            ids = [o.id for o in found]
    if step.rest:
        ids = [k for k in ids if k not in ctx.st.last_plan_objects]
    dest = step.command.destination
    ids = [k for k in ids if scene.by_id(k).kind != "bowl" or step.kind in ("stack", "row")]
    if dest:  # "every ball in the bowl": the bowl is not one of the balls
        words = set(words_of(dest))
        ids = [k for k in ids if not (scene.by_id(k).kind in words and scene.by_id(k).color in words)]
    if not ids:
        return ctx.reply(f"{prefix}I can't find {phrase or 'them'} here. Nothing moved.", Refused("nothing fits"))
    if step.count is not None and len(ids) != step.count:
        names = ", ".join(actions.name(scene.by_id(k)) for k in ids)
        return ctx.reply(f"{prefix}You said {step.count}, but I see {len(ids)} that fit {phrase}: {names}. Which "
                         f"{step.count} do you mean? Nothing moved.", Refused("count mismatch"))
    return ids


def _singular(phrase: str) -> str:
    words = []
    for w in phrase.split():
        if w in ("ones",):
            continue
        if w.endswith("ies") and len(w) > 4:
            w = w[:-3] + "y"
        elif w.endswith("s") and len(w) > 3 and not w.endswith("ss"):
            w = w[:-1]
        words.append(w)
    out = " ".join(words)
    return {"red": "red one", "blue": "blue one", "green": "green one", "yellow": "yellow one"}.get(out.removeprefix("the "), out)


def _strip_ones(phrase: str) -> str:
    return re.sub(r"^(?:the\s+)?", "", phrase)


def _tower_of(scene: Scene, obj_id: int) -> list[int]:
    """The stack `obj_id` stands in, bottom first."""
    obj = scene.by_id(obj_id)
    members = [o for o in scene.objects if math.dist(o.position[:2], obj.position[:2]) < space.ON_XY_MAX]
    return [o.id for o in sorted(members, key=lambda o: o.position[2])]


def _structure_top(ctx: TurnContext, run: PlanRun, phrase: str, exclude: set[int]) -> int | None:
    """"the tower", "that stack", "the green tower": the top block of the structure the words name."""
    scene = ctx.scene
    towers = _towers(scene, exclude)
    if not towers:
        return None
    bare = re.fullmatch(r"(?:the|that|this|my)\s+(?:tower|stack|pile)", phrase.strip())
    if bare:
        built = [k for k in ctx.st.last_plan_objects if k in scene.ids and k not in exclude]
        for tower in towers:
            if built and tower[-1] in built:
                return tower[-1]
        if len(towers) == 1:
            return towers[0][-1]
    if re.search(r"\b(?:tallest|highest|biggest|largest|tall|taller|high|higher)\b", phrase):
        return max(towers, key=lambda t: (len(t), scene.by_id(t[-1]).position[2]))[-1]
    if re.search(r"\b(?:shortest|smallest|lowest)\b", phrase):
        return min(towers, key=lambda t: (len(t), scene.by_id(t[-1]).position[2]))[-1]
    colours = read_claims(phrase).head.colors
    if colours:
        fits = [t for t in towers if all(scene.by_id(k).color in colours for k in t)] or \
            [t for t in towers if any(scene.by_id(k).color in colours for k in t)]
        if len(fits) == 1:
            return fits[0][-1]
    kinds = read_claims(phrase).head.kinds  # "the lego stack", "the cup tower"
    if kinds:
        fits = [t for t in towers if all(scene.by_id(k).kind in kinds for k in t)]
        if len(fits) == 1:
            return fits[0][-1]
    if re.search(r"\bother\b", phrase):
        used = set(ctx.st.last_plan_objects) | {ctx.st.last_referent}
        others = [t for t in towers if not used & set(t)]
        if len(others) == 1:
            return others[0][-1]
    route = ctx.router.route(phrase, scene)
    ids = [r for r in (route.grounding.referents if route else ()) if r in scene.ids and r not in exclude]
    if ids:
        return max(ids, key=lambda k: scene.by_id(k).position[2])
    return None


def _towers(scene: Scene, exclude: set[int]) -> list[list[int]]:
    """Every stack of two or more objects on the table, bottom first (not counting `exclude`)."""
    seen, out = set(), []
    for o in sorted(scene.objects, key=lambda o: o.position[2]):
        if o.id in seen or o.id in exclude or not _on_table(o):
            continue
        tower = [k for k in _tower_of(scene, o.id) if k not in exclude]
        seen.update(tower)
        if len(tower) > 1:
            out.append(tower)
    return out


def _on_table(obj) -> bool:
    return obj.position[2] - obj.height / 2 < 0.01


# ----- steps into moves ------------------------------------------------------------------------------


def _moves(ctx: TurnContext, run: PlanRun) -> list[Move] | Reply:
    scene, st = ctx.scene, ctx.st
    out: list[Move] = []
    tops: dict[Any, int] = {}  # a landmark (or ("built", step)) stacked on earlier in this plan -> its top now
    laid = scene  # the table as this plan's rows will leave it
    for i, step in enumerate(run.steps):
        f = run.found
        objs = f.get((i, "set")) or ([f[(i, "target")]] if (i, "target") in f else []) or \
            [f[(i, f"level{j}")] for j in range(len(step.order)) if (i, f"level{j}") in f]
        cmd = step.command
        if step.kind == "pick":
            out.extend(Move(o, ("hold",)) for o in objs)
        elif step.kind == "put_down":
            if ctx.held is not None or out:
                out.append(Move(out[-1].obj if out else ctx.held, ("down",)))
        elif step.kind == "give":
            out.extend(Move(o, ("give",)) for o in objs)
        elif step.kind == "put_back":
            out.extend(_back_in_turn(ctx, objs))
        elif step.kind == "swap":
            a, b = (objs[0], objs[1]) if step.plural else (f[(i, "target")], f[(i, "other")])
            out.extend([Move(a, ("aside", b)), Move(b, ("pose_of", a)), Move(a, ("pose_of", b))])
        elif step.kind == "stack":
            order = sorted(objs, key=lambda k: (-_SIZE_RANK.get(scene.by_id(k).size, 1), -scene.by_id(k).radius,
                                                scene.by_id(k).position[2]))
            if step.largest_on_top:
                order.reverse()
            if step.target is None and step.order:
                order = list(dict.fromkeys(objs))  # each level grounded on its own, bottom first
            elif step.order and len(step.order) <= len(objs):
                said = _said_order(ctx, objs, step)
                if said is None:
                    return ctx.reply("I couldn't tell which block you meant at each level of the tower. Nothing moved.",
                                     Refused("stack order"))
                order = said + [k for k in order if k not in said]
            base = order[0]
            if (i, "base") in f:
                out.append(Move(order[0], ("on", f[(i, "base")])))
            for below, above in zip(order, order[1:]):
                out.append(Move(above, ("on", below)))
            tops[("built", i)] = order[-1]
            if not out:
                return ctx.reply(f"A tower needs two or more objects; I found only {actions.name(scene.by_id(base))}.",
                                 Refused("too few"))
        elif step.kind == "row" and step.region == "apart":
            tower = sorted(objs, key=lambda k: -scene.by_id(k).position[2])
            out.extend(Move(k, ("table_near", tower[-1])) for k in tower[:-1])
        elif step.kind == "row" and (i, "landmarks") in f:
            marks = [k for k in f[(i, "landmarks")] if k not in objs]
            out.extend(Move(k, ("xy", xy, None)) for k, xy in rows.beside(scene, objs, marks,
                                                                           step.command.relation or "behind"))
        elif step.kind == "row":
            spots = layouts.row_spots(laid, objs, step.region or "front")
            out.extend(Move(k, ("row", xy)) for k, xy in spots)
            # a later row of the same command is laid round this one, where its blocks will stand
            where = dict(spots)
            laid = laid.with_objects(tuple(o.moved((*where[o.id], o.height / 2)) if o.id in where else o
                                           for o in laid.objects))
        elif step.kind == "same":
            last = st.last_move
            if not last:
                return ctx.reply("Do the same as what? I haven't moved anything yet.", Refused("nothing to repeat"))
            how = last["how"]
            out.extend(Move(o, how) for o in objs)
        else:  # move
            dest = f.get((i, "destination"))
            if cmd.relation in ("on", "in") and isinstance(dest, tuple) and dest[0] == "same colour":
                for o in objs:
                    obj = scene.by_id(o)
                    fits = [x for x in scene.objects if x.id != o and x.color == obj.color and
                            (not dest[1] or x.kind in words_of(_singular(dest[1])))]
                    if len(fits) == 1:
                        out.append(Move(o, ("on", fits[0].id)))
                    elif len(fits) > 1:
                        return ctx.reply(f"I can't tell which {dest[1] or 'object'} is the same colour as "
                                         f"{actions.name(obj)}. Nothing moved.", Refused("nothing fits"))
                if not out:
                    return ctx.reply(f"No {dest[1] or 'object'} has the colour of any of them. Nothing moved.",
                                     Refused("nothing fits"))
            elif cmd.relation in ("on", "in") and isinstance(dest, tuple) and dest[0] == "group":
                out.extend(Move(o, ("group", dest[1])) for o in objs)
            elif cmd.relation == "end":
                out.extend(Move(o, ("end", tuple(f[(i, "row")]), step.region)) for o in objs)
            elif cmd.relation == "where":
                other = f[(i, "other")]
                start = ctx.st.start_positions.get(other) if step.rest else None
                out.extend(Move(o, ("xy", tuple(start[:2]), None) if start else ("pose_of", other)) for o in objs)
            elif cmd.relation in ("on", "in") and isinstance(dest, tuple) and dest[0] == "built":
                below = tops.get(dest)
                if below is None:
                    return ctx.reply("I can't tell which tower you mean. Nothing moved.", Refused("nothing fits"))
                for o in objs:
                    out.append(Move(o, ("on", below)))
                    below = o
                tops[dest] = below
            elif cmd.relation in ("on", "in"):
                container = scene.by_id(dest).kind == "bowl"
                below = tops.get(dest, dest)  # "the purple one and then the orange one on the other tower"
                for o in objs:
                    out.append(Move(o, ("on", below)))
                    below = dest if container else o
                if not container:
                    tops[dest] = below
            elif cmd.relation == "between":
                out.extend(Move(o, ("between", f[(i, "pair0")], f[(i, "pair1")])) for o in objs)
            elif cmd.relation in ("next to", "left of", "right of", "in front of", "behind"):
                out.extend(Move(o, ("by", cmd.relation, dest)) for o in objs)
            elif cmd.relation == "table":
                out.extend(Move(o, ("down",)) for o in objs)
            elif cmd.relation == "region":
                frame = "robot" if cmd.region_frame == "your" else "user" if cmd.region_frame == "my" else None
                out.extend(Move(o, ("region", cmd.region or "middle", frame)) for o in objs)
            else:
                return ctx.reply(f"Where should I put {actions.name(scene.by_id(objs[0]))}? Nothing moved.",
                                 Refused("no destination"))
    return out


def _back_in_turn(ctx: TurnContext, objs: list[int]) -> list[Move]:
    """Put-back moves in an order that frees each spot before it is needed: an object whose old spot
    another of them now holds goes after that one; two that took each other's spots (a swap) need
    one of them aside first."""
    scene, origins = ctx.scene, ctx.st.origins
    left, out = [k for k in objs if k in scene.ids], []

    def blocker(k: int) -> int | None:
        if k not in origins:
            return None
        spot = origins[k][0][:2]
        return next((b for b in left if b != k and math.dist(scene.by_id(b).position[:2], spot) <
                     scene.by_id(b).radius + scene.by_id(k).radius), None)

    while left:
        free = next((k for k in left if blocker(k) is None), None)
        if free is None:  # a cycle: the first one waits aside until its spot is free
            k = left[0]
            out.append(Move(k, ("aside_back", blocker(k))))
            left.remove(k)
            left.append(k)
            free = next((j for j in left if j != k and blocker(j) in (None, k)), None)
            if free is None:
                break
        out.append(Move(free, ("back",)))
        left.remove(free)
    seen = {m.obj for m in out if m.how[0] == "back"}
    return out + [Move(k, ("back",)) for k in objs if k not in seen and k in scene.ids]


def _said_order(ctx: TurnContext, objs: list[int], step: Step) -> list[int] | None:
    """The stack's members in the order the words named them ("the one nearest me", "the middle one", ...)."""
    scene = ctx.scene
    kind = scene.by_id(objs[0]).kind
    left, out = list(objs), []
    for phrase in step.order:
        words = re.sub(r"\bone\b", f"{kind}", _fill_kind(phrase))
        route = ctx.router.route(words, scene)
        probs = dict(route.grounding.probabilities) if route is not None else {}
        for r in (route.grounding.referents if route is not None else ()):
            probs[r] = probs.get(r, 0.0) + 1.0
        best = max(left, key=lambda k: (probs.get(k, 0.0), -k)) if left else None
        if best is None or probs.get(best, 0.0) <= 0.0:
            return None
        out.append(best)
        left.remove(best)
    return out


# ----- running ---------------------------------------------------------------------------------------


def _run(ctx: TurnContext, run: PlanRun, prefix: str) -> Reply:
    st = ctx.st
    st.clear_question()
    moves = _moves(ctx, run)
    if isinstance(moves, Reply):
        return moves
    if not moves:
        return ctx.reply(f"{prefix}There's nothing to do.", Refused("empty plan"))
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
    for n, move in enumerate(moves):
        got = _do_move(ctx, move, first=move.obj not in moved)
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
                what = (f"{kept}Then I stopped: {got} I did {n} of {len(moves)} moves; the {left} left are not done"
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


def note_origin(st: Any, obj_id: int, origin: tuple) -> None:
    """Where `obj_id` stood before the move now starting; the newest last ("put both of them back")."""
    st.origins.pop(obj_id, None)
    st.origins[obj_id] = origin


def recently_moved(ctx: TurnContext, n: int) -> list[int]:
    """The `n` objects moved last (oldest first), across commands."""
    return [k for k in ctx.st.origins if k in ctx.scene.ids][-n:]


def origin_of(scene: Scene, obj_id: int) -> tuple[tuple[float, float, float], int | None]:
    """Where `obj_id` stands now and what it stands on (for "put it back")."""
    support = next((o.id for o in scene.objects if o.id != obj_id and obj_id in resting_ids(scene, o.id)), None)
    return scene.by_id(obj_id).position, support


def _do_move(ctx: TurnContext, move: Move, first: bool = True) -> tuple[int, str] | str:
    """Pick `move.obj` (unless held) and place it; (sim steps, sentence) or the failure's sentence
    (with the world as it was before this move). `first`: the plan has not moved it yet, so where
    it stands now is where "put it back" returns it (a swap's stop aside is no place to go back to)."""
    sim, st = ctx.sim, ctx.st
    scene = ctx.scene
    obj = scene.by_id(move.obj)
    kind = move.how[0]
    picked = 0
    saved = dict(st.origins)  # a move that fails leaves no trace in "where it was"
    if ctx.held != move.obj:
        if kind not in ("back", "aside_back") and first:
            note_origin(st, move.obj, origin_of(scene, move.obj))
        got = actions.pick(sim, scene, move.obj)
        ctx.changed()
        if not got.ok:
            st.origins = saved
            return got.text.replace(" Nothing changed.", "")
        ctx.events.extend(got.events)
        st.picked_from[move.obj] = obj.position
        picked, scene = 1, ctx.scene
    if kind == "hold":
        st.last_pick_turn = st.turn + 1
        return picked, f"I picked up {actions.name(obj)}."
    done = _place(ctx, scene, move)
    ctx.changed()
    if not done.ok:
        if picked:
            sim.undo()
            ctx.changed()
            ctx.events.append(Undone(1))
            st.origins = saved
        return done.text.replace(" Nothing changed.", "")
    ctx.events.extend(done.events)
    return picked + done.n_actions, done.text


def _place(ctx: TurnContext, scene: Scene, move: Move) -> actions.Done:
    sim, obj_id, how = ctx.sim, move.obj, move.how
    obj = scene.by_id(obj_id)
    kind = how[0]
    if kind == "on":
        return actions.place_on(sim, scene, obj_id, how[1])
    if kind == "by":
        return actions.place_by(sim, scene, obj_id, how[1], how[2], scene.user, ctx.frame)
    if kind == "between":
        a, b = scene.by_id(how[1]), scene.by_id(how[2])
        return actions.place_at(sim, scene, obj_id, placement.between(scene, obj, a, b),
                                f"down between {actions.name(a)} and {actions.name(b)}")
    if kind == "region":
        frame = how[2] if how[2] is not None else ctx.frame
        where = "down in the middle" if how[1] in ("middle", "centre", "center") else f"down on the {how[1]}"
        return actions.place_at(sim, scene, obj_id, placement.region(scene, obj, how[1], scene.user, frame), where)
    if kind == "give":  # the person's edge of the reach, then anywhere in the front region
        spots = handover.spots(scene, obj, scene.user)
        spots += [xy for xy in placement.region(scene, obj, "front", scene.user, None) if xy not in spots]
        return actions.place_at(sim, scene, obj_id, spots, "down in front of you, within your reach")
    if kind == "down":
        origin = ctx.st.picked_from.get(obj_id, obj.position)
        return actions.place_at(sim, scene, obj_id, placement.near(scene, obj, origin[:2]), "down")
    if kind == "table_near":  # beside the tower it came from
        base = scene.by_id(how[1])
        spots = placement.beside(scene, obj, base, "next to", scene.user, None) or \
            placement.near(scene, obj, base.position[:2], max_radius=0.3)
        return actions.place_at(sim, scene, obj_id, spots, "down on the table")
    if kind == "xy":
        spots = [how[1]] + placement.near(scene, obj, how[1], max_radius=0.1)
        return actions.place_at(sim, scene, obj_id, spots, "down in the row")
    if kind == "row":  # a spot layouts.row_spots checked ahead; only a hair off it keeps the line
        spots = [how[1]] + placement.near(scene, obj, how[1], max_radius=space.RING_STEP)
        return actions.place_at(sim, scene, obj_id, spots, "down in the row")
    if kind == "back":
        origin = ctx.st.origins.get(obj_id)
        if origin is None:
            return actions.Done(f"I don't know where {actions.name(obj)} was before; it hasn't moved since the start.",
                                (Refused("no origin"),), ok=False)
        return _to_pose(sim, scene, obj_id, origin, "back where it was")
    if kind == "aside_back":  # not back onto the spot it just left: another one goes back there
        other = scene.by_id(how[1])
        vacated = ctx.st.picked_from.get(obj_id, obj.position)[:2]
        ring = space.spots_near(scene, obj, other.position[:2], 4 * placement.MAX_TRIES, max_radius=0.3,
                                fits=room.fits_tiers(scene, obj))  # the nearest few are all too close: look wider
        spots = [s for s in ring if math.dist(s, vacated) > 0.08 and math.dist(s, other.position[:2]) > 0.08]
        return actions.place_at(sim, scene, obj_id, spots[:placement.MAX_TRIES], "aside for a moment")
    if kind == "aside":  # a swap's first object waits where both places stay usable (chatbot/dialog/layouts.py)
        other = scene.by_id(how[1])
        spots = layouts.park_spots(scene.with_objects(tuple(o.moved(ctx.st.origins[obj_id][0]) if o.id == obj_id else o
                                                            for o in scene.objects)), obj_id, other.id,
                                   placement.MAX_TRIES) or \
            [s for s in placement.near(scene, obj, other.position[:2], max_radius=0.3)
             if math.dist(s, other.position[:2]) > 0.08 and math.dist(s, ctx.st.origins[obj_id][0][:2]) > 0.06]
        return actions.place_at(sim, scene, obj_id, list(dict.fromkeys(spots)), "aside for a moment")
    if kind == "group":  # a free spot touching the group
        members = [scene.by_id(k) for k in how[1] if k in scene.ids and k != obj_id]
        cx = sum(m.position[0] for m in members) / len(members)
        cy = sum(m.position[1] for m in members) / len(members)
        ring = space.spots_near(scene, obj, (cx, cy), 60, max_radius=0.25)
        touching = [xy for xy in ring if min(math.dist(xy, m.position[:2]) - m.radius for m in members)
                    < obj.radius + space.CLEARANCE + GROUP_TOUCH]
        return actions.place_at(sim, scene, obj_id, touching[:placement.MAX_TRIES], "down with the group")
    if kind == "end":
        return actions.place_at(sim, scene, obj_id, _row_end(scene, obj, how[1], how[2]), "down at the end of the row")
    if kind == "pose_of":
        origin = ctx.st.origins.get(how[1]) or (ctx.st.start_positions.get(how[1]), None)
        if origin[0] is None:
            return actions.Done(f"I don't know where {actions.name(scene.by_id(how[1]))} was.", (Refused("no origin"),),
                                ok=False)
        return _to_pose(sim, scene, obj_id, origin, f"where {actions.name(scene.by_id(how[1]))} was")
    raise ValueError(f"unknown move {how!r}")


def _row_end(scene: Scene, obj, row: tuple[int, ...], side: str | None) -> list[tuple[float, float]]:
    """The spot that extends a row by one, in its own spacing, at the end the words name (the user's
    left / right / near / far), else at whichever end has room."""
    members = [scene.by_id(k) for k in row if k in scene.ids and k != obj.id]
    (ax, ay), (bx, by) = members[0].position[:2], members[-1].position[:2]
    dx, dy = bx - ax, by - ay
    length = math.hypot(dx, dy) or 1.0
    ux, uy = dx / length, dy / length
    along = sorted(members, key=lambda m: m.position[0] * ux + m.position[1] * uy)
    gaps = [math.dist(a.position[:2], b.position[:2]) for a, b in zip(along, along[1:])]
    step = sorted(gaps)[len(gaps) // 2] if gaps else 0.08
    ends = [(along[-1], (ux, uy)), (along[0], (-ux, -uy))]
    if side in ("left", "right", "near", "far", "front", "back"):
        direction = {"near": "front", "far": "back"}.get(side, side)
        ends.sort(key=lambda e: -space.axis_value(e[0], direction, scene.user))
    spots = []
    for end, (vx, vy) in ends:
        xy = (end.position[0] + vx * step, end.position[1] + vy * step)
        spots.extend([xy] + [s for s in placement.near(scene, obj, xy, max_radius=0.03) if s != xy])
        if side:
            break
    return spots[:placement.MAX_TRIES]


def _to_pose(sim: Any, scene: Scene, obj_id: int, origin: tuple, words: str) -> actions.Done:
    """Back onto what it stood on (a tower position), or onto the table at its old spot."""
    xyz, support = origin
    if support is not None and support in scene.ids:
        top = [k for k in resting_ids(scene, support) if k != obj_id]
        if not top:
            done = actions.place_on(sim, scene, obj_id, support)
            if done.ok:
                return actions.Done(done.text.replace(" on ", f" {words}, on ", 1), done.events, done.n_actions,
                                    True, done.highlight, done.summary)
            return done
    obj = scene.by_id(obj_id)
    done = actions.place_at(sim, scene, obj_id, placement.near(scene, obj, xyz[:2], exact_first=True), words)
    pos = next((e.position for e in done.events if isinstance(e, Placed)), None) if done.ok else None
    if pos and math.dist(pos[:2], xyz[:2]) > space.MOVED_TOLERANCE:
        done = actions.Done(done.text.replace(words, f"down near {words.removeprefix('back ')} (that spot is taken)"),
                            done.events, done.n_actions, True, done.highlight, done.summary)
    return done


__all__ = ["ANNOUNCE_AT", "Move", "PlanRun", "ask_where", "ground_words", "note_origin", "origin_of", "recently_moved",
           "resume", "start"]
