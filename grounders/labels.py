"""Labels are names: find where an instruction names an object by the text printed on it.

A scene object's `label` ("6", "adidas", "A") is what people call it by: "box 6", "the 7",
"block number twelve", "the adidas block", "the one with the bmw logo", "the block labelled
A", and as a landmark, "left of the 8". `mark_labels(text, scene)` rewrites each such
mention as "the label_<id> <noun>", a token the ADCG search grounds to that one object
(search.py) and every other reader ignores, and notes what it read. Number words
("twelve") read as digits; word labels also match misspelt ("addidas") by rapidfuzz's
ratio. Digit labels, and the letters "a" and "i", need a cue ("box 6", "the 7", "labelled A"),
so that "the 2 blocks" stays a count; any other letter names its label alone ("grab E").
"""

from __future__ import annotations

import re
from dataclasses import dataclass

from rapidfuzz import fuzz

from grounders import lexicon as lx
from world.scene import Scene

TOKEN = re.compile(r"^label_(\d+)$")
FUZZY_MIN = 80  # rapidfuzz ratio (0-100) for a misspelt word label: "addidas" ~ "adidas" is 92
_DETERMINERS = {"the", "a", "an", "that", "this"}
_WORDS = lx.symbol_vocabulary()  # a label that is also a word ("red") needs a cue
_DIGITS = {w: str(n) for w, n in (lx.NUMBER_WORDS | lx.LABEL_NUMBER_WORDS).items() if w not in ("both", "pair")}
_TENS = {w for w, n in lx.LABEL_NUMBER_WORDS.items() if n >= 20}
# "move the mug one block to my left": a number before a distance unit and its direction is a count.
_DISTANCE_NEXT = {"left", "right", "to", "toward", "towards", "away", "closer", "nearer", "close", "near", "further", "farther", "more",
                  "back", "backward", "backwards", "forward", "forwards", "over", "from", "up", "down", "on", "at"}
_AFTER_A_LABEL = {"and", "or", "then", "please", "pls"} | set(lx.KIND_WORDS) | {t[0] for t in lx.LABEL_AFTER}


@dataclass(frozen=True)
class Marked:
    text: str
    notes: tuple[str, ...] = ()
    named: tuple[int, ...] = ()  # the ids named by label, in order


def _label_words(label: str) -> tuple[str, ...]:
    return tuple(re.findall(r"[a-z0-9#]+", label.lower()))


def _possessive(word: str, label: str) -> bool:
    """'dads' / "dad's" for the label 'dad' ("dad's mug": the mug with 'dad' on it)."""
    return label.isalpha() and len(label) >= 2 and word in (label + "s", label + "'s")


def _match(words: list[str], i: int, label: tuple[str, ...]) -> tuple[int, bool]:
    """(length, fuzzy) of `label` matching words[i:], or (0, False)."""
    k = len(label)
    said = words[i:i + k]
    if len(said) < k:
        return 0, False
    if k == 1 and label[0].isdigit() and said[0] in _TENS and i + 1 < len(words) and words[i + 1] in _DIGITS:
        if str(int(_DIGITS[said[0]]) + int(_DIGITS[words[i + 1]])) == label[0]:  # "twenty one"
            return 2, False
    if said == ["a"] and words[i + 1:i + 2] and words[i + 1] not in _AFTER_A_LABEL:
        return 0, False  # "marked with a 6": the article, not the label 'A'
    if said == ["i"] and words[i + 1:i + 2] and words[i + 1] not in _AFTER_A_LABEL:
        return 0, False  # "the one I want": the pronoun, not the label 'I'
    if [(_DIGITS.get(w, w)) for w in said] == list(label):
        return k, False
    if k == 1 and _possessive(said[0], label[0]):
        return 1, False
    if k == 1 and label[0].isalpha() and len(label[0]) >= 4 and said[0][:1] == label[0][:1] \
            and said[0] not in _WORDS and fuzz.ratio(said[0], label[0]) >= FUZZY_MIN:
        return 1, True
    return 0, False


# One letter that is no word of its own ("grab E", "behind B", "except D and F") names its label
# without a cue; "a" and "i" are words ("a block", "or I").
_WORD_LETTERS = {"a", "i"}
_LANDMARK_BEFORE = {w for w in lx.RELATION_WORDS if "_" not in w} | {"front", "left", "right", "under", "below", "beneath",
                                                                     "underneath", "from", "past", "beyond"}


# A number said before these counts: "the four high stack", "the three-long row", "the two of them"
_COUNTED_AS = frozenset("high tall long wide deep across storeys stories levels tiers layers".split())


def _needs_cue(label: tuple[str, ...]) -> bool:
    """A digit, a number word or a two-letter label could be a count or a word: only with a cue."""
    if len(label) == 1 and len(label[0]) == 1 and label[0].isalpha():
        return label[0] in _WORD_LETTERS or label[0] in _WORDS
    return len(label) == 1 and (label[0].isdigit() or len(label[0]) <= 2 or label[0] in _WORDS)


def mark_labels(text: str, scene: Scene) -> Marked:
    """`text` with every label mention rewritten as 'the label_<id> <noun>' (module docstring)."""
    labels = [(o.id, _label_words(o.label)) for o in scene.objects if o.label and _label_words(o.label)]
    if not labels:
        return Marked(text)
    words = text.split()
    out: list[str] = []
    notes: list[str] = []
    named: list[int] = []
    i = 0
    while i < len(words):
        hit = None
        for oid, label in labels:
            k, fuzzy = _match(words, i, label)
            if k:
                hit = (oid, label, k, fuzzy)
                break
        if hit is None:
            out.append(words[i])
            i += 1
            continue
        oid, label, k, fuzzy = hit
        end = i + k
        after = words[end] if end < len(words) else None
        # What stands before the label in the output: a number noun, a kind noun, a cue, a determiner.
        noun = None
        cued = False
        said_determiner = bool(out) and out[-1] in _DETERMINERS
        if out and out[-1] in lx.LABEL_NUMBER_NOUNS:
            out.pop()
            cued = True
        found = True
        while found:  # "marked with a 7": two cues
            found = False
            for cue in lx.LABEL_CUES:
                if tuple(out[-len(cue):]) == cue and len(out) > len(cue):
                    del out[-len(cue):]
                    cued = found = True
                    break
        if out and (out[-1] in lx.KIND_WORDS or out[-1] in lx.GENERIC_NOUNS) and out[-1] not in lx.PLURAL_NOUNS:
            noun = out.pop()
            cued = True
        if noun is None and len(out) >= 2 and out[-1] == "of" and out[-2] in lx.KIND_WORDS \
                and out[-2] not in lx.PLURAL_NOUNS:
            out.pop()  # "the can of coke": the can with 'coke' on it
            noun = out.pop()
            cued = True
        if not cued and words[i:end] == ["one"]:  # "the one at the bottom", "the one block that ...": a pronoun
            if after not in lx.KIND_WORDS and after not in lx.GENERIC_NOUNS:  # "the one block": the only block
                out.append(words[i])
            i = end
            continue
        if out and out[-1] in _DETERMINERS:
            out.pop()
            cued = True
        if end == len(words) and out and out[-1] in _LANDMARK_BEFORE and label[0] in _WORD_LETTERS:
            cued = True  # "the one behind the one behind A": a letter ending the line after its relation is no article
        # "the red 8", "that big blue 3": a determiner and the object's own colour or size words cue the label
        said_of = next((j for j in (1, 2) if len(out) > j and out[-j - 1] in _DETERMINERS
                        and all(w in lx.COLOR_WORDS or w in lx.SIZE_WORDS for w in out[-j:])), None)
        if said_of is not None and after not in lx.NUMBER_WORDS and not (after or "").isdigit():
            cued = True
        plural_after = after in lx.PLURAL_NOUNS or after in _COUNTED_AS or (
            after == "of" and end + 1 < len(words) and words[end + 1].strip(",.;:!?") in ("them", "those", "these", "us"))
        if after in lx.KIND_WORDS and not plural_after and label[0].isdigit():
            cued = True  # "grab 7 block": a count would take a plural, so the 7 names it
        distance = (label[0].isdigit() and after in lx.DISTANCE_UNITS and not said_determiner
                    and end + 1 < len(words) and words[end + 1] in _DISTANCE_NEXT)
        if not cued and _needs_cue(label) or (plural_after and label[0].isdigit()) or distance:
            out.extend(words[i:end] if noun is None else [noun, *words[i:end]])
            i = end
            continue
        for tail in lx.LABEL_AFTER:
            if tail == ("one",) and end + 1 < len(words) and words[end + 1] in lx.DISTANCE_UNITS:
                continue  # "block 6 one space left": the count of a distance
            if tuple(words[end:end + len(tail)]) == tail:
                end += len(tail)
                break
        if noun is None and end < len(words) and words[end] in lx.KIND_WORDS and words[end] not in lx.PLURAL_NOUNS:
            noun = words[end]
            end += 1
        # "the red 9 block": the colour stays inside its noun phrase, so no second article
        det = [] if out and (out[-1] in lx.COLOR_WORDS or out[-1] in lx.SIZE_WORDS) else ["the"]
        out.extend(det + [f"label_{oid}"] + ([noun] if noun else []))
        said = " ".join(words[i:i + k])
        notes.append(f"read '{said}' as the label of object {oid} ('{' '.join(label)}'"
                     + (", spelt differently)" if fuzzy else ")"))
        named.append(oid)
        i = end
    return Marked(" ".join(out), tuple(notes), tuple(named))


def named_ids(words) -> set[int]:
    """The object ids that label tokens among `words` name."""
    return {int(m.group(1)) for w in words if (m := TOKEN.match(w))}


def unmark(text: str, scene: Scene) -> str:
    """`text` with each label token shown as the label people read ("the label_3 block" -> "the 'adidas' block")."""
    def said(m: re.Match) -> str:
        oid = int(m.group(1))
        obj = next((o for o in scene.objects if o.id == oid), None)
        return f"'{obj.label}'" if obj is not None and obj.label else m.group(0)
    return re.sub(r"\blabel[_ ](\d+)\b", said, text)  # phrase texts show the token as "label 3"


def label_name(obj) -> str | None:
    """How a question names a labelled object: 'block 6' for a number, 'the adidas block' for a word."""
    if not obj.label:
        return None
    kind = "teddy bear" if obj.kind == "teddy" else obj.kind
    label = obj.label.strip()
    return f"{kind} {label}" if len(label) <= 2 or label.isdigit() else f"the {label} {kind}"


__all__ = ["Marked", "mark_labels", "named_ids", "unmark", "label_name", "TOKEN", "FUZZY_MIN"]
