"""Referring expressions from an object's attributes and from the geometry the camera sees.

Everything here speaks the camera frame (grounders/neural/perspective.py): "left of"
means further to the robot's left (+y), "in front of" nearer the camera (-x). Relations
come from the regions' depth centroids, so they are what the image shows.

Self-referential: "the blue cup", "small red block", "the stuffed animal" (synonyms
per kind, colour, size). Relational, for an ordered pair (target, context): "the red cup
left of the blue bowl"; with the whole image as context: "the leftmost block", "the cup
on the right". Some phrasings and colour x kind pairs are kept for the test split.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass

from world.space import AXIS_MIN, NEXT_TO_CLOSE, STACK_XY_CAMERA

KIND_WORDS = {
    "block": ("block", "cube"), "mug": ("mug", "cup"), "can": ("can", "tin"), "bottle": ("bottle",),
    "bowl": ("bowl",), "ball": ("ball", "sphere"), "duck": ("duck", "rubber duck"),
    "teddy": ("teddy", "bear", "teddy bear", "stuffed animal"), "lego": ("lego", "brick", "lego brick"),
}
SIZE_WORDS = {"small": ("small", "little"), "medium": ("medium",), "large": ("large", "big")}

SELF_TEMPLATES = {
    # Post-nominal colours ("the cup which is blue", "the cup in blue") so that the held-out
    # "the cup that is blue" is a new wording of a known order, not a new order.
    "train": ("the {c} {k}", "the {c} {k}", "{c} {k}", "the {k}", "the {s} {c} {k}", "a {c} {k}",
              "the {c} one", "the {s} {k}", "the {k} which is {c}", "the {k} in {c}", "the {c} coloured {k}",
              "the {s} {k} which is {c}", "the {c} {k} which is {s}"),
    "test": ("that {c} {k}", "the {k} that is {c}", "the {s} {c} {k}"),
}
# Colour x kind pairs that never appear in training scenes (they are recoloured there).
HELD_OUT_COMBOS = frozenset({("blue", "mug"), ("red", "duck"), ("green", "can"), ("yellow", "block"),
                             ("purple", "ball"), ("orange", "bowl"), ("white", "teddy"), ("pink", "bottle")})

RELATION_PHRASES = {  # camera-frame relation -> phrases (the test split adds phrasings)
    "left of": {"train": ("left of",), "test": ("to the left of",)},
    "right of": {"train": ("right of",), "test": ("to the right of",)},
    "in front of": {"train": ("in front of",), "test": ("in front of",)},
    "behind": {"train": ("behind",), "test": ("behind",)},
    "next to": {"train": ("next to", "beside"), "test": ("next to",)},
    "near": {"train": ("near", "close to"), "test": ("near",)},
    "on top of": {"train": ("on top of", "on", "above"), "test": ("on top of",)},
    "under": {"train": ("under", "below"), "test": ("under",)},
}
NEXT_TO_M = NEXT_TO_CLOSE  # centroids closer than this are "next to" / "near" each other
AXIS_M = AXIS_MIN  # a left/right or front/behind offset below this is too small to name


@dataclass(frozen=True)
class RegionFact:
    """What the expression generator knows of one region: the object and where the camera saw it."""

    object_id: int
    kind: str
    color: str
    size: str
    centroid: tuple[float, float, float]  # robot frame, from depth
    height: float = 0.05  # the object's height, for stacking


def kind_word(kind: str, rng: random.Random) -> str:
    return rng.choice(KIND_WORDS[kind])


def self_expression(fact: RegionFact, rng: random.Random, split: str = "train") -> str:
    """One self-referential expression for `fact`, drawn from `split`'s templates."""
    template = rng.choice(SELF_TEMPLATES[split])
    return template.format(c=fact.color, k=kind_word(fact.kind, rng), s=rng.choice(SIZE_WORDS[fact.size]))


def describe_plain(fact: RegionFact, with_size: bool = False) -> str:
    """The canonical short description 'the blue mug' (or 'the small blue mug')."""
    size = f"{fact.size} " if with_size else ""
    return f"the {size}{fact.color} {KIND_WORDS[fact.kind][0]}"


def relations(a: RegionFact, b: RegionFact) -> list[str]:
    """Camera-frame relations that hold for target `a` and context `b`, most telling first."""
    ax, ay, az = a.centroid
    bx, by, bz = b.centroid
    horizontal = math.hypot(ax - bx, ay - by)
    out = []
    if horizontal < STACK_XY_CAMERA and az > bz + 0.5 * min(a.height, b.height):
        out.append("on top of")
    if horizontal < STACK_XY_CAMERA and bz > az + 0.5 * min(a.height, b.height):
        out.append("under")
    if out:
        return out
    dleft, dfar = ay - by, ax - bx  # +: further left / further from the camera
    if abs(dleft) > AXIS_M and abs(dleft) >= abs(dfar):
        out.append("left of" if dleft > 0 else "right of")
    if abs(dfar) > AXIS_M and abs(dfar) > abs(dleft):
        out.append("behind" if dfar > 0 else "in front of")
    if horizontal < NEXT_TO_M:
        out.append("next to" if abs(dleft) >= abs(dfar) else "near")
    return out


def relational_expression(a: RegionFact, b: RegionFact, relation: str, rng: random.Random,
                          split: str = "train") -> str:
    """'the red cup left of the blue bowl': target words, a phrase for `relation`, context words."""
    target = rng.choice((f"the {a.color} {kind_word(a.kind, rng)}", f"the {kind_word(a.kind, rng)}",
                         f"the {a.color} one"))
    context = rng.choice((f"the {b.color} {kind_word(b.kind, rng)}", f"the {kind_word(b.kind, rng)}"))
    return f"{target} {rng.choice(RELATION_PHRASES[relation][split])} {context}"


def image_relations(a: RegionFact, others: list[RegionFact]) -> list[str]:
    """Whole-image relations of `a` among the regions that look like it (same kind, or kind and colour).

    'leftmost' / 'on the left' need at least one look-alike; the offsets must be clear.
    """
    return image_relations_with_peers(a, others)[0]


def image_relations_with_peers(a: RegionFact, others: list[RegionFact]) -> tuple[list[str], list[RegionFact]]:
    """`image_relations` and the look-alikes they were judged against (empty when none hold)."""
    for peers in ([o for o in others if o.kind == a.kind and o.color == a.color],
                  [o for o in others if o.kind == a.kind]):
        out = []
        if not peers:
            continue
        lefts = [a.centroid[1] - o.centroid[1] for o in peers]
        fars = [a.centroid[0] - o.centroid[0] for o in peers]
        if min(lefts) > AXIS_M:
            out.append("leftmost")
        if max(lefts) < -AXIS_M:
            out.append("rightmost")
        if min(fars) > AXIS_M:
            out.append("farthest")
        if max(fars) < -AXIS_M:
            out.append("closest")
        if out:
            return out, peers
    return [], []


IMAGE_PHRASES = {"leftmost": ("the leftmost {k}", "the {k} on the left", "the left {k}"),
                 "rightmost": ("the rightmost {k}", "the {k} on the right", "the right {k}"),
                 "farthest": ("the farthest {k}", "the {k} at the back", "the back {k}"),
                 "closest": ("the closest {k}", "the {k} in front", "the front {k}")}


def image_expression(a: RegionFact, relation: str, rng: random.Random, with_color: bool) -> str:
    """'the leftmost block', 'the red cup on the right': `a` against the whole image."""
    noun = f"{a.color} {kind_word(a.kind, rng)}" if with_color else kind_word(a.kind, rng)
    return rng.choice(IMAGE_PHRASES[relation]).format(k=noun)


def unique_self_expression(a: RegionFact, facts: list[RegionFact], rng: random.Random,
                           split: str = "test") -> str | None:
    """A self-referential expression that fits `a` alone among `facts`, or None if none does."""
    others = [f for f in facts if f.object_id != a.object_id]
    if not any(o.kind == a.kind and o.color == a.color for o in others):
        template = rng.choice(("that {c} {k}", "the {k} that is {c}") if split == "test" else ("the {c} {k}",))
        return template.format(c=a.color, k=kind_word(a.kind, rng))
    if not any(o.kind == a.kind and o.color == a.color and o.size == a.size for o in others):
        return f"the {rng.choice(SIZE_WORDS[a.size])} {a.color} {kind_word(a.kind, rng)}"
    return None


__all__ = ["KIND_WORDS", "SIZE_WORDS", "SELF_TEMPLATES", "HELD_OUT_COMBOS", "RELATION_PHRASES", "IMAGE_PHRASES",
           "RegionFact", "self_expression", "describe_plain", "relations", "relational_expression",
           "image_relations", "image_relations_with_peers", "image_expression", "unique_self_expression", "kind_word"]
