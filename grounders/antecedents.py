"""A pronoun whose antecedent is said earlier in the same line, read as that description.

People introduce an object first and refer back to it in the command: "behind the mug there's a
block; take the one left of it", "there's a bowl near the duck - drop the ball into it", "see the
block behind the mug? the cube to its left", "a block sits behind the mug, I want the one left of
that one", "the mug has a block behind it; get the block left of that". Each clause after the first
that refers back ("it", "its left", "that one", "that block") gets the description the clause
before it set up, so a chain said in steps becomes one nested description the grammar reads ("take
the one left of the block behind the mug"); a last clause that only points back ("- that one",
"that mug is the one I want") is the one before it.

    introduced   "there's / there is / you'll see / see / find / look at / spot / first NP [PLACE]"
                 "what's PLACE"                                  ("what's under the white one? grab that")
                 "PLACE there's / is / sits / you'll see NP"      ("behind the mug is a block")
                 "NP is / sits / stands PLACE"                   ("a block sits behind the mug")
                 "NP has NP2 PLACE it"                           -> "NP2 PLACE NP"
    referred to  "it", "that one", "this one", "that"/"this" + the introduced noun, "its left/right"

A clause that itself commands (a verb of `lexicon.ACTION_WORDS`) never sets an antecedent up:
"pick up the red block and put it on the blue one" is a plan of two steps, the dialog's to read.
A structure introduced ("there's a row at the back; take its middle block") is left to
grounders/adcg/framing.py, which reads members of structures.

`possessed(text)` reads a description with what it has near it as the converse relation: "the
bowl with the ball beside it", "the bowl that has the ball in front of it", "the bowl the ball is
next to" -> "the bowl next to / behind / next to the ball".
"""

from __future__ import annotations

import re

from grounders import lexicon as lx

_NOUNS = sorted(set(lx.KIND_WORDS) | set(lx.GENERIC_NOUNS) | {"something", "thing", "toy", "toys", "cup"},
                key=len, reverse=True)
_NOUN = "|".join(_NOUNS)
_CONTAINER = re.compile(r"\b(?:" + lx.alternation(lx.CONTAINER_WORDS) + r")\b")
# a relation said before its landmark, with the words people put in front of it ("just", "right")
_REL = (r"(?:(?:just|right|directly|straight|immediately|sitting|standing|placed|set)\s+)*"
        r"(?:to\s+the\s+(?:left|right)\s+of|on\s+the\s+(?:left|right)\s+of|(?:left|right)\s+of|in\s+front\s+of|"
        r"in\s+back\s+of|behind|beyond|past|next\s+to|beside|besides|by|near|close\s+to|on\s+top\s+of|on|under|"
        r"beneath|below|underneath|above|between)")
# "the mug that's not white put it in the bowl": a command on "it" said straight after its object, no comma
_PLACE_VERBS = lx.alternation(w for w, a in lx.ACTION_WORDS.items() if a == "place" and "_" not in w)
_VERB_ON_IT = (r"(?<!\band)(?<!\bto)(?<!\bthen)(?<!\byou)(?<!\bplease)(?<!\bjust)(?<!\bi)(?<!\bno)(?<=\w)\s+"
               rf"(?=(?:{_PLACE_VERBS})\s+(?:it|that|them|this)\b)")
_BREAK = re.compile(r"\s*(?:[.?!;:]+|\s-+\s|[\u2014\u2013]+|,\s*(?:and\s+)?then\b|,\s*and\b|,|\band\s+then\b|\bthen\b|"
                    + _VERB_ON_IT + r")\s*")
_HESITATION = re.compile(r"^(?:um+|uh+|er+|erm+|hmm+|ah+)$")
_FILLER = re.compile(r"^(?:(?:ok|okay|so|now|well|right|alright|and|oh|um|umm|uh|er|erm|hmm|first(?:\s+of\s+all)?)\b[\s,]*)+")
_INTRO = re.compile(r"^(?:there(?:'s|\s+is|\s+are|re)|you(?:'ll|\s+will|\s+can)?\s+see|i\s+(?:can\s+)?see|see|find|locate|"
                    r"spot|notice|look\s+at|look\s+for|check\s+out|start\s+(?:at|with|from)|begin\s+(?:at|with)|"
                    r"go\s+(?:over\s+)?to|we\s+have|you\s+have|you've\s+got|there's\s+got\s+to\s+be)\s+(?P<np>.+)$")
_PLACE_FIRST = re.compile(rf"^(?:look\s+)?(?P<place>(?:{_REL}|(?:just\s+)?(?:to\s+)?(?:my|your)\s+(?:left|right)\s+of|at|over|in|on)\s+.+?)\s*,?\s+(?:there(?:'s|\s+is|\s+are)|is|are|sits|stands|lies|"
                          r"you(?:'ll|\s+will|\s+can)?\s+see|i\s+(?:can\s+)?see|you\s+have|we\s+have)\s+(?P<np>.+)$")
_NP_PLACE = re.compile(rf"^(?P<np>(?:the|a|an|one|some)\s+.+?)\s+(?:is|'s|are|sits|stands|lies|rests)\s+(?P<place>{_REL}\s+.+)$")
_HAS = re.compile(r"^(?P<owner>(?:the|a|an)\s+.+?)\s+(?:has|have|has\s+got|'s\s+got)\s+(?P<np>(?:the|a|an|one|some)\s+.+?)\s+"
                  r"(?P<rel>to\s+its\s+(?:left|right)|on\s+its\s+(?:left|right)|in\s+front\s+of\s+it|behind\s+it|"
                  r"next\s+to\s+it|beside\s+it|near\s+it|by\s+it|on\s+(?:top\s+of\s+)?it)$")
_WHAT = re.compile(rf"^(?:what(?:'s|s|\s+is)|whatever(?:'s|\s+is))\s+(?P<place>{_REL}\s+.+)$")
_POINTER = re.compile(r"^(?:it's\s+|it\s+is\s+)?(?:that|this|it)(?:\s+(?:one|" + _NOUN + r"))?(?:\s+(?:is|'s)\s+the\s+one"
                      r"(?:\s+(?:i\s+want|i'm\s+after|i\s+am\s+after|i\s+mean|i\s+need|i'd\s+like))?)?(?:\s+please|\s+pls)?$"
                      r"|^(?:that's|that\s+is|it's|it\s+is)\s+(?:the\s+one|it|mine)(?:\s+(?:i\s+want|i'm\s+after|i\s+mean))?$")


def _back(noun: str | None) -> re.Pattern[str]:
    """What refers back in a clause: 'it', 'that one', 'that block' (the introduced noun)."""
    nouns = "one" if noun is None else f"one|{re.escape(noun)}|{re.escape(noun.rstrip('s'))}"
    return re.compile(rf"\b(?:it(?!'s)|(?:that|this)\s+(?:{nouns})|(?<=\bof\s)that|(?<=\bto\s)that|"
                      rf"(?<=\bbehind\s)that|(?<=\bnear\s)that|(?<=\bbeside\s)that|that(?=\s*(?:please|pls)?\s*$))\b(?!\s+(?:is|'s)\b)")


def _placing(command: str) -> bool:
    """A place command: a place verb among its first words ("could you put X ...")."""
    return any(lx.ACTION_WORDS.get(w) == "place" for w in command.split()[:4])


# a clause after a place command that says more of its place ("on my left side of the bowl")
_PLACE_REMARK = re.compile(rf"^(?:{_REL}|(?:on|to|at)\s+(?:my|its|your|the)\s+(?:left|right|near|far|front|back)\b)")
# a clause that only says which side of the place just named: "on its left", "to the left of it", "on my side"
_SIDE_REMARK = re.compile(r"^(?:(?:just|right)\s+)?(?:(?:on|to|at)\s+(?:its|the|my|your|his|her)\s+(?:left|right|near|far|front|back)?"
                          r"(?:\s*-?\s*hand)?(?:\s+side)?|(?:to\s+the\s+)?(?:left|right)|in\s+front|behind)(?:\s+of\s+(?:it|them))?$")
_ITS_SIDE = re.compile(r"\b(?:to|on|at)\s+its\s+(left|right)(?:\s*-?\s*hand)?(?:\s+side)?\b")
_ITS_REL = re.compile(r"\bits\s+(left|right)\b")


def _definite(np_: str) -> str:
    np_ = re.sub(r"\s+(?:over\s+)?there$|\s+first$|\s+here$", "", np_.strip(" ,?!"))
    np_ = re.sub(r"^(?:a|an|one|some)\s+", "the ", np_)
    return np_ if re.match(r"^(?:the|that|this|my|your)\b", np_) else f"the {np_}"


def _head(np_: str) -> str | None:
    found = re.findall(rf"\b({_NOUN})\b", np_)
    return found[0] if found else None


def _structure_first(np_: str) -> bool:
    """'a row of blocks at the back': a structure, whose members framing.py reads."""
    head, container = re.search(rf"\b(?:{_NOUN})\b", np_), _CONTAINER.search(np_)
    return container is not None and (head is None or container.start() < head.start())


# "yellow duck, move it ...", "mug on the left set it down ...": a description said without its article
_BARE_NP = re.compile(r"^(?:" + lx.alternation(set(lx.COLOR_WORDS) | set(lx.SIZE_WORDS) | set(lx.KIND_WORDS)) + r")\b")


def _introduced(clause: str, structures: bool = False) -> str | None:
    """The description a clause sets up, or None when it sets none up (or commands); a structure
    ("find the taller tower first") only with `structures`, for a command that names it as a landmark."""
    clause = _FILLER.sub("", clause.strip(" ,"))
    words = re.findall(r"[a-z]+", clause)
    # a verb; "stack" / "pile" past the first word is the structure ("the cube in the left stack")
    if any(lx.ACTION_WORDS.get(w) and (k == 0 or w not in lx.CONTAINER_WORDS) for k, w in enumerate(words)) \
            and not _INTRO.match(clause):
        return None
    what = _WHAT.match(clause)
    if what is not None:  # "what's under the white one? grab that"
        return f"the one {what['place']}"
    for pattern in (_HAS, _PLACE_FIRST, _NP_PLACE, _INTRO):
        m = pattern.match(clause)
        if m is None:
            continue
        np_ = m["np"].strip()
        if pattern is _HAS:
            rel = re.sub(r"\bits\s+(left|right)$", r"the \1 of", m["rel"])
            rel = re.sub(r"\s*\bit$", "", rel)
            np_ = f"{np_} {rel} {m['owner']}"
        elif pattern is not _INTRO:
            np_ = f"{np_} {m['place']}"
        elif re.match(rf"^{_REL}\b", np_):  # "look at ..." is _INTRO; "start at" took the relation
            return None
        if structures and _structure_first(np_):
            return _definite(np_)
        if _head(np_) is None or _structure_first(np_):
            return None
        return _definite(np_)
    if _POINTER.match(clause) is None and _head(clause) and (re.match(r"^(?:the|a|an)\s", clause) or _BARE_NP.match(clause)) and \
            not re.search(r"\b(?:it|its|that\s+one|this\s+one)\b", clause):
        return _definite(clause)  # "first the block behind the mug, then ...": a description alone
    return None


def _refer(clause: str, antecedent: str) -> str | None:
    """The clause with its back-reference replaced by the antecedent, or None when it has none."""
    said = _ITS_SIDE.sub(lambda m: f"to the {m[1]} of {antecedent}", clause)
    said = _ITS_REL.sub(lambda m: f"the {m[1]} of {antecedent}", said)
    if said == clause:
        for m in _back(_head(antecedent)).finditer(clause):
            before = re.findall(r"[a-z']+", clause[:m.start()])
            if before and (before[-1] in _GOVERNORS or lx.ACTION_WORDS.get(before[-1])):
                # "the block in the top row, middle of it": a place in a structure is the structure's
                holder = _HOLDER.search(antecedent) if before[-1] == "of" and len(before) > 1 \
                    and before[-2] in _MEMBER_PLACES else None
                said = clause[:m.start()] + (holder["np"] if holder else antecedent) + clause[m.end():]
                break
    return said if said != clause else None


# a member's place in a structure ("middle of it", "the far end of it", "top of it") and the structure an
# antecedent names its object in ("the block in the top row"): "it" is then the structure
_MEMBER_PLACES = {"middle", "centre", "center", "end", "ends", "top", "bottom", "left", "right", "front", "back", "start"}
_HOLDER = re.compile(r"\b(?:in|of|on|from|at)\s+(?P<np>(?:the|that|this|my|your)\s+(?:[a-z'-]+\s+){0,3}?(?:"
                     + lx.alternation(lx.CONTAINER_WORDS) + r")\b.*)$")  # with its own place words
# what a back-reference that names an object follows: a relation or a command's verb ("left of it",
# "into it", "take that one", "fetch me that can"), not "unless I've got it wrong"
_GOVERNORS = {"of", "to", "behind", "near", "beside", "besides", "by", "in", "into", "on", "onto", "at", "past", "beyond",
              "under", "below", "beneath", "underneath", "above", "inside", "next", "with", "from", "me", "up", "nearest",
              "closest", "toward", "towards", "against", "over", "front", "off"}


# the words before "it" that make it a landmark, not the set the member is of ("closest to it", "behind it")
_LANDMARK_GOVERNORS = {"to", "behind", "near", "beside", "by", "past", "beyond", "nearest", "closest", "toward", "towards",
                       "against", "front", "next"}


def _as_landmark(clauses: list[str]) -> bool:
    """Whether the later clauses refer back to a structure only as a landmark ("the block closest to it"),
    never to its members ("its top block", "the block of it", "the one on it"): framing.py reads those."""
    later = " ".join(clauses)
    if re.search(r"\b(?:its|of\s+it|in\s+it|from\s+it|on\s+it|off\s+it|that\s+one|this\s+one)\b", later):
        return False
    found = [re.findall(r"[a-z']+", later[:m.start()])[-1:] for m in re.finditer(r"\bit\b", later)]
    return bool(found) and all(w and w[0] in _LANDMARK_GOVERNORS for w in found)


# "look behind the mug, there's a block": the place said first, as its own clause
_LOOK_PLACE = re.compile(rf"\b(?:look|just\s+look|if\s+you\s+look)\s+(?P<place>{_REL}\s+[^,.;:?!]+?)\s*,\s*"
                         r"(?P<there>there(?:'s|\s+is|\s+are)|you(?:'ll|\s+will)?\s+see)\b")
# "left of that block is the one I want": the wanted one said as the subject
_WANTED = re.compile(r"(?:^|(?<=[.;:!?,\u2014-]\s))\s*(?P<x>[^.;:!?,\u2014]+?)\s+(?:is|'s)\s+(?:the\s+one|what|the\s+block|"
                     r"the\s+thing)\s+(?:i\s+want|i'm\s+after|i\s+am\s+after|i\s+mean|i\s+need|i'd\s+like)\b")


def _wanted(m: re.Match[str]) -> str:
    x = m["x"].strip()
    return f"the one {x}" if re.match(rf"^{_REL}\b", x) else x


def resolve(text: str) -> tuple[str, str | None]:
    """(the command with each back-reference read as its antecedent, a note), or (text, None)."""
    if not re.search(r"\b(?:it|its|that|this)\b", text):
        return text, None
    said = _WANTED.sub(_wanted, _LOOK_PLACE.sub(lambda m: f"{m['place']} {m['there']}", text.strip()))
    clauses = [c for c in _BREAK.split(said) if c and c.strip(" ,")]
    if len(clauses) < 2:
        return text, None
    antecedent = _introduced(clauses[0])
    if antecedent is None and _as_landmark(clauses[1:]):  # "find the tall tower, then take the block closest to it"
        antecedent = _introduced(clauses[0], structures=True)
    if antecedent is None:
        return text, None
    command = None
    for clause in clauses[1:]:
        if _HESITATION.match(clause.strip(" ,")):
            continue  # "..., uh, middle of it": a hesitation said as a clause of its own ("well," still ends the chain)
        clause = _FILLER.sub("", clause.strip(" ,"))
        if command is not None and _POINTER.match(clause):
            continue  # "- that one": the one just described
        if command is not None and _SIDE_REMARK.match(clause) and _placing(command):
            command = f"{command}, {clause}"  # "..., put X next to it, on its left": the side of that place
            continue
        said = _refer(clause, antecedent)
        if said is None:
            if command is None and _introduced(clause) is None:
                return text, None  # a clause that neither refers back nor sets up: not a chain said in steps
            if command is not None and _introduced(clause) is None and _PLACE_REMARK.match(clause) and _placing(command):
                command = f"{command}, {clause}"  # said of the command's place: "..., on my left side of the bowl"
                continue
            antecedent = _introduced(clause) or antecedent
            continue
        if _late_verb(said):
            return text, None  # "the duck beside grab that cup": not one clause, the breaks were misread
        step = _STEP.match(said)
        if step is not None:  # "to the right of that a mug": the next object of the chain, its place first
            command = antecedent = _definite(f"{step['np']} {step['place']}")
        elif _commands(said):
            command = said
        else:
            intro = _INTRO.match(said)  # "go to the ball just behind it"
            command = antecedent = _definite(intro["np"] if intro else said)
    if command is None:
        return text, None
    return command, f"read the back-reference in '{text[:80]}' as '{command}'"


_STEP = re.compile(rf"^(?P<place>{_REL}\s+.+?)\s+(?:there's\s+|there\s+is\s+|is\s+|sits\s+|stands\s+)?"
                   rf"(?P<np>(?:a|an|one|another)\s+(?:[a-z]+\s+){{0,3}}?(?:{_NOUN}))$")


def _late_verb(clause: str) -> bool:
    """Whether the clause's action verb comes late (past its third word): two clauses run together."""
    words = re.findall(r"[a-z']+", clause)
    at = next((k for k, w in enumerate(words) if lx.ACTION_WORDS.get(w) and (k == 0 or w not in lx.CONTAINER_WORDS)), None)
    return at is not None and at > 2 and not re.match(r"^(?:i|you|can|could|would|will|please|pls|now|just|and)\b", clause)


def _commands(clause: str) -> bool:
    return any(lx.ACTION_WORDS.get(w) for w in re.findall(r"[a-z]+", clause))


_CONVERSE = {"behind": "in front of", "in front of": "behind", "left of": "right of", "right of": "left of",
             "next to": "next to", "beside": "next to", "near": "near", "by": "next to", "close to": "near",
             "on top of": "under", "on": "under", "under": "on", "beneath": "on", "below": "on", "underneath": "on",
             "to the left of": "right of", "to the right of": "left of"}
_SIDE_OF_IT = r"(?:to\s+its\s+(?P<side>left|right)|on\s+its\s+(?P<side2>left|right)|(?P<rel>behind|in\s+front\s+of|next\s+to|" \
              r"beside|near|by|close\s+to|on\s+top\s+of|on|under|beneath|below|underneath)\s+it)"
_WITH = re.compile(rf"\b(?P<owner>(?:{_NOUN}))\s+(?:with|that\s+has|which\s+has|that's\s+got|that\s+have|having)\s+"
                   rf"(?P<np>(?:the|a|an)\s+(?:[a-z]+\s+){{0,2}}?(?:{_NOUN}))\s+(?:right\s+|just\s+)?{_SIDE_OF_IT}")
_OBJECT_CLAUSE = re.compile(rf"\b(?P<owner>(?:{_NOUN}))\s+(?:that\s+|which\s+)?(?P<np>(?:the|a|an)\s+(?:[a-z]+\s+){{0,2}}?"
                            rf"(?:{_NOUN}))\s+(?:is|'s|sits|stands)\s+(?:right\s+|just\s+)?(?P<rel>behind|in\s+front\s+of|"
                            r"next\s+to|beside|near|by|close\s+to|on\s+top\s+of|on|under|left\s+of|right\s+of)(?=\s*(?:[,.;!?]|$))")


def _converse(rel: str) -> str:
    return _CONVERSE.get(re.sub(r"\s+", " ", rel), "near")


def possessed(text: str) -> tuple[str, str | None]:
    """(text with 'NOUN with NP beside it' / 'NOUN the NP is next to' read as 'NOUN next to NP', a note)."""
    def with_(m: re.Match[str]) -> str:
        side = m["side"] or m["side2"]
        rel = ({"left": "right of", "right": "left of"}[side]) if side else _converse(m["rel"])
        return f"{m['owner']} {rel} {m['np']}"
    new = _WITH.sub(with_, text)
    new = _OBJECT_CLAUSE.sub(lambda m: f"{m['owner']} {_converse(m['rel'])} {m['np']}", new)
    return (new, f"read '{text[:80]}' as '{new}'") if new != text else (text, None)


def said_in_steps(text: str) -> tuple[str, list[str]]:
    """Both readings above in turn: (the text, a note per change)."""
    text, resolved = resolve(text)
    text, had = possessed(text)
    return text, [n for n in (resolved, had) if n]


__all__ = ["resolve", "possessed", "said_in_steps"]
