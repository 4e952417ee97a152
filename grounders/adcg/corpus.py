"""The ADCG corpus: instructions over `world.generate` scenes with phrase-level gold groundings.

`build_corpus(n, seed)` draws a scene (blocks arrangements and tabletop clutter, 4..12
objects, every user position), a family (`families.py`), and a command form (pick /
point / place / a bare noun phrase, with politeness and filler now and then), and keeps
the example only if the tokenizer reads the text back to exactly the tree's words.
`split(examples, holdout, seed)` holds whole families out for the test set while every
cluster keeps a family in training (the test measures phrasings the model never saw of
meanings it did).
"""

from __future__ import annotations

import random
from collections.abc import Iterator
from dataclasses import dataclass, field
from functools import lru_cache
from typing import Any

from nltk import Tree

from grounders.adcg.families import FAMILIES
from grounders.adcg.families_between import place_between
from grounders.adcg.realize import CONTAINER_SYNONYMS, Realizer, gold_of, leaf, node
from grounders.adcg.tokens import tokenize
from grounders.lexicon import BUT_ONE_WORDS
from world.generate import generate
from world.scene import Scene

# "hand_*": the same arrangement laid by hand (world/generators/hand.py): skewed, bent, touching, off-centre.
GENERATORS = (("mixed", 5), ("row", 2), ("column", 2), ("tower", 2), ("group", 1), ("scatter", 1), ("tabletop", 3),
              ("hand_mixed", 3), ("hand_row", 1), ("hand_column", 1), ("hand_tower", 1))
HYPHENATED = {"next_to_last", "second_to_last", "last_but_one"} | {w for w in BUT_ONE_WORDS}
USERS = (("front", 4), ("behind", 2), ("left", 1), ("right", 1))
PICK_VERBS = [("VB", "pick", "up"), ("VB", "pick", "up"), ("VB", "grab", None), ("VB", "take", None),
              ("VB", "lift", None), ("VB", "get", None), ("VB", "pick", "up_after")]
POINT_VERBS = ["point_at", "point_to", "show_me", "touch"]
PLACE_VERBS = ["put", "put", "place", "set", "move"]
PREFIXES = ["could you please", "please", "pls", "can you", "i want you to", "could you", "now", "robot ,"]
PLACE_FAMILIES = {"place_on": "place", "place_rel": "place", "place_between": "place"}


@dataclass(frozen=True)
class Example:
    """One instruction with its scene recipe, gold tree and each phrase's gold grounding."""

    family: str
    cluster: str
    scene_spec: tuple[str, int, int, str]  # generator, seed, n_objects, user
    text: str
    words: tuple[str, ...]
    tree: str  # the gold tree, bracketed, words at the leaves
    gold: dict[str, str]  # "NP:0:3" -> "obj:4" (label:start:end -> grounding key)
    action: str | None
    referents: tuple[int, ...]
    destination: dict[str, str] | None = None  # {"relation": "on", "landmark": "obj:5"}
    meta: dict[str, Any] = field(default_factory=dict)

    def scene(self) -> Scene:
        return cached_scene(tuple(self.scene_spec))


def _weighted(rng: random.Random, table) -> str:
    names, weights = zip(*table)
    return rng.choices(names, weights=weights)[0]


def _command(rz: Realizer, np_tree: Tree) -> tuple[Tree, str | None]:
    roll = rz.rng.random()
    if roll < 0.3:
        return node("S", np_tree), None
    if roll < 0.42:
        verb = rz.rng.choice(POINT_VERBS)
        return node("S", node("VP", leaf("VB", verb), np_tree, gold="point")), "point"
    tag, verb, particle = rz.rng.choice(PICK_VERBS)
    if particle == "up":
        vp = node("VP", leaf(tag, verb), leaf("RP", "up"), np_tree, gold="pick")
    elif particle == "up_after" and len(np_tree.leaves()) <= 4:
        vp = node("VP", leaf(tag, verb), np_tree, leaf("RP", "up"), gold="pick")
    else:
        vp = node("VP", leaf(tag, "grab" if particle else verb), np_tree, gold="pick")
    return node("S", vp), "pick"


def _place(rz: Realizer, family: str) -> tuple[Tree, tuple[int, ...], dict[str, str]] | None:
    from grounders.adcg.families import REL_PREPS, related

    patient, referents = node("NP", leaf("PRP", "it"), gold="it"), ()
    if rz.rng.random() < 0.35:
        target = rz.rng.choice(rz.geo.ids)
        tree = rz.np_object(target)
        if tree is not None:
            patient, referents = tree, (target,)
    exclude = referents[0] if referents else None
    if family == "place_between":
        got = place_between(rz, patient, exclude)
        return (got[0], referents, got[1]) if got is not None else None
    if family == "place_on":
        towers = [c for c in rz.containers if c.type == "tower"]
        if towers and rz.rng.random() < 0.3 and exclude not in towers[0].members:
            tower = towers[0] if len(towers) == 1 else None
            if tower is None:
                return None
            cont = node("NP", leaf("DT", "the"), leaf("NN", rz.rng.choice(CONTAINER_SYNONYMS["tower"])), gold=tower.key())
            dest = rz.pp("on_top_of", cont, "on")
            return _place_vp(rz, patient, dest), referents, {"relation": "on", "landmark": tower.key()}
        lm = rz.rng.choice([i for i in rz.geo.ids if i != exclude] or [None])
        lm_tree = rz.np_object(lm) if lm is not None else None
        if lm_tree is None:
            return None
        dest = rz.pp(rz.rng.choice(["on", "onto", "on_top_of"]), lm_tree, "on")
        return _place_vp(rz, patient, dest), referents, {"relation": "on", "landmark": f"obj:{lm}"}
    if rz.rng.random() < 0.3:
        direction = rz.rng.choice(["left", "right", "front", "back"])
        dest = rz.pp_region(direction)
        return _place_vp(rz, patient, dest), referents, {"relation": "at", "landmark": f"dir:{direction}@user"}
    relation = rz.rng.choice(["next_to", "next_to", "left_of", "right_of", "front_of", "behind"])
    lm = rz.rng.choice([i for i in rz.geo.ids if i != exclude] or [None])
    lm_tree = rz.np_object(lm) if lm is not None else None
    if lm_tree is None:
        return None
    dest = rz.pp(rz.rng.choice(REL_PREPS[relation]), lm_tree, relation)
    _ = related  # the destination is a free spot, not an object: nothing to check
    return _place_vp(rz, patient, dest), referents, {"relation": relation, "landmark": f"obj:{lm}"}


def _place_vp(rz: Realizer, patient: Tree, dest: Tree) -> Tree:
    verb = rz.rng.choice(PLACE_VERBS) if patient.label() == "NP" and patient.leaves() != ["it"] else \
        rz.rng.choice(PLACE_VERBS + ["stack", "drop"])
    return node("S", node("VP", leaf("VB", verb), patient, dest, gold="place"))


def _text(rz: Realizer, words: list[str], command: bool) -> str:
    body = " ".join(w.replace("_", "-" if w in HYPHENATED and rz.rng.random() < 0.4 else " ") for w in words)
    if command and rz.rng.random() < 0.25:
        body = f"{rz.rng.choice(PREFIXES)} {body}"
    if rz.rng.random() < 0.08:
        body += rz.rng.choice([" please", " thanks", "."])
    return body


@lru_cache(maxsize=1024)
def cached_scene(scene_spec: tuple[str, int, int, str]) -> Scene:
    name, by_hand = (scene_spec[0][5:], True) if scene_spec[0].startswith("hand_") else (scene_spec[0], False)
    return generate(name, scene_spec[1], scene_spec[2], user=scene_spec[3], by_hand=by_hand)


def make_example(rng: random.Random, family: str, scene_spec) -> Example | None:
    """One example of `family` on the scene, or None if the scene does not suit it."""
    scene = cached_scene(tuple(scene_spec))
    rz = Realizer(scene, rng)
    destination = None
    if family in PLACE_FAMILIES:
        got = _place(rz, family)
        if got is None:
            return None
        tree, referents, destination = got
        action: str | None = "place"
    else:
        got = FAMILIES[family][1](rz)
        if got is None:
            return None
        tree, action = _command(rz, got[0])
        referents = got[1]
    words = tree.leaves()
    text = _text(rz, words, action is not None)
    if list(tokenize(text).words) != words:
        return None
    cluster = "place" if family in PLACE_FAMILIES else FAMILIES[family][0]
    return Example(family, cluster, tuple(scene_spec), text, tuple(words), str(tree).replace("\n", " "),
                   gold_of(tree), action, tuple(referents), destination)


def all_families() -> dict[str, str]:
    """family -> cluster."""
    return {**{f: c for f, (c, _) in FAMILIES.items()}, **PLACE_FAMILIES}


def _scene_spec(rng: random.Random) -> tuple[str, int, int, str]:
    generator = _weighted(rng, GENERATORS)
    n = rng.randint(4, 10 if generator == "tabletop" else 12)
    return generator, rng.randrange(10**6), n, _weighted(rng, USERS)


def iter_examples(seed: int, n_scenes: int = 600) -> Iterator[Example]:
    """Examples forever: a family first (uniformly), then scenes from a fixed pool until one suits it."""
    rng = random.Random(seed)
    names = sorted(all_families())
    pool = [_scene_spec(rng) for _ in range(n_scenes)]
    while True:
        family = rng.choice(names)
        for _ in range(12):
            ex = make_example(rng, family, rng.choice(pool))
            if ex is not None:
                yield ex
                break


def build_corpus(n: int = 3000, seed: int = 0) -> list[Example]:
    """`n` examples, deterministic in `seed`."""
    out = []
    for ex in iter_examples(seed):
        out.append(ex)
        if len(out) >= n:
            return out
    return out


def split(examples: list[Example], holdout: float, seed: int) -> tuple[list[Example], list[Example], list[str]]:
    """(train, test, held-out families): round(holdout x families) families go to the test set.

    Families are drawn in a seeded order. First a family is held out only while its
    cluster keeps another in training (every meaning keeps a phrasing to learn from: up to
    half the families); past that, the rest are taken in the same order, so at high
    fractions whole clusters (meanings never seen in training) reach the test set.
    """
    rng = random.Random(seed)
    families = all_families()
    names = sorted(families)
    rng.shuffle(names)
    left = {c: sum(1 for f in families if families[f] == c) for c in set(families.values())}
    want = max(1, round(holdout * len(names)))
    held: list[str] = []
    for fam in names:
        if len(held) < want and left[families[fam]] > 1:
            held.append(fam)
            left[families[fam]] -= 1
    held += [fam for fam in names if fam not in held][: max(0, want - len(held))]
    test = [e for e in examples if e.family in held]
    train = [e for e in examples if e.family not in held]
    return train, test, sorted(held)


__all__ = ["Example", "build_corpus", "iter_examples", "make_example", "split", "all_families"]
