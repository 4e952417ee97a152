"""What people say around a question or a command that asks nothing of the robot.

`question_part(text)` finds a question behind an opening that names nothing ("ok first q, how many
blocks are in the row", "Excuse me, could you tell me how many mugs ...", "Good. How many balls ...")
and without an address word after it ("..., soldier?"), so that it is answered, never read as a move.
`is_remark(clause)` says a clause of a command names nothing to do: an exclamation or an urging said
with it ("RECRUIT!", "GO!", "move it!", "chop chop"), a summary of what the steps make ("basically a
3-high tower"), how a set spreads round its landmark ("one each side": next to it already says where) or thanks ("thank you ever so much"); `chatbot/dialog/steps.py` leaves such clauses out.
"""

from __future__ import annotations

import re

from grounders import lexicon as lx

_QUESTION_START = re.compile(r"^(?:how\s+many|how\s+tall|how\s+high|what(?:'s|s|\s+is|\s+are|\s+block|\s+object)?|"
                             r"which|where(?:'s|\s+is|\s+are)|is\s+there|are\s+there|is\s+anything|"
                             r"(?:do|can)\s+you\s+see)\b", re.I)
# "could you tell me", "do you know", "I'd like to know": the question comes after it
_ASK_OPENING = re.compile(r"^(?:(?:could|can|would|will)\s+(?:you|u)\s+(?:please\s+)?(?:kindly\s+)?(?:tell|show)\s+me|"
                          r"(?:do|would)\s+you\s+(?:happen\s+to\s+)?know|tell\s+me|i(?:'d|\s+would)\s+(?:like|love)\s+to\s+know|"
                          r"i\s+(?:want|need)\s+to\s+know|any\s+idea|quick\s+question|question)[\s,:]+", re.I)
_CLAUSE_END = re.compile(r"\s*(?:[,;:]|[.!?]+)\s+")
# words that make a clause more than a remark: the table's things, their looks, places and counts
_CONTENT = (set(lx.KIND_WORDS) | set(lx.CONTAINER_WORDS) | set(lx.COLOR_WORDS) | set(lx.SIZE_WORDS)
            | set(lx.DIRECTION_WORDS) | set(lx.NUMBER_WORDS) | set(lx.ORDINAL_WORDS)
            | {"it", "them", "that", "this", "those", "these", "not", "except", "only", "counting", "including",
               "excluding", "without", "just", "each", "every", "all", "any", "there", "here"})
_OPEN_CLAUSE_WORDS = 6  # an opening longer than this is more than "ok first q" or "excuse me"
# said to hurry the robot on, after the steps ("MOVE IT!", "go go go", "on the double")
_URGING = re.compile(r"^(?:(?:now\s+)?(?:go|move)(?:\s+(?:go|move))*(?:\s+it)?(?:\s+now)?|do\s+it(?:\s+now)?|hurry(?:\s+up)?|"
                     r"chop\s+chop|quick(?:ly)?|quick\s+smart|on\s+the\s+double|get\s+(?:moving|going|to\s+it)|"
                     r"make\s+it\s+snappy|let'?s\s+go|go\s+for\s+it|off\s+you\s+go|move\s+along|step\s+to\s+it|"
                     r"look\s+lively|jump\s+to\s+it|now|(?:right\s+)?now\s+please|asap)$", re.I)
# thanks said after the steps, however long ("thank you ever so much", "thanks a million")
_THANKS = re.compile(r"^(?:(?:thank\s+you|thanks|thx|ta|cheers|much\s+appreciated|appreciate\s+it|you'?re\s+a\s+star)\b.*"
                     r"|many\s+thanks.*)$", re.I)
# what the steps make, said after them: "basically a 3-high tower", "so it's a little staircase"
_SUMMARY = re.compile(r"^(?:basically|so|i\.?e\.?|that\s+is|in\s+other\s+words|that\s+(?:makes|gives)|which\s+makes|"
                      r"(?:so\s+)?(?:it'?s|that'?s)\s+(?:basically|just|like))\b\s*(?:it'?s\s+|that'?s\s+)?(?:a|an|one)\s+[\w\s-]*"
                      r"\b(?:tower|stack|pile|row|line|column|staircase|group|wall)$", re.I)


def _words(clause: str) -> list[str]:
    return re.findall(r"[a-z0-9']+", clause.lower())


# "first q", "one more question", "last thing": says a question comes, names nothing on the table
_QUESTION_NOTE = re.compile(r"^(?:(?:ok(?:ay)?|so|and|now|right|my|the|a|one|first|next|last|another|quick|second|"
                            r"third|final|more|little|small|easy)\s+)*(?:q|qn|question|thing)$", re.I)


def names_nothing(clause: str) -> bool:
    """A short clause with none of the table's words in it ("ok first q", "excuse me", "good")."""
    said = re.sub(r"^(?:all\s+)?right(?:\s+then)?$", "ok", " ".join(_words(clause)))  # "right then," opens a turn
    if _QUESTION_NOTE.match(said):
        return True
    words = said.split()
    return 0 < len(words) <= _OPEN_CLAUSE_WORDS and not any(w in _CONTENT or w.isdigit() for w in words)


def question_part(text: str) -> str | None:
    """The question in `text` when openings that name nothing come before it, or an address word after
    it ("HOW MANY BLOCKS IN THAT TOWER, SOLDIER?"); None when `text` is no question or needs no cut."""
    rest, cut = text.strip(), False
    while True:
        opening = _ASK_OPENING.match(rest)
        if opening:
            rest, cut = rest[opening.end():], True
            continue
        if _QUESTION_START.match(rest):
            break
        end = _CLAUSE_END.search(rest)
        if end is None or not names_nothing(rest[:end.start()]):
            return None
        rest, cut = rest[end.end():], True
    tail = re.search(r"\s*,\s*(?P<tail>[^,]+?)\s*[?!.]*$", rest)
    if tail and len(_words(tail.group("tail"))) <= 2 and names_nothing(tail.group("tail")):
        rest, cut = rest[:tail.start()], True  # "..., soldier?", "..., my friend"
    return rest.strip() if cut else None


# how several are spread round one landmark, said after the move ("one each side", "one on either side")
_SPREAD = re.compile(r"^(?:(?:with\s+)?one\s+(?:on\s+)?(?:each|either|both)\s+sides?|(?:on\s+)?(?:each|either|both)\s+sides?"
                     r"(?:\s+of\s+it)?|one\s+(?:to\s+the\s+)?left\s+(?:and\s+)?one\s+(?:to\s+the\s+)?right)$", re.I)


def is_remark(clause: str) -> bool:
    """The clause asks nothing of the robot: an urging, thanks, or a summary of what the steps make."""
    c = re.sub(r"\s+", " ", clause.strip(" ,.;:!?")).strip()
    thanks = _THANKS.match(c) and not any(w in _CONTENT - {"that", "this", "all"} for w in _words(c))
    return bool(c) and bool(_URGING.match(c) or thanks or _SUMMARY.match(c) or _SPREAD.match(c))


def exclamation_lead(text: str) -> str:
    """`text` without a leading exclamation of up to three words that name nothing ("RECRUIT! FRONT ROW ...",
    "AS YOU WERE! PUT ..."): the exclamation mark says it is a call, not the start of a description."""
    m = re.match(r"^\s*(?P<call>[A-Za-z']+(?:\s+[A-Za-z']+){0,2})\s*!+\s+(?P<rest>\S.*)$", text)
    if m and names_nothing(m.group("call")) and not _URGING.match(m.group("call")):
        return m.group("rest")
    return text


__all__ = ["exclamation_lead", "is_remark", "names_nothing", "question_part"]
