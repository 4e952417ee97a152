"""Building a conversation from the command line: which scene, grounder, policy, user position and
transcript path (`StartConfig`), then the scene, the DialogManager and its models, in the order
the screens need them (the TUI paints first and runs the slow steps in a worker).
"""

from __future__ import annotations

import argparse
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from chatbot.app.commands import Session, default_scene
from chatbot.app.defaults import DEFAULT_GENERATOR, DEFAULT_N_OBJECTS, DEFAULT_SEED
from chatbot.clarify.policies import DEFAULT_POLICY
from grounders.router import DEFAULT_MODE
from world.scene import Scene, load_scene


class StartError(ValueError):
    """A start that cannot go ahead; the message names the option and what to do."""


Progress = Callable[[float | None, str], None]  # (fraction done or None when unknown, what is happening)


@dataclass(frozen=True)
class StartConfig:
    """How to start: `scene_file` wins over the generator; `transcript` None means the
    DialogManager's default autosave path; `user` None means the scene's own."""

    scene_file: str | None = None
    grounder: str = DEFAULT_MODE
    policy: str = DEFAULT_POLICY
    user: str | None = None
    transcript: str | None = None
    generator: str = DEFAULT_GENERATOR
    seed: int = DEFAULT_SEED
    n_objects: int = DEFAULT_N_OBJECTS
    target_success: float | None = None  # --target-success: act only when at least this sure

    @classmethod
    def from_args(cls, args: argparse.Namespace) -> StartConfig:
        """From `robochat`'s parsed arguments (missing attributes take the defaults)."""
        return cls(scene_file=getattr(args, "scene", None), grounder=getattr(args, "grounder", None) or DEFAULT_MODE,
                   policy=getattr(args, "policy", None) or DEFAULT_POLICY, user=getattr(args, "user", None),
                   transcript=getattr(args, "transcript", None),
                   target_success=getattr(args, "target_success", None))


def check_start(config: StartConfig) -> None:
    """Refuse, before anything opens, a start that would fail later. Raises StartError."""
    if config.transcript and Path(config.transcript).expanduser().exists():
        raise StartError(f"--transcript {config.transcript} already exists; robochat never overwrites a "
                         "transcript: name a new file, or leave --transcript out for a fresh timestamped one")


def build_scene(config: StartConfig) -> Scene:
    """The starting scene. Raises SceneError (with the file and field) for a bad --scene file."""
    if config.scene_file:
        return load_scene(Path(config.scene_file).expanduser())
    return default_scene(config.generator, config.seed, config.n_objects)


def build_session(config: StartConfig, scene: Scene, progress: Progress | None = None,
                  factory: Callable[..., Any] | None = None) -> Session:
    """The DialogManager on `scene` with its models loaded (slow: torch, weights, the sim).

    `factory` replaces `DialogManager` (same keyword arguments), e.g. for a scripted dialog.
    """
    if factory is None:
        from chatbot.dialog import DialogManager as factory

    extra = {"target_success": config.target_success} if config.target_success is not None else {}
    dialog = factory(scene, grounder=config.grounder, policy=config.policy, user=config.user,
                     transcript=config.transcript, **extra)
    dialog.load_models(progress=_adapt(progress))
    return Session(dialog, generator=config.generator, seed=config.seed)


def _adapt(progress: Progress | None) -> Callable[..., None] | None:
    """Accept the dialog's progress calls as (message,), (fraction, message) or (message, fraction)."""
    if progress is None:
        return None

    def report(*args: Any, **_: Any) -> None:
        fraction = next((float(a) for a in args if isinstance(a, (int, float))), None)
        message = next((str(a) for a in args if isinstance(a, str)), "loading models")
        progress(None if fraction is None else min(max(fraction, 0.0), 1.0), message)

    return report


def start_session(config: StartConfig, progress: Progress | None = None) -> Session:
    """Scene, dialog and models in one call (the console's way; the TUI splits it)."""
    return build_session(config, build_scene(config), progress)


def scene_map(scene: Scene) -> str:
    """The ASCII map of a scene before any turn (the dialog's replies carry it afterwards)."""
    from world.ascii import render_map

    return render_map(scene)


__all__ = ["StartConfig", "StartError", "Progress", "check_start", "build_scene", "build_session", "start_session", "scene_map"]
