"""Weights and data files read safely: bounded reads, the manifest's sha256, finite numbers.

Both grounders read their trained files through here. A file is opened once, bounded in size
and checked to be a regular file on its descriptor (`world.files`: a FIFO or /dev/urandom in
its place is refused, never read); its bytes are hashed against the `files` entry of the
`manifest.json` beside it, when that manifest lists it; numbers that reach the model are
checked to be finite. Every failure is a GrounderError naming the file and the command that
rebuilds it.

A folder with no manifest (a training run in progress, a hand-built test model) loads without
the hash check; the trainers remove the old manifest before they write new weights and write
the hashes when they finish.
"""

from __future__ import annotations

import hashlib
import json
import math
from collections.abc import Iterable
from pathlib import Path
from typing import Any

from grounders.base import GrounderError
from world.files import read_bytes_limited

MANIFEST = "manifest.json"
MAX_MANIFEST_BYTES = 1_000_000
MAX_WEIGHTS_BYTES = 64_000_000  # the neural weights are 1.2 MB, the ADCG files 13 kB each


def read_weights(path: Path, rebuild: str, what: str, limit: int = MAX_WEIGHTS_BYTES) -> bytes:
    """The bytes of a weights file, or GrounderError naming it and `rebuild` (missing, not a
    regular file, over `limit`, unreadable)."""
    try:
        return read_bytes_limited(path, limit, what)
    except FileNotFoundError:
        raise GrounderError(f"{what} {path} is missing; rebuild it with `{rebuild}`") from None
    except ValueError as exc:
        raise GrounderError(f"{what} cannot be used: {exc}; rebuild it with `{rebuild}`") from None
    except OSError as exc:
        raise GrounderError(f"{what} {path} is unreadable ({exc.strerror or exc}); rebuild it with `{rebuild}`") from None


def sha256(data: bytes) -> str:
    return hashlib.sha256(data).hexdigest()


def file_entries(directory: Path, names: Iterable[str]) -> dict[str, dict[str, Any]]:
    """The manifest's `files` entry for `names` in `directory`: {name: {sha256, bytes}}."""
    out = {}
    for name in names:
        data = (Path(directory) / name).read_bytes()
        out[name] = {"sha256": sha256(data), "bytes": len(data)}
    return out


def check_manifest(directory: Path, blobs: dict[str, bytes], rebuild: str) -> None:
    """Compare each file's bytes with the sha256 that `directory/manifest.json` lists for it.

    Args:
        directory: the weights folder.
        blobs: file name -> the bytes that were read (and will be loaded: no second read).
        rebuild: the command that rebuilds the files.

    Raises:
        GrounderError: the manifest is unreadable, or a file's hash differs from it.
    """
    path = Path(directory) / MANIFEST
    try:
        raw = read_bytes_limited(path, MAX_MANIFEST_BYTES, "weights manifest")
    except FileNotFoundError:
        return
    except (OSError, ValueError) as exc:
        raise GrounderError(f"the weights manifest {path} cannot be read ({exc}); rebuild it with `{rebuild}`") from None
    try:
        manifest = json.loads(raw.decode("utf-8"))
        files = manifest.get("files", {}) if isinstance(manifest, dict) else None
        if not isinstance(files, dict):
            raise ValueError("its 'files' entry is not a mapping")
    except (ValueError, UnicodeDecodeError) as exc:
        raise GrounderError(f"the weights manifest {path} is damaged ({str(exc)[:80]}); "
                            f"rebuild it with `{rebuild}`") from None
    for name, data in blobs.items():
        entry = files.get(name)
        expected = entry.get("sha256") if isinstance(entry, dict) else None
        if expected is None:
            continue
        if sha256(data) != expected:
            raise GrounderError(f"{Path(directory) / name} does not match the sha256 in {path} (the file is damaged "
                                f"or was replaced); rebuild it with `{rebuild}`")


def check_finite(values: Iterable[tuple[str, float]], path: Path, rebuild: str) -> None:
    """GrounderError naming the first (name, value) that is NaN or infinite."""
    for name, value in values:
        if not math.isfinite(value):
            raise GrounderError(f"{path}: {name} is {value!r}, not a finite number; the file is damaged; "
                                f"rebuild it with `{rebuild}`")


__all__ = ["MANIFEST", "MAX_WEIGHTS_BYTES", "read_weights", "sha256", "file_entries", "check_manifest",
           "check_finite"]
