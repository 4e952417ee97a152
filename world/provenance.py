"""Where a benchmark number came from: the commit and the processor, for every bench's JSON line."""

from __future__ import annotations

import platform
import subprocess
from pathlib import Path


def git_commit() -> str:
    """The checkout's short commit hash, or "" outside a git checkout."""
    try:
        return subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True, timeout=5,
                              cwd=Path(__file__).resolve().parent).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return ""


def cpu_name() -> str:
    """The processor as the platform names it."""
    return platform.processor() or platform.machine()


__all__ = ["git_commit", "cpu_name"]
