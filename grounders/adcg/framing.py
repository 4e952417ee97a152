"""Utterances that set the scene before they say what to take, rearranged into one instruction.

People name the structure first and the member after it, in several clauses: "There's a line of
mugs at the back. Counting from my right, take the second one."; "In the top row, the one
farthest from me, count in from my left-hand end and take the second block."; "bottom row,
middle"; "top row far left"; and correct themselves: "take the block that's third from my left -
no, sorry, second from my left". `reframe(text)` (lower-case text with its punctuation) returns
comma-separated parts that `grounder.structure_first` joins into one noun phrase:

    sentences            "there's X. S" -> "X, S"; "look at X and take Y" -> "X, take Y"
    self-corrections     "X - no, sorry, Y" -> X with Y in place of what Y restates
    counting clauses     "counting from E, take the 2nd block" -> "take the 2nd block from E"
    appositives          "the top row, the one farthest from me" -> "the top row"; viewpoint
                         asides ("as I see it from here") go: directions are the person's anyway
    terse structure-first "bottom row middle" -> "bottom row, the middle one"
    counting aloud       "count from my end: one, two, three - the third one" -> the count goes
                         (spoken_counts.py; "one, two, three - that one": the third one)
    picked by size       "two stacks, ...; the taller of the two, its top" -> "the taller stack, its top"
    the verb said last   "2nd from the right in the back row, grab it" -> "grab the 2nd from ..."
"""

from __future__ import annotations

import re

from grounders import lexicon as lx
from grounders.adcg import spoken_counts

_CONTAINER = lx.alternation(lx.CONTAINER_WORDS)
_NOUN = lx.alternation(set(lx.KIND_WORDS) | set(lx.GENERIC_NOUNS) | {"item", "items", "stuff"})
_ORD = lx.alternation({w for w, k in lx.ORDINAL_WORDS.items() if k > 0})
_VERBS = lx.alternation(lx.ACTION_WORDS)
_PLAIN_VERBS = lx.verb_alternation(exclude=lx.CONTAINER_WORDS)
# an ordinal as people write it ("next-to-last", "second to last"), and a correction that is only one
_ORD_SAID = lx.alternation({w.replace("_", "[ -]") for w in lx.ORDINAL_WORDS if not w[0].isdigit()})
_BARE_ORDINAL = re.compile(rf"^(?:just\s+|only\s+)?(?:the\s+)?({_ORD_SAID})(?:\s+(?:one|ones))?$")
_DASH = re.compile(r"\s*(?:—|–|--|\s-\s)\s*")
_MARKER = re.compile(r"(?:^|[,;]\s*)(?:(?:well|um|uh|erm)[\s,]+)?(?:(?:no|nope|sorry|wait|oops|actually|rather|or rather|i mean|i meant)"
                     r"(?:[\s,]+|$))+(?![0-9])")
_COUNTING = re.compile(r"^(?:(?:and|but|now|so)\s+)?(?:(?:if|when|as)\s+(?:i|you|we)\s+)?(?:counting|count|counted|starting|start|going|beginning)(?:\s+(?:in|inwards?))?\s+"
                       r"((?:from|at)\s+.+?)(?:\s+and\s+(.+))?$")
# "the long row, from the right end, the second block": the end counted from said as a clause of its own
_FROM_END_PART = re.compile(r"^(?:(?:and|but|now|so)\s+)?(from\s+(?:the|my|your)\s+(?:[a-z-]+\s+){0,2}?"
                            r"(?:left|right|end|top|bottom|side))()"
                            rf"(?:\s+(?P<where>(?:in|of|on|along|up|down)\s+(?:the|that|this)\s+(?:[\w-]+\s+){{0,2}}?"
                            rf"(?:{_CONTAINER})))?$")
_LEAD_IN = re.compile(r"^(?:please\s+)?(?:look(?:ing)?\s+(?:at|along)|see|consider|taking|there(?:'s|\s+is|\s+are|'re))\s+")
_ASIDE = re.compile(r"^(?:as i see|as you see|from where i|from here|from my (?:view|point of view)|as seen from|in my view"
                    r"|where |running )")
# "the middle column" right after "the vertical line of blocks in the middle": the same structure again
_RESTATED = re.compile(rf"^(?:the|that|this)\s+(?:\w+\s+){{0,2}}(?:{_CONTAINER})$")
# "in the column on my left, the blue-and-green one, count from my end ...": a structure's colours said again
_DESCRIBED_AGAIN = re.compile(rf"^the\s+(?:{'|'.join(sorted(lx.COLOR_WORDS, key=len, reverse=True))})"
                              rf"(?:(?:[\s-]+and[\s-]+|[\s-]+)(?:{'|'.join(sorted(lx.COLOR_WORDS, key=len, reverse=True))}))+\s+one$")
_APPOSITIVE = re.compile(r"^(?:which|that)\s+(?:is|'s)\s+|^the ones?\b|^i mean\s+")
_POSITION = re.compile(rf"^(?:{_ORD}|middle|centre|center|top|bottom|left|right|far|near|last|first|upper|lower|"
                       r"leftmost|rightmost|nearest|farthest|next|penultimate|\d+(?:st|nd|rd|th))\b")
_PREP = re.compile(r"\s(?=(?:from|frm|on|in|at|of|counting|closest|nearest|farthest)\b)")
_NEGATED = re.compile(r"^(?:(?:but|and|though|although|or)\s+)?(?:not|except|excluding|neither|nor)\b|"
                      r"^(?:which|that)\s+(?:is|are|'s)\s+(?:not|neither)\b")
# a correction that says what is not meant ("not the red one"), then maybe what is ("the green one")
_NEGATED_FIX = re.compile(r"^(?:but\s+)?not\s+(?P<not>.+?)(?:\s*[,;]\s*(?:(?:but|so|i mean|rather)\s+)?(?P<then>"
                          r"(?:the|that|this|a|an)\s+.+))?$")
# "the block after the yellow one": a neighbour in the counting order, which the end counted from says (counting.py)
_SEQUENCE = r"after|before|following|preceding"
_POLITE = re.compile(r"[\s,]+(?:pls|please|plz|thanks|thank you|thx|ty|cheers)[\s.!]*$")


def _has(pattern: str, text: str) -> bool:
    return re.search(rf"\b(?:{pattern})\b", text) is not None


def _last_match_start(pattern: str, text: str) -> int | None:
    hits = list(re.finditer(rf"\b(?:{pattern})\b", text))
    return hits[-1].start() if hits else None


_WHOSE_SIDE = re.compile(r"^(?:on\s+|to\s+|at\s+)?(?P<whose>my|your|the\s+robot's)\s+(?:own\s+)?(?P<side>left|right)"
                         r"(?:[\s-]hand)?(?:\s+side)?(?:\s*,?\s*(?:and\s+)?(?:not|rather\s+than)\s+(?:my|your|the\s+robot's|yours|mine)"
                         r"(?:\s+(?:left|right))?)?$")


def _correct(text: str) -> str:
    """'X - no, sorry, Y [- rest]' -> X with its last phrase like Y replaced by Y (then the rest)."""
    parts = _DASH.split(text)
    marked = [i for i, p in enumerate(parts) if i and _MARKER.match(p)]
    if marked:  # the correction is the part between the dashes
        i = marked[0]
        before, said, rest = ", ".join(parts[:i]), _MARKER.sub("", parts[i], count=1), ", ".join(parts[i + 1:])
    else:
        joined = ", ".join(parts)
        m = _MARKER.search(joined)
        if m is None or m.start() == 0:
            return joined
        before, said, rest = joined[:m.start()], joined[m.end():], ""
    before, said = before.rstrip(" ,"), said.strip(" ,.")
    if not said and rest:  # "the yellow mug - wait - the green block": the marker alone between dashes
        said, rest = rest.strip(" ,."), ""
    if not said:
        return before
    negated = _NEGATED_FIX.match(said)
    if negated and negated["then"] and not negated["then"].startswith(("the other", "that other", "another")):
        said = negated["then"]  # "no, sorry, not the red one, the green one": the green one replaces it
    elif negated:  # "well, no, actually not the one nearest me; the other blue one": one more exclusion
        return before + ", " + said + (", " + rest if rest else "")
    side = _WHOSE_SIDE.match(said)
    if side and (at := list(re.finditer(r"\b(?:the|my|your)\s+(?:own\s+)?(left|right)\b", before))):
        # "the one on the left - I mean my left": whose side, said again; the side it names replaces the one before
        hit = at[-1]
        return before[:hit.start()] + f"{side['whose']} {side['side']}" + before[hit.end():] + (", " + rest if rest else "")
    if not _has(rf"{_CONTAINER}|{_NOUN}|{_ORD}|left|right|front|back|top|bottom|middle|near|far|end", said):
        return ", ".join(parts)  # "no, I've changed my mind": nothing said in place of anything
    bare = _BARE_ORDINAL.match(said)
    if bare and _has(_ORD_SAID, before):  # "the last block on the right - no, wait, the next-to-last one"
        at = _last_match_start(_ORD_SAID, before)
        end = at + re.match(rf"(?:{_ORD_SAID})\b", before[at:]).end()
        return before[:at] + bare[1] + before[end:] + (", " + rest if rest else "")
    if _has(_CONTAINER, said) and _has(_CONTAINER, before):
        at = _determiner_before(before, _last_match_start(_CONTAINER, before))
    elif _has(_NOUN, said) and _has(_NOUN, before):
        at = _determiner_before(before, _last_match_start(_NOUN, before))
    elif re.match(rf"^(?:{_ORD})\b", said) and _has(_ORD, before):
        at = _last_match_start(_ORD, before)
    else:
        at = before.rfind(", ") + 2 if ", " in before else 0
    kind = re.search(rf"\b(?:{'|'.join(sorted(lx.KIND_WORDS, key=len, reverse=True))})\b", before[at:])
    if kind and re.search(r"\bone\b", said) and not _has("|".join(lx.KIND_WORDS), said):
        said = re.sub(r"\bone\b", kind[0], said, count=1)  # "the red mug - no, the green one": a green mug
    return before[:at] + said + (", " + rest if rest else "")


def _determiner_before(text: str, index: int | None) -> int:
    """Where the noun phrase whose noun starts at `index` begins (its determiner and adjectives)."""
    if index is None:
        return len(text)
    words = list(re.finditer(r"\S+", text[:index]))
    start = index
    for w in reversed(words):
        if w.group() in ("the", "a", "an", "that", "this", "my", "your"):
            return w.start()
        if w.group() in lx.ACTION_WORDS or w.group() in lx.RELATION_WORDS or w.group().endswith(","):
            return start
        start = w.start()
    return start


_OF_STUFF = re.compile(rf"\b({_CONTAINER})\s+of\s+(?:stuff|things|objects|items)\b")


def _sentences(text: str) -> str:
    """Sentences and lead-ins as comma parts: "there's a line of mugs. take the second" -> "a line of mugs, take ..."."""
    sentences = [s.strip() for s in re.split(r"(?<!\bno)[.!?;:]+(?:\s+|$)", text) if s.strip()]
    out = []
    for s in sentences:
        led = _LEAD_IN.sub("", s)
        if led != s:
            # "look at the bottom row, the one nearest me, and take the middle block": the "and" starts the command
            led = re.sub(rf",?\s+and\s+(?=(?:then\s+)?(?:{_VERBS})\b)", ", ", led)
        out.append(re.sub(r"\s+running\s+[^,]*", "", led))  # "a line running away from me": its type says so
    return ", ".join(out)


def _counting(parts: list[str]) -> list[str]:
    """Move a counting clause ("counting from my right", "count in from the end and take X") into
    the command: after its ordinal's noun, as "from ..."."""
    out: list[str] = []
    carry = None
    for part in parts:
        m = _COUNTING.match(part) or _FROM_END_PART.match(part)
        if m:
            origin = re.sub(r"^at\s+", "from ", m[1])
            where = m.groupdict().get("where")
            of = _ORIGIN_OF.match(origin)
            if of and not where:  # "count from the right-hand end of that back row": the end, and the structure
                origin, where = of["end"], f"in {of['what']}"
            if where:  # "from my left in the back row, ...": the structure is a part of its own
                out.append(where)
            if m[2]:
                out.append(_insert_origin(m[2], origin))
            elif out and re.search(rf"\b(?:{_ORD})\b", out[-1]) and not _has(_CONTAINER, out[-1]):
                out[-1] = _insert_origin(out[-1], origin)
            else:
                carry = origin
            continue
        if carry and re.search(rf"\b(?:{_ORD}|next to last|penultimate|{_SEQUENCE})\b", part):
            part, carry = _insert_origin(part, carry), None
        out.append(part)
    counted = [k for k, p in enumerate(out)
               if re.search(rf"\b(?:{_ORD}|last|next to last|next-to-last|penultimate|{_SEQUENCE})\b", p)]
    if carry and counted:  # "the last one of the short row, if you count from my right": said after its count
        out[counted[-1]] = _insert_origin(out[counted[-1]], carry)
    return out


_ORIGIN_OF = re.compile(rf"^(?P<end>from\s+(?:the|my|your)\s+(?:[\w-]+\s+){{0,2}}?(?:end|side|left|right|top|bottom))\s+"
                        rf"(?:of|in|along)\s+(?P<what>(?:the|that|this)\s+(?:[\w-]+\s+){{0,2}}?(?:{_CONTAINER}))$")


def _insert_origin(part: str, origin: str) -> str:
    """'take the second block in the row' + 'from my right' -> 'take the second block from my right in the row'
    (a part that says its own end keeps it)."""
    if re.search(rf"\b(?:{_ORD}|last|next to last|next-to-last|penultimate)\b.*\bfrom\s+(?:the|my|your)\s", part):
        return part
    m = re.search(rf"\b(?:{_ORD}|last|next to last|next-to-last|penultimate)\b(?:\s+\w+)*?\s+(?:{_NOUN})\b", part)
    if m is None:
        return f"{part} {origin}"
    return f"{part[:m.end()]} {origin}{part[m.end():]}"


def _appositives(parts: list[str]) -> list[str]:
    """Asides go; "the one ..." after a structure restates it and goes (unless it is the last part:
    "upper left group, the far one" names the member), after an object it narrows it."""
    out: list[str] = []
    for k, part in enumerate(parts):
        restated = _RESTATED.match(part) or (k < len(parts) - 1 and _DESCRIBED_AGAIN.match(part))
        if _ASIDE.match(part) or (out and restated and _has(_CONTAINER, out[-1])):
            continue
        if out and _APPOSITIVE.match(part) and not re.search(rf"\b(?:{_VERBS})\b", part):
            prev = out[-1]
            if _NEGATED.search(part):  # "the red block, which is not in the row": an exclusion, never an aside
                out[-1] = f"{prev} {part}"
                continue
            # "the one" after a pair is one of its two, never the pair said again
            if (_has(_CONTAINER, prev) and k == len(parts) - 1 or _has(r"pair", prev)) and part.startswith("the one"):
                out.append(part)
                continue
            if _has(_CONTAINER, prev) or _has(_CONTAINER, part) or " and " in part or _has(
                    r"corner|top|bottom|upper|lower|farthest|nearest|leftmost|rightmost", prev):
                continue
            out[-1] = f"{prev} {_APPOSITIVE.sub('', part).strip()}"
            continue
        out.append(part)
    return out


_COUNT_SAID = r"(?:two|three|four|five|six|seven|eight|nine|[2-9])"
# "the short tower - just two high, that one", "the long row, only five in it", "longer row, the four at the
# back", "four high it is, I counted": how many the structure named before holds, said again after it
_SIZE_AGAIN = re.compile(
    rf"^(?:(?:it'?s|it\s+is|that'?s|that\s+is|which\s+is|with)\s+)?(?:the\s+)?(?P<only>only\s+|just\s+)?(?P<n>{_COUNT_SAID})"
    r"(?P<unit>(?:[\s-]+(?:blocks?|cubes?|ones?|of\s+them|in\s+it|in\s+all|total))?(?:[\s-]+(?:high|tall|long|deep|wide))?)"
    r"(?:\s+(?P<where>(?:at|in|on|toward|towards|near|by)\s+the\s+[a-z-]+(?:\s+[a-z-]+)?))?"
    r"(?:\s+(?:it\s+is|they\s+are|i\s+counted|i\s+think|i\s+believe))?$")
_THAT_ONE = re.compile(r"^(?:that|this|yes,?\s+that|that'?s|that\s+is)(?:\s+the)?\s+(?:one|fellow|chap|guy|lad|thing)"
                       r"(?:\s+(?:there|please|yes|i\s+(?:want|need|mean|meant|'m\s+after|am\s+after)))?$"
                       r"|^bless\s+it$|^i\s+counted$|^count(?:ing)?$|^(?:and\s+)?stop\s+there$")


# "near row, end that's furthest from you": the member at the end that is farthest from someone
_END_THAT = re.compile(r"^(?:the\s+|that\s+)?end\s+(?:(?:that'?s|thats|that\s+is|which\s+is|which'?s)\s+)?"
                       r"(nearest|closest|nearer|closer|farthest|furthest|farther|further)\b(.*)$")


def _end_that(parts: list[str]) -> list[str]:
    return [_END_THAT.sub(r"the one \1\2", p) if k and any(_has(_CONTAINER, q) for q in parts[:k]) else p
            for k, p in enumerate(parts)]


def _size_again(parts: list[str]) -> list[str]:
    """Fold a restated count ("- just two high") into the structure before it ("the short tower of two"),
    so it still says which structure (never dropped: a count that fits no structure finds none); a
    closing "that one" goes."""
    out: list[str] = []
    for part in parts:
        m = _SIZE_AGAIN.match(part)
        if m and not (m["only"] or m["unit"] or m["where"]):
            m = None  # "- the 9": a number said alone names a label, not how many
        at = next((k for k in range(len(out) - 1, -1, -1) if _has(_CONTAINER, out[k])), None) if m else None
        if m and at is not None and not re.search(rf"\b(?:{_CONTAINER})\s+of\s+(?:{_COUNT_SAID})\b", out[at]):
            head = _last_match_start(_CONTAINER, out[at])
            word = re.match(r"\S+", out[at][head:])[0]
            where = f" {m['where']}" if m["where"] else ""
            out[at] = f"{out[at][:head]}{word} of {m['n']}{where}{out[at][head + len(word):]}"
            continue
        if out and _THAT_ONE.match(part):
            continue
        out.append(part)
    return out


def _terse(parts: list[str]) -> list[str]:
    """'bottom row middle' -> ['bottom row', 'the middle one']; a bare member part gets its article and noun."""
    out: list[str] = []
    for part in parts:
        m = re.match(rf"^((?:\w+\s+)*?(?:{_CONTAINER})(?:\s+of\s+(?:{_NOUN}))?)\s+(?!(?:of|in|on|at|from|to|with|that|"
                     rf"which|nearest|closest|farthest|furthest|and|is|are|behind|beside|next|near|under|(?:left|right)\s+of)\b)"
                     rf"(\S.*)$", part)  # "the tower right of the bowl": a relation to a landmark, no member
        member = re.sub(r"^the\s+", "", m[2]) if m else ""
        if m and not re.match(rf"^(?:{_VERBS})\b", m[1]) and (_POSITION.match(member) or (
                member != m[2] and re.match(rf"^(?:(?:{_COLOUR}|big|small|little|large)\s+)*(?:one|{_NOUN})\b", member))) \
                and not _NEAREST.match(part):
            out += [m[1], m[2]]  # "bottom row middle", "shorter line the far end of it", "back row the red one"
        else:
            out.append(part)
    # the articles and nouns a terse utterance leaves out; never inside a command ("take X, keeping ...")
    if len(out) < 2 or not any(_has(_CONTAINER, p) for p in out) or any(
            re.match(rf"^(?:{_VERBS})\b", p) or re.search(rf"\b(?:{_PLAIN_VERBS})\b", p) for p in out):
        return out
    fixed = []
    for part in out:
        if _NEGATED.match(part):  # "..., but not one from either row, not from the column": an exclusion
            pass
        elif not _has(_CONTAINER, part):
            part = _member(part)
        elif not re.match(r"^(?:the|a|an|that|this|in|on|of|at|from|along)\b", part):
            part = "the " + part
        fixed.append(part)
    return fixed


_PLURAL_KIND = lx.alternation(w for w in lx.KIND_WORDS if w in lx.PLURAL_NOUNS)
_SET = re.compile(rf"^(?:the\s+|all\s+the\s+)?((?:\w+\s+)*?)({_PLURAL_KIND})((?:\s+(?:in|at|on)\s+the\s+\w+)?)$")


def _set_first(parts: list[str]) -> list[str]:
    """'cans in the back, 2nd from right' -> 'the 2nd can from right in the back': a set, then its member."""
    if len(parts) != 2:
        return parts
    m = _SET.match(parts[0])
    member = re.sub(r"^the\s+", "", parts[1])
    if m is None or _has(_CONTAINER, parts[0]) or not _POSITION.match(member) or _has(_CONTAINER, member):
        return parts
    noun = f"{m[1]}{lx.KIND_WORDS[m[2]]}"
    if re.search(r"\bone\b", member):  # "the red blocks, the last one" -> "the last red block"
        return [re.sub(r"^(?:the\s+)?", "the ", re.sub(r"\bone\b", noun, member, count=1)) + m[3]]
    if _has(_NOUN, member):
        return parts
    at = _PREP.search(member)
    said = f"{member[:at.start()]} {noun}{member[at.start():]}" if at else f"{member} {noun}"
    return [f"the {said}{m[3]}"]


_NEAREST = re.compile(rf"^((?:in|on|of|at|along|from)\s+)?the\s+((?:\w+\s+)*?)({_CONTAINER})\s+(?:(?:that is|which is|that's)\s+)?"
                      r"(?:(nearest|closest|nearer|closer|near)(?:\s+to)?|(farthest|furthest|farther|further)(?:\s+away)?\s+from)"
                      r"\s+(?:me|us)$")


def _near_structure(part: str) -> str:
    """A structure named alone as nearest the person ("in the row nearest to me, take ..."): the front
    row. (Inside a phrase, "the block in the column closest to me" is the block closest to me.)"""
    m = _NEAREST.match(part)
    if m is None:
        return part
    return f"{m[1] or ''}the {'front' if m[4] else 'back'} {m[2]}{m[3]}"


# "the 2nd block from the left in the row closest to me": the member is picked by its place in the line, so
# the nearness names the line (the front row), not the member ("the block in the column closest to me" is)
_PICKED = re.compile(rf"\b(?:{_ORD}|last|next[ -]to[ -]last|penultimate|middle|centre|center|leftmost|rightmost|"
                     rf"(?:left|right|far|near)[ -]hand\s+end|(?:left|right|far|near)\s+end|"
                     rf"from\s+(?:the|my|your)\s+(?:left|right))\b")
# a column is never the nearest, and a line may be one ("the end of the blue line nearest to me" is its near end)
_ROWS = lx.alternation(w for w, t in lx.CONTAINER_WORDS.items() if t == "row" and w not in lx.LINE_WORDS)
_IN_NEAR = re.compile(rf"\b((?:in|of|on|from|along|at)\s+)the\s+((?:[\w-]+\s+){{0,2}}?)({_ROWS})\s+"
                      r"(?:(?:that is|which is|that's|thats)\s+)?(?:(nearest|closest|nearer|closer)(?:\s+to)?|"
                      r"(farthest|furthest|farther|further)(?:\s+away)?\s+from)\s+(me|us|you|the\s+robot)$")


def _picked_in_near_structure(part: str) -> str:
    """'the 2nd one from the left in the row closest to me' -> '... in the front row' (see _PICKED)."""
    m = _IN_NEAR.search(part)
    if m is None or not _PICKED.search(part[:m.start()]) or re.search(r"\b(?:front|back|near|far)\b", m[2]) \
            or re.search(r"\b(?:the|an?|either|one|other)\s+(?:end|ends|side)\s+$", part[:m.start()]):  # "the end of the row nearest me"
        return part
    mine = m[6] in ("me", "us")
    side = "front" if bool(m[4]) == mine else "back"
    return f"{part[:m.start()]}{m[1]}the {side} {m[2]}{m[3]}"


def _member(part: str) -> str:
    """'middle' -> 'the middle one'; 'right end' -> 'the one at the right end'; '2nd from my right' -> 'the 2nd one ...'."""
    if not _POSITION.match(part):
        return part
    end = re.match(r"^(?:the\s+)?((?:far|near|left|right|top|bottom|front|back)(?:\s+(?:hand|side))?)\s+end$", part)
    if end:
        return f"the one at the {end[1]} end"
    if not _has(_NOUN, part):
        m = _PREP.search(part)
        part = f"{part[:m.start()]} one{part[m.start():]}" if m else f"{part} one"
    return "the " + part


_WHICH_END = re.compile(r"\bfrom the end\b(.*?),?\s+(?:the\s+|on the\s+)?(\w+)(?:[\s-]+(?:hand|side))*\s+end\s*$")


# "down in the bottom-left corner there's a mug, that's the one": the place said first, then what is there
_THERE_IS = re.compile(r"^(?:(?:down|up|over|out|right|way)\s+)*(?P<place>(?:in|at|on|by|along)\s+the\s+[^,]+?)\s+"
                       r"there(?:'s|\s+is|\s+are|'re|s)\s+(?:a|an|one|some|this|that)\s+"
                       rf"(?P<np>(?:[a-z-]+\s+){{0,2}}(?:{_NOUN}))\b(?:[\s,]+(?:that(?:'s|\s+is)|it(?:'s|\s+is))\s+"
                       r"(?:the\s+one|what|it)\b[^,]*)?")


_COLOUR = lx.alternation(lx.COLOR_WORDS)
_HEDGE = (r"(?:i\s+think|i\s+believe|i\s+guess|i\s+reckon|i\s+suppose|probably|maybe|unless\s+i'?m\s+wrong|"
          r"unless\s+i'?(?:ve|\s+have)?\s+(?:miscounted|counted\s+wrong|got\s+it\s+wrong|mixed\s+(?:it|them)\s+up)|"
          r"if\s+i'?(?:m|\s+am)\s+(?:right|not\s+wrong|seeing\s+(?:it|this)\s+right)|"
          r"if\s+i'?(?:ve|\s+have)?\s+counted\s+(?:it\s+)?right|"
          r"i'?(?:m|\s+am)\s+(?:fairly\s+|pretty\s+|quite\s+|almost\s+|nearly\s+)?(?:sure|certain|positive)|"
          r"if\s+i\s+remember\s+(?:right|rightly|correctly)|i'?d\s+(?:say|guess|imagine)|i'?m\s+guessing|as\s+far\s+as\s+i\s+can\s+(?:tell|see))")


def _said_colour(name: str) -> str:
    return rf"(?:the\s+|a\s+)?(?P<{name}>{_COLOUR})(?:\s+(?:one|{_NOUN}))?"


# "second from the top - the blue one, if I'm right", "- blue, I think", "- I think it's white", "should be red":
# the colour the person believes the counted one has, said with a hedge
_HEDGED = re.compile(
    r"(?:\s*[,;(]|\s+[-\u2014\u2013]+|\.)\s*(?:"
    rf"(?:(?:it'?s|it\s+is|that'?s|probably)\s+)?{_said_colour('c1')}\s*,?\s*{_HEDGE}"
    rf"|{_HEDGE}\s*,?\s*(?:that\s+)?(?:it'?s|it\s+is|its|that'?s)\s+{_said_colour('c2')}"
    rf"|(?:(?:it|that|this)\s+)?should\s+be\s+{_said_colour('c3')}(?:\s*,?\s*{_HEDGE})?"
    r")\s*\)?(?=\s*(?:[,.;!?)]|[-\u2014\u2013]|$))")


# "..., I think", "- I'm fairly sure", "(if I remember right)": a hedge said alone adds nothing to what it hedges
_BARE_HEDGE = re.compile(rf"(?:\s*[,;(]|\s+[-\u2014\u2013]+)\s*(?:(?:well|but|though)\s+)?{_HEDGE}(?:\s+(?:anyway|at\s+least))?"
                         r"\s*\)?(?=\s*(?:[,.;!?)]|\s[-\u2014\u2013]|$))")


def hedged(text: str) -> tuple[str, str | None]:
    """(text without an aside restating the counted one's colour with a hedge, that colour or None):
    "on the tall tower, second from the top - the blue one, if I'm right" -> the count, and 'blue'
    to check the answer against (the grounder asks when the counted one is another colour)."""
    m = _HEDGED.search(text.lower())
    if m is None or not text[:m.start()].strip():
        bare = _BARE_HEDGE.search(text.lower())
        if bare is not None and text[:bare.start()].strip():
            return (text[:bare.start()] + text[bare.end():]).strip(" ,"), None
        return text, None
    return (text[:m.start()] + text[m.end():]).strip(" ,"), lx.COLOR_WORDS[m["c1"] or m["c2"] or m["c3"]]


# "counting from the far end this time", "now the white column", "the third one back toward me": how
# the count runs again, said with the count; the end counted from already says it
_THIS_TIME = re.compile(r"(?:^|\s+)(?:this|that)\s+time\b|^now\s+|(?<=\bone)\s+(?:back\s+)?(?:toward|towards)\s+me\b"
                        r"|\bbut\s+(?=(?:(?:counting|count|starting|start)\s+)?from\s+(?:the|my|your)\s)")


# "- you know, the one by the teddy": a filler that opens an afterthought says nothing of the referent
_FILLER = re.compile(r"^(?:(?:you|ya|y')\s*know|you\s+see|like|um+|uh+|erm+)(?:\s+|$)(?=(?:the|that|this|a|an|one|it|on|in|at|by|near|next)\b|$)")


_VERB_ON_STRUCTURE = re.compile(
    rf"^(?P<verb>(?:please\s+)?(?:{_PLAIN_VERBS})(?:\s+hold\s+of|\s+up)?)\s+(?P<where>(?:the|that|this)\s+(?:[\w-]+\s+){{0,3}}?"
    rf"(?:{_CONTAINER}))(?P<member>\s*,\s*(?:the|that|this)\s+(?:[\w-]+\s+){{0,2}}?(?:{_NOUN}|one)\b)")


_EXTENT_SAID = lx.alternation(lx.EXTENT_WORDS)
_PLURAL_CONTAINER = lx.alternation(w for w in lx.CONTAINER_WORDS if w.endswith("s"))
# "two green stacks", "there are two lines of red blocks": structures introduced, to be picked from by size
_INTRODUCED = re.compile(rf"^(?:(?:there|here)\s*(?:'re|'s|\s+are|\s+is)\s+|i\s+see\s+|you'?ve\s+got\s+|we\s+have\s+)?"
                         rf"(?:two|three|2|3|a\s+couple\s+of|a\s+pair\s+of)\s+(?P<mods>(?:[\w-]+\s+){{0,2}}?)"
                         rf"(?P<what>{_PLURAL_CONTAINER})(?:\s+of\s+(?P<of>(?:[\w-]+\s+){{0,2}}?(?:{_NOUN})))?(?:\s+here|\s+there)?$")
# "one tall and one stubby", "a long one and a short one": the introduced structures described, nothing picked
_DESCRIBED_BOTH = re.compile(r"^(?:one|a)\s+(?:[\w-]+\s+)?(?:one\s+)?and\s+(?:one|a|the\s+other)\s+[\w-]+(?:\s+one)?$")
# "the taller of the two", "take the longer one", "the shortest of them": one of them, by its size
_PICKED_BY_SIZE = re.compile(rf"^(?P<verb>(?:{_PLAIN_VERBS})\s+)?(?:the|that)\s+(?P<extent>{_EXTENT_SAID})\s+"
                             r"(?:one|of\s+(?:the|those|them|these)(?:\s+(?:two|three|2|3))?(?:\s+ones)?|of\s+them)$")
_FROM_THAT = re.compile(r"^(?:and\s+)?(?:then\s+)?(?:from|of|in|on)\s+(?:that|it|this|that\s+one|this\s+one)\s+")


# "2nd from the right in the back row, grab it", "- pick it up please": the command's verb said last
_VERB_LAST = re.compile(rf"^(?P<verb>(?:{_PLAIN_VERBS}))(?P<up>\s+up)?\s+(?:it|that(?:\s+one)?|this(?:\s+one)?|that\s+block|them)"
                        r"(?P<up2>\s+up)?(?:\s+(?:please|pls|plz|for\s+me|then|now))*$")


def _verb_last(parts: list[str]) -> list[str]:
    """'X, grab it' -> 'grab X' (the verb on the last part that names the object, after any structure part)."""
    if len(parts) < 2 or (m := _VERB_LAST.match(parts[-1])) is None or any(
            re.search(rf"\b(?:{_PLAIN_VERBS})\b", p) for p in parts[:-1]):
        return parts
    verb = m["verb"] + (" up" if m["up"] or m["up2"] else "")
    member = parts[-2]
    article = "" if re.match(r"^(?:the|a|an|that|this|my|your|in|on|of|from|at|along)\b", member) else "the "
    return parts[:-2] + [f"{verb} {article}{member}"]


def _elided(parts: list[str]) -> list[str]:
    """'two green stacks, ..., the taller of the two, the top block of it' -> 'the taller green stack, the top block
    of it': a structure picked by its size among those just introduced, with the noun left out ("take the longer
    one, and from that the first block": the verb goes to the member)."""
    out: list[str] = []
    said, verb = None, ""
    for part in parts:
        intro = _INTRODUCED.match(part)
        picked = _PICKED_BY_SIZE.match(part) if said else None
        if intro:
            said = (intro["mods"], intro["what"], intro["of"])
            out.append(part)
        elif said and _DESCRIBED_BOTH.match(part):
            continue
        elif picked:
            mods, what, of = said
            single = what[:-1] if what[:-1] in lx.CONTAINER_WORDS else what
            if out and _INTRODUCED.match(out[-1]):
                out.pop()  # the introduction said only which structures there are
            out.append(f"the {picked['extent']} {mods}{single}" + (f" of {of}" if of else ""))
            said, verb = None, picked["verb"] or ""
        elif verb:
            out.append(verb + _FROM_THAT.sub("", part))
            verb = ""
        else:
            out.append(_FROM_THAT.sub("", part) if out and _has(_CONTAINER, out[-1]) else part)
    return out + ([verb.strip()] if verb else [])


# "in the back row a red block, not the left one": the structure said first, with no comma before what is taken
_WHERE_FIRST = re.compile(rf"^((?:in|from|of|along)\s+(?:the|that|this)\s+(?:[\w-]+\s+){{0,3}}?(?:{_CONTAINER})"
                          r"(?:\s+(?:of|with)\s+(?:[\w-]+\s+)?(?:length|height|size|two|three|four|five|six|[2-9])\b)?)"
                          rf"\s+(?=(?:a|an|any|{_PLAIN_VERBS})\s)")

# "the stack closest to me get the top one", "the row at the back grab its middle block": a structure said first and
# the command after it with no break (said aloud, or typed without commas): the break goes in
_STRUCTURE_THEN_VERB = re.compile(rf"^((?:the|that|this)\s+(?:[\w-]+\s+){{0,3}}?(?:{_CONTAINER})\b[^,;:.!?]*?)"
                                  rf"\s+(?=(?:{_PLAIN_VERBS})(?:\s+(?:me|up))?\s+(?:the|that|its|this)\s)")


def _rejoin(parts: list[str]) -> list[str]:
    """'the block that's, like, two down from the top': a clause a filler cut off goes on where it stopped."""
    out: list[str] = []
    for part in parts:
        if not part.strip(" ."):
            continue
        if out and re.search(r"\b(?:that'?s|that\s+is|which\s+is|which'?s|who'?s|it'?s|is|are|the)$",
                                                 out[-1].strip()):
            out[-1] = f"{out[-1].strip()} {part.strip()}"
        else:
            out.append(part)
    return out


def reframe(text: str) -> str:
    """The instruction with its scene-setting clauses in the order structure_first reads (module docstring)."""
    text = spoken_counts.count_words(text.strip())
    text = _THIS_TIME.sub("", text)
    text = _sentences(_correct(_OF_STUFF.sub(r"\1", _POLITE.sub("", text))))
    # "take hold of the tallest tower, the block at its top": the verb is the member's
    text = _VERB_ON_STRUCTURE.sub(lambda m: f"{m['where']}, {m['verb']} {m['member'].strip(' ,')}", text)
    text = _WHERE_FIRST.sub(r"\1, ", text)
    text = _STRUCTURE_THEN_VERB.sub(r"\1, ", text)
    text = _THERE_IS.sub(lambda m: f"the {m['np']} {m['place']}", text)
    # "2nd from the end in the far row, right side end": which end, said last
    text = _WHICH_END.sub(r"from the \2 end\1", text)
    parts = _rejoin([_FILLER.sub("", p.strip(" .")) for p in text.split(",")])
    parts = _verb_last(_elided([p for p in parts if p.strip(" .")]))
    parts = _set_first(_terse(_appositives(_counting(_end_that(_size_again(parts))))))
    if len(parts) > 1:
        parts = [_near_structure(p) for p in parts]
    return ", ".join(_picked_in_near_structure(p) for p in parts)


__all__ = ["reframe", "hedged"]
