"""`robochat --no-tui`: the conversation over standard input and output, so it can be piped and
scripted. Each line (an instruction or a slash command) is echoed after `you>`, the reply follows
after `robot>`, and the map is printed whenever it changed. Progress goes to stderr; the exit
status is 0 at the end of input or on /quit.
"""

from __future__ import annotations

import argparse
import sys
from typing import TextIO

from chatbot.app.commands import Outcome, Session, printable
from chatbot.app.startup import StartConfig, StartError, check_start, scene_map, start_session
from chatbot.dialog.line_bounds import read_line
from chatbot.text_safety import safe_text
from world.scene import SceneError


def _print_outcome(outcome: Outcome, out: TextIO, last_map: str) -> str:
    """Print one outcome; returns the map now on screen (printed only when it changed)."""
    for turn in outcome.turns:
        out.write(f"you> {printable(turn.user)}\n")
        out.write(_indent("robot> ", turn.reply.text) + "\n")
        if not turn.ok:
            out.write(f"  !! {turn.problem}\n")
    out.write(_indent("robot> ", outcome.text) + "\n")
    reply = outcome.reply or (outcome.turns[-1].reply if outcome.turns else None)
    if reply is not None and reply.scene_ascii and reply.scene_ascii != last_map:
        out.write(reply.scene_ascii.rstrip("\n") + "\n")
        return reply.scene_ascii
    return last_map


def _indent(prefix: str, text: str) -> str:
    pad = " " * len(prefix)
    lines = text.splitlines() or [""]
    return "\n".join([prefix + lines[0]] + [pad + line for line in lines[1:]])


class SafeOutput:
    """A text stream that writes everything through `safe_text`: a label, a name or a file name
    from a file never reaches the terminal as an escape sequence, a bidi override or a lone
    surrogate (which would stop the console with a UnicodeEncodeError)."""

    def __init__(self, out: TextIO) -> None:
        self._out = out

    def write(self, text: str) -> int:
        return self._out.write(safe_text(text, multiline=True))

    def flush(self) -> None:
        self._out.flush()


def converse(session: Session, lines: TextIO, out: TextIO, first_map: str = "", interactive: bool = False) -> int:
    """Feed every line of `lines` through `session`, printing each exchange. Returns 0 at the end
    of input or after /quit. `interactive` (a person at a terminal) prompts instead of echoing."""
    last_map = first_map
    out = out if isinstance(out, SafeOutput) else SafeOutput(out)
    while True:
        if interactive:
            out.write("you> ")
            out.flush()
        line = read_line(lines)  # at most MAX_LINE characters kept: a 50 MB line is skipped, not stored
        if line is None:
            out.write("\n" if interactive else "")
            break
        if not interactive:
            out.write(f"you> {printable(line)}\n")
        outcome = session.run(line)
        last_map = _print_outcome(outcome, out, last_map)
        out.flush()
        if outcome.quit:
            break
    return 0


def _progress(fraction: float | None, message: str) -> None:
    done = "" if fraction is None else f" ({fraction:.0%})"
    print(safe_text(f"robochat: {message}{done}"), file=sys.stderr, flush=True)


def run_console(args: argparse.Namespace) -> int:
    """Entry point for `robochat --no-tui`. A bad --scene raises SceneError (cli.py reports it, exit 2)."""
    config = StartConfig.from_args(args)
    if hasattr(sys.stdin, "reconfigure"):
        sys.stdin.reconfigure(errors="replace")  # a stray byte that is not UTF-8 is a character, not a crash
    try:
        check_start(config)
        session = start_session(config, progress=_progress)
    except (StartError, FileExistsError) as exc:
        print(f"robochat: {safe_text(exc)}", file=sys.stderr)
        return 2
    except SceneError:
        raise  # cli.py names the file and exits 2
    except Exception as exc:  # noqa: BLE001 - a start-up fault is a sentence, not a traceback
        print(f"robochat: could not start the dialog ({type(exc).__name__}: {safe_text(exc)}); "
              "`make setup` reinstalls the dependencies", file=sys.stderr)
        return 1
    dialog = session.dialog
    first_map = scene_map(dialog.scene)
    SafeOutput(sys.stdout).write(first_map.rstrip("\n") + "\n")
    from world.load_notes import load_notes  # after start-up, which has loaded pybullet already

    for note in load_notes(dialog.scene):
        print(safe_text(f"robochat: scene: {note}"), file=sys.stderr, flush=True)
    status = dialog.state if isinstance(dialog.state, dict) else {}
    print(safe_text(f"robochat: scene {status.get('scene', '?')}, grounder {status.get('grounder', '?')}, "
                    f"policy {status.get('policy', '?')}, user {status.get('user', '?')}; "
                    f"transcript {dialog.transcript_path}"), file=sys.stderr, flush=True)
    try:
        return converse(session, sys.stdin, sys.stdout, first_map, interactive=sys.stdin.isatty())
    finally:
        close = getattr(dialog, "close", None)
        if close is not None:
            close()  # the transcript is already on disk turn by turn; this releases the file and the sim


__all__ = ["run_console", "converse", "SafeOutput"]
