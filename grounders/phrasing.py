"""People's phrasings -> the forms the grammar reads, each change noted (grounders/normalize.py calls it).

`comparisons(words, ...)` reads "the smaller of the two mugs" as "the smallest mug" (and
`heights_as_sizes` "the short bottle" as "the small bottle", where no structure is named);
`rephrase(text, ...)` reads a particle after its object ("pick the cube up"), "take X and put it
on Y", "move X so it sits on Y", the table as the place of everything ("the cube on the table"),
verbs of where a thing is ("the cube that sits left of ..."), sides ("the right-hand side"),
"whichever", a side said as a comparison ("further back than the duck" is behind it:
`compared_sides`), a choice among a group said first ("of the two ducks, the one on my left"), one of a set
("one of the red ones in the column" -> "a red one in the column"), a part
of a structure without its noun ("top of the tall stack"), a beneficiary ("grab me the cube") and "out of the
row" (in it), "lift out the ..." and "straight behind" (behind), "right in the centre" (in the centre).
"""

from __future__ import annotations

import re

from grounders import lexicon as lx
from grounders.wordforms import base_form

# "take X and put it on Y" -> "put X on Y"; "move X so it sits on Y" -> "move X on Y" (a distance
# after "so it sits" is grounders/adcg/moves.py's to read).
_PLACE_VERBS = lx.alternation((w for w, a in lx.ACTION_WORDS.items() if a == "place" and "_" not in w))  # "pop it in the bowl", "scoot it over" too
_TAKE_AND_PUT = re.compile(r"^(?:take|grab|pick\s+up|get|lift)\s+(?P<obj>.+?)\s+and\s+(?:then\s+)?"
                           rf"(?P<verb>{_PLACE_VERBS})\s+(?:it|them)\s+(?:down\s+)?(?P<dest>.+)$")
_SO_IT_SITS = re.compile(r"^(?P<head>(?:move|put|place|set|slide|shift)\s+.+?)\s+so\s+(?:that\s+)?(?:it|they)\s+"
                         r"(?:sits|is|lies|ends\s+up|stands|goes|rests)\s+(?P<dest>(?:on|onto|in|into|next|beside|near|by|"
                         r"behind|left|right|to|at)\b.*)$")
_PARTICLE = re.compile(r"^(pick|lift|take|grab)\s+((?:the|a|that|this|those|these)\s+(?:\w+\s+){0,4}?\w+)\s+up$")
_SETTING = "|".join(sorted(lx.SETTING_NOUNS))
_POSTURE = "|".join(sorted(lx.POSTURE_VERBS))
_PARTS = "edge|edges|side|sides|corner|corners|end|ends|centre|center|middle"
# "the table's edge", "the board corner" -> "the edge"; "on the table", "of the board" -> gone.
_SETTING_PART = re.compile(rf"\b(?:the|this|that)\s+(?:{_SETTING})(?:'s)?\s+({_PARTS})\b")
_SETTING_PP = re.compile(rf"\s*\b(?:on|of|in|at|across|from|onto|upon)\s+(?:the|this|that|my|your|our)\s+"
                         rf"(?:{_SETTING})\b(?!\s+(?:{_PARTS})\b)")
_POSTURE_CLAUSE = re.compile(rf"\b(that|which|who)\s+(?:is\s+|are\s+)?(?:{_POSTURE})\b")
_NOUNS = lx.alternation(set(lx.KIND_WORDS) | set(lx.GENERIC_NOUNS) | set(lx.CONTAINER_WORDS))
_POSTURE_AFTER_NOUN = re.compile(rf"\b({_NOUNS})\s+(?:{_POSTURE})\b")
_PLACE_VERBS = tuple(w for w, a in lx.ACTION_WORDS.items() if a == "place")
_SIDES = "left|right|far|near|back|front|top|bottom|upper|lower"
_BENEFICIARY = re.compile(r"^(" + "|".join(w for w, a in lx.ACTION_WORDS.items() if a == "pick" and "_" not in w
                                           and f"{w}_me" not in lx.ACTION_WORDS) + r")\s+me\s+(?=(?:the|a|an|that|this)\b)")
# "toss me the duck", "throw me the ball": a thing handed over, as "give me" is (a toss is a place verb otherwise)
_HAND_OVER = re.compile(r"^(?:toss|throw|lob|chuck|pass|slide|flick)\s+me\s+(?=(?:the|a|an|that|this|one|any)\b)")
_ME_UP = re.compile(r"^(pick|lift)\s+me\s+up\s+(?=(?:the|a|an|that|this|one|any)\b)")
# "take the yellow one out of the row" is "... in the row"; "lift out the bottom block" is "lift the bottom block";
# "straight behind" / "straight in front of" is "behind" / "in front of" (as "directly" is)
_OUT_OF = re.compile(r"\bout\s+of\s+(?=(?:the|that|this|it|them|its)\b)(?!the\s+way\b)")  # not "out of the way"
_VERB_OUT = re.compile(r"^(lift|take|get|pull|pick)\s+out\s+(?=(?:the|that|this|a|an)\b)")
_STRAIGHT = re.compile(r"\bstraight\s+(?=(?:in\s+front|behind|across|opposite|above|below|under|beneath|over|back|forward|ahead|toward|towards|away|up|down)\b)")
# "right in the centre", "dead in the middle", "smack at the end": the word stresses the place and names no side
# (after a noun or a verb of place only: "the one on the right in the middle row" keeps its side)
_RIGHT_IN = re.compile(rf"\b({_NOUNS}|one|ones|it|is|are|sits|sitting|stands|standing|lies|lying|placed|"
                       r"located|set|that|which)\s+(?:right|dead|smack(?:\s+bang)?|bang|slap)\s+(?=(?:in|at|on)\s+(?:the\s+)?(?:very\s+)?(?:middle|centre|"
                       r"center|top|bottom|end|corner|front|back|edge)\b)")
_HANDED = re.compile(r"\b(left|right)\s+hand(?:ed)?\b(?!\s+me\b)")  # "the right-hand end": 'hand' is no verb
# "the far side", "the left edge", "on the left side of X": the side is the direction
_SIDE_NOUN = re.compile(rf"\b({_SIDES})\s+(?:side|edge|half|part|area)\b")
_OWN_SIDE = re.compile(r"\b(?:on|at)\s+(my|your)\s+(?:side|end|half|edge)(?:\s+of\s+the\s+(?:table|board))?\b")
_WHICHEVER = re.compile(r"\b(?:whichever|whatever)\s+(?:(\w+)\s+)?(?:is|are|'s|s)\b|\bwhatevers\b|\bwhatever's\b")


def _superlative(comparative: str, vocab: frozenset[str]) -> str | None:
    """'smaller' -> 'smallest', 'bigger' -> 'biggest', 'closer' -> 'closest' (a word of `vocab`), else None."""
    stem = comparative[:-2]
    for form in (stem + "est", comparative[:-1] + "st"):
        if form in vocab:
            return form
    base = base_form(comparative, vocab) or lx.IRREGULAR_FORMS.get(comparative)
    return {"far": "farthest", "near": "nearest"}.get(base or "") if base else None


_COMPARED = [(re.compile(rf"\b(?:(?:a\s+)?(?:bit|little|tad|touch)\s+|slightly\s+|much\s+|just\s+)?(?:{said})\s+than\s+"
                         r"(?!(?:me|you|us|that|this|it|them|the\s+others?|the\s+rest|the\s+other\s+ones?|every|each|any|all)\b)"), relation + " ")
             for said, relation in lx.COMPARED_SIDES]


# "the one that's touching the can": touching a landmark is being next to it ("the touching row" is a spacing word)
_TOUCHING_LANDMARK = re.compile(r"\b(?:touching|touches|abutting)\s+(?=(?:the|that|this|a|an|label_\d+)\b)")


_LINE_NOUN = re.compile(rf"\b(?:{lx.alternation(lx.LINE_NOUN_SYNONYMS)})\b(?!\s+(?:from|toward|towards|away|along|across|into|"
                        r"up|down|off|out|straight|left|right)\b)")
_LINE_DETERMINERS = {"the", "that", "this", "a", "each", "whole", "same", "other"}
_NOT_MODIFIERS = set(lx.KIND_WORDS) | set(lx.GENERIC_NOUNS) | set(lx.CONTAINER_WORDS) | set(lx.RELATION_WORDS) | {
    "it", "they", "them", "which", "who", "and", "or", "to", "not", "also", "all", "both", "of", "course"}


def _said_as_noun(before: str) -> bool:
    """Whether the words before a line noun open a noun phrase: a determiner, then at most three modifiers."""
    words = before.split()[-4:]
    for k in range(len(words) - 1, -1, -1):
        if words[k] in _LINE_DETERMINERS:
            return not any(w in _NOT_MODIFIERS or w in _LINE_DETERMINERS for w in words[k + 1:])
    return False


def line_nouns(text: str) -> tuple[str, list[str]]:
    """'the six-block run', 'that run at the back', 'the back course of red blocks' -> '... line ...'
    (lexicon.LINE_NOUN_SYNONYMS): a line named by a determiner and its modifiers; a verb follows a noun or a
    pronoun ("the blocks run left to right"), and "of course" has no determiner."""
    out, at, said = [], 0, []
    for m in _LINE_NOUN.finditer(text):
        if _said_as_noun(text[:m.start()]):
            out += [text[at:m.start()], lx.LINE_NOUN_SYNONYMS[m[0]]]
            at = m.end()
            said.append(m[0])
    if not said:
        return text, []
    return "".join(out) + text[at:], [f"read {', '.join(repr(w) for w in dict.fromkeys(said))} as 'line'"]


def compared_sides(text: str) -> tuple[str, list[str]]:
    """'further back than the duck' -> 'behind the duck', 'closer to me than the mug' -> 'in front of the mug'
    (lexicon.COMPARED_SIDES): a comparison with a landmark is that side of it, in the person's view; and
    'touching the can' is 'next to the can'."""
    notes = []
    touching = _TOUCHING_LANDMARK.sub("next to ", text)
    if touching != text:
        notes.append("read 'touching' a landmark as 'next to' it")
        text = touching
    for pattern, relation in _COMPARED:
        new = pattern.sub(relation, text)
        if new != text:
            notes.append(f"read the comparison as '{relation.strip()}'")
            text = new
    return text, notes


def heights_as_sizes(words: list[str], notes: list[str]) -> list[str]:
    """"the short bottle", "the taller of the two cans" -> "small", "bigger": a height word said where
    the words name an object of a kind that stands up (not a block) and no structure, whose height
    is its size (lexicon.HEIGHT_AS_SIZE). A block's "short" or "tall" is a tower's, and stays."""
    kinds = {lx.KIND_WORDS[w] for w in words if w in lx.KIND_WORDS}
    if not kinds or "block" in kinds or any(w in lx.CONTAINER_WORDS for w in words):
        return words
    out = []
    for w in words:
        size = lx.HEIGHT_AS_SIZE.get(w)
        if size is not None:
            notes.append(f"read '{w}' as '{size}': said of an object, its height is its size")
        out.append(size or w)
    return out


def comparisons(words: list[str], vocab: frozenset[str], notes: list[str]) -> list[str]:
    """"the smaller of the two mugs" -> "the smallest mug", "the closer one" -> "the closest one", "the
    one that is farther away" -> "... farthest away": a comparative after 'the' or 'that is' (no
    'than') picks one of a pair, as the superlative does."""
    out: list[str] = []
    i = 0
    while i < len(words):
        w = words[i]
        chooses = out[-1:] == ["the"] or (out[-1:] in (["is"], ["are"]) and out[-2:-1] in (["that"], ["which"]))
        partitive = words[i + 1:i + 2] == ["of"]  # "the smaller of the two": a known comparative still picks one
        most = (_superlative(w, vocab) if chooses and w.endswith("er") and (w not in vocab or partitive)
                and words[i + 1:i + 2] != ["than"] else None)
        if most is None:
            out.append(w)
            i += 1
            continue
        out.append(most)
        notes.append(f"read '{w}' as '{most}'")
        i += 1
        if words[i:i + 1] == ["of"]:
            j = i + 1 + (words[i + 1:i + 2] in (["the"], ["these"], ["those"]))
            if words[j:j + 1] and words[j] in ("two", "both", "2", "pair"):
                i = j + 1  # "of the two red mugs" -> "red mug"
                rest = words[i:i + 4]
                for k, r in enumerate(rest):
                    if r in lx.PLURAL_NOUNS:
                        single = next((s for s in (r[:-1], r[:-2]) if lx.KIND_WORDS.get(s) == lx.KIND_WORDS.get(r)
                                       or s in lx.CONTAINER_WORDS or s in lx.GENERIC_NOUNS), None)
                        out.extend(rest[:k] + [single or r])
                        i += k + 1
                        break
                else:
                    out.append("one")
    return out


_PLURALS = lx.alternation(lx.PLURAL_NOUNS)
_MODIFIERS = lx.alternation(set(lx.COLOR_WORDS) | set(lx.SIZE_WORDS))
# "of the two ducks, take the one on my left" -> "take the duck on my left"
_PARTITIVE = re.compile(rf"^(?:of|from|out\s+of)\s+(?:the|these|those|all\s+the)\s+(?:(?:two|three|four|five|both|\d+)\s+)?"
                        rf"((?:(?:{_MODIFIERS})\s+)*)({_PLURALS})\s+(.*?)\bthe\s+((?:\w+\s+)?)one\b")


# "one of the red ones in the column", "any of the green blocks", "either of the mugs" -> "a red one in the
# column", "any green block", "either mug": one member of the set said, which the grammar reads as the noun phrase
_ONE_OF = re.compile(rf"(?:^|(?<=\s))(?:the\s+)?(one|any|either|any\s+one)\s+of\s+(?:the|those|these)\s+"
                     rf"(?:(?:two|three|four|five|six|\d+)\s+)?((?:(?:{_MODIFIERS})\s+)*)(?:({_PLURALS})\b|"
                     rf"(?<=\s)(?=(?:in|on|from|at|of|near|by|that|which|but|not)\b|$))")
_BEFORE_ONE_OF = {"up", "me", "and", "but", "then", "please", "pls", "just", "so", "now", "ok", "okay", "want", "need",
                  "like", "take", "grab", "get", "from", "in", "is", "s"}
_DENIED = re.compile(r"\b(?:not|except|excluding|but|neither|nor|without|besides)\s+$")


def _one_of(text: str, notes: list[str]) -> str:
    """'one of the red ones in the column' -> 'a red one in the column' (see _ONE_OF); "not one of the
    ones side by side" stays: the negation reads which of them."""
    def one(m: re.Match) -> str:
        before = text[:m.start()].split()
        if _DENIED.search(text[:m.start()]) or not (m[3] or m[2]) or (before and before[-1] not in _BEFORE_ONE_OF
                                                                      and before[-1] not in lx.ACTION_WORDS):
            return m[0]  # "the middle one of the three blocks": a place among them, the grammar's to read
        noun = _singular(m[3]) if m[3] else "one "
        return f"{'a' if m[1] == 'one' else m[1].split()[0]} {m[2]}{noun}".rstrip() + ("" if m[3] else " ")
    said = " ".join(_ONE_OF.sub(one, text).split())
    if said != text:
        notes.append(f"read one of a set as: '{said}'")
    return said


def _singular(plural: str) -> str:
    """'ducks' -> 'duck', 'boxes' -> 'box', 'teddies' -> 'teddy' (a lexicon noun), else the word."""
    for single in (plural[:-1], plural[:-2], plural[:-3] + "y"):
        if single in lx.KIND_WORDS or single in lx.CONTAINER_WORDS or single in lx.GENERIC_NOUNS:
            return single
    return plural


_CONTAINERS = lx.alternation(lx.CONTAINER_WORDS)
_PARTS_OF = "top|bottom|middle|centre|center|left|right|far|near|front|back|base"
# "top of the tall stack" (no noun before 'of') -> "the top one in the tall stack"
_BARE_PART = re.compile(rf"(?:^|(?<=\s))(?<!on\s)(?<!onto\s)(?:the\s+)?(?<!on\sthe\s)({_PARTS_OF})\s+of\s+"
                       rf"(?=(?:the|a|that|this)\s+(?:\w+\s+){{0,2}}(?:{_CONTAINERS})\b)")
# "the tall towers top one", "the red stack's top block" -> "the top one in the tall tower"
_POSSESSIVE = re.compile(rf"\b(the\s+(?:\w+\s+)?)({_CONTAINERS})(?:'s|s)\s+({_PARTS_OF}|last|first|second)\s+(one|block|cube)\b")


def _parts_of(text: str, notes: list[str]) -> str:
    """A part of a structure said without its noun ("top of the tall stack") or with a possessive
    ("the tall tower's top one"), as the grammar reads it: "the top one in the tall stack"."""
    kept = text
    text = re.sub(r"\b(on|onto)\s+the\s+(?=top\s+of\b)", r"\1 ", text)  # "on the top of X" is "on top of X"
    def part(m: re.Match) -> str:
        before = text[:m.start()].split()
        if before and before[-1] not in lx.ACTION_WORDS and before[-1] not in ("me", "and", "then", "up"):
            return m.group(0)  # "the block left of the row": a relation, not a part
        return f"the {m[1]} one in "
    text = _BARE_PART.sub(part, text)
    text = _POSSESSIVE.sub(lambda m: f"the {m[3]} {m[4]} in {m[1]}{_singular(m[2])}", text)
    text = " ".join(text.split())
    if text != kept:
        notes.append(f"read as '{text}'")
    return text


def _partitive(text: str, notes: list[str]) -> str:
    """A choice among a named group said first ("of the three mugs, I want the one closest to you")
    as the grammar reads it: the group's noun in place of 'one'."""
    m = _PARTITIVE.match(text)
    if m is None:
        return text
    out = f"{m[3]}the {m[4]}{m[1]}{_singular(m[2])}{text[m.end():]}"
    notes.append(f"read '{m.group(0)}' as '{out[:m.end()]}'")
    return " ".join(out.split())


def _sides_and_wh(text: str, vocab: frozenset[str], notes: list[str]) -> str:
    """People's ways to say a side, a relative 'whichever' and a comparison of two, in the forms the
    grammar reads: "the right-hand side" -> "the right", "on my side" -> "near me", "whichever tower is
    closest" -> "the tower closest", "the smaller of the two mugs" -> "the smallest mugs"."""
    kept = text
    text = _HANDED.sub(r"\1", text)
    if "side" not in vocab:
        text = _SIDE_NOUN.sub(r"\1", text)
        text = _OWN_SIDE.sub(lambda m: "near me" if m[1] == "my" else "near you", text)
    text = " ".join(_WHICHEVER.sub(lambda m: f"the {m[1]}" if m[1] else "the one", text).split())
    if text != kept:
        notes.append(f"read as '{text}'")
    return text


def _setting_and_posture(text: str, notes: list[str]) -> str:
    """Words that locate nothing: the table named as the place everything is ("the red block on
    the table" -> "the red block"; kept as a move's destination, "put it on the table") and verbs of
    where a thing is ("the block that sits left of the mug" -> "the block that is left of the mug")."""
    kept = text
    text = _SETTING_PART.sub(r"the \1", text)
    destination = None
    if text.split()[:1] and text.split()[0] in _PLACE_VERBS:
        last = list(_SETTING_PP.finditer(text))
        if last and last[-1].end() == len(text) and re.match(r"\s*(?:on|onto|upon)\b", last[-1].group(0)):
            destination = last[-1]
    text = "".join(part for part in _split_keeping(text, destination))
    text = _POSTURE_CLAUSE.sub(r"\1 is", text)
    text = _POSTURE_AFTER_NOUN.sub(r"\1", text)
    text = " ".join(text.split())
    if text != kept and text:
        notes.append(f"left out words that locate nothing (the table, 'sits'): '{text}'")
        return text
    return kept


def _split_keeping(text: str, keep: re.Match | None) -> list[str]:
    """`text` without its setting phrases, except `keep`."""
    parts, at = [], 0
    for m in _SETTING_PP.finditer(text):
        if keep is not None and m.span() == keep.span():
            continue
        parts.append(text[at:m.start()])
        at = m.end()
    parts.append(text[at:])
    return parts


# "the red mug small", "the green ball little": a size or colour said after its noun, as several languages
# put it, at the end of the description (the text's end, or a preposition or clause after it)
_ADJECTIVES = lx.alternation(re.escape(w) for w in {*lx.SIZE_WORDS, *lx.COLOR_WORDS} if " " not in w)
_KINDS = lx.alternation(re.escape(w) for w in lx.KIND_WORDS if " " not in w)
_POSTPOSED = re.compile(rf"\b(the|a|an)\s+((?:[\w-]+\s+){{0,2}}?)({_KINDS})\s+({_ADJECTIVES})(?:\s+one)?"
                        rf"(?=\s*$|\s*,|\s+(?:on|in|near|at|of|from|to|by|beside|behind|which|that|who|please)\b)")


# "sandwiched between a couple of blue ones", "between a pair of mugs": between two
_BETWEEN_COUPLE = re.compile(r"\bbetween\s+(?:a\s+)?(?:couple|pair)\s+of\s+(?:the\s+)?")


def _postposed(text: str, notes: list[str]) -> str:
    paired = _BETWEEN_COUPLE.sub("between two ", text)
    if paired != text:
        notes.append("read 'between a couple of' as 'between two'")
    text = paired
    moved = _POSTPOSED.sub(r"\1 \2\4 \3", text)
    if moved != text:
        notes.append(f"read a size or colour after its noun as before it: '{moved}'")
    return moved


# A description that opens on its relation names no head ("left of the one behind B", "grab behind the mug"):
# the one standing there is meant. Only after a verb that takes an object, so "put it left of B" stays a move.
_TAKING = lx.alternation((w.replace("_", r"\s+") for w, a in lx.ACTION_WORDS.items() if a in ("pick", "point")))
_HEADLESS = re.compile(rf"^(?P<verb>(?:{_TAKING})\s+(?:up\s+)?)?(?=(?:just\s+|right\s+|directly\s+|immediately\s+)?"
                       r"(?:(?:to\s+the\s+)?(?:left|right)\s+of|in\s+front\s+of|behind|next\s+to|beside|on\s+top\s+of|"
                       r"on|above|under|underneath|below|beneath|across\s+from|opposite|level\s+with)\s+"
                       r"(?:the|that|this|a|an|\d+|[a-z])\b)")


# A noun group after the landmark that no relation word introduces is the object, said after its place
# ("next to the mug, the red block"): that description has a head.
_SECOND_HEAD = re.compile(r"(?<!\bof)(?<!\bto)(?<!\bfrom)(?<!\bthan)(?<!\bbehind)(?<!\bbeside)(?<!\bnear)(?<!\bon)"
                          r"(?<!\bin)(?<!\bat)(?<!\bunder)(?<!\bwith)(?<!\bbetween)(?<!\band)(?<!\bor)"
                          r"[\s,]+(?:the|a|an)\s+\w")


def headless(text: str, notes: list[str]) -> str:
    """'left of the one behind B' -> 'the one left of the one behind B' (see _HEADLESS)."""
    m = _HEADLESS.match(text)
    if m is None or _SECOND_HEAD.search(text[m.end():]):
        return text
    notes.append("read the relation said first as 'the one' standing there")
    return f"{m['verb'] or ''}the one {text[m.end():]}"


def rephrase(joined: str, vocab: frozenset[str], notes: list[str]) -> str:
    """The phrase-level rewrites of the module docstring, in order, each noted."""
    moved = _PARTICLE.sub(r"\1 up \2", joined)
    if moved != joined:
        notes.append("read the verb's 'up' after the object as 'pick up ...'")
    m = _TAKE_AND_PUT.match(moved)
    if m:
        moved = f"{m['verb']} {m['obj']} {m['dest']}"
        notes.append(f"read 'take ... and {m['verb']} it ...' as one move: '{moved}'")
    m = _SO_IT_SITS.match(moved)
    if m:
        moved = f"{m['head']} {m['dest']}"
        notes.append(f"read 'so it sits ...' as the destination: '{moved}'")
    kept = moved
    moved = _RIGHT_IN.sub(r"\1 ", _STRAIGHT.sub("", _VERB_OUT.sub(r"\1 ", _OUT_OF.sub("in ", moved))))
    if moved != kept:
        notes.append(f"read 'out of', 'lift out' or 'straight' as: '{moved}'")
    moved = _setting_and_posture(moved, notes)
    moved = _sides_and_wh(moved, vocab, notes)
    moved = _partitive(moved, notes)
    moved = _one_of(moved, notes)
    moved = _parts_of(moved, notes)
    moved = _BENEFICIARY.sub(r"\1 ", _HAND_OVER.sub("give me ", moved))  # "grab me the cube": the grammar has "give me", not "grab me"
    moved = _ME_UP.sub(r"\1 up ", moved)  # "pick me up the cube"
    return headless(_postposed(moved, notes), notes)


__all__ = ["compared_sides", "line_nouns", "heights_as_sizes", "comparisons", "rephrase"]
