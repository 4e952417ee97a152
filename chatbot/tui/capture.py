"""Text and SVG captures of the TUI after a scripted conversation (for the README and the tests).

`python -m chatbot.tui.capture --svg out.svg "pick up the duck" "the yellow one"` starts the
app headless on the default scene (or --scene FILE), types each line with real keys, waits for
every turn, prints the screen as plain text and writes the SVG where --svg names (never over an
existing file). Progress on stderr.
"""

from __future__ import annotations

import argparse
import asyncio
import io
import sys
import time
from pathlib import Path

from rich.console import Console

from chatbot.app.startup import StartConfig
from chatbot.clarify.policies import DEFAULT_POLICY, POLICIES
from chatbot.tui.app import RobochatApp
from grounders.router import DEFAULT_MODE, MODES


def screen_text(app: RobochatApp) -> str:
    """The current screen as plain text, one line per terminal row (what export_screenshot draws)."""
    width, height = app.size
    console = Console(width=width, height=height, file=io.StringIO(), record=True, color_system=None,
                      legacy_windows=False, safe_box=False)
    console.print(app.screen._compositor.render_update(full=True))  # the same render the SVG export uses
    return "\n".join(line.rstrip() for line in console.export_text().splitlines())


async def wait_idle(pilot, timeout: float = 120.0) -> None:
    """Wait until the chat screen has run everything it was given."""
    deadline = time.monotonic() + timeout
    while not pilot.app.chat.idle:
        if time.monotonic() > deadline:
            raise TimeoutError(f"the chat screen was still busy after {timeout} s")
        await pilot.app.workers.wait_for_complete()
        await pilot.pause(0.05)
    await pilot.pause()


async def capture(config: StartConfig, lines: list[str], size: tuple[int, int]) -> tuple[str, str]:
    """(plain text, SVG) of the screen after typing `lines` into a fresh app."""
    app = RobochatApp(config)
    async with app.run_test(size=size) as pilot:
        await wait_idle(pilot)
        for line in lines:
            print(f"capture: typing {line!r}", file=sys.stderr, flush=True)
            await pilot.press(*line, "enter")
            await wait_idle(pilot)
        return screen_text(app), app.export_screenshot(title="robochat")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description="Capture the TUI after a scripted conversation.")
    parser.add_argument("lines", nargs="*", help="lines to type, in order")
    parser.add_argument("--scene", help="scene JSON file (default: robochat's default scene)")
    parser.add_argument("--grounder", default=DEFAULT_MODE, choices=MODES)
    parser.add_argument("--policy", default=DEFAULT_POLICY, choices=POLICIES)
    parser.add_argument("--transcript", help="autosave the conversation here (default: the dialog's own path)")
    parser.add_argument("--svg", help="also write the SVG screenshot to this new file")
    parser.add_argument("--size", default="140x46", help="terminal COLUMNSxROWS (default 140x46)")
    args = parser.parse_args(argv)
    if args.svg and Path(args.svg).exists():
        print(f"capture: {args.svg} already exists; nothing written. Name a new file.", file=sys.stderr)
        return 2
    cols, rows = (int(v) for v in args.size.lower().split("x"))
    config = StartConfig(scene_file=args.scene, grounder=args.grounder, policy=args.policy,
                         transcript=args.transcript)
    text, svg = asyncio.run(capture(config, args.lines, (cols, rows)))
    print(text)
    if args.svg:
        with open(args.svg, "x", encoding="utf-8") as out:
            out.write(svg)
        print(f"capture: wrote {args.svg}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
