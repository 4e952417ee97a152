"""What one phrase grounds to (`G`), and the words of a noun phrase read as a `Description`.

`G.kind` is one of obj (one object), objs (a set), container (an abstract symbol),
dir (a direction, in the user's or the robot's frame), person (user / robot), it (the
held object), rel (a PP's relation) and action (a VP's). `G.key()` is the string the
corpus annotates, so search results and gold compare directly.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from grounders import lexicon as lx
from grounders.adcg.symbols import Container, Geometry


@dataclass(frozen=True)
class G:
    kind: str
    value: object = None  # int, tuple of ints, Container, (direction, frame), "user"/"robot", str

    def key(self) -> str:
        if self.kind == "obj":
            return f"obj:{self.value}"
        if self.kind == "objs":
            return "objs:" + ",".join(map(str, sorted(self.value)))
        if self.kind == "container":
            return self.value.key()
        if self.kind == "dir":
            return f"dir:{self.value[0]}@{self.value[1]}"
        if self.kind == "rel":
            return f"rel:{self.value}"
        if self.kind in ("person", "action"):
            return str(self.value)
        return self.kind

    def objects(self) -> tuple[int, ...]:
        """The object ids this grounding refers to (a container's members in order)."""
        if self.kind == "obj":
            return (self.value,)
        if self.kind == "objs":
            return tuple(self.value)
        if self.kind == "container":
            return self.value.members
        return ()

    def __str__(self) -> str:
        if self.kind == "container":
            return str(self.value)
        if self.kind == "obj":
            return f"object {self.value}"
        return self.key()


def parse_key(key: str, geo: Geometry) -> G | None:
    """The G a gold key names ('obj:3', 'row:1,2,3', 'dir:left@user', 'user', 'rel:on')."""
    if key in ("user", "robot"):
        return G("person", key)
    if key == "it":
        return G("it")
    if key in ("pick", "place", "point"):
        return G("action", key)
    head, _, rest = key.partition(":")
    if head == "obj":
        return G("obj", int(rest))
    if head == "objs":
        return G("objs", tuple(int(v) for v in rest.split(",")))
    if head == "dir":
        d, _, frame = rest.partition("@")
        return G("dir", (d, frame))
    if head == "rel":
        return G("rel", rest)
    if head in ("row", "column", "tower", "group"):
        ids = [int(v) for v in rest.split(",")]
        return G("container", Container(head, geo.order(head, ids)))
    return None


@dataclass(frozen=True)
class Description:
    """The content words of one noun phrase, mapped through the lexicon."""

    kinds: tuple[str, ...] = ()
    colors: tuple[str, ...] = ()
    sizes: tuple[str, ...] = ()
    size_superlative: str | None = None
    directions: tuple[tuple[str, str], ...] = ()  # (direction, frame)
    ordinal: int | None = None
    number: int | None = None
    container: str | None = None
    generic: bool = False
    plural: bool = False
    person: str | None = None
    pronoun: bool = False
    stems: tuple[str, ...] = field(default=())
    conjunction: bool = False  # "the red block and the blue block": the phrase names its conjuncts together
    extent: str | None = None  # "long" / "short": a container's size word ("the short tower")
    count_from: str | None = None  # "the nearest-but-one": counted (ordinal 2) from this side
    either_line: bool = False  # "the line": a row or a column, whichever the rest of the words fit
    touching: bool = False  # "the blocks that touch": only those touching another that fits the words
    apart: bool = False  # "the one sitting apart": the one clearly farther from the others than they are from theirs

    @property
    def has_noun(self) -> bool:
        return bool(self.kinds or self.generic or self.container)


def describe_words(words: tuple[str, ...], tags: tuple[str, ...]) -> Description:
    """Read a phrase's own words: kind, colour, size, directions (with 'your'/'my'), numbers."""
    kinds, colors, sizes, dirs = [], [], [], []
    d = {"ordinal": None, "number": None, "container": None, "generic": False, "plural": False,
         "person": None, "pronoun": False, "size_superlative": None}
    frame = "user"
    on_container = any(w in lx.CONTAINER_WORDS and t.startswith("NN") for w, t in zip(words, tags))
    extent = count_from = None
    for word, tag in zip(words, tags):
        if word == "your":
            frame = "robot"
        elif word == "my":
            frame = "user"
        if word in lx.KIND_WORDS and tag.startswith("NN"):
            kinds.append(lx.KIND_WORDS[word])
        elif word in lx.CONTAINER_WORDS and tag.startswith("NN"):
            d["container"] = lx.CONTAINER_WORDS[word]
        elif word in lx.GENERIC_NOUNS:
            d["generic"] = True
        if word in lx.COLOR_WORDS:
            colors.append(lx.COLOR_WORDS[word])
        if on_container and word in lx.EXTENT_WORDS and (word not in lx.TOWER_ONLY_EXTENT or d["container"] == "tower"
                                                         or any(lx.CONTAINER_WORDS.get(w) == "tower" for w in words)):
            extent = lx.EXTENT_WORDS[word]  # a size word on "tower" sizes the tower, not its blocks
            continue
        if word in lx.BUT_ONE_WORDS:
            count_from, d["ordinal"] = lx.BUT_ONE_WORDS[word], 2
        if word in lx.SIZE_WORDS:
            sizes.append(lx.SIZE_WORDS[word])
        if word in lx.SIZE_SUPERLATIVES:
            d["size_superlative"] = lx.SIZE_SUPERLATIVES[word]
        if word in lx.DIRECTION_WORDS and not (word == "left" and tag == "VB"):
            dirs.append((lx.DIRECTION_WORDS[word], frame))
        if lx.ordinal_of(word) is not None:
            d["ordinal"] = lx.ordinal_of(word)
        if lx.number_of(word) is not None and tag == "CD":
            d["number"] = lx.number_of(word)
        if tag == "NNS" or word in lx.PLURAL_NOUNS or word in ("all", "every", "each"):
            d["plural"] = True
        if word in lx.ME_WORDS:
            d["person"] = "user"
        elif word in lx.YOU_WORDS:
            d["person"] = "robot"
        if word in ("it", "them", "that", "this") and tag in ("PRP", "DT") and len(words) == 1:
            d["pronoun"] = True
    if d["number"] and d["number"] >= 2:
        d["plural"] = True
    orientation = [lx.ORIENTATION_WORDS[w] for w in words if w in lx.ORIENTATION_WORDS]
    if orientation and d["container"] in ("row", "column"):
        d["container"] = orientation[-1]  # "the vertical line": a column
    either_line = not orientation and any(w in lx.LINE_WORDS and t.startswith("NN") for w, t in zip(words, tags))
    return Description(tuple(kinds), tuple(colors), tuple(sizes), d["size_superlative"], tuple(dirs), d["ordinal"],
                       d["number"], d["container"], d["generic"], d["plural"], d["person"], d["pronoun"],
                       tuple(lx.stem(w) for w in words),
                       any(w in lx.CONJUNCTIONS and t == "CC" for w, t in zip(words, tags)), extent, count_from,
                       either_line, not on_container and any(w in lx.TOUCH_WORDS for w in words),
                       not on_container and any(w in lx.APART_WORDS for w in words))


__all__ = ["G", "parse_key", "Description", "describe_words"]
