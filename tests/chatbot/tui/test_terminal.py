"""`robochat` in a real terminal: tmux runs `python -m chatbot.cli` on a pseudo-terminal of a given
size, the test resizes it, pastes (bracketed) and types into it, and reads the screen back with
`capture-pane`. No Pilot, no size set by the test inside the app: what a person would see.

Every wait polls the captured screen until a generous deadline and fails with the last screen
(the machine may be a loaded two-core box; nothing here is timed). Skipped only when tmux is
missing (`make setup` and `.ci/run` install it).
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import sys
import time
from collections.abc import Callable
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]
TMUX = shutil.which("tmux")
READY_S = 180  # a cold start on a busy machine: imports, the dialog's own process, the sim
TURN_S = 120

pytestmark = pytest.mark.skipif(TMUX is None, reason="tmux not found: install it (apt-get install tmux; "
                                                      "`make setup` and .ci/run do) to run the real-terminal tests")


class Terminal:
    """One tmux server (its own socket) with one window running robochat."""

    def __init__(self, name: str, tmp_path: Path) -> None:
        self.socket = name
        self.tmp_path = tmp_path
        self.transcript = tmp_path / "t.yaml"

    def tmux(self, *args: str, check: bool = True) -> str:
        done = subprocess.run([TMUX, "-L", self.socket, *args], capture_output=True, text=True, timeout=30)
        if check and done.returncode != 0:
            raise AssertionError(f"tmux {' '.join(args)} failed: {done.stderr.strip()}")
        return done.stdout

    def start(self, columns: int, rows: int, scene: Path, env: str = "", grounder: str = "adcg") -> None:
        """robochat on a `columns` x `rows` terminal; when it exits, the pane says how and stays."""
        command = (f"cd {ROOT} && {env} {sys.executable} -m chatbot.cli --scene {scene} --grounder {grounder} "
                   f"--transcript {self.transcript}; echo \"robochat exited $?\"; sleep 600")
        self.tmux("-f", os.devnull, "new-session", "-d", "-s", "robochat", "-x", str(columns), "-y", str(rows),
                  command)

    def screen(self) -> list[str]:
        return self.tmux("capture-pane", "-p", "-t", "robochat").rstrip("\n").split("\n")

    def wait_for(self, what: str, test: Callable[[list[str]], bool], timeout: float) -> list[str]:
        deadline = time.monotonic() + timeout
        while True:
            lines = self.screen()
            if test(lines):
                return lines
            if time.monotonic() > deadline:
                shown = "\n".join(lines)
                raise AssertionError(f"after {timeout} s the terminal still did not show {what}; it shows:\n{shown}")
            time.sleep(0.25)

    def resize(self, columns: int, rows: int) -> None:
        self.tmux("resize-window", "-t", "robochat", "-x", str(columns), "-y", str(rows))

    def paste(self, text: str, bracketed: bool = True) -> None:
        """Paste `text` as a terminal does: bracketed (`-p`, the app asked for it), or as bare
        keys, each newline an enter, as from a terminal that knows no bracketed paste."""
        buffer = self.tmp_path / "paste.txt"
        buffer.write_text(text)
        self.tmux("load-buffer", "-b", "lines", str(buffer))
        self.tmux("paste-buffer", *(["-p"] if bracketed else []), "-b", "lines", "-t", "robochat")

    def type(self, line: str) -> None:
        self.tmux("send-keys", "-t", "robochat", "-l", line)
        self.tmux("send-keys", "-t", "robochat", "Enter")

    def close(self) -> None:
        self.tmux("kill-server", check=False)


@pytest.fixture
def terminal(tmp_path, request):
    term = Terminal(f"robochat-test-{os.getpid()}-{request.node.name[:40]}", tmp_path)
    yield term
    term.close()


def screen_size_is(columns: int, rows: int) -> Callable[[list[str]], bool]:
    """The app fills the terminal: its top border runs the whole width, the footer is on the last row."""
    def test(lines: list[str]) -> bool:
        return (len(lines) == rows and len(lines[0].rstrip()) == columns and lines[0].startswith("╭")
                and "^p palette" in lines[-1] and "Quit" in lines[-1])
    return test


def ready(lines: list[str]) -> bool:
    return any("[ready]" in line for line in lines)


def robot_lines(lines: list[str]) -> str:
    """The conversation column's text joined up (the log wraps replies across rows)."""
    width = next(i for i, ch in enumerate(lines[0]) if ch == "╮")
    return " ".join(line[1:width].strip() for line in lines[1:-4])


def in_order(log: str, items: list[str]) -> bool:
    """Each of `items` found in `log`, each after the one before."""
    at = 0
    for item in items:
        at = log.find(item, at)
        if at < 0:
            return False
        at += len(item)
    return True


def settled(columns: int, rows: int) -> Callable[[list[str]], bool]:
    """The app fills the terminal and has redrawn the map panel for it (a frame or two after the
    resize itself): the legend's first line is in view."""
    def test(lines: list[str]) -> bool:
        return screen_size_is(columns, rows)(lines) and bool(re.search(r"b1 red +small +block", "\n".join(lines)))
    return test


def check_layout(lines: list[str], columns: int) -> None:
    text = "\n".join(lines)
    assert "legend (b block" in text and re.search(r"b1 red +small +block", text), text
    assert re.search(r"\+-+R-+\+", text), text  # the map's top edge, whole
    assert all(len(line.rstrip()) <= columns for line in lines), text
    status = next(line for line in lines if "[ready]" in line)
    assert "four_front" in status and "t.yaml" in status, text  # the status line holds it all, on one row


def test_it_fills_a_140x45_terminal_follows_a_resize_and_takes_pastes_and_fast_typing(terminal, data_dir):
    # COLUMNS/LINES that disagree with the terminal must not pin the size (nor must fd 1 on /dev/null).
    terminal.start(140, 45, data_dir / "scenes" / "four_front.json", env="COLUMNS=80 LINES=24")
    lines = terminal.wait_for("robochat ready at 140x45", lambda s: ready(s) and settled(140, 45)(s), READY_S)
    check_layout(lines, 140)
    assert "pybullet build time" not in "\n".join(lines)

    terminal.paste("pick up the red block\nput it down\nwhat are you holding?\n")
    terminal.type("pick up the blue block")
    time.sleep(0.02)
    terminal.type("what are you holding?")
    terminal.paste("put it down\npick up the green block\n", bracketed=False)
    replies = ["I picked up the small red block (1).", "I put the small red block (1) down.",
               "Nothing: my gripper is empty.", "I picked up the small blue block (2).",
               "holding the small blue block (2)", "I put the small blue block (2) down.",
               "I picked up the small green block (3)."]

    def all_answered(s: list[str]) -> bool:
        return ready(s) and "(queued)" not in robot_lines(s) and replies[-1] in robot_lines(s)

    lines = terminal.wait_for("all seven lines answered", all_answered, TURN_S * 7)
    log = robot_lines(lines)
    said = ["you> pick up the red block", replies[0], "you> put it down", replies[1], "you> what are you holding?",
            replies[2], "you> pick up the blue block", replies[3], "you> what are you holding?", replies[4],
            "you> put it down", replies[5], "you> pick up the green block", replies[6]]
    assert in_order(log, said), log  # each line once, answered right under it
    assert log.count("you> ") == 7 and "Nothing typed" not in log, log

    terminal.resize(80, 24)
    lines = terminal.wait_for("the app and its map redrawn at 80x24", settled(80, 24), TURN_S)
    assert replies[-1] in robot_lines(lines)  # the log still shows its last turn
    check_layout(lines, 80)
    transcript = terminal.transcript.read_text()
    recorded = re.findall(r"- user: (.*)", transcript)  # questions about the table move nothing and are not turns
    assert recorded == ["pick up the red block", "put it down", "pick up the blue block", "put it down",
                        "pick up the green block"], transcript


def test_at_80x24_everything_shows_and_a_paste_is_three_turns_in_order(terminal, data_dir):
    terminal.start(80, 24, data_dir / "scenes" / "four_front.json")
    terminal.type("what are you holding?")  # typed at once: before Python is up, or while the models load
    lines = terminal.wait_for("robochat ready at 80x24 and the typed-ahead line answered",
                              lambda s: ready(s) and settled(80, 24)(s) and "gripper is empty" in robot_lines(s),
                              READY_S)
    assert in_order(robot_lines(lines), ["you> what are you holding?", "robot> Nothing: my gripper is empty."])
    check_layout(lines, 80)
    conversation = next(i for i, ch in enumerate(lines[0]) if ch == "╮") + 1
    assert conversation >= 36, lines[0]  # the conversation column keeps a readable width (28 before)

    terminal.paste("pick up the green block\nput it down\npick up the yellow block\n")
    answers = ["you> pick up the green block", "picked up the small green block (3)", "you> put it down",
               "put the small green block (3) down", "you> pick up the yellow block",
               "picked up the small yellow block (4)"]

    def answered(s: list[str]) -> bool:
        return ready(s) and answers[-1] in robot_lines(s)

    lines = terminal.wait_for("the three pasted lines answered", answered, TURN_S * 3)
    log = robot_lines(lines)
    assert in_order(log, answers), log
    assert log.count("you> ") == 4, log  # the typed-ahead line and the three pasted, each once
    assert "gripper: holding b4" in "\n".join(lines)  # the map panel's gripper line, in view


@pytest.mark.parametrize("how", ["SIGTERM", "SIGHUP", "ctrl+c", "terminal closed", "terminal closed mid-quit"])
def test_signals_and_ctrl_c_restore_the_terminal_and_keep_the_transcript(terminal, data_dir, how):
    import signal

    # auto loads the neural grounder too: its slower shutdown is what a closing window could catch
    terminal.start(100, 30, data_dir / "scenes" / "four_front.json", grounder="auto" if "mid-quit" in how else "adcg")
    terminal.wait_for("robochat ready", ready, READY_S)
    terminal.type("pick up the red block")
    terminal.wait_for("the pick answered", lambda s: "picked up the small red block" in "\n".join(s), TURN_S)
    pid = int(terminal.tmux("display-message", "-p", "-t", "robochat", "#{pane_pid}").strip())
    app = _child_running_robochat(pid)
    if how == "ctrl+c":
        terminal.tmux("send-keys", "-t", "robochat", "C-c")
    elif how == "terminal closed":
        terminal.close()  # the pty goes away: the kernel hangs up the app (SIGHUP)
    elif how == "terminal closed mid-quit":
        # Quit during a turn, and the window closed while the app shuts down: Textual's input
        # thread then never stopped and kept the process alive, spinning on the hung-up terminal.
        terminal.type("put it down next to the blue block")
        terminal.tmux("send-keys", "-t", "robochat", "C-q")
        time.sleep(1.5)
        terminal.close()
    else:
        os.kill(app, getattr(signal, how))
    if not how.startswith("terminal closed"):
        # Back on the normal screen, in cooked mode: the shell's echo prints where the transcript is.
        lines = terminal.wait_for("robochat gone and the shell's screen back",
                                  lambda s: any(line.startswith("robochat exited") for line in s), TURN_S)
        text = "\n".join(lines)
        assert "╭" not in text and "robochat: the transcript is in" in text, text
        code = 0 if how == "ctrl+c" else 128 + getattr(signal, how)
        assert f"robochat exited {code}" in text, text
    else:
        deadline = time.monotonic() + TURN_S
        while _alive(app) and time.monotonic() < deadline:
            time.sleep(0.25)
        if _alive(app):
            os.kill(app, signal.SIGKILL)  # not left behind for the rest of the run
            raise AssertionError("robochat was still running after its terminal closed")
    assert "pick up the red block" in terminal.transcript.read_text()


def _child_running_robochat(shell_pid: int) -> int:
    """The pid of `python -m chatbot.cli` under the pane's shell."""
    deadline = time.monotonic() + 30
    while time.monotonic() < deadline:
        for entry in Path("/proc").iterdir():
            if not entry.name.isdigit():
                continue
            try:
                stat = (entry / "stat").read_text()
                cmdline = (entry / "cmdline").read_bytes()
            except OSError:
                continue
            ppid = int(stat.rsplit(")", 1)[1].split()[1])
            if ppid == shell_pid and b"chatbot.cli" in cmdline:
                return int(entry.name)
        time.sleep(0.2)
    raise AssertionError(f"no robochat process under the pane's shell {shell_pid}")


def _alive(pid: int) -> bool:
    try:
        stat = (Path("/proc") / str(pid) / "stat").read_text()
    except OSError:
        return False
    return stat.rsplit(")", 1)[1].split()[0] != "Z"
