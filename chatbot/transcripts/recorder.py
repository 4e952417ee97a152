"""Recording a conversation as it happens: one transcript file per scene, one turn per append.

`Recorder(path)` appends each turn (what was typed, an `expect` block derived from what
happened, the reply, the world digest) to a transcript YAML file before the reply is
shown, so a crash loses no turn. `path` None picks a timestamped file under
$ROBOCHAT_HOME/transcripts (default ~/.robochat/transcripts); `path` False records to
a private temporary file instead (no autosave for the user, yet memory stays flat over
a long conversation). A file that cannot be written falls back to memory and says so
in the log; the conversation goes on.
"""

from __future__ import annotations

import logging
import os
import shutil
import tempfile
import time
import weakref
from pathlib import Path
from typing import Any

from chatbot.dialog.events import Asked, Grounded, Picked, Placed, Refused, Undone
from chatbot.dialog.reply import Reply
from chatbot.transcripts.format import TranscriptWriter, turn_text

log = logging.getLogger(__name__)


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


def _unlink(name: str) -> None:
    try:
        os.unlink(name)
    except OSError:
        pass


class Recorder:
    """The transcript of one conversation (see the module docstring).

    Raises:
        FileExistsError: an explicit `path` that already exists (never overwritten).
    """

    def __init__(self, path: str | Path | None | bool, header: str):
        self.header = header
        self._writer: TranscriptWriter | None = None
        self._memory: list[str] | None = None  # only when the file cannot be written
        if path is False:
            self.path: Path | None = None
            return
        self.path = Path(path).expanduser() if path else default_transcript_path()
        if path and self.path.exists():
            raise FileExistsError(f"{self.path} already exists; choose another transcript file "
                                  "(robochat never overwrites one)")

    def record(self, turn: dict[str, Any], reply: Reply, digest: str | None) -> None:
        """Append one turn with its derived `expect`, the reply text and the world digest."""
        entry = dict(turn)
        expect = expect_from(reply)
        if expect and "user" in entry:
            entry["expect"] = expect
        entry["robot"] = reply.text
        if digest is not None:
            entry["digest"] = digest
        try:
            if self._memory is not None:
                self._memory.append(turn_text(entry))
                return
            if self._writer is None:
                self._writer = self._open()
            self._writer.append(entry)
        except OSError as exc:
            log.warning("transcript %s not written: %s; keeping the turns in memory", self.path, exc)
            self._memory = [turn_text(entry)]
            self._writer, self.path = None, None

    def _open(self) -> TranscriptWriter:
        if self.path is not None:
            return TranscriptWriter(self.path, self.header)
        fd, name = tempfile.mkstemp(prefix="robochat-turns-", suffix=".yaml")
        os.close(fd)
        os.unlink(name)  # the writer creates it afresh, exclusively
        writer = TranscriptWriter(name, self.header, sync=False)
        weakref.finalize(self, _unlink, name)
        return writer

    def save(self, path: Path) -> Path:
        """Copy the transcript so far to `path` (the caller has checked it may be written)."""
        if self._writer is not None:
            if path.resolve() != self._writer.path.resolve():
                shutil.copyfile(self._writer.path, path)
        else:
            path.write_text(self.header + "".join(self._memory or []), encoding="utf-8")
        return path

    def rotate(self, header: str) -> None:
        """A new scene starts a new file beside the old one (name~2.yaml, ~3, ...)."""
        self.header = header
        if self._writer is not None and self.path is None:
            _unlink(str(self._writer.path))
        elif self._writer is not None and self.path is not None:
            stem, n = self.path.stem.rsplit("~", 1)[0], 2
            while (self.path.with_name(f"{stem}~{n}{self.path.suffix}")).exists():
                n += 1
            self.path = self.path.with_name(f"{stem}~{n}{self.path.suffix}")
        self._writer = None
        if self._memory is not None:
            self._memory = []

    def close(self) -> None:
        if self._writer is not None:
            self._writer.close()


__all__ = ["Recorder", "default_transcript_path", "expect_from"]
