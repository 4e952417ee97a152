"""Feature functions of the log-linear factors (eq. 3): words x grounding, attributes, user-frame
geometry, container shape, cardinality, index along a container, and the child groundings.

Every function returns `{feature name: value}`; names carry the factor's prefix
(o: object, d: direction/person, c: container, r: relation, a: action) so one weight
vector holds every factor. `Context` is what the child phrases grounded to: for each
child PP its relation, its landmark grounding and the landmark phrase's words. The
features of a conjunction and of "between" (a relation to a pair) are in `pairs.py`.
"""

from __future__ import annotations

from dataclasses import dataclass

from grounders import lexicon as lx
from grounders.adcg.groundings import Description, G
from grounders.adcg.pairs import between_features, conjunct_features
from grounders.adcg.symbols import Container, Geometry, adcg_containers, line_fit, regular
from world import space
from world.scene import SIZE_RANK, in_bowl
from world.space import DIR_TIE, LINE_TOLERANCE, MIDDLE_TIE

OF_SIDE_SPAN = 0.5  # metres: a structure this far past an object's side scores as one not there (half a table)
SIDE_DIRECTION = {"left_of": "left", "right_of": "right", "front_of": "front", "behind": "back"}
_ACROSS = {"left": "front", "right": "front", "front": "left", "back": "left"}  # the axis across each side


@dataclass(frozen=True)
class Child:
    """One child PP's grounding as its parent NP sees it."""

    relation: str
    landmark: G | None
    desc: Description | None


@dataclass
class View:
    """What an NP's object features read: the comparison set, directions and landmarks."""

    pool: list[int]  # objects consistent with the words (and inside the named container)
    directions: list[tuple[str, str]]
    count_dir: tuple[str, str] | None
    container: Container | None
    landmarks: list[tuple[str, G]]
    number: int | None


def consistent(geo: Geometry, oid: int, desc: Description) -> bool:
    o = geo.obj[oid]
    return ((not desc.kinds or o.kind in desc.kinds) and (not desc.colors or o.color in desc.colors)
            and (not desc.sizes or o.size in desc.sizes))


PERSON_SIDES = {"front_of": "front", "behind": "back", "next_to": "front", "at": "front"}


_NEAREST_PERSON = ("to", "from", "next_to")  # "closest to you", "farthest from me": nearness to that person


def _person_side(ch: Child) -> tuple[str, str]:
    """'in front of the robot' / 'behind me': the side toward (or away from) that person."""
    return PERSON_SIDES[ch.relation], "robot" if ch.landmark.value == "robot" else "user"


def make_view(desc: Description, children: list[Child], geo: Geometry) -> View:
    directions = list(desc.directions)
    count_dir, container, landmarks = None, None, []
    for ch in children:
        lm = ch.landmark
        if lm is None:
            continue
        if lm.kind == "person" and ch.relation in ("to", "from", "next_to"):
            frame = "robot" if lm.value == "robot" else "user"
            if desc.ordinal is not None and ch.relation == "from":
                count_dir = ("front", frame)  # "the second block from me": counted from my side
                continue
            directions = [(d, frame) for d, _ in directions] or [("front" if ch.relation != "from" else "back", frame)]
        elif lm.kind == "person" and ch.relation in PERSON_SIDES:
            directions.append(_person_side(ch))
        elif lm.kind == "dir" and ch.relation == "from":
            count_dir = lm.value
        elif lm.kind == "dir":
            # "in the upper left corner": every direction its words name, not only the one symbol
            named = [dv for dv in (ch.desc.directions if ch.desc is not None else ()) if dv[0] != "middle"]
            directions.extend(named if len(named) > 1 else [lm.value])
        elif ch.relation == "between" and lm.kind in ("container", "objs"):
            landmarks.append(("between", lm))
        elif lm.kind == "container" and ch.relation in ("in", "of", "on", "at", "from"):  # "the top block off the stack"
            # "the second block in the left column of the grid": the smaller structure, inside the other
            if container is None or len(lm.value.members) < len(container.members):
                container = lm.value
        elif lm.kind == "container" and (ch.relation in SIDE_DIRECTION or ch.relation in ("next_to", "to")):
            landmarks.append((ch.relation, lm))  # "the block next to the short tower": near any of its members
        elif lm.kind in ("obj", "objs"):
            landmarks.append((ch.relation, lm))
    if count_dir is None and desc.count_from is not None:
        count_dir = (desc.count_from, directions[0][1] if directions else "user")
    if any(rel == "between" for rel, _ in landmarks):
        # "the middle block between the two mugs": the middle is the one between them.
        directions = [d for d in directions if d[0] != "middle"]
    pool = [i for i in geo.ids if consistent(geo, i, desc)]
    if not pool and desc.kinds:
        # Nothing fits every word ("the small lego" when the only lego is large): the noun
        # outranks the adjectives, so compare among objects of that kind.
        pool = [i for i in geo.ids if geo.obj[i].kind in desc.kinds]
    if desc.touching:  # "the two red blocks that touch": those with a like one face to face
        pool = [i for i in pool if any(j != i and not geo.stacked(i, j) and geo.face_gap(i, j) <= space.TOUCH_GAP
                                       for j in pool)] or pool
    if container is not None:
        pool = [i for i in container.members if i in pool] or list(container.members)
    if desc.apart:
        pool = loner(geo, pool)
    lm_ids = {i for _, g in landmarks for i in g.objects()}
    pool = [i for i in pool if i not in lm_ids] or pool or list(geo.ids)
    return View(pool, directions, count_dir, container, landmarks, desc.number)




APART_MARGIN = 0.01  # metres: the loner's room to its nearest exceeds every other's by this much


def loner(geo: Geometry, pool: list[int]) -> list[int]:
    """The one of `pool` standing apart ("two touch and the third sits a little apart"): its face gap
    to its nearest fellow exceeds every other member's by APART_MARGIN; else the whole pool."""
    if len(pool) < 3:
        return pool
    room = {i: min(geo.face_gap(i, j) for j in pool if j != i) for i in pool}
    ranked = sorted(pool, key=room.__getitem__, reverse=True)
    if room[ranked[0]] - room[ranked[1]] < APART_MARGIN or room[ranked[0]] <= space.TOUCH_GAP:
        return pool
    return ranked[:1]


BOARD = {"top": "back", "bottom": "front"}


def board_directions(directions, pool: list[int], geo: Geometry) -> list[tuple[str, str]]:
    """Top / bottom in the board sense when the candidates lie flat (heights within BOARD_FLAT_Z) or
    with a side ("the upper left block": a corner): for a person facing the table "the top row" and
    "the upper left block" are the far ones."""
    if not any(d in BOARD for d, _ in directions) or not pool:
        return list(directions)
    zs = [geo.z[i] for i in pool]
    corner = any(d in ("left", "right") for d, _ in directions)  # "the top left block": a corner of the table
    if max(zs) - min(zs) >= space.BOARD_FLAT_Z and not corner:
        return list(directions)
    return [(BOARD.get(d, d), f) for d, f in directions]


CORNER_TIE = 0.1  # of the pool's spread: objects this close to the farthest into a corner are all in it


def _corner(geo: Geometry, pool: list[int], directions: list[tuple[str, str]]) -> list[int]:
    """The object(s) farthest into the corner two or more named sides make ("the top left block"):
    the largest sum of each side's coordinate scaled to 0..1 over the pool, ties within CORNER_TIE.
    A hand-laid grid's corner block is rarely first toward both sides by a clear margin."""
    sides = list(dict.fromkeys((d, f) for d, f in directions if d in _AXIS_OF))
    if len({_AXIS_OF[d] for d, _ in sides}) < 2 or len(pool) < 2:
        return []
    score = dict.fromkeys(pool, 0.0)
    for d, f in sides:
        vals = {i: geo.coord(i, d, f) for i in pool}
        lo, hi = min(vals.values()), max(vals.values())
        for i in pool:
            score[i] += (vals[i] - lo) / (hi - lo) if hi - lo > DIR_TIE else 1.0
    best = max(score.values())
    return [i for i in pool if score[i] >= best - CORNER_TIE]


def _joint(geo: Geometry, view: View, directions: list[tuple[str, str]]) -> set[int] | None:
    """The objects the named directions pick together, when they are two or more ("the top left
    block": the corner; "the upper middle block": the middle of the top ones), else None; None too
    when none fits them all, so each direction counts alone."""
    sides = [d for d in dict.fromkeys(directions) if d[0] in _AXIS_OF]
    middle = any(d == "middle" for d, _ in directions)
    if len(sides) + middle < 2:
        return None
    if len({_AXIS_OF[d] for d, _ in sides}) >= 2:
        found = set(_corner(geo, view.pool, sides))
    else:
        ranks = [_tied_ranks(geo, view.pool, d, f) for d, f in sides]
        found = {i for i in view.pool if all(r[i] == 0 for r in ranks)}
    if middle:
        found &= set(_middle(geo, view.pool, view.container, sides))
    return found or None


def _tied_ranks(geo: Geometry, pool: list[int], direction: str, frame: str) -> dict[int, int]:
    """Each object's rank toward `direction`: how many are ahead of it by more than DIR_TIE, so two
    mugs side by side across the user's view are both "the one on the left" and the dialog asks."""
    coord = {i: geo.coord(i, direction, frame) for i in pool}
    return {i: sum(coord[j] > coord[i] + DIR_TIE for j in pool) for i in pool}


# Spreads whose smaller is at least this share of the larger make a block (a grid), not a line:
# its middle is the one nearest the centre of both ("the centre block" of three rows of three).
GRID_SPREAD = 0.6
_AXIS_OF = {"left": 0, "right": 0, "front": 1, "back": 1}


def _middle(geo: Geometry, pool: list[int], container: Container | None, others=(), n: int = 1) -> list[int]:
    """The object(s) "in the middle": a container's middle member (odd counts), else, among 3+
    scattered objects, the one nearest the centre of their spread: along the axis the other
    named directions leave free ("the upper middle block": left-right), else along the axis
    where they spread most, or on both when they spread about as much (GRID_SPREAD); two about
    as near are both returned. With a count ("the middle two", "the two in the middle"): the n
    members in the middle of a container, or of the pool along its longer spread, when as many
    stand either side of them."""
    if n > 1:
        seq = list(container.members) if container is not None else _along(geo, pool)
        extra = len(seq) - n
        return seq[extra // 2:extra // 2 + n] if extra > 0 and extra % 2 == 0 else []
    if container is not None:
        members = list(container.members)
        return [members[len(members) // 2]] if len(members) % 2 == 1 else []
    if len(pool) < 3:
        return []
    spread = [max(geo.user[i][a] for i in pool) - min(geo.user[i][a] for i in pool) for a in (0, 1)]
    named = {_AXIS_OF[d] for d, _ in others if d in _AXIS_OF}
    if len(named) == 1:
        axes = [1 - named.pop()]
    elif min(spread) >= GRID_SPREAD * max(spread) and not named:
        axes = [0, 1]
    else:
        axes = [max((0, 1), key=lambda a: spread[a])]
    centre = [0.5 * (max(geo.user[i][a] for i in pool) + min(geo.user[i][a] for i in pool)) for a in (0, 1)]
    off = sorted((sum((geo.user[i][a] - centre[a]) ** 2 for a in axes) ** 0.5, i) for i in pool)
    return [i for d, i in off[:2] if d <= off[0][0] + MIDDLE_TIE]


def _along(geo: Geometry, pool: list[int]) -> list[int]:
    """The pool in order along the axis (across or toward-away in the person's view) it spreads most."""
    spread = [max(geo.user[i][a] for i in pool) - min(geo.user[i][a] for i in pool) for a in (0, 1)] if pool else [0, 0]
    axis = max((0, 1), key=lambda a: spread[a])
    return sorted(pool, key=lambda i: -geo.user[i][axis])


def object_features(desc: Description, view: View, geo: Geometry) -> dict[int, dict[str, float]]:
    """Features of every object for one NP under one assignment of its children's groundings."""
    if desc.conjunction:
        return conjunct_features([i for rel, g in view.landmarks if not rel for i in g.objects()], geo)
    out = {i: _attribute_features(desc, geo.obj[i]) for i in geo.ids}
    pool = set(view.pool)
    for i in view.pool:
        out[i]["o:in_pool"] = 1.0
    if len(view.pool) == 1 and view.pool[0] in out:
        out[view.pool[0]]["o:only_fit"] = 1.0  # the words single it out: "the cup" with one cup
    n = view.number or 1
    directions = board_directions(view.directions, view.pool, geo)
    joint = _joint(geo, view, directions) if n == 1 else None
    for i in joint or ():
        if len({_AXIS_OF.get(d) for d, _ in directions if d in _AXIS_OF}) >= 2:
            out[i]["o:dir_corner"] = 1.0
    for direction, frame in directions:
        if direction == "middle":
            for i in joint or _middle(geo, view.pool, view.container, [d for d in directions if d[0] != "middle"], n):
                out[i]["o:dir_middle"] = 1.0
            continue
        for i, rank in _tied_ranks(geo, view.pool, direction, frame).items():
            f = out[i]
            f["o:dir_rank"] = f.get("o:dir_rank", 0.0) + (1.0 - rank / max(1, len(view.pool) - 1))
            # with two or more named directions "first" means first into the place they name together
            if (rank < n) if joint is None else (i in joint):
                f["o:dir_top_n"] = f.get("o:dir_top_n", 0.0) + 1.0
    if desc.ordinal is not None:
        if view.count_dir is not None:
            (d0, f0), = board_directions([view.count_dir], view.pool, geo)
            seq = sorted(view.pool, key=lambda i: -geo.coord(i, d0, f0))
        elif view.container is not None:
            seq = [i for i in view.container.members if i in pool]
        else:
            seq = sorted(view.pool, key=lambda i: -geo.user[i][0])
        k = desc.ordinal  # negative: counted from the last ("the next-to-last": -2)
        if seq and (-len(seq) <= k < 0 or 0 < k <= len(seq)):
            out[seq[k] if k < 0 else seq[k - 1]]["o:ord_match"] = 1.0
    if view.container is not None:
        for i in view.container.members:
            out[i]["o:in_container"] = 1.0
    for relation, lm in view.landmarks:
        _landmark_features(out, relation, lm, view, geo)
    if desc.size_superlative:
        sign = 1 if desc.size_superlative == "large" else -1
        best = max(sign * SIZE_RANK[geo.obj[i].size] for i in view.pool)
        for i in view.pool:  # every object of the extreme size: two large ones leave "the biggest" ambiguous
            if sign * SIZE_RANK[geo.obj[i].size] == best:
                out[i]["o:size_sup"] = 1.0
    return out


def _attribute_features(desc: Description, o) -> dict[str, float]:
    f = {"o:bias": 1.0}
    if desc.kinds:
        f["o:kind_match" if o.kind in desc.kinds else "o:kind_mismatch"] = 1.0
    else:
        f["o:kind_none"] = 1.0
    if desc.colors:
        f["o:color_match" if o.color in desc.colors else "o:color_mismatch"] = 1.0
    if desc.sizes:
        f["o:size_match" if o.size in desc.sizes else "o:size_mismatch"] = 1.0
    if desc.container:
        f["o:cont_word"] = 1.0
        f["o:cont_word&kind_ok"] = float(not desc.kinds or o.kind in desc.kinds)
    if desc.directions and not desc.has_noun:
        f["o:dir_np"] = 1.0
    if desc.person or desc.pronoun:
        f["o:person_np"] = 1.0
    if desc.plural:
        f["o:plural"] = 1.0
    return f


def _landmark_features(out, relation: str, lm: G, view: View, geo: Geometry) -> None:
    lm_ids = lm.objects()
    if relation == "between":  # the pair's own flag: a pair's members are not a landmark's
        for L in lm_ids:
            if L in out:
                out[L]["o:btw_member"] = 1.0
        between_features(out, lm.objects(), view.pool, geo)
        return
    for L in lm_ids:
        if L in out:
            out[L]["o:is_landmark"] = 1.0
    if relation in ("in", "of", "at") and lm.kind == "objs":
        for i in lm_ids:
            out[i]["o:in_set"] = 1.0
        return
    if lm.kind == "obj" and (relation == "on" or relation == "in" and geo.obj[lm.value].kind == "bowl"):
        # One predicate per relation, but shared feature names: what "satisfies" the relation
        # and which object satisfies it best, so a relation seen in one phrasing teaches another.
        # In a bowl a small ball's centre sits as low as the bowl's: what stands in it is on it.
        L = lm.value
        above = [i for i in geo.ids if i != L and (geo.stacked(i, L) and geo.z[i] > geo.z[L]
                                                   or in_bowl(geo.obj[i], geo.obj[L]))]
        for i in above:
            out[i]["o:lm_sat"] = 1.0
        if above:
            out[min(above, key=lambda i: geo.z[i])]["o:lm_best"] = 1.0
        return
    if lm.kind not in ("obj", "objs", "container") or relation == "on" or not lm_ids:
        return
    # A landmark of several objects (a tower, "the two mugs"): its nearest member counts, and a
    # side lies beyond its outermost one.
    cands = [i for i in view.pool if i not in lm_ids and not any(geo.stacked(i, L) for L in lm_ids)]
    if relation in SIDE_DIRECTION:
        d = SIDE_DIRECTION[relation]
        edge = max(geo.coord(L, d) for L in lm_ids)
        cands = [i for i in cands if geo.coord(i, d) - edge > space.SIDE_MIN_LEAD]
    if relation in SIDE_DIRECTION or relation in ("next_to", "to", "at"):
        gap = {i: min(geo.gap(i, L) for L in lm_ids) for i in cands}
        ranked = sorted(cands, key=lambda i: geo.side_rank(i, lm_ids, relation))
        for rank, i in enumerate(ranked):
            out[i]["o:lm_sat"] = 1.0
            out[i]["o:near_rank"] = 1.0 - rank / max(1, len(ranked) - 1)
            out[i]["o:near_close"] = space.closeness(gap[i], space.GAP_DECAY)
        if ranked:
            out[ranked[0]]["o:lm_best"] = 1.0


def direction_features(desc: Description, sym: G) -> dict[str, float]:
    """Features of a direction symbol (left@user, ...) or a person (user / robot) for one NP."""
    f = {"d:bias": 1.0}
    if desc.has_noun:
        f["d:has_noun"] = 1.0
    if sym.kind == "person":
        f["d:person"] = 1.0
        if desc.person == sym.value:
            f["d:person_match"] = 1.0
            f["d:lex_match"] = 1.0  # shared with directions: the words name this very symbol
        elif desc.person:
            f["d:person_mismatch"] = 1.0
        return f
    direction, frame = sym.value
    f["d:dir"] = 1.0
    if (direction, frame) in desc.directions:
        f["d:match"] = 1.0
        f["d:lex_match"] = 1.0
    elif any(d == direction for d, _ in desc.directions):
        f["d:frame_mismatch"] = 1.0
    elif desc.directions:
        f["d:mismatch"] = 1.0
    if desc.person:
        f["d:person_words"] = 1.0
    return f


def container_geometry(c: Container, geo: Geometry) -> dict[str, float]:
    """Shape features of a container, per type: phrase-independent, so cached per scene."""
    t, m = c.type, c.members
    f = {f"c:{t}:bias": 1.0}
    if len(m) == 2:
        f[f"c:{t}:pair"] = 1.0
    lefts = [geo.user[i][0] for i in m]
    nears = [geo.user[i][1] for i in m]
    zs = [geo.z[i] for i in m]
    stacked_all = all(geo.stacked(a, b) for a, b in zip(m, m[1:]))
    ground = all(geo.on_table[i] for i in m)
    if t == "tower":
        f["c:tower:stacked"] = float(stacked_all)
        f["c:tower:from_table"] = float(min(zs) < space.ON_TABLE_Z)
        f["c:tower:extendable"] = float(geo.extendable("tower", m))
        return f
    f[f"c:{t}:ground"] = float(ground)
    if t in ("row", "column"):
        f[f"c:{t}:aligned"] = float(line_fit(geo, t, m))
        f[f"c:{t}:regular"] = float(regular(geo, m))
    f[f"c:{t}:connected"] = float(geo.connected(t, m))
    f[f"c:{t}:extendable"] = float(geo.extendable(t, m))
    if t == "group":
        f["c:group:linear"] = float(max(nears) - min(nears) <= LINE_TOLERANCE
                                    or max(lefts) - min(lefts) <= LINE_TOLERANCE)
    return f


@dataclass(frozen=True)
class Wording:
    """What a noun phrase says about the container it names, read once per phrase."""

    container: str | None
    kinds: tuple[str, ...]
    colors: tuple[str, ...]
    number: int | None
    directions: tuple[tuple[str, str, float, float], ...]  # direction, frame, scene mean and half-spread ("of:" a side
    # of a landmark: its edge on that side and where its centre lies across that side)
    conjuncts: frozenset[int] | None = None  # a conjunction's: the objects its conjuncts grounded to
    extent: str | None = None  # "long" / "short" / "tight" / "loose": the extreme container on that scale
    either_line: bool = False  # "line": a row or a column


def _line_centres(geo: Geometry, ctype: str, frame: str) -> list[float]:
    """Where the scene's rows (or columns) lie across their run: each one's mean near-far (or
    left-right) place, over every row (column) of 3+ the objects form; computed once per scene."""
    cache = geo.__dict__.setdefault("_line_centres", {})
    if (ctype, frame) not in cache:
        across = "front" if ctype == "row" else "left"
        cache[(ctype, frame)] = [sum(geo.coord(i, across, frame) for i in c.members) / len(c.members)
                                 for c in adcg_containers(geo.ids, geo) if c.type == ctype and len(c.members) >= 3]
    return cache[(ctype, frame)]


def container_wording(desc: Description, children: list[Child], geo: Geometry) -> Wording:
    member_desc = [desc] + [ch.desc for ch in children if ch.relation == "of" and ch.desc is not None]
    numbers = [d.number for d in member_desc if d.number]
    dirs = list(desc.directions) + [ch.landmark.value for ch in children
                                    if ch.landmark is not None and ch.landmark.kind == "dir"]
    dirs += [_person_side(ch) for ch in children if ch.landmark is not None and ch.landmark.kind == "person"
             and ch.relation in PERSON_SIDES and ch.relation not in _NEAREST_PERSON]
    for ch in children:  # "the tower closest to you": in that person's frame, as make_view reads an object's
        if ch.landmark is not None and ch.landmark.kind == "person" and ch.relation in _NEAREST_PERSON:
            frame = "robot" if ch.landmark.value == "robot" else "user"
            dirs = [(d, frame) for d, _ in dirs] or [("front" if ch.relation != "from" else "back", frame)]
    placed = []
    dirs = [(BOARD.get(d, d), fr) for d, fr in dirs]  # rows, columns and groups lie flat: "the top row" is the far one
    for d, fr in dirs:
        if d in ("left", "right", "front", "back"):
            vals = [geo.coord(i, d, fr) for i in geo.ids]
            placed.append((d, fr, sum(vals) / len(vals), max(space.SPREAD_FLOOR, (max(vals) - min(vals)) / 2)))
        elif d == "middle" and desc.container in ("row", "column"):
            # "the middle row": the one across the middle of the rows (a row's place is near-far)
            vals = _line_centres(geo, desc.container, fr)
            if vals:
                placed.append(("middle", fr, 0.5 * (max(vals) + min(vals)),
                               max(space.SPREAD_FLOOR, (max(vals) - min(vals)) / 2)))
    for ch in children:  # "the row behind the mug": on that side of an object (container_features scores it)
        if ch.landmark is not None and ch.landmark.kind in ("obj", "objs", "container") and ch.relation in SIDE_DIRECTION:
            d, ids = SIDE_DIRECTION[ch.relation], ch.landmark.objects()
            across = sum(geo.coord(i, _ACROSS[d]) for i in ids) / len(ids)  # where straight behind it runs
            placed.append((f"of:{d}", "user", max(geo.coord(i, d) for i in ids), across))
    conjuncts = frozenset(i for ch in children if not ch.relation and ch.landmark is not None
                          for i in ch.landmark.objects()) if desc.conjunction else None
    return Wording(desc.container, tuple(k for d in member_desc for k in d.kinds),
                   tuple(k for d in member_desc for k in d.colors), numbers[0] if numbers else None, tuple(placed),
                   conjuncts, desc.extent, desc.either_line)


def container_features(w: Wording, c: Container, geo: Geometry, shape: dict[str, float]) -> dict[str, float]:
    """Features of one container for one NP: its shape, the words, size and place.

    A conjunction names a pair by its parts, not by a shape: its own factor reads only the
    container type and whether the members are exactly the conjuncts' groundings.
    """
    if w.conjuncts is not None:
        same = frozenset(c.members) == w.conjuncts
        return {"c:conj:bias": 1.0, f"c:conj:{c.type}": 1.0, ("c:conj:members" if same else "c:conj:other"): 1.0}
    f = dict(shape)
    lines = ("row", "column") if w.either_line and c.type in ("row", "column") else (c.type,)
    if w.container == c.type:
        f["c:lex_match"] = 1.0
    elif w.either_line and c.type == "column":
        f["c:line_column"] = 1.0  # "the line" may be a column (the corpus calls either one a line)
    elif w.container:
        f["c:lex_mismatch"] = 1.0
    else:
        f["c:no_word"] = 1.0
    n = len(c.members)
    if w.kinds:
        f["c:kind_frac"] = sum(geo.obj[i].kind in w.kinds for i in c.members) / n
    if w.colors:
        f["c:color_frac"] = sum(geo.obj[i].color in w.colors for i in c.members) / n
    if w.number:
        f["c:card_match" if n == w.number else "c:card_mismatch"] = 1.0
    if w.extent:  # one feature pair for every scale, so "the touching row" learns from "the long row"
        f["c:extent_best" if geo.extreme(w.extent, c, lines) else "c:extent_other"] = 1.0
    for direction, frame, mean, half in w.directions:
        if direction.startswith("of:"):  # beyond the landmark's edge on that side, the nearest best; else -1
            # "the tower behind the mug": the one straight behind it, so the sideways offset of the member
            # nearest that line counts as lead (as world/space.py scores an object's side)
            lead = sum(geo.coord(i, direction[3:], frame) for i in c.members) / n - mean
            off = min(abs(geo.coord(i, _ACROSS[direction[3:]], frame) - half) for i in c.members)
            score = 1.0 - min(1.0, (lead + off) / OF_SIDE_SPAN) if lead > space.SIDE_MIN_LEAD else -1.0
            f["c:dir_score"] = f.get("c:dir_score", 0.0) + score
            continue
        if direction == "middle":  # 1 across the layout's middle, -1 at its edge (a row's place is near-far)
            across = "front" if w.container == "row" else "left"
            centre = sum(geo.coord(i, across, frame) for i in c.members) / n
            f["c:dir_score"] = f.get("c:dir_score", 0.0) + max(-1.0, 1.0 - 2.0 * abs(centre - mean) / half)
            continue
        # -1..1 across the scene's own extent, so the more extreme of two right-hand rows wins.
        centre = sum(geo.coord(i, direction, frame) for i in c.members) / n
        f["c:dir_score"] = f.get("c:dir_score", 0.0) + max(-1.0, min(1.0, (centre - mean) / half))
    return f


def relation_features(words: tuple[str, ...], relation: str, landmark: G | None, pair: bool = False) -> dict[str, float]:
    """Features of a relation symbol for a PP with preposition `words` and a landmark grounding.

    `pair`: the landmark phrase is a conjunction; its container is then a kind of its own, so
    that "between [A and B]" teaches nothing about "in [the row]".
    """
    lex = {lx.RELATION_WORDS.get(w) for w in words}
    kind = "pair" if pair else landmark.kind if landmark is not None else "none"
    f = {"r:bias": 1.0, f"r:{relation}|lm:{kind}": 1.0}
    if relation in lex:
        f["r:lex_pair" if pair else "r:lex"] = 1.0
    for w in words:
        f[f"r:w:{w}|{relation}"] = 1.0
    return f


def action_features(words: tuple[str, ...], action: str, has_destination: bool, pronoun: bool) -> dict[str, float]:
    f = {"a:bias": 1.0, f"a:{action}|dest:{int(has_destination)}": 1.0}
    if any(lx.ACTION_WORDS.get(w) == action for w in words):
        f["a:lex"] = 1.0
    if pronoun:
        f[f"a:{action}|it"] = 1.0
    for w in words:
        f[f"a:w:{lx.stem(w)}|{action}"] = 1.0
    return f


__all__ = ["Child", "View", "make_view", "consistent", "object_features", "direction_features",
           "container_geometry", "container_features", "container_wording", "Wording", "relation_features", "action_features"]
