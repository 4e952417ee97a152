"""People's words for whose view and which landmark -> the forms both grounders read.

`rephrase(text)` (lower-case text, punctuation kept) returns the rewritten text and a note per
kind of change. Run by grounders/normalize.py before anything else, so the router, ADCG and
the neural grounder read the same words:

    stance         "I'm standing behind you, so ...", "from where I stand", "as you look at me":
                   where the person stands is the scene's `user`; the clause says nothing more
    robot's        "the robot's right", "your base", "the robot's side" -> "your right", "you"
    hands, sides   "left-hand end" -> "left end"; "on my side (of the table)" -> "near me",
                   "on your side" -> "near you", "on the far side" -> "at the back"
    extremes       "farthest to your left" -> "your leftmost"; "nearer to you" -> "nearest to you"
    landmarks      "closest to the tower", "nearest the bowl" -> "next to ...": the nearest to a
                   landmark, not the nearest to the person (that is "closest to me / you")
    clause verbs   "the mug that stands directly behind ...", "the one sitting just above" ->
                   "the mug behind ...", "the one above": posture verbs and "directly" say no more
"""

from __future__ import annotations

import re

_PERSON = r"(?:me|you|u|myself|yourself|the\s+robot|robot|us|the\s+user)"
_STANCE_VERB = r"(?:standing|stood|sitting|sat|positioned|located|placed|stand|sit|am|'m|m)"
_PLACE = r"(?:behind|in\s+front\s+of|across|opposite|facing|at|on|to|beside|next\s+to|by|over|around|near)"
_RULES: list[tuple[str, re.Pattern[str], str]] = [
    # "i'm standing behind you, so ...", "i am at your left side.", "i'm opposite you"
    ("stance", re.compile(rf"(?:^|(?<=[.;,!?]))\s*(?:(?:ok|okay|so|now|note|fyi)\s*,?\s*)?(?:from\s+where\s+)?i\s*(?:'m|am|m)?\s*"
                          rf"(?:{_STANCE_VERB}\s+)?(?:(?:right|over|just)\s+)?{_PLACE}\b[^.;,!?]*?"
                          rf"(?:you|table|side|robot|base|end|corner|arm)\b[^.;,!?]*(?:[.;,!?]+\s*(?:so\b)?|\s+so\b|$)"), " "),
    ("stance", re.compile(r"\b(?:from\s+where\s+i\s*(?:'m|am|m)?\s*(?:standing|stand|am|sitting|sit)|as\s+i\s+see\s+(?:it|them)|"
                          r"the\s+way\s+i\s+see\s+(?:it|them)|from\s+my\s+(?:point\s+of\s+view|perspective|view|viewpoint|angle)|"
                          r"as\s+(?:i|you)\s+(?:look|looking)\s+at\s+(?:it|them|me|you|the\s+table)|as\s+you\s+face\s+me|"
                          r"(?:to|from)\s+the\s+robot\s*,?\s*i\s+mean|i\s+mean)\b"), " "),
    # "from your point of view, robot, which block is farthest to your left": robot's view is said by "your"
    ("stance", re.compile(r"\bfrom\s+your\s+(?:point\s+of\s+view|perspective|view|viewpoint|side)\b"), " "),
    ("robot's", re.compile(r"\b(?:the\s+)?robot\s*'?s\s+(?:own\s+)?(?:arm\s+)?base\b|\b(?:the\s+)?base\s+of\s+the\s+robot\b|"
                           r"\byour\s+(?:own\s+)?base\b|\bthe\s+robot\s+base\b"), " you "),
    ("robot's", re.compile(r"\b(?:the\s+)?robot\s*'?s\b|\byour\s+own\b"), " your "),
    ("hands, sides", re.compile(r"\b(left|right)\s*-?\s*hand(?:ed)?\b(?!\s+(?:me|it|them|over))"), r" \1 "),
    ("hands, sides", re.compile(r"\bon\s+(my|your)\s+(?:(?:own|near)\s+)?(?:side|end|half)(?:\s+of\s+the\s+table)?\b"),
     lambda m: " near me " if m[1] == "my" else " near you "),
    ("hands, sides", re.compile(r"\b(?:on|at|by)\s+the\s+(?:far|back)\s+(?:side|edge|end|half)(?:\s+of\s+the\s+table)?\b"),
     " at the back "),
    ("hands, sides", re.compile(r"\b(?:on|at|by)\s+the\s+(?:near|front)\s+(?:side|edge|end|half)(?:\s+of\s+the\s+table)?\b"),
     " in front "),
    ("hands, sides", re.compile(r"\b(?:on|at|to|toward|towards)\s+(?:the\s+|(my|your)\s+)?(left|right)\s+(?:side|half|edge)"
                                r"(?:\s+of\s+the\s+table)?\b"), lambda m: f" on {m[1] or 'the'} {m[2]} "),
    ("extremes", re.compile(r"\b(?:(?:the\s+)?(?:farthest|furthest|most)|(?:further|farther|more))\s+(?:to|toward|towards|on)\s+"
                            r"(?:the\s+)?(my|your)?\s*(left|right)\b"), lambda m: f" on {m[1] or 'the'} {m[2]} "),
    ("extremes", re.compile(r"\b(?:farthest|furthest|further|farther)\s+(left|right)\b"), r" on the \1 "),
    ("extremes", re.compile(rf"\b(?:closer|nearer)\s+(?=(?:to\s+)?{_PERSON}\b)"), " nearest "),
    ("extremes", re.compile(rf"\b(?:farther|further)\s+(?:away\s+)?from\s+(?={_PERSON}\b)"), " farthest from "),
    ("extremes", re.compile(r"\b(?:farther|further)\s+away\b(?!\s+from)"), " farthest "),
    # "closest to the tower", "nearest the bowl": a landmark, so the relation is "next to" it
    ("landmarks", re.compile(rf"\b(?:closest|nearest|closer|nearer)\s+(?:to\s+(?!{_PERSON}\b|my\b|your\b|"
                             r"the\s+(?:left|right|front|back|middle|centre|center|edge)\b)(?=[a-z0-9])|"
                             r"(?=(?:the|a|an|that|this|those|these|it|them)\s+(?!robot\b|user\b|(?:left|right|front|back|"
                             r"middle|centre|center|edge)\b)))"), " next to "),
    ("clause verbs", re.compile(r"\b(?:(?:that|which)\s+(?:is\s+|are\s+|'s\s+|s\s+)?|(?<=\s))(?:sitting|standing|stands|sits|lying|"
                                r"lies|resting|rests|placed|located|positioned|situated|sat|stood)\s+(?:(?:right|directly|just|"
                                r"immediately|exactly|up|down)\s+)?(?=(?:on|upon|atop|under|underneath|beneath|below|above|over|"
                                r"behind|in\s+front|next|beside|by|near|left|right|between|in|across|to)\b)"), " "),
    ("clause verbs", re.compile(r"\b(?:directly|immediately|exactly|just|(?<!the )(?<!your )(?<!my )(?<!on )(?<!to )right)\s+(?=(?:on|upon|atop|under|underneath|beneath|below|"
                                r"above|over|behind|in\s+front|next|beside|between|across)\b)"), ""),
]


def rephrase(text: str) -> tuple[str, tuple[str, ...]]:
    """`text` with the rewrites above and one note per kind of change; never raises."""
    notes = []
    for kind, pattern, replacement in _RULES:
        new = pattern.sub(replacement, text)
        if new != text:
            text = new
            if kind not in notes:
                notes.append(kind)
    text = re.sub(r"\s+", " ", text).strip()
    text = re.sub(r"^(?:[,.;:!?]\s*)+", "", text)
    return text, tuple(f"read the {k} words in their plain form" for k in notes)


__all__ = ["rephrase"]
