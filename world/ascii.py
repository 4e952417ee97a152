"""Top-down ASCII map of a scene, drawn as the user sees the table.

The user's side is the bottom edge and left is the user's left (world/frames.py gives the
axes for each place the user can stand); the robot base `R` sits on the edge it really is
nearest. Each object is a kind letter plus its id (`b3` is block 3) over a dotted
footprint; a stack shows its top object and its height (`b9^3`); the last target is
starred (`*b3*`); the held object leaves the table and is named on the robot line. Below
the map come the robot/user line, the last action's summary, and one legend line per
object. Plain ASCII, at most 100 columns wide.
"""

from __future__ import annotations

import math
import textwrap

from world.frames import LEFT, NEAR, user_coords
from world.scene import REACH_X, REACH_Y, TABLE_X, TABLE_Y, Scene, SceneObject

KIND_LETTERS = {"block": "b", "mug": "m", "can": "c", "bottle": "t", "bowl": "w", "ball": "o",
                "duck": "d", "teddy": "y", "lego": "l"}
MAX_WIDTH = 100
MAX_ROWS = 26  # map rows; a taller table view is scaled down, keeping its aspect
PAD = 0.05  # metres of table shown around the reachable area


def render_map(scene: Scene, *, held: int | None = None, highlight: int | None = None,
               summary: str | None = None, width: int = 72) -> str:
    """The scene as text: map, robot/user line, last action, legend.

    Args:
        scene: the scene to draw; `scene.user` decides which way the picture faces.
        held: id of the object in the gripper (drawn off the table, marked `held`).
        highlight: id of the last target (starred on the map, marked in the legend).
        summary: one line saying what just happened ("picked 3 (red block) from 0.55, 0.10").
        width: columns of the map, border included (clamped to 40..100).

    Returns:
        Lines joined by newlines, none wider than `width`.
    """
    width = max(40, min(MAX_WIDTH, int(width)))
    view = _View(scene, width)
    text = _robot_lines(scene, view, held)
    if summary:
        text.append(f"last: {' '.join(summary.split())}")
    present = [k for k in KIND_LETTERS if any(o.kind == k for o in scene.objects)]
    letters = ", ".join(f"{KIND_LETTERS[k]} {k}" for k in present)
    text.append(f"legend ({letters}; at = robot x, y in m):" if present else "legend: no objects")
    text += [_legend_line(scene, o, held, highlight) for o in sorted(scene.objects, key=lambda o: o.id)]
    lines = view.draw(held, highlight)
    for line in text:  # long lines wrap under their own indent rather than run past the panel
        line = line.encode("ascii", "replace").decode("ascii")  # a label or summary may not be ASCII
        indent = " " * min(len(line) - len(line.lstrip()) + 6, 20)
        lines += textwrap.wrap(line, width, subsequent_indent=indent, drop_whitespace=True) or [""]
    return "\n".join(line.rstrip() for line in lines)


def glyph(obj: SceneObject) -> str:
    """'b3' for block 3: the kind's letter and the id."""
    return f"{KIND_LETTERS.get(obj.kind, '?')}{obj.id}"


def stacks(scene: Scene, held: int | None = None) -> list[list[SceneObject]]:
    """Objects grouped by shared footprint, each group bottom to top (a lone object is a stack of 1)."""
    piles: list[list[SceneObject]] = []
    for obj in sorted((o for o in scene.objects if o.id != held), key=lambda o: o.position[2]):
        for pile in piles:
            base = pile[0]
            if math.dist(obj.position[:2], base.position[:2]) < 0.5 * (obj.radius + base.radius):
                pile.append(obj)
                break
        else:
            piles.append([obj])
    return piles


class _View:
    """Maps robot-frame points to cells of a map facing the user."""

    def __init__(self, scene: Scene, width: int) -> None:
        self.scene = scene
        xs = [REACH_X[0] - PAD, REACH_X[1] + PAD] + [o.position[0] + s * o.radius for o in scene.objects for s in (-1, 1)]
        ys = [REACH_Y[0] - PAD, REACH_Y[1] + PAD] + [o.position[1] + s * o.radius for o in scene.objects for s in (-1, 1)]
        self.x0, self.x1 = max(TABLE_X[0], min(xs)), min(TABLE_X[1], max(xs))
        self.y0, self.y1 = max(TABLE_Y[0], min(ys)), min(TABLE_Y[1], max(ys))
        corners = [user_coords((x, y), scene.user) for x in (self.x0, self.x1) for y in (self.y0, self.y1)]
        self.l0, self.l1 = min(c[0] for c in corners), max(c[0] for c in corners)
        self.n0, self.n1 = min(c[1] for c in corners), max(c[1] for c in corners)
        span_l, span_n = self.l1 - self.l0, self.n1 - self.n0
        self.cols = width - 2
        # A character cell is about twice as tall as it is wide.
        self.rows = max(4, round(span_n / span_l * self.cols / 2))
        if self.rows > MAX_ROWS:
            self.rows = MAX_ROWS
            self.cols = min(width - 2, round(MAX_ROWS * 2 * span_l / span_n))

    def cell(self, position) -> tuple[float, float]:
        """(row, col) as floats; row 0 is the far edge, col 0 the user's left edge."""
        left, near = user_coords(position, self.scene.user)
        col = (self.l1 - left) / (self.l1 - self.l0) * (self.cols - 1)
        row = (near - self.n0) / (self.n1 - self.n0) * (self.rows - 1)
        return row, col

    def point(self, row: int, col: int) -> tuple[float, float]:
        """Robot-frame (x, y) of a cell's centre (the inverse of `cell`)."""
        left = self.l1 - col / (self.cols - 1) * (self.l1 - self.l0)
        near = self.n0 + row / (self.rows - 1) * (self.n1 - self.n0)
        (lx, ly), (nx, ny) = LEFT[self.scene.user], NEAR[self.scene.user]
        return left * lx + near * nx, left * ly + near * ny

    def draw(self, held: int | None, highlight: int | None) -> list[str]:
        grid = [[" "] * self.cols for _ in range(self.rows)]
        piles = stacks(self.scene, held)
        discs = [(p[0].position[0], p[0].position[1], p[0].radius) for p in piles]
        hypot = math.hypot
        for row in range(self.rows):
            for col in range(self.cols):
                x, y = self.point(row, col)
                for px, py, r in discs:
                    if hypot(x - px, y - py) <= r:
                        grid[row][col] = "."
                        break
        taken = [[False] * self.cols for _ in range(self.rows)]
        for pile in sorted(piles, key=lambda p: self.cell(p[0].position)):
            top = pile[-1]
            text = glyph(top) + (f"^{len(pile)}" if len(pile) > 1 else "")
            if highlight is not None and any(o.id == highlight for o in pile):
                text = f"*{text}*"
            self._put_label(grid, taken, text, self.cell(top.position))
        return self._framed(grid)

    def _put_label(self, grid, taken, text: str, where: tuple[float, float]) -> None:
        """Write `text` centred at `where`, or in the nearest free spot so labels never touch."""
        row0, col0 = round(where[0]), round(where[1] - (len(text) - 1) / 2)
        spots = sorted(((dr, dc) for dr in range(-2, 3) for dc in range(-6, 7)),
                       key=lambda d: (abs(d[0]) * 3 + abs(d[1]), d))
        for dr, dc in spots:
            row, col = row0 + dr, col0 + dc
            if not (0 <= row < self.rows and 0 <= col and col + len(text) <= self.cols):
                continue
            if any(taken[row][c] for c in range(max(0, col - 1), min(self.cols, col + len(text) + 1))):
                continue
            for i, ch in enumerate(text):
                grid[row][col + i] = ch
                taken[row][col + i] = True
            return
        row, col = min(max(row0, 0), self.rows - 1), min(max(col0, 0), self.cols - len(text))
        for i, ch in enumerate(text):  # nowhere free: overwrite, the legend still lists it
            grid[row][col + i] = ch

    def robot_edge(self) -> tuple[str, int, int]:
        """Which border the robot base lies beyond ('top', 'bottom', 'left', 'right') and its cell."""
        row, col = self.cell((0.0, 0.0))
        edge = ("top" if row < 0 else "bottom") if not 0 <= row <= self.rows - 1 else ("left" if col < 0 else "right")
        return edge, min(max(round(row), 0), self.rows - 1), min(max(round(col), 0), self.cols - 1)

    def _framed(self, grid) -> list[str]:
        top = list("+" + "-" * self.cols + "+")
        bottom = list(top)
        body = [["|"] + row + ["|"] for row in grid]
        edge, row, col = self.robot_edge()
        if edge == "top":
            top[col + 1] = "R"
        elif edge == "bottom":
            bottom[col + 1] = "R"
        else:
            body[row][0 if edge == "left" else -1] = "R"
        you = " " * (self.cols // 2 - 1) + "^ you"
        return ["".join(top)] + ["".join(r) for r in body] + ["".join(bottom), you]


def _robot_lines(scene: Scene, view: _View, held: int | None) -> list[str]:
    edge, _, _ = view.robot_edge()
    where = {"top": "across the table", "bottom": "in front of you",
             "left": "on your left", "right": "on your right"}[edge]
    (lx, ly), (nx, ny) = LEFT[scene.user], NEAR[scene.user]
    holding = "empty"
    if held is not None:
        try:
            obj = scene.by_id(held)
            holding = f"holding {glyph(obj)} ({obj.color} {obj.kind})"
        except KeyError:
            holding = f"holding {held}"
    return [f"you (user {scene.user}): bottom edge.  R robot: {edge} edge, {where}.",
            f"gripper: {holding}.  robot frame on the map: +x {_axis_word(-lx, nx)}, +y {_axis_word(-ly, ny)}."]


def _axis_word(right: float, down: float) -> str:
    """Screen direction of a robot axis given its screen-right and screen-down components."""
    if abs(right) > abs(down):
        return "right" if right > 0 else "left"
    return "down" if down > 0 else "up"


def _legend_line(scene: Scene, obj: SceneObject, held: int | None, highlight: int | None) -> str:
    x, y, _ = obj.position
    notes = _memberships(scene, obj.id)
    if obj.label:
        notes.insert(0, f"label {obj.label!r}")
    if obj.id == held:
        notes.append("held")
    if obj.id == highlight:
        notes.append("<- last target")
    return (f" {glyph(obj):>4} {obj.color:<6} {obj.size:<6} {obj.kind:<6} at {x:.2f}, {y:+.2f}"
            + (f"  {'; '.join(notes)}" if notes else ""))


def _memberships(scene: Scene, object_id: int) -> list[str]:
    """'row 1 (2/5)' (2nd of 5) for each recorded structure, else the stack level from the geometry."""
    found = []
    for kind in ("row", "column", "tower", "group"):
        for n, ids in enumerate(scene.structures.get(kind, []), start=1):
            if object_id in ids:
                place = ids.index(object_id) + 1
                found.append(f"{kind} {n} ({place}/{len(ids)})")
    if not any(f.startswith("tower") for f in found):
        for pile in stacks(scene):
            if len(pile) > 1 and object_id in [o.id for o in pile]:
                level = [o.id for o in pile].index(object_id) + 1
                found.append(f"stack ({level}/{len(pile)})")
    return found


__all__ = ["render_map", "glyph", "stacks", "KIND_LETTERS"]
