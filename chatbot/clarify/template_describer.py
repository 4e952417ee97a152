"""A template describer and grounder from attributes and geometry: the evaluation stand-in.

`TemplateGrounder` says "the small red mug", "the red mug on the left" or "the red mug
left of the blue ball" from an object's colour / size / kind and its user-frame position
(world/frames.py), and reads such descriptions back into probabilities over objects.
It satisfies the `Grounder` protocol, so `python -m chatbot.evaluate --grounder template`
runs the clarification policies without either real grounder; `--grounder adcg|neural`
uses the real ones. It knows only the words in `claims.py`.

Scoring (soft, so a near tie stays uncertain):
    score(o) = kind(o) * colour(o) * size(o) * position(o) * relation(o)
    a stated attribute that does not match multiplies by 0.005 (kind, colour) or 0.01 (size);
    "left": exp((leftness(o) - max leftness of the phrase's peers) / SIGMA), likewise the others;
    "next to L": exp(-(d(o, L) - min over peers d(p, L)) / space.PEER_DECAY), L weighted by the landmark phrase.
"""

from __future__ import annotations

import math
import time

from chatbot.clarify import facts
from chatbot.clarify.answers import tokens
from chatbot.clarify.claims import NounPhrase, read_claims
from grounders.base import Grounding
from world import space
from world.scene import Scene, SceneObject

SIGMA = space.EXTREME_TIE  # metres: a 5 cm lead in "leftness" makes the leftmost ~30x more likely
MISMATCH = {"kind": 0.005, "color": 0.005, "size": 0.01}  # stated attributes are rarely wrong
PICK_VERBS = frozenset({"pick", "grab", "take", "get", "give", "lift", "fetch", "hand"})
PLACE_VERBS = frozenset({"put", "place", "move", "set", "drop"})
POINT_VERBS = frozenset({"point", "show"})


def _attribute_scores(phrase: NounPhrase, objects: tuple[SceneObject, ...]) -> dict[int, float]:
    scores = {}
    for o in objects:
        s = 1.0
        if phrase.kinds and o.kind not in phrase.kinds:
            s *= MISMATCH["kind"]
        if phrase.colors and o.color not in phrase.colors:
            s *= MISMATCH["color"]
        if phrase.sizes and o.size not in phrase.sizes:
            s *= MISMATCH["size"]
        scores[o.id] = s
    return scores


def _position_score(o: SceneObject, peers: list[SceneObject], word: str, phrase: NounPhrase, scene: Scene) -> float:
    if word == "middle":
        margin = facts.middle_margin(o, peers + ([] if o in peers else [o]), scene, phrase.frame)
        return 1.0 if margin >= 0 else math.exp(max(margin, -1.0) / SIGMA)
    margin = facts.extreme_margin(o, peers, word, scene, phrase.frame)
    return 1.0 if margin >= 0 else math.exp(max(margin, -1.0) / SIGMA)


def phrase_scores(phrase: NounPhrase, scene: Scene) -> dict[int, float]:
    """Unnormalised fit of every object to one noun phrase (attributes, then position words)."""
    scores = _attribute_scores(phrase, scene.objects)
    for o in scene.objects:
        for word in phrase.regions:
            scores[o.id] *= math.exp(min(0.0, facts.region_margin(o, word, scene, phrase.frame)) / SIGMA)
    if phrase.positions and scores:
        top = max(scores.values())
        peers = [o for o in scene.objects if scores[o.id] >= 0.5 * top]
        for o in scene.objects:
            for word in phrase.positions:
                scores[o.id] *= _position_score(o, peers, word, phrase, scene)
    return scores


def _relation_scores(head: dict[int, float], relation: str, landmark: dict[int, float], scene: Scene) -> dict[int, float]:
    top_head = max(head.values())
    peers = [o for o in scene.objects if head[o.id] >= 0.5 * top_head]
    top_land = max(landmark.values())
    out = dict.fromkeys(head, 0.0)
    for lm in scene.objects:
        w = landmark[lm.id] / top_land
        if w < 0.05:
            continue
        others = [p for p in peers if p.id != lm.id] or peers
        d_min = min(facts.distance(p, lm) for p in others)
        for o in scene.objects:
            if o.id == lm.id:
                continue
            closeness = math.exp(-(facts.distance(o, lm) - d_min) / (space.PEER_DECAY if relation == "next to" else space.SIDE_PEER_DECAY))
            side = 1.0 if relation == "next to" else (1.0 if facts.relation_true(o, lm, relation, scene) else 0.02)
            out[o.id] = max(out[o.id], w * closeness * side)
    return {i: head[i] * out[i] for i in head}


def description_probabilities(text: str, scene: Scene) -> dict[int, float]:
    """p(object | description) over every object in `scene`; uniform when nothing is understood."""
    claims = read_claims(text)
    ids = scene.ids
    if not ids:
        return {}
    if claims.empty:
        return {i: 1.0 / len(ids) for i in ids}
    scores = phrase_scores(claims.head, scene)
    if claims.relation is not None and claims.landmark is not None:
        scores = _relation_scores(scores, claims.relation, phrase_scores(claims.landmark, scene), scene)
    total = sum(scores.values())
    if total <= 0:
        return {i: 1.0 / len(ids) for i in ids}
    return {i: s / total for i, s in scores.items()}


class TemplateGrounder:
    """Describe and ground by templates over attributes and geometry (see module docstring)."""

    name = "template"

    def describe(self, obj: SceneObject, scene: Scene) -> str:
        """'the red mug', or 'the small red mug' when another red mug differs in size."""
        same = [o for o in scene.objects if o.kind == obj.kind and o.color == obj.color and o.id != obj.id]
        size = f"{obj.size} " if any(o.size != obj.size for o in same) else ""
        return f"the {size}{obj.color} {obj.kind}"

    def describe_relation(self, obj: SceneObject, other: SceneObject | None, scene: Scene) -> str:
        """'the red mug on the left' (among red mugs), or relative to `other` / the nearest other object."""
        head = f"the {obj.color} {obj.kind}"
        if other is None:
            peers = [o for o in scene.objects if o.kind == obj.kind and o.color == obj.color]
            word = facts.position_word(obj, peers, scene)
            if word is not None:
                return f"{head} {facts.POSITION_PHRASES[word]}"
            landmarks = [o for o in scene.objects if o.kind != obj.kind]
            if not landmarks:
                return head
            other = min(landmarks, key=lambda o: facts.distance(o, obj))
        return f"{head} {facts.relation_word(obj, other, scene)} the {other.color} {other.kind}"

    def ground(self, text: str, scene: Scene) -> Grounding:
        """Ground an instruction or a description; bad input comes back with `reason` set."""
        start = time.perf_counter()
        words = set(tokens(text or ""))
        action = ("pick" if words & PICK_VERBS else "place" if words & PLACE_VERBS
                  else "point" if words & POINT_VERBS else None)
        claims = read_claims(text or "")
        if claims.empty or not scene.objects:
            return Grounding(text=text, grounder=self.name, action=action, reason="no object words I know",
                             seconds=time.perf_counter() - start)
        probs = description_probabilities(text, scene)
        ranked = sorted(probs.items(), key=lambda kv: (-kv[1], kv[0]))
        best, p_best = ranked[0]
        runner = ranked[1][1] if len(ranked) > 1 else 0.0
        return Grounding(text=text, grounder=self.name, referents=(best,), probabilities=probs, action=action,
                         ambiguous=runner >= 0.3 * p_best, confidence=p_best, seconds=time.perf_counter() - start)


__all__ = ["TemplateGrounder", "description_probabilities", "phrase_scores", "SIGMA"]
