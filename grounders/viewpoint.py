"""Whose view, which landmark and which set, as people say them -> the forms both grounders read.

`rephrase(text)` (lower-case text, punctuation kept) returns the rewritten text and a note per
kind of change. Run by grounders/normalize.py before anything else, so the router, ADCG and
the neural grounder read the same words:

    stance         "I'm standing behind you, so ...", "from where I stand", "as you look at me":
                   where the person stands is the scene's `user`; the clause says nothing more, nor
                   does a statement said with it ("..., so the tower is on my right.")
    robot's        "the robot's right", "your base", "the robot's side" -> "your right", "you"
    robot's view   "the leftmost mug from your point of view", "as you see it" -> "your leftmost mug":
                   every side word without an owner of its own is the robot's
    hands, sides   "left-hand end" -> "left end"; "on my side (of the table)" -> "near me",
                   "on your side" -> "near you", "on the far side" -> "at the back"
    extremes       "farthest to your left" -> "your leftmost"; "nearer to you" -> "nearest to you"
    toward         "the one toward my right" -> "on my right"; "the block toward me" -> "near me" (not in a move)
    landmarks      "closest to the tower", "nearest the bowl" -> "next to ...": the nearest to a
                   landmark, not the nearest to the person (that is "closest to me / you")
    partitive      "of the two ducks, take the one on my left" -> "take the duck on my left"
    antecedent     "find the white block, then take the red one nearest to it" -> "... nearest to the white block"
    from a set     "a block from the long row" -> "a block in the long row"
    beyond         "the block just beyond the mug", "the one past it" -> "the block behind the mug":
                   farther from the person than the landmark
    which one      "whichever tower is closest to you" -> "the tower closest to you"
    clause verbs   "the mug that stands directly behind ...", "the one sitting just above" ->
                   "the mug behind ...", "the one above": posture verbs and "directly" say no more
"""

from __future__ import annotations

import re

from grounders import lexicon as lx

_PERSON = r"(?:me|you|u|myself|yourself|the\s+robot|robot|us|the\s+user)"
_STANCE_VERB = r"(?:standing|stood|sitting|sat|positioned|located|placed|stand|sit|am|'m|m)"
_PLACE = r"(?:behind|in\s+front\s+of|across|opposite|facing|at|on|to|beside|next\s+to|by|over|around|near)"
_HEAD_NOUNS = lx.alternation(set(lx.KIND_WORDS) | set(lx.CONTAINER_WORDS) | set(lx.GENERIC_NOUNS))
_RUN = lx.alternation(lx.LINE_RUN_VERBS | {"out"})  # "sticks out toward me": off its line
_RULES: list[tuple[str, re.Pattern[str], str]] = [
    # "i'm standing behind you, so ...", "i am at your left side.", "i'm opposite you"
    ("stance", re.compile(rf"(?:^|(?<=[.;,!?]))\s*(?:(?:ok|okay|so|now|note|fyi)\s*,?\s*)?(?:from\s+where\s+)?i\s*(?:'m|am|m)?\s*"
                          rf"(?:{_STANCE_VERB}\s+)?(?:(?:right|over|just)\s+)?{_PLACE}\b[^.;,!?]*?"
                          rf"(?:you|table|side|robot|base|end|corner|arm|left|right)\b[^.;,!?\u2014]*?(?:[.;,!?:\u2014]+\s*(?:so\b)?|\s-+\s*(?:so\b)?|\s+so\b|$)"), " "),
    ("stance", re.compile(r"\b(?:from\s+where\s+i\s*(?:'m|am|m)?\s*(?:standing|stand|am|sitting|sit)|as\s+i\s+see\s+(?:it|them)|"
                          r"the\s+way\s+i\s+see\s+(?:it|them)|from\s+my\s+(?:point\s+of\s+view|perspective|view|viewpoint|angle|side)(?!\s+of\b)|"
                          r"as\s+(?:i|you)\s+(?:look|looking)\s+at\s+(?:it|them|me|you|the\s+table)|as\s+you\s+face\s+me|"
                          r"(?:to|from)\s+the\s+robot\s*,?\s*i\s+mean|i\s+mean)\b"), " "),
    # "from your point of view, robot, which block is farthest to your left": robot's view is said by "your"
    ("stance", re.compile(r"\bfrom\s+your\s+(?:point\s+of\s+view|perspective|view|viewpoint|side)\b"), " "),
    ("stance", re.compile(r"\s*[,;:\-\u2014]*\s*\bnot\s+(?:to|from|for|near)\s+(?:me|you|u)\s*(?=[.!?]|$)"), " "),
    # "..., robot." / "can nearest u robot": the robot addressed, not a landmark
    ("robot's", re.compile(r"(?:(?<=[,;:\-\u2014])\s*|(?<=\byou )|(?<=\bu )|^\s*)(?:hey\s+)?robot\s*(?=[,.!?;:\-\u2014]|$)"), " "),
    # "robot, you take the block ...", "you can grab ...": the robot addressed as the subject, not a landmark
    ("robot's", re.compile(r"(?:^|(?<=[,;:.!?]))\s*(?:you|u)\s+(?:(?:can|could|should|will|must|please|pls|now|then|just)\s+)*"
                           rf"(?=(?:{lx.verb_alternation()})\b)"), " "),
    ("robot's", re.compile(r"\b(?:the\s+)?robot\s*'?s\s+(?:own\s+)?(?:arm\s+)?base\b|\b(?:the\s+)?base\s+of\s+the\s+robot\b|"
                           r"\byour\s+(?:own\s+)?base\b|\bthe\s+robot\s+base\b"), " you "),
    ("robot's", re.compile(r"\b(?:the\s+)?robot\s*'?s\b|\byour\s+own\b"), " your "),
    ("hands, sides", re.compile(r"\b(left|right)\s*-?\s*hand(?:ed)?\b(?!\s+(?:me|it|them|over))"), r" \1 "),
    # "most close to you", "the more near one", "most far from me": the comparison in one word
    ("extremes", re.compile(r"\b(most|more)\s+(close|near|far)\b"),
     lambda m: " " + {"close": "closest", "near": "nearest", "far": "farthest"}[m[2]] if m[1] == "most" else
     " " + {"close": "closer", "near": "nearer", "far": "farther"}[m[2]]),
    ("extremes", re.compile(r"\b(?:nearer|closer|nearest|closest)\s+(?:to\s+)?(?:the\s+|(my|your)\s+)?(left|right)"
                            r"(?:\s+(?:side|end|half|edge))?\b"), lambda m: f" on {m[1] or 'the'} {m[2]} "),
    # "near the edge of the table on my side", "at my edge": the person's side (the robot's for "your")
    ("hands, sides", re.compile(r"\b(?:near|at|by|on|along)\s+(?:the\s+)?(?:edge|side)\s+(?:of\s+the\s+table\s+)?"
                                r"(?:on|at|by|nearest|closest\s+to|near)\s+(my|your)\s+(?:side|end)\b"),
     lambda m: " near me " if m[1] == "my" else " near you "),
    ("hands, sides", re.compile(r"\bon\s+(my|your)\s+(?:(?:own|near)\s+)?(?:side|end|half)(?:\s+of\s+the\s+table)?\b"),
     lambda m: " near me " if m[1] == "my" else " near you "),
    # "nearest my edge of the table", "closest to your side": nearest the person (or the robot)
    ("hands, sides", re.compile(r"\b(?:nearest|closest|nearer|closer)\s+(?:to\s+)?(my|your)\s+(?:edge|side|end)"
                                r"(?:\s+of\s+the\s+table)?\b"), lambda m: " nearest me " if m[1] == "my" else " nearest you "),
    # "toward the back", "towards the left": a side of the table, as "at the back" says it
    ("hands, sides", re.compile(r"\b(?:toward|towards)\s+the\s+(back|front|left|right|middle|centre|center)\b"),
     r" at the \1 "),
    # "the one toward my right", "sticks out towards your left": on that side (a move's "toward my left" is its
    # direction, grounders/adcg/moves.py, so these two are not applied in a move: _NOT_IN_MOVES)
    # (a line that "runs toward me" says how it runs, grounders/asides.py: _RUN keeps it)
    ("toward", re.compile(rf"\b(?:({_RUN})\s+)?(?:toward|towards)\s+(?:the\s+|(my|your)\s+)?(left|right)"
                          r"(?:\s+(?:side|end|half|edge))?\b"),
     lambda m: m[0] if m[1] else f" on {m[2] or 'the'} {m[3]} "),
    # "the block that sits toward me", "the red one towards the robot": near the person (or the robot)
    ("toward", re.compile(rf"\b(?:({_RUN})\s+)?(?:toward|towards)\s+(me|you|u|the\s+robot|robot)\b"),
     lambda m: m[0] if m[1] else " near me " if m[2] == "me" else " near you "),
    ("hands, sides", re.compile(r"\b(?:on|at|by)\s+the\s+(?:far|back)\s+(?:side|edge|half)(?:\s+of\s+the\s+table)?\b"),
     " at the back "),
    ("hands, sides", re.compile(r"\b(?:on|at|by)\s+the\s+(?:near|front)\s+(?:side|edge|half)(?:\s+of\s+the\s+table)?\b"),
     " in front "),
    ("hands, sides", re.compile(r"\b(?:on|at|to|toward|towards)\s+(?:the\s+|(my|your)\s+)?(left|right)\s+(?:side|half|edge)"
                                r"(?:\s+of\s+the\s+table)?\b"), lambda m: f" on {m[1] or 'the'} {m[2]} "),
    ("extremes", re.compile(r"\b(?:(?:the\s+)?(?:farthest|furthest|most)|(?:further|farther|more))\s+(?:over\s+)?(?:to|toward|towards|on|at)\s+"
                            r"(?:the\s+)?(my|your)?\s*(left|right)\b"), lambda m: f" on {m[1] or 'the'} {m[2]} "),
    ("extremes", re.compile(r"\b(?:farthest|furthest|further|farther)\s+(left|right)\b"), r" on the \1 "),
    # "the closest tower to you" -> "the tower closest to you": the superlative with its complement
    ("extremes", re.compile(rf"\b(closest|nearest|farthest|furthest)\s+((?:[a-z]+\s+){{0,2}}?(?:{_HEAD_NOUNS}))\s+(to|from)\s+"
                            rf"(?={_PERSON}\b|my\b|your\b)"), r" \2 \1 \3 "),
    # "closer to you than the others", "further from me than all the rest": the comparison with every other one
    ("extremes", re.compile(rf"\b((?:closer|nearer|farther|further)\s+(?:away\s+)?(?:to|from)\s+{_PERSON})\s+than\s+(?:all\s+)?"
                            r"(?:the\s+|of\s+the\s+)?(?:others?|rest|other\s+ones?|(?:other\s+)?[a-z]+s)(?:\s+(?:are|do|is))?\b"), r" \1 "),
    ("extremes", re.compile(rf"\b(?:closer|nearer)\s+(?=(?:to\s+)?{_PERSON}\b)"), " nearest "),
    ("extremes", re.compile(rf"\b(?:farther|further|farthest|furthest)\s+(?:away\s+)?from\s+(?={_PERSON}\b)"),
     " farthest from "),
    # "away" alone is away from the one speaking: "the block furthest away" is "farthest from me"
    ("extremes", re.compile(r"\b(?:farther|further|farthest|furthest)\s+away\b(?!\s+from)"), " farthest from me "),
    # "closest to the tower", "nearest the bowl": a landmark, so the relation is "next to" it
    ("landmarks", re.compile(rf"\b(?:closest|nearest|closer|nearer)\s+(?:to\s+(?!{_PERSON}\b|my\b|your\b|"
                             r"the\s+(?:left|right|front|back|middle|centre|center|edge|table|side|corner|end)\b)(?=[a-z0-9])|"
                             r"(?=(?:the|a|an|that|this|those|these|it|them)\s+(?!robot\b|user\b|(?:left|right|front|back|"
                             r"middle|centre|center|edge|table|side|corner|end)\b)))"), " next to "),
    ("clause verbs", re.compile(r"\b(?:(?:that|which)\s+(?:is\s+|are\s+|'s\s+|s\s+)?|(?<=\s)(?<!\bit )(?<!\bthey )(?<!\bthem ))(?:sitting|standing|stands|sits|lying|"
                                r"lies|resting|rests|placed|located|positioned|situated|sat|stood)\s+(?:(?:right|directly|just|"
                                r"immediately|exactly|straight|up|down)\s+)?(?=(?:on|upon|atop|under|underneath|beneath|below|above|over|"
                                r"behind|in\s+front|next|beside|by|near|left|right|between|in|across|to)\b)"), " "),
    # "the block just beyond the mug", "the one past it": farther from the person than it, i.e. behind it
    ("beyond", re.compile(r"\b(?:(?:just|right|immediately|directly)\s+)?(?:beyond|past)\s+(?!the\s+(?:(?:big|bigger|wide|wider|"
                          r"large|larger)\s+)?gaps?\b)(?=(?:the|it|that|this|them|those|"
                          r"these|my|your|[a-z]+\s+(?:one|block|cube|mug|can|bottle|bowl|ball|duck|teddy|lego|box)\b))"),
     " behind "),
    # "whichever tower is closest to you" -> "the tower closest to you"
    # "which back-row block is closest to you?", "robot, which mug is ...", "in the left col which blk is ...":
    # the question's noun phrase (a relative "which is" / ", which is not ..." has none, and stays)
    ("which one", re.compile(r"(?:\bwhichever|\bwhich\s+of\s+the|^[\s,;:]*which|\bwhich(?=\s+(?!is\b|are\b|s\b|sits\b|has\b)[a-z-]+\s))"
                             r"\s+((?:[a-z-]+\s+){0,6}?)(?:is|are|s)\s+"),
     lambda m: f" the {m[1] or 'one '}that is " if m[1] or m[0].lstrip(" ,;:").startswith("whichever") else m[0]),
    ("clause verbs", re.compile(r"\b(?:directly|immediately|exactly|just|straight|(?<!the )(?<!your )(?<!my )(?<!on )(?<!to )right)\s+(?=(?:on|upon|atop|under|underneath|beneath|below|"
                                r"above|over|behind|in\s+front|next|beside|between|across)\b)"), ""),
]


# What a stance sentence goes on to say about the table ("..., so the tower is on my right.",
# "..., robot, so your left is my left too."): a statement, not a command, so it goes with the stance.
_STANCE_AT = _RULES[0][1]
_VOCATIVE = next(p for kind, p, _ in _RULES if kind == "robot's")  # "..., robot.": the robot addressed
_AFTERWARD = re.compile(r"\s*(?:[,;:\-\u2014]\s*)*(?:(?:hey\s+)?robot\s*[,;:\-\u2014]*\s*)?(?:(?:so|and|which\s+means|"
                        r"meaning|that\s+means)\s*,?\s+)?(?P<said>[^.;:!?\u2014]*?)\s*(?:[.;:!?\u2014]+\s*|\s-+\s+|$)")
_STATES = re.compile(r"\b(?:is|are|'s|s|runs?|goes|go|lies|lie|sits?|stands?|means?|looks?|faces?|spells?|"
                     r"points?|has|have)\b")
_SUBJECT = re.compile(r"^(?P<np>(?:the|that|this)\s+(?:[a-z]+\s+){0,3}?[a-z]+)\s+(?:is|are|'s|s|runs?|sits?|stands?|lies|lie)\b")


def _commands(clause: str) -> bool:
    return any(lx.ACTION_WORDS.get(w) for w in re.findall(r"[a-z]+", clause)) or bool(
        re.search(r"\bi\s*(?:want|'d\s+like|would\s+like|need)\b", clause))


# "behind meaning further away from me", "in front as in closer to me", "further from me, that is",
# "behind from where I am": the person's own view, which every direction word already is.
_ME = r"(?:me|where\s+i\s*(?:am|'m|stand|m)(?:\s+standing)?|my\s+(?:side|end|edge))"
_GLOSS = re.compile(
    r"(?:\s*[-\u2014\u2013,;(]+\s*|\s+)(?:by\s+)?(?:behind|in\s+front|front|back|further|farther|closer|nearer|far|near)\s+"
    r"(?:(?:meaning|means|as\s+in|i\s+mean|being|is)\s+)?(?:(?:further|farther|closer|nearer|toward|towards|away)\s+)?"
    rf"(?:(?:away\s+)?(?:from|to)\s+)?{_ME}(?:\s*,?\s*that\s+is)?\s*\)?(?=\s*(?:[-\u2014\u2013,;.!?]|$))")


# "closest to you - to you, robot, I mean, not closest to me", "your left, not mine", "on my left, not yours":
# whose view, said twice
_NOT_MINE = re.compile(r"(?:\s*[-\u2014\u2013,;(]+\s*)(?:(?:to|from)\s+(?:you|u)\s*,?\s*(?:(?:robot|i\s+mean)\s*,?\s*)*)?"
                       r"not\s+(?:(?:the\s+)?(?:closest|nearest|farthest|furthest|closer|nearer|farther|further)\s+)?"
                       r"(?:(?:to|from)\s+)?(?:me|mine|my\s+(?:left|right)|you|u|yours|the\s+robot(?:\s*'?s)?|your\s+(?:left|right))(?![a-z'])\s*\)?"
                       r"(?=\s*(?:[-\u2014\u2013,;:.!?]|$))")


# "- since i'm standing behind you that's my right too, i think -", "- that's my left, since i'm facing you -",
# ", which, since i'm behind you, is my left too": whose view, said again as an aside between dashes (or
# to the end); the scene's `user` already says where the person stands, so the aside adds nothing.
_ASIDE_CUT = re.compile(r"(\s+[-\u2014\u2013]+\s+|\s*[\u2014\u2013(;)]\s*|,\s*(?=which\b))")
_ASIDE = re.compile(r"\b(?:since|as|because|cos|cause)\s+i\s*(?:'m|am|m)\b|^\W*(?:which\s*,?\s*)?(?:that\s*'?s|that\s+is|"
                    r"which\s+is|is|thats)\s+(?:also\s+)?(?:my|your)\s+(?:left|right)\b")


def _asides(text: str) -> str:
    parts = _ASIDE_CUT.split(text)
    kept = [parts[0]]
    for cut, part in zip(parts[1::2], parts[2::2]):
        if _ASIDE.search(part) and not _commands(part):
            kept.append(" " if cut.strip() in ("(", ",") else cut)  # an aside between dashes leaves one dash
            continue
        kept += [cut, part]
    out = "".join(kept)
    if out == text:
        return text
    if "(" not in out:
        out = out.replace(")", " ")
    out = re.sub(r"(?:\s*[-\u2014\u2013]+\s*){2,}", " - ", out)
    return re.sub(r"(?:\s*[-\u2014\u2013,;:]+)+\s*(?=[.!?]*\s*$)", "", out)


# "the block above the one above the 8 - above meaning farther from me": a word of height given a flat
# table's meaning in a gloss; the gloss goes and every use of the word before it reads as that side
_AWAY = r"(?:further|farther|more)\s+(?:away\s+)?(?:from\s+)?(?:me|where\s+i\s*(?:am|'m|stand))|away\s+from\s+me|(?:further|farther)\s+back"
_TOWARD = r"(?:closer|nearer)\s+(?:to\s+)?me|toward(?:s)?\s+me|(?:further|farther)\s+forward"
_REDEFINED = re.compile(
    r"(?:\s*[-\u2014\u2013,;(]+\s*|\s+)(?:with\s+|by\s+)?(?P<word>above|over|below|under|beneath|underneath)\s+(?:meaning|means|as\s+in|"
    rf"i\s+mean|being|=)\s+(?P<way>{_AWAY}|{_TOWARD})\s*\)?(?=\s*(?:[-\u2014\u2013,;.!?]|$))")


def _redefined(text: str) -> str:
    m = _REDEFINED.search(text)
    if m is None:
        return text
    side = "behind" if re.fullmatch(_AWAY, m["way"]) else "in front of"
    return re.sub(rf"\b{m['word']}\b", side, text[:m.start()]) + text[m.end():]


# "the green one on the left - your left, not mine", "the tower on your left, robot's left, I mean", "(my left, not
# yours)", "- the robot's left": whose side, said again after the description. The piece goes and its owner is
# given to the last side word said before it ("the left" -> "your left"); a piece whose side the description never
# said, or one naming only whose end ("- your end, not mine"), goes where the description already says whose.
_OWNER = r"(?P<owner>your|ur|my|(?:the\s+)?robot\s*'?s)"
_NOT_OWNER = r"not\s+(?:mine|yours|the\s+robot\s*'?s|me|you|(?:my|your|ur)\s+(?:left|right|end|side|view))"
_AGAIN = (r"(?:i\s+mean|mind|please|pls|robot|though|ok|okay|"
          r"(?:where|since|as|because|cos)\s+i\s*(?:'m|am|m)\b[^.;:!?\u2014\u2013()-]*)")  # "- my left, where i'm standing"
_OWNED_AGAIN = re.compile(
    rf"(?:\s*[-\u2014\u2013,;(]+\s*)(?:(?:i\s+mean|as\s+in)\s*,?\s*)?(?:on\s+|to\s+)?{_OWNER}\s+"
    rf"(?P<side>left|right|end|side)\b(?:\s*,?\s*(?:{_AGAIN}|{_NOT_OWNER}))*\s*\)?(?=\s*(?:[-\u2014\u2013,;:.!?]|$))")
_SIDE_SAID = re.compile(r"(?:\b(?P<own>the|your|ur|my)\s+)?(?P<mod>(?:far|very|extreme)\s+)?\b(?P<side>left|right)(?P<most>most)?\b"
                        r"(?!\s*-?\s*hand\b)")
# "your left, robot, not mine: the tower on that side - ...": the side said first, then named as "that side"
_OWNED_FIRST = re.compile(rf"^\s*{_OWNER}\s+(?P<side>left|right)\b(?:\s*,?\s*(?:{_AGAIN}|{_NOT_OWNER}))*\s*[:;,\-\u2014\u2013]+\s*"
                          r"(?P<rest>.*\b(?:on|at|to|from)\s+that\s+side\b.*)$")


def _owned(owner: str) -> str:
    return "my" if owner == "my" else "your"


def _owned_again(text: str) -> str:
    """'the green one on the left - your left, not mine' -> 'the green one on your left' (see _OWNED_AGAIN)."""
    first = _OWNED_FIRST.match(text)
    if first:
        side = f"{_owned(first['owner'])} {first['side']}"
        return re.sub(r"\bthat\s+side\b", side, first["rest"], count=1)
    for m in reversed(list(_OWNED_AGAIN.finditer(text))):
        before, after = text[:m.start()], text[m.end():]
        said = [s for s in _SIDE_SAID.finditer(before) if m["side"] in ("end", "side") or s["side"] == m["side"]]
        if m["side"] in ("left", "right") and said:
            s, owner = said[-1], _owned(m["owner"])
            own = "the" if owner == "my" and s["own"] in (None, "the", "your", "ur") else owner
            if s["own"] is None and owner == "my":
                own = ""
            word = f"{own} {s['mod'] or ''}{s['side']}{s['most'] or ''}".strip()
            before = before[:s.start()] + word + before[s.end():]
        elif m["side"] in ("left", "right"):
            continue  # a side the description never said ("your right mug (that is my left ...)"): not this
        text = before + (" " if after.strip() else "") + after
    return text


def _glosses(text: str) -> str:
    text = _asides(_NOT_MINE.sub(" ", _owned_again(_redefined(text))))
    return _GLOSS.sub(lambda m: " " if re.search(r"meaning|means|as\s+in|i\s+mean|that\s+is|being|from\s+where|[-\u2014(]",
                                                 m[0]) else m[0], text)  # "nearer to me" alone is a description


def stance(text: str) -> tuple[str, bool]:
    """'i'm standing at your left side, so the tower is on my right. take ...' -> 'take ...': where
    the person stands is the scene's `user`, and a statement about the table said with it (one
    with a verb of being and no command) adds nothing. Where the command then says "its"
    ("... the grid is on my left. from its right column, ..."), the statement's subject stands in
    ("from the right column of the grid"). Returns (text, whether anything went); lower-case text in, never raises."""
    called = _VOCATIVE.sub(" ", _glosses(text))
    m = _STANCE_AT.search(called)
    if m is None:
        return called, called != text
    text = called
    rest = text[m.end():]
    after = _AFTERWARD.match(rest)
    said = after["said"] if after else ""
    then = rest[after.end():] if after else ""
    if after and said and _STATES.search(said) and not _commands(said) and (
            _commands(then) or re.match(rf"^(?:the|a)\s+(?:[a-z-]+\s+){{0,3}}?(?:{_HEAD_NOUNS})\b", then)):
        rest = rest[after.end():]
        subject = _SUBJECT.match(said)
        if subject and not re.search(r"\b(?:my|your|me|you)\b", subject["np"]):
            rest = _its(rest, subject["np"])
    return (text[:m.start()] + " " + rest).strip(), True


_HEADS = set(lx.KIND_WORDS) | set(lx.CONTAINER_WORDS) | set(lx.GENERIC_NOUNS) | {
    "top", "bottom", "end", "middle", "centre", "center", "side", "half", "corner"}


def _its(text: str, np_: str) -> str:
    """'from its right column, take ...' + 'the grid' -> 'from the right column of the grid, take ...'."""
    m = re.search(r"\bits\s+((?:[a-z-]+\s+){0,3}?)([a-z-]+)(?![a-z-])(?!\s+(?:[a-z-]+\s+)?(?:" + "|".join(
        sorted(_HEADS, key=len, reverse=True)) + r")\b)", text)
    if m is None or m[2] not in _HEADS:
        return text
    return f"{text[:m.start()]}the {m[1]}{m[2]} of {np_}{text[m.end():]}"


_PARTITIVE = re.compile(r"^\s*(?:of|out\s+of|among|amongst|from|between)\s+(?:all\s+)?(?:the|these|those)\s+"
                        r"(?:(?:same|very|other)\s+)?(?:(?:two|three|four|five|six|both|several|\d+)\s+)?(?P<np>[a-z' ]+?)\s*[,;:\-\u2014]+\s*(?P<cmd>.+)$")
_CLAUSE_BREAK = re.compile(r"(?:\s*(?:[,;:\u2014]|(?<![a-z])-+)\s*)+")
_ONE = re.compile(r"\b(?P<det>the|that|this)\s+(?P<mods>(?:[a-z]+\s+){0,2}?)one\b(?!\s+of\b)")
# "of the blocks that aren't red, the leftmost", "..., the second from the left": a rank with its noun left out
_BARE_RANK = re.compile(r"\b(?P<det>the)\s+(?P<mods>(?:[a-z]+(?:most|est)|first|second|third|fourth|fifth|last|middle"
                        r"|\d+(?:st|nd|rd|th)))(?=\s*$|\s+(?:from|on|in|at|to)\b)")
_SINGULAR = {"boxes": "box", "teddies": "teddy", "legos": "lego", "bricks": "brick"}


# "the one closest to you, uh, of the yellow ones": the set said after the one picked from it, at the end
_SET_LAST = re.compile(r"^(?P<cmd>.*\bthe\s+(?:[a-z]+\s+){0,2}?one\b.*?)\s*[,;\-\u2014]+\s*(?:(?:uh|um|er|i\s+mean)\s*,?\s*)*"
                       r"(?P<set>(?:of|out\s+of|among|amongst)\s+(?:all\s+)?(?:the|these|those)\s+[a-z' ]+?(?:s|ones))\s*[.!?]*\s*$")


def partitive(text: str) -> str:
    """'of the two ducks, take the one on my left' -> 'take the duck on my left': the set named
    first and 'the one' after it; the grammar reads the noun in its place. The set said last
    ('the one on my left, of the ducks') is read as said first."""
    last = _SET_LAST.match(text)
    if last and not _PARTITIVE.match(text):
        turned = partitive(f"{last['set']}, {last['cmd']}")
        if turned != f"{last['set']}, {last['cmd']}":
            return turned
    m = _PARTITIVE.match(text)
    if not m:
        # "on your left, robot - of the two red blocks, the one ...": the set named after an opening clause
        at = next((b.end() for b in _CLAUSE_BREAK.finditer(text) if _PARTITIVE.match(text[b.end():])), None)
        return text if at is None else text[:at] + partitive(text[at:])
    words = m["np"].split()
    k = next((i for i, w in enumerate(words) if (w in lx.KIND_WORDS or w in lx.CONTAINER_WORDS) and w in lx.PLURAL_NOUNS), None)
    if k is None:  # "of the two red ones, the one nearer you": 'the red one'
        k = next((i for i, w in enumerate(words) if w == "ones" and i > 0), None)
    if k is None:
        return text
    noun = _SINGULAR.get(words[k], words[k][:-1])
    adjectives, rest = " ".join(words[:k]), " ".join(words[k + 1:])
    cmd = m["cmd"]
    one = _ONE.search(cmd) or _BARE_RANK.search(cmd)
    if one is None:
        return cmd if noun in cmd or words[k] in cmd else text
    if re.match(r"(?:that|which)\b", rest):  # "of the mugs that aren't blue, the one on the right": the clause last
        said = " ".join(w for w in (one["det"], one["mods"].strip(), adjectives, noun) if w)
        return f"{cmd[:one.start()]}{said}{cmd[one.end():].rstrip()} {rest}"
    said = " ".join(w for w in (one["det"], one["mods"].strip(), adjectives, noun, rest) if w)
    return cmd[:one.start()] + said + cmd[one.end():]


_ATTRIBUTE_WORDS = set(lx.COLOR_WORDS) | set(lx.SIZE_WORDS)
_NOUNS = set(lx.KIND_WORDS) | set(lx.GENERIC_NOUNS) | set(lx.CONTAINER_WORDS)
# An attribute said as a predicate or in a list keeps its place: "that is red", "red or blue", "not red".
_PREDICATIVE = {"is", "are", "s", "not", "nor", "or", "neither", "either", "and", "than", "but", "isnt", "were", "was"}
# What may follow a noun-less attribute for it to name 'one': a relation, a clause, the end ("a label may follow").
_FOLLOWERS = {w for r in lx.RELATION_WORDS for w in r.split("_")} | set(lx.DIRECTION_WORDS) | {
    "next", "left", "right", "that", "which", "thats", "then", "please", "pls", "under", "below", "beneath",
    "underneath", "farthest", "furthest", "closer", "nearer", "sitting", "standing", "there", "here", ""}
_WORD = re.compile(r"[a-z0-9_']+|[^a-z0-9_'\s]+")


def _bare_attributes(text: str) -> str:
    """'red closest to the black one' -> 'red one closest to the black one', 'left of the blue one
    next to orange' -> '... next to orange one': a colour or size with no noun names 'one'."""
    words = _WORD.findall(text)
    out, k = [], 0
    while k < len(words):
        w = words[k]
        if w in _ATTRIBUTE_WORDS and (not out or out[-1] not in _PREDICATIVE and out[-1] not in _ATTRIBUTE_WORDS):
            j = k
            while j < len(words) and words[j] in _ATTRIBUTE_WORDS:
                j += 1
            after = j
            while after < len(words) and (words[after] in lx.DIRECTION_WORDS or words[after] in lx.ORDINAL_WORDS):
                after += 1  # "red top one", "blue leftmost block": the noun comes after the direction
            nxt = words[j] if j < len(words) and (after >= len(words) or words[after] not in _NOUNS) else "-noun-"
            out += words[k:j]
            if nxt != "-noun-" and (nxt in _FOLLOWERS or not nxt[:1].isalnum()):
                out.append("one")
            k = j
            continue
        out.append(w)
        k += 1
    return " ".join(out)
_CONTAINERS = lx.alternation(lx.CONTAINER_WORDS)
# "find the white block, and then take the red block nearest to it": 'it' is the block found first
_FIND_THEN = re.compile(r"^\s*(?:first\s+)?(?:find|locate|spot|look\s+at|see|there\s+is|there's|there\s+are)\s+(?P<np>[^,;.]+?)"
                        r"(?:\s+first)?\s*(?:[,;.]+\s*|\s+)(?:and\s+)?(?:then\s+|now\s+)?(?P<cmd>(?:i\s+want|take|pick|grab|get|"
                        r"give|hand|point|touch|move|put|place|lift)\b.*\b(?:it|that\s+one)\b.*)$")
# "a block from the long row": a member of it (a count "from the left" stays a count)
_FROM_CONTAINER = re.compile(rf"\b(?<!away )from\s+(?=(?:the|that|this|whichever)\s+(?:[a-z]+\s+){{0,2}}(?:{_CONTAINERS})\b)")


# "the top block of the tower that is closest to you": the clause makes the superlative the tower's
# ("the block in the column closest to me" is the block's), said as "near you",
# a region the grammar attaches to the structure (grounders/adcg/phrases.py attach_regions)
_STRUCTURE_NEAREST = re.compile(rf"\b({_CONTAINERS})\s+(?:(?:that|which)\s+(?:is|are|'s)\s+|that's\s+)(?:the\s+)?"
                                rf"(?:closest|nearest)\s+(?:to\s+)?(?={_PERSON}\b)")


# "top of the red tower": the top one of it (not "on top of", a relation; not "second from the top of", a count)
_TOP_OF = re.compile(r"(?<!\bon )(?<!\bon the )(?<!\bonto )(?<!\bfrom )(?<!\bfrom the )\b(?:the\s+)?(top|bottom)\s+(?=of\s+(?:the|that|this|whichever)\b)")


_MEMBER_NOUN = lx.alternation(set(lx.KIND_WORDS) | set(lx.GENERIC_NOUNS))
_MEMBER_OF = re.compile(
    rf"\b(the\s+(?:[a-z]+\s+){{0,3}}?(?:{_MEMBER_NOUN}))\s+(of|in|from|on)\s+((?:the\s+)?(?:[a-z]+\s+){{0,2}}?(?:{_CONTAINERS}))"
    r"\s+(?:(?:that|which)\s+(?:is|are|'s|s)\s+|that's\s+)?(?:the\s+)?((?:most\s+|more\s+)?(?:closest|nearest|farthest|"
    r"furthest|close|near|far|closer|nearer|farther|further)(?:\s+away)?(?:\s+(?:to|from))?\s+" + _PERSON + r")\b")


def member_superlative(text: str) -> str | None:
    """'the block of the column which is closest to you' -> 'the block closest to you in the column':
    the other reading of a superlative said after a structure (the member's, not the structure's),
    for a grounder to try when the structure's reading leaves no single answer (one column is
    trivially the closest). None when the text has no such clause."""
    m = _MEMBER_OF.search(text)
    if m is None or m[1].split()[-1] in lx.PLURAL_NOUNS:
        return None
    return f"{text[:m.start()]}{m[1]} {m[4]} in {m[3]}{text[m.end():]}"


def _antecedent(text: str) -> str:
    m = _FIND_THEN.match(text)
    if not m:
        return text
    np_ = m["np"].strip()
    return re.sub(r"\b(?:it|that\s+one)\b", np_, m["cmd"], count=1)


_COMPARATIVES = {p for kind, p, _ in _RULES if kind == "extremes" and re.search(r"closer|farther", p.pattern)
                 and "left|right" not in p.pattern} | {p for kind, p, _ in _RULES if kind == "toward"}


# "the leftmost mug from your point of view", "as you see it, the block on the right": the robot's view
# said once for the whole line, so each side word without its own owner is the robot's ("your")
_ROBOT_VIEW = re.compile(r"\b(?:from|in)\s+(?:your|the\s+robot\s*'?s)\s+(?:own\s+)?(?:point\s+of\s+view|perspective|view|"
                         r"viewpoint|side|angle)\b|\bas\s+you\s+see\s+(?:it|them)\b|\bfrom\s+where\s+you\s+(?:are|stand|sit)\b"
                         r"|\bfor\s+you(?=\s*(?:[,.!?;]|$))|\bfrom\s+the\s+robot\s*'?s\s+(?:side|end)\b")
_BARE_SIDE = re.compile(r"(?<!\byour\s)(?<!\bmy\s)\b(?:the\s+)?(?:(?:far|very|extreme)\s+)?(leftmost|rightmost|left|right)\b"
                        r"(?!\s+of\b|\s*-?\s*hand\b)")


def robot_view(text: str) -> tuple[str, bool]:
    """(text with a robot-view phrase gone and its side words said as the robot's, whether it had one)."""
    if _ROBOT_VIEW.search(text) is None:
        return text, False
    said = _ROBOT_VIEW.sub(" ", text)
    return _BARE_SIDE.sub(lambda m: f"your {m[1]}", said), True


# "closest to me the green one", "nearest you, robot: take the red block": the person's (or robot's) superlative
# said before the noun phrase it ranks -> "the green one closest to me"
_EXTREME_FIRST = re.compile(rf"^\s*(?P<sup>(?:the\s+)?(?:closest|nearest|farthest|furthest)\s+(?:(?:away\s+)?(?:to|from)\s+)?"
                            rf"{_PERSON})\s*[,:;\-\u2014]*\s*(?P<verb>(?:(?:please\s+)?(?:{lx.verb_alternation()})(?:\s+me|\s+up)?\s+)?)"
                            r"(?P<np>(?:the|a|that)\s+[^,;:.!?]+?)\s*(?P<end>[.!?]*)\s*$")


def _extreme_first(text: str) -> str:
    m = _EXTREME_FIRST.match(text)
    if m is None or re.search(r"\b(?:closest|nearest|farthest|furthest)\b", m["np"]):
        return text
    sup = re.sub(r"^the\s+", "", m["sup"])
    return f"{m['verb']}{m['np']} {sup}{m['end']}"


def rephrase(text: str) -> tuple[str, tuple[str, ...]]:
    """`text` with the rewrites above and one note per kind of change; never raises."""
    text = _extreme_first(text)
    text, robots = robot_view(text)
    text, stood = stance(text)
    notes = (["stance"] if stood else []) + (["robot's view"] if robots else [])
    turned = partitive(_antecedent(text))
    if turned != text:
        text, notes = turned, notes + ["partitive"]
    place = any(lx.ACTION_WORDS.get(w) == "place" for w in re.findall(r"[a-z]+", text))
    for kind, pattern, replacement in _RULES:
        if place and pattern in _COMPARATIVES:
            continue  # "slide it closer to me", "move it further away": a move's distance (grounders/adcg/moves.py)
        new = pattern.sub(replacement, text)
        if new != text:
            text = new
            if kind not in notes:
                notes.append(kind)
    text = _FROM_CONTAINER.sub("in ", text)
    text = _TOP_OF.sub(r" the \1 one ", text)
    text = _STRUCTURE_NEAREST.sub(r"\1 near ", text)
    text = _bare_attributes(text)
    text = re.sub(r"\s+", " ", text).strip()
    text = re.sub(r"^(?:[,.;:!?]\s*)+", "", text)
    turned = partitive(text)  # once more: a stance sentence may have stood before it
    if turned != text:
        text = turned
        notes += [] if "partitive" in notes else ["partitive"]
    return text, tuple(f"read the {k} words in their plain form" for k in notes)


__all__ = ["rephrase", "partitive", "stance", "member_superlative", "robot_view"]
