"""Asides people add to a description that a known word already says, read before the words are split.

    similes   "crooked as my old fence", "like a little staircase", "like a wall": a comparison
              with a thing that is not on the table (its noun is no word the grounders know)
              names no object; it goes, with a note, so that its words ("little") are not read
              as the object's. A comparison whose noun is known ("like the red one") stays.
    touching  "pressed together", "pushed up against each other", "squeezed together": the
              structure word "touching" (lexicon.TOUCH_WORDS), which the grounders read.
    shapes    a clause on how a hand-laid line runs ("the row that bends away at its right end", "the column that comes toward me",
              "- it wanders a little -", "not lined up quite straight"): every line people lay
              does so a little, and a structure is recognised whatever its wobble, so the clause
              goes with a note; left in, its places ("at its right end") were read as the object's.
    doing     a piece that tells the robot not to do something to the object itself or to worry
              ("just show me, don't move it", "but don't worry about that", "don't knock the
              others over"): how to do it, not an exclusion; "don't take the red one" (a verb of
              the command on another object) stays, and negation.py reads it.
    remarks   a piece between breaks that opens with a subject of its own and names nothing
              on the table (", my eyes aren't what they were", "- he'd want his tea", "otherwise
              tell me", "it's a long way up"): it says how the person feels or why, never which
              object; a piece with a word of a kind, colour, size, place or count stays.
`read(text, known)` returns (text, notes); input is lower-cased.
"""

from __future__ import annotations

import re

from grounders import lexicon as lx

_BREAK = r"(?=\s*(?:[,;.!?()\u2014\u2013]|\s-+\s|$))"
_SIMILE = re.compile(r"[\s,]*\b(?:just\s+)?(?:like|as)\s+(?P<np>(?:a|an|my|your|our|some|the)\s+(?:[a-z']+\s+){0,3}"
                     r"(?P<noun>[a-z]+))" + _BREAK)
_TOUCHING = re.compile(r"\b(?:pressed|pushed|squeezed|squashed|jammed|packed|butted|squished|snuggled)\s+(?:up\s+)?"
                       r"(?:together|against\s+each\s+other|against\s+one\s+another)\b")


_HOW_IT_RUNS = "|".join(sorted(lx.HAND_SHAPE_VERBS - {"straight", "lined"}))
_NOT_A_RELATION = r"(?!\s+(?:against|on|onto|into|over)\b)"  # "the block that leans against the mug" names a landmark
_HEDGED = r"(?:\s*\b(?:sort\s+of|kind\s+of|kinda|a\s+bit|a\s+little|slightly|just|also|then|gently|sometimes|really))*"
_STARTS = r"(?:\s+(?:starts|begins|starting|beginning|start|begin)(?:\s+to)?)?"  # "that starts to wander off"
_COMMAND = lx.verb_alternation()
# a clause runs to the next break, or to the command said straight after it ("... that zigzags a bit take the ...")
_CLAUSE_END = (r"[^,;:.!?()\u2014\u2013]*?(?=\s*(?:[,;:.!?()\u2014\u2013]|\s-+\s|$)|\s+(?:(?:please|pls|now|then)\s+)?"
               rf"(?:{_COMMAND})\b)")
_SHAPE_CLAUSE = re.compile(rf"[\s,]*\b(?:that|which|it)(?:'s|\s+is)?{_HEDGED}{_STARTS}{_HEDGED}\s+(?:{_HOW_IT_RUNS})\b"
                           rf"{_NOT_A_RELATION}{_CLAUSE_END}", re.IGNORECASE)
# "the column that comes toward me", "the row which runs away from you": where a line runs, not which one it is
_RUN_CLAUSE = re.compile(rf"[\s,]*\b(?:that|which|it)(?:'s|\s+is)?{_HEDGED}\s+(?:{'|'.join(sorted(lx.LINE_RUN_VERBS))})"
                         r"\s+(?:(?:toward|towards|away\s+from|out\s+toward|out\s+towards)\s+(?:me|you|the\s+robot)|"
                         r"(?:from\s+)?(?:left\s+to\s+right|right\s+to\s+left|front\s+to\s+back|back\s+to\s+front))"
                         + _BREAK, re.IGNORECASE)
# "a column of yellow ones going away from me", "the row running from left to right": the same, said with the -ing
# form straight after the line it is said of
_LINE_NOUNS = "|".join(sorted(lx.CONTAINER_WORDS, key=len, reverse=True))
_RUNNING_LINE = re.compile(
    rf"\b(?P<line>(?:{_LINE_NOUNS})(?:\s+of\s+(?:[a-z]+\s+){{0,3}}?[a-z]+s)?)\s*,?{_HEDGED}\s+"
    rf"(?:{'|'.join(sorted(w for w in lx.LINE_RUN_VERBS if w.endswith('ing')))})\s+"
    r"(?:(?:straight|directly|right)\s+)?(?:(?:toward|towards|away\s+from|out\s+toward|out\s+towards)\s+(?:me|you|us|the\s+robot)|"
    r"(?:from\s+)?(?:left\s+to\s+right|right\s+to\s+left|front\s+to\s+back|back\s+to\s+front)|"
    r"(?:across|along)\s+(?:the\s+(?:table|back|front)|my\s+view))" + _BREAK, re.IGNORECASE)
# ... or a piece that opens with the -ing form ("the five blocks - kind of curving off to my right at the far end -")
_RUNNING = "|".join(sorted(w for w in lx.HAND_SHAPE_VERBS | lx.HAND_SHAPE_WORDS if w.endswith("ing")))
_SHAPE_PIECE = re.compile(rf"(?:(?<=[,;(\u2014\u2013])|(?<=\s-)){_HEDGED}\s*(?:{_RUNNING})\b{_NOT_A_RELATION}{_CLAUSE_END}",
                          re.IGNORECASE)
_NOT_STRAIGHT = re.compile(r"[\s,]*\b(?:not|isn't|is\s+not|aren't|are\s+not)\s+(?:quite\s+|all\s+|really\s+|very\s+)?"
                           r"(?:lined\s+up|in\s+line|(?:dead|dead-|perfectly|exactly|totally|completely|that)?\s*straight)"
                           r"(?:\s+(?:quite|very|perfectly|really|exactly))?(?:\s+straight)?" + _BREAK,
                           re.IGNORECASE)
_PIECES = re.compile(r"(\s*(?:[,;.!?\u2014\u2013]+|\s-+)\s*)")
_OWN_SUBJECT = re.compile(r"^(?:my|his|her|our|their|he|she|we|they|he'd|she'd|we'd|they'd|he's|she's|it's|it\s+is|"
                          r"that's|i'm|i've|i'll|it'll|otherwise|mind|though)\b")
_CONTENT = (set(lx.KIND_WORDS) | set(lx.GENERIC_NOUNS) | set(lx.CONTAINER_WORDS) | set(lx.COLOR_WORDS)
            | set(lx.SIZE_WORDS) | set(lx.SIZE_SUPERLATIVES) | set(lx.DIRECTION_WORDS) | set(lx.ORDINAL_WORDS)
            | set(lx.NUMBER_WORDS) | set(lx.PLACE_NOUNS) | set(lx.EXTENT_WORDS) | set(lx.CONTAINER_WORDS)
            | {w for w in lx.RELATION_WORDS if w not in ("of", "to", "at", "in", "on", "from")} | {"it", "them", "one"})
# ", just the one", "- there's only the one, I think", "well there's only one left": that one object is meant,
# which the description already says
_ONLY_ONE = re.compile(r"^(?:(?:well|so|and|oh)\s+)*(?:(?:just|only)\s+(?:the\s+)?one|there(?:'s|\s+is|\s+s)\s+(?:only|just)\s+"
                       r"(?:the\s+)?one(?:\s+(?:left|of\s+(?:those|them|that\s+kind)))?)(?:\s+i\s+(?:think|believe|guess))?$")
# ", wouldn't you say?", "- don't you think", ", you reckon?", "if you ask me": a tag question asking the robot to
# agree; its "you" is no landmark and its "n't" no exclusion, so the piece goes before either is read
_TAG_QUESTION = re.compile(r"^(?:(?:would|wouldn't|wouldnt|wouldn\s+t|don't|dont|don\s+t|do|didn't|didnt|can't|cant)\s+you\s+"
                           r"(?:say|agree|think|reckon|see)|(?:you\s+)?reckon|if\s+you\s+ask\s+me|you\s+see|you\s+think)"
                           r"(?:\s+so)?\s*\??$")
_WAY_UP = re.compile(r"\ba\s+long\s+way\s+(?:up|down|off|over)\b")  # "it's a long way up": no structure's length


def _remarks(text: str, known: frozenset[str], notes: list[str]) -> str:
    """`text` without the pieces that are remarks (see the module docstring); the first piece stays."""
    parts = _PIECES.split(text)
    out = [parts[0]]
    for k in range(1, len(parts) - 1, 2):
        piece = parts[k + 1].strip()
        words = re.findall(r"[a-z0-9']+", _WAY_UP.sub("", piece))
        remark = (bool(piece) and _OWN_SUBJECT.match(piece) is not None and k + 1 > 1
                  and not any(w in _CONTENT or (w in known and w not in lx.FUNCTION_WORDS and w not in _SKIP)
                              for w in words[1:]))
        if remark or _ONLY_ONE.match(piece):
            notes.append(f"left out '{piece}': a remark, it names no object")
            continue
        out += [parts[k], parts[k + 1]]
    return "".join(out)


_DONT = re.compile(r"^(?:(?:but|and|just|please|oh)\s+)*(?:don't|dont|do\s+not|never)\s+(?P<verb>[a-z]+)\b(?P<rest>.*)$")
_ITSELF = frozenset("it them that this anything everything".split())
# Verbs that choose an object ("don't take / give me / use / want the red one"): an exclusion, negation.py's.
_SELECTING = frozenset(w.split("_")[0] for w in lx.ACTION_WORDS) | frozenset(
    "use choose want need mean like bother go".split())
_CLAUSES = re.compile(r"(\s*(?:[,;:.!?\u2014\u2013]+|\s-+)\s*)")  # _PIECES, and a colon


def _about_the_doing(piece: str) -> bool:
    """Whether `piece` says not to do something that picks no object out (see the module docstring)."""
    m = _DONT.match(piece)
    if m is None:
        return False
    rest = m["rest"].split()
    return m["verb"] not in _SELECTING or bool(rest) and rest[0] in _ITSELF


def _doing(text: str, notes: list[str]) -> str:
    """`text` without the pieces that say how (not) to do it, where another piece remains."""
    parts = _CLAUSES.split(text)
    pieces = parts[0::2]
    keep = [not _about_the_doing(p.strip()) for p in pieces]
    if not any(k and p.strip() for k, p in zip(keep, pieces)):
        return text
    out: list[str] = []
    for k, piece in enumerate(pieces):
        if keep[k]:
            out += ([parts[2 * k - 1]] if out and k else []) + [piece]
        else:
            notes.append(f"left out '{piece.strip()}': it says how to do it, not which object")
    return "".join(out)


# Known words a remark may hold that name nothing ("want", "need", "get": verbs of the person).
_SKIP = set(lx.ACTION_WORDS) | {"s", "d", "ll", "ve", "m", "re", "is", "are", "was", "were", "a", "an", "the", "that", "this"}


def shapes(text: str) -> tuple[str, list[str]]:
    """(text without the clauses on how a hand-laid line runs, and without a piece that only says one
    object is meant (", just the one"), notes). ADCG reads them first, before its rewriters join the
    pieces (grounders/adcg/grounder.py); `read` again for the other grounder."""
    notes: list[str] = []

    def shape(m: re.Match) -> str:
        notes.append(f"left out '{m[0].strip(' ,')}': how a hand-laid line runs, it picks out no object")
        return ""
    def running(m: re.Match) -> str:
        notes.append(f"left out '{m[0][len(m['line']):].strip(' ,')}': how a hand-laid line runs, it picks out no object")
        return m["line"]
    text = _RUNNING_LINE.sub(running, _RUN_CLAUSE.sub(shape, text))
    text = _NOT_STRAIGHT.sub(shape, _SHAPE_PIECE.sub(shape, _SHAPE_CLAUSE.sub(shape, text)))
    parts = _PIECES.split(text)
    kept = [parts[0]]
    for k in range(1, len(parts) - 1, 2):
        if _ONLY_ONE.match(parts[k + 1].strip().lower()) or _TAG_QUESTION.match(parts[k + 1].strip(" ?").lower()):
            notes.append(f"left out '{parts[k + 1].strip()}': a remark, it names no object")
            continue
        kept += [parts[k], parts[k + 1]]
    return "".join(kept), notes


def read(text: str, known: frozenset[str]) -> tuple[str, list[str]]:
    """(text with similes left out and touching phrases read, notes)."""
    notes: list[str] = []

    def simile(m: re.Match) -> str:
        if m["noun"] in known:
            return m[0]
        notes.append(f"left out '{m[0].strip(' ,')}': a comparison, it names no object")
        return ""
    text = _SIMILE.sub(simile, text)
    text, shaped = shapes(text)
    notes += shaped
    text = _doing(text, notes)
    text = _remarks(text, known, notes)
    for m in list(_TOUCHING.finditer(text)):
        notes.append(f"read '{m[0]}' as 'touching'")
    return _TOUCHING.sub("touching", text), notes


__all__ = ["read", "shapes"]
