"""What a person should hear about a scene when it loads: what the loader settled, what the arm
cannot reach, and which objects have no room for the gripper beside them (they load; picking
them will be refused until a neighbour moves)."""

from __future__ import annotations

from world.generators.pickable import blocked_by
from world.outcome import name
from world.scene import Scene


def load_notes(scene: Scene) -> list[str]:
    """The loader's notes (settled heights, out of reach) and one per object the hand cannot take."""
    notes = list(scene.notes)
    for oid, by in sorted(blocked_by(scene.objects).items()):
        if not by:  # nothing in the way: the grasp is out of reach, said above
            continue
        others = ", ".join(name(scene.by_id(i)) for i in by)
        notes.append(f"{name(scene.by_id(oid))} has no room for my hand beside it ({others} too close); "
                     "I can't pick it until something moves")
    return notes


__all__ = ["load_notes"]
