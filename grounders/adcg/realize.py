"""Words and gold trees for the corpus: noun phrases that refer to objects, containers and
directions, each node annotated with its true grounding.

A `Realizer` holds one scene and a seeded random source. Each `np_*` method either
returns `(tree, referents)` for a true, unambiguous description of its target or None
when the scene offers no such description (the corpus then tries another). Ambiguity is
checked with margins (3 cm along a direction), so the gold answers are ones a person
would agree with. Gold keys: `obj:3`, `objs:1,2`, `row:1,2,3`, `dir:left@user`, `user`,
`robot`, `it`, `rel:next_to`, and an action name for a VP.
"""

from __future__ import annotations

import random

from nltk import Tree

from grounders.adcg.features import GRID_SPREAD
from grounders.adcg.symbols import Container, Geometry, recorded_containers
from world import space

MARGIN = space.CORPUS_LEAD
KIND_SYNONYMS = {"block": [("block",), ("block",), ("cube",), ("box",)], "mug": [("mug",), ("cup",)],
                 "can": [("can",), ("tin",)], "bottle": [("bottle",)], "bowl": [("bowl",)], "ball": [("ball",)],
                 "duck": [("duck",)], "teddy": [("teddy", "bear"), ("teddy",), ("bear",)],
                 "lego": [("lego",), ("brick",)]}
PLURALS = {"block": "blocks", "cube": "cubes", "box": "boxes", "mug": "mugs", "cup": "cups", "can": "cans",
           "tin": "tins", "bottle": "bottles", "bowl": "bowls", "ball": "balls", "duck": "ducks", "teddy": "teddies",
           "bear": "bears", "lego": "legos", "brick": "bricks"}
CONTAINER_SYNONYMS = {"row": ["row", "row", "line"], "column": ["column", "column", "line"],
                      "tower": ["tower", "tower", "stack", "pile"], "group": ["group", "cluster", "bunch"]}
NUMBERS = ["zero", "one", "two", "three", "four", "five", "six", "seven", "eight", "nine", "ten", "eleven", "twelve"]
ORDINALS = ["", "first", "second", "third", "fourth", "fifth", "sixth", "seventh"]
ORDINAL_DIGITS = ["", "1st", "2nd", "3rd", "4th", "5th", "6th", "7th"]
SUPERLATIVE = {"left": "leftmost", "right": "rightmost", "front": "nearest", "back": "farthest",
               "top": "top", "bottom": "bottom"}
# Board words for a person facing the table: the far side is "top" / "upper" / "back" / "far".
BOARD_WORDS = {"left": ["left"], "right": ["right"], "front": ["front", "near", "bottom", "lower"],
               "back": ["back", "far", "top", "upper"], "middle": ["middle", "middle", "centre", "center"]}
EXTENT_SAY = {"long": {"row": ["long", "longest", "long"], "column": ["long", "longest"],
                       "tower": ["tall", "tallest", "high", "biggest"], "group": ["big", "biggest", "large"]},
              "short": {"row": ["short", "shortest"], "column": ["short", "shortest"],
                        "tower": ["short", "shortest", "small", "low"], "group": ["little", "small", "smallest"]}}
# Comparatives, said when there are exactly two of the type ("the longer row", "the smaller stack").
EXTENT_COMPARE = {"long": {"row": ["longer"], "column": ["longer"], "tower": ["taller", "higher", "bigger"],
                           "group": ["bigger", "larger"]},
                  "short": {"row": ["shorter"], "column": ["shorter"], "tower": ["shorter", "smaller", "lower"],
                            "group": ["smaller"]}}
# Spacing words: "the touching row", "the tight group", "the loose cluster".
SPACING_SAY = {"tight": ["touching", "tight", "tightest", "packed", "compact"],
               "loose": ["loose", "loosest", "spread", "sparse"]}
SPACING_LEAD = 0.01  # metres: a structure is "the tight one" only when its typical gap is this much below the others'
ORIENTATION_SAY = {"row": "horizontal", "column": "vertical"}
REGION_WORDS = {"middle": [("in", "middle"), ("in", "centre")],
                "left": [("on", "left"), ("at", "left")], "right": [("on", "right"), ("at", "right")],
                "front": [("at", "front"), ("in", "front")], "back": [("at", "back"), ("in", "back")]}


def leaf(tag: str, word: str) -> Tree:
    return Tree(tag, [word])


def node(label: str, *children: Tree, gold: str | None = None) -> Tree:
    tree = Tree(label, list(children))
    tree.gold = gold  # read by `gold_of`; a plain attribute on the nltk Tree
    return tree


def gold_of(tree: Tree) -> dict[str, str]:
    """`{"NP:0:3": "obj:4", ...}` for every annotated node of a gold tree."""
    out: dict[str, str] = {}

    def walk(t: Tree, start: int) -> int:
        if isinstance(t[0], str):
            return start + 1
        end = start
        for child in t:
            end = walk(child, end)
        if getattr(t, "gold", None):
            out[f"{t.label()}:{start}:{end}"] = t.gold
        return end

    walk(tree, 0)
    return out


class Realizer:
    """Describes objects, containers and directions of one scene, with gold annotations."""

    def __init__(self, scene, rng: random.Random) -> None:
        self.scene, self.rng, self.geo = scene, rng, Geometry(scene)
        self.containers = recorded_containers(scene)

    # ---- small word helpers ---------------------------------------------------------------
    def det(self, p_drop: float = 0.08) -> list[Tree]:
        return [] if self.rng.random() < p_drop else [leaf("DT", "the")]

    def noun(self, kind: str, plural: bool = False) -> list[Tree]:
        words = self.rng.choice(KIND_SYNONYMS[kind])
        if plural:
            words = words[:-1] + (PLURALS[words[-1]],)
        return [leaf("NNS" if plural and i == len(words) - 1 else "NN", w) for i, w in enumerate(words)]

    def number(self, n: int) -> Tree:
        return leaf("CD", str(n) if self.rng.random() < 0.3 else NUMBERS[n])

    def ordinal(self, k: int) -> Tree:
        return leaf("JJ", ORDINAL_DIGITS[k] if self.rng.random() < 0.3 else ORDINALS[k])

    def kind_set(self, kind: str, color: str | None = None) -> list[int]:
        return [i for i in self.geo.ids if self.geo.obj[i].kind == kind and (color is None or self.geo.obj[i].color == color)]

    # ---- geometry oracles -----------------------------------------------------------------
    def extreme(self, ids: list[int], direction: str, frame: str = "user", rank: int = 0) -> int | None:
        """The rank-th object toward `direction`, if separated from its neighbours by MARGIN."""
        if len(ids) < rank + 1:
            return None
        order = sorted(ids, key=lambda i: -self.geo.coord(i, direction, frame))
        vals = [self.geo.coord(i, direction, frame) for i in order]
        margin = space.CORPUS_HEIGHT_LEAD if direction in ("top", "bottom") else MARGIN
        if rank + 1 < len(vals) and vals[rank] - vals[rank + 1] < margin:
            return None
        if rank > 0 and vals[rank - 1] - vals[rank] < margin:
            return None
        return order[rank]

    def middle(self, ids: list[int]) -> int | None:
        """Among 3+ scattered objects, the one nearest the centre of their spread on the axis
        where they spread most (on both, for a grid), if nearer than any other by MARGIN ("the mug in the middle")."""
        if len(ids) < 3:
            return None
        spread = [max(self.geo.user[i][a] for i in ids) - min(self.geo.user[i][a] for i in ids) for a in (0, 1)]
        # as features._middle reads it: both axes when they spread about as much (a grid), else the wider
        axes = [0, 1] if min(spread) >= GRID_SPREAD * max(spread) else [max((0, 1), key=lambda a: spread[a])]
        centre = [0.5 * (max(self.geo.user[i][a] for i in ids) + min(self.geo.user[i][a] for i in ids)) for a in (0, 1)]
        off = sorted((sum((self.geo.user[i][a] - centre[a]) ** 2 for a in axes) ** 0.5, i) for i in ids)
        (d0, first), (d1, _) = off[:2]
        return first if d1 - d0 >= MARGIN else None

    def unique_attrs(self, target: int, pool: list[int] | None = None) -> tuple[str | None, str | None] | None:
        """(size, colour) words (either may be None) that single out `target` in `pool`."""
        o = self.geo.obj[target]
        pool = [i for i in (pool or self.geo.ids) if self.geo.obj[i].kind == o.kind]
        options = [(None, o.color), (o.size, o.color), (o.size, None)] if len(pool) > 1 else [(None, None)]
        self.rng.shuffle(options)
        for size, color in options + [(o.size, o.color)]:
            same = [i for i in pool if (size is None or self.geo.obj[i].size == size)
                    and (color is None or self.geo.obj[i].color == color)]
            if same == [target]:
                return size, color
        return None

    def attr_leaves(self, size: str | None, color: str | None) -> list[Tree]:
        size_word = {"small": self.rng.choice(["small", "small", "little"]), "large": self.rng.choice(["large", "big"]),
                     "medium": "medium"}.get(size or "")
        return ([leaf("JJ", size_word)] if size_word else []) + ([leaf("JJ", color)] if color else [])

    # ---- noun phrases ---------------------------------------------------------------------
    def np_object(self, target: int, pool: list[int] | None = None) -> Tree | None:
        """'the small red block' (or 'the red one'): attributes that single out the target."""
        attrs = self.unique_attrs(target, pool)
        if attrs is None:
            return None
        o = self.geo.obj[target]
        head = self.noun(o.kind) if not (attrs[1] and self.rng.random() < 0.1) else [leaf("NN", "one")]
        return node("NP", *self.det(), *self.attr_leaves(*attrs), *head, gold=f"obj:{target}")

    def np_direction(self, direction: str, frame: str = "user", words: tuple[str, ...] | None = None) -> Tree:
        """'the left', 'your left', 'my right', 'the back' as a direction symbol."""
        word = words[-1] if words else direction
        if frame == "robot":
            head = [leaf("PRP$", "your")]
        elif self.rng.random() < 0.15 and direction in ("left", "right"):
            head = [leaf("PRP$", "my")]
        else:
            head = [leaf("DT", "the")]
        return node("NP", *head, leaf("NN", word), gold=f"dir:{direction}@{frame}")

    def np_person(self, who: str) -> Tree:
        if who == "user":
            return node("NP", leaf("PRP", "me"), gold="user")
        if self.rng.random() < 0.5:
            return node("NP", leaf("PRP", "you"), gold="robot")
        return node("NP", leaf("DT", "the"), leaf("NN", "robot"), gold="robot")

    def pp(self, prep: str, child: Tree, relation: str, tag: str = "IN") -> Tree:
        return node("PP", leaf(tag, prep), child, gold=f"rel:{relation}")

    def pp_region(self, direction: str, frame: str = "user") -> Tree:
        prep, word = self.rng.choice(REGION_WORDS[direction])
        return self.pp(prep, self.np_direction(direction, frame, (word,)), "at")

    def container_candidates(self, ctype: str) -> list[Container]:
        return [c for c in self.containers if c.type == ctype]

    def np_container(self, c: Container, allow_bare: bool = True) -> Tree | None:
        """'the row', 'the row of five blocks', 'the row of five', 'the row on the right', 'the right row of 5 blocks'."""
        said = self.rng.choice(CONTAINER_SYNONYMS[c.type])
        word = leaf("NN", said)
        # "line" runs either way (a row or a column in the person's view), so what makes the named one
        # unique is weighed against every row and column.
        either = said == "line"
        same = [x for x in self.containers if x.type in ("row", "column")] if either else self.container_candidates(c.type)
        mixed = len({x.type for x in same}) > 1
        gold = c.key()
        n = len(c.members)
        options = []
        if allow_bare and len(same) == 1:
            options.append("bare")
        if sum(len(x.members) == n for x in same) == 1:
            options.append("of_n")
        kind = self.geo.obj[c.members[0]].kind
        direction = None if mixed else self._container_direction(c, same)  # "the middle line" reads a row's place
        if direction:
            options += ["region", "adj"]
        extent = self._container_extent(c, same)
        if extent:
            options += ["extent", "extent"]
        spacing = self._container_spacing(c, same)
        if spacing:
            options += ["spacing"]
        color = self._container_color(c, same)
        if color:
            options += ["color", "color"]
        if c.type in ORIENTATION_SAY and not any(x.type == ("column" if c.type == "row" else "row")
                                                 for x in self.containers) and len(same) == 1:
            options.append("orient")
        if not options:
            return None
        choice = self.rng.choice(options)
        if choice == "extent":  # "the long row", "the short tower", "the biggest group", "the taller stack"
            says = EXTENT_SAY[extent][c.type] + (EXTENT_COMPARE[extent][c.type] * 2 if len(same) == 2 else [])
            return node("NP", *self.det(0.0), leaf("JJ", self.rng.choice(says)), word, gold=gold)
        if choice == "spacing":  # "the touching row", "the loose group"
            return node("NP", *self.det(0.0), leaf("JJ", self.rng.choice(SPACING_SAY[spacing])), word, gold=gold)
        if choice == "color":  # "the blue row", "the column of red blocks", "the stack of small green cubes"
            if self.rng.random() < 0.5:
                return node("NP", *self.det(0.0), leaf("JJ", color), word, gold=gold)
            sizes = {self.geo.obj[i].size for i in c.members}
            size = self.attr_leaves(next(iter(sizes)), None) if len(sizes) == 1 and self.rng.random() < 0.3 else []
            members = node("NP", *size, leaf("JJ", color), *self.noun(kind, plural=True))
            return node("NP", node("NP", *self.det(0.0), word), node("PP", leaf("IN", "of"), members, gold="rel:of"),
                        gold=gold)
        if choice == "orient":  # "the vertical line"
            noun = leaf("NN", self.rng.choice(["line", "line", CONTAINER_SYNONYMS[c.type][0]]))
            return node("NP", *self.det(0.0), leaf("JJ", ORIENTATION_SAY[c.type]), noun, gold=gold)
        counted = [] if self.rng.random() < 0.25 else self.noun(kind, plural=True)  # "the row of five (blocks)"
        of_n = node("PP", leaf("IN", "of"), node("NP", self.number(n), *counted), gold="rel:of")
        if choice == "bare":
            return node("NP", *self.det(0.0), word, gold=gold)
        if choice == "of_n":
            return node("NP", node("NP", *self.det(0.0), word), of_n, gold=gold)
        with_n = sum(len(x.members) == n for x in same) >= 1 and self.rng.random() < 0.5
        if choice == "region":
            inner = node("NP", *self.det(0.0), word)
            if not with_n and self.rng.random() < 0.4:
                of_n = node("PP", leaf("IN", "of"), node("NP", *self.noun(kind, plural=True)), gold="rel:of")
                with_n = True
            region = self._person_pp(c, same) if self.rng.random() < 0.4 else None
            parts = [inner] + ([of_n] if with_n else []) + [region or self.pp_region(direction)]
            return node("NP", *parts, gold=gold)
        head = node("NP", *self.det(0.0), leaf("JJ", self.rng.choice(BOARD_WORDS[direction])), word)
        return node("NP", head, of_n, gold=gold) if with_n else node("NP", *head, gold=gold)

    def _container_extent(self, c: Container, same: list[Container]) -> str | None:
        """'long' / 'short' when `c` alone has the most / fewest members of its type (2+ of them)."""
        if len(same) < 2:
            return None
        sizes = sorted(len(x.members) for x in same)
        n = len(c.members)
        if n == sizes[-1] and sizes.count(n) == 1:
            return "long"
        if n == sizes[0] and sizes.count(n) == 1:
            return "short"
        return None

    def _container_spacing(self, c: Container, same: list[Container]) -> str | None:
        """'tight' / 'loose' when `c` alone has clearly the least / most room between its members."""
        if len(same) < 2 or c.type == "tower":
            return None
        mine = self.geo.spacing(c)
        rest = [self.geo.spacing(x) for x in same if x != c]
        if mine + SPACING_LEAD <= min(rest):
            return "tight"
        if mine - SPACING_LEAD >= max(rest):
            return "loose"
        return None

    def _container_color(self, c: Container, same: list[Container]) -> str | None:
        """The colour every member of `c` has, when no other container of the type is half that colour."""
        colors = {self.geo.obj[i].color for i in c.members}
        if len(same) < 2 or len(colors) != 1:
            return None
        color = next(iter(colors))
        for x in same:
            if x != c and 2 * sum(self.geo.obj[i].color == color for i in x.members) >= len(x.members):
                return None
        return color

    def _person_pp(self, c: Container, same: list[Container]) -> Tree | None:
        """'in front of the robot', 'behind me': a side of a person the container is nearest to."""
        options = [("robot", "front_of"), ("user", "front_of"), ("robot", "behind"), ("user", "behind")]
        for who, relation in self.rng.sample(options, 4):
            d, frame = ("front" if relation == "front_of" else "back"), ("robot" if who == "robot" else "user")

            def centre(x: Container, d: str = d, frame: str = frame) -> float:
                return sum(self.geo.coord(i, d, frame) for i in x.members) / len(x.members)
            ranked = sorted(same, key=lambda x: -centre(x))
            if ranked[0] == c and centre(ranked[0]) - centre(ranked[1]) > space.CORPUS_CONTAINER_LEAD:
                prep = "in_front_of" if relation == "front_of" else "behind"
                return self.pp(prep, self.np_person(who), relation)
        return None

    def _middle_line(self, c: Container, same: list[Container]) -> bool:
        """Whether row / column `c` of 3+ is the one across the middle of the layout ("the middle row"):
        its centre nearest the midpoint of every object's spread, clear of the next by the corpus lead."""
        if c.type not in ("row", "column") or len(same) < 3:
            return False
        across = "front" if c.type == "row" else "left"
        vals = [self.geo.coord(i, across) for i in self.geo.ids]
        mid = 0.5 * (max(vals) + min(vals))
        off = sorted((abs(sum(self.geo.coord(i, across) for i in x.members) / len(x.members) - mid), x.key())
                     for x in same)
        return off[0][1] == c.key() and off[1][0] - off[0][0] > space.CORPUS_CONTAINER_LEAD

    def _container_direction(self, c: Container, same: list[Container]) -> str | None:
        if len(same) < 2:
            return None
        if self.rng.random() < 0.5 and self._middle_line(c, same):
            return "middle"
        for direction in self.rng.sample(["left", "right", "front", "back"], 4):
            def centre(x: Container, d=direction) -> float:
                return sum(self.geo.coord(i, d) for i in x.members) / len(x.members)
            ranked = sorted(same, key=lambda x: -centre(x))
            if ranked[0] == c and centre(ranked[0]) - centre(ranked[1]) > space.CORPUS_CONTAINER_LEAD:
                return direction
        return None


__all__ = ["Realizer", "leaf", "node", "gold_of", "MARGIN", "SUPERLATIVE", "ORDINALS", "NUMBERS"]
