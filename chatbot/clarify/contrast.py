"""Question wording that names the difference: what tells the asked object from the other candidates.

`contrast(description, obj, others, scene)` takes a describer's words for `obj`; when they
already single `obj` out among the candidates (read among them, among.py) they stay. Else it
(1) drops the colour or size words every candidate shares ("the small block" among small
blocks tells nothing), then (2) when what is left still fits other candidates, adds the
position among them that singles `obj` out, in the user's frame ("the block on the left").
A description that names a relation gets (1) only: the grounder's fit judges the relation.
"""

from __future__ import annotations

from chatbot.clarify.among import ground_among
from chatbot.clarify.answers import tokens
from chatbot.clarify.belief import RELATION_STARTS
from grounders.lexicon import POSITION_PHRASES, SIZE_SYNONYMS
from world.scene import COLORS, Scene, SceneObject

POSITIONS = ("left", "right", "front", "back", "middle")


def _singles_out(text: str, obj: SceneObject, ids: list[int], scene: Scene) -> bool | None:
    """Whether `text`, read among `ids`, means `obj` alone (None: the words say nothing here)."""
    probs = ground_among(text, ids, scene)
    if probs is None:
        return None
    i = ids.index(obj.id)
    return bool(probs[i] >= 0.5 and probs.max() == probs[i])


def contrast(description: str, obj: SceneObject, others: list[SceneObject], scene: Scene) -> str:
    """`description` reworded to name what tells `obj` from `others` (module docstring)."""
    if not others:
        return description
    ids = [o.id for o in [obj, *others]]
    if _singles_out(description, obj, ids, scene):
        return description
    words = description.split()
    low = tokens(description)
    head_len = next((k for k, w in enumerate(low) if k > 0 and w in RELATION_STARTS and w not in ("left", "right")),
                    len(low))
    everyone = [obj, *others]
    shared_color = all(o.color == obj.color for o in everyone)
    shared_size = all(o.size == obj.size for o in everyone)
    kept = []
    for k, w in enumerate(words):
        t = w.lower().strip(",.!?")
        in_head = k < head_len
        if in_head and ((shared_color and t in COLORS) or (shared_size and SIZE_SYNONYMS.get(t) == obj.size
                                                                and t in ("small", "medium", "large", "big",
                                                                          "little", "tiny"))):
            continue
        kept.append(w)
    text = " ".join(kept) if kept else description
    if head_len < len(low):
        return text  # a relation names it ("the mug next to the bowl"): the grounder's fit decides
    verdict = _singles_out(text, obj, ids, scene)
    if verdict or (verdict is None and len(tokens(text)) > 2):  # words among.py cannot read ("labelled coke")
        return text
    for position in POSITIONS:
        candidate = f"{text} {POSITION_PHRASES[position]}"
        if _singles_out(candidate, obj, ids, scene):
            return candidate
    return text


__all__ = ["contrast"]
