"""The scene panel: the ASCII map after every action, drawn to fit the panel, with the legend
below it in the same scrolling box; the last target highlighted and held objects marked.

The dialog's map (`Reply.scene_ascii`, world/ascii.py, 72 columns) is split in two: the picture
(frame, objects, `^ you`) and its notes (robot and user, gripper, last action, legend). When the
panel knows the scene, the picture is drawn again at the panel's width, narrower when the panel
is short so that the legend stays in view (40..100 columns, world/ascii.py's range); the notes
are re-flowed at the panel's width, the legend first and the orientation line last.
"""

from __future__ import annotations

import re
from typing import Any

from rich.text import Text
from textual.containers import VerticalScroll
from textual.widgets import Static

from chatbot.dialog.events import about
from chatbot.dialog.reply import Reply
from chatbot.text_safety import safe_text

TARGET_STYLE = "bold reverse"
MIN_MAP_WIDTH, MAX_MAP_WIDTH = 40, 100  # world/ascii.py clamps to this range
NOTES_IN_VIEW = 12  # note lines the picture shrinks to leave in view (gripper, legend heading, ten entries)
STARRED = re.compile(r"\*[a-z]\d+(\^\d+)?\*")


def last_target(reply: Reply) -> int | None:
    """The object the reply marks (`highlight`: the one asked about), else the one its last event was about."""
    if getattr(reply, "highlight", None) is not None:
        return reply.highlight
    for event in reversed(reply.events):
        obj = about(event)
        if obj is not None:
            return obj
    return None


def held_ids(state: dict[str, Any]) -> list[int]:
    held = state.get("held")
    if held is None or held == []:
        return []
    return [h for h in (held if isinstance(held, (list, tuple)) else [held]) if isinstance(h, int)]


def split_map(map_text: str) -> tuple[list[str], list[str]]:
    """(picture lines, note lines) of a world/ascii.py map; ([], all lines) when there is no
    framed picture. Wrapped note lines (indented 6 or more) are joined back to their line."""
    lines = map_text.rstrip("\n").split("\n")
    bottom = next((i for i, line in enumerate(lines[1:], 1) if line.startswith("+")), None)
    if not lines[0].startswith("+") or bottom is None:
        return [], lines
    end = bottom + 2 if len(lines) > bottom + 1 and lines[bottom + 1].strip().endswith("you") else bottom + 1
    notes: list[str] = []
    for line in lines[end:]:
        if notes and line.startswith(" " * 6):
            notes[-1] += " " + line.strip()
        else:
            notes.append(line)
    return lines[:end], notes


def order_notes(notes: list[str]) -> list[str]:
    """The notes with the gripper and the legend first, then the last action and the orientation
    ('you (user front): bottom edge...'): the log and the picture's edges already say those,
    and the legend matters more in a short panel."""
    split: list[str] = []
    for note in notes:  # 'gripper: empty.  robot frame on the map: ...' is two notes
        gripper, cut, frame = note.partition("  robot frame")
        split += [gripper, "robot frame" + frame] if note.startswith("gripper:") and cut else [note]
    entry = re.compile(r"^ +[a-z]\d+ ")  # legend lines: '   b1 red    small  block  at ...'
    indents = [len(n) - len(n.lstrip()) for n in split if entry.match(n)]
    cut = max(0, min(indents, default=1) - 1)  # two columns back: a 40-column panel holds a line
    split = [n[cut:] if entry.match(n) else n for n in split]
    later = ("last:", "you (user", "robot frame")  # the log says what happened last too
    return ([n for n in split if not n.startswith(later)]
            + [n for start in later for n in split if n.startswith(start)])


class ScenePanel(VerticalScroll, can_focus=True):
    """Shows `map_text` (world/ascii.py's map, which stars the last target `*b3*` and marks it
    `<- last target` in the legend); those marks are drawn reversed, and a held object the map
    does not name gets a `held:` line. With `scene` given, the picture is redrawn to fit."""

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(**kwargs)
        self.map_text = ""
        self.target: int | None = None
        self.picture_width: int | None = None  # columns of the picture drawn (None: the dialog's own)
        self._scene: Any = None
        self._held: list[int] = []
        self._labels: dict[int, str] = {}

    def compose(self):
        yield Static(id="picture", markup=False)
        yield Static(id="notes", markup=False)

    def show(self, map_text: str, target: int | None = None, held: list[int] | None = None,
             labels: dict[int, str] | None = None, scene: Any = None) -> None:
        map_text = safe_text(map_text, multiline=True)  # labels and names come from scene files
        self.map_text, self.target = map_text, target
        self._held, self._labels = list(held or []), {k: safe_text(v) for k, v in (labels or {}).items()}
        if scene is not None:
            self._scene = scene
        self.draw()

    def on_resize(self) -> None:
        self.draw()

    def draw(self) -> None:
        """Paint the picture and notes for the panel's current size."""
        if not self.is_mounted:
            return
        picture, notes = split_map(self.map_text)
        if picture and self._scene is not None and self.size.width > 0:
            picture = self._fitted_picture(len(notes)) or picture
        starred = bool(STARRED.search(self.map_text))
        self.query_one("#picture", Static).update(self._styled("\n".join(picture), starred, no_wrap=True))
        self.query_one("#picture", Static).display = bool(picture)
        note_text = self._styled("\n".join(order_notes(notes)), starred, no_wrap=False)
        if not re.search(r"\bheld\b|holding", self.map_text):
            for obj in self._held:
                name = self._labels.get(obj, "")
                note_text.append(f"\nheld: {obj}" + (f" ({name})" if name else ""), style="bold")
        self.query_one("#notes", Static).update(note_text)

    def _fitted_picture(self, n_notes: int) -> list[str] | None:
        """The picture redrawn as wide as the panel, or narrower so that it leaves
        `NOTES_IN_VIEW` rows for the notes; None when the scene cannot be drawn here."""
        try:
            from world.ascii import render_map
        except ImportError:
            return None
        room = self.scrollable_content_region
        width = max(MIN_MAP_WIDTH, min(MAX_MAP_WIDTH, room.width))
        rows = max(8, room.height - min(n_notes, NOTES_IN_VIEW))
        held = self._held[0] if self._held else None
        highlight = self.target if STARRED.search(self.map_text) else None
        try:
            picture, _ = split_map(render_map(self._scene, held=held, highlight=highlight, width=width))
            if len(picture) > rows and width > MIN_MAP_WIDTH:  # map rows grow with its width
                width = max(MIN_MAP_WIDTH, 2 + (width - 2) * (rows - 3) // max(1, len(picture) - 3))
                picture, _ = split_map(render_map(self._scene, held=held, highlight=highlight, width=width))
        except Exception:  # noqa: BLE001 - a scene this panel cannot draw keeps the dialog's own map
            return None
        self.picture_width = width
        return picture

    def _styled(self, text: str, starred: bool, no_wrap: bool) -> Text:
        styled = Text(text, no_wrap=no_wrap, overflow="crop" if no_wrap else "fold")  # a wrapped map is unreadable
        # The map stars the last target itself; the panel only makes that mark stand out. A reply
        # that starred nothing (a question) still has a target: the object asked about.
        if starred:
            styled.highlight_regex(r"\*[a-z]\d+(\^\d+)?\*|[^\n]*<- last target[^\n]*", TARGET_STYLE)
        elif self.target is not None:
            styled.highlight_regex(rf"(?<![A-Za-z0-9])[a-z]{self.target}(?![0-9])", TARGET_STYLE)
        styled.highlight_regex(r"\bheld\b|holding [a-z]\d+", "bold")
        return styled
