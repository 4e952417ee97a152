"""Laying out a test table as the person sees it: `leftness` (m to their right of the table centre, negative
to their left) and `nearness` (m toward them), turned into the robot frame for each place they stand."""

from world import space
from world.frames import user_to_robot
from world.scene import SceneObject


def at(leftness: float, nearness: float, user: str) -> tuple[float, float]:
    dx, dy = user_to_robot(leftness, nearness, user)
    return round(space.TABLE_CENTRE[0] + dx, 3), round(space.TABLE_CENTRE[1] + dy, 3)


def obj(i: int, kind: str, color: str, leftness: float, nearness: float, user: str, z: float = 0.025) -> SceneObject:
    return SceneObject(i, kind, color, (*at(leftness, nearness, user), z))
