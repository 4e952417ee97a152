"""A simulated user who knows the target and answers clarifying questions, for evaluation.

It answers as INGRESS's observation model says (section 5.2.1): truthfully with
probability 0.99, otherwise the opposite. A question is true when the robot points at
the target, or, for a purely verbal question, when its description fits the target by
the user's own reading of the scene (claims.py + facts.py: colour, size, kind, position
among the objects of that kind, relation to a landmark). A truthful "no" comes with a
corrective description with probability `p_describe`, built from the target's
attributes and relations: "no, the red one", "the one on the left", "the one next to the
green ball", or, when the answers so far rule out all but the target, "the other one". A
truthful yes to a verbal question that fits other objects too ("the red mug?" with two red
mugs) adds what tells them apart as often: "yes, the small one" (equation 3 counts a
description with either answer). Corrections come in the phrasings people use in context
("the smallest one", "the one closest to me", "the one furthest from me", "this one" for a
yes). With `partial` (the crowded set, evaluation/crowded.py) a correction names one thing
the target shares with other candidates: an attribute, or a side it is on with others.
The generic baseline only gets yes or no. Every draw comes from one seeded `random.Random`.
"""

from __future__ import annotations

import math
import random
import re
from dataclasses import dataclass

from chatbot.clarify import facts
from chatbot.clarify.claims import Claims, NounPhrase, read_claims
from chatbot.clarify.policies import GENERIC
from chatbot.clarify.session import Ask
from world import space
from world.scene import Scene, SceneObject

SIDE_GROUP = 0.04  # metres: the objects this close to the extreme are all "on the left" (among.py's ROW_TIE)


@dataclass(frozen=True)
class SimUserConfig:
    """How the simulated user behaves."""

    truthful: float = 0.99  # section 5.2.1
    p_describe: float = 0.8  # a truthful "no" comes with a correction this often
    p_bare: float = 0.3  # ... and then without the leading "no," this often ("the red one")
    partial: bool = False  # corrections that narrow but do not settle (the crowded set)


def _matches(phrase: NounPhrase, obj: SceneObject) -> bool:
    return ((not phrase.kinds or obj.kind in phrase.kinds) and (not phrase.colors or obj.color in phrase.colors)
            and (not phrase.sizes or obj.size in phrase.sizes))


def description_of(question: str) -> str:
    """'Do you mean the red mug on the left?' -> 'the red mug on the left'."""
    return re.sub(r"^\s*do you mean\s+", "", question.strip(), flags=re.I).rstrip(" ?.!")


class SimUser:
    """Answers questions about `target_id` in `scene` (see module docstring).

    Args:
        scene: the scene the questions are about.
        target_id: the object the user means.
        seed: seeds every random draw; the same seed and questions give the same answers.
        config: truthfulness and how often corrections come.
    """

    def __init__(self, scene: Scene, target_id: int, seed: int = 0, config: SimUserConfig | None = None):
        self.scene = scene
        self.target = scene.by_id(target_id)
        self.config = config or SimUserConfig()
        self.rng = random.Random(seed)
        self.peers = [o for o in scene.objects if o.kind == self.target.kind]  # what "the mug" can mean
        self.rejected: set[int] = set()
        self.n_unclear = 0  # verbal questions it could not read and answered by the object asked about

    def fits(self, claims: Claims, obj: SceneObject) -> bool | None:
        """Whether the description is true of `obj`; None when it says nothing the user can check."""
        if claims.empty:
            return None
        head = claims.head
        if not _matches(head, obj):
            return False
        described = [o for o in self.scene.objects if _matches(head, o)] or [obj]
        if any(not facts.position_true(obj, described, w, self.scene, head.frame) for w in head.positions):
            return False
        if any(facts.region_margin(obj, w, self.scene, head.frame) < -facts.TRUE_MARGIN for w in head.regions):
            return False
        if claims.relation is None or claims.landmark is None:
            return True
        landmarks = [o for o in self.scene.objects if o.id != obj.id and _matches(claims.landmark, o)]
        for lm in landmarks:
            if not facts.relation_true(obj, lm, claims.relation, self.scene):
                continue
            closest = min(described, key=lambda o: facts.distance(o, lm) if o.id != lm.id else math.inf)
            if claims.relation != "next to" or closest.id == obj.id:
                return True
        return False

    def is_true(self, ask: Ask) -> bool:
        """What a truthful answer to `ask` is."""
        if ask.pointing:
            return ask.object_id == self.target.id
        verdict = self.fits(read_claims(description_of(ask.text)), self.target)
        if verdict is None:
            self.n_unclear += 1
            return ask.object_id == self.target.id
        return verdict

    def answer(self, ask: Ask) -> str:
        """The user's reply to one question."""
        truth = self.is_true(ask)
        honest = self.rng.random() < self.config.truthful
        says_yes = truth if honest else not truth
        if says_yes:
            return self._yes(ask, honest)
        self._remember_no(ask)
        if not honest or ask.kind == GENERIC or self.rng.random() >= self.config.p_describe:
            return self.rng.choice(("no", "nope", "no, not that one"))
        options = self.partial_corrections() if self.config.partial else self.corrections()
        if not options:
            return "no"
        correction = self.rng.choice(options)
        if correction == "the other one" or self.config.partial or self.rng.random() >= self.config.p_bare:
            return f"no, {correction}"
        return correction

    def _yes(self, ask: Ask, honest: bool) -> str:
        """'yes', or 'yes, the small one' when a verbal question fits other objects as well as the target."""
        word = self.rng.choice(("yes", "yeah", "yep", "that's it", "this one", "yes, that one"))
        if not honest or ask.pointing or self.rng.random() >= self.config.p_describe:
            return word
        claims = read_claims(description_of(ask.text))
        also = [o for o in self.peers if o.id != self.target.id and self.fits(claims, o)]
        if not also:
            return word
        word = word if word in ("yes", "yeah", "yep") else "yes"
        self.rejected |= {o.id for o in self.peers if o.id != self.target.id and not self.fits(claims, o)}
        options = self.corrections(among=[self.target, *also])
        return f"{word}, {self.rng.choice(options)}" if options else word

    def _remember_no(self, ask: Ask) -> None:
        if ask.pointing:
            self.rejected.add(ask.object_id)
            return
        claims = read_claims(description_of(ask.text))
        self.rejected |= {o.id for o in self.peers if o.id != self.target.id and self.fits(claims, o)}

    def corrections(self, among: list[SceneObject] | None = None) -> list[str]:
        """Descriptions that single the target out: among all its peers, among those not yet ruled
        out, or (after an ambiguous yes) `among` the ones the question fitted."""
        t, peers = self.target, self.peers
        left = [o for o in peers if o.id not in self.rejected or o.id == t.id]
        options = []
        for group in (peers, left, among or []):
            if len(group) < 2:
                continue
            if sum(o.color == t.color for o in group) == 1:
                options.append(f"the {t.color} one")
            if sum(o.size == t.size for o in group) == 1:
                options.append(f"the {t.size} one")
        word = facts.position_word(t, peers, self.scene)
        if word is not None:
            natural = {"front": "the one closest to me", "back": "the one furthest from me"}
            options.append(natural[word] if word in natural and self.rng.random() < 0.5
                           else f"the one {facts.POSITION_PHRASES[word]}")
        for group in (peers, left):
            volumes = sorted(o.radius * o.radius * o.height for o in group)
            mine = t.radius * t.radius * t.height
            if len(group) >= 2 and mine == volumes[-1] and volumes[-2] < mine:
                options.append("the biggest one")
            if len(group) >= 2 and mine == volumes[0] and volumes[1] > mine:
                options.append("the smallest one")
        landmark = self._landmark()
        if landmark is not None:
            options.append(f"the one next to the {landmark.color} {landmark.kind}")
        if among is None and len(left) == 1 and len(peers) >= 2:  # all others ruled out: "the other one"
            options.append("the other one")
        return list(dict.fromkeys(options))

    def partial_corrections(self) -> list[str]:
        """One attribute the target shares with other candidates, or a side it shares: "the red one"
        among three red, "the one on the left" among the leftmost two (within 4 cm of the extreme)."""
        t, peers = self.target, self.peers
        options = []
        if sum(o.color == t.color for o in peers) >= 2:
            options.append(f"the {t.color} one")
        if sum(o.size == t.size for o in peers) >= 2:
            options.append(f"the {t.size} one")
        for side in ("left", "right", "front", "back"):
            values = [space.axis_value(o, side, self.scene.user) for o in peers]
            best = max(values)
            group = [o for o, v in zip(peers, values) if best - v <= SIDE_GROUP]
            if t in group and 2 <= len(group) < len(peers):
                options.append(f"the one {facts.POSITION_PHRASES[side]}")
        return options

    def _landmark(self) -> SceneObject | None:
        """A nearby object of another kind that the target, and no other peer, is clearly next to."""
        t = self.target
        others = [o for o in self.scene.objects if o.kind != t.kind]
        for lm in sorted(others, key=lambda o: facts.distance(o, t)):
            if sum(o.kind == lm.kind and o.color == lm.color for o in others) != 1:
                continue
            d_t = facts.distance(t, lm)
            if d_t > space.LANDMARK_MAX:
                return None
            if all(facts.distance(p, lm) > d_t + space.LANDMARK_LEAD for p in self.peers if p.id != t.id):
                return lm
        return None


__all__ = ["SimUser", "SimUserConfig", "description_of"]
