"""Which objects a negation's excluded part removes (grounders/adcg/negation.py reads the words).

`candidates(patient, scene)` is the comparison set of the command's noun phrase, as the search
built it (its words' kind, colour and size, inside the container it names); `removed(part,
pool, scene)` is what an attributes, ends or predicate exclusion takes out of that set. A phrase
exclusion ("next to the duck") is grounded by ADCG itself, among the same candidates.
"""

from __future__ import annotations

import re

from grounders.adcg.features import make_view
from grounders.adcg.groundings import describe_words
from grounders.adcg.negation import Exclusion
from grounders.adcg.search import Hyp, as_child
from grounders.adcg.symbols import Geometry
from world import space
from world.scene import SIZE_RANK, Scene

_SIDE_BY_SIDE = re.compile(r"\bside\s+by\s+side\b")
_MUTUAL = re.compile(r"\b(?:two|2|pair|side\s+by\s+side|each\s+other)\b")
TOUCH_GAP = 0.005  # metres between footprints: closer than this, two objects touch (hand-laid blocks)
BESIDE_GAP = 0.03  # metres between footprints: "next to one" in a line of blocks (the line's own spacing)


def candidates(patient: Hyp | None, scene: Scene) -> list[int]:
    """The ids the patient noun phrase compares (every object when there is none); in a
    container's order when the phrase names one ("the blocks in the row")."""
    if patient is None or patient.phrase.label != "NP":
        return [o.id for o in scene.objects]
    desc = describe_words(patient.phrase.words, patient.phrase.tags)
    view = make_view(desc, [as_child(h) for h in patient.children], Geometry(scene))
    return list(view.pool)


def removed(part: Exclusion, pool: list[int], scene: Scene) -> set[int]:
    """The candidates an attributes, ends, predicate, membership or labels exclusion names (a phrase: none here)."""
    objs = [scene.by_id(i) for i in pool]
    if part.kind == "attributes":
        out = {o.id for o in objs if (not part.colors or o.color in part.colors)
               and (not part.sizes or o.size in part.sizes) and (not part.kinds or o.kind in part.kinds)}
        if out or part.sizes[:1] not in (("large",), ("small",)) or part.colors or part.kinds \
                or len({o.size for o in objs}) < 2:
            return out
        # "either blue mug, except the big one" when the bigger is medium: the size is said between them
        rank = {o.id: SIZE_RANK[o.size] for o in objs}
        extreme = max(rank.values()) if part.sizes[0] == "large" else min(rank.values())
        return {i for i, r in rank.items() if r == extreme}
    if part.kind == "ends":
        return _ends(pool, scene, part.side, part.depth)
    if part.kind == "predicate":
        if part.predicate == "touching" and _SIDE_BY_SIDE.search(part.words):
            # "either of the two that sit side by side": two candidates with none between them, as a line lays them
            among = Scene(objects=tuple(objs), user=scene.user)
            return {o.id for o in objs if _holds("beside", o, among)}
        if part.predicate == "touching" and _MUTUAL.search(part.words):
            # "either of the two that sit side by side", "the touching pair": two of the candidates touch each other
            among = Scene(objects=tuple(objs), user=scene.user)
            return {o.id for o in objs if _holds("touching", o, among)}
        return {o.id for o in objs if _holds(part.predicate, o, scene)}
    if part.kind == "labels":  # named by their labels: those very objects (letters said: the objects printed so)
        named = {o.id for o in objs if o.label and o.label.strip().lower() in part.names}
        return (set(part.ids) & set(pool)) | named
    if part.kind == "member":
        inside = _members(Geometry(scene), part.containers)
        return {o.id for o in objs if o.id in inside}
    return set()


def related(part: Exclusion, pool: list[int], scene: Scene, landmarks: tuple[int, ...]) -> set[int]:
    """The candidates a related exclusion names: each standing `part.predicate` to one of the
    `landmarks` (the grounded landmark phrase), with the colours it said."""
    marks = [scene.by_id(i) for i in landmarks]
    return {i for i in pool if i not in landmarks and (not part.colors or scene.by_id(i).color in part.colors)
            and any(space.relation_holds(part.predicate, scene.by_id(i), m, scene.user) for m in marks)}


def _members(geo: Geometry, types: tuple[str, ...]) -> set[int]:
    """The objects in a structure of those types, the structures that share fewest members with
    others first; a line that runs across others (a "column" through two rows' members) is theirs,
    not a structure of its own."""
    found = [c for t in ("tower", "row", "column", "group") for c in geo.well_formed(t)]

    def crossed(c) -> float:  # the share of its members that some other structure also holds
        others = [set(d.members) for d in found if set(d.members) != set(c.members)]
        return sum(any(i in o for o in others) for i in c.members) / len(c.members)

    structures = sorted(found, key=lambda c: (crossed(c), -len(c.members)))
    claimed: set[int] = set()
    inside: set[int] = set()
    for c in structures:
        if 2 * len(claimed.intersection(c.members)) > len(c.members):
            continue
        claimed.update(c.members)
        if c.type in types:
            inside.update(c.members)
    return inside


def _ends(pool: list[int], scene: Scene, side: str = "", depth: tuple[int, ...] = (1,)) -> set[int]:
    """The candidates at an end of a line (`depth` 2: next to an end; `side`: that end only): when they
    lie in two or more of the scene's rows and columns ("the white one not at an end", whites in two
    rows), an end of the line each is in; else both extremes of the candidates' own line, along the
    axis (the person's across or toward) where they spread most; candidates that all lie in one line,
    that line's ends. Fewer than three candidates outside a line have no middle, so no ends are said."""
    lines = [c for t in ("row", "column") for c in Geometry(scene).well_formed(t)
             if len(c.members) >= 3 and set(c.members) & set(pool)]
    if len({c.members for c in lines}) >= 2 and all(any(i in c.members for c in lines) for i in pool):
        return {i for c in lines for i in _extremes(list(c.members), scene, side, depth) if i in pool}
    if len({c.members for c in lines}) == 1 and set(pool) <= set(lines[0].members):
        # "the blue block in the back row that isn't on an end": the row's ends, not the blue ones' own
        return {i for i in _extremes(list(lines[0].members), scene, side, depth) if i in pool}
    if len(pool) < 3:
        return set()
    return _extremes(pool, scene, side, depth)


_SIDE_DIRECTION = {"left": "left", "right": "right", "near": "front", "far": "back"}


def _extremes(pool: list[int], scene: Scene, side: str = "", depth: tuple[int, ...] = (1,)) -> set[int]:
    """The places `depth` counted in from both ends of `pool` (or from the end toward `side`), along
    the axis where it spreads most in the person's view."""
    coords = {i: space.coords(scene.by_id(i), scene.user) for i in pool}
    axis = max((0, 1), key=lambda a: max(c[a] for c in coords.values()) - min(c[a] for c in coords.values()))
    ranked = sorted(pool, key=lambda i: coords[i][axis])
    orders = [ranked, ranked[::-1]]
    if side in _SIDE_DIRECTION:
        toward = _SIDE_DIRECTION[side]
        orders = [max(orders, key=lambda o: space.axis_value(scene.by_id(o[0]), toward, scene.user))]
    return {order[d - 1] for order in orders for d in depth if d <= len(order)}


def _holds(predicate: str, obj, scene: Scene) -> bool:
    if predicate == "labelled":  # something is printed on it (DESIGN: a scene object's `label`)
        return bool(obj.label)
    others = [o for o in scene.objects if o.id != obj.id]
    if predicate == "covered":  # something stands on it
        return any(space.on_top(o, obj, space.ON_XY_MAX) for o in others)
    if predicate == "resting":  # it stands on something
        return any(space.on_top(obj, o, space.ON_XY_MAX) for o in others)
    if predicate == "touching":
        geo_gap = [space.distance(obj, o) - obj.radius - o.radius for o in others
                   if abs(o.position[2] - obj.position[2]) < 0.5 * (obj.radius + o.radius)]
        return any(g < TOUCH_GAP for g in geo_gap)
    if predicate == "beside":  # another object right beside it, as in a row laid by hand
        return any(space.distance(obj, o) - obj.radius - o.radius < BESIDE_GAP for o in others
                   if not space.on_top(o, obj, space.ON_XY_MAX) and not space.on_top(obj, o, space.ON_XY_MAX))
    return False


__all__ = ["candidates", "removed", "related", "TOUCH_GAP", "BESIDE_GAP"]
