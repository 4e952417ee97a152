"""Scene generator families: a placer that packs footprints inside the arm's reach, household
clutter (`tabletop`) and block structures (rows, columns, towers, groups, scatter, mixed).

The public entry point is `world.generate.generate`; these modules are its parts.
"""
