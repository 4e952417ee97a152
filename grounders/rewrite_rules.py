"""A table of regex rewrites applied in order, with the kinds of change that fired: the loop the
phrasing rewriters (grounders/adcg/counting.py, board.py) share."""

from __future__ import annotations

import re
from collections.abc import Callable, Iterable

Rule = tuple[re.Pattern[str], str | Callable[[re.Match[str]], str], str]  # pattern, replacement, what it reads


def apply(rules: Iterable[Rule], text: str) -> tuple[str, list[str]]:
    """(the text after every rule, in order, with spaces tidied; the kinds that changed it, each once)."""
    fired = []
    for pattern, replacement, what in rules:
        new = pattern.sub(replacement, text)
        if new != text:
            fired.append(what)
            text = new
    return re.sub(r"\s+", " ", text).strip(), list(dict.fromkeys(fired))


__all__ = ["Rule", "apply"]
