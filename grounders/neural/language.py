"""Splitting an instruction for the neural grounder: the action, the referring expression,
the destination of a place, and the self-referential part that stage 1 scores.

    "pick up the blue cup"                 -> pick,  "the blue cup"
    "put the red block on the green block" -> place, "the red block", on, "the green block"
    "no, the one on the left"              -> None,  "the one on the left"

INGRESS grounds "candidate objects from self-referential sub-expressions" first (section
4.1): `self_part` cuts a camera-frame expression at its first relation phrase and drops
direction words ("the leftmost red block" -> "the red block").
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from grounders import lexicon as lx
from grounders.lexicon import DESTINATION_PHRASES, NEURAL_DIRECTION_WORDS, ON_PHRASES, RELATION_MARKS

ACTION_PATTERNS = (
    (re.compile(r"^(?:pick up|pick|grab|take|get|lift|hand me|give me|bring me|fetch)\b"), "pick"),
    (re.compile(r"^(?:point (?:at|to)|point|show me|where is|find)\b"), "point"),
    (re.compile(r"^(?:put|place|move|set|stack|drop)\b"), "place"),
)
# Words said around an expression that name no object: stripped from the front.
FILLERS = {"no", "nope", "not", "yes", "yeah", "ok", "okay", "please", "can", "could", "would", "you", "i",
           "want", "mean", "meant", "actually", "oh", "um", "uh", "now", "then", "and", "so", "well", "robot",
           "instead", "rather", "sorry"}
# Where a place instruction's destination starts, longest first (grounders/lexicon.py).
DESTINATION = re.compile(r"\s(" + lx.alternation(DESTINATION_PHRASES) + r")\s(?!the (?:left|right)\b|your\b|my\b)")
RELATION_MARK = re.compile(r"\s(?:" + "|".join(RELATION_MARKS) + r")\b")
DIRECTION_WORDS = NEURAL_DIRECTION_WORDS
MAX_CHARS = 1000


@dataclass(frozen=True)
class Instruction:
    """An utterance taken apart: what to do, to what, and where to."""

    action: str | None
    expression: str
    relation: str | None = None
    destination: str | None = None


def parse_instruction(text: str) -> Instruction:
    """Action verb, referring expression and (for a place) relation and destination expression."""
    words = re.sub(r"[^a-z0-9' ]+", " ", text.lower()).split()
    while words and words[0] in FILLERS:
        words.pop(0)
    rest = " ".join(words)
    action = None
    for pattern, name in ACTION_PATTERNS:
        m = pattern.match(rest)
        if m:
            action, rest = name, rest[m.end():].strip()
            break
    rest = re.sub(r"^(?:up|at|to)\s", "", rest)
    if action == "place":
        marks = list(DESTINATION.finditer(" " + rest + " "))
        if marks:
            m = marks[-1]
            expression = (" " + rest)[: m.start()].strip()
            destination = (" " + rest + " ")[m.end():].strip()
            relation = "on" if m.group(1) in ON_PHRASES else m.group(1)
            return Instruction(action, expression, relation, destination)
    return Instruction(action, rest)


def self_part(camera_text: str) -> str:
    """The self-referential sub-expression: up to the first relation phrase, no direction words."""
    m = RELATION_MARK.search(" " + camera_text)
    head = (" " + camera_text)[: m.start()] if m else camera_text
    words = [w for w in head.split() if w not in DIRECTION_WORDS]
    return " ".join(words) if words else "the one"


def is_relational(camera_text: str) -> bool:
    """Whether the expression says more than the object itself (a relation or a direction)."""
    return bool(RELATION_MARK.search(" " + camera_text)) or bool(DIRECTION_WORDS & set(camera_text.split()))


PRONOUNS = {"it", "that", "this", "them", "one"}

__all__ = ["Instruction", "parse_instruction", "self_part", "is_relational", "FILLERS", "MAX_CHARS", "PRONOUNS"]
