"""Writing what `/save FILE` names, and only that: the current scene as JSON or the transcript as
YAML. Never overwrites unasked, never follows a symbolic link, never creates directories, never
writes a temporary file beside the target.

Errors:
    SaveRefused           nothing was written; the message names the path and what to do next.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from chatbot.text_safety import safe_name, safe_text
from chatbot.transcripts.turn_log import TurnLogError, write_new


class SaveRefused(ValueError):
    """A save that wrote nothing; the message names the path and the way forward."""


def check_target(path: str | Path, overwrite: bool) -> Path:
    """The path `/save` may write, after refusing links, directories, missing folders and (unless
    `overwrite`) existing files. Raises SaveRefused naming the path. The write itself checks again
    on the opened descriptor (turn_log.write_new), so a link planted after this check is refused too."""
    target = Path(path).expanduser()
    shown = safe_name(target)
    if target.is_symlink():
        raise SaveRefused(f"{shown} is a symbolic link; nothing written. Name the real file instead.")
    if target.is_dir():
        raise SaveRefused(f"{shown} is a directory; nothing written. Name a file, e.g. {safe_name(target / 'dialog.yaml')}.")
    if not target.parent.is_dir():
        raise SaveRefused(f"the folder {safe_name(target.parent)} does not exist; nothing written. Create it first "
                          "or name a file in an existing folder.")
    if target.exists() and not overwrite:
        raise SaveRefused(f"{shown} already exists; nothing written. Use /save {shown} --overwrite "
                          "to replace it, or pick another name.")
    return target


def save_scene(scene: Any, path: str | Path, overwrite: bool = False) -> Path:
    """Write `scene.to_json()` to exactly `path`. Returns the path; raises SaveRefused."""
    target = check_target(path, overwrite)
    try:
        write_new(target, scene.to_json() + "\n", overwrite=overwrite)
    except FileExistsError:
        raise SaveRefused(f"{safe_name(target)} already exists; nothing written. Use --overwrite to replace it.") from None
    except TurnLogError as exc:
        raise SaveRefused(f"{exc}; nothing written.") from None
    except OSError as exc:
        raise SaveRefused(f"could not write {safe_name(target)}: {exc.strerror or exc}; nothing written.") from None
    return target


def save_transcript(dialog: Any, path: str | Path, overwrite: bool = False) -> Path:
    """Have the dialog write its whole transcript to exactly `path`. Returns the path; raises SaveRefused."""
    target = check_target(path, overwrite)
    shown = safe_name(target)
    try:
        written = dialog.save_transcript(target, overwrite=overwrite)
    except FileExistsError as exc:
        raise SaveRefused(f"{shown} already exists; nothing written. Use /save {shown} --overwrite "
                          f"to replace it ({safe_text(exc)}).") from None
    except TurnLogError as exc:
        raise SaveRefused(f"{exc}; nothing written.") from None
    except OSError as exc:
        raise SaveRefused(f"could not write {shown}: {safe_text(exc.strerror or exc)}; nothing written.") from None
    return Path(written) if written else target


__all__ = ["SaveRefused", "check_target", "save_scene", "save_transcript"]
