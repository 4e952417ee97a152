"""Geometric facts about an object among its peers, as the user sees the table.

Shared by the template describer (to say "on the left"), the template grounder (to
read it back) and the simulated user (to judge whether a question is true of its
target). Directions are the user's (world/frames.py) unless the words say "your".

Position words: left, right, front (nearest the user), back (farthest), middle.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

from world.frames import frame_coords
from world.scene import Scene, SceneObject

POSITION_WORDS = ("left", "right", "front", "back", "middle")
POSITION_PHRASES = {"left": "on the left", "right": "on the right", "front": "in front",
                    "back": "at the back", "middle": "in the middle"}
# Word -> position word, for reading descriptions back.
POSITION_SYNONYMS = {"left": "left", "leftmost": "left", "right": "right", "rightmost": "right",
                     "front": "front", "near": "front", "nearest": "front", "closest": "front", "closer": "front",
                     "back": "back", "rear": "back", "far": "back", "farthest": "back", "furthest": "back",
                     "further": "back", "behind": "back", "middle": "middle", "center": "middle",
                     "centre": "middle", "between": "middle"}
RELATION_WORDS = ("next to", "left of", "right of", "in front of", "behind")
MARGIN = 0.04  # metres: a describer only calls an object "leftmost" when it is clearly so
TRUE_MARGIN = 0.015  # metres: the user accepts "on the left" for a near tie


def coords(obj: SceneObject, scene: Scene, frame: str = "user") -> tuple[float, float]:
    """(leftness, nearness) of `obj` in the user's (or the robot's) frame."""
    return frame_coords(obj.position, frame, scene.user)


def _axis_value(obj: SceneObject, word: str, scene: Scene, frame: str) -> float:
    """Bigger means more `word`: more left, more right, nearer (front), farther (back)."""
    left, near = coords(obj, scene, frame)
    return {"left": left, "right": -left, "front": near, "back": -near}[word]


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


TABLE_CENTRE = (0.525, 0.0)  # the middle of the reachable area, robot frame


def region_margin(obj: SceneObject, word: str, scene: Scene, frame: str = "user") -> float:
    """How far (metres) `obj` is into the table region `word` (left / right / front / back / middle).

    Left means left of the table's centre line as the user sees it; middle, within 8 cm
    of the centre both ways. Negative when outside.
    """
    left, near = coords(obj, scene, frame)
    c_left, c_near = frame_coords((*TABLE_CENTRE, 0.0), frame, scene.user)
    d_left, d_near = left - c_left, near - c_near
    if word == "middle":
        return 0.08 - max(abs(d_left), abs(d_near))
    return {"left": d_left, "right": -d_left, "front": d_near, "back": -d_near}[word]


def relation_word(obj: SceneObject, other: SceneObject, scene: Scene) -> str:
    """'left of', 'right of', 'in front of', 'behind' or 'next to' (user frame)."""
    ol, on = coords(obj, scene)
    tl, tn = coords(other, scene)
    d_left, d_near = ol - tl, on - tn
    if math.hypot(d_left, d_near) < 0.12:
        return "next to"
    if abs(d_left) >= abs(d_near):
        return "left of" if d_left > 0 else "right of"
    return "in front of" if d_near > 0 else "behind"


def relation_true(obj: SceneObject, other: SceneObject, relation: str, scene: Scene) -> bool:
    """Whether `obj` stands in `relation` to `other` as a person would say it."""
    ol, on = coords(obj, scene)
    tl, tn = coords(other, scene)
    dist = math.hypot(ol - tl, on - tn)
    if relation in ("next to", "near", "beside", "by"):
        return dist < 0.2
    if relation in ("on", "under"):
        above = obj.position[2] > other.position[2]
        return dist < 0.03 and above == (relation == "on")
    d = {"left of": ol - tl, "right of": tl - ol, "in front of": on - tn, "behind": tn - on}.get(relation)
    return d is not None and d > 0.0


def distance(a: SceneObject, b: SceneObject) -> float:
    return math.dist(a.position[:2], b.position[:2])


__all__ = ["POSITION_WORDS", "POSITION_PHRASES", "POSITION_SYNONYMS", "RELATION_WORDS", "TABLE_CENTRE",
           "region_margin", "coords",
           "extreme_margin", "middle_margin", "position_word", "position_true", "relation_word",
           "relation_true", "distance"]
