"""A command as a plan: the words of one utterance read as a list of steps.

`parse_plan(text)` returns the steps of a compound, quantified or collective command, or
None when the words are one plain command (chatbot/dialog/intent.py's `parse_command` then
reads them as before). It reads:

- sequences: "A and B", "A, then B", "A and then B", "A; after that B", "A and the duck next to
  the mug" (the second clause borrows the first one's verb);
- quantifiers: "all / every / each / both / the two / the three ... / the rest" make a step's
  target a set (`Step.plural`; `Step.count` when a number was said);
- collective goals: "stack the red blocks", "make a tower of the three green blocks", "put the
  blocks in a row along the front", "line up the mugs";
- "swap A and B", "do the same with X" ("do that again with X", "repeat that with X", "and X",
  "now X as well"), "put X back (where it was)", "hand me X" / "give it to me", "put it down near
  me" / "toward me", and verbless terse clauses ("orange on purple");
- a row as the destination ("move the duck to the back row": relation "end", its end), and digit
  labels as names ("put the 7 on the 3", "put 2 and then 4 on 6", "blocks 1 and 3" with blocks
  labelled so: `parse_plan(text, labels)`);
- "take the top two off (the left tower) and put them both on X" (`Step.top_n`), "take the green one off
  the red one" (`Step.other`: the landmark, used when the words fit several), a stack built "from left to
  right" (`Step.sweep`), "each block in the front row on the block behind it" (`Step.each_on`: a landmark
  per member), "put X over there" (where the last move went), and notes that change nothing ("..., with
  the green one lowest", "both flat on the table", "right next to").

Only words are read here; grounding and acting are chatbot/dialog/plans.py's job. Number labels are
read first by chatbot/dialog/step_labels.py. The file is long because each clause pattern sits beside
the branch of `_step_of` that builds its step; the rewrites that need no step are in step_forms.py.
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from dataclasses import dataclass, replace

from chatbot.dialog import remarks, step_forms
from chatbot.dialog.intent import PRONOUNS, Command, normalise, parse_command
from chatbot.dialog.step_labels import PLURAL_NOUN, label_numbers

STEP_KINDS = ("move", "pick", "put_back", "swap", "stack", "row", "same", "give", "put_down")
NUMBER_WORDS = {"two": 2, "three": 3, "four": 4, "five": 5, "six": 6, "2": 2, "3": 3, "4": 4, "5": 5, "6": 6}

_THEN = re.compile(r"\s*(?:[,;.]\s*|\s)(?:and\s+)?(?:then|after\s+that|afterwards|finally)\b[\s,]*|\s*;\s*|\.\s+", re.I)
_VERB = r"(?:pick\s+up|pick|grab|take|get|lift|put|place|move|set|stack|lay|drop|stick|pop|swap|switch|give|hand|pass|" \
        r"bring|line\s+up|make|build|return|point|show|pile)"
_AND_VERB = re.compile(rf"\s*,?\s+and\s+(?=(?:(?:also|just|simply|then)\s+)?{_VERB}\b)|\s*,\s+(?={_VERB}\b)", re.I)
_QUANT = re.compile(r"^(?:(?P<all>all(?:\s+of)?|every|each(?:\s+of)?|both(?:\s+of)?)\s+(?:the\s+|my\s+)?"
                    r"|the\s+(?P<n>two|three|four|five|six)\s+|(?:the\s+)?(?:other\s+)?(?P<d>[2-6])\s+"
                    r"|the\s+rest(?:\s+of)?\s*(?:the\s+)?|the\s+other\s+(?P<o>two|three|four|2|3|4)\s+)", re.I)
_SWAP = re.compile(r"^(?:swap|switch|exchange)\s+(?:the\s+places\s+of\s+)?(?P<a>.+?)\s+(?:and|with|for)\s+(?P<b>.+)$", re.I)
_SWAP_PLURAL = re.compile(r"^(?:swap|switch|exchange)\s+(?:the\s+places\s+of\s+|round\s+|around\s+)?"
                          r"(?P<a>(?:the\s+|these\s+|those\s+)?(?:two|2|both)\s+.+?)(?:\s+(?:round|around|over))?$", re.I)
_SAME = re.compile(r"^(?:(?:now\s+)?(?:do|doing)\s+(?:the\s+same(?:\s+thing)?|(?:that|it|this)(?:\s+(?:again|too|as\s+well))?)"
                   r"(?:\s+again)?(?:\s+but)?\s+(?:with|for|to|on|using)"
                   r"|(?:and\s+)?(?:the\s+)?same(?:\s+thing)?(?:\s+again)?(?:\s+but)?\s+(?:with|for|to)"
                   r"|repeat(?:\s+(?:that|it|this))?(?:\s+again)?(?:\s+but)?\s+(?:with|for|on|using)"
                   r"|again\s+(?:with|for))\s+(?P<obj>.+)$"
                   r"|^(?:and\s+)?(?P<obj2>.+?)\s+(?:too|as\s+well|also)$", re.I)
# "and the fanta", "now the red one": a noun phrase alone after a command is that command again on it
_AND_ALSO = re.compile(r"^\s*(?:and|now|and\s+now|next|then|and\s+then)\s*,?\s+(?P<obj>(?:the|a|an|block|box|number)\s.+)$",
                       re.I)
_STACK = re.compile(r"^(?:stack(?:\s+up)?|pile(?:\s+up)?)\s+(?P<obj>.+?)(?:\s+(?:into|in|as)\s+(?:a\s+)?(?:tower|stack|pile))?"
                    r"(?:\s+on\s+top\s+of\s+(?:each\s+other|one\s+another))?(?P<order>\s*[,:;]\s*.*\bat\s+(?:the\s+)?(?:bottom|top))?$"
                    r"|^(?:make|build)\s+(?:a\s+)?(?:tower|stack|pile)\s+(?:of|from|with|out\s+of)\s+(?P<obj2>.+?)"
                    r"(?P<order2>\s*[,:;]\s*.*\bat\s+(?:the\s+)?(?:bottom|top).*)?$"
                    r"|^(?P<obj3>.+?)\s+on\s+top\s+of\s+(?:each\s+other|one\s+another)(?P<order3>\s*[,:;]\s*.*\bat\s+(?:the\s+)?(?:bottom|top))?$",
                    re.I)
_ROW = re.compile(r"^(?:put|place|set|arrange|move|lay)\s+(?P<obj>.+?)\s+in\s+(?:a\s+)?(?:row|line)"
                  r"(?:\s+(?:along|at|on|in)\s+(?:the\s+)?(?P<region>front|back|left|right|middle|near\s+side|far\s+side)"
                  r"(?:\s+(?:edge|side))?(?:\s+of\s+the\s+table)?)?$"
                  r"|^line\s+up\s+(?P<obj2>.+?)(?:\s+(?:along|at|on|in)\s+(?:the\s+)?(?P<region2>front|back|left|right|middle))?$"
                  r"|^line\s+(?P<obj3>.+?)\s+up(?:\s+(?:along|at|on|in|across)\s+(?:the\s+)?(?P<region3>front|back|left|right|"
                  r"middle|near\s+side|far\s+side)(?:\s+(?:edge|side))?(?:\s+of\s+the\s+table)?)?$", re.I)
_ROW_REL = r"(?P<rel>behind|in\s+front\s+of|(?:to|on)\s+the\s+(?:left|right)(?:\s+side)?\s+of|left\s+of|right\s+of)"
_ROW_BY = re.compile(r"^(?:line\s+(?P<obj>.+?)\s+up|line\s+up\s+(?P<obj2>.+?)|(?:put|place|set|arrange|lay)\s+"
                     r"(?P<obj3>.+?)\s+in\s+(?:a\s+)?(?:row|line))\s+" + _ROW_REL + r"\s+(?P<land>.+)$", re.I)
_BACK = re.compile(r"^(?:put|place|set|move)\s+(?P<obj>.*?)\s*\bback(?:\s+(?:where|were)\s+(?:it|they)\s+(?:was|were|came\s+from)"
                   r"|\s+in\s+(?:its|their)\s+(?:old\s+)?(?:place|spot))?$|^return\s+(?P<obj2>.+?)(?:\s+to\s+where\s+it\s+was)?$",
                   re.I)
_GIVE = re.compile(r"^(?:(?:can|could|would|will)\s+you\s+)?(?:hand|pass|give|bring)\s+me\s+(?P<obj>.+)$|^(?:give|hand|pass|bring)\s+(?P<obj2>.+?)\s+(?:to|over\s+to)\s+me$"
                   r"|^(?:bring|fetch|carry)\s+(?P<obj3>.+?)\s+(?:over(?:\s+here)?|here|this\s+way)$", re.I)
_NEAR_ME = re.compile(r"^(?P<head>.+?)\s+(?:(?:down\s+)?(?:near|close\s+to|next\s+to|by|toward|towards|over\s+to|in\s+front\s+of)\s+me"
                      r"|(?:down\s+)?on\s+my\s+side)$", re.I)
# how several are to stand where they go ("both teddies side by side, close to me"): a note on the place
_TOGETHER = re.compile(r"[\s,]+(?:(?:all\s+|both\s+)?(?:side\s+by\s+side|together|next\s+to\s+(?:each\s+other|one\s+another)|"
                       r"beside\s+(?:each\s+other|one\s+another)))$", re.I)
_TAKE_OFF = re.compile(r"^(?:take|lift|get|pick|grab|remove)\s+(?P<obj>.+?)\s+off(?:(?:\s+of)?\s+(?P<from>.+))?$", re.I)
_WHERE_WAS = re.compile(r"^(?:put|place|move|set|drop|lay|stand|slide|shift|stick|pop)\s+(?P<obj>.+?)\s+(?:back\s+)?(?:(?:in|into|to|at)\s+the\s+(?:same\s+)?(?:spot|place|position|space)\s+|to\s+)?where\s+(?P<other>.+?)\s+"
                        r"(?:was|were|used\s+to\s+be|stood|had\s+been)(?P<start>\s+at\s+the\s+(?:start|beginning))?"
                        r"(?:\s+before)?$", re.I)
_END_OF = re.compile(r"^(?:put|place|move|set|add)\s+(?P<obj>(?:(?!\s(?:on|onto)\s+(?:top\s+of\s+)?(?:the|a|that|this)\s+"
                     r"(?!left\b|right\b|table\b)).)+?)\s+(?:at|on|to|onto)\s+the\s+(?:(?P<side>left|right|near|far|front|"
                     r"back|other)\s+)?end\s+of\s+(?P<row>(?:(?!\s(?:on|onto|into|in|next\s+to|beside|behind)\s).)+)$", re.I)
_ON_TOP = re.compile(r"\s+on\s+(?:the\s+(?:very\s+)?)?top(?:\s+of\s+(?:the\s+)?(?:tower|stack|pile|them))?$", re.I)
_COURTESY = re.compile(r"^(?:(?:thanks|thank\s+you|cheers|lovely|great|cool|perfect|nice|good|ok(?:ay)?|(?:hi|hey|hello)(?:\s+there)?|now|"
                       # an all-clear said as a sentence: "it's ok, ...", "that's fine.", "is alright then -"
                       r"(?:(?:it|that)(?:'?s|\s+is)|is)\s+(?:all\s+)?(?:ok(?:ay)?|fine|alright|all\s+right|good)(?:\s+then)?|"
                       r"so|and|also|alright|finally|lastly|sorry|oops|my\s+(?:mistake|bad)|actually|nope|hmm+|wait|please|pls|yo|"
                       r"first(?:ly|\s+of\s+all)?|secondly|to\s+(?:start|begin)(?:\s+with)?|"
                       r"(?:(?:one|the)\s+)?(?:last|final|next)\s+(?:thing|bit|job|step)|one\s+more\s+thing|"
                       # a change of mind or a laugh before the command: "hmm no, ...", "lol jk ...", "oh no, I've
                       # changed my mind, ...", "on second thought ..."
                       r"no|nah|lol|haha+|jk|just\s+kidding|oh(?:\s+no)?|scratch\s+that|on\s+second\s+thoughts?|"
                       r"(?:i've|i\s+have|i)\s+changed\s+my\s+mind|change\s+of\s+plan)"
                       r"\b[\s,.!:;)(\-]*)+", re.I)
_TRAILING_COURTESY = re.compile(r"(?:[\s,]+(?:please|pls|quick(?:ly)?|thanks|thank\s+you|if\s+you\s+can))+$", re.I)
_VERB_SYNONYMS = re.compile(r"^(?:pop|plonk|chuck|shove|stick|add)\s+", re.I)
_EVERYTHING = re.compile(r"^(?:everything|every\s*thing|all(?:\s+of)?\s+(?:it|that|this)|it\s+all|all|the\s+lot|"
                         r"all\s+the\s+things|everything\s+(?:you|i)\s+(?:moved|touched|changed))$", re.I)
_TRAILING_TOO = re.compile(r"\s+(?:too|as\s+well|also)$", re.I)
_FOR_ME = re.compile(r"\s+for\s+me\b", re.I)
_APART = re.compile(r"^(?:take|break)\s+(?P<obj>.+?)\s+apart\b[\s,]*(?:(?:and\s+)?(?:put\s+)?(?:all\s+of\s+)?(?:them|it)\s+"
                    r"(?:on|onto)\s+the\s+table)?$|^(?:unstack|dismantle)\s+(?P<obj2>.+)$", re.I)
_RELATION_START = re.compile(r"^(?:(?:over|across|back)\s+)?(?:on|onto|into|in|next\s+to|beside|behind|in\s+front\s+of|"
                             r"to\s+the\s+(?:left|right)\s+of|left\s+of|right\s+of|near|by|between|to)\s")
_ARTICLE = re.compile(r"^(?:the|a|an)\s", re.I)
# a clause that borrows the verb before it starts like an object ("... and then the orange one on it"),
# not with a verb the reader does not know ("... and then wiggle the can")
_NP_START = re.compile(r"^(?:the|a|an|this|that|these|those|it|them|both|all|each|every|one|two|three|four|my|your|"
                       r"red|blue|green|yellow|white|black|orange|purple|pink|brown|grey|gray|small|little|big|large|"
                       r"medium|tiny|tall|short|block|\d)\b", re.I)
_ORDER_TOP = re.compile(r"\b(?:large|big|biggest|largest)\b[^,]*\bat\s+the\s+top\b|\b(?:small|smallest|little)\b[^,]*\bat\s+the\s+bottom\b",
                        re.I)


@dataclass(frozen=True)
class Step:
    """One step of a plan.

    `kind`: move (pick and place, `command` holds the relation and destination), pick,
    put_back, swap (`target` and `other`), stack / row (`target` names the set), same
    (the last command again on `target`), give (to the person's edge), put_down.
    `plural`: `target` names a set; `count` the number said ("the three ..."), `rest` for
    "the rest". `largest_on_top`: a stack's order when the words ask for it.
    """

    kind: str
    command: Command
    target: str | None = None
    pronoun: str | None = None
    other: str | None = None
    plural: bool = False
    count: int | None = None
    rest: bool = False
    largest_on_top: bool = False
    region: str | None = None
    order: tuple[str, ...] = ()  # a stack's members bottom first, as said ("the one nearest me at the bottom, then ...")
    top_n: int = 0  # "the top two (blocks) off the left tower": the set is the top N of the tower `target` names
    sweep: str | None = None  # a stack built "from left to right": the side whose object goes on first
    each_on: tuple[str, str] | None = None  # "each block on the block behind it": (the kind, the relation) per member


_PLURAL_PRONOUNS = frozenset({"them", "those", "these", "all of them", "both of them", "both", "them both", "them all",
                              "them two", "all of those", "both of those", "both of these"})


def quantified(phrase: str | None) -> tuple[str | None, bool, int | None, bool]:
    """'all the red blocks' -> ('the red blocks', True, None, False); 'the two mugs' -> ('the mugs', True, 2, False)."""
    if not phrase:
        return phrase, False, None, False
    if phrase in _PLURAL_PRONOUNS:  # "put both on the mug": the ones just named
        return None, True, 2 if "both" in phrase else None, False
    both = _APPOSED_COUNT.search(phrase)
    if both:  # "the rest of the red blocks, both of them": the count said after the set
        body, _, _, rest = quantified(phrase[:both.start()])
        n = (both.group("n") or both.group("n2")).lower()
        return body, True, 2 if n == "both" else NUMBER_WORDS.get(n), rest
    m = _QUANT.match(phrase + " ")
    if m:
        rest_word = phrase[m.end():].strip() if m.end() <= len(phrase) else ""
        n = m.group("n") or m.group("d") or m.group("o")
        is_rest = m.group(0).strip().startswith(("the rest", "other", "the other"))
        if rest_word in ("them", "those", "these", "of them"):
            return None, True, 2 if m.group(0).lower().startswith("both") else None, False
        rest_word = re.sub(r"^(?:the|that|this|those|these|my)\s+", "", rest_word)  # "the rest of that group"
        body = ("the " + rest_word) if rest_word else "the objects"
        if re.match(r"(?:each|every)\b", m.group(0), re.I) and not PLURAL_NOUN.search(_head(body)):
            body = _plural_head(body)  # "each green block next to it": the green blocks, each one moved
        if m.group("all") and m.group("all").startswith("all") and not PLURAL_NOUN.search(rest_word) \
                and rest_word.split()[:1] != ["them"]:
            return phrase, False, None, False  # "each lego on ..." names a plural, "all right" does not
        return body, True, NUMBER_WORDS.get(n.lower()) if n else (2 if m.group(0).lower().startswith("both") else None), \
            is_rest
    if PLURAL_NOUN.search(_head(phrase)) and not re.search(r"\b(?:row|column|tower|stack|group|line|pile)\s+of\b",
                                                            phrase):
        return phrase, True, None, False
    return phrase, False, None, False


_SINGULAR_HEAD = re.compile(r"\b(block|cube|mug|cup|can|bottle|ball|duck|lego|brick|bowl|one|thing|object|item|box|teddy)\b")


def _plural_head(body: str) -> str:
    """'the green block in the row' -> 'the green blocks in the row': the head noun made plural."""
    nouns = list(_SINGULAR_HEAD.finditer(_head(body)))
    if not nouns:
        return body
    m = nouns[-1]  # the last noun of the head is the head noun
    noun = {"box": "boxes", "teddy": "teddies"}.get(m.group(1), m.group(1) + "s")
    return body[:m.start()] + noun + body[m.end():]


_APPOSED_COUNT = re.compile(r",\s*(?:(?:all\s+(?=(?:two|three|four|five|six)\b))?(?P<n>both|all|two|three|four|five|six)(?:\s+of\s+(?:them|those|these))?"
                            r"|the\s+(?P<n2>two|three|four)\s+of\s+(?:them|those))\s*,?$", re.I)
_BREAKS = frozenset("of on in at by to from with near next beside behind left right front between under over above "
                    "below closest nearest farthest that which".split())


def _head(phrase: str) -> str:
    """The words before the first relation word: "the block" of "the block between the two green blocks"."""
    words = phrase.split()
    cut = next((i for i, w in enumerate(words) if i and w in _BREAKS), len(words))
    return " ".join(words[:cut])


def _step_of(clause: str, previous: Step | None) -> Step | None:
    """One clause as a step, or None when it is not one the plan reader knows."""
    c = _tidy(clause)
    if not c:
        return None
    m = _SWAP_PLURAL.match(c)
    if m and not _SWAP.match(c):
        return Step("swap", Command("place", c), target=quantified(m.group("a"))[0] or m.group("a"), plural=True, count=2)
    m = _SWAP.match(c)
    if m:
        a, b = m.group("a").strip(), m.group("b").strip()
        shared = _SHARED_PLACE.search(b)
        if shared and _head(a) == a and _head(b) + shared.group(0) == b and a.split()[-1] in (b.split()[-1 - len(
                shared.group(0).split())], "one"):  # "swap the green block and the yellow block in the back row"
            a = a + shared.group(0)
        return Step("swap", Command("place", c), target=a, other=b)
    m = _SAME.match(c)
    if m:
        obj = (m.group("obj") or m.group("obj2")).strip()
        if obj and not obj.startswith(("put", "move", "place")):
            body, plural, count, rest = quantified(obj)
            return Step("same", Command("place", c), target=body, plural=plural, count=count, rest=rest)
    m = _THERE.match(c)
    if m and parse_command(c).relation is None:  # "put the green block over there": where the last move went
        # ("near there", "in there" name their relation: the plan grounds "there" as the last landmark)
        obj = m.group("obj").strip()
        target, pronoun = (None, obj) if obj in PRONOUNS else (obj, None)
        body, plural, count, rest = quantified(target) if target else (None, obj in ("them", "both"), None, False)
        return Step("same", Command("place", c), target=body, pronoun=pronoun, plural=plural, count=count, rest=rest,
                    region="there")
    m = _APART.match(c)
    if m:
        return Step("row", Command("place", c), target=(m.group("obj") or m.group("obj2")), plural=True, region="apart")
    m = _EACH_ON.match(c)
    if m:  # "put each block in the front row on top of the block right behind it": a landmark per member
        body, _, count, rest = quantified(m.group("obj"))
        body = re.sub(r"^(the\s+(?:\w+\s+){0,3}?)(block|cube|mug|cup|can|bottle|ball|duck|lego|brick|box|one)\b", r"\1\2s",
                      body or "")  # "each yellow block" names them all
        where = re.sub(r"^to\s+the\s+", "", re.sub(r"\s+", " ", m.group("where"))).replace("beside", "next to")
        return Step("move", Command("place", c, target=m.group("obj"), relation="on"), target=body, plural=True,
                    count=count, rest=rest, each_on=(m.group("kind").rstrip("s"), where))
    sweep = _SWEEP.search(c)
    if sweep and re.match(r"^(?:stack|pile)\s", c):  # "stack the front row on the black one, from left to right"
        c = c[:sweep.start()].strip(" ,")
        onto = re.match(r"^(?:stack|pile)(?:\s+up)?\s+(?P<obj>.+?)\s+(?:on|onto)\s+(?:(?:the\s+)?top\s+of\s+)?(?P<base>.+)$",
                        c)
        body, _, count, rest = quantified(onto.group("obj") if onto else re.sub(r"^(?:stack|pile)(?:\s+up)?\s+", "", c))
        return Step("stack", Command("place", c), target=body, plural=True, count=count, rest=rest,
                    other=onto.group("base") if onto else None, sweep=sweep.group("first"))
    m = _STACK.match(c)
    if m and not re.search(r"\s(?:on|onto)\s+(?!top\s+of\s+(?:each|one))", m.group("obj") or m.group("obj3") or " "):
        obj = m.group("obj") or m.group("obj2") or m.group("obj3")
        order = m.group("order") or m.group("order2") or m.group("order3") or ""
        base = _STACK_BASE.match(obj) if m.group("obj2") else None
        if base:  # "make a tower out of the three red blocks on (top of) the big blue one": built on that one
            obj = base.group("members")
        body, _, count, rest = quantified(obj)
        first = re.sub(r"\s+(?:goes\s+|should\s+be\s+|is\s+)?at\s+(?:the\s+)?bottom.*$", "", order.strip(" ,:;"))
        return Step("stack", Command("place", c), target=body, plural=True, count=count, rest=rest,
                    other=base.group("base") if base else None, largest_on_top=bool(_ORDER_TOP.search(order)),
                    order=(first,) if first and re.match(r"^the\s", first) and "bottom" in order else ())
    m = _ROW_BY.match(c)
    if m:  # "line the mugs up behind the two cans": a row beside the landmarks, across their side
        body, _, count, rest = quantified(m.group("obj") or m.group("obj2") or m.group("obj3"))
        rel = re.sub(r"^(?:to\s+the\s+|on\s+the\s+)", "", m.group("rel")).replace(" side of", " of")
        return Step("row", Command("place", c, relation=rel, destination=m.group("land")), target=body, plural=True,
                    count=count, rest=rest, other=m.group("land"))
    m = _ROW.match(c)
    if m:
        obj = m.group("obj") or m.group("obj2") or m.group("obj3")
        region = m.group("region") or m.group("region2") or m.group("region3") or "front"
        body, _, count, rest = quantified(obj)
        return Step("row", Command("place", c), target=body, plural=True, count=count, rest=rest,
                    region=re.sub(r"\s+", " ", region))
    m = _GIVE.match(c)
    if m:
        obj = (m.group("obj") or m.group("obj2") or m.group("obj3")).strip()
        target, pronoun = (None, obj) if obj in PRONOUNS else (obj, None)
        body, plural, count, rest = quantified(target) if target else (None, obj in ("them", "both"), None, False)
        return Step("give", Command("place", c), target=body, pronoun=pronoun, plural=plural, count=count, rest=rest)
    m = _NEAR_ME.match(c)
    if m and re.match(r"^(?:put|place|set|move|lay|bring|drop)\b", m.group("head")):
        head = re.sub(r"^(?:put|place|set|move|lay|bring|drop)\s+", "", m.group("head"))
        head = _TOGETHER.sub("", re.sub(r"\s+(?:down|over)$", "", head.strip(" ,"))).strip(" ,")
        head = re.sub(r"\s+(?:down|over)$", "", head).strip()
        target, pronoun = (None, head) if head in PRONOUNS else (head or None, None)
        body, plural, count, rest = quantified(target) if target else (None, head in ("them", "both"), None, False)
        return Step("give", Command("place", c), target=body, pronoun=pronoun, plural=plural, count=count, rest=rest)
    m = _BACK.match(c)
    if m:
        obj = (m.group("obj") or m.group("obj2") or "").strip()
        if _EVERYTHING.match(obj):  # "put everything back": every object moved so far, each where it was
            return Step("put_back", Command("put_back", c), pronoun="everything", plural=True)
        target, pronoun = (None, obj or "it") if not obj or obj in PRONOUNS else (obj, None)
        body, plural, count, rest = quantified(target)
        plural = plural or pronoun in ("them", "those", "these")
        return Step("put_back", Command("put_back", c), target=body, pronoun=pronoun, plural=plural,
                    count=count if body is None else None)
    m = _END_OF.match(c) or (None if re.match(rf"^{_VERB}\b", c) else _END_OF.match(f"put {c}"))
    if m:  # "(put) the black block at the right end of the row"
        target, pronoun = (None, m.group("obj")) if m.group("obj") in PRONOUNS else (m.group("obj"), None)
        return Step("move", Command("place", c, target=target, pronoun=pronoun, relation="end",
                                    destination=m.group("row")), target=target, pronoun=pronoun, region=m.group("side"))
    m = _WHERE_WAS.match(c) or (None if re.match(rf"^{_VERB}\b", c) else _WHERE_WAS.match(f"put {c}"))
    if m:  # "(put) the black one where it was"
        return Step("move", Command("place", c, target=m.group("obj"), relation="where"), target=m.group("obj"),
                    other=m.group("other"), rest=bool(m.group("start")))
    if re.search(r"\s(?:next\s+to|beside|behind|in\s+front\s+of|left\s+of|right\s+of|near)\s", c):
        c = _FLAT_NOTE.sub("", c)  # "to the right of the tower, both flat on the table": beside it, not stacked
    c = _ON_TOP.sub(" on the tower", c)
    m = _TAKE_OFF.match(c)
    if m:
        return _taken_off(c, m.group("obj"), m.group("from"))
    c = _TRAILING_TOO.sub("", c)
    cmd = parse_command(c)
    if cmd.kind == "unknown" and previous is not None and previous.kind in ("move", "put_back"):
        verb = previous.command.text.split()[0]
        borrowed = parse_command(f"{verb} {c}")
        if borrowed.kind == "place" and borrowed.relation is not None:
            cmd = borrowed
    if cmd.kind == "unknown" and not _ARTICLE.match(c):
        terse = parse_command(f"put {c}")  # "orange on purple", "small yellow on the white block"
        if terse.kind == "place" and terse.relation is not None and (terse.target or terse.pronoun):
            cmd = terse
    if cmd.kind == "unknown" and previous is not None and _RELATION_START.match(c):
        there = parse_command(f"put it {c}")  # "grab the duck, then over to the mug": the one in hand goes there
        if there.kind == "place" and there.relation is not None:
            cmd = there
    if cmd.kind == "unknown" and previous is not None and _NP_START.match(c):
        verb = previous.command.text.split()[0]
        borrowed = parse_command(f"{verb} {c}")  # "put the purple one and then the orange one on ..."
        if borrowed.kind == previous.command.kind and (borrowed.target or borrowed.pronoun):
            cmd = borrowed
    if cmd.kind == "place" and cmd.destination and _ORDER_NOTE.search(cmd.destination):
        # "on the white block, with the green one lowest": the top one taken off goes on first and ends lowest
        cmd = replace(cmd, destination=_ORDER_NOTE.sub("", cmd.destination))
    if cmd.kind == "place" and _joins_line(cmd):  # "move the duck to the back row": onto the row's end
        cmd = replace(cmd, relation="end")
    if cmd.kind == "place":
        body, plural, count, rest = quantified(cmd.target) if cmd.target else (None, cmd.pronoun in ("them", "both"),
                                                                                  None, False)
        return Step("move", cmd, target=body, pronoun=cmd.pronoun, plural=plural, count=count, rest=rest)
    if cmd.kind == "pick":
        body, plural, count, rest = quantified(cmd.target)
        return Step("pick", cmd, target=body, pronoun=cmd.pronoun, plural=plural, count=count, rest=rest)
    if cmd.kind == "put_down":
        return Step("put_down", cmd)
    return None


# "the three red blocks, on top of the big blue one": the members, then the one the tower stands on
# (not "the blocks on the left" / "on the table": a side or the table says where the members are)
_STACK_BASE = re.compile(r"^(?P<members>.+?),?\s+(?:on|onto)\s+(?:(?:the\s+)?top\s+of\s+)?"
                         r"(?P<base>(?:the|a|that|this)\s+(?!(?:left|right|table|front|back|middle|far|near)\b).+)$")
_EACH_ON = re.compile(r"^(?:put|place|set|move|stack)\s+(?P<obj>(?:each|every|all(?:\s+of)?)\s+.+?)\s+(?:on(?:\s+top\s+of)?|onto)"
                      r"\s+(?:the|a)\s+(?P<kind>\w+)\s+(?:(?:right|just|directly|immediately|that'?s|that\s+is|which\s+is)\s+)?"
                      r"(?P<where>behind|in\s+front\s+of|(?:to\s+the\s+)?(?:left|right)\s+of|beside|next\s+to)\s+(?:it|them)$")
# "going from left to right", "working from the front to the back", then maybe "- the leftmost goes on first"
_SWEEP = re.compile(r",?\s*(?:going\s+|working\s+|starting\s+)?from\s+(?:the\s+)?(?P<first>left|right|front|back)"
                    r"(?:\s+side)?\s+to\s+(?:the\s+)?(?:left|right|front|back)(?:\s+side)?(?:\s*[-,;:]+\s*.*)?$")
_FLAT_NOTE = re.compile(r"(?:,\s*(?:both|each|all)\b[^,]*?|,?\s+(?:both\s+|each\s+|all\s+)?(?:flat|standing))\s+on\s+the\s+table"
                        r"(?:\s+itself)?$")
_THERE = re.compile(r"^(?:put|place|set|move|drop|stick)\s+(?P<obj>.+?)(?:\s+(?:down|back))?\s+(?:over\s+)?there(?:\s+too)?$")
_SHARED_PLACE = re.compile(r"\s+(?:in|from|of|on)\s+(?:the|that|this)\s+(?:\w+\s+){0,2}(?:row|line|column|group|pile|tower|stack)$")
_ORDER_NOTE = re.compile(r",?\s+with\s+the\s+(?:\w+\s+){1,3}?(?:(?:ending|ended|winding)\s+up\s+)?(?:lowest|highest|"
                         r"at\s+the\s+(?:bottom|top)|on\s+(?:the\s+)?top|underneath|(?:above|below|over|under)\s+.+)$")
_TOP_N = re.compile(r"^the\s+top\s+(?P<n>two|three|four|five|2|3|4|5)(?:\s+(?:blocks|ones|cubes|objects|things))?$")
_TOWER_WORDS = re.compile(r"\b(?:tower|stack|pile)\b")
EACH_TOWER = "each tower"  # Step.target of "the top block off each tower": every tower's top (plan_slots.py)
_EACH_TOWER = re.compile(r"^(?:each|every|all(?:\s+of)?(?:\s+the)?|both(?:\s+of)?(?:\s+the)?|the\s+(?:two|three|four))\s+"
                         r"(?:towers?|stacks?|piles?)$")
_TOP_ONE = re.compile(r"^the\s+(?:very\s+)?top(?:\s+(?:block|one|cube|piece|thing))?$|^the\s+(?:block|one)\s+on\s+top$")


def _taken_off(c: str, obj: str, from_: str | None) -> Step:
    """'take the top two off (the left tower)': the top N of that tower (of the tower just built when none
    is named); 'take the green block off the red one': `other` is the landmark, which tells the green
    block meant when several are (chatbot/dialog/plan_slots.py)."""
    top = _TOP_N.match(obj)
    if from_ and _EACH_TOWER.match(from_) and (top or _TOP_ONE.match(obj)):  # "the top block off each tower"
        n = NUMBER_WORDS[top.group("n")] if top else 1
        return Step("pick", Command("pick", c, target=obj), target=EACH_TOWER, plural=True, top_n=n)
    tower = from_ if from_ and _TOWER_WORDS.search(from_) else None
    if top and (tower or not from_):
        n = NUMBER_WORDS[top.group("n")]
        return Step("pick", Command("pick", c, target=obj), target=tower, plural=True, count=n, top_n=n)
    other = from_ if from_ and obj not in PRONOUNS and not re.search(r"\btable\b", from_) else None
    bare = re.sub(r"\s+(?:again|once\s+more|back)$", "", obj)
    if bare in PRONOUNS:  # "take it off again": the object just named, as a pronoun
        return Step("pick", Command("pick", c, pronoun=bare), pronoun=bare)
    return Step("pick", Command("pick", c, target=obj), target=obj, other=other)


_LINE_WORDS = frozenset({"row", "line", "column"})
_NOT_MODIFIERS = frozenset(_BREAKS - {"left", "right", "front", "near"}) | {"block", "blocks", "mug", "mugs", "one"}


def _joins_line(cmd: Command) -> bool:
    """The destination is a row itself, said with "in / into / to / onto / at" ("put the duck in the back
    row", "add it to the row of blue blocks"), not an object in it ("on the block in the row")."""
    dest = (cmd.destination or "").strip()
    if cmd.relation not in ("in", "on", "next to") or not dest:
        return False
    words = dest.split()
    at = next((i for i, w in enumerate(words) if w in _LINE_WORDS), None)
    if at is None or words[0] not in ("the", "that", "this") or any(w in _NOT_MODIFIERS for w in words[1:at]):
        return False
    if at + 1 < len(words) and words[at + 1] != "of":
        return False
    said = re.search(r"(?<!next\s)(?<!close\s)\b(?:in|into|to|onto|on|at|join)\s+" + re.escape(dest) + "$", cmd.text)
    return said is not None


def _remark(clause: str) -> bool:
    """A clause before the command that asks nothing of the robot: no verb the plan reader knows, no
    place ("ok Mia, tidy-up time", "right, here we go"), so no step, even as a verbless move."""
    c = _tidy(clause)
    if not c:
        return bool(clause.strip(" ,.;"))  # courtesies alone ("hmm okay.")
    if re.search(rf"\b{_VERB}\b", c) or _step_of(c, None) is not None:
        return False
    put = parse_command(f"put {c}")
    return put.kind != "place" or put.relation is None


def _names_only(phrase: str) -> bool:
    """The words are object names alone ("the fanta", "the red one and the duck"): no verb, no destination."""
    c = normalise(phrase)
    if not c or re.match(rf"^{_VERB}\b", c) or parse_command(c).kind not in ("unknown", "pick"):
        return False
    return parse_command(f"put {c}").relation is None


def _tidy(clause: str) -> str:
    """A clause without courtesies, 'for me', a trailing 'too' ('the little duck in the bowl too' after a
    like command), and with 'pop' / 'plonk' read as 'put'."""
    c = normalise(_TRAILING_COURTESY.sub("", _COURTESY.sub("", normalise(clause))))
    c = re.sub(r",\s*(?:please|pls|thanks)\s*,", ",", c)  # "make a tower of the reds, please, on the blue one"
    c = _FOR_ME.sub("", c)
    c = re.sub(r"\b(it|them|him|her|that\s+one)(\s+(?:up|off|out))?\s+(?:again|once\s+more)\b", r"\1\2", c)  # "pick it up again"
    c = _VERB_SYNONYMS.sub("put ", c)
    c = re.sub(rf"^you\s+(?={_VERB}\b)", "", c)  # "and you put it on the tower": the learner's subject
    c = re.sub(r"^(put|place|set)\s+(?=(?:on|onto|in|into|next\s+to|beside|behind|in\s+front\s+of)\s)", r"\1 it ", c)
    trade = _TRADE_PLACES.match(c)
    if trade:  # "the orange one and the purple one, you change their places": swap them
        c = f"swap {trade.group('pair')}"
    c = re.sub(r"^pile\s+(?!up\b)", "stack ", c)  # "pile them on the white one": stack them on it
    if re.match(r"^(?:stack|pile)\s", c) and _SWEEP.search(c):
        return c.strip(" ,")  # "..., from left to right - the leftmost goes on first": read by _step_of
    m = _WANT.match(c) or _GOES.match(c)
    if m:  # "i want the duck in the bowl", "the big duck goes next to the bottle": a place
        put = f"put {m.group('obj')} {m.group('rest')}" if "rest" in m.groupdict() and m.group("rest") else \
            f"put {m.group('obj')}"
        if parse_command(put).relation is not None:
            c = put
    return step_forms.clause_form(c.strip(" ,"))


_TRADE_PLACES = re.compile(r"^(?P<pair>(?:the|a|an|block|box|number)\s[^,;.]*?\s+and\s+[^,;.:]+?)\s*[,:]?\s*-*\s*(?:(?:you|please|can\s+you|could\s+you)\s+)?(?:change|swap|switch|"
                           r"exchange|trade)\s+(?:(?:their|the)\s+)?(?:places|place|spots|positions|sides)(?:\s+(?:round|over|around))?$")
_WANT = re.compile(r"^(?:i\s*(?:want|need|would\s+like|'d\s+like|'d\s+love|would\s+love)|let'?s\s+(?:have|put|get))\s+(?P<obj>.+)$",
                   re.I)
_GOES = re.compile(r"^(?P<obj>.+?)\s+(?:goes|go|should\s+go|needs\s+to\s+go|has\s+to\s+go|can\s+go|must\s+go|belongs)"
                   r"\s+(?P<rest>(?:on|in|into|onto|next|beside|near|by|behind|left|right|to|at|between|in\s+front)\b.*)$",
                   re.I)


def _split_objects(step: Step) -> list[Step]:
    """'put the orange ball and the green ball in the bowl': one move per object, the same destination."""
    if step.kind not in ("move", "put_back", "same", "give") or not step.target or " and " not in step.target:
        return [step]
    if step.command.relation == "between":
        return [step]
    parts = [p.strip() for p in re.split(r"\s*,\s*|\s+and\s+", step.target) if p.strip()]
    if len(parts) < 2 or any(p in ("the", "a") for p in parts):
        return [step]
    parts = step_forms.shared_noun(parts)  # "the red and the blue mug": a mug each
    return [replace(step, target=quantified(p)[0], command=replace(step.command, target=p), plural=quantified(p)[1])
            for p in parts]


def parse_plan(text: str, labels: Iterable[str] = ()) -> list[Step] | None:
    """The steps of `text` when it is more than one plain command, else None. `labels`: the labels
    printed on the table's objects, names rather than counts."""
    said = label_numbers(text, labels)
    text = step_forms.where_it_goes(said)
    also = _AND_ALSO.match(text.strip().lower().rstrip(".!?"))
    if also and not also.group("obj").startswith("the same") and _names_only(also.group("obj")):
        obj = _TRAILING_TOO.sub("", normalise(also.group("obj")))
        return _split_objects(Step("same", Command("place", f"the same with {obj}"), target=obj))
    norm = normalise(re.sub(r"(?<=\w)[!?]+(?=\s)", ",", remarks.exclamation_lead(text)))
    lead = _LEAD.match(norm)  # "let's tidy up - both red blocks go in the bowl", "and the two legos: stack ..."
    if lead and _remark(lead.group("head")) and not re.search(r"\b(?:it|them|him|her|its|their)\b", lead.group("rest")):
        norm = step_forms.where_it_goes(lead.group("rest"))
    cut = _THEN.search(norm)
    while cut and norm[cut.end():].strip() and _remark(norm[:cut.start()]) and not _NP_START.match(_tidy(norm[:cut.start()])):
        norm = step_forms.where_it_goes(norm[cut.end():])  # "ok Mia, tidy-up time. robot, put ...": names are no remark
        cut = _THEN.search(norm)
    norm = step_forms.reword(_dislocated(norm))
    if not norm:
        return None
    tidied = _tidy(norm)
    if tidied.startswith("swap ") and not re.match(r"^(?:swap|switch|exchange)\s", norm):
        norm = tidied  # "the mug and the duck, swap their places": read whole, before the comma splits it
    stacked = _ordered_stack(norm)
    if stacked is not None:
        return [stacked]
    clauses = [c for c in _THEN.split(norm) if c and c.strip(" ,")]
    split: list[str] = []
    for c in clauses:
        split.extend(s for s in _AND_VERB.split(c) if s.strip(" ,"))
    steps: list[Step] = []
    split = _joined_places([c for c in split if _tidy(c)])
    while len(split) > 1 and remarks.is_remark(split[-1]):
        split.pop()  # "..., then the yellow one on top. basically a 3-high tower", "... MOVE IT!", "thank you"
    if not split:
        return None
    for clause in split:
        got = _clause_steps(clause, steps[-1] if steps else None)
        if got is None and (len(split) > 1 or _GOES_ON.match(text.strip()) or _NP_COMMA_PLACE.match(_tidy(clause))) \
                and _ARTICLE.match(_tidy(clause)):
            # "and the green ball in the black bowl" after a command: a verbless place goes on with a move
            # "the duck on the mug, then ...": in a sequence a verbless clause with a destination is a move
            placed = _clause_steps(f"put {_tidy(clause)}", steps[-1] if steps else None)
            if placed and all(s.kind == "move" and s.command.relation and (len(split) > 1 or s.command.destination)
                              for s in placed):
                got = placed
        if got is None and steps and steps[-1].kind == "swap" and _ARTICLE.match(_tidy(clause)):
            again = _clause_steps(f"swap {_tidy(clause)}", steps[-1])  # "swap A and B, then C and D"
            got = again if again and all(s.kind == "swap" and s.other for s in again) else None
        if got is None and steps and steps[-1].kind == "stack" and steps[-1].order and re.match(r"^the\s", _tidy(clause)):
            steps[-1] = replace(steps[-1], order=steps[-1].order + (re.sub(r"\s+(?:on\s+top|at\s+the\s+top)$", "",
                                                                          _tidy(clause)),))
            continue
        if got is None:
            return None if len(split) == 1 else [] if not steps else steps + [Step("unknown", Command("unknown", clause))]
        steps.extend(got)
    # "put the yellow ball in the bowl, and then the orange ball as well": "as well" repeats the step before it
    for i in range(1, len(steps)):
        s, before = steps[i], steps[i - 1]
        if s.kind == "same" and s.region is None and before.kind in ("move", "put_back", "give") and \
                (before.target is not None or before.pronoun is not None):
            again = replace(before.command, target=s.target, pronoun=s.pronoun)
            steps[i] = replace(before, command=again, target=s.target, pronoun=s.pronoun, plural=s.plural,
                               count=s.count, rest=s.rest)
    # "bring the ball over and put it down near me": carried first, the place said next is where it goes
    for i in range(len(steps) - 1):
        if steps[i].kind == "give" and not steps[i].plural and steps[i + 1].pronoun in ("it", "that", "that one") \
                and steps[i + 1].kind in ("give", "move", "put_down"):
            steps[i] = replace(steps[i], kind="pick", command=replace(steps[i].command, kind="pick"))
    # "put the purple one and then the orange one on the other tower": the last destination serves all
    for i in range(len(steps) - 2, -1, -1):
        s, nxt = steps[i], steps[i + 1]
        if s.kind == "move" and s.command.relation is None and nxt.kind == "move" and nxt.command.relation:
            cmd = nxt.command
            steps[i] = replace(s, command=replace(s.command, relation=cmd.relation, destination=cmd.destination,
                                                  region=cmd.region, region_frame=cmd.region_frame))
    if len(steps) == 1 and steps[0].kind in ("move", "pick", "put_down") and not steps[0].plural:
        plain, mine = parse_command(said), steps[0].command
        if steps[0].kind == "move" and re.search(r"\b(?:tower|stack|pile|group|cluster|bunch)\b", mine.destination or ""):
            return steps  # "on the tower": on its top block (chatbot/dialog/towers.py)
        if steps[0].kind == "move" and mine.relation in _BY_MANY and quantified(mine.destination)[1]:
            return steps  # "next to the green ones": by several (chatbot/dialog/plan_slots.py, plural_landmark)
        if _TRAILING_TOO.search(normalise(text)) and steps[0].kind == "move":
            return steps
        if (plain.kind, plain.target, plain.relation, plain.destination) == (mine.kind, mine.target, mine.relation,
                                                                             mine.destination):
            return None  # one plain command: intent.py's reading stands
    if len(steps) == 1 and steps[0].kind == "put_back" and not steps[0].plural:
        if parse_command(text).kind == "put_back":
            return None  # "put it back", "put the duck back": the put_back handler decides
    return steps


_LEAD = re.compile(r"^(?P<head>.+?)(?:\s+[-\u2013\u2014]+\s+|:\s+)(?P<rest>\S.*)$")  # words, then a dash or a colon
_GOES_ON = re.compile(r"^(?:and|now|then|next|also|finally|lastly)\b", re.I)  # said as the continuation of the command before
# "the orange block, right behind the yellow one": an object, a comma, then where it goes
_NP_COMMA_PLACE = re.compile(r"^(?:the|a|an)\s.+,\s*(?:(?:right|just|directly|immediately)\s+)?(?:on|onto|into|in|next\s+to|"
                             r"beside|behind|in\s+front\s+of|to\s+the\s+(?:left|right)\s+of|left\s+of|right\s+of|near|by|"
                             r"between)\s", re.I)
_LISTED = re.compile(r",|\sand\s")
_BY_MANY = ("on", "in", "next to", "left of", "right of", "in front of", "behind")


_DISLOCATED = re.compile(r"^(?:(?:and|now|then|next|also|ok(?:ay)?)\s+)*(?P<np>(?:the|a|an|that|this|those|these)\s[^,;:]+?)"
                         r"\s*(?:,|\s-+)\s*(?P<rest>[^,].*\b(?:it|them)\b.*)$")


def _dislocated(norm: str) -> str:
    """'the green ball, would you bring it over and put it down near me' -> 'bring the green ball over and put
    it down near me': an object named first, then the command about it with a pronoun for it."""
    m = _DISLOCATED.match(norm)
    if not m or not _names_only(m.group("np")) or re.match(r"(?:and|then|after|so|but)\b", m.group("rest")):
        return norm  # "the one at the back, and then put the yellow block on it": an answer, then a command
    rest = normalise(m.group("rest"))
    if not re.match(rf"^(?:{_VERB}|line)\b", rest):
        return norm
    return re.sub(r"\b(?:it|them)\b", m.group("np").strip(), rest, count=1)


def _joined_places(clauses: list[str]) -> list[str]:
    """'the red block at the right end of the back row. on the tower.': an object said alone, then where
    it goes said alone, are one verbless move."""
    out: list[str] = []
    for c in clauses:
        if out and _RELATION_START.match(_tidy(c) + " ") and _ARTICLE.match(_tidy(out[-1])) and _names_only(out[-1]):
            out[-1] = f"put {_tidy(out[-1])} {_tidy(c)}"
            continue
        out.append(c)
    return out


def _ordered_stack(norm: str) -> Step | None:
    """'stack the cups with the white one at the bottom, then ...': a stack step whose levels are said."""
    tidy = _tidy(norm)
    got = step_forms.ordered_stack(tidy)
    if got is None:
        return None
    members, levels, base = got
    body, plural, count, rest = quantified(members)
    listed = bool(_LISTED.search(members))
    if not (plural or listed) or (base and base.strip() in PRONOUNS):
        return None
    if listed:  # "a, b and c, a at the bottom": the levels said, then the members not yet said
        named = tuple(_one_of(step_forms.named(p)) for p in re.split(r"\s*,\s*(?:and\s+)?|\s+and\s+", members) if p.strip())
        said = {_level_key(p) for p in levels}
        unsaid = tuple(p for p in named if _level_key(p) not in said)
        # "..., black at the bottom, pink on top": the ones not said go between the bottom and the top
        on_top = len(levels) > 1 and re.search(r"\b(?:on\s+(?:the\s+)?top|at\s+the\s+top|last)\s*$", tidy)
        levels = levels[:-1] + unsaid + levels[-1:] if on_top else levels + unsaid
    return Step("stack", Command("place", tidy), target=None if listed else body, plural=True,
                count=None if listed else count, rest=rest, order=levels, other=base)


def _level_key(level: str) -> str:
    """The word a stack level is told by ("the white one", "the white", "the white blocks": "white")."""
    key = re.sub(r"^(?:the|a|an)\s+", "", level.strip())
    return re.sub(r"(?<=\w)\s+(?:ones?|blocks?|cubes?|boxes|box)$", "", key)


def _one_of(member: str) -> str:
    """One member of a listed set ("the pink ones" -> "the pink", "the green blocks" -> "the green block")."""
    member = re.sub(r"(?<=\w)\s+ones$", "", member)
    return re.sub(r"^(the\s+\w+\s+\w{2,}?[^s])s$", r"\1", member)


_AND_TOO = re.compile(r"^(?P<left>.+?),?\s+and\s+(?P<right>(?:the|a|an|both|all)\s+.+?)\s+(?:as\s+well|too|also)$")


def _clause_steps(clause: str, previous: Step | None) -> list[Step] | None:
    """A clause's steps. "the white mug next to the red mug and the duck next to the blue mug" splits at
    an "and" where both sides are whole places (the right one borrowing the verb); "the orange ball and
    the green ball in the bowl" is one destination for two objects."""
    m = _AND_TOO.match(clause)
    if m:  # "put the cans back, and the bottle as well": the object borrows the whole step
        first = _clause_steps(m.group("left"), previous)
        if first and first[-1].kind in ("put_back", "give", "move") and (first[-1].target is not None or first[-1].plural):
            body, plural, count, rest = quantified(m.group("right"))
            again = replace(first[-1].command, target=body, pronoun=None)
            return first + [replace(first[-1], command=again, target=body, pronoun=None, plural=plural, count=count,
                                    rest=rest)]
    swap = re.match(r"^(?:swap|switch|exchange)\s", _tidy(clause))  # "swap A and B": the "and" is the pair's
    if swap:  # "swap 1 with 4, and 2 with 3": a second pair after a comma is a second swap
        pairs = _swap_pairs(clause, previous)
        if pairs:
            return pairs
    # "orange on the blue one, black on the orange": a comma between two whole places splits as "and" does
    for m in re.finditer(r"\s*,\s*(?:and\s+)?|\s+and\s+", clause if not swap else ""):
        left, right = clause[:m.start()], clause[m.end():]
        if "," in m.group(0) and any(note.match(clause[m.start():]) for note in (_SWEEP, _FLAT_NOTE, _ORDER_NOTE)):
            continue  # ", from left to right", ", all flat on the table", ", with the green one lowest": notes
        if "," in m.group(0) and (_RELATION_START.match(right) or re.match(r"^(?:with|without|on\s+(?:its|his|her|their)|"
                                                                         r"leaving|so|but)\b", right)):
            continue  # "next to the mug, on its left, with a little gap": more words about the same place
        if re.search(r"\bbetween\s*$|\bbetween\b(?!.*\band\b)", left):
            continue  # "between the red block and the blue one" is one destination
        first = _step_of(left, previous)
        if first is None and _ARTICLE.match(left.strip()):
            first = _step_of(f"put {left.strip()}", previous)  # "the can by the mug, the duck on the box"
        if first is None or (first.kind != "move" or first.command.relation in (None, "between")) and \
                first.kind != "put_back":  # "put the duck back and the white one next to it"
            continue
        second = _step_of(right, first)
        if second is not None and second.kind != "unknown" and (second.kind != "move" or second.command.relation):
            rest = _clause_steps(right, first) or [second]
            return _split_objects(first) + rest
    step = _step_of(clause, previous)
    return None if step is None else _split_objects(step)


def _swap_pairs(clause: str, previous: Step | None) -> list[Step] | None:
    """'swap A with B, and C with D' / 'swap A and B, C and D': one swap per pair, the verb borrowed."""
    for m in re.finditer(r"\s*,\s*(?:and\s+)?(?:then\s+)?|\s+and\s+then\s+", clause):
        first = _step_of(clause[:m.start()], previous)
        right = clause[m.end():].strip()
        if first is None or first.kind != "swap" or first.other is None or not right:
            continue
        second = _clause_steps(right if re.match(r"^(?:swap|switch|exchange)\s", right) else f"swap {right}", first)
        if second and all(s.kind == "swap" for s in second):
            return [first, *second]
    return None


def _relation_words(cmd: Command) -> str:
    return {"on": "on", "in": "in", "next to": "next to", "left of": "to the left of", "right of": "to the right of",
            "in front of": "in front of", "behind": "behind"}.get(cmd.relation or "", cmd.relation or "")


__all__ = ["EACH_TOWER", "STEP_KINDS", "Step", "parse_plan", "quantified"]
