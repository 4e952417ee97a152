"""What a person says to pick out a block of a structure on a hand-laid table (`hand_layouts`), in the
test's own words: the structure named the way that tells it apart on that table (its colour, its type
when it is the only one, its count, where it stands: "the row nearest me", "the stack on the right"),
then the member by its place in it, or the whole structure. Each phrase carries the ids the person means.
"""

from __future__ import annotations

import random
import statistics

from world.frames import user_coords

NUMBERS = {2: "two", 3: "three", 4: "four", 5: "five", 6: "six", 7: "seven"}
TYPE_WORDS = {"row": ("row", "line"), "column": ("column", "line"), "tower": ("tower", "stack", "pile")}
SHAPES = {"row": ("crooked ", "slanted ", "wonky ", "uneven "), "column": ("crooked ", "bent ", "wobbly "),
          "tower": ("leaning ", "wobbly ", "messy ")}
# How the structure runs, said after its name (it picks nothing out: every hand-laid structure is a little off)
RUNS = ("", "", "", " that bends a bit", " which is slanting", " that sort of curves away at one end",
        " that leans a little", " which kind of wanders")
OPENERS = ("pick up ", "grab ", "take ", "could you take ", "", "please pick up ")
PLACE_LEAD = 0.05  # metres: a structure named by where it stands leads the next of its type by this much


def _centre(scene, s):
    pos = {o.id: o.position for o in scene.objects}
    pts = [user_coords(pos[i], scene.user) for i in s.members]
    return statistics.fmean(p[0] for p in pts), statistics.fmean(p[1] for p in pts)


def _names(scene, laid, s, rng) -> list[str]:
    """Ways to name structure `s` that no other structure on the table fits."""
    colour = {o.id: o.color for o in scene.objects}
    mine = colour[s.members[0]]
    same_type = [t for t in laid if t.type == s.type]
    lines = [t for t in laid if t.type in ("row", "column")]
    out = []
    for word in TYPE_WORDS[s.type]:
        rivals = lines if word == "line" else same_type
        shape = rng.choice(("",) * 2 + SHAPES[s.type])
        if len(rivals) == 1:
            out.append(f"the {shape}{word}")
        if sum(colour[t.members[0]] == mine for t in rivals) == 1:
            out.append(f"the {mine} {word}")
        if sum(len(t.members) == len(s.members) for t in rivals) == 1 and len(s.members) >= 3:
            n = NUMBERS[len(s.members)]
            out.append(rng.choice((f"the {word} of {n}", f"the {word} of {n} blocks", f"the {n}-block {word}")))
    if len(same_type) >= 2:
        word = TYPE_WORDS[s.type][0]
        axis, said = (1, (("nearest me", "closest to me", "in front"), ("farthest from me", "at the back")))
        if s.type != "row":
            axis, said = 0, (("on my left", "on the left"), ("on my right", "on the right"))
        mine_c = _centre(scene, s)[axis]
        others = [_centre(scene, t)[axis] for t in same_type if t is not s]
        if mine_c > max(others) + PLACE_LEAD:
            out.append(f"the {word} {rng.choice(said[0])}")
        elif mine_c < min(others) - PLACE_LEAD:
            out.append(f"the {word} {rng.choice(said[1])}")
    return out


def _members(s) -> list[tuple[str, str, tuple[int, ...]]]:
    """(kind, words with {X} for the structure's name, the ids meant)."""
    m, n = s.members, len(s.members)
    out = [("whole", "point at {X}", m)]
    if s.type == "row":
        out += [("end", "the leftmost block of {X}", m[:1]), ("end", "the block at the right end of {X}", m[-1:])]
        if n >= 4:
            out.append(("count", "the second block from the left in {X}", m[1:2]))
    elif s.type == "column":
        out += [("end", "the block nearest me in {X}", m[:1]), ("end", "the far end of {X}", m[-1:])]
        if n >= 4:
            out.append(("count", "the second block from the far end of {X}", m[-2:-1]))
    else:
        out += [("end", "the top block of {X}", m[-1:]), ("end", "the bottom block of {X}", m[:1])]
        if n >= 3:
            out.append(("count", "the second block from the bottom of {X}", m[1:2]))
    if s.type != "tower" and n % 2 and n >= 3:
        out.append(("middle", "the middle block of {X}", m[n // 2:n // 2 + 1]))
    if s.type != "tower" and n % 2 == 0 and n >= 4:
        out.append(("middle", "the middle two blocks of {X}", m[n // 2 - 1:n // 2 + 1]))
    return out


def phrases(scene, laid, rng: random.Random) -> list[tuple[str, str, tuple[int, ...]]]:
    """(kind, text, gold ids) for every structure that can be named, one name drawn per member phrase."""
    out = []
    for s in laid:
        names = _names(scene, laid, s, rng)
        if not names:
            continue
        for kind, words, gold in _members(s):
            opener = "" if words.startswith("point") else rng.choice(OPENERS)
            name = rng.choice(names) + rng.choice(RUNS if s.type != "tower" else ("", "", " that leans a little"))
            out.append((f"{s.type}/{kind}", opener + words.replace("{X}", name), gold))
    return out


__all__ = ["phrases"]
