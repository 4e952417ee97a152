"""Negation in a description: split "the cube that is not blue", "not the red one", "any block but
the green ones", "the block that is neither red nor blue", "a mug but not one of the red ones",
"any block except the two nearest me" into what is meant and what is excluded.

`split(text)` returns a `Negated`: the instruction without the negated part, each excluded part
as an `Exclusion` (several: "not blue, not red and not yellow", "neither red nor green"), and
whether "any" said that any survivor will do. An exclusion is one of
    attributes   only colours, sizes and kinds ("blue", "a bottle", "the red ones"): every
                 candidate with one of them is out
    ends         "at either end", "the ones on the ends": the two extreme candidates of their line;
                 one end ("the right end"), or the places next to an end ("next to an end",
                 "not at an end and not next to one")
    predicate    "under anything", "on top of another", "touching another", "next to one": a fact
                 of the scene ("that has nothing on top of it" is "not under anything")
    member       "in a tower", "part of any row or stack", "from either row": a member of any row,
                 column, group or tower the scene forms
    labels       "the 7 and the 12", "the ones with an A or a B": objects named by their labels
                 (grounders/labels.py has already marked them as label tokens; a letter it left as a
                 word, "not A or I", is matched to the scene's labels)
    related      a set named by its place ("the ones near the mug", "the green blocks behind the bowl"):
                 the landmark grounded by ADCG, every candidate standing so (world/space.py) is out
    phrase       anything else ("next to the duck", "the two on the left"): grounded by ADCG
                 among the candidates, its referents are out
The grounder (grounders/adcg/grounder.py) works out the candidates, the objects each exclusion
removes, and grounds the positive part with those objects out of its noun phrase's comparison
set (SearchConfig.exclude), so "the top yellow block that isn't on the tall tower" is the top
one of the rest. The factor graph needs no negation factor: "not X" composes groundings it makes.
What is meant, said again after the excluded part, is not excluded: its colour joins the noun ("not the
big one, the red one"), and a place or a clause said with it joins what is meant ("not the 7, the other
block down at the front"; "the tower, not the blue ones, the orange one higher up" is that one in the tower).
Input is normalized text (grounders/normalize.py: "isn't" is already "is not").
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from grounders import lexicon as lx
from grounders.labels import TOKEN as _LABEL

_EXCEPT_WORDS = (*lx.EXCEPT_PHRASES, "rather than", "neither")
_MARK = re.compile(
    r"(?:^|\s)(?P<mark>(?:(?:that|which|who)\s+)?(?:is|are|s)\s+(?:not|neither)|"
    + "|".join(p.replace(" ", r"\s+") for p in sorted(_EXCEPT_WORDS, key=len, reverse=True)) + r")(?=\s|$)")
_ATTRIBUTES = set(lx.COLOR_WORDS) | set(lx.SIZE_WORDS) | set(lx.SIZE_SUPERLATIVES)
_ARTICLES = {"a", "an", "the", "any", "either", "both", "all", "those", "these", "that", "this", "of", "ones", "one",
             "thing", "things", "object", "objects", "anything", "something"}
# Leading words that only say "which of them": "one of the red ones", "either of the ones in the grid".
_OF_THE = re.compile(r"^(?:(?:any|either|one|both|all|none|each|some)\s+of\s+)?(?:the\s+|those\s+|them\s+)?")
# Separators between several excluded parts ("not blue, not red n not yellow", "red or green").
# "isn't an O and isn't at an end": the second denial said with its verb again
_PARTS = re.compile(r"\s+(?:(?:and|or|but|n|nor)\s+)?(?:(?:that|which|it)\s+)?(?:(?:is|are|s)\s+)?(?:also\s+)?(?:not|neither|nor)\s+|"
                    r"\s+(?:and|or|n)\s+(?:also\s+)?(?:except(?:\s+for)?|excluding|besides|apart\s+from|other\s+than|but)\s+|"
                    # "except the ends and the ones next to them": a second set named by its own "the ones"
                    r"\s+(?:and|or|n)\s+(?=(?:the\s+|any\s+)?ones?\s+(?:next|beside|by|at|on|in|near|touching)\b)|\s+(?:or|nor)\s+|\s+(?:and|n)\s+(?=(?:the|a|an)?\s*"
                    r"(?:" + lx.alternation(_ATTRIBUTES | set(lx.KIND_WORDS)) + r")\b)")
# A place's destination after the negated words ends their scope: "put the block that is not blue on the mug".
_DESTINATION = re.compile(r"\s+(?=(?:on|onto|into|in|next|beside|near|by|to|left|right|behind|in front)\b)")
_ENDS = re.compile(r"\b(?:ends?|extremes?|edges?)\b")
# Facts about an object and any other ("under anything", "touching another"): predicate name by words.
_OTHER = r"(?:any\s+of\s+the\s+others|any\s+of\s+them|anything|something|another(?:\s+(?:one|block|object))?|any\s+others?|others|the\s+others|any\s+other\s+\w+|" \
         r"a\s+\w+|any\s+\w+|other\s+\w+)"
PREDICATES = (
    ("covered", re.compile(rf"^(?:(?:right\s+|directly\s+)?(?:under|underneath|beneath|below)\s+{_OTHER}|covered|"
                           r"(?:with|having)\s+(?:anything|something|a\s+\w+|another\s+\w+)\s+on\s+(?:it|top))")),
    ("resting", re.compile(rf"^(?:on|on_top_of|on\s+top\s+of|atop|sitting\s+on|stacked\s+on)\s+{_OTHER}")),
    ("touching", re.compile(rf"^(?:touching|against|in\s+contact\s+with)\s+{_OTHER}|"
                            r"^(?:(?:one|either|any|both)\s+of\s+)?(?:the\s+|those\s+)?(?:two\s+|2\s+)?"
                            r"touching(?:\s+(?:pair|two|2|ones?|blocks?|cubes?|objects?|things?))?$|"
                            # "either of the two that sit side by side", "the ones side by side"
                            r"^(?:(?:one|either|any|both)\s+of\s+)?(?:the\s+|those\s+|a\s+)?(?:two\s+|2\s+|pair\s+)?(?:ones?\s+)?"
                            r"(?:(?:that|which)\s+)?(?:(?:is|are|sit|sits|stand|stands|lie|lies|sitting|standing|lying|placed|set|sat|put)\s+)?"
                            r"side\s+by\s+side(?:\s+(?:ones?|blocks?|cubes?|pair|two))?"
                            r"(?:\s+with\s+(?:another|any|each\s+other|the\s+other|one)(?:\s+[a-z]+)?)?$")),
    # "not labelled", "the one that isn't numbered", "except the ones with a number"
    ("labelled", re.compile(r"^(?:labell?ed|numbered|lettered|marked|branded|(?:with|having)\s+(?:a\s+|any\s+|the\s+)?"
                            r"(?:labels?|numbers?|letters?|logos?|stickers?|writing|print|markings?))\b")),
    ("beside", re.compile(r"^(?:next_to|next\s+to|beside|by|near)\s+(?:another|anything|something|any\s+others?|others|"
                          r"the\s+others|any\s+other\s+\w+|other\s+\w+)")),
)
# "not in a tower", "isn't part of any row", "not one from either row", "not in the towers": membership in
# any structure of the type, said with only these words around the container nouns (a named one, "the
# near row", "the tall tower", is a phrase ADCG grounds)
_MEMBER_WORDS = frozenset("part of in inside from on within belonging to one ones any either each a an the some those "
                          "these or and nor at all block blocks".split())
# "a black block that has nothing on top of it": not under anything
_NOTHING_ON = re.compile(r"\b(?:(?:that|which)\s+)?(?:has|have|with)\s+(?:nothing|no\s+\w+|none)\s+(?:sitting\s+|stacked\s+|"
                         r"resting\s+|standing\s+)?(?:on_top_of|on\s+top\s+of|on|above)(?:\s+(?:of\s+)?(?:it|them|top))?\b")
_NAMED_STRUCTURE = re.compile(r"^(?:(?:part|one|any)\s+of\s+|inside\s+|within\s+|in\s+|from\s+|of\s+|on\s+)"
                              r"(?P<np>(?:the|that|this)\s+(?:[a-z]+\s+){0,3}(?:"
                              + lx.alternation(lx.CONTAINER_WORDS) + r"))$")
_CONTAINER_PP = re.compile(r"\s+(?P<pp>(?:in|of|from|on)\s+(?:the|that|this)\s+(?:[a-z]+\s+){0,2}(?:"
                           + lx.alternation(lx.CONTAINER_WORDS) + r")"
                           # "in the column on my left", "of the row nearest me": the structure with its place
                           r"(?:\s+(?:on|at|to)\s+(?:my|your|the)\s+[a-z]+|\s+(?:nearest|closest)\s+(?:to\s+)?me)?)$")
# "and isn't on the end either", "not touching one too": said of the exclusion, not a part of it
_TRAILING = re.compile(r"\s+(?:either|too|as\s+well|also)\s*$")


_EITHER_OF_N = re.compile(r"^(?:(?:either|both|any|one|none|each)\s+of\s+)?(?:the|those|these)\s+"
                          r"(?P<n>two|three|four|2|3|4)\s+(?P<rest>.+)$")


# "not the ones near the mug", "except the green blocks behind the bowl": a set named by its place, so every
# candidate that stands so is out (grounded as one noun phrase, a plural's referents are the whole set)
_RELATIONS = {"near": "next to", "next to": "next to", "beside": "next to", "by": "next to", "close to": "next to",
              "left of": "left of", "to the left of": "left of", "right of": "right of", "to the right of": "right of",
              "behind": "behind", "in front of": "in front of", "on": "on", "on top of": "on", "under": "under"}
_RELATED = re.compile(
    r"^(?:(?:the|any|those|these|all\s+the|all)\s+)?(?P<attrs>(?:(?:" + lx.alternation(_ATTRIBUTES)
    + r")\s+)*)(?:ones|" + lx.alternation(lx.PLURAL_NOUNS) + r")\s+(?:(?:that|which)\s+(?:are|is|s)\s+)?"
    r"(?:(?:standing|sitting|lying)\s+)?(?:(?:right|just|directly)\s+)?(?P<rel>" + "|".join(
        sorted((k.replace(" ", r"[\s_]+") for k in _RELATIONS), key=len, reverse=True))
    + r")\s+(?P<lm>(?:the|that|this)\s+.+)$")


@dataclass(frozen=True)
class Exclusion:
    """One excluded part: its `kind` (attributes / ends / predicate / phrase) and what it names."""

    kind: str
    words: str  # the part as said ("red", "next to the duck", "at either end")
    colors: tuple[str, ...] = ()
    sizes: tuple[str, ...] = ()
    kinds: tuple[str, ...] = ()
    phrase: str = ""  # for a phrase: the noun phrase ADCG grounds ("the mug next to the duck")
    predicate: str = ""  # for a predicate: covered / resting / touching / beside / labelled
    containers: tuple[str, ...] = ()  # for a membership: the container types ("row", "tower") it is part of
    ids: tuple[int, ...] = ()  # for labels: the objects the labels name
    names: tuple[str, ...] = ()  # for labels: letters said as names ("not A or I"), matched to the scene's labels
    side: str = ""  # for ends: the one end said ("the right end": right / left / near / far), else both
    depth: tuple[int, ...] = (1,)  # for ends: which places counted in from the end (2: "next to an end")
    whole: bool = False  # for a phrase: it names one structure ("in the near row"); all its members are out


@dataclass(frozen=True)
class Negated:
    positive: str  # the instruction with the negation taken out ("pick up the cube")
    excluded: str  # what is not meant, as said ("the blue cube"; several joined by " or ")
    any_: bool = False  # "any block but ...": any survivor will do, no need to ask
    parts: tuple[Exclusion, ...] = ()


def _head_noun(words: list[str]) -> str:
    """The last kind said ("not the big mug and not the little one": mug), else the last generic noun."""
    nouns = [w for w in words if w in lx.KIND_WORDS] or [w for w in words if w in lx.GENERIC_NOUNS]
    return nouns[-1] if nouns else "one"


def _has_noun(words: list[str]) -> bool:
    return any(w in lx.KIND_WORDS or w in lx.GENERIC_NOUNS or w in lx.CONTAINER_WORDS for w in words)


def _cut_destination(neg: str, place: bool) -> tuple[str, str]:
    if not place:
        return neg, ""
    parts = _DESTINATION.split(neg, maxsplit=1)
    return (parts[0], " " + parts[1]) if len(parts) == 2 and parts[0] else (neg, "")


# "the nearest but one", "last but one": an ordinal, not an exception (lexicon.BUT_ONE_WORDS).
_BUT_ONE_HEADS = "|".join(sorted({w.split("_")[0] for w in lx.BUT_ONE_WORDS} | {"last"}))
_BUT_ONE = re.compile(rf"\b(?:{_BUT_ONE_HEADS})[\s-]+but[\s-]+one\b")
_TRIGGERS = {"not", "but", "except", "excluding", "other", "apart", "aside", "leaving", "besides", "neither", "nor", "rather"}


# Words that may stand around labels in an exclusion of names only ("the ones with an A or a B on them").
_NAMING = _ARTICLES | _ATTRIBUTES | set(lx.KIND_WORDS) | set(lx.GENERIC_NOUNS) | {
    "and", "or", "n", "with", "on", "them", "it", "marked", "labelled", "labeled", "printed", "written", "letter",
    "letters", "number", "numbers", "digit", "logo"}


def _letter(words: list[str], k: int) -> bool:
    """Whether words[k] is a letter said as a name ("A or Z", "not I"): "a" only where no noun phrase follows it."""
    w = words[k]
    if len(w) != 1 or not w.isalpha() or w == "n":
        return False
    after = words[k + 1] if k + 1 < len(words) else None
    return w != "a" or after is None or after in ("or", "and", "nor", "n")  # "not a T": an article


def _labels(words: list[str]) -> tuple[tuple[int, ...], tuple[str, ...]]:
    """The ids of the label tokens, and the letters said as names, among `words` when the words only
    name labelled objects ("the 7 and the 12", "A, I or the K"), else ((), ())."""
    ids = tuple(int(m[1]) for w in words if (m := _LABEL.match(w)))
    letters = tuple(dict.fromkeys(w for k, w in enumerate(words) if _letter(words, k)))
    named = all(_LABEL.match(w) or w in _NAMING or _letter(words, k) for k, w in enumerate(words))
    return (ids, letters) if named and (ids or letters) else ((), ())


_SIDE = r"(?:(?P<side>left|right|near|far|front|back|top|bottom|my)(?:[\s-]+hand)?(?:\s+side)?\s+)"
# "the one next to the right end", "next to an end", "the ones beside the ends", "one in from the end": the
# second place counted in from that end (or from either)
_NEXT_TO_END = re.compile(r"^(?:(?:the|an?|any)\s+)?(?:(?:ones?|blocks?|cubes?)\s+)?(?:(?:that|which)\s+(?:is|are|s)\s+)?"
                          r"(?:(?:right|just|directly|immediately)\s+)?(?:next\s+to|beside|by|adjacent\s+to|one\s+in\s+from|in\s+from)"
                          rf"\s+(?:(?:the|an?|either|each|both|one)\s+)?(?:very\s+)?{_SIDE}?(?:end|ends)(?:\s+(?:ones?|blocks?|cubes?))?$")
# "next to one", "beside it", said right after an end ("not at an end and not next to one"): next to an end
_NEXT_TO_IT = re.compile(r"^(?:the\s+ones?\s+|one\s+)?(?:(?:right|just|directly)\s+)?(?:next\s+to|beside|by|adjacent\s+to)\s+"
                         r"(?:one|it|them|those|that|either|one\s+of\s+(?:them|those))$")
_SIDE_END = re.compile(rf"\b{_SIDE}(?:end|ends)\b")
_END_SIDES = {"my": "near", "front": "near", "back": "far", "bottom": "near", "top": "far"}


def _end_side(part: str) -> str:
    """'the right end' -> 'right', 'my end' -> 'near'; '' when no one end is said."""
    m = _SIDE_END.search(part)
    return _END_SIDES.get(m["side"], m["side"]) if m else ""


def exclusion(part: str, head: str) -> Exclusion | None:
    """One excluded part as an `Exclusion`, read against the positive's head noun `head`."""
    part = part.strip()
    words = _OF_THE.sub("", part).split()
    if not words:
        return None
    ids, letters = _labels(part.split())
    if ids or letters:  # "the 7 and the 12", "not A or Z", "isn't an O": objects named by their labels
        return Exclusion("labels", part, ids=ids, names=letters)
    if (m := _NEXT_TO_END.match(part)) is not None:
        return Exclusion("ends", part, side=_END_SIDES.get(m["side"] or "", m["side"] or ""), depth=(2,))
    for name, pattern in PREDICATES:
        m = pattern.match(part)
        if m:
            return Exclusion("predicate", m[0], predicate=name)
    said = part.split()
    if any(w in lx.CONTAINER_WORDS for w in said) and all(w in lx.CONTAINER_WORDS or w in _MEMBER_WORDS for w in said):
        # "in a tower", "part of any row", "from either row", "in a row, a column or a tower": a member of
        # any structure of those types
        types = tuple(dict.fromkeys(lx.CONTAINER_WORDS[w] for w in said if w in lx.CONTAINER_WORDS))
        return Exclusion("member", part, containers=types)
    if _ENDS.search(part) and not any(w in lx.CONTAINER_WORDS for w in words) and not any(
            w in lx.KIND_WORDS for k, w in enumerate(words) if not (k and _ENDS.fullmatch(words[k - 1]))):
        return Exclusion("ends", part, side=_end_side(part))  # "at either end", "an end block" (not "the mug at the end")
    pp = _CONTAINER_PP.search(" " + part)
    if pp and pp.start() > 0 and _ENDS.search(part[:pp.start()]) and not any(
            w in lx.KIND_WORDS or w in lx.CONTAINER_WORDS for w in _OF_THE.sub("", part[:pp.start()]).split()):
        return Exclusion("ends", part[:pp.start()].strip(), side=_end_side(part[:pp.start()]))  # "at either end in the column": its ends (split keeps the column)
    if all(w in _ATTRIBUTES or w in lx.KIND_WORDS or w in _ARTICLES for w in words):
        colors = tuple(lx.COLOR_WORDS[w] for w in words if w in lx.COLOR_WORDS)
        sizes = tuple(lx.SIZE_WORDS.get(w) or lx.SIZE_SUPERLATIVES[w] for w in words if w in lx.SIZE_WORDS
                      or w in lx.SIZE_SUPERLATIVES)
        kinds = tuple(lx.KIND_WORDS[w] for w in words if w in lx.KIND_WORDS)
        if colors or sizes or kinds:
            return Exclusion("attributes", part, colors, sizes, kinds)
    related = _RELATED.match(_OF_THE.sub("", part))
    if related:  # "the ones near the mug", "the green blocks behind the bowl": each candidate so placed
        colors = tuple(lx.COLOR_WORDS[w] for w in related["attrs"].split() if w in lx.COLOR_WORDS)
        return Exclusion("related", part, colors=colors, phrase=related["lm"],
                         predicate=_RELATIONS[" ".join(related["rel"].replace("_", " ").split())])
    named = _NAMED_STRUCTURE.match(part)
    if named:  # "in the near row", "from the tall tower": a member of that one structure
        return Exclusion("phrase", part, phrase=named["np"], whole=True)
    several = _EITHER_OF_N.match(part)
    if several:  # "either of the two on my left", "any of the three nearest me": those two (three), all out
        noun = next((w for w in several["rest"].split() if w in lx.PLURAL_NOUNS), None)
        plural = "" if noun else f" {head}s" if f"{head}s" in lx.PLURAL_NOUNS else " ones"
        return Exclusion("phrase", part, phrase=f"the {several['n']}{plural} {several['rest']}".strip())
    first = part.split()[0]
    if first in ("the", "a", "an", "that", "this", "those", "these") or _has_noun(part.split()[:1]):
        phrase = part if _has_noun(part.split()) else f"{part} {head}" if first in ("the", "that") and len(
            part.split()) == 1 else part
    else:  # "next to the duck", "in the back row": the head noun with that modifier
        phrase = f"the {head} {part}"
    return Exclusion("phrase", part, phrase=phrase)


_NOUN_WORDS = lx.alternation(set(lx.KIND_WORDS) | set(lx.GENERIC_NOUNS))
_ATTRIBUTE_WORDS = lx.alternation(_ATTRIBUTES)
# "the leftmost non-red block", "a non blue or green cube": the attributes negated before the noun
_NON_ATTRIBUTE = re.compile(rf"\bnon[\s-]?((?:{_ATTRIBUTE_WORDS})(?:(?:\s+or\s+|\s+|-)(?:{_ATTRIBUTE_WORDS}))*)"
                            rf"\s+((?:(?:{_ATTRIBUTE_WORDS})\s+)*(?:{_NOUN_WORDS}))\b")
# "the red non-block thing", "a non-mug": a kind negated, the rest is "one"
_NON_KIND = re.compile(rf"\bnon[\s-]?({'|'.join(sorted(lx.KIND_WORDS, key=len, reverse=True))})"
                       rf"(?:\s+(?:{_NOUN_WORDS}))?\b")


def _non(text: str) -> str:
    """'the leftmost non-red block' -> 'the leftmost block that is not red'; 'the red non-block thing'
    -> 'the red one that is not a block'."""
    m = _NON_ATTRIBUTE.search(text)
    if m is not None:
        clause = f" that is not {m[1].replace('-', ' ')}"
        place = lx.ACTION_WORDS.get(text.split()[0]) == "place"
        # the clause closes the noun phrase: the whole description, or a place's object before its destination
        text = text[:m.start()] + m[2] + (clause + text[m.end():] if place else text[m.end():] + clause)
    return _NON_KIND.sub(lambda m: f"one that is not a {m[1]}", text)


def split(text: str) -> Negated | None:
    """The instruction's negation as a `Negated`, or None when nothing is negated."""
    text = _non(text)
    text = _BUT_ONE.sub(lambda m: m[0].replace(" ", "_").replace("-", "_"), text)
    plain = _PLAIN.search(text) is not None  # before "with nothing on it": "with no number on it" is no label
    if plain:
        text = " ".join(_PLAIN.sub(" ", text).split())
    text = _NOTHING_ON.sub(" that is not under anything", text)
    alone = ((_ALONE.search(text) is not None or _loner(text))
             and not re.search(r"\bleave\b", text) and not _of_named(text))
    if alone:
        text = " ".join(_LONER.sub(lambda m: " " if _loner(text, m) else m[0], _ALONE.sub(" ", text)).split())
    if not _TRIGGERS & set(text.split()):
        own = ((_ALONE_PART,) if alone else ()) + ((_LABELLED_PART,) if plain else ())
        said = " or ".join(("the ones in a row, column, group or tower",) * alone + ("the labelled ones",) * plain)
        return Negated(text, said, False, own) if own else None
    place = bool(text.split()) and lx.ACTION_WORDS.get(text.split()[0]) == "place"
    m = _MARK.search(text)
    if m is None:
        return None
    pre, neg = text[:m.start()].strip(), text[m.end():].strip()
    neg, rest = _cut_destination(neg, place)
    pre_words = [w for w in pre.split() if w != "other"]  # "the other mug, not the red one"
    if len(pre_words) > 2 and pre_words[0] in ("of", "from") and pre_words[1] in ("the", "those", "these") \
            and not any(w in lx.ACTION_WORDS for w in pre_words) and (pre_words[-1] in _ATTRIBUTES
                                                                    or pre_words[-1] in lx.PLURAL_NOUNS):
        # "of the front row greens, not the pair side by side": any of that set but the excluded
        pre_words = ["a"] + pre_words[2:] + (["one"] if pre_words[-1] in _ATTRIBUTES else [])
    if not neg:
        return None
    if pre_words and pre_words[-1] == "do" and all(w in ("please", "just", "so", "and", "but", "do") for w in pre_words):
        pre_words = []  # "don't take the red mug, take the other one": the verb denied, not a word of the description
    commanded = _COMMAND_AFTER.search(neg)
    commanded = commanded is not None and commanded.start() > 0 and not _has_noun(pre_words)
    head = _head_noun(pre_words)
    cut = next((k for k, w in enumerate(pre_words) if k and w in lx.RELATION_WORDS), len(pre_words))
    if not _has_noun(pre_words[:cut]) and any(w in _ATTRIBUTES or w in lx.DIRECTION_WORDS for w in pre_words[:cut]):
        # "orange that is not at an end", "red in back row that's not ...": the head noun is 'one'
        pre_words = pre_words[:cut] + ["one"] + pre_words[cut:]
    elif not _has_noun(pre_words) and not commanded:
        # "not the red one", "pick up not the red one": what is meant is the excluded phrase's noun
        excluded_words = (_OTHER_ONE.sub("", _restated(neg)).strip() or neg).split()  # "not the red mug, the other one"
        again = [w for w in _head_of(neg[len(_restated(neg)):].split()) if w in lx.KIND_WORDS]  # "not the red one, the green mug"
        noun = again[-1] if again else _head_noun(excluded_words)
        pre_words = [w for w in pre_words if w not in ("the", "a")] + ["the", noun]
        head = noun
    command = _COMMAND_AFTER.search(neg)
    if command and command.start() > 0 and not any(w in lx.KIND_WORDS or w in lx.GENERIC_NOUNS for w in pre_words):
        # "from the long row, not any of the white ones, take the one on the right": the command after it is what is meant
        said = command[1].split()
        if not _has_noun(said):  # "grab the rightmost": the one that is rightmost
            said.insert(next((k + 1 for k, w in enumerate(said) if w.endswith(("most", "est")) or w in lx.ORDINAL_WORDS),
                             len(said)), "one")
        neg, pre_words = neg[:command.start()], [w for w in said if w != "other"] + pre_words
        verb = _COMMAND_AFTER.match(" " + neg)
        if verb is not None and lx.ACTION_WORDS.get(neg.split()[0]):  # "don't take the red mug, take ...": the mug
            neg = " ".join(neg.split()[2 if neg.startswith("pick up ") else 1:])
        head = _head_noun(pre_words)
        inner = split(" ".join(pre_words)) if _MARK.search(" ".join(pre_words)) else None
        if inner is not None:  # "don't take the red mug, take the other one that isn't green": both denials
            first = split(f"the {head} that is not {neg.strip()}")
            if first is not None:
                return Negated(inner.positive + rest, " or ".join(x for x in (first.excluded, inner.excluded) if x),
                               inner.any_, first.parts + inner.parts)
    neg = _ASIDE.split(neg, maxsplit=1)[0].strip() or neg
    kept = _restated(neg)
    restated = neg[len(kept):].split() if kept != neg else []
    neg = _OTHER_ONE.sub("", kept).strip() or neg
    said_again = [w for w in restated if w in _ATTRIBUTES] if "other" not in restated else []
    at = next((k for k in range(len(pre_words) - 1, -1, -1) if pre_words[k] in lx.KIND_WORDS
               or pre_words[k] in lx.GENERIC_NOUNS), None)
    joined = _restatement_joined(pre_words, restated, at)
    if joined is not pre_words:
        pre_words, said_again = joined, []
    if said_again and at is not None and not any(w in _ATTRIBUTES for w in pre_words):
        # "a block in the back row, not an end block, the red one": what is meant, said again with its colour
        pre_words = pre_words[:at] + said_again + pre_words[at:]
    elif said_again and at is None and restated[0] in ("the", "a", "an"):
        pre_words = restated + pre_words  # "in the back row, not an end block, the red one"
    also = ""
    m_also = _ALSO.search(neg)
    if m_also and m_also.start() > 0:  # "not in a tower and is on my right": the rest is what is meant too
        neg, also = neg[:m_also.start()], " " + m_also[1]
        said_of = also.split()
        n_attr = next((k for k, w in enumerate(said_of) if w not in _ATTRIBUTES), len(said_of))
        at = next((k for k in range(len(pre_words) - 1, -1, -1) if pre_words[k] in lx.KIND_WORDS
                   or pre_words[k] in lx.GENERIC_NOUNS), None)
        if at is not None and n_attr and (n_attr == len(said_of) or said_of[n_attr] in lx.RELATION_WORDS
                                          or said_of[n_attr] in ("in", "on", "at", "from", "of")):
            # "... and is green (in the back row)": a green one
            pre_words = pre_words[:at] + said_of[:n_attr] + pre_words[at:]
            also = "".join(f" {w}" for w in said_of[n_attr:])
    pre_words = pre_words[:-1] if pre_words and pre_words[-1] in _HEDGES else pre_words
    parts = [_TRAILING.sub("", p) for p in _PARTS.split(neg) if p.strip()]
    found, tail = [], ""
    for p in parts:
        e = exclusion(p, head)
        if found and found[-1].kind == "ends" and _NEXT_TO_IT.match(p.strip()):
            e = Exclusion("ends", p.strip(), side=found[-1].side, depth=(2,))  # "not at an end and not next to one"
        if e is None:
            continue
        found.append(e)
        left = p.strip()[len(e.words):].strip() if e.kind in ("predicate",) else ""
        pp = _CONTAINER_PP.search(" " + p.strip()) if e.kind not in ("member", "related") else None
        if left:  # "touching any of the others in the bottom row": the rest is the positive's
            tail = " " + left
        elif pp and not _CONTAINER_PP.search(" " + " ".join(pre_words)) and pp.start() > 0 \
                and not _only_which(p.strip()[:-len(pp["pp"])]):
            tail = " " + pp["pp"]  # "not the one nearest me in the small cluster": the cluster is the positive's too
            bare = exclusion(p.strip()[:-len(pp["pp"])], head)
            if bare is not None and bare.kind == "attributes":  # "neither red nor blue in the middle row"
                found[-1] = bare
    if alone:
        found.append(_ALONE_PART)
    if plain:
        found.append(_LABELLED_PART)
    if not found:
        return None
    positive = " ".join(pre_words) + tail + also + rest
    said = " or ".join(_said(e, head) for e in found)
    return Negated(positive, said, _any(pre_words), found)


def _only_which(words: str) -> bool:
    """'the ones', 'either of the ones', 'any of those': words that say only "which of them", so a
    container after them ("except the ones in the grid") is the whole exclusion, not the positive's."""
    return not [w for w in _OF_THE.sub("", words.strip()).split() if w not in _ARTICLES]


# "not the leftmost green, the other one", "not the one nearest me; the other blue one": what is meant,
# said again after the excluded part (the survivors are "the other"), so it is not excluded
_OTHER_ONE = re.compile(r"(?<!\bto)(?<!\bof)(?<!\bby)(?<!\bon)(?<!\bin)(?<!\bat)(?<!\bnext)(?<!\bfrom)(?<!\bthan)"
                        r"(?<!\bnear)(?<!\bbeside)(?<!\bunder)(?<!\bbehind)(?<!\btouching)"
                        r"\s+(?:so\s+|just\s+|i\s+mean\s+|rather\s+)?(?:the|that)\s+other(?:\s+[a-z]+){0,5}\s*$")
# "not red - there's only one of those, I think", "not the one at the end, I believe": an aside about
# the scene or a hedge after the excluded words ends their scope (the punctuation is gone by now)
_ASIDE = re.compile(r"\s+(?:there\s*'?s|there\s+(?:is|are)|i\s+(?:think|believe|guess|reckon|suppose)|if\s+i\s*'?m|"
                    r"that\s+should|it\s+should|it\s+seems|i\s+am\s+(?:pretty\s+)?sure|"
                    # the speaker's remark after the excluded words: "not green - well, there's one left",
                    # "not a green one, I've had enough green", "not blue, just the one", "not red please"
                    r"(?<!\bas\s)well|i\s*'?(?:ve|m|d|ll)|i\s+(?:have|had|am|was|want|need|mean|do|did|don\s*'?t|really|just|hate|like|"
                    r"love|prefer|said|told|wanted|would|will|can|could)|just\s+(?:the\s+)?one|only\s+the\s+one|please|pls|thanks?|"
                    r"thank\s+you|ok(?:ay)?|anyway|you\s+know|mind\s+you|if\s+you\s+(?:can|could|would|please|don\s*'?t\s+mind))\b")
# the command said after a negated part ("..., not the white ones, take the one on the right")
_COMMAND_AFTER = re.compile(r"\s+((?:take|grab|pick(?:\s+up)?|get|give\s+me|hand\s+me|fetch|lift)\s+.+)$")
_HEDGES = {"though", "although", "well", "actually", "only", "just"}  # "pick a green block, though not ..."


# "the block on its own", "the loner", "so the odd one out": in no row, column, group or tower
_ALONE = re.compile(r"\s*\b(?:(?:that|which)\s+is\s+|(?:standing|sitting|lying)\s+|so\s+|,\s*)?(?:the\s+)?"
                    r"(?:odd\s+one\s+out|loner|lone\s+one|one\s+on\s+its\s+own|on\s+(?:its|the|their)\s+own|by\s+itself|all\s+alone|alone)\b")
# "the lone green block", "the stray one", "the loose red cube": an adjective saying the same (lexicon.LONER_WORDS)
_LONER = re.compile(rf"\b(?:{'|'.join(sorted(lx.LONER_WORDS))})\s+(?=[a-z])")


def _loner(text: str, m: re.Match | None = None) -> bool:
    """Whether a loner adjective is said of the object meant, before any place ("put the cube in front of
    the lonely red block": the landmark's, read there as APART_WORDS)."""
    m = m or _LONER.search(text)
    return m is not None and not any(w in lx.RELATION_WORDS for w in text[:m.start()].split()[1:])


_DENIALS = {"not", "except", "excluding", "besides", "neither", "nor", "but", "isn't", "aren't"}


def _of_named(text: str) -> bool:
    """'the one by itself in the row': alone among a named structure's members (a loner of it,
    structure_words.py; "alone after the gap" says a line), not outside every structure, unless the instruction also denies something."""
    words = text.split()
    named = any((w in lx.CONTAINER_WORDS and w not in lx.PLURAL_NOUNS) or w in ("gap", "gaps") for w in words)
    return named and not _DENIALS & set(words)


_ALONE_PART = Exclusion("member", "on its own", containers=("row", "column", "group", "tower"))
# "the plain red block", "the unlabelled one", "the red block with no number on it": not a labelled one
_PLAIN = re.compile(rf"\b(?:{'|'.join(sorted(lx.UNLABELLED_WORDS))})\s+(?=[a-z])|"
                    r"\s*,?\s*\b(?:(?:that|which)\s+(?:has|have)\s+no|with\s+no|without\s+(?:a|any))\s+"
                    r"(?:labels?|numbers?|letters?|logos?|stickers?|writing|print|markings?)(?:\s+on\s+(?:it|them))?\b")
_LABELLED_PART = Exclusion("predicate", "labelled", predicate="labelled")
# "which is not in a tower and is on my right": after the excluded part, more of what is meant
_ALSO = re.compile(r"\s+(?:and|but)\s+(?:also\s+)?(?:is|are|it\s+is|that\s+is|which\s+is)\s+(?!not\b|neither\b|n't\b)(.+)$")


_PLACE_NOUNS = frozenset({"top", "bottom", "middle", "centre", "center", "left", "right", "front", "back"})
_PREPOSITIONS = frozenset({"in", "of", "from", "on", "at", "along", "among", "within", "inside"})


def _restatement_joined(pre_words: list[str], restated: list[str], at: int | None) -> list[str]:
    """What is meant with the place or clause said again after the excluded part: "not the 7, the other
    block down at the front" -> "the block down at the front"; "the tower, not the blue ones and not the
    bottom, the orange one higher up" -> "the orange one higher up in the tower". Only a restatement that
    says more than its colour, size or kind changes anything here (those are read apart below)."""
    words = [w for w in restated if w != "other"]
    while words and words[0] in ("the", "a", "an", "that", "this", "so", "just", "either", "too", "also"):
        words = words[1:]
    n_attr = next((k for k, w in enumerate(words) if w not in _ATTRIBUTES), len(words))
    attrs, rest = words[:n_attr], words[n_attr:]
    noun = rest[0] if rest and (rest[0] in lx.KIND_WORDS or rest[0] in lx.GENERIC_NOUNS) else None
    rest = rest[1:] if noun else rest
    if not rest or rest[0] in lx.NEGATION_WORDS or not any(w in lx.RELATION_WORDS or w in lx.DIRECTION_WORDS
                                                          or w in _PREPOSITIONS or w in lx.SUPERLATIVE_DIRECTIONS
                                                          or w in lx.EXTENT_WORDS for w in rest):
        return pre_words  # "..., the other one", "..., the green mug": nothing more is said of it
    if at is not None:  # its colour or size said again joins the noun: "not the top one, the orange block lower down"
        said = [a for a in attrs if a not in pre_words] if not any(w in _ATTRIBUTES for w in pre_words) else []
        return pre_words[:at] + said + pre_words[at:] + rest
    if _has_noun(pre_words):  # only a structure: "the tower, not ..., the orange one higher up"
        where = pre_words if pre_words[0] in _PREPOSITIONS else ["in", *pre_words]
        return ["the", *attrs, noun or "one", *rest, *where]
    return ["the", *attrs, noun or "one", *rest]


def _head_of(words: list[str]) -> list[str]:
    """A noun phrase's words before its first relation or preposition ("the other one near the bowl" -> "the other one")."""
    cut = next((k for k, w in enumerate(words) if k and (w in lx.RELATION_WORDS or w in _PREPOSITIONS)), len(words))
    return words[:cut]


def _restated(neg: str) -> str:
    """'the big one the little one' (said "not the big one, the little one") -> 'the big one': a
    second noun phrase right after the excluded one restates what is meant, so it is not excluded."""
    words = neg.split()
    said = [k for k, w in enumerate(words) if w not in ("either", "too", "also")]  # "not the bottom either, the orange one"
    for j in range(1, len(said) - 1):
        k = said[j]
        container = words[k] in lx.CONTAINER_WORDS and not any(w in lx.CONTAINER_WORDS for w in words[k + 1:k + 4])
        plural_named = (words[k] == "ones" or words[k] in lx.PLURAL_NOUNS) and _LABEL.match(words[k + 2] if k + 2 < len(
            words) else "")  # "the ones [with] the 7 or the 9": labels saying which ones, no restatement
        end = words[k] in ("end", "ends") and words[k + 1] == "the"  # "not the one next to the left end, the red one"
        # "not the 7, the other block", "not the bottom, the orange one": a label or a place said as a noun ends it too
        after = words[said[j + 1] + 1] if said[j + 1] + 1 < len(words) else ""
        named = ((_LABEL.match(words[k]) is not None or words[k] in _PLACE_NOUNS) and words[k - 1] in ("the", "a", "an")
                 and not _LABEL.match(after) and len(after) > 1)  # "not the 3, the 4 or the 5": a list of names
        if (words[k] in lx.KIND_WORDS or words[k] in lx.GENERIC_NOUNS or container or end or named) and not plural_named \
                and words[said[j + 1]] in ("the", "a", "an", "this"):
            return " ".join(words[:k + 1])
    return neg


def _said(e: Exclusion, head: str) -> str:
    """An exclusion as a noun phrase for the notes ("the blue cube", "the mug next to the duck")."""
    if e.kind == "attributes" and _has_noun(e.words.split()) and e.words.split()[0] in ("the", "a", "an"):
        return e.words  # "the green ones"
    if e.kind == "attributes":
        words = [w for w in _OF_THE.sub("", e.words).split() if w in _ATTRIBUTES]
        noun = next((w for w in e.words.split() if w in lx.KIND_WORDS), head)
        return " ".join(["the", *words, noun])
    return e.words if e.kind == "related" else e.phrase or e.words


def _any(pre: list[str]) -> bool:
    """'any block', 'a block': any object left over will do."""
    return any(w in ("any", "a", "an", "whichever", "either") for w in pre)


def in_destination(text: str) -> bool:
    """Whether a place's negation sits in its destination ("put it on the block that is not green")."""
    words = text.split()
    if not words or lx.ACTION_WORDS.get(words[0]) != "place":
        return False
    neg = next((k for k, w in enumerate(words) if w in ("not", "but", "except", "excluding")), None)
    rel = next((k for k, w in enumerate(words) if w in ("on", "onto", "into", "next", "beside", "near", "behind",
                                                         "left", "right", "in", "to")), None)
    return neg is not None and rel is not None and rel < neg


__all__ = ["Negated", "Exclusion", "PREDICATES", "split", "exclusion", "in_destination"]
