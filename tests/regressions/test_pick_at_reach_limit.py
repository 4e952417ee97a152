"""The default TUI scene's red block (0.72, 0.30: exactly REACH_RADIUS from the base) was refused
as out of reach: scene validation accepts a centre on the limit, but after settling in physics the
block sat 1e-8 m past it and the sim's reach checks refused it. The sim now allows REACH_SLACK.
"""

from __future__ import annotations

import math

from world.scene import REACH_RADIUS, Scene, SceneObject
from world.sim import Sim


def test_object_on_the_reach_limit_is_picked():
    block = SceneObject(5, "block", "red", (0.72, 0.30, 0.02), size="small")
    assert math.hypot(*block.position[:2]) == REACH_RADIUS
    sim = Sim(Scene((block, SceneObject(1, "mug", "blue", (0.45, -0.2, 0.045)))))
    try:
        result = sim.pick(5)
        assert result.ok, result.message
        assert result.final_position[2] > block.position[2] + 0.08  # it left the table
    finally:
        sim.close()
