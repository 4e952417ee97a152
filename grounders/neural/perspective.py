"""Perspective correction (INGRESS section 6.5) as a rewrite of direction words.

The networks speak the head camera's frame, which is the robot's own frame: the camera
sits on the robot's side looking forward (+x), so image-left is the robot's left (+y),
"in front" means toward the camera (-x) and "at the back" away from it (+x). People
speak their own frame (`scene.user`, world/frames.py): unqualified and "my" directions
are the user's, "your" directions are the robot's. INGRESS reprojects boxes into the
speaker's viewpoint; with only four viewpoints, all axis-aligned, rotating the words is
the same correction and keeps one set of weights for every place the user stands:

    to_camera("the cup on the left", user="front")  -> "the cup on the right"
    to_speaker("the cup on the right", user="front") -> "the cup on the left"

A direction phrase has a role (relation "left of", region "on the left", superlative
"leftmost", adjective "the left cup") and a direction L, R, F (toward the viewer) or
B (away); the rewrite keeps the role and rotates the direction.
"""

from __future__ import annotations

import re

from world.frames import LEFT, NEAR, ROBOT_LEFT, ROBOT_NEAR

# The camera frame's unit vectors (robot frame x, y) for each direction.
CAMERA_DIRS = {"L": ROBOT_LEFT, "R": (-ROBOT_LEFT[0], -ROBOT_LEFT[1]), "F": ROBOT_NEAR,
               "B": (-ROBOT_NEAR[0], -ROBOT_NEAR[1])}

# What the networks are trained on: one canonical phrase per role and direction.
CANONICAL = {
    "rel": {"L": "left of", "R": "right of", "F": "in front of", "B": "behind"},
    "region": {"L": "on the left", "R": "on the right", "F": "in front", "B": "at the back"},
    "super": {"L": "leftmost", "R": "rightmost", "F": "closest", "B": "farthest"},
    "adj": {"L": "left", "R": "right", "F": "front", "B": "back"},
}

_D = {"left": "L", "right": "R"}
# (pattern, role, direction or None to read it from group "d", owner group) longest first.
_PATTERNS: list[tuple[re.Pattern[str], str, str | None]] = [
    (re.compile(r"\b(?:(?:to|on) the )?(?P<d>left|right) of\b"), "rel", None),
    (re.compile(r"\bin front of\b"), "rel", "F"),
    (re.compile(r"\b(?:behind|in back of)\b"), "rel", "B"),
    (re.compile(r"\b(?:closest|nearest) to (?P<o>me|you)\b"), "super", "F"),
    (re.compile(r"\b(?:farthest|furthest) from (?P<o>me|you)\b"), "super", "B"),
    # "on the far right" is the networks' "on the right": the side's extreme is the best of that side.
    (re.compile(r"\b(?:on|to|at) (?:the |(?P<o>my|your) )(?:(?:far|very|extreme) )?(?P<d>left|right)"
                r"(?: (?:side|end|edge))?\b"), "region", None),
    (re.compile(r"\b(?:at|in) (?:the )?front\b"), "region", "F"),
    (re.compile(r"\b(?:at|in) the back\b"), "region", "B"),
    (re.compile(r"\b(?P<o>my |your )?(?P<d>left|right)most\b"), "super", None),
    (re.compile(r"\b(?:closest|nearest|frontmost)\b(?! to)"), "super", "F"),
    (re.compile(r"\b(?:farthest|furthest|backmost)\b(?! from)"), "super", "B"),
    (re.compile(r"\bthe (?P<o>my |your )?(?P<d>left|right)\b(?= \w)"), "adj", None),
    # "the front block" is the block nearest the speaker, as "the block in front" is ("the back of ...": a noun).
    (re.compile(r"\bthe (?P<o>my |your )?front\b(?= (?!of\b)\w)"), "adj", "F"),
    (re.compile(r"\bthe (?P<o>my |your )?back\b(?= (?!of\b)\w)"), "adj", "B"),
]
_PROXIMITY = re.compile(r"\b(?:closest|nearest) to\b(?! (?:me|you)\b)")  # "closest to the bowl": a relation, not a direction


def _rotate(direction: str, source: tuple[tuple[float, float], tuple[float, float]],
            target: tuple[tuple[float, float], tuple[float, float]]) -> str:
    """The direction in `target` (left, near vectors) that points where `direction` does in `source`."""
    (lx, ly), (nx, ny) = source
    vec = {"L": (lx, ly), "R": (-lx, -ly), "F": (nx, ny), "B": (-nx, -ny)}[direction]
    (tlx, tly), (tnx, tny) = target
    dirs = {"L": (tlx, tly), "R": (-tlx, -tly), "F": (tnx, tny), "B": (-tnx, -tny)}
    return max(dirs, key=lambda d: vec[0] * dirs[d][0] + vec[1] * dirs[d][1])


def _frame(owner: str | None, user: str) -> tuple[tuple[float, float], tuple[float, float]]:
    """The (left, near) vectors of whoever `owner` names: 'your'/'you' the robot, else the user."""
    if owner and owner.strip() in ("your", "you"):
        return ROBOT_LEFT, ROBOT_NEAR
    return LEFT[user], NEAR[user]


def _rewrite(text: str, convert) -> str:
    """Replace each direction phrase by `convert(role, direction, owner)`; one left-to-right pass."""
    text = _PROXIMITY.sub("near", text.lower())
    out, pos = [], 0
    while pos < len(text):
        best = None
        for pattern, role, fixed in _PATTERNS:
            m = pattern.search(text, pos)
            if m and (best is None or m.start() < best[0].start()):
                best = (m, role, fixed)
        if best is None:
            break
        m, role, fixed = best
        groups = m.groupdict()
        direction = fixed or _D[groups["d"]]
        out.append(text[pos:m.start()])
        phrase = convert(role, direction, groups.get("o"))
        # "the block closest to me" -> "the closest block": superlatives go before the noun.
        out.append("\x00" + phrase if role == "super" and m.group(0).endswith((" me", " you")) else phrase)
        pos = m.end()
    out.append(text[pos:])
    joined = re.sub(r"\bthe ([^\x00]*?)\s*\x00(\w+)", r"the \2 \1", "".join(out)).replace("\x00", "")
    return re.sub(r"\s+", " ", joined).strip()


def to_camera(text: str, user: str) -> str:
    """Rewrite the speaker's direction phrases into the camera frame's canonical phrases."""
    def convert(role: str, direction: str, owner: str | None) -> str:
        prefix = "the " if role == "adj" else ""
        return prefix + CANONICAL[role][_rotate(direction, _frame(owner, user), (ROBOT_LEFT, ROBOT_NEAR))]

    return _rewrite(text, convert)


def to_speaker(text: str, user: str) -> str:
    """Rewrite canonical camera-frame phrases (a generated caption) into the user's frame."""
    def convert(role: str, direction: str, owner: str | None) -> str:
        prefix = "the " if role == "adj" else ""
        return prefix + CANONICAL[role][_rotate(direction, (ROBOT_LEFT, ROBOT_NEAR), (LEFT[user], NEAR[user]))]

    return _rewrite(text, convert)


def has_relation(text: str) -> bool:
    """Whether `text` (camera frame) says anything beyond the object itself: stage 2 is needed."""
    words = set(text.split())
    relation_words = {"of", "behind", "front", "back", "next", "near", "beside", "on", "under", "below",
                      "above", "top", "leftmost", "rightmost", "closest", "farthest", "left", "right", "middle"}
    return bool(words & relation_words)


__all__ = ["CANONICAL", "CAMERA_DIRS", "to_camera", "to_speaker", "has_relation"]
