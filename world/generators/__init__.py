"""Scene generator families: a placer that packs footprints inside the arm's reach, household
clutter (`tabletop`) and block structures (rows, columns, towers, groups, scatter, mixed).

The public entry point is `world.generate.generate`; these modules are its parts.
"""

# The generator names, light to import (the generators themselves load numpy and, through the
# grasp planner, pybullet, whose banner must not reach a terminal before the TUI has it):
# the command line offers these; world.generate.GENERATORS maps each to its function.
GENERATOR_NAMES = ("tabletop", "blocks", "row", "column", "tower", "group", "scatter", "mixed")

__all__ = ["GENERATOR_NAMES"]
