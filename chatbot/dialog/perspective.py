"""Whose left is meant: rewrite an utterance into the frame the grounders understand.

The grounders read unqualified directions (left, right, front, behind, near, far) as the
user's, from where `scene.user` says the user stands, and "your left" as the robot's
(world/frames.py). People also say "my left", "to the robot's left", "from where I
stand", "from your side", and "I'm standing behind you". This module turns those into
the two forms the grounders know, and reports a change of where the user stands so the
dialog can update the scene (INGRESS section 6.5 selects a viewpoint from possessive
keywords in the same way; we rewrite words instead of reprojecting boxes, because both
grounders already take the viewpoint as an input).
"""

from __future__ import annotations

import re
from dataclasses import dataclass

DIRECTIONS = r"(?:left|right|front|back|rear|side|leftmost|rightmost|far side|near side)"

# "from where I stand", "from my point of view", "as I see it": the user's frame (the default).
_USER_VIEW = re.compile(
    r",?\s*\b(?:from|in|by|as seen from)\s+(?:where\s+i(?:'m|\s+am)?\s+(?:stand(?:ing)?|sit(?:ting)?|am)"
    r"|my\s+(?:point\s+of\s+view|view(?:point)?|perspective|side|angle|position))\b,?"
    r"|,?\s*\bas\s+i\s+see\s+(?:it|them)\b,?",
    re.I,
)
# "from your side", "from where you stand", "from the robot's point of view": the robot's frame.
_ROBOT_VIEW = re.compile(
    r",?\s*\b(?:from|in|by|as seen from)\s+(?:where\s+you(?:'re|\s+are)?\s+(?:stand(?:ing)?|are|sit)?"
    r"|(?:your|the\s+robot'?s|the\s+arm'?s)\s+(?:point\s+of\s+view|view(?:point)?|perspective|side|angle|position))\b,?"
    r"|,?\s*\bas\s+you\s+see\s+(?:it|them)\b,?",
    re.I,
)
_ROBOTS = re.compile(rf"\b(?:the\s+)?(?:robot|arm)'?s\s+(?:own\s+)?({DIRECTIONS})\b", re.I)
_MY = re.compile(rf"\bmy\s+(?:own\s+)?({DIRECTIONS})\b", re.I)
_YOUR_OWN = re.compile(rf"\byour\s+own\s+({DIRECTIONS})\b", re.I)
# Bare directions that a robot-frame phrase ("from your side") should make the robot's.
_BARE = re.compile(r"\b(?:the\s+)?(left|right)(most)?\b", re.I)

# "I'm standing behind you", "I moved to your left", "I am across the table from you".
_WHERE = {
    "behind": r"behind\s+(?:you|the\s+robot|the\s+arm)|at\s+your\s+back",
    "front": r"in\s+front\s+of\s+(?:you|the\s+robot|the\s+arm)|across\s+(?:the\s+table\s+)?from\s+you"
             r"|across\s+the\s+table|opposite\s+(?:you|the\s+robot)|facing\s+you",
    "left": r"(?:on|at|to|by)\s+your\s+left(?:\s+side)?|(?:on|at|to)\s+the\s+robot'?s\s+left(?:\s+side)?",
    "right": r"(?:on|at|to|by)\s+your\s+right(?:\s+side)?|(?:on|at|to)\s+the\s+robot'?s\s+right(?:\s+side)?",
}
_MOVE = re.compile(
    r"\b(?:i\s*'?\s*m|i\s+am|i\s+have\s+moved|i'?ve\s+moved|i\s+moved|i\s+walked|i\s+went|now\s+i'?m|i\s+stand|i\s+sit)"
    r"\s+(?:now\s+)?(?:standing\s+|sitting\s+|over\s+|moving\s+|going\s+|walking\s+)?(?:(?:over\s+)?to\s+|over\s+)?"
    r"(?:now\s+)?(?P<where>" + "|".join(f"(?P<{k}>{v})" for k, v in _WHERE.items()) + r")(?:\s+now)?",
    re.I,
)


@dataclass(frozen=True)
class Perspective:
    """An utterance rewritten into the grounders' frame.

    `text` is what the grounders should read; `frame` is "user", "robot", or None when
    the utterance named no viewpoint; `user` is a new user position ("behind", ...) when
    the utterance said the user moved, else None; `notes` says what was rewritten.
    """

    text: str
    frame: str | None = None
    user: str | None = None
    notes: tuple[str, ...] = ()


def _tidy(text: str) -> str:
    text = re.sub(r"\s+", " ", text)
    text = re.sub(r"\s+([,.?!])", r"\1", text)
    text = re.sub(r"^[\s,]+|[\s,]+$", "", text)
    return re.sub(r",\s*,", ",", text)


def _make_robot_frame(text: str) -> str:
    """'the cup on the left' -> 'the cup on your left' (only where no whose-left is said)."""

    def repl(m: re.Match) -> str:
        before = text[max(0, m.start() - 6):m.start()].lower()
        if before.endswith(("your ", "my ")):
            return m.group(0)
        return f"your {m.group(1)}{m.group(2) or ''}"

    return _BARE.sub(repl, text)


def resolve(text: str) -> Perspective:
    """Rewrite `text` so that its directions are in the frame the grounders understand.

    Args:
        text: one utterance, already cleaned of control characters.

    Returns:
        A Perspective: the rewritten text, the frame it named (or None), a new user
        position if the utterance said where the user now stands, and notes.
    """
    notes: list[str] = []
    frame: str | None = None
    user: str | None = None
    move = _MOVE.search(text)
    if move:
        user = next(k for k in _WHERE if move.group(k))
        notes.append(f"user now stands {user}")
        text = text[:move.start()] + text[move.end():]
        text = re.sub(r"^\s*(?:,|and|so|now|then)\b\s*", "", text, flags=re.I).strip()
        text = re.sub(r"^(?:,|and|so|now|then)\s+", "", text, flags=re.I)
    if _ROBOT_VIEW.search(text):
        text = _ROBOT_VIEW.sub(" ", text)
        text = _make_robot_frame(text)
        frame = "robot"
        notes.append("directions from the robot's side")
    if _USER_VIEW.search(text):
        text = _USER_VIEW.sub(" ", text)
        frame = frame or "user"
        notes.append("directions from the user's side")
    if _ROBOTS.search(text):
        text = _ROBOTS.sub(lambda m: f"your {m.group(1)}", text)
        frame = frame or "robot"
        notes.append("'the robot's' read as 'your'")
    if _YOUR_OWN.search(text):
        text = _YOUR_OWN.sub(lambda m: f"your {m.group(1)}", text)
    if re.search(r"\byour\s+" + DIRECTIONS, text, re.I):
        frame = frame or "robot"
    if _MY.search(text):
        # Unqualified directions already are the user's: "on my left" reads "on the left".
        text = _MY.sub(lambda m: f"the {m.group(1)}", text)
        text = re.sub(r"\bthe the\b", "the", text, flags=re.I)
        frame = frame or "user"
        notes.append("'my' directions are the user's")
    return Perspective(text=_tidy(text), frame=frame, user=user, notes=tuple(notes))


__all__ = ["Perspective", "resolve"]
