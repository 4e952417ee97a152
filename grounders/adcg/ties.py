"""A superlative picks one: break a tie the factors left among objects that the words' superlative
ranks clearly apart ("the mug furthest to my left", "the block closest to me", "the rightmost cube").

ADCG's object factor scores each candidate on its own; on a word order the grammar reads only as
a flat noun phrase it may rate two mugs alike for "furthest to my left" although one is plainly
further left. `break_tie` reads the superlative and its direction from the words (the person's
frame, or the robot's after "your" / "robot"), ranks the tied objects along it with
world/space.py's `axis_value`, and keeps the first when it leads the second by at least
space.CORPUS_LEAD (what "the leftmost" means in the corpus); otherwise the tie stands and the
dialog asks. A superlative about a landmark ("left of the nearest mug") is not the referent's and
breaks nothing; one relative to a landmark ("the block closest to the red tower") ranks by the
distance to what the landmark's words ground to (`landmark_tie`, by space.CORPUS_NEAREST_LEAD). "top" / "bottom" / "on top of" rank by height where the tied objects stand at
different heights (space.CORPUS_HEIGHT_LEAD apart; flat ones are the direction words' case).
A corner ("the top left block") ranks by both of its axes summed; a stated size ranks the tied by
their sizes, relative as people mean them ("the big blue can" of a medium and a small one); every
side said of the referent is tried in turn ("the mug near me on my left": both mugs are near, the
second tells them apart), "the near end" / "the far end" among them.
"""

from __future__ import annotations

from grounders import lexicon as lx
from grounders.adcg.symbols import Geometry
from world import space
from world.scene import SIZE_RANK, Scene

TIE_NOTE = "fit the words alike"  # said in every tie-break's note (`broken`)

# superlative -> the direction it ranks by when no direction word follows it
_SUPERLATIVES = {"leftmost": "left", "rightmost": "right", "nearest": "front", "closest": "front",
                 "farthest": "back", "furthest": "back", "frontmost": "front", "backmost": "back"}
_ROBOT = {"your", "you", "robot", "robot's", "yourself"}
# words that rank by height; on candidates that lie flat they mean far / near, as on a board (features.py)
_VERTICAL = {"top": 1.0, "topmost": 1.0, "highest": 1.0, "uppermost": 1.0, "on_top_of": 1.0,
             "bottom": -1.0, "bottommost": -1.0, "lowest": -1.0}
_WINDOW = 4  # words after the superlative that may name its direction ("furthest to my left")


def _first_noun(words: list[str]) -> int | None:
    return next((i for i, w in enumerate(words) if w in lx.KIND_WORDS or w in lx.GENERIC_NOUNS), None)


def direction_of(words: list[str]) -> tuple[str, str] | None:
    """(direction, frame) the referent's superlative ranks by, else None."""
    head = _first_noun(words)
    for i, w in enumerate(words):
        if w not in _SUPERLATIVES:
            continue
        window = words[i + 1:i + 1 + _WINDOW]
        noun = _first_noun(window)
        if noun is not None and (head is None or i + 1 + noun != head):
            return None  # "left of the nearest mug": the superlative is the landmark's
        frame = "robot" if any(x in _ROBOT for x in window[: noun if noun is not None else None]) else "user"
        side = next((lx.DIRECTION_WORDS[x] for x in window[: noun if noun is not None else None]
                     if lx.DIRECTION_WORDS.get(x) in ("left", "right", "front", "back")), None)
        if side is None:
            side = _SUPERLATIVES[w]
            if frame == "robot" and w in ("nearest", "closest", "farthest", "furthest"):
                side = "front" if w in ("nearest", "closest") else "back"  # "closest to you": near the robot
        return side, frame
    return None


_SIDE_PREPOSITIONS = {"on", "at", "to"}
_END_SIDES = {"near": "front", "nearer": "front", "front": "front", "far": "back", "farther": "back",
              "further": "back", "back": "back"}
_SIDES = {"left": "left", "right": "right"}


def side_of(words: list[str]) -> tuple[str, str] | None:
    """(side, frame) of the referent's own "on the left" / "at my right" / "to your left" / "near me" (not "on
    the left of the mug", a relation to a landmark), else None. Among objects the factors rate
    alike, "the block in the top row on the left" is the one furthest that way."""
    return next(iter(sides_of(words)), None)


def sides_of(words: list[str]) -> list[tuple[str, str]]:
    """Every (side, frame) `side_of` reads, in the order said: "the mug near me on my left" says both,
    and among two mugs near the person only the second tells them apart."""
    found: list[tuple[str, str]] = []
    for i in range(len(words) - 1):
        if words[i] in _END_SIDES and words[i + 1] == "end":  # "the one at the near end": the end nearer the person
            found.append((_END_SIDES[words[i]], "user"))
            continue
        if words[i] == "near":  # "the block of the row near me": the one nearest the person (or the robot)
            who = words[i + 1 + (words[i + 1] == "to")] if i + 1 + (words[i + 1] == "to") < len(words) else ""
            if who in lx.ME_WORDS or who in _ROBOT:
                found.append(("front", "user" if who in lx.ME_WORDS else "robot"))
            continue
        if words[i] not in _SIDE_PREPOSITIONS:
            continue
        k = i + 1 + (words[i + 1] in ("the", "my", "your"))
        side = _SIDES.get(words[k]) if k < len(words) else None
        if side is None or (k + 1 < len(words) and words[k + 1] in ("of", "side")):
            continue
        found.append((side, "robot" if words[i + 1] == "your" else "user"))
    return list(dict.fromkeys(found))


# a corner as people say it of a flat layout ("the top left block", "the block at the front right"): far or
# near, then left or right. Not "far left", which is the leftmost (direction words).
_CORNER_DEPTH = {"top": "back", "upper": "back", "back": "back", "rear": "back",
                 "bottom": "front", "lower": "front", "front": "front"}


def corner_of(words: list[str]) -> tuple[str, str, str] | None:
    """(depth, side, frame) for the referent's "top left" / "front right" / "upper-right" (a depth word
    right before left or right, not "... of the mug"), else None."""
    for i in range(len(words) - 1):
        depth, side = _CORNER_DEPTH.get(words[i]), _SIDES.get(words[i + 1])
        if depth is None or side is None or (i + 2 < len(words) and words[i + 2] == "of"):
            continue
        return depth, side, "robot" if i > 0 and words[i - 1] == "your" else "user"
    return None


def _corner_tie(words: list[str], tied: list[int], scene: Scene) -> tuple[int, str] | None:
    """The one of `tied` furthest into the corner the words name (both axes summed), when it leads the
    next by space.CORPUS_LEAD: of two blocks in the top row, "the top left one" is the left one."""
    read = corner_of(words)
    if read is None:
        return None
    depth, side, frame = read

    def into(i: int) -> float:
        obj = scene.by_id(i)
        return space.axis_value(obj, depth, scene.user, frame) + space.axis_value(obj, side, scene.user, frame)

    ranked = sorted(tied, key=lambda i: -into(i))
    lead = into(ranked[0]) - into(ranked[1])
    if lead < space.CORPUS_LEAD:
        return None
    return ranked[0], (f"objects {', '.join(map(str, sorted(tied)))} {TIE_NOTE}; {ranked[0]} lies "
                       f"{lead * 100:.0f} cm further into the {depth} {side} corner")


def _height_tie(words: list[str], tied: list[int], scene: Scene) -> tuple[int, str] | None:
    """"the top one", "the block on top of the short stack": the highest of `tied` when they stand at
    different heights (by space.CORPUS_HEIGHT_LEAD)."""
    sign = next((_VERTICAL[w] for w in words if w in _VERTICAL), None)
    if sign is None:
        return None
    zs = {i: scene.by_id(i).position[2] for i in tied}
    if max(zs.values()) - min(zs.values()) < space.BOARD_FLAT_Z:
        return None  # flat: "top" is the far side, which the direction words rank
    ranked = sorted(tied, key=lambda i: -sign * zs[i])
    lead = sign * (zs[ranked[0]] - zs[ranked[1]])
    if lead < space.CORPUS_HEIGHT_LEAD:
        return None
    return ranked[0], (f"objects {', '.join(map(str, sorted(tied)))} {TIE_NOTE}; "
                       f"{ranked[0]} stands {lead * 100:.0f} cm {'higher' if sign > 0 else 'lower'}")


def landmark_of(words: list[str]) -> tuple[str, list[str]] | None:
    """('near' or 'far', the landmark's words) for the referent's "closest to the bowl", "farthest
    from the red tower"; None when the superlative is about the person or the robot, or absent."""
    for i, w in enumerate(words):
        if w not in ("nearest", "closest", "farthest", "furthest"):
            continue
        rest = words[i + 1:]
        if rest[:1] and rest[0] in ("to", "from"):
            rest = rest[1:]
        elif not rest[:1] or rest[0] not in ("the", "that", "this", "a"):
            return None  # "the nearest mug": the referent's own superlative
        noun = next((k for k, x in enumerate(rest[:_WINDOW])
                     if x in lx.KIND_WORDS or x in lx.GENERIC_NOUNS or x in lx.CONTAINER_WORDS), None)
        if noun is None or any(x in _ROBOT or x in lx.ME_WORDS for x in rest[:noun]):
            return None
        return ("near" if w in ("nearest", "closest") else "far"), rest[:noun + 1]
    return None


def landmark_tie(words: list[str], tied: list[int], landmark: tuple[int, ...], scene: Scene) -> tuple[int, str] | None:
    """The one of `tied` nearest (or farthest from) the `landmark` objects' centre, when it leads the
    next by space.CORPUS_NEAREST_LEAD; else None."""
    read = landmark_of(words)
    pool = [i for i in tied if i not in landmark]
    if read is None or not landmark or len(pool) < 2:
        return None
    points = [scene.by_id(i).position for i in landmark]
    cx, cy = sum(p[0] for p in points) / len(points), sum(p[1] for p in points) / len(points)
    sign = 1.0 if read[0] == "near" else -1.0
    gap = {i: sign * ((scene.by_id(i).position[0] - cx) ** 2 + (scene.by_id(i).position[1] - cy) ** 2) ** 0.5 for i in pool}
    ranked = sorted(pool, key=lambda i: gap[i])
    lead = gap[ranked[1]] - gap[ranked[0]]
    if lead < space.CORPUS_NEAREST_LEAD:
        return None
    return ranked[0], (f"objects {', '.join(map(str, sorted(tied)))} {TIE_NOTE}; {ranked[0]} is "
                       f"{lead * 100:.0f} cm {'nearer to' if sign > 0 else 'farther from'} '{' '.join(read[1])}'")




def _size_tie(words: list[str], tied: list[int], scene: Scene) -> tuple[int, str] | None:
    """"the big blue can" where the blue cans are medium and small: sizes are relative (as checks.py
    reads them), so the larger of the tied is the big one when it is strictly the largest (the smallest
    for "small" / "little"); a size said of a landmark ("left of the big mug") ranks nothing here."""
    head = _first_noun(words)
    stated = [lx.SIZE_WORDS.get(w) or lx.SIZE_SUPERLATIVES.get(w) for w in words[: head if head is not None else None]]
    stated = [x for x in stated if x in ("small", "large")]
    if len(set(stated)) != 1:
        return None
    sign = 1 if stated[0] == "large" else -1
    ranked = sorted(tied, key=lambda i: -sign * SIZE_RANK[scene.by_id(i).size])
    if SIZE_RANK[scene.by_id(ranked[0]).size] == SIZE_RANK[scene.by_id(ranked[1]).size]:
        return None
    return ranked[0], (f"objects {', '.join(map(str, sorted(tied)))} {TIE_NOTE}; {ranked[0]} is the "
                       f"{'largest' if sign > 0 else 'smallest'} of them")


def break_tie(words: list[str], tied: list[int], scene: Scene) -> tuple[int, str] | None:
    """(the object the superlative picks among `tied`, a note), or None when it does not pick one."""
    if len(tied) < 2:
        return None
    read = direction_of(words)
    if read is not None:
        return _side_tie(read, tied, scene) or _line_end_tie(read, tied, scene)
    # a side said of the referent ranks only what "top" / "bottom" leave tied: "the top block of
    # the tower on your left" is the tower's top, wherever its blocks sit
    picked = _height_tie(words, tied, scene) or _corner_tie(words, tied, scene) or _size_tie(words, tied, scene)
    if picked is not None:
        return picked
    # each side said may be what the tied share ("near me") or what tells them apart ("on my left")
    sides = sides_of(words)
    return next((p for p in (_side_tie(r, tied, scene) for r in sides) if p is not None), None) or next(
        (p for p in (_line_end_tie(r, tied, scene) for r in sides) if p is not None), None)


def _side_tie(read: tuple[str, str], tied: list[int], scene: Scene) -> tuple[int, str] | None:
    side, frame = read
    ranked = sorted(tied, key=lambda i: -space.axis_value(scene.by_id(i), side, scene.user, frame))
    lead = (space.axis_value(scene.by_id(ranked[0]), side, scene.user, frame)
            - space.axis_value(scene.by_id(ranked[1]), side, scene.user, frame))
    if lead < space.CORPUS_LEAD:
        return None
    who = "your" if frame == "robot" else "the person's"
    return ranked[0], (f"objects {', '.join(map(str, sorted(tied)))} {TIE_NOTE}; the superlative "
                       f"picks {ranked[0]}, {lead * 100:.0f} cm further {side} in {who} view")


def _line_end_tie(read: tuple[str, str], tied: list[int], scene: Scene) -> tuple[int, str] | None:
    """A slanted line's end: "the farthest one of the row" where the row runs away from the person
    as it goes right picks its far end, although the member beside it is nearly as far. Only for a
    line whose two ends lie CORPUS_LEAD apart along the side said, one of them among the tied."""
    side, frame = read
    geo = Geometry(scene)
    for ctype in ("row", "column"):
        for c in geo.well_formed(ctype):
            if len(c.members) < 3 or not set(tied) <= set(c.members):
                continue
            ends = sorted((c.members[0], c.members[-1]),
                          key=lambda i: -space.axis_value(scene.by_id(i), side, scene.user, frame))
            lead = (space.axis_value(scene.by_id(ends[0]), side, scene.user, frame)
                    - space.axis_value(scene.by_id(ends[1]), side, scene.user, frame))
            if lead >= space.CORPUS_LEAD and ends[0] in tied:
                return ends[0], (f"objects {', '.join(map(str, sorted(tied)))} {TIE_NOTE}; {ends[0]} is "
                                 f"the end of the slanted {ctype} lying {lead * 100:.0f} cm further {side}")
    return None


def broken(notes) -> bool:
    """Whether a grounding's answer is one a tie-break chose (its notes say so): the words fit several alike."""
    return any(TIE_NOTE in n for n in notes)


__all__ = ["broken", "TIE_NOTE", "break_tie", "corner_of", "direction_of", "landmark_of", "landmark_tie", "side_of", "sides_of"]
