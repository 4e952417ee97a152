"""Input lines bounded where they are read: a 50 MB paste never becomes a 50 MB string.

`read_line(stream)` reads at most MAX_LINE characters of one line and skips the rest of it in
small pieces, counting them; a line that was longer comes back cut, with a marker that says
how long it was (`cut_line`). The dialog applies `cut_line` to whatever reaches it (the TUI's
input, a script), so what it answers and what the transcript records are the same text:
replaying the recorded line gives the same reply, and the reply says the line was cut.

    "pick up ...<10,000 characters> [line cut: 52428800 characters in all]"
"""

from __future__ import annotations

import re
from typing import TextIO

MAX_LINE = 10_000  # 20 times the longest instruction the dialog takes; a recorded turn stays small
_PIECE = 65_536
_MARKER = " [line cut: {n} characters in all]"
_MARKER_RE = re.compile(r" \[line cut: (\d+) characters in all\]\Z")


def cut_line(text: str, total: int | None = None) -> str:
    """`text` if it is at most MAX_LINE characters, else its first MAX_LINE with the marker.

    Args:
        text: the line (already without its newline).
        total: the line's real length, when `text` is already only its start (`read_line`).
    """
    n = len(text) if total is None else total
    if n <= MAX_LINE and cut_length(text) is None:
        return text
    if cut_length(text) is not None and len(text) <= MAX_LINE + 40:
        return text  # already cut (a replayed line): keep it as recorded
    return text[:MAX_LINE] + _MARKER.format(n=n)


def cut_length(text: str) -> int | None:
    """The original length of a line cut by `cut_line`, or None for a line that was not cut."""
    m = _MARKER_RE.search(text[-60:]) if isinstance(text, str) else None
    return int(m.group(1)) if m else None


def read_line(stream: TextIO, limit: int = MAX_LINE) -> str | None:
    """One line of `stream` without its line ending, cut (with the marker) past `limit` characters;
    None at the end of input. Memory stays O(limit) however long the line is."""
    head = stream.readline(limit + 1)
    if not head:
        return None
    if head.endswith("\n") or len(head) <= limit:
        return head.rstrip("\r\n")
    total = len(head)
    while True:
        piece = stream.readline(_PIECE)
        if not piece:
            break
        if piece.endswith("\n"):
            total += len(piece) - 1
            break
        total += len(piece)
    return cut_line(head[:limit], total)


__all__ = ["MAX_LINE", "cut_line", "cut_length", "read_line"]
