"""A member that stands out of its hand-laid line or group toward a side: "the one sticking out toward
me", "the block that's set back further than the rest", "the one that sits out in front of the other two",
"the cube poking out to my right" (structure_words.standing_out finds the words and the side).

A person means the member that is off the line the others make, that way: in a skewed row the end that
happens to stand nearest is not the one sticking out toward them. `read` grounds the structure said with
it (or a set said with its count, "the three little red ones"), fits a line through the other members
for each one and keeps the member whose offset from that line runs furthest toward the side (in the
person's view; the robot's where the line says so), when it leads the next by OUT_LEAD. None where no
structure is said, it has fewer than three members, or no member stands out clearly: the plain reading
goes on ("the nearest one in the row", structure_words.plain).
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import replace

import numpy as np

from grounders import lexicon as lx
from grounders.adcg import structure_words
from grounders.adcg.scope import sub_scene
from grounders.adcg.symbols import Geometry
from grounders.base import Grounding
from world.scene import Scene

OUT_LEAD = 0.006  # metres: a hand's jitter moves every block a little; the one meant stands out this much more
OUT_MIN = 0.01  # metres: less than this off the line, nothing sticks out
# (leftness, nearness) of each side in the person's view
_TOWARD = {"nearest": (0.0, 1.0), "farthest": (0.0, -1.0), "leftmost": (1.0, 0.0), "rightmost": (-1.0, 0.0)}
_SAID = {"nearest": "person", "farthest": "far side", "leftmost": "left", "rightmost": "right"}
_ACTION = re.compile(r"\b(take|grab|get|pick\s+up|pick|lift|give\s+me|hand\s+me|point\s+at|point\s+to|show\s+me|touch)\b")


def offsets(points: np.ndarray) -> np.ndarray:
    """Each point's offset (a 2-vector) from the line fitted through the other points (their centroid
    and principal direction): what a person sees as how far it sticks out of the line."""
    out = np.zeros_like(points)
    for k in range(len(points)):
        others = np.delete(points, k, axis=0)
        centre = others.mean(axis=0)
        _, _, vt = np.linalg.svd(others - centre)
        along = vt[0]
        d = points[k] - centre
        out[k] = d - along * float(d @ along)
    return out


_STRUCTURE = re.compile(rf"(?:\b(?:the|that|this|my|your)\s+|^)(?P<words>(?:(?!(?:in|of|from|on|the|and|but|one|block|cube)\b)[\w'-]+\s+){{0,3}}?)"
                        rf"(?P<noun>{lx.alternation(lx.CONTAINER_WORDS)})\b(?:\s+of\s+(?:\w+\s+)?(?:blocks|cubes|ones))?")


def structure_phrase(text: str) -> str | None:
    """The structure `text` names ("the back row", "the red cluster of three"), or None."""
    m = _STRUCTURE.search(text.strip())
    return None if m is None or m["noun"] in lx.PLURAL_NOUNS else f"the {m['words']}{m['noun']}"


_COUNTED = re.compile(rf"\b(?:the|those|these)\s+(?:{lx.alternation(w for w, n in lx.NUMBER_WORDS.items() if 3 <= n <= 6)}|[3-6])"
                      r"(?:\s+(?!(?:one|that|which|take|grab|pick|get)\b)[\w-]+){0,3}")


def _counted_set(text: str) -> str | None:
    """'from the three little red, take the one ...': the set said with its count, as a plural the grammar
    reads ("the three little red ones")."""
    m = _COUNTED.search(text)
    if m is None:
        return None
    words = m[0].split()
    return " ".join(words if words[-1] in lx.PLURAL_NOUNS else [*words, "ones"])


def _line_said_in(text: str, span: tuple[int, int]) -> str | None:
    """'the yellow block which pokes out of the line': the line said inside the phrase, with the colour said
    of the block ("the yellow line")."""
    inner = re.search(r"\b(?:of|from)\s+(?:the\s+)?(line|row|column|group)\b", text[span[0]:span[1]])
    phrase = f"the {inner[1]}" if inner else None
    if phrase is None:
        return None
    colours = [w for w in text[:span[0]].split() if w in lx.COLOR_WORDS]
    return phrase.replace("the ", f"the {colours[-1]} ", 1) if colours and colours[-1] not in phrase else phrase


def read(text: str, scene: Scene, structure_of: Callable[[str], tuple[int, ...]],
         ground: Callable[[str, Scene, frozenset[int]], Grounding]) -> Grounding | None:
    """The member standing out that way of the structure said, grounded alone; None to read it plainly."""
    said = structure_words.standing_out(text)
    if said is None:
        return None
    side, span = said
    rest = text[:span[0]] + " " + text[span[1]:]
    inner = structure_phrase(text[span[0]:span[1]].split(" ", 1)[-1])  # "one block in the blue line sticks out"
    described = inner if inner is not None and len(inner.split()) > 2 else None
    phrase = structure_phrase(rest) or described or _line_said_in(text, span) or inner or _counted_set(rest)
    if phrase is None:
        return None
    members = tuple(i for i in structure_of(f"point at {phrase}") if scene.by_id(i) is not None)
    if len(members) < 3:
        return None
    geo = Geometry(scene)
    frame = geo.robot if re.search(r"\b(?:your|the\s+robot's)\s+(?:left|right)\b", text) else geo.user
    pts = np.array([frame[i] for i in members], dtype=float)
    toward = np.array(_TOWARD[side])
    reach = offsets(pts) @ toward
    order = np.argsort(-reach)
    best, second = float(reach[order[0]]), float(reach[order[1]])
    if best < OUT_MIN or best - second < OUT_LEAD:
        return None
    chosen = members[int(order[0])]
    verb = _ACTION.search(text)
    g = ground(f"{verb[1] if verb else 'take'} the {scene.by_id(chosen).kind}", sub_scene(scene, frozenset({chosen})), frozenset())
    note = (f"read {text[span[0]:span[1]].strip()!r} as the member of {phrase!r} ({', '.join(map(str, members))}) "
            f"standing out {best * 100:.1f} cm off the line the others make, toward the {_SAID[side]}",)
    return replace(g, referents=(chosen,), probabilities={chosen: 1.0}, ambiguous=False, reason=None,
                   confidence=max(g.confidence, 0.5), notes=g.notes + note)


__all__ = ["OUT_LEAD", "OUT_MIN", "offsets", "read"]
