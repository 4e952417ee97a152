"""Parse tree -> the phrases the factor graph grounds (one factor group per phrase, paper sec. 3.2).

A `Phrase` is a VP (the command), an NP (what is referred to) or a PP (a relation and
its landmark). An NP's head noun phrase and its adjectival modifiers ("closest to me")
merge into it, so "the block in the row closest to me" is one NP with the head words
"the block closest" and two PP children. Spans are token spans, end exclusive.

`repair_attachment` applies the one lexical decision a tag-level grammar cannot make:
a place verb ("put the block next to the cup") takes its last PP as the destination, any
other verb ("grab the block next to the cup") leaves it on the noun phrase.
A conjunction NP ("the red block and the blue block") keeps only "and" as its own word
and each conjunct as a child NP: it grounds to the pair as one abstract symbol.
`attach_regions` follows the corpus convention for the rest: a place PP right after a
container ("the block in the row on the left") modifies the container, and a container
named inside a direction ("from the top of the tower") belongs to the outer phrase.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from nltk import Tree

from grounders.lexicon import ACTION_WORDS, CONTAINER_WORDS, DIRECTION_WORDS, ORDINAL_WORDS, RELATION_WORDS

PHRASE_LABELS = ("VP", "NP", "PP")


@dataclass(frozen=True)
class Token:
    index: int
    word: str
    tag: str


@dataclass(frozen=True)
class Phrase:
    """One groundable phrase: its own words (not its children's) and its child phrases."""

    label: str
    tokens: tuple[Token, ...]
    children: tuple[Phrase, ...] = ()

    @property
    def words(self) -> tuple[str, ...]:
        return tuple(t.word for t in self.tokens)

    @property
    def tags(self) -> tuple[str, ...]:
        return tuple(t.tag for t in self.tokens)

    @property
    def span(self) -> tuple[int, int]:
        idx = [t.index for t in self.all_tokens()]
        return (min(idx), max(idx) + 1) if idx else (0, 0)

    def all_tokens(self) -> list[Token]:
        out = list(self.tokens)
        for child in self.children:
            out.extend(child.all_tokens())
        return sorted(out, key=lambda t: t.index)

    def text(self) -> str:
        """The words as said: multi-word tokens ("next_to") are split again for messages and trees."""
        return " ".join(t.word.replace("_", " ") for t in self.all_tokens())

    def walk(self):
        """Every phrase, children before parents (the bottom-up order of the search)."""
        for child in self.children:
            yield from child.walk()
        yield self

    def key(self) -> tuple[str, tuple[int, int]]:
        return (self.label, self.span)


def _index_leaves(tree: Tree, counter: list[int]) -> Tree | Token:
    if isinstance(tree[0], str):
        tok = Token(counter[0], tree[0], tree.label())
        counter[0] += 1
        return tok
    return Tree(tree.label(), [_index_leaves(c, counter) for c in tree])


def _base(label: str) -> str:
    return label.split("-")[0]


def _collect(node: Tree, label: str) -> tuple[list[Token], list[Phrase]]:
    """Own tokens and child phrases of a node, merging head NPs and ADJPs into an NP."""
    tokens: list[Token] = []
    children: list[Phrase] = []
    # "the red block and the blue block": each conjunct is a phrase of its own, none is the head.
    conjunction = label == "NP" and any(isinstance(c, Token) and c.tag == "CC" for c in node)
    for i, child in enumerate(node):
        if isinstance(child, Token):
            tokens.append(child)
            continue
        cl = _base(child.label())
        merge = (label == "NP" and (cl == "ADJP" or (cl == "NP" and i == 0 and not conjunction))) or (label == cl == "VP")
        if merge:
            t, c = _collect(child, label)
            tokens += t
            children += c
        elif cl in PHRASE_LABELS:
            children.append(_phrase(child))
        else:
            t, c = _collect(child, label)
            tokens += t
            children += c
    return tokens, children


def _phrase(node: Tree) -> Phrase:
    label = _base(node.label())
    tokens, children = _collect(node, label)
    return Phrase(label, tuple(tokens), tuple(children))


def from_tree(tree: Tree) -> Phrase | None:
    """The root phrase of a parse (its VP, or a bare NP), or None for an empty parse."""
    if not len(tree):
        return None
    indexed = _index_leaves(tree, [0])
    if isinstance(indexed, Token):
        return Phrase("NP", (indexed,))
    node = indexed
    while _base(node.label()) not in PHRASE_LABELS and len(node) >= 1 and not isinstance(node[0], Token):
        inner = [c for c in node if not isinstance(c, Token) and _base(c.label()) in PHRASE_LABELS]
        node = inner[0] if inner else node[0]
    if _base(node.label()) not in PHRASE_LABELS:
        return Phrase("NP", tuple(_flat_tokens(node)))
    return _phrase(node)


def _flat_tokens(node) -> list[Token]:
    if isinstance(node, Token):
        return [node]
    out: list[Token] = []
    for child in node:
        out += _flat_tokens(child)
    return out


def _is_container(phrase: Phrase) -> bool:
    return phrase.label == "NP" and any(w in CONTAINER_WORDS for w in phrase.words)


def _is_region(phrase: Phrase) -> bool:
    """A PP that places something on the table: 'on the left', 'in front of the robot'."""
    kids = [c for c in phrase.children if c.label == "NP"]
    if phrase.label != "PP" or len(kids) != 1 or kids[0].children or {"from", "to"} & set(phrase.words):
        return False
    words = set(kids[0].words)
    return bool(words & set(DIRECTION_WORDS)) or (bool(words & PERSON_WORDS) and bool(set(phrase.words) & SIDE_PREPS))


PERSON_WORDS = {"me", "you", "robot"}
SIDE_PREPS = {"in_front_of", "behind", "in_back_of", "near", "next_to", "close_to", "beside"}


def attach_regions(phrase: Phrase) -> Phrase:
    """A region PP right after a container PP modifies the container ("the block in the row
    on the left": the row is on the left), as the corpus annotates it."""
    kids = []
    for c in (attach_regions(c) for c in phrase.children):
        kids += _hoist(c) if phrase.label == "NP" else [c]
    out: list[Phrase] = []
    for kid in kids:
        prev = out[-1] if out else None
        inner = [c for c in prev.children if _is_container(c)] if prev is not None and prev.label == "PP" else []
        if phrase.label == "NP" and inner and (_is_region(kid) or _picks_member(phrase) and (
                _chain_link(kid) or _beside_structure(kid)) and not inner[0].children and _membership(prev)):
            cont = inner[0]
            new_cont = replace(cont, children=cont.children + (kid,))
            out[-1] = replace(prev, children=tuple(new_cont if c is cont else c for c in prev.children))
            continue
        out.append(kid)
    return _nearest_structure(replace(phrase, children=tuple(out)))


def _beside_structure(pp: Phrase) -> bool:
    """'right of the shortest tower', 'behind the long row': a side of another structure (a structure's place)."""
    inner = pp.children[0] if pp.label == "PP" and len(pp.children) == 1 else None
    relations = {RELATION_WORDS.get(w) for w in pp.words}
    return (inner is not None and _is_container(inner) and not inner.children and bool(relations & _SIDES)
            and not relations & {"in", "of", "from", "to", "between"})


_SIDES = {"left_of", "right_of", "front_of", "behind"}
_NEAREST = {"closest", "nearest", "farthest", "furthest"}


def _picks_member(np_: Phrase) -> bool:
    """'the second block in the row behind the mug', 'the middle one of the row left of the bowl': the
    head says which member (an ordinal or a superlative), so a relation right after the structure
    says which structure (attach_regions), as for a region."""
    return any(t.tag in ("OD", "ORD", "JJS") or t.word in ORDINAL_WORDS or t.word in ("middle", "last", "first")
               or t.word.endswith("most") or DIRECTION_WORDS.get(t.word) in ("top", "bottom") for t in np_.tokens)


def _nearest_structure(np_: Phrase) -> Phrase:
    """'the top block of the tower closest to you': the head already says which member ('top',
    'second'), so a superlative on a person after the structure picks the structure. Without such a
    word ("the block in the row closest to me") it stays the head's, as the corpus annotates it."""
    if np_.label != "NP":
        return np_
    sup = next((t for t in np_.tokens if t.word in _NEAREST), None)
    if sup is None or not any(t is not sup and (t.word in DIRECTION_WORDS or t.tag in ("JJS", "OD", "ORD"))
                              for t in np_.tokens):
        return np_
    kids = list(np_.children)
    for k in range(len(kids) - 1):
        member, person = kids[k], kids[k + 1]
        inner = member.children[0] if _membership(member) or (
            member.label == "PP" and len(member.children) == 1 and _is_container(member.children[0])
            and "from" in member.words) else None
        if inner is None or inner.span[1] != sup.index or person.span[0] != sup.index + 1:
            continue
        if person.label != "PP" or not {RELATION_WORDS.get(w) for w in person.words} & {"to", "from"} \
                or not any(set(c.words) & PERSON_WORDS for c in person.children):
            continue
        new_inner = replace(inner, tokens=inner.tokens + (sup,), children=inner.children + (person,))
        new_member = replace(member, children=(new_inner,))
        return replace(np_, tokens=tuple(t for t in np_.tokens if t is not sup),
                       children=tuple(kids[:k]) + (new_member,) + tuple(kids[k + 2:]))
    return np_


def _hoist(pp: Phrase) -> list[Phrase]:
    """'from the top of the tower': the container belongs to the noun phrase, not to 'the top'."""
    if pp.label != "PP" or len(pp.children) != 1 or not _is_direction(pp.children[0]):
        return [pp]
    inner = pp.children[0]
    moving = [c for c in inner.children if c.label == "PP" and any(_is_container(n) for n in c.children)]
    if not moving:
        return [pp]
    kept = replace(inner, children=tuple(c for c in inner.children if c not in moving))
    return [replace(pp, children=(kept,)), *moving]


def _is_direction(np_: Phrase) -> bool:
    return np_.label == "NP" and any(w in DIRECTION_WORDS for w in np_.words) and not any(
        w in CONTAINER_WORDS for w in np_.words)


def is_conjunction(phrase: Phrase | None) -> bool:
    """True for 'the red block and the blue block' (an NP whose own word is a conjunction)."""
    return phrase is not None and phrase.label == "NP" and any(t.tag == "CC" for t in phrase.tokens)


def verb_action(phrase: Phrase) -> str | None:
    for word in phrase.words:
        if word in ACTION_WORDS:
            return ACTION_WORDS[word]
    return None


_BARE_ONE = {"the", "one", "that", "this", "thing", "object"}


def repair_attachment(root: Phrase) -> tuple[Phrase, str | None]:
    """Move a destination PP between the VP and its object NP by the verb's class.

    Returns:
        The (maybe) repaired root and a note saying what moved, or None.
    """
    if root.label == "NP":
        return _nest_bare_one(root)
    if root.label != "VP":
        return root, None
    nps = [c for c in root.children if c.label == "NP"]
    pps = [c for c in root.children if c.label == "PP"]
    place = verb_action(root) == "place"
    if place and not pps and nps and nps[0].children and nps[0].children[-1].label == "PP":
        np_ = nps[0]
        moved = np_.children[-1]
        new_np = replace(np_, children=np_.children[:-1])
        kids = tuple(new_np if c is np_ else c for c in root.children) + (moved,)
        return replace(root, children=kids), f"attached '{moved.text()}' to the verb as the destination"
    if not place and pps and nps:
        np_ = nps[0]
        last = np_.children[-1] if np_.children else None
        if last is not None and len(pps) == 1 and _nests(last, pps[0]):
            # "take the cube left of the one behind the mug": the landmark takes the modifier after it
            head, nested = _nest(np_, last, pps[0])
            new_np, _ = _nest_bare_one(replace(head, children=np_.children[:-1] + (nested,)))
            kids = tuple(new_np if c is np_ else c for c in root.children if c.label != "PP")
            return replace(root, children=kids), f"attached '{pps[0].text()}' to '{last.children[0].text()}'"
        new_np, nested = _nest_bare_one(replace(np_, children=np_.children + tuple(pps)))
        kids = tuple(new_np if c is np_ else c for c in root.children if c.label != "PP")
        return replace(root, children=kids), nested or f"attached '{pps[0].text()}' to the noun phrase"
    if not place and nps:  # "pick up the cube [left of the block] [behind the mug]", parsed flat inside the NP
        new_np, note = _nest_bare_one(nps[0])
        if note:
            return replace(root, children=tuple(new_np if c is nps[0] else c for c in root.children)), note
    return root, None


# Relations that chain one object to another ("left of", "behind", "on", "next to"), not membership
# ("in the row", "of the row") nor a superlative's complement ("closest to me", "farthest from you").
_CHAINING = {"on", "next_to", "left_of", "right_of", "front_of", "behind"}


def _chain_link(pp: Phrase, chained: bool = False) -> bool:
    """A PP relating its head to one plain object: 'left of the block', 'behind the red mug' (or, when
    `chained`, to an object that is itself related on: 'left of the block behind the mug')."""
    if pp.label != "PP" or len(pp.children) != 1 or _is_region(pp):
        return False
    inner = pp.children[0]
    relations = {RELATION_WORDS.get(w) for w in pp.words}
    links = all(_chain_link(c, True) for c in inner.children) if chained else not inner.children
    return (bool(relations & _CHAINING) and not relations & {"in", "of", "from", "to", "between"}
            and inner.label == "NP" and links and not is_conjunction(inner)
            and not _is_container(inner) and not set(inner.words) & (set(DIRECTION_WORDS) | PERSON_WORDS))


def _membership(pp: Phrase) -> bool:
    """'in the near row', 'of the tall tower': a PP placing its head in a structure."""
    return (pp.label == "PP" and len(pp.children) == 1 and _is_container(pp.children[0])
            and bool({RELATION_WORDS.get(w) for w in pp.words} & {"in", "of"}))


def _nests(pp: Phrase, after: Phrase) -> bool:
    """Whether `after` modifies the landmark of `pp` rather than the head before it: always after a
    bare "the one" (it names nothing by itself), and in a chain of relations between objects ("the
    cube left of the block behind the mug": the block behind the mug), read as people chain them."""
    inner = pp.children[0] if pp.label == "PP" and len(pp.children) == 1 else None
    if inner is None or inner.children or after.label != "PP":
        return False
    return set(inner.words) <= _BARE_ONE or (_chain_link(pp) and _chain_link(after, chained=True))


def _nest(np_: Phrase, pp: Phrase, after: Phrase, *more: Phrase) -> tuple[Phrase, Phrase]:
    """(the head NP without a superlative that belonged to `after`, `pp` with `after` (and `more`) under its
    landmark): 'the one right of the one closest to me' -> 'closest' is the inner one's."""
    inner = pp.children[0]
    moved = tuple(t for t in np_.tokens if t.tag == "JJS" and t.index == after.span[0] - 1 > inner.span[0])
    new_inner = replace(inner, tokens=tuple(sorted(inner.tokens + moved, key=lambda t: t.index)),
                        children=inner.children + (after, *more))
    return replace(np_, tokens=tuple(t for t in np_.tokens if t not in moved)), replace(pp, children=(new_inner,))


def _position(pp: Phrase) -> bool:
    """'at the left end', 'in the middle': a PP naming a place inside some structure, said before it."""
    return pp.label == "PP" and len(pp.children) == 1 and _is_direction(pp.children[0]) and not pp.children[0].children


def _of_structure(pp: Phrase) -> bool:
    return _membership(pp) and not pp.children[0].children and "of" in {RELATION_WORDS.get(w) for w in pp.words}


def _object_relation(pp: Phrase) -> bool:
    """'in front of the red one (at the left end)': a chaining relation whose landmark is an object,
    whatever is said about that object after it."""
    if pp.label != "PP" or len(pp.children) != 1 or _is_region(pp):
        return False
    inner, relations = pp.children[0], {RELATION_WORDS.get(w) for w in pp.words}
    return (bool(relations & _CHAINING) and not relations & {"in", "of", "from", "to", "between"} and inner.label == "NP"
            and not is_conjunction(inner) and not _is_container(inner)
            and not set(inner.words) & (set(DIRECTION_WORDS) | PERSON_WORDS))


def _hoist_chain(kids: list[Phrase]) -> list[Phrase]:
    """'the block [in the middle row [in front of the red one at its left end] [of the back row]]': a
    relation to an object said after a membership, with more said after it, is the head's, not the
    structure's (the structure is the head's place; the object and what follows describe the landmark)."""
    out: list[Phrase] = []
    for kid in kids:
        cont = kid.children[0] if _membership(kid) else None
        links = [j for j, c in enumerate(cont.children) if _object_relation(c)] if cont is not None else []
        if not links or (len(cont.children) == links[0] + 1 and not cont.children[links[0]].children[0].children):
            out.append(kid)
            continue
        j = links[0]
        kept = replace(cont, children=cont.children[:j])
        out += [replace(kid, children=(kept,)), *cont.children[j:]]
    return out


def _nest_bare_one(np_: Phrase) -> tuple[Phrase, str | None]:
    """A flat NP 'the cube [left of the one] [behind the mug]': the modifier after the landmark is the
    landmark's ("the one behind the mug"), not the cube's (`_nests`)."""
    kids = _hoist_chain(list(np_.children))
    for k in range(len(kids) - 1):
        pp, after = kids[k], kids[k + 1]
        # "the block in the near row in front of the white block in the far row": the head is in one row
        # already, so the second membership is the landmark's
        second = _membership(after) and any(_membership(c) for c in kids[:k]) and _chain_link(pp)
        # "in front of the one [in the middle] [of the column]", "left of the red one [at the left end] [of
        # the back row]": a place said with its structure after a landmark is the landmark's, both parts
        placed = (k + 2 < len(kids) and _position(after) and _of_structure(kids[k + 2])
                  and (_chain_link(pp) or _nests(pp, after)))
        inner = pp.children[0] if pp.label == "PP" and len(pp.children) == 1 else None
        if (inner is not None and inner.children and _position(inner.children[-1]) and _of_structure(after)
                and _object_relation(pp)):  # "in front of [the red one at the left end] [of the back row]"
            new_inner = replace(inner, children=inner.children + (after,))
            rest, _ = _nest_bare_one(replace(np_, children=tuple(kids[:k]) + (replace(pp, children=(new_inner,)),)
                                             + tuple(kids[k + 2:])))
            return rest, f"attached '{after.text()}' to '{inner.text()}'"
        if placed:
            head, nested = _nest(np_, pp, after, kids[k + 2])
            rest, _ = _nest_bare_one(replace(head, children=tuple(kids[:k]) + (nested,) + tuple(kids[k + 3:])))
            return rest, f"attached '{after.text()} {kids[k + 2].text()}' to '{pp.children[0].text()}'"
        if _nests(pp, after) or second:
            head, nested = _nest(np_, pp, after)
            rest, _ = _nest_bare_one(replace(head, children=tuple(kids[:k]) + (nested,) + tuple(kids[k + 2:])))
            return rest, f"attached '{after.text()}' to '{pp.children[0].text()}'"
    if kids != list(np_.children):
        return replace(np_, children=tuple(kids)), "attached the relation after the structure to the head"
    return np_, None


__all__ = ["Token", "Phrase", "PHRASE_LABELS", "from_tree", "repair_attachment", "verb_action", "is_conjunction"]
