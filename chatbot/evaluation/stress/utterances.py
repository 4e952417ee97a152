"""Seeded generator of hostile utterances for the dialog: `utterances(seed, n)` yields (kind, text).

Kinds, drawn by weight (most never reach physics, so ten thousand run in minutes):
random letters, real command words in wrong orders, very long lines, unicode (emoji,
CJK, right-to-left, combining marks, zero-width, lone surrogates), control characters
and terminal escapes, half-finished commands, answers out of turn, ambiguous commands
(so that the fuzz reaches the clarifying state and answers it with noise), slash-like
text, and a few well-formed commands that really pick and place.

The same seed gives the same sequence in every process (only `random.Random` is used).
"""

from __future__ import annotations

import random
import string
from collections.abc import Iterator

VERBS = ("pick up", "grab", "take", "get", "give me", "put", "place", "move", "point at", "show me", "drop",
         "stack", "undo", "reset", "put it down", "put it back", "what do you see", "help")
COLORS = ("red", "green", "blue", "yellow", "orange", "purple", "white", "black", "brown", "pink")
KINDS = ("block", "mug", "can", "bottle", "bowl", "ball", "duck", "teddy", "lego", "cup", "unicorn", "thing")
RELATIONS = ("on", "onto", "next to", "left of", "right of", "in front of", "behind", "in", "near", "between")
FILLERS = ("the", "a", "it", "that one", "the other one", "my", "your", "left", "right", "middle", "row",
           "column", "tower", "second", "last", "two", "three", "of", "small", "large", "please", "and", "not")
ANSWERS = ("yes", "no", "yeah", "nope", "no, the red one", "the other one", "neither", "cancel", "the left one",
           "this one", "yes please", "no no no", "both", "the blue one on the right", "maybe", "YES!", "n")
HALF = ("pick up the", "put the red block on", "put", "move it to the left of", "give me", "point at the",
        "put it on the", "stack the", "pick", "the", "put it", "grab the second", "take the block in the",
        "move the blue", "put the mug next", "I'm standing", "from where I", "on your")
AMBIGUOUS = ("pick up the block", "grab the mug", "pick up the ball", "give me the duck", "take the cup",
             "pick up the red block", "point at the block")
VALID = ("pick up the red block", "put it down", "undo", "pick up the blue mug", "put it back",
         "what do you see", "reset", "point at the duck", "I'm behind you", "from where I stand, the left block")
CONTROL = [chr(c) for c in range(0, 32)] + ["\x7f", "\x1b[31m", "\x1b[2J", "\x1b]0;title\x07", "\r\n", "\u0085",
                                            "\u2028", "\u2029", "\x9b"]
UNICODE = ["🤖", "🐍", "🦆", "日本語", "красный", "אדום", "أحمر", "e\u0301", "\u200b", "\u200d", "\ufeff", "\u202e",
           "ﬁ", "Ⅻ", "𝐫𝐞𝐝", "\ud800", "\udfff", "\U0010ffff", "\ufffd", "ß", "İ", "ǅ", "½", "٣"]
KIND_WEIGHTS = (("random_letters", 10), ("shuffled_words", 22), ("long_line", 3), ("unicode", 10),
                ("control", 10), ("half_finished", 12), ("answer", 14), ("ambiguous", 8), ("slashy", 3),
                ("mixed_case_punct", 6), ("valid", 2))


def _words(rng: random.Random, n: int) -> list[str]:
    pool = VERBS + COLORS + KINDS + RELATIONS + FILLERS
    return [rng.choice(pool) for _ in range(n)]


def _random_letters(rng: random.Random) -> str:
    alphabet = string.ascii_letters + string.digits + string.punctuation + "  "
    return "".join(rng.choice(alphabet) for _ in range(rng.randint(0, 60)))


def _shuffled(rng: random.Random) -> str:
    words = _words(rng, rng.randint(1, 12))
    rng.shuffle(words)
    return " ".join(words)


def _long(rng: random.Random) -> str:
    unit = rng.choice(["pick up the red block ", "a", "the " * 3, _shuffled(rng) + " ", "🤖", "\t"])
    return (unit * (rng.randint(200, 20_000) // max(1, len(unit))))[: rng.randint(400, 20_000)]


def _sprinkle(rng: random.Random, base: str, pool: list[str]) -> str:
    chars = list(base)
    for _ in range(rng.randint(1, 6)):
        chars.insert(rng.randint(0, len(chars)), rng.choice(pool))
    return "".join(chars)


def _unicode(rng: random.Random) -> str:
    if rng.random() < 0.3:
        return "".join(chr(rng.randint(0x80, 0x2FFFF)) for _ in range(rng.randint(1, 20)))
    return _sprinkle(rng, rng.choice(VALID + AMBIGUOUS + ANSWERS), UNICODE)


def _control(rng: random.Random) -> str:
    if rng.random() < 0.2:
        return "".join(rng.choice(CONTROL) for _ in range(rng.randint(1, 10)))
    return _sprinkle(rng, rng.choice(VALID + AMBIGUOUS + ANSWERS + HALF), CONTROL)


def _slashy(rng: random.Random) -> str:
    return rng.choice(["/", "//", "/help me", "/undo now", "\\reset", "/pick up the block", "/" + _shuffled(rng)])


def _mixed(rng: random.Random) -> str:
    text = rng.choice(VALID + AMBIGUOUS + HALF)
    text = "".join(c.upper() if rng.random() < 0.5 else c for c in text)
    return rng.choice(["", "...", "?!", " ,,, ", "'", '"']) + text + rng.choice(["", "!!!", "???", ";", " -- ", "\""])


_MAKERS = {
    "random_letters": _random_letters, "shuffled_words": _shuffled, "long_line": _long, "unicode": _unicode,
    "control": _control, "half_finished": lambda rng: rng.choice(HALF), "answer": lambda rng: rng.choice(ANSWERS),
    "ambiguous": lambda rng: rng.choice(AMBIGUOUS), "slashy": _slashy, "mixed_case_punct": _mixed,
    "valid": lambda rng: rng.choice(VALID),
}


def utterances(seed: int, n: int) -> Iterator[tuple[str, str]]:
    """`n` (kind, text) pairs, the same for the same seed (see the module docstring for the kinds)."""
    rng = random.Random(seed)
    names = [k for k, _ in KIND_WEIGHTS]
    weights = [w for _, w in KIND_WEIGHTS]
    for _ in range(n):
        kind = rng.choices(names, weights)[0]
        yield kind, _MAKERS[kind](rng)


__all__ = ["utterances", "KIND_WEIGHTS"]
