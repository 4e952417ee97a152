"""Numbers printed on blocks read as names, not counts, before a command is cut into steps
(chatbot/dialog/steps.py): "put the 7 on the 3", "put 2 and then 4 on 6", "move blocks 1 and 3" with
blocks labelled so become "number 7", "number 2", ... which grounders/labels.py reads. A number
before a plural noun stays a count ("the 2 blocks")."""

from __future__ import annotations

import re
from collections.abc import Iterable

PLURAL_NOUN = re.compile(r"\b(?:blocks|cubes|boxes|mugs|cups|cans|bottles|bowls|balls|ducks|teddies|teddys|legos|bricks|"
                          r"ones|things|objects|reds|blues|greens|yellows)\b", re.I)

_LABEL_LIST = re.compile(r"\b(?:blocks|cubes|boxes|numbers)\s+(\d+(?:\s*,\s*\d+)*\s*,?\s+and\s+\d+)\b", re.I)
_BARE_LABEL = re.compile(r"(\b(?:put|place|move|set|stack|take|grab|pick|lift|and|then|on|onto|to|of|with|swap|switch)\s+)"
                         r"(\d+)\b(?!\s*(?:cm|mm|m|centimet|inch|space|spot|step|place)\w*)", re.I)


def label_numbers(text: str, labels: Iterable[str]) -> str:
    """'put the 7 on the 3' with blocks labelled 7 and 3 -> 'put number 7 on number 3': a label, not a
    count (a count comes before a plural: "the 2 blocks"). grounders/labels.py reads "number 7"."""
    digits = {str(lab).strip() for lab in labels if str(lab).strip().isdigit()}

    def named(m: re.Match, lead: str = "") -> str:
        digit = m.group(m.lastindex or 1)
        after = " ".join(m.string[m.end():].split()[:2])
        if digit not in digits or PLURAL_NOUN.search(after) or after.startswith("of them"):
            return m.group(0)
        return f"{lead}number {digit}"
    if digits:  # "blocks 1 and 3" -> "number 1 and number 3"
        text = _LABEL_LIST.sub(lambda m: re.sub(r"\b(\d+)\b", lambda d: f"number {d.group(1)}" if d.group(1) in digits
                                                else d.group(1), m.group(1)) if set(re.findall(r"\d+", m.group(1))) <= digits
                               else m.group(0), text)
        text = re.sub(r"\bthe\s+(?:other\s+)?(\d+)\b", named, text)
        # a bare label after a verb, a list word or a relation ("put 2 and then 4 on 6", "stack 3 on 1")
        text = _BARE_LABEL.sub(lambda m: named(m, m.group(1)), text)
    return text


__all__ = ["PLURAL_NOUN", "label_numbers"]
