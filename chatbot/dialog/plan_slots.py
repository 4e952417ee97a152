"""Grounding the phrases of a plan's steps: each step's roles (what it moves, where to, the pair it goes
between, a tower's levels) and the object or objects each names, asking through the find stage where a
phrase is ambiguous. Pronouns and "the other one" read from the plan's earlier steps."""

from __future__ import annotations

import math
import re
from typing import Any

from chatbot.clarify.claims import read_claims
from chatbot.dialog import actions, finding
from chatbot.dialog.context import TurnContext
from chatbot.dialog.events import Refused
from chatbot.dialog.finding import find
from chatbot.dialog.plan_state import PlanRun, recently_moved
from chatbot.dialog.reply import Reply
from chatbot.dialog.scene_questions import matching
from chatbot.dialog.state import Pending
from chatbot.dialog.steps import EACH_TOWER, Step
from chatbot.dialog.towers import structure_top, tower_of, towers_on
from grounders.router import words_of
from world import space
from world.scene import SIZE_RANK, Scene

_STRUCTURE = re.compile(r"\b(?:tower|stack|pile|row|line|column|group|cluster|bunch)\b", re.I)
_SAME_COLOUR = re.compile(r"\b(?:of\s+)?the\s+same\s+colou?r\b", re.I)
_RELATIONAL = re.compile(r"\b(?:on|in|at|of|near|next|beside|left|right|front|behind|back|between|closest|nearest|"
                         r"farthest|furthest|far|middle|top|bottom|row|column|tower|stack|group|first|second|third|last)\b")


_COMMAND_WORDS = frozenset("put place set move stack pick up take grab give hand pass bring lift drop lay swap switch "
                           "line make build return point show then and after that it them me down back".split())


def unknown_words(ctx: TurnContext, said: str) -> str:
    """' (I don't know the word 'wiggle')' for the words of an unread step no reader knows, else ''."""
    known = finding.known_words(ctx) | _COMMAND_WORDS  # what the grounders read, the labels, the verbs
    unknown = [w for w in dict.fromkeys(words_of(said)) if w not in known and not w.isdigit()]
    if not unknown:
        return ""
    return f" (I don't know the word{'s' if len(unknown) > 1 else ''} {', '.join(repr(w) for w in unknown[:3])})"



def roles(step: Step) -> list[str]:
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
                                                                  "in front of", "behind") and not step.each_on:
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


def ground_slot(ctx: TurnContext, run: PlanRun, i: int, step: Step, role: str, p: Pending, prefix: str) -> Any:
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
            if step.kind in ("move", "give", "put_back", "same") and ctx.held is not None:
                return ctx.held
            if step.pronoun in ("that one", "that", "this one", "this") and st.last_shown in scene.ids:
                return st.last_shown  # "which ball is closest to the teddy?" ... "pop that one in the bowl"
            if st.last_referent is not None and st.last_referent in scene.ids:
                return st.last_referent
            return ctx.reply(f"{prefix}I don't know what '{step.pronoun}' is yet; name the object.",
                             Refused("unknown pronoun"))
        p.target = None
        other = _OTHER_OF.match(step.target or "")
        if other:  # "red on the mug, other red on the blue block": the one of that kind the plan has not named
            got = _other_of(ctx, run, i, other.group("rest"))
            if got is not None:
                return got
        phrase = _borrow_kind(ctx, run, i, step.target)
        if step.kind == "pick" and step.other and phrase:  # "take the green block off the red one"
            alone = matching(scene, fill_kind(phrase)) if not _RELATIONAL.search(phrase) else None
            if alone is not None and len(alone) > 1:  # several green blocks: the one on the red one
                under = [scene.by_id(k) for k in ground_words(ctx, step.other) if k in scene.ids]
                on = [o.id for o in alone if any(space.relation_holds("on", o, u, scene.user) for u in under)]
                if len(on) == 1:
                    return on[0]
                phrase = f"{phrase} on {step.other}"
        return _find_one(ctx, phrase, p, "target", prefix)
    if role == "landmarks":  # a row's landmarks: "the two cans", "the bowl"
        pair = _plural_pair(ctx, step.other, None)
        if pair is not None:
            return list(pair)
        one = _find_one(ctx, step.other, p, "destination", prefix)
        return one if isinstance(one, Reply) else [one]
    if role == "other" and step.kind == "move" and (step.other or "") in ("it", "that", "that one"):
        # "take the blue one out and put the black one where it was": what the step before moved; with no
        # step before, the object itself ("put the mug where it was": back)
        before = [k for k in _previous_targets(run, i) if k != run.found.get((i, "target"))]
        return before[-1] if before else run.found.get((i, "target"))
    if role == "other":  # "swap the yellow lego with the blue one": the blue lego
        return _find_one(ctx, _borrow_kind(ctx, run, i, step.other, run.found.get((i, "target"))), p, "target", prefix)
    if role.startswith("level"):
        return _find_one(ctx, step.order[int(role[5:])], p, "target", prefix)
    if role == "base":  # the block a said-order tower goes on ("on the orange block", "onto the left tower")
        top = structure_top(ctx, step.other, set()) if _STRUCTURE.search(step.other) else None
        return top if top is not None else _find_one(ctx, step.other, p, "destination", prefix, _prior(run, i))
    if role == "row":
        ids = [k for k in ground_words(ctx, step.command.destination or "") if k != run.found.get((i, "target"))]
        if len(ids) >= 2:
            return ids
        stood, spacing = _row_as_it_stood(ctx, step.command.destination or "")
        ids = [k for k in stood if k != run.found.get((i, "target"))]
        if len(ids) < 2:
            return ctx.reply(f"{prefix}I can't find {step.command.destination} here. Nothing moved.", Refused("nothing fits"))
        return ("stood", ids, spacing)  # extended in the row's own spacing, not the gaps its leavers made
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
    facing = _opposite_landmark(run, i, dest)
    if facing is not None:  # "the can on the left of the bottle, the duck on the right of it": of the bottle
        return facing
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
    if _STRUCTURE.search(_head_words(dest)) or re.match(r"(?:the\s+)?(?:very\s+)?top\b", dest):  # not "the red block at the left end of the row": a block in one
        top = structure_top(ctx, dest, exclude={p.target} if p.target is not None else set())
        if top is not None:
            return top
    several = plural_landmark(ctx.scene, dest, p.target)
    if several is not None:
        return several
    other = _OTHER_OF.match(dest)
    if other:  # "put A on the left red one and B on the other red one": the red one not used yet
        got = _other_of(ctx, run, i, other.group("rest"), moving=p.target)
        if got is not None:
            return got
    return _find_one(ctx, _noun_said_before(ctx, run, i, dest), p, "destination", prefix, _prior(run, i))


_OPPOSITE_SIDES = {("left of", "right of"), ("right of", "left of"), ("in front of", "behind"), ("behind", "in front of")}


def _opposite_landmark(run: PlanRun, i: int, dest: str) -> int | None:
    """'it' said as the landmark of the side opposite the one the step before used: that step's landmark."""
    if dest not in ("it", "that", "that one") or i == 0:
        return None
    before, now = run.steps[i - 1], run.steps[i]
    if (before.command.relation, now.command.relation) not in _OPPOSITE_SIDES:
        return None
    got = run.found.get((i - 1, "destination"))
    return got if isinstance(got, int) else None


_HEAD_END = re.compile(r"\s(?:at|in|on|of|from|near|next|by|beside|behind|between|under|over|above|below|"
                       r"that|which|closest|nearest|farthest|furthest)\s")


def _head_words(phrase: str) -> str:
    """The words before the first relation: "the red block" of "the red block at the end of the row"."""
    said = f" {phrase} "
    cut = _HEAD_END.search(said, 1)
    return said[:cut.start()] if cut else phrase


# "the white one", "the other big one": a destination named by its looks, its noun left out
_ONE_DEST = re.compile(r"^(?P<head>(?:the|that)\s+(?:[a-z]+\s+){1,2})one$")


def _noun_said_before(ctx: TurnContext, run: PlanRun, i: int, dest: str) -> str:
    """'the white one' after a step that went 'in the blue bowl' is the white bowl, where the table
    has one ("the red ball in the blue bowl and the rest in the white one": not the white mug); else
    the words as said."""
    m = _ONE_DEST.match(dest)
    before = run.steps[i - 1] if i else None
    if not m or before is None or before.kind != "move" or before.command.relation != run.steps[i].command.relation:
        return dest
    said = (before.command.destination or "").split()
    if not said or said[-1] in ("one", "ones", "it", "them") or not said[-1].isalpha():
        return dest
    named = f"{m.group('head').strip()} {said[-1]}"
    return named if ground_words(ctx, named) else dest


_PLURAL_HEAD = re.compile(r"^(?:(?:the|those|these|all\s+the|both(?:\s+of)?\s+the|the\s+(?:two|three|four|2|3|4))\s+)?"
                          r"(?P<body>(?:\w+\s+){0,3}?(?:ones|blocks|cubes|boxes|mugs|cups|cans|bottles|bowls|balls|ducks|"
                          r"teddies|teddys|legos|bricks|reds|blues|greens|yellows))$")


def plural_landmark(scene: Scene, dest: str, moving: int | None) -> int | tuple | None:
    """A destination that names several objects by their looks ("the green ones", "those red blocks"):
    the top of the tower they make when they are one stack, else ("group", ids), the free spots
    touching them; None when the words name one object or fewer than two fit."""
    m = _PLURAL_HEAD.match(dest.strip())
    if not m:
        return None
    found = matching(scene, singular("the " + m.group("body")))
    ids = [o.id for o in found or () if o.id != moving]
    if len(ids) < 2:
        return None
    tower = tower_of(scene, ids[0])
    if set(ids) <= set(tower) and moving not in tower:
        return tower[-1]
    return ("group", tuple(ids))


def _row_as_it_stood(ctx: TurnContext, phrase: str) -> tuple[list[int], float | None]:
    """The row `phrase` named on the table as it stood at the start, less the members that have left their
    spot since ("the end of the row" after every other block of it went onto a tower: what is left of it),
    and the row's spacing then (the median gap between neighbours; None when it held under two)."""
    start = ctx.st.start_positions
    if not start or not phrase:
        return [], None
    scene = ctx.scene
    then = scene.with_objects(tuple(o.moved(start[o.id]) if o.id in start else o for o in scene.objects))
    route = ctx.router.route(fill_kind(phrase), then)
    ids = [k for k in (route.grounding.referents if route else ()) if k in scene.ids]
    if len(ids) < 2:
        return [], None
    (ax, ay), (bx, by) = start[ids[0]][:2], start[ids[-1]][:2]
    along = sorted(ids, key=lambda k: start[k][0] * (bx - ax) + start[k][1] * (by - ay))
    gaps = sorted(math.dist(start[a][:2], start[b][:2]) for a, b in zip(along, along[1:]))
    stayed = [k for k in ids if math.dist(scene.by_id(k).position, start[k]) < space.MOVED_TOLERANCE]
    return stayed, gaps[len(gaps) // 2]


def _last_destination(ctx: TurnContext, run: PlanRun, i: int) -> int | None:
    """The landmark an earlier step of this plan, or else the last command, put something on or by."""
    for j in range(i - 1, -1, -1):
        got = run.found.get((j, "destination"))
        if isinstance(got, int):
            return got
    how = (ctx.st.last_move or {}).get("how", ())
    landmark = how[1] if how[:1] == ("on",) else how[2] if how[:1] == ("by",) else None
    return landmark if isinstance(landmark, int) and landmark in ctx.scene.ids else None


_OTHER_OF = re.compile(r"^(?:the\s+)?other\s+(?!one$|ones$)(?P<rest>.+)$")


def _other_of(ctx: TurnContext, run: PlanRun, i: int, rest: str, moving: int | None = None) -> int | None:
    """The one object `rest` ("yellow", "red block") describes that this plan's earlier steps did not name,
    of the kind they moved when `rest` names no kind; None when not exactly one fits."""
    found = matching(ctx.scene, fill_kind(rest))
    if not found:
        return None
    prior = set(_prior(run, i))
    left = [o for o in found if o.id not in prior and o.id != moving]
    before = [k for k in _previous_targets(run, i) if k in ctx.scene.ids]
    if before and not read_claims(rest).head.kinds and moving is None:
        left = [o for o in left if o.kind == ctx.scene.by_id(before[-1]).kind] or left
    return left[0].id if len(left) == 1 and prior else None


def _borrow_kind(ctx: TurnContext, run: PlanRun, i: int, phrase: str | None, beside: Any = None) -> str | None:
    """'the big one' after 'the little duck' in the same command: the big duck. `beside`: the object the
    same step named first (a swap's first object), which the phrase borrows from before earlier steps."""
    if not phrase or read_claims(phrase).head.kinds:
        return phrase
    head = read_claims(phrase).head
    bare = not re.search(r"\bone\b", phrase) and bool(head.colors or head.sizes) and not _STRUCTURE.search(phrase) \
        and len(phrase.split()) <= 4
    if not bare and not re.search(r"\bone\b", phrase):
        return phrase
    before = [beside] if isinstance(beside, int) else _previous_targets(run, i)
    if not before or before[-1] not in ctx.scene.ids:
        return phrase
    kind = ctx.scene.by_id(before[-1]).kind
    noun = "teddy bear" if kind == "teddy" else kind
    if bare:  # "small red on the blue block, green on the small red": a colour alone, of the kind just moved
        said = fill_kind(f"{phrase} {noun}")
        return said if matching(ctx.scene, said) else phrase
    return re.sub(r"\bone\b", noun, phrase, count=1)


def _plural_pair(ctx: TurnContext, phrase: str, moving: int | None) -> tuple[int, int] | None:
    """The two objects 'the two mugs' / 'both cans' names, when exactly two fit."""
    m = re.match(r"^(?:the\s+two|both(?:\s+of\s+the)?|the\s+2)\s+(?P<rest>.+)$", phrase.strip())
    if not m:
        return None
    found = matching(ctx.scene, singular("the " + m.group("rest")))
    ids = [o.id for o in found or () if o.id != moving]
    return (ids[0], ids[1]) if len(ids) == 2 else None


def _prior(run: PlanRun, i: int, roles: tuple[str, ...] | None = None) -> tuple[int, ...]:
    """The objects the plan's earlier steps named (in `roles` only, when given)."""
    out: list[int] = []
    for (j, role), got in run.found.items():
        if j < i and (roles is None or role in roles):
            out.extend(got if isinstance(got, (list, tuple)) and all(isinstance(g, int) for g in got) else
                       [got] if isinstance(got, int) else [])
    return tuple(out)


def _find_one(ctx: TurnContext, phrase: str | None, p: Pending, role: str, prefix: str,
              prior: tuple[int, ...] = ()) -> int | Reply:
    """A phrase that names one object: attribute words alone ("blue", "the big red") are read directly
    when they fit one object; anything else goes to the find stage (which may ask)."""
    phrase = fill_kind(phrase or "")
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
    rank = sorted(alike, key=lambda o: SIZE_RANK.get(o.size, 1), reverse="large" in np.sizes)
    if "medium" in np.sizes or SIZE_RANK[rank[0].size] == SIZE_RANK[rank[1].size]:
        return None
    return rank[0].id


def ground_words(ctx: TurnContext, phrase: str) -> list[int]:
    """The objects a phrase names, without asking (a question's landmark, "the back row"): attribute
    words alone are matched directly, anything else goes through the router."""
    phrase = fill_kind(phrase)
    if not _RELATIONAL.search(phrase):
        found = matching(ctx.scene, phrase)
        if found:
            return [o.id for o in found]
    if _STRUCTURE.search(phrase) and re.search(r"\b(?:tower|stack|pile)\b", phrase):
        top = structure_top(ctx, phrase, set())
        if top is not None:
            return tower_of(ctx.scene, top)
    route = ctx.router.route(phrase, ctx.scene)
    if route is None:
        return []
    ids = [i for i in route.grounding.referents if i in ctx.scene.ids]
    return ids


def fill_kind(phrase: str) -> str:
    """'blue' -> 'the blue one', 'big yellow' -> 'the big yellow one': words the grounders read."""
    phrase = phrase.strip()
    if not phrase:
        return phrase
    claims = read_claims(phrase).head
    words = words_of(phrase)
    if not claims.kinds and (claims.colors or claims.sizes) and "one" not in words and "ones" not in words \
            and not _STRUCTURE.search(phrase):
        phrase = f"{phrase} one"
    if not re.match(r"^(?:the|a|an|this|that|these|those|my|your)\b", phrase) and not phrase.startswith("block "):
        phrase = f"the {phrase}"
    return phrase


def _ground_set(ctx: TurnContext, run: PlanRun, i: int, step: Step, prefix: str) -> list[int] | Reply:
    """The objects a plural names ("all the red blocks", "the two mugs", "the tower on the right", "them")."""
    scene = ctx.scene
    phrase = step.target
    if step.top_n and phrase == EACH_TOWER:  # "the top block off each tower": every stack's top, tower by tower
        stacks = [t for t in towers_on(scene, set()) if scene.by_id(t[0]).kind != "bowl" and len(t) > step.top_n]
        if not stacks:
            return ctx.reply(f"{prefix}I can't find a tower with more than {step.top_n} "
                             f"{'block' if step.top_n == 1 else 'blocks'} here. Nothing moved.", Refused("nothing fits"))
        return [k for t in stacks for k in t[::-1][:step.top_n]]
    if step.top_n:  # "the top two off the left tower" (off the tower just built when none is named)
        top = structure_top(ctx, phrase or "the tower", set())
        tower = tower_of(scene, top) if top is not None else []
        if len(tower) <= step.top_n:
            return ctx.reply(f"{prefix}I can't find a tower with more than {step.top_n} blocks"
                             f"{' in ' + phrase if phrase else ''}. Nothing moved.", Refused("nothing fits"))
        return tower[::-1][:step.top_n]  # top first: the order they can come off
    if phrase is None and step.pronoun == "everything":  # "put everything back": each object moved so far
        ids = [k for k in ctx.st.origins if k in scene.ids]
        if not ids:
            return ctx.reply(f"{prefix}I haven't moved anything yet, so everything is where it was. Nothing moved.",
                             Refused("nothing moved"))
    elif phrase is None:
        ids = _previous_targets(run, i) or list(ctx.st.last_plan_objects)
        wanted = step.count or (2 if step.pronoun in ("them", "those", "these") else 0)
        if len(ids) < wanted:  # "put both of them back" after two commands that moved one each
            ids = recently_moved(ctx, wanted)
        if not ids:
            return ctx.reply(f"{prefix}Which objects do you mean? Name them, e.g. 'the red blocks'.", Refused("plural"))
    elif re.search(r"\b(?:tower|stack|pile)\b", phrase) and structure_top(ctx, phrase, set()) is not None:
        ids = tower_of(scene, structure_top(ctx, phrase, set()))
    elif _STRUCTURE.search(phrase) and not re.search(r"\b(?:blocks|ones)\b", phrase):
        route = ctx.router.route(phrase, scene)
        ids = [r for r in (route.grounding.referents if route else ()) if r in scene.ids]
        if len(ids) < 2 and ids:
            ids = tower_of(scene, ids[0])
    else:
        found = matching(scene, singular(phrase)) if not _RELATIONAL.search(_strip_ones(phrase)) else None
        if found is None:
            route = ctx.router.route(phrase, scene)
            ids = [r for r in (route.grounding.referents if route else ()) if r in scene.ids]
            if len(ids) < 2 and route is not None:
                probs = route.grounding.probabilities
                top = max(probs.values(), default=0.0)
                ids = [k for k, v in probs.items() if k in scene.ids and v >= 0.5 * top] if top else ids
        else:
            ids = [o.id for o in found]
    if step.rest:  # "the rest": not what this command's earlier steps or the last command moved
        done = set(ctx.st.last_plan_objects) | set(_prior(run, i, ("target", "set")))
        ids = [k for k in ids if k not in done]
        if phrase == "the objects":  # a bare "the rest": of the kinds those were ("the rest" after two blocks)
            kinds = {scene.by_id(k).kind for k in done if k in scene.ids}
            ids = [k for k in ids if not kinds or scene.by_id(k).kind in kinds]
    if step.kind == "put_back" and any(k in ctx.st.origins for k in ids):
        ids = [k for k in ids if k in ctx.st.origins]  # "put the two balls back": the balls that moved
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


def singular(phrase: str) -> str:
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



__all__ = ["fill_kind", "ground_slot", "ground_words", "plural_landmark", "roles", "singular", "unknown_words"]
