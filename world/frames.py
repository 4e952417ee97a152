"""Whose left is left: the person's frame for each place they can stand, and the robot's.

Robot frame: x forward, y left, z up. The person's frame for each `user` position:
  front:  faces -x, left = -y, near = +x      behind: faces +x, left = +y, near = -x
  left:   faces -y, left = +x, near = +y      right:  faces +y, left = -x, near = -y
"Near" points toward the person; "far", "back" and "behind" point away.
The person stands along a table edge, so their nearness is a distance to that edge (a coordinate);
the robot stands at its base, a point at the origin, so nearness to the robot ("the block closest to
you") is the distance from the base: of two blocks at x 0.40, one straight ahead and one 0.2 m to a
side, the straight one is the nearer.
"""

from __future__ import annotations

import math

LEFT = {"front": (0.0, -1.0), "behind": (0.0, 1.0), "left": (1.0, 0.0), "right": (-1.0, 0.0)}
NEAR = {"front": (1.0, 0.0), "behind": (-1.0, 0.0), "left": (0.0, 1.0), "right": (0.0, -1.0)}
ROBOT_LEFT = (0.0, 1.0)  # the robot's own left, "your left" when the person speaks
ROBOT_NEAR = (-1.0, 0.0)  # toward the robot base, "closer to you"


def user_coords(position, user: str) -> tuple[float, float]:
    """(leftness, nearness) of a robot-frame point as the person at `user` sees it."""
    (lx, ly), (nx, ny) = LEFT[user], NEAR[user]
    x, y = position[0], position[1]
    return lx * x + ly * y, nx * x + ny * y


def robot_coords(position) -> tuple[float, float]:
    """(leftness, nearness-to-the-robot) in the robot's own frame: nearness is minus the distance
    across the table from the base (module docstring)."""
    return position[1], -math.hypot(position[0], position[1])


def frame_coords(position, frame: str, user: str) -> tuple[float, float]:
    """(leftness, nearness) in `frame` ('user' or 'robot'); the user frame needs `user`."""
    return robot_coords(position) if frame == "robot" else user_coords(position, user)


def user_to_robot(leftness: float, nearness: float, user: str) -> tuple[float, float]:
    """Inverse of `user_coords`: a robot-frame (x, y) from user-frame offsets (the axes are orthonormal)."""
    (lx, ly), (nx, ny) = LEFT[user], NEAR[user]
    return leftness * lx + nearness * nx, leftness * ly + nearness * ny


__all__ = ["LEFT", "NEAR", "ROBOT_LEFT", "ROBOT_NEAR", "user_coords", "robot_coords", "frame_coords", "user_to_robot"]
