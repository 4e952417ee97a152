"""Body proportions the hand model needs without pybullet (world/bodies.py builds the bodies from them):
importing pybullet prints its banner, and the TUI's own process must not."""

BOTTLE_BODY = 0.85  # body radius / footprint radius: a slim bottle (a body grasp fits every size)
BOTTLE_PARTS = ((BOTTLE_BODY, 0.0, 0.62), (0.6, 0.62, 0.72), (0.35, 0.72, 1.0))  # (radius, z0, z1) fractions
BOWL_WALL = 0.006  # wall thickness (m)
BOWL_BASE = 0.006  # floor thickness (m): what a bowl holds rests this far above its bottom

__all__ = ["BOTTLE_BODY", "BOTTLE_PARTS", "BOWL_WALL", "BOWL_BASE"]
