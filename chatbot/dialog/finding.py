"""The find stage: the object a phrase or pronoun names, as an id, or a Reply that asks or refuses.

`find` turns "the red cup", "it" or "the other one" into an object id: it grounds the
phrase through the router, drops a grounder's answer of another kind than the words name,
says so when the kind or colour is not on the table, and hands an ambiguous grounding to
the ask stage (chatbot/dialog/asking.py). `find_pair` does the same for "between A and B".
Reads: ctx.scene, ctx.held, ctx.router, ctx.st (last referent and candidates); writes the
grounder and route reason it used into ctx.st, and a 'grounded' event.
"""

from __future__ import annotations

import difflib
import re
from typing import Any

from chatbot.clarify.claims import NounPhrase, kind_of, read_claims
from chatbot.dialog import actions, placement
from chatbot.dialog.asking import clarify
from chatbot.dialog.context import TurnContext
from chatbot.dialog.events import Grounded, Refused
from chatbot.dialog.intent import parse_command
from chatbot.dialog.reply import Reply
from chatbot.dialog.scene_questions import inventory, matching
from chatbot.dialog.state import Pending
from grounders.adcg import checks, destinations, moves
from grounders.base import ADCG, ASKS_DESTINATION
from grounders.normalize import normalize
from grounders.router import (
    COUNT_WORDS,
    ORDINAL_WORDS,
    STRUCTURE_WORDS,
    Route,
    symbolic_words,
    words_of,
)
from world.checks import standing_on

_PLURAL = ("them", "those", "these", "both", "all")
# Where a noun phrase's head ends: "the cup [next to the bear]", "the block [on the left]".
_PHRASE_BREAKS = frozenset("of on in at by to from with near next beside behind left right front between under "
                           "over above below closest nearest farthest that which".split())
_FUNCTION_WORDS = frozenset("the a an this that these those my your its one ones up".split())
# Things a phrase can name that are not objects on the table: what the robot says when asked to move them.
_NOT_OBJECTS = {"table": "The table isn't an object I can handle; name one of the objects on it.",
                **dict.fromkeys(("robot", "arm", "gripper", "yourself", "you"),
                                "That's me, the robot; name an object on the table."),
                **dict.fromkeys(("me", "myself"), "That's you; name an object on the table.")}


def find_pair(ctx: TurnContext, p: Pending, prefix: str) -> None | Reply:
    """Fill `p.pair` with the two objects of "between A and B" (or of a plural that names
    exactly two, "between the two mugs"), asking about each where it is unclear."""
    phrase = p.command.destination or ""
    parts = [s for s in re.split(r"\s+and\s+", phrase, maxsplit=1) if s.strip()]
    if len(parts) == 1:
        route = ctx.router.route(phrase, ctx.scene)
        both = [i for i in (route.grounding.referents if route else ()) if i != p.target]
        if len(both) == 2:
            p.pair = tuple(both)
            return None
    if len(parts) != 2:
        return ctx.reply(f"{prefix}Between which two objects? Say e.g. 'put it between the red block and the "
                           "blue block'.", Refused("no pair"))
    while len(p.pair) < 2:
        if p.landmark is not None:  # a question just settled the next one
            p.pair, p.landmark = p.pair + (p.landmark,), None
            continue
        found = find(ctx, parts[len(p.pair)], None, p, "destination", prefix)
        if isinstance(found, Reply):
            return found
        p.pair += (found,)
    if p.pair[0] == p.pair[1]:
        p.pair = ()
        return ctx.reply(f"{prefix}'{parts[0]}' and '{parts[1]}' are the same object; between which two?",
                           Refused("no pair"))
    return None

def find_place(ctx: TurnContext, p: Pending, prefix: str) -> None | Reply:
    """For a place whose destination only a grounder reads (placement.grounded_move: "two spaces right of
    the mug", "5 cm toward me", "diagonally behind the tower", "in the back left corner"): ground the whole
    line and fill `p.point` from its Grounding.destination (and `p.target` from its referent when the line
    names the object). None when the dialog's own reading places it, or once `p.point` is set; a Reply
    that asks or refuses otherwise. A move from the object itself ("slide it one block toward me") is
    measured from the object 'it' names, with the grounder's own geometry."""
    found = placement.grounded_move(p.command.text) if p.point is None else None
    if found is None:
        _plain_place(p)
        return None
    if isinstance(found, str):
        return ctx.reply(f"{prefix}I can't put things under {found}: I'd have to lift it first. Say another place, "
                         "e.g. next to it or on it.", Refused("under"))
    grounder = ctx.router.get(ADCG) if ADCG in ctx.router.needed() else None  # ADCG reads distances; not when forced off
    g = grounder.ground(p.command.text, ctx.scene) if grounder is not None else None
    reason = "the destination is a distance, a diagonal or a corner, which adcg reads"
    if g is None:
        route = ctx.router.route(p.command.text, ctx.scene)
        g, reason = (route.grounding, route.reason) if route is not None else (None, "")
    if g is not None:
        ctx.st.grounder, ctx.st.route_reason = g.grounder, reason
        ctx.events.append(Grounded("destination", g.grounder, reason, tuple(g.referents), bool(g.ambiguous)))
    if p.target is None:
        target = _target_of(ctx, p, g, found, prefix)
        if isinstance(target, Reply):
            return target
        p.target = target
    moved = ctx.scene.by_id(p.target)
    if isinstance(found, moves.Stepped) and found.landmark is None:  # from the object itself
        at = ctx.st.picked_from.get(p.target, moved.position) if ctx.held == p.target else moved.position
        xy = destinations.stepped(ctx.scene, found, None, moved.moved(tuple(at)))[:2]
    elif g is not None and g.destination and g.destination.get("position"):
        xy = g.destination["position"][:2]
    else:
        why = g.reason if g is not None and g.reason else "I can't tell where that is"
        return ctx.reply(f"{prefix}{why.rstrip('.')}. Say it another way, e.g. 'put it two spaces left of the "
                         "mug'.", Refused("no destination"))
    p.point, p.where = (float(xy[0]), float(xy[1])), placement.spoken_place(found)
    return None


def _plain_place(p: Pending) -> None:
    """Read a place again in its plain words when remarks hid its destination from intent.py ("next to the
    mug, on its left, with a little gap" is "left of the mug"); the object the first reading found stays."""
    said = placement.plain_words(p.command.text)
    if said == " ".join(re.sub(r"[,;.!?]", " ", p.command.text.lower()).split()):
        return
    again = parse_command(said)
    if again.kind == "place" and again.relation is not None:
        p.command = again


def _target_of(ctx: TurnContext, p: Pending, g: Any, found: Any, prefix: str) -> int | Reply:
    """The moved object of a grounded place: the pronoun's, the grounding's single sure referent, or
    found from the words before the destination (asking where they fit several)."""
    cmd = p.command
    if cmd.pronoun is not None or (cmd.target or "").split()[:1] in (["it"], ["that"], ["this"]):
        return _pronoun(ctx, cmd.pronoun or cmd.target.split()[0], p, "target", prefix)
    if g is not None and len(g.referents) == 1 and (not g.ambiguous or g.asks == ASKS_DESTINATION):
        return g.referents[0]  # an unclear place with a clear object asks about the place, not the object
    words = found.head.split()[1:]
    return find(ctx, " ".join(words), None, p, "target", prefix)


def find(ctx: TurnContext, phrase: str | None, pronoun: str | None, p: Pending, role: str, prefix: str) -> int | Reply:
    """The object `phrase` (or `pronoun`) names, or a Reply: a question, or a refusal with the reason."""
    if pronoun is not None:
        return _pronoun(ctx, pronoun, p, role, prefix)
    if not phrase or all(w in _FUNCTION_WORDS for w in words_of(phrase)):  # "pick up the": no noun yet
        held = ctx.held
        if not phrase and held is not None and p.command.kind == "place":
            return held
        return ctx.reply(f"{prefix}Which object? Say e.g. 'pick up the red block'.",
                           Refused("no object named"))
    head = _head_word(words_of(phrase))
    if role != "destination" and head in _NOT_OBJECTS:
        return ctx.reply(f"{prefix}{_NOT_OBJECTS[head]} {inventory(ctx.scene, ctx.held)}", Refused("not an object"))
    unknown = _unknown_words(ctx, phrase)
    if unknown:
        return ctx.reply(prefix + _unknown_text(ctx, unknown, phrase), Refused("unknown words"))
    absent = _absent_kind(ctx, phrase)
    if absent:
        return ctx.reply(f"{prefix}I don't see {_article(absent)} {absent} on the table, so I can't find {phrase}. "
                           f"{inventory(ctx.scene, ctx.held)}", Refused("kind not on the table"))
    recent = _demonstrative(ctx, phrase)
    if recent is not None:
        return recent
    route = ctx.router.route(phrase, ctx.scene)
    if route is None:
        why = "; ".join(ctx.router.unavailable.values()) or "no grounder is set up"
        return ctx.reply(f"{prefix}I can't ground anything right now: {why}.", Refused("no grounder"))
    return _use_route(ctx, route, phrase, p, role, prefix)

_PLACE_WORDS = re.compile(r"\b(?:on|in|at|of|near|next|by|left|right|front|behind|back|between|top|bottom|closest|"
                          r"nearest|far|farthest|furthest|middle|end|row|tower|stack)\b")
_DEMONSTRATIVE = re.compile(r"^(?:that|this)\s+(?P<rest>(?!one$).+)$")


def _demonstrative(ctx: TurnContext, phrase: str) -> int | None:
    """'that red one', 'this mug': the object of that description the dialog named last (the one a
    question's answer named, the last one moved, what the last plan moved), when one fits; else None."""
    m = _DEMONSTRATIVE.match(phrase.strip())
    if not m or _PLACE_WORDS.search(m.group("rest")):
        return None  # "that block on the left" says which by where: the grounder reads it
    fits = matching(ctx.scene, f"the {m.group('rest')}")
    if not fits or len(fits) < 2:
        return None  # one fits (or none): the grounder says so as for any description
    ids = {o.id for o in fits}
    st = ctx.st
    for k in (st.last_shown, st.last_referent, *reversed(st.last_plan_objects), *_said_landmarks(ctx)):
        if k in ids:
            return k
    return None


def _said_landmarks(ctx: TurnContext) -> list[int]:
    """The objects the last moves and answers named as a place: what the last object named stands in
    or on ("where's the ball?" - "in the black mug"; "then move that mug"), then the last move's landmark."""
    st, scene = ctx.st, ctx.scene
    out = []
    for k in (st.last_shown, st.last_referent):
        if k in scene.ids:
            out.extend(o.id for o in scene.objects if o.id != k and k in standing_on(scene, o.id))
    how = (st.last_move or {}).get("how") or ()
    out.extend(v for v in how[1:] if isinstance(v, int) and v in scene.ids)
    return out


def _use_route(ctx: TurnContext, route: Route, phrase: str, p: Pending, role: str, prefix: str) -> int | Reply:
    g = route.grounding
    ctx.st.grounder, ctx.st.route_reason = route.grounder, route.reason
    ids = set(ctx.scene.ids)
    exclude = {p.target} if role == "destination" else set()
    probs = {i: float(v) for i, v in g.probabilities.items() if i in ids and i not in exclude and v > 0}
    referents = [i for i in g.referents if i in ids and i not in exclude]
    ambiguous = bool(g.ambiguous)
    head = read_claims(phrase).head
    kinds = head.kinds
    if kinds:  # the words name the kind: a grounder's guess of another kind is no answer
        mismatch = _no_such_colour(ctx, route, head, exclude, p, role, prefix)
        if mismatch is not None:
            return mismatch
        kept = {i: v for i, v in probs.items() if ctx.scene.by_id(i).kind in kinds}
        kept_referents = [i for i in referents if ctx.scene.by_id(i).kind in kinds]
        if (referents and not kept_referents) or (probs and not kept):  # its answer was of another kind: ask among this one
            ambiguous = True
            kept = kept or {o.id: 1.0 for o in ctx.scene.objects if o.kind in kinds and o.id not in exclude}
        probs, referents = kept, kept_referents
    ctx.events.append(Grounded(role, route.grounder, route.reason, tuple(referents), ambiguous))
    if not referents and not (ambiguous and probs):
        why = f" ({g.reason})" if g.reason else ""
        return ctx.reply(f"{prefix}I can't find {phrase} here{why}. {inventory(ctx.scene, ctx.held)}",
                           Refused("nothing fits"))
    if len(referents) > 1:  # a plural or a structure ("the group"), however sure the grounder is of which
        # one at a time: ask among them, so that the answer ("the left one", "the blue one") is read
        names = ", ".join(actions.name(ctx.scene.by_id(i)) for i in referents)
        said = f"{prefix}'{phrase}' means {len(referents)} objects ({names}); I can handle one at a time. "
        return clarify(ctx, route, {i: 1.0 / len(referents) for i in referents}, p, role, said)
    if ambiguous and len(referents) == 1 and checks.contradicts_words(g.reason):
        return _contradicted(ctx, route, referents[0], exclude, p, role, prefix)
    if ambiguous or len(referents) != 1:
        if g.ambiguous and g.reason:  # what the grounder could not read (a word, a typo tie, a colour): said first
            prefix = f"{prefix}{g.reason.rstrip('.?')}{'?' if g.reason.endswith('?') else '.'} "
        return clarify(ctx, route, probs or {i: 1.0 / len(referents) for i in referents}, p, role, prefix)
    if role != "destination":  # "the other one" later means another of this kind, not of an older question
        kind = ctx.scene.by_id(referents[0]).kind
        alike = [o.id for o in ctx.scene.objects if o.kind == kind]
        ctx.st.last_candidates = tuple(sorted(alike, key=lambda i: (-probs.get(i, 0.0), i)))
        ctx.st.last_belief = probs
    return referents[0]

def _contradicted(ctx: TurnContext, route: Route, referent: int, exclude: set[int], p: Pending, role: str,
                  prefix: str) -> int | Reply:
    """The one object the other words fit lacks a side, colour or size the words state ("the red block on
    the left" where the only red block stands on the right): ask among it and the rest of its kind, the
    words' object first (the slip may be the side or the colour); the only one of its kind, say so."""
    obj = ctx.scene.by_id(referent)
    said = route.grounding.reason.rsplit(";", 1)[0]
    alike = [o.id for o in ctx.scene.objects if o.kind == obj.kind and o.id not in exclude and o.id != referent]
    if not alike:
        return ctx.reply(f"{prefix}{said}. Say 'the {obj.color} {obj.kind}' if you mean it.", Refused("contradicted"))
    return clarify(ctx, route, {referent: 0.5, **{i: 0.5 / len(alike) for i in alike}}, p, role, f"{prefix}{said}. ")


def _pronoun(ctx: TurnContext, pronoun: str, p: Pending, role: str, prefix: str) -> int | Reply:
    st, held = ctx.st, ctx.held
    if pronoun in _PLURAL:
        return ctx.reply(f"{prefix}I can handle one object at a time; which one?", Refused("plural"))
    if "other" in pronoun:
        others = [i for i in st.last_candidates if i != st.last_referent and i != held and i in ctx.scene.ids]
        if not others:
            return ctx.reply(f"{prefix}I don't know which 'other one' you mean; name it, e.g. 'the blue mug'.",
                               Refused("no other"))
        return max(others, key=lambda i: (st.last_belief.get(i, 0.0), -i))
    if p.command.kind == "place" and held is not None:
        return held
    if st.last_referent is None or st.last_referent not in ctx.scene.ids:
        return ctx.reply(f"{prefix}I don't know what '{pronoun}' is yet; name the object, e.g. 'the red block'.",
                           Refused("unknown pronoun"))
    return st.last_referent

def _unknown_words(ctx: TurnContext, phrase: str) -> list[str]:
    """Words no grounder knows, when they leave the phrase without a known head noun.

    "the unicorn" and "the red unicorn" are refused ('unicorn' is the head); "the blue
    coffee cup" is not: the head 'cup' is known, and the neural grounder reads the rest
    as an unknown token. Words are matched whole, never as substrings.
    """
    known = known_words(ctx)
    words = words_of(normalize(phrase, known).text)  # a typo the grounders correct is no unknown word
    unknown = [w for w in words if w not in known and not w.isdigit() and len(w) > 1]
    if not unknown:
        return []
    head = _head_word(words)
    return unknown if head in unknown or all(w in unknown or w in _FUNCTION_WORDS for w in words) else []

def _absent_kind(ctx: TurnContext, phrase: str) -> str | None:
    """The word for a kind the phrase's object or landmark must be when nothing on the table is
    of that kind ('bottle' in "the bottle next to the teddy"), else None. Labels count as kinds."""
    claims = read_claims(phrase)
    present = {o.kind for o in ctx.scene.objects}
    labels = {w for o in ctx.scene.objects if o.label for w in words_of(o.label)}
    for np in (claims.head, claims.landmark):
        if np is None or not np.kinds or np.kinds & present:
            continue
        named = [w for w in np.words if kind_of(w) in np.kinds]
        if named and not labels.intersection(named):
            return named[-1]
    return None

def _no_such_colour(ctx: TurnContext, route: Route, head: NounPhrase, exclude: set[int], p: Pending, role: str,
                    prefix: str) -> int | Reply | None:
    """When no object of the asked kind has the asked colour ("the yellow mug" among a red and a
    blue mug): say so and ask which of them is meant (or name the only one); else None."""
    kinds = head.kinds
    of_kind = [o for o in ctx.scene.objects if o.kind in kinds and o.id not in exclude]
    if not of_kind or not head.colors or any(o.color in head.colors for o in of_kind):
        return None
    colour, kind = " or ".join(sorted(head.colors)), next(w for w in head.words if kind_of(w) in kinds)
    said = f"I don't see {_article(colour)} {colour} {kind} on the table"
    if len(of_kind) == 1:
        only = of_kind[0]
        return ctx.reply(f"{prefix}{said}; the only {kind} is {actions.name(only)}. Say 'the {only.color} "
                           f"{kind}' if you mean it.", Refused("nothing fits"))
    return clarify(ctx, route, {o.id: 1.0 for o in of_kind}, p, role, f"{prefix}{said}. ")

def bare_noun_phrase(ctx: TurnContext, text: str) -> str | None:
    """`text` when it is only a description of an object ("yellow mug", "red block on the left"):
    it names a kind and every word is one the grounders know."""
    if not read_claims(text).head.kinds:
        return None
    known = known_words(ctx)
    return text if all(w in known or w.isdigit() for w in words_of(text)) else None

def known_words(ctx: TurnContext) -> set[str]:
    """Every word some grounder reads, and the words printed on this table's objects."""
    known = set(symbolic_words()) | STRUCTURE_WORDS | COUNT_WORDS | ORDINAL_WORDS | _extra_vocabulary(ctx.router)
    return known | {w for o in ctx.scene.objects if o.label for w in words_of(o.label)}

def _unknown_text(ctx: TurnContext, unknown: list[str], phrase: str) -> str:
    vocab = sorted(set(symbolic_words()) | _extra_vocabulary(ctx.router))
    hints = [m for w in unknown for m in difflib.get_close_matches(w, vocab, n=1, cutoff=0.75)]
    said = ", ".join(f"'{w}'" for w in unknown[:3])
    hint = f" Did you mean {', '.join(repr(h) for h in hints)}?" if hints else ""
    return f"I don't know the word{'s' if len(unknown) > 1 else ''} {said}, so I can't find {phrase}.{hint} {inventory(ctx.scene, ctx.held)}"


def _head_word(words: list[str]) -> str:
    """The noun phrase's head: its last word before a relation ("cup" in "the cup next to the bear")."""
    cut = next((i for i, w in enumerate(words) if i and w in _PHRASE_BREAKS), len(words))
    return words[cut - 1] if cut else ""


def _article(word: str) -> str:
    return "an" if word[:1] in "aeiou" else "a"


def _extra_vocabulary(router: Any) -> set[str]:
    """Words the loaded grounders say they know (`Grounder.vocabulary()`), plus answer description words."""
    words: set[str] = set()
    for grounder in router.loaded():
        words |= grounder.vocabulary()
    try:
        from chatbot.clarify.answers import DESCRIPTION_WORDS

        words |= set(DESCRIPTION_WORDS)
    except ImportError:
        pass
    return words


__all__ = ["bare_noun_phrase", "find", "find_pair", "find_place", "known_words"]
