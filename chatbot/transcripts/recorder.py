"""Recording a conversation as it happens: one transcript file per scene, one turn per append.

`Recorder(path)` appends each turn (what was typed, an `expect` block derived from what
happened, the reply, the world digest) to a transcript YAML file before the reply is
shown, so a crash loses no turn; every file it writes replays. `path` None picks a
timestamped file under $ROBOCHAT_HOME/transcripts (default ~/.robochat/transcripts);
`path` False keeps the turns in memory only (no autosave; `/save` still works). A turn that
cannot be written is kept in memory and written with the next one; the reply says so.
"""

from __future__ import annotations

import logging
import os
import time
from pathlib import Path
from typing import Any

from chatbot.dialog.events import Asked, Grounded, Picked, Placed, Refused, Undone
from chatbot.dialog.reply import Reply
from chatbot.text_safety import safe_name, safe_text
from chatbot.transcripts.format import MAX_BYTES, continuation_header, turn_text
from chatbot.transcripts.turn_log import TurnLog, write_new

log = logging.getLogger(__name__)
# A part of a recording stays this far under what replay reads, so that the file always loads.
PART_BYTES = MAX_BYTES - 100_000


def default_transcript_path() -> Path:
    """A new timestamped file under $ROBOCHAT_HOME/transcripts (default ~/.robochat/transcripts)."""
    home = Path(os.environ.get("ROBOCHAT_HOME") or Path.home() / ".robochat").expanduser()
    stamp = time.strftime("%Y%m%d-%H%M%S")
    base = home / "transcripts" / f"{stamp}-{os.getpid()}"
    path, n = base.with_suffix(".yaml"), 1
    while path.exists():
        n += 1
        path = base.with_name(f"{base.name}-{n}.yaml")
    return path


def expect_from(reply: Reply) -> dict[str, Any]:
    """The `expect` block a recorded turn gets, so that a recording replays as a test."""
    out: dict[str, Any] = {}
    for e in reply.events:
        if isinstance(e, Grounded):
            out["grounder"] = e.grounder
        elif isinstance(e, Asked):
            out["asks"] = True
        elif isinstance(e, Picked):
            out["picks"] = e.object
        elif isinstance(e, Placed) and e.onto is not None:
            out["places"] = {"object": e.object, "onto": e.onto}
        elif isinstance(e, Placed) and e.position:
            out["places"] = {"object": e.object, "near": list(e.position)}
        elif isinstance(e, Refused):
            out["refuses"] = True
        elif isinstance(e, Undone):  # what this turn picked so far was put back ("move X next to Y": no room)
            out.pop("picks", None)
            out.pop("places", None)
    return out


class Recorder:
    """The transcript of one conversation (see the module docstring).

    Every turn is kept in memory (a few hundred bytes each) and written to the file before the
    reply is shown. A turn that cannot be written (disk full, a size limit, the file swapped
    for a link) stays pending: `record` returns a sentence saying so, the file keeps ending on
    the last whole turn, and the next turn tries to write every pending one again. Past
    `part_bytes` the recording continues in `NAME.part2.yaml`, ... (each part names the one
    before it in `continues:`), so that no file grows past what replay reads.

    Raises:
        FileExistsError: an explicit `path` that already exists (never overwritten).
    """

    def __init__(self, path: str | Path | None | bool, header: str, part_bytes: int | None = None):
        self.header = header
        self.part_bytes = part_bytes or PART_BYTES
        self._turns: list[str] = []  # this scene's turns, as written
        self._written = 0  # how many of them are on disk
        self._log: TurnLog | None = None
        self.problem: str | None = None  # why the last write failed; None once everything is on disk
        if path is False:
            self.path: Path | None = None
            self._first: Path | None = None
            return
        self.path = Path(path).expanduser() if path else default_transcript_path()
        if path and (self.path.exists() or self.path.is_symlink()):
            raise FileExistsError(f"{safe_name(self.path)} already exists; choose another transcript file "
                                  "(robochat never overwrites one)")
        self._first = self.path

    @property
    def pending(self) -> int:
        """Turns recorded in memory but not (yet) in the file."""
        return len(self._turns) - self._written if self._first is not None else 0

    def record(self, turn: dict[str, Any], reply: Reply, digest: str | None) -> str | None:
        """Keep one turn (with its derived `expect`, the reply text and the world digest) and write
        every pending turn to the file. Returns None when the file holds them all, else a
        sentence for the person: what was not written, why, and what to do."""
        entry = dict(turn)
        expect = expect_from(reply)
        if expect and "user" in entry:
            entry["expect"] = expect
        entry["robot"] = reply.text
        if digest is not None:
            entry["digest"] = digest
        self._turns.append(turn_text(entry))
        return self._flush()

    def _flush(self) -> str | None:
        if self._first is None or self._written == len(self._turns):
            return None
        try:
            if self._log is None:
                self.path.parent.mkdir(parents=True, exist_ok=True)
                self._log = TurnLog.create(self.path, self._part_header())
            while self._written < len(self._turns):
                chunk, n = self._chunk(self.part_bytes - self._log.size)
                if not n:  # the part is full: the next one continues it
                    self._next_part()
                    continue
                self._log.append(chunk)
                self._written += n
        except (OSError, FileExistsError) as exc:
            self.problem = str(exc)
            log.warning("transcript not written: %s", exc)
            return (f"(Autosave: {self.pending} turn(s) not written: {safe_text(exc)}. "
                    "They are kept in memory and written with the next turn; /save FILE writes the whole "
                    "conversation now.)")
        self.problem = None
        return None

    def _chunk(self, room: int) -> tuple[str, int]:
        """The pending turns that fit in `room` bytes (at least one when the part holds no turn yet)."""
        texts, size = [], 0
        part_empty = self._log is not None and self._log.size == len(self._part_header().encode())
        for text in self._turns[self._written:]:
            n = len(text.encode("utf-8"))
            if size + n > room and (texts or not part_empty):
                break
            texts.append(text)
            size += n
        return "".join(texts), len(texts)

    def _part_header(self) -> str:
        if self.path == self._first:
            return self.header
        return continuation_header(self.header, self._previous.name)

    def _next_part(self) -> None:
        assert self._first is not None and self.path is not None
        self._previous = self.path
        stem, n = self._first.stem, 2
        while self._first.with_name(f"{stem}.part{n}{self._first.suffix}").exists():
            n += 1
        self.path = self._first.with_name(f"{stem}.part{n}{self._first.suffix}")
        self._log = None
        self._log = TurnLog.create(self.path, self._part_header())

    def text(self) -> str:
        """The whole transcript of this scene so far, from memory (every turn, written or not)."""
        return self.header + "".join(self._turns)

    def save(self, path: Path, overwrite: bool = False) -> Path:
        """Write the whole conversation so far (from memory) to `path`, opened without following
        links; past MAX_BYTES it continues in `path` .part2.yaml, ... as the autosave does.

        Raises:
            FileExistsError: `path` (or a part) exists and `overwrite` is False.
            TurnLogError: the file could not be written (the message says why).
        """
        path = Path(path)
        parts = _split(self.header, self._turns, self.part_bytes)
        names = [path] + [path.with_name(f"{path.stem}.part{i}{path.suffix}") for i in range(2, len(parts) + 1)]
        for i, (name, turns) in enumerate(zip(names, parts)):
            header = self.header if i == 0 else continuation_header(self.header, names[i - 1].name)
            write_new(name, header + "".join(turns), overwrite=overwrite)
        return path

    def rotate(self, header: str) -> None:
        """A new scene starts a new file beside the old one (name~2.yaml, ~3, ...)."""
        self.header = header
        self._turns, self._written, self._log, self.problem = [], 0, None, None
        if self._first is not None:
            stem, n = self._first.stem.rsplit("~", 1)[0], 2
            while (self._first.with_name(f"{stem}~{n}{self._first.suffix}")).exists():
                n += 1
            self._first = self.path = self._first.with_name(f"{stem}~{n}{self._first.suffix}")

    def close(self) -> None:
        """Nothing stays open between turns; kept so that callers can say they are done."""


def _split(header: str, turns: list[str], part_bytes: int) -> list[list[str]]:
    """Turns grouped into parts of at most `part_bytes` each (at least one turn per part)."""
    parts: list[list[str]] = [[]]
    size = len(header.encode("utf-8")) + 40  # the 'continues:' line of a later part
    for text in turns:
        n = len(text.encode("utf-8"))
        if parts[-1] and size + n > part_bytes:
            parts.append([])
            size = len(header.encode("utf-8")) + 40
        parts[-1].append(text)
        size += n
    return parts


__all__ = ["Recorder", "default_transcript_path", "expect_from", "PART_BYTES"]
