"""Template families of the corpus: each turns a scene into one referring noun phrase with gold
groundings. Families are grouped into clusters (what concept they exercise); the corpus
holds whole families out for the test split, some from every cluster.

Each family is `f(rz) -> (np_tree, referents) | None`; `rz` is a `realize.Realizer`.
"""

from __future__ import annotations

from collections.abc import Callable

from nltk import Tree

from grounders.adcg.families_between import btw_and, btw_in, btw_pair
from grounders.adcg.realize import SUPERLATIVE, Realizer, leaf, node
from world import space
from world.scene import SIZES

Family = Callable[[Realizer], "tuple[Tree, tuple[int, ...]] | None"]


def _pick_kind(rz: Realizer, minimum: int = 1, blocks_first: bool = False) -> str | None:
    kinds = sorted({o.kind for o in rz.scene.objects})
    kinds = [k for k in kinds if len(rz.kind_set(k)) >= minimum]
    if blocks_first and "block" in kinds and rz.rng.random() < 0.7:
        return "block"
    return rz.rng.choice(kinds) if kinds else None


def attr_plain(rz: Realizer):
    target = rz.rng.choice(rz.geo.ids)
    tree = rz.np_object(target)
    return (tree, (target,)) if tree is not None else None


def attr_bare(rz: Realizer):
    target = rz.rng.choice(rz.geo.ids)
    attrs = rz.unique_attrs(target)
    if attrs is None or attrs == (None, None):
        return None
    return node("NP", *rz.attr_leaves(*attrs), *rz.noun(rz.geo.obj[target].kind), gold=f"obj:{target}"), (target,)


def attr_one(rz: Realizer):
    target = rz.rng.choice(rz.geo.ids)
    o = rz.geo.obj[target]
    same = [i for i in rz.geo.ids if rz.geo.obj[i].color == o.color]
    if same != [target]:
        return None
    return node("NP", leaf("DT", "the"), leaf("JJ", o.color), leaf("NN", "one"), gold=f"obj:{target}"), (target,)


def _size_extreme(rz: Realizer, pool: list[int]) -> tuple[str, int] | None:
    """(superlative word, the one object of `pool` of the extreme size), or None on a tie."""
    large = rz.rng.random() < 0.5
    score = {i: SIZES.index(rz.geo.obj[i].size) * (1 if large else -1) for i in pool}
    winners = [i for i in pool if score[i] == max(score.values())]
    if len(pool) < 2 or len(winners) != 1:
        return None
    return rz.rng.choice(("biggest", "largest") if large else ("smallest",)), winners[0]


def _some_colour(rz: Realizer, ids: list[int]) -> str | None:
    """Sometimes a colour that at least two of `ids` share ('the smallest red mug')."""
    if rz.rng.random() >= 0.3:
        return None
    colors = sorted(c for c in {rz.geo.obj[i].color for i in ids} if sum(rz.geo.obj[i].color == c for i in ids) >= 2)
    return rz.rng.choice(colors) if colors else None


def size_kind(rz: Realizer):
    """'the biggest block', 'the smallest red mug': the one of its kind (and colour) of the extreme size."""
    kind = _pick_kind(rz, 2)
    if kind is None:
        return None
    color = _some_colour(rz, rz.kind_set(kind))
    found = _size_extreme(rz, rz.kind_set(kind, color))
    if found is None:
        return None
    word, target = found
    head = [leaf("DT", "the"), leaf("JJS", word), *rz.attr_leaves(None, color), *rz.noun(kind)]
    return node("NP", *head, gold=f"obj:{target}"), (target,)


def size_generic(rz: Realizer):
    """'the biggest one', 'the smallest red thing': the same among every object (of the colour)."""
    color = _some_colour(rz, list(rz.geo.ids))
    found = _size_extreme(rz, [i for i in rz.geo.ids if color is None or rz.geo.obj[i].color == color])
    if found is None:
        return None
    word, target = found
    noun = rz.rng.choice(("one", "thing", "object"))
    head = [leaf("DT", "the"), leaf("JJS", word), *rz.attr_leaves(None, color), leaf("NN", noun)]
    return node("NP", *head, gold=f"obj:{target}"), (target,)


def _extreme_setup(rz: Realizer, directions=("left", "right", "front", "back"), robot_ok: bool = True):
    kind = _pick_kind(rz, 2, blocks_first=True)
    if kind is None:
        return None
    color = None
    if rz.rng.random() < 0.3:
        colors = [c for c in {rz.geo.obj[i].color for i in rz.kind_set(kind)} if len(rz.kind_set(kind, c)) >= 2]
        color = rz.rng.choice(sorted(colors)) if colors else None
    direction = rz.rng.choice(directions)
    frame = "robot" if robot_ok and direction in ("left", "right") and rz.rng.random() < 0.3 else "user"
    target = rz.extreme(rz.kind_set(kind, color), direction, frame)
    if target is None:
        return None
    return kind, color, direction, frame, target


def dir_superlative(rz: Realizer):
    if rz.rng.random() < 0.25:  # "the top left block": a corner, in board words (same meaning: an extreme)
        return dir_corner(rz)
    setup = _extreme_setup(rz, robot_ok=False)
    if setup is None:
        return None
    kind, color, direction, _, target = setup
    head = [leaf("DT", "the"), leaf("JJS", SUPERLATIVE[direction]), *rz.attr_leaves(None, color), *rz.noun(kind)]
    return node("NP", *head, gold=f"obj:{target}"), (target,)


def dir_region(rz: Realizer):
    setup = _extreme_setup(rz)
    if setup is None:
        return None
    kind, color, direction, frame, target = setup
    head = node("NP", *rz.det(), *rz.attr_leaves(None, color), *rz.noun(kind))
    return node("NP", head, rz.pp_region(direction, frame), gold=f"obj:{target}"), (target,)


def _closest_adjp(rz: Realizer, who: str, far: bool) -> tuple[Tree, str, str]:
    word = rz.rng.choice(["farthest", "furthest"]) if far else rz.rng.choice(["closest", "nearest"])
    prep = leaf("IN", "from") if far else leaf("TO", "to")
    pp = node("PP", prep, rz.np_person(who), gold="rel:from" if far else "rel:to")
    direction = "back" if far else "front"
    return node("ADJP", leaf("JJS", word), pp), direction, ("user" if who == "user" else "robot")


def dir_closest(rz: Realizer):
    kind = _pick_kind(rz, 2, blocks_first=True)
    if kind is None:
        return None
    who, far = rz.rng.choice(["user", "robot"]), rz.rng.random() < 0.25
    adjp, direction, frame = _closest_adjp(rz, who, far)
    target = rz.extreme(rz.kind_set(kind), direction, frame)
    if target is None:
        return None
    return node("NP", node("NP", *rz.det(), *rz.noun(kind)), adjp, gold=f"obj:{target}"), (target,)


def dir_middle(rz: Realizer):
    """'the middle mug', 'the cup in the centre': the one nearest the middle of its kind's spread."""
    kind = _pick_kind(rz, 3, blocks_first=True)
    target = rz.middle(rz.kind_set(kind)) if kind is not None else None
    if target is None:
        return None
    word = rz.rng.choice(["middle", "middle", "centre", "center"])
    if rz.rng.random() < 0.5:
        return node("NP", *rz.det(), leaf("JJ", word), *rz.noun(kind), gold=f"obj:{target}"), (target,)
    head = node("NP", *rz.det(), *rz.noun(kind))
    pp = rz.pp("in", node("NP", leaf("DT", "the"), leaf("NN", word), gold="dir:middle@user"), "at")
    return node("NP", head, pp, gold=f"obj:{target}"), (target,)


def dir_corner(rz: Realizer):
    """'the top left block', 'the lower right cube': the one farthest into that corner of a flat table."""
    kind = _pick_kind(rz, 3, blocks_first=True)
    if kind is None:
        return None
    ids = [i for i in rz.kind_set(kind) if rz.geo.z[i] < space.ON_TABLE_Z]
    if len(ids) < 3 or len(ids) != len(rz.kind_set(kind)):
        return None
    depth, side = rz.rng.choice(["front", "back"]), rz.rng.choice(["left", "right"])
    # Both its own: first toward the side and first toward the depth, each by the corpus's margin.
    target = rz.extreme(ids, side)
    if target is None or rz.extreme(ids, depth) != target:
        return None
    word = rz.rng.choice({"back": ["top", "upper", "far", "back"], "front": ["bottom", "lower", "near", "front"]}[depth])
    head = [leaf("DT", "the"), leaf("JJ", word), leaf("JJ", side), *rz.noun(kind)]
    return node("NP", *head, gold=f"obj:{target}"), (target,)


def _index_words(rz: Realizer, c) -> tuple[list[Tree], int, Tree | None] | None:
    """Head words naming a position in container c ('middle', 'top', 'last', ...), the target,
    and an optional trailing ADJP ('closest to me')."""
    m, n = c.members, len(c.members)
    options = []
    if n >= 3 and n % 2 == 1:
        options.append(([leaf("JJ", rz.rng.choice(["middle", "centre", "center"]))], m[n // 2], None))
    if n >= 3:  # "the next-to-last block of the row", "the nearest-but-one block of the column"
        last = m[::-1] if c.type != "row" or rz.rng.random() < 0.5 else m
        options += [([leaf("JJ", rz.rng.choice(PENULTIMATE))], last[-2] if last is m else m[-2], None)]
        first, far = {"row": ("leftmost", "rightmost"), "column": ("nearest", "farthest"),
                      "tower": ("lowest", "top")}[c.type]
        options += [([leaf("JJS", f"{first}_but_one")], m[1], None), ([leaf("JJS", f"{far}_but_one")], m[-2], None)]
    if c.type == "row":
        options += [([leaf("JJS", "leftmost")], m[0], None), ([leaf("JJS", "rightmost")], m[-1], None),
                    ([leaf("JJ", "first")], m[0], None), ([leaf("JJ", "last")], m[-1], None)]
    if c.type == "column":
        adjp, _, _ = _closest_adjp(rz, "user", False)
        options += [([leaf("JJS", "nearest")], m[0], None), ([leaf("JJS", "farthest")], m[-1], None),
                    ([], m[0], adjp)]
    if c.type == "tower":
        options += [([leaf("JJ", "top")], m[-1], None), ([leaf("JJ", "bottom")], m[0], None),
                    ([leaf("JJS", "highest")], m[-1], None)]
    return rz.rng.choice(options) if options else None


PENULTIMATE = ["next_to_last", "next_to_last", "second_to_last", "penultimate", "last_but_one"]


def _in_container(rz: Realizer, bare: bool):
    cands = [c for c in rz.containers if c.type != "group" and len(c.members) >= 2]
    if not cands:
        return None
    c = rz.rng.choice(cands)
    cont = rz.np_container(c, allow_bare=bare)
    if cont is None or (bare and len(rz.container_candidates(c.type)) != 1):
        return None
    picked = _index_words(rz, c)
    if picked is None:
        return None
    words, target, adjp = picked
    prep = rz.rng.choice(["in", "of"] if c.type != "tower" else ["of", "in", "on"])
    head = node("NP", *rz.det(0.0), *words, *rz.noun("block"))
    parts = [head, rz.pp(prep, cont, "in")] + ([adjp] if adjp is not None else [])
    return node("NP", *parts, gold=f"obj:{target}"), (target,)


def idx_in(rz: Realizer):
    return _in_container(rz, bare=True)


def idx_of_n(rz: Realizer):
    return _in_container(rz, bare=False)


def _from_end(rz: Realizer, ids: list[int], directions) -> tuple[int, int, str] | None:
    direction = rz.rng.choice(directions)
    k = rz.rng.randint(2, 3)
    target = rz.extreme(ids, direction, "user", rank=k - 1)
    return (target, k, direction) if target is not None else None


def idx_from(rz: Realizer):
    kind = _pick_kind(rz, 3, blocks_first=True)
    if kind is None:
        return None
    found = _from_end(rz, rz.kind_set(kind), ("left", "right", "front", "back"))
    if found is None:
        return None
    target, k, direction = found
    head = node("NP", leaf("DT", "the"), rz.ordinal(k), *rz.noun(kind))
    from_pp = rz.pp("from", rz.np_direction(direction), "from")
    return node("NP", head, from_pp, gold=f"obj:{target}"), (target,)


def nest_from(rz: Realizer):
    cands = [c for c in rz.containers if c.type in ("row", "column", "tower") and len(c.members) >= 3]
    if not cands:
        return None
    c = rz.rng.choice(cands)
    dirs = {"row": ("left", "right"), "column": ("front", "back"), "tower": ("top", "bottom")}[c.type]
    direction = rz.rng.choice(dirs)
    k = rz.rng.randint(2, min(3, len(c.members)))
    order = c.members if direction in ("left", "front", "bottom") else c.members[::-1]
    target = order[k - 1]
    cont = rz.np_container(c, allow_bare=True)
    if cont is None:
        return None
    head = node("NP", leaf("DT", "the"), rz.ordinal(k), *rz.noun("block"))
    if c.type != "tower" and rz.rng.random() < 0.5:
        # "from the right end", "from the far end" (of a column), "from the near end"
        word = rz.rng.choice({"left": ["left"], "right": ["right"], "front": ["near", "front"],
                              "back": ["far", "back"]}[direction])
        end = node("NP", leaf("DT", "the"), leaf("JJ", word), leaf("NN", "end"), gold=f"dir:{direction}@user")
        from_pp = rz.pp("from", end, "from")
    else:
        from_pp = rz.pp("from", rz.np_direction(direction), "from")
    return node("NP", head, from_pp, rz.pp(rz.rng.choice(["in", "of"]), cont, "in"), gold=f"obj:{target}"), (target,)


def cont_ref(rz: Realizer):
    if not rz.containers:
        return None
    c = rz.rng.choice(rz.containers)
    tree = rz.np_container(c, allow_bare=True)
    return (tree, tuple(c.members)) if tree is not None else None


def cont_members(rz: Realizer):
    if not rz.containers:
        return None
    c = rz.rng.choice(rz.containers)
    cont = rz.np_container(c, allow_bare=True)
    if cont is None:
        return None
    n = len(c.members)
    head = [leaf("DT", "the")] + ([rz.number(n)] if rz.rng.random() < 0.4 else []) + rz.noun("block", plural=True)
    gold = f"objs:{','.join(map(str, sorted(c.members)))}"
    return node("NP", node("NP", *head), rz.pp("in", cont, "in"), gold=gold), tuple(sorted(c.members))


def cont_whole(rz: Realizer):
    """'the whole row', 'the entire stack of three blocks': a container named as a whole."""
    if not rz.containers:
        return None
    c = rz.rng.choice(rz.containers)
    tree = rz.np_container(c, allow_bare=True)
    if tree is None:
        return None
    head = tree[0] if isinstance(tree[0], Tree) and tree[0].label() == "NP" else tree
    head.insert(1 if head[0].label() == "DT" else 0, leaf("JJ", rz.rng.choice(["whole", "entire"])))
    return tree, tuple(c.members)


def cont_all(rz: Realizer):
    """'all the blocks in the row', 'every block of the tower', 'each cube in the column'."""
    if not rz.containers:
        return None
    c = rz.rng.choice(rz.containers)
    cont = rz.np_container(c, allow_bare=True)
    if cont is None:
        return None
    form = rz.rng.choice(["all", "every", "each"])
    if form == "all":
        head = [leaf("DT", "all")] + ([leaf("DT", "the")] if rz.rng.random() < 0.6 else []) + rz.noun("block", True)
    else:
        head = [leaf("DT", form)] + rz.noun("block")
    gold = f"objs:{','.join(map(str, sorted(c.members)))}"
    prep = rz.rng.choice(["in", "of"])
    return node("NP", node("NP", *head), rz.pp(prep, cont, "in"), gold=gold), tuple(sorted(c.members))


def _plural(rz: Realizer):
    kind = _pick_kind(rz, 3, blocks_first=True)
    if kind is None:
        return None
    ids = rz.kind_set(kind)
    n = rz.rng.randint(2, min(3, len(ids) - 1))
    direction = rz.rng.choice(["left", "right", "front", "back"])
    order = sorted(ids, key=lambda i: -rz.geo.coord(i, direction))
    gap = rz.geo.coord(order[n - 1], direction) - rz.geo.coord(order[n], direction)
    if gap < space.CORPUS_LEAD:
        return None
    return kind, n, direction, tuple(sorted(order[:n]))


def plural_region(rz: Realizer):
    got = _plural(rz)
    if got is None:
        return None
    kind, n, direction, members = got
    head = node("NP", leaf("DT", "the"), rz.number(n), *rz.noun(kind, plural=True))
    gold = f"objs:{','.join(map(str, members))}"
    return node("NP", head, rz.pp_region(direction), gold=gold), members


def plural_superlative(rz: Realizer):
    got = _plural(rz)
    if got is None:
        return None
    kind, n, direction, members = got
    words = [leaf("DT", "the"), rz.number(n), leaf("JJS", SUPERLATIVE[direction]), *rz.noun(kind, plural=True)]
    return node("NP", *words, gold=f"objs:{','.join(map(str, members))}"), members


def _landmark(rz: Realizer, exclude: int | None = None) -> tuple[int, Tree] | None:
    ids = [i for i in rz.geo.ids if i != exclude]
    if not ids:
        return None
    lm = rz.rng.choice(ids)
    tree = rz.np_object(lm)
    return (lm, tree) if tree is not None else None


REL_PREPS = {"next_to": ["next_to", "beside", "near", "next_to"], "left_of": ["left_of", "to_the_left_of"],
             "right_of": ["right_of", "to_the_right_of"], "front_of": ["in_front_of"], "behind": ["behind"]}


def related(rz: Realizer, relation: str, landmark: int, kind: str) -> int | None:
    """The object of `kind` that stands in `relation` to the landmark (nearest such), if clear."""
    g = rz.geo
    cands = [i for i in rz.kind_set(kind) if i != landmark and not g.stacked(i, landmark)]
    if relation != "next_to":
        d = {"left_of": "left", "right_of": "right", "front_of": "front", "behind": "back"}[relation]
        cands = [i for i in cands if g.coord(i, d) - g.coord(landmark, d) > space.SIDE_MIN_LEAD]
    # straight that way first, then nearest (Geometry.side_rank)
    dist = sorted((*g.side_rank(i, (landmark,), relation), i) for i in cands)
    if not dist or (len(dist) > 1 and dist[1][0] == dist[0][0] and dist[1][1] - dist[0][1] < space.CORPUS_NEAREST_LEAD):
        return None
    return dist[0][2]


def rel_next(rz: Realizer, relations=("next_to",)):
    lm = _landmark(rz)
    kind = _pick_kind(rz, 1)
    if lm is None or kind is None:
        return None
    relation = rz.rng.choice(relations)
    target = related(rz, relation, lm[0], kind)
    if target is None:
        return None
    prep = rz.rng.choice(REL_PREPS[relation])
    head = node("NP", *rz.det(), *rz.noun(kind))
    return node("NP", head, rz.pp(prep, lm[1], relation), gold=f"obj:{target}"), (target,)


def rel_dir(rz: Realizer):
    return rel_next(rz, ("left_of", "right_of", "front_of", "behind"))


def rel_on(rz: Realizer, preps=("on", "on", "onto")):
    towers = [c for c in rz.containers if c.type == "tower"]
    if not towers:
        return None
    t = rz.rng.choice(towers)
    k = rz.rng.randrange(len(t.members) - 1)
    lm, target = t.members[k], t.members[k + 1]
    lm_tree = rz.np_object(lm)
    if lm_tree is None:
        return None
    head = node("NP", *rz.det(), *rz.noun("block"))
    return node("NP", head, rz.pp(rz.rng.choice(preps), lm_tree, "on"), gold=f"obj:{target}"), (target,)


def rel_on_top(rz: Realizer):
    return rel_on(rz, ("on_top_of", "above", "over"))


# family -> (cluster, builder). A cluster is one meaning; its families are different
# phrasings of it, so holding a family out tests unseen language for a known meaning.
FAMILIES: dict[str, tuple[str, Family]] = {
    "attr_plain": ("attribute", attr_plain), "attr_bare": ("attribute", attr_bare), "attr_one": ("attribute", attr_one),
    "size_kind": ("size", size_kind), "size_generic": ("size", size_generic),
    "dir_superlative": ("extreme", dir_superlative), "dir_region": ("extreme", dir_region),
    "dir_closest": ("extreme", dir_closest), "dir_middle": ("extreme", dir_middle), "dir_corner": ("extreme", dir_corner),
    "idx_in": ("container_index", idx_in), "idx_of_n": ("container_index", idx_of_n),
    "idx_from": ("counting", idx_from), "nest_from": ("counting", nest_from),
    "cont_ref": ("container", cont_ref), "cont_whole": ("container", cont_whole),
    "cont_members": ("members", cont_members), "cont_all": ("members", cont_all),
    "plural_region": ("plural", plural_region), "plural_superlative": ("plural", plural_superlative),
    "rel_next": ("relation", rel_next), "rel_dir": ("relation", rel_dir),
    "rel_on": ("stack", rel_on), "rel_on_top": ("stack", rel_on_top),
    "btw_and": ("between", btw_and), "btw_in": ("between", btw_in), "btw_pair": ("between", btw_pair),
}

__all__ = ["FAMILIES", "Family", "related"]
