"""The default TUI scene's red block (0.72, 0.30: exactly REACH_RADIUS from the base) was refused
as out of reach: scene validation accepts a centre on the limit, but after settling in physics the
block sat 1e-8 m past it and the sim's reach checks refused it. The sim now allows REACH_SLACK.
"""

from __future__ import annotations

import math

from chatbot.commands import default_scene
from world.scene import REACH_RADIUS
from world.sim import Sim


def test_object_on_the_reach_limit_is_picked():
    scene = default_scene()
    on_limit = [o for o in scene.objects if abs(math.hypot(*o.position[:2]) - REACH_RADIUS) < 1e-6]
    assert on_limit, "the default scene no longer has an object on the reach limit; pick another scene"
    sim = Sim(scene)
    try:
        result = sim.pick(on_limit[0].id)
        assert result.ok, result.message
        assert result.final_position[2] > on_limit[0].position[2] + 0.08  # it left the table
    finally:
        sim.close()
