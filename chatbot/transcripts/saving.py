"""Writing what `/save FILE` names, and only that: the current scene as JSON or the transcript as
YAML. Never overwrites unasked, never follows a symbolic link, never creates directories, never
writes a temporary file beside the target.

Errors:
    SaveRefused           nothing was written; the message names the path and what to do next.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any


class SaveRefused(ValueError):
    """A save that wrote nothing; the message names the path and the way forward."""


def check_target(path: str | Path, overwrite: bool) -> Path:
    """The path `/save` may write, after refusing links, directories, missing folders and (unless
    `overwrite`) existing files. Raises SaveRefused naming the path."""
    target = Path(path).expanduser()
    if target.is_symlink():
        raise SaveRefused(f"{target} is a symbolic link; nothing written. Name the real file instead.")
    if target.is_dir():
        raise SaveRefused(f"{target} is a directory; nothing written. Name a file, e.g. {target / 'dialog.yaml'}.")
    if not target.parent.is_dir():
        raise SaveRefused(f"the folder {target.parent} does not exist; nothing written. Create it first "
                          "or name a file in an existing folder.")
    if target.exists() and not overwrite:
        raise SaveRefused(f"{target} already exists; nothing written. Use /save {target} --overwrite "
                          "to replace it, or pick another name.")
    return target


def save_scene(scene: Any, path: str | Path, overwrite: bool = False) -> Path:
    """Write `scene.to_json()` to exactly `path`. Returns the path; raises SaveRefused."""
    target = check_target(path, overwrite)
    # O_NOFOLLOW: a link planted between the check and the open is refused, not followed.
    flags = os.O_WRONLY | os.O_CREAT | getattr(os, "O_NOFOLLOW", 0) | (os.O_TRUNC if overwrite else os.O_EXCL)
    try:
        fd = os.open(target, flags, 0o644)
        with os.fdopen(fd, "w", encoding="utf-8") as out:
            out.write(scene.to_json() + "\n")
    except FileExistsError:
        raise SaveRefused(f"{target} already exists; nothing written. Use --overwrite to replace it.") from None
    except OSError as exc:
        raise SaveRefused(f"could not write {target}: {exc.strerror or exc}; nothing written.") from None
    return target


def save_transcript(dialog: Any, path: str | Path, overwrite: bool = False) -> Path:
    """Have the dialog write its transcript to exactly `path`. Returns the path; raises SaveRefused."""
    target = check_target(path, overwrite)
    try:
        written = dialog.save_transcript(target, overwrite=overwrite)
    except FileExistsError as exc:
        raise SaveRefused(f"{target} already exists; nothing written. Use /save {target} --overwrite "
                          f"to replace it ({exc}).") from None
    except OSError as exc:
        raise SaveRefused(f"could not write {target}: {exc.strerror or exc}; nothing written.") from None
    return Path(written) if written else target


__all__ = ["SaveRefused", "check_target", "save_scene", "save_transcript"]
