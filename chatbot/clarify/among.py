"""Answers read among the current candidates: "the small one", "the one closest to me", "the tallest".

`ground_among(text, ids, scene) -> np.ndarray | None` reads a short answer's claims
(claims.py) and keeps, one claim after another, the candidates it picks out: a colour or
size they have (or, when none has that size, the smaller / larger ones of them), a
superlative or comparative among them ("the tallest", "the bigger one"), a position among
them ("the left one", "the one in the back row", "the one closest to me": the user's frame
unless the words say "your"), a word of a printed label ("the mom one"), a relation to another object ("the one next to the duck",
"the one closest to the bowl", through world/space.py). It returns a distribution over
`ids` (uniform over the survivors) or None when the words say nothing it can use here,
so that the caller falls back to the grounder. The question's context is what the grounder
lacks: among two small mugs and a large one, "the small one" is two of three, never
"nothing small enough on the table".
"""

from __future__ import annotations

import numpy as np

from chatbot.clarify.answers import tokens
from chatbot.clarify.claims import kind_of, read_claims, read_phrase
from grounders.lexicon import RELATION_PHRASES
from world import space
from world.scene import COLORS, Scene, SceneObject

ROW_TIE = 0.04  # metres: candidates this close to the extreme along a direction are in the same row / side
SIZE_TIE = 1e-6  # relative: candidates of equal size tie for "the biggest"
LEAK = 0.005  # probability left to each candidate a claim ruled out (a misread claim is not fatal)

SUPERLATIVES = {  # word -> (measure, larger is meant)
    "biggest": ("volume", True), "largest": ("volume", True), "bigger": ("volume", True),
    "larger": ("volume", True), "smallest": ("volume", False), "smaller": ("volume", False),
    "tallest": ("height", True), "taller": ("height", True), "highest": ("height", True),
    "shortest": ("height", False), "shorter": ("height", False), "lowest": ("height", False),
    "widest": ("radius", True), "wider": ("radius", True), "fattest": ("radius", True),
    "thinnest": ("radius", False), "narrowest": ("radius", False),
}
NEAR_WORDS = frozenset({"closest", "nearest", "closer", "nearer", "near", "close"})
FAR_WORDS = frozenset({"farthest", "furthest", "farther", "further", "far"})
ME_WORDS = frozenset({"me", "i", "myself", "my"})
ROBOT_WORDS = frozenset({"you", "yourself", "robot", "your"})
POSITION_WORDS = {"left": "left", "leftmost": "left", "right": "right", "rightmost": "right", "front": "front",
                  "back": "back", "rear": "back", "behind": "back", "middle": "middle", "center": "middle",
                  "centre": "middle"}


def _measure(obj: SceneObject, what: str) -> float:
    if what == "height":
        return obj.height
    if what == "radius":
        return obj.radius
    return obj.radius * obj.radius * obj.height


def _extreme(objs: list[SceneObject], value, larger: bool, tie: float) -> list[SceneObject]:
    """The objects within `tie` of the largest (or smallest) `value`."""
    values = [value(o) for o in objs]
    best = max(values) if larger else min(values)
    return [o for o, v in zip(objs, values) if abs(v - best) <= tie]


def _landmarks(words: list[str], scene: Scene, exclude: set[int]) -> list[SceneObject]:
    """The objects a landmark phrase ("the duck", "the blue mug") names, outside the candidates."""
    phrase = read_phrase(words)
    if not (phrase.kinds or phrase.colors):
        return []
    found = [o for o in scene.objects if o.id not in exclude
             and (not phrase.kinds or o.kind in phrase.kinds) and (not phrase.colors or o.color in phrase.colors)]
    return found


def _keep(objs: list[SceneObject], kept: list[SceneObject]) -> list[SceneObject]:
    """Narrow to `kept` unless that leaves nothing (a claim no candidate fits says nothing here)."""
    return kept if kept else objs


def _by_distance(objs, words, i, scene, user, exclude, nearest: bool) -> tuple[list[SceneObject], bool]:
    """'closest to me / to you / to the bowl', 'furthest from me', 'the far one': (survivors, whether
    the words after it were used up naming what it is near)."""
    rest = [w for w in words[i + 1:] if w not in ("to", "from", "away", "of", "the", "a", "an", "one", "please")]
    marks = _landmarks(words[i + 1:], scene, exclude) if rest and rest[0] not in ME_WORDS | ROBOT_WORDS else []
    def key(o) -> float:
        if rest and rest[0] in ROBOT_WORDS:
            return -(o.position[0] ** 2 + o.position[1] ** 2) ** 0.5  # nearness to the robot's base
        if marks:
            return -min(space.distance(o, m) for m in marks)
        return space.axis_value(o, "front", user)

    used = bool(rest) and (rest[0] in ME_WORDS | ROBOT_WORDS or bool(marks))
    tie = ROW_TIE / 2 if not used or rest[0] in ME_WORDS else ROW_TIE / 4  # distances from a point are sharper
    return _extreme(objs, key, nearest, tie), used


def _relation_to_it(words: list[str]) -> tuple[int, str] | None:
    """(where it starts, relation) of "next to it" / "left of that": a relation to the object talked about."""
    for i in range(len(words)):
        for phrase, relation in RELATION_PHRASES:
            n = len(phrase)
            if tuple(words[i:i + n]) == phrase and words[i + n:i + n + 1] in (["it"], ["that"], ["this"]):
                return i, relation
    return None


def ground_among(text: str, ids: list[int], scene: Scene, it: SceneObject | None = None) -> np.ndarray | None:
    """`text`'s meaning among the candidates `ids` (module docstring); None when it says nothing usable.

    `it`: the object the conversation is about (the one being moved), for "the one next to it"."""
    words = tokens(text)
    # "right next to", "right behind": an intensifier, not the right-hand side
    words = [w for k, w in enumerate(words) if not (w == "right" and words[k + 1:k + 2] and words[k + 1] in
                                                     ("next", "by", "beside", "behind", "near", "in", "on", "there"))]
    text = " ".join(words)
    if not words or len(ids) < 2:
        return None
    objs = [scene.by_id(i) for i in ids if i in scene.ids]
    if len(objs) < 2:
        return None
    user = scene.user
    claims = read_claims(text)
    frame = claims.head.frame
    start = objs
    understood = False
    head_end = len(words)
    if claims.relation is not None:
        rel_at = next((k for k in range(len(words)) if words[k] in ("next", "beside", "by", "near", "behind", "on",
                                                                   "under", "left", "right", "in", "close", "to")
                       and read_phrase(words[k + 1:]).kinds | read_phrase(words[k + 1:]).colors), len(words))
        head_end = rel_at
    to_it = _relation_to_it(words) if it is not None and claims.relation is None else None
    if to_it is not None:
        head_end = to_it[0]
    head = words[:head_end]
    head_kinds = {k for k in (kind_of(w) for w in head) if k}
    if head_kinds:
        kept = [o for o in objs if o.kind in head_kinds]
        if kept:
            objs = kept
    labelled = [o for o in objs if o.label and set(tokens(o.label)) & set(head)]
    if labelled:  # "the mom one", "the one that says dad": the printed label
        objs, understood = labelled, True
    colors = {w for w in head if w in COLORS}
    if colors:
        kept = [o for o in objs if o.color in colors]
        if not kept:
            return None  # a colour no candidate has: the words mean something else (the grounder may know)
        objs, understood = kept, True
    for k, w in enumerate(head):
        if w in SUPERLATIVES:
            what, larger = SUPERLATIVES[w]
            scale = max(_measure(o, what) for o in objs)
            objs, understood = _extreme(objs, lambda o, what=what: _measure(o, what), larger, SIZE_TIE * scale), True
        elif w in ("small", "little", "tiny", "large", "big", "huge", "medium"):
            size = {"little": "small", "tiny": "small", "big": "large", "huge": "large"}.get(w, w)
            same = [o for o in objs if o.size == size]
            if same and len(same) < len(objs):
                objs = same
            elif not same and size != "medium":  # relative: "the small one" when none is "small"
                objs = _extreme(objs, lambda o: _measure(o, "volume"), size == "large", 0.0)
            understood = True
        elif w in NEAR_WORDS | FAR_WORDS and k + 1 < len(head) and head[k + 1] in POSITION_WORDS:
            continue  # "furthest left": the position word says which way
        elif w in NEAR_WORDS | FAR_WORDS and k + 1 < len(head) and head[k + 1] in ("row", "side", "end", "edge"):
            side = "front" if w in NEAR_WORDS else "back"  # "the close row": the row nearer the user
            objs = _extreme(objs, lambda o, side=side: space.axis_value(o, side, user, frame), True, ROW_TIE)
            understood = True
        elif w in NEAR_WORDS | FAR_WORDS and (w not in ("near", "close") or k + 1 < len(head)):
            objs, used = _by_distance(objs, head, k, scene, user, set(ids), w in NEAR_WORDS)
            understood = True
            if used:
                break  # the rest of the words name what it is close to
        elif w in POSITION_WORDS:
            position = POSITION_WORDS[w]
            if position == "middle":
                if len(objs) >= 3:
                    centre = np.mean([space.coords(o, user, frame)[0] for o in objs])
                    objs = _extreme(objs, lambda o, centre=centre: -abs(space.coords(o, user, frame)[0] - centre), True, ROW_TIE / 2)
            else:
                objs = _extreme(objs, lambda o, position=position: space.axis_value(o, position, user, frame), True, ROW_TIE)
            understood = True
    if claims.relation is not None and claims.landmark is not None:
        marks = _landmarks(words[head_end:], scene, set(ids))
        if marks:
            relation = "next to" if claims.relation in ("on", "in") else claims.relation
            held = [o for o in objs
                    if max(space.relation_score(relation, o, m, user, frame) for m in marks) > space.HOLD_SCORE]
            objs = _keep(objs, held) if len(held) < len(objs) else objs
            if relation == "next to" and len(objs) > 1:
                objs = _extreme(objs, lambda o: -min(space.distance(o, m) for m in marks), True, ROW_TIE / 4)
            understood = True
    if to_it is not None:
        relation = "next to" if to_it[1] in ("on", "in") else to_it[1]
        held = [o for o in objs if space.relation_score(relation, o, it, user, frame) > space.HOLD_SCORE]
        objs = _keep(objs, held) if len(held) < len(objs) else objs
        if relation == "next to" and len(objs) > 1:
            objs = _extreme(objs, lambda o: -space.distance(o, it), True, ROW_TIE / 4)
        understood = True
    if not understood or len(objs) == len(start):
        return None if not understood else np.full(len(ids), 1.0 / len(ids))
    chosen = {o.id for o in objs}
    probs = np.array([1.0 if i in chosen else LEAK for i in ids])
    return probs / probs.sum()


__all__ = ["ground_among", "SUPERLATIVES"]
