"""`SimConfig`: the physics and motion settings of the Sim and of the operations it runs."""

from __future__ import annotations

from dataclasses import dataclass, field

from world.arm import ArmConfig

GRASP_MODES = ("friction", "constraint")


@dataclass(frozen=True)
class SimConfig:
    """Physics and motion settings; the defaults are what the benchmark measures."""

    grasp: str = "friction"  # or "constraint": a fixed joint holds the object once the fingers close
    seed: int = 0  # recorded for replays; the physics itself has no randomness
    time_step: float = 1 / 240  # pybullet's default: stable contacts for 3 cm objects
    solver_iterations: int = 50  # while anything is awake Bullet solves every resting contact: cost scales with this
    load_settle_steps: int = 24  # let a loaded scene come to rest before it sleeps
    grip_steps: int = 30  # the fingers need ~0.1 s to close and build up force
    release_steps: int = 15
    settle_steps: int = 150  # at most; settling ends as soon as everything is still
    lift: float = 0.1  # lift at least this far above the pick height
    travel_clearance: float = 0.04  # carried things pass this far above the tallest object
    drop_gap: float = 0.006  # release with the object's bottom this far above its support (a few mm fall)
    approach_speed: float = 0.45  # m/s for the last straight part down to a grasp or a release
    place_tolerance: float = 0.015  # the 1.5 cm
    disturb_tolerance: float = 0.01  # the 1 cm
    tilt_tolerance: float = 0.2  # rad (11 degrees): beyond this a placed object is not upright
    history: int = 128  # undo steps kept: a plan of up to 64 moves (a pick and a place each) undoes as one command
    arm: ArmConfig = field(default_factory=ArmConfig)


__all__ = ["SimConfig", "GRASP_MODES"]
