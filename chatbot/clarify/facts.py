"""Geometric facts about an object among its peers, as the user sees the table.

Shared by the template describer (to say "on the left"), the template grounder (to
read it back) and the simulated user (to judge whether a question is true of its
target). Directions are the user's (world/frames.py) unless the words say "your".

Position words: left, right, front (nearest the user), back (farthest), middle.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

from grounders.lexicon import (
    DESCRIBED_RELATIONS,
    NEXT_TO_SYNONYMS,
    POSITION_PHRASES,
    POSITION_SYNONYMS,
    POSITION_WORDS,
)
from world import space
from world.scene import Scene, SceneObject
from world.space import EXTREME_SAY, EXTREME_TIE, TABLE_CENTRE

MARGIN = EXTREME_SAY  # metres: a describer only calls an object "leftmost" when it is clearly so
TRUE_MARGIN = EXTREME_TIE  # metres: the user accepts "on the left" for a near tie
RELATION_WORDS = DESCRIBED_RELATIONS


def coords(obj: SceneObject, scene: Scene, frame: str = "user") -> tuple[float, float]:
    """(leftness, nearness) of `obj` in the user's (or the robot's) frame."""
    return space.coords(obj, scene.user, frame)


def _axis_value(obj: SceneObject, word: str, scene: Scene, frame: str) -> float:
    """Bigger means more `word`: more left, more right, nearer (front), farther (back)."""
    return space.axis_value(obj, word, scene.user, frame)


def extreme_margin(obj: SceneObject, peers: Iterable[SceneObject], word: str, scene: Scene,
                   frame: str = "user") -> float:
    """How much more `word` (left/right/front/back) `obj` is than every other peer, metres.

    Negative when some peer is further that way; +inf when there are no other peers.
    """
    mine = _axis_value(obj, word, scene, frame)
    others = [_axis_value(p, word, scene, frame) for p in peers if p.id != obj.id]
    return mine - max(others) if others else math.inf


def middle_margin(obj: SceneObject, peers: Iterable[SceneObject], scene: Scene, frame: str = "user") -> float:
    """For 3+ peers: how much closer `obj` is to the centre of their spread than any other peer.

    Measured on the axis (left-right or near-far) where the peers spread most; negative
    when another peer is closer to the centre or `obj` is an extreme.
    """
    peers = list(peers)
    if len(peers) < 3:
        return -math.inf
    spreads = []
    for word in ("left", "front"):
        values = [_axis_value(p, word, scene, frame) for p in peers]
        spreads.append((max(values) - min(values), word))
    _, word = max(spreads)
    values = {p.id: _axis_value(p, word, scene, frame) for p in peers}
    centre = 0.5 * (max(values.values()) + min(values.values()))
    mine = abs(_axis_value(obj, word, scene, frame) - centre)
    others = [abs(v - centre) for i, v in values.items() if i != obj.id]
    return min(others) - mine


def position_word(obj: SceneObject, peers: Iterable[SceneObject], scene: Scene, margin: float = MARGIN,
                  frame: str = "user") -> str | None:
    """The clearest position word for `obj` among `peers` ('left', ..., 'middle'), or None."""
    peers = list(peers)
    if len([p for p in peers if p.id != obj.id]) == 0:
        return None
    scored = [(extreme_margin(obj, peers, w, scene, frame), w) for w in ("left", "right", "front", "back")]
    scored.append((middle_margin(obj, peers, scene, frame), "middle"))
    best_margin, best = max(scored)
    return best if best_margin >= margin else None


def position_true(obj: SceneObject, peers: Iterable[SceneObject], word: str, scene: Scene,
                  frame: str = "user") -> bool:
    """Whether a person would agree that `obj` is the one `word` ('left', ...) among `peers`."""
    peers = list(peers)
    if word == "middle":  # not an extreme on the main axis: "the middle one" of three or four
        return middle_margin(obj, peers, scene, frame) >= -TRUE_MARGIN or all(
            extreme_margin(obj, peers, w, scene, frame) < -TRUE_MARGIN for w in ("left", "right", "front", "back"))
    return extreme_margin(obj, peers, word, scene, frame) >= -TRUE_MARGIN


def region_margin(obj: SceneObject, word: str, scene: Scene, frame: str = "user") -> float:
    """How far (metres) `obj` is into the table region `word` (left / right / front / back / middle);
    negative when outside (world/space.py's `region_margin`)."""
    return space.region_margin(obj, word, scene.user, frame)


def relation_word(obj: SceneObject, other: SceneObject, scene: Scene) -> str:
    """'left of', 'right of', 'in front of', 'behind' or 'next to' (user frame)."""
    return space.plain_relation(obj, other, scene.user)


def relation_true(obj: SceneObject, other: SceneObject, relation: str, scene: Scene) -> bool:
    """Whether `obj` stands in `relation` to `other` as a person would say it (world/space.py)."""
    relation = space.NEXT_TO if relation in NEXT_TO_SYNONYMS else relation
    return relation in space.RELATIONS and space.relation_holds(relation, obj, other, scene.user)


def distance(a: SceneObject, b: SceneObject) -> float:
    return space.distance(a, b)


__all__ = ["POSITION_WORDS", "POSITION_PHRASES", "POSITION_SYNONYMS", "RELATION_WORDS", "TABLE_CENTRE",
           "region_margin", "coords",
           "extreme_margin", "middle_margin", "position_word", "position_true", "relation_word",
           "relation_true", "distance"]
