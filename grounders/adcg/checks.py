"""Never act on a word you ignored; never override a stated colour, kind or size.

After the search, `unread_words` looks at every word ADCG does not know: a content word inside
a noun phrase (the referent's or a landmark's: "the striped block", "left of the shiny mug")
could change which object is meant, so the grounding asks ("I don't know the word 'striped'"),
unless the rest of its phrase already names every object of that colour and kind ("the fluffy teddy"
with one teddy on the table: whatever "fluffy" means, the teddy is the one);
one elsewhere ("carefully"), or of a class that never picks an object out (closed-class and
discourse words, the table itself, "sits", "labelled", the verb that opens a command: "use the
red block", the speaker's hedges: "the yellow one, I believe", a contraction's leftover "s", "the
one I'm after", or a clause about the doing opened after the object: "..., after you've moved the
top one out of the way"), changes nothing, and a note says so. `overridden` checks each
noun phrase grounded to objects against the colour, kind and size its own words state, so
a structure or a direction can never turn "the purple block" into a yellow one.
"""

from __future__ import annotations

from grounders import lexicon as lx
from grounders.adcg.model import FLAT_PARSE
from grounders.adcg.search import Hyp
from grounders.labels import TOKEN as LABEL_TOKEN
from world import space
from world.scene import SIZE_RANK, Scene

_ASK = "I don't know the word"
UNSURE_CONFIDENCE = 0.2  # the calibrated confidence of a grounding that must ask about a word
_CONTENT_TAGS = ("JJ", "JJS", "NN", "NNS", "CD", "VB")
_LABEL_WORDS = frozenset(w for p in lx.LABEL_CUES + lx.LABEL_AFTER for w in p) | set(lx.LABEL_NUMBER_NOUNS)
# Word classes that can never change which object is meant: the lexicon's one table of them
# (lexicon.NO_REFERENT_CLASSES: closed-class and discourse words, the table itself, verbs of where a thing
# is and of going, how a hand-laid line looks or runs, a contraction's leftover "s", the speaker's hedges
# and remarks), and the words that say "a label". A unit of distance ("one space to the left") says how
# far a move goes, which grounders/adcg/moves.py reads; it never says which object moves.
_UNIT_WORDS = frozenset(w for unit in (*lx.DISTANCE_UNITS, *lx.DISTANCE_METRES) for w in unit.split())
_HARMLESS = lx.NO_REFERENT_WORDS | _LABEL_WORDS
# A clause the speaker opens after naming the object, with a subordinator and its own subject ("take the
# middle block, after you've moved the top one out of the way", "the bottom one, if you can get it out
# without toppling the rest"): it says when or how to do it, not which object. Before the object ("when
# you're ready, take the striped block") it opens no such clause, and its words are read as ever.
_SUBORDINATORS = frozenset("after before once unless if when while without".split())
_SUBJECTS = frozenset("you i we it they he she".split())
_OBJECT_PRONOUNS = frozenset(("it", "them"))
_OPENS_NP = {"the", "a", "an", "that", "this", "these", "those", "my", "your", "its", "it", "them", "all", "each",
             "every", "any"}


def _verb_of_command(tok, following: str | None) -> bool:
    """The first word of a command, right before its object ("use the red block"): an unknown verb
    names what to do, never which object."""
    return tok.index == 0 and following in _OPENS_NP


def command_verb(words, known) -> bool:
    """Whether the first of `words` is an unknown verb opening a command ("use the red block",
    "toss me the duck"): unknown, followed by a determiner, a pronoun or 'me'."""
    return len(words) > 2 and words[0] not in known and words[0].isalpha() and words[1] in _OPENS_NP | {"me"} \
        and words[0] not in lx.KIND_WORDS


def _distance_unit(tok, before: str | None, moving: bool) -> bool:
    """A unit after a number or in a move ("2 cm", "move it one space to the left": moves.py has
    read the distance, and the count may be gone): how far a move goes, not which object."""
    return tok.word in _UNIT_WORDS and (moving or (before is not None and (before.isdigit() or before in lx.NUMBER_WORDS)))


def _hedge(tok, following: str | None, before: str | None) -> bool:
    """"of course", or "after" ending "the one I'm after" (sought, not next); clitics and hedges are in _HARMLESS."""
    return ((tok.word == "course" and before == "of")
            or (tok.word == "after" and following is None and before is not None
                and (before in ("m", "am", "re", "are", "is", "i", "we") or before.endswith(("'m", "'re")))))


def _bare_verb_on_it(word: str, following: str | None, before: str | None, unknown: frozenset[str]) -> bool:
    """An unknown bare verb taking the named object as "it" ("..., balance it on top"): how to do it.
    A participle or a relative clause ("the teddy hugging it", "the one that holds it") still describes."""
    return (word in unknown and following in _OBJECT_PRONOUNS and not word.endswith(("ing", "ed", "s"))
            and before not in _OPENS_NP | {"which", "who", "whose"})


def _says_which(word: str) -> bool:
    """A word that may still pick an object out in a clause about the doing ("make it four", "... the red")."""
    return word.isdigit() or word in lx.NUMBER_WORDS or word in lx.COLOR_WORDS or word in lx.KIND_WORDS


def _clause_start(words: dict[int, str], unknown: frozenset[str] = frozenset()) -> int | None:
    """The index where a clause about the doing opens after the object is named (see _SUBORDINATORS;
    or an unknown verb with the object as its own, "put the lego on the mug, balance it on top"), else None."""
    named = False
    for i in sorted(words):
        w = words[i]
        if w in lx.KIND_WORDS or w in lx.GENERIC_NOUNS or LABEL_TOKEN.match(w):  # "grab the M, before I forget"
            named = True
        elif named and w in _SUBORDINATORS and (words.get(i + 1, "").endswith("ing") if w == "without"
                                                else words.get(i + 1) in _SUBJECTS):
            return i
        elif named and _bare_verb_on_it(w, words.get(i + 1), words.get(i - 1), unknown) \
                and not any(_says_which(words[j]) for j in words if j > i):
            return i
    return None


def _harmless(tok, following: str | None, before: str | None = None, moving: bool = False) -> bool:
    # a manner word ("carefully", "gently") says how, not which
    return (tok.word in _HARMLESS or tok.word.endswith("ly") or tok.tag not in _CONTENT_TAGS
            or _verb_of_command(tok, following) or _distance_unit(tok, before, moving)
            or _hedge(tok, following, before))


def _only_ones_said(h: Hyp, tok, scene: Scene | None) -> bool:
    """Whether an unknown modifier `tok` of noun phrase `h` cannot change which object is meant: the
    phrase's head is a known noun ("the teddy", "the red one"; an unknown head may name another kind) and
    its objects are every object of the colour and kind it states ("the fluffy teddy" with one teddy on
    the table, "the shiny red mug" with one red mug). A restrictive word can only narrow that set, so
    whatever it means the object is the same. A stated size is relative, so a phrase that states one is
    not so judged; nor is a flat parse's (its phrases are guesses)."""
    if scene is None or h.g.kind not in ("obj", "objs"):
        return False
    nouns = [t for t in h.phrase.tokens if t.tag.startswith("NN")]
    if not nouns or nouns[-1] is tok or nouns[-1].word == tok.word \
            or not (nouns[-1].word in lx.KIND_WORDS or nouns[-1].word in lx.GENERIC_NOUNS):
        return False
    colors, kinds, sizes = _stated(h)
    if sizes or any(w in lx.SIZE_SUPERLATIVES for w in h.phrase.words):
        return False
    pool = {o.id for o in scene.objects if (not kinds or o.kind in kinds) and (not colors or o.color in colors)}
    return bool(pool) and set(h.g.objects()) == pool


def unread_words(best: Hyp, unknown: list[str], notes: list[str], scene: Scene | None = None) -> str | None:
    """The question for an unknown word inside a noun phrase, else None (noting harmless ones, and
    ones that cannot change the object: `_only_ones_said`)."""
    if not unknown:
        return None
    in_np: list[str] = []
    elsewhere: list[str] = []
    moot: list[str] = []
    placed = set()
    words = {t.index: t.word for t in best.phrase.all_tokens()}
    moving = any(lx.ACTION_WORDS.get(w) == "place" for w in words.values())
    clause = _clause_start(words, frozenset(unknown))
    if any(FLAT_PARSE in n for n in notes):  # a flat parse's phrases are guesses: no word of them is moot
        scene = None
    for h in best.walk():
        for tok in h.phrase.tokens:
            if tok.word not in unknown:
                continue
            placed.add(tok.word)
            if h.phrase.label == "NP" and not (clause is not None and tok.index >= clause) \
                    and not _harmless(tok, words.get(tok.index + 1), words.get(tok.index - 1), moving):
                (moot if _only_ones_said(h, tok, scene) else in_np).append(tok.word)
            else:
                elsewhere.append(tok.word)
    elsewhere += [w for w in unknown if w not in placed]  # words the parse left out of every phrase
    if elsewhere:
        notes.append("ignored " + ", ".join(repr(w) for w in dict.fromkeys(elsewhere))
                     + ": outside every description, it changes nothing")
    moot = [w for w in dict.fromkeys(moot) if w not in in_np]
    if moot:
        notes.append("ignored " + ", ".join(repr(w) for w in moot)
                     + ": the rest of its description already names every object it could narrow to")
    if not in_np:
        return None
    words = list(dict.fromkeys(in_np))
    said = " or ".join(f"'{w}'" for w in words[:3])
    return f"{_ASK}{'s' * (len(words) > 1)} {said}; say it another way (a colour, a kind, a size or a place)"


_CONTRADICTED = "but the best fit"


def contradicts_words(reason: str | None) -> bool:
    """Whether `reason` is `overridden`'s or `contradicted_side`'s question: the object the other
    words fit best lacks a stated colour, kind, size or side."""
    return bool(reason) and _CONTRADICTED in reason


def asks_about_a_word(reason: str | None) -> bool:
    """Whether `reason` is unread_words' question (an excluded part's words must be read too)."""
    return bool(reason) and reason.startswith(_ASK)


def structure_words_off_structure(best: Hyp) -> str | None:
    """The question for a size, spacing or shape word that only a structure reads ("taller",
    "crooked") in an instruction that names no structure ("the taller of the two cans"): no
    factor used it, so the grounding asks rather than act without it; else None."""
    words = [w for h in best.walk() for w in h.phrase.words]
    if any(w in lx.CONTAINER_WORDS for w in words):
        return None
    off = [w for w in words if (w in lx.EXTENT_WORDS or w in lx.SHAPE_WORDS) and w not in lx.SIZE_WORDS
           and w not in lx.SIZE_SUPERLATIVES and w not in lx.TOUCH_WORDS and w not in lx.DIRECTION_WORDS]
    if not off:
        return None
    return f"I read '{off[0]}' only of a row, column, tower or group; say which object another way"


def _stated(h: Hyp) -> tuple[set[str], set[str], set[str]]:
    """(colours, kinds, sizes) a noun phrase's own words state."""
    colors = {lx.COLOR_WORDS[w] for w in h.phrase.words if w in lx.COLOR_WORDS}
    kinds = {lx.KIND_WORDS[t.word] for t in h.phrase.tokens if t.word in lx.KIND_WORDS and t.tag.startswith("NN")}
    sizes = {lx.SIZE_WORDS[w] for w in h.phrase.words if w in lx.SIZE_WORDS}
    return colors, kinds, sizes




def _wrong_size(obj, size: str, kinds: set[str], scene: Scene) -> bool:
    """Whether `obj` contradicts a stated size. Sizes are relative ("the big one" among small
    ones), so it does when some such object has exactly that size, or when it is the
    opposite extreme ("small" for the largest of several sizes)."""
    if obj.size == size:
        return False
    pool = [o for o in scene.objects if not kinds or o.kind in kinds]
    if any(o.size == size for o in pool):
        return True
    ranks = {SIZE_RANK[o.size] for o in pool}
    mine = SIZE_RANK[obj.size]
    return len(ranks) > 1 and ((size == "small" and mine == max(ranks)) or (size == "large" and mine == min(ranks)))


def overridden(best: Hyp, scene: Scene) -> str | None:
    """Why an object a noun phrase grounded to contradicts its stated words, else None."""
    for h in best.walk():
        if h.phrase.label != "NP" or h.g.kind not in ("obj", "objs"):
            continue
        colors, kinds, sizes = _stated(h)
        if len(colors) > 1 or len(kinds) > 1:
            continue  # "the red and blue blocks": a conjunction states several
        for oid in h.g.objects():
            obj = scene.by_id(oid)
            wrong = [w for w, ok in ((next(iter(colors), None), obj.color in colors),
                                     (next(iter(kinds), None), obj.kind in kinds)) if w and not ok]
            if len(sizes) == 1 and _wrong_size(obj, next(iter(sizes)), kinds, scene):
                wrong.append(next(iter(sizes)))
            if wrong:
                return (f"'{h.phrase.text()}' says {' '.join(wrong)}, but the best fit there, object {oid} "
                        f"({obj.describe()}), is not; which one do you mean?")  # _CONTRADICTED
    return None


_SIDES = ("left", "right", "front", "back")
_SIDE_SAID = {"front": "at the front", "back": "at the back", "left": "on the left", "right": "on the right"}
_OPPOSITE = {"left": "right", "right": "left", "front": "back", "back": "front"}


def _clearly_opposite(obj, direction: str, frame: str, scene: Scene) -> bool:
    """Whether `obj` stands plainly on the other side from `direction`: past the table's centre
    line and past the middle of what is on the table, each by more than the describer's margin.
    Either alone is not enough: "the red block on the left" of a table whose objects all stand
    on its right names the left-hand one among them."""
    if space.region_margin(obj, direction, scene.user, frame) >= -space.REGION_SAY_MARGIN:
        return False
    dl, dn = space.REGION_DIRECTIONS[direction]
    values = [dl * c[0] + dn * c[1] for c in (space.coords(o, scene.user, frame) for o in scene.objects)]
    mine = (dl * space.coords(obj, scene.user, frame)[0] + dn * space.coords(obj, scene.user, frame)[1])
    return mine < (max(values) + min(values)) / 2 - space.REGION_SAY_MARGIN


_SIDE_PHRASE_WORDS = frozenset("on in at to over the my your left right front back hand side - left-hand right-hand".split())


def contradicted_side(best: Hyp, scene: Scene) -> str | None:
    """Why the one object a noun phrase's colour and kind (or either) fit stands on the other side of the table from
    the side its words state ("the red block on the left" where the only red block stands on the right),
    else None: the side was outweighed, and acting would ignore it (rule 5). Where several objects fit
    the colour and kind, or the words name a structure or a set to choose within ("in that group", "of
    the two ducks, the one on your right"), or the side is a landmark's ("on its left"), the side ranks
    among those, and nothing is contradicted."""
    if any(h.g.kind in ("objs", "container") for h in best.walk()):
        return None
    for h in best.walk():
        if h.phrase.label != "NP" or h.g.kind != "obj":
            continue
        colors, kinds, sizes = _stated(h)
        if len(kinds) > 1 or len(colors) > 1 or not (kinds or colors):
            continue
        fits = [o for o in scene.objects if (not kinds or o.kind in kinds) and (not colors or o.color in colors)]
        if len(fits) != 1:
            continue
        for pp in h.children:
            if pp.phrase.label != "PP" or pp.g.kind != "rel" or pp.g.value not in ("at", "on", "in") or not pp.children:
                continue
            place = pp.children[-1].g
            if (place.kind != "dir" or place.value[0] not in _SIDES
                    or not set(pp.phrase.text().split()) <= _SIDE_PHRASE_WORDS):
                continue
            direction, frame = place.value
            obj = scene.by_id(h.g.value)
            if _clearly_opposite(obj, direction, frame, scene):
                where = (f"on {'my' if frame == 'robot' else 'your'} {_OPPOSITE[direction]}"
                         if direction in ("left", "right") else _SIDE_SAID[_OPPOSITE[direction]])
                return (f"'{pp.phrase.text()}', but the best fit, object {obj.id} ({obj.describe()}), stands "
                        f"{where}; which one do you mean?")
    return None


__all__ = ["unread_words", "asks_about_a_word", "contradicts_words", "overridden", "contradicted_side", "command_verb", "structure_words_off_structure", "UNSURE_CONFIDENCE"]
