"""Ground many instructions in one process: models load once, each scene file loads once.

`Batch` is what `robochat ground --batch FILE.jsonl` and `python -m grounders.evaluate_people`
share. A batch file holds one JSON object a line: `scene` (a path relative to the file),
`text`, and optionally `grounder` ("auto", "adcg" or "neural") and `id`. Each line gives
one `ground --json` object with its `id` and `line` added, or, for a bad line (bad JSON, a
missing field, an unreadable scene, a grounder that fails), `{"id": ..., "line": n,
"error": "..."}`; the run goes on either way.

Errors (raised only for what stops the whole run):
    OSError               the batch file itself cannot be read
"""

from __future__ import annotations

import json
import sys
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any, TextIO

from grounders.base import Grounder, GrounderError, Grounding
from grounders.router import MODES, Router
from world.files import read_limited
from world.scene import Scene, SceneError, load_scene

GROUNDER_NAMES = ("adcg", "neural")
MAX_BATCH_BYTES = 100_000_000  # a million instructions; /dev/urandom in its place is refused unread


class LineError(ValueError):
    """One batch line that cannot be grounded; the message says which field and why."""


class SceneFiles:
    """Scene files by resolved path, each loaded at most once (a failure is kept and said again)."""

    def __init__(self) -> None:
        self._scenes: dict[Path, Scene | str] = {}

    def get(self, path: Path) -> Scene:
        """The scene at `path`. Raises LineError naming the file when it cannot be read or is invalid."""
        key = path.resolve()
        if key not in self._scenes:
            try:
                self._scenes[key] = load_scene(key)
            except (OSError, SceneError, ValueError) as exc:
                self._scenes[key] = f"scene {str(path)!r} cannot be loaded: {' '.join(str(exc).split())}"
        got = self._scenes[key]
        if isinstance(got, str):
            raise LineError(got)
        return got


class _Remembered:
    """A grounder that answers a (text, scene) it has seen before from memory (grounders are deterministic)."""

    def __init__(self, grounder: Grounder):
        self.inner = grounder
        self.name = grounder.name
        self._answers: dict[tuple[str, int], tuple[Scene, Grounding]] = {}

    def ground(self, text: str, scene: Scene) -> Grounding:
        key = (text, id(scene))  # the scene is kept with its answer, so its id cannot be reused meanwhile
        if key not in self._answers:
            self._answers[key] = (scene, self.inner.ground(text, scene))
        return self._answers[key][1]

    def describe(self, obj: Any, scene: Scene) -> str:
        return self.inner.describe(obj, scene)

    def describe_relation(self, obj: Any, other: Any, scene: Scene) -> str:
        return self.inner.describe_relation(obj, other, scene)

    def __getattr__(self, name: str) -> Any:  # vocabulary(), save_image(), ... of the wrapped grounder
        return getattr(self.inner, name)


class Batch:
    """Ground (text, scene) pairs with any grounder mode, building each model once.

    Args:
        factories: name -> zero-argument factory for "adcg" and "neural" (default `GROUNDERS`).
        remember: answer a repeated (text, scene) from memory, so that "auto" after "adcg" and
            "neural" on the same line costs nothing more (the evaluation asks all three).
    """

    def __init__(self, factories: dict[str, Callable[[], Grounder]] | None = None, *, remember: bool = False):
        if factories is None:
            from grounders import GROUNDERS

            factories = GROUNDERS
        self._factories = dict(factories)
        self._remember = remember
        self._built: dict[str, Grounder] = {}
        self._routers: dict[str, Router] = {}
        self.scenes = SceneFiles()

    def _build(self, name: str) -> Grounder:
        if name not in self._built:
            grounder = self._factories[name]()
            self._built[name] = _Remembered(grounder) if self._remember else grounder
        return self._built[name]

    def router(self, mode: str) -> Router:
        """The Router for `mode` ("auto", "adcg" or "neural"); all modes share the built models."""
        if mode not in MODES:
            raise LineError(f"unknown grounder {mode!r}; choose one of {', '.join(MODES)}")
        if mode not in self._routers:
            sources = {n: (lambda n=n: self._build(n)) for n in GROUNDER_NAMES if n in self._factories}
            self._routers[mode] = Router(mode, sources)
        return self._routers[mode]

    def ground(self, text: str, scene: Scene, mode: str) -> Grounding:
        """Ground `text` with `mode`. Raises GrounderError when no grounder of that mode can run."""
        router = self.router(mode)
        route = router.route(text, scene)
        if route is None:
            why = "; ".join(router.unavailable.values()) or f"no {mode} grounder is set up"
            raise GrounderError(why)
        return route.grounding

    def ground_line(self, raw: str, base: Path, default_mode: str, number: int) -> dict[str, Any]:
        """One batch line -> its `ground --json` object (with `id`, `line`) or its error object."""
        ident = None
        try:
            record = json.loads(raw)
            if not isinstance(record, dict):
                raise LineError(f"a line must be a JSON object, not {type(record).__name__}")
            ident = record.get("id")
            text, scene_path, mode = _fields(record, default_mode)
            scene = self.scenes.get(base / scene_path)
            grounding = self.ground(text, scene, mode)
        except json.JSONDecodeError as exc:
            return {"id": None, "line": number, "error": f"bad JSON: {exc}"}
        except (LineError, GrounderError) as exc:
            return {"id": ident, "line": number, "error": str(exc)}
        except Exception as exc:  # a grounder bug must cost one line, not the run
            return {"id": ident, "line": number, "error": f"grounder failed: {type(exc).__name__}: {exc}"}
        return {"id": ident, "line": number, **grounding.to_dict()}

    def run_file(self, path: str | Path, default_mode: str = "auto") -> Iterator[dict[str, Any]]:
        """Every non-blank line of the batch file, grounded. Raises OSError if the file cannot be read,
        ValueError if it is not a regular file (a FIFO or a device is refused, never read) or too large."""
        path = Path(path)
        lines = read_limited(path, MAX_BATCH_BYTES, "batch file (JSON lines)").splitlines()
        for number, raw in enumerate(lines, start=1):
            if raw.strip():
                yield self.ground_line(raw, path.parent, default_mode, number)


def _fields(record: dict[str, Any], default_mode: str) -> tuple[str, str, str]:
    """(text, scene path, grounder mode) of a batch record; LineError names a missing or wrong field."""
    for key in ("scene", "text"):
        if key not in record:
            raise LineError(f"missing field {key!r} (each line needs 'scene' and 'text')")
        if not isinstance(record[key], str) or not record[key].strip():
            raise LineError(f"field {key!r} must be a non-empty string, not {record[key]!r}")
    mode = record.get("grounder") or default_mode
    if mode not in MODES:
        raise LineError(f"unknown grounder {mode!r} in field 'grounder'; choose one of {', '.join(MODES)}")
    return record["text"], record["scene"], mode


def run_batch(path: str | Path, default_mode: str = "auto", out: TextIO | None = None,
              batch: Batch | None = None) -> int:
    """Print one JSON object a line (to `out`, default stdout) for the batch file at `path`.

    Returns the exit status: 0, or 2 when the file itself cannot be read.
    """
    out = out or sys.stdout
    batch = batch or Batch()
    try:
        for result in batch.run_file(path, default_mode):
            print(json.dumps(result), file=out)
    except (OSError, ValueError) as exc:  # UnicodeDecodeError is a ValueError
        print(f"robochat: cannot read batch file {str(path)!r}: {exc}", file=sys.stderr)
        return 2
    out.flush()
    return 0


__all__ = ["Batch", "LineError", "SceneFiles", "run_batch"]
