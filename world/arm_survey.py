"""Survey of the Panda arm above the hand: how low its links reach around a top-down grasp.

    python -m world.arm_survey > world/arm_table.py

For grasp points over the whole reach (distance from the base, grasp height, direction, hand yaw)
the arm is set to its IK pose and rays are cast up from the table on a 1 cm grid around the grasp
point; the lowest hit on links 2-6 (not the base, the flange, the hand or the fingers, which
world/grasp.py models exactly) gives the underside of the arm there. The table keeps, per reach
distance and grasp height, the least height above the grasp point in 2 cm steps back toward the
base, in two lateral bands (the forearm's middle, and its sides with the wrist's offset link 6).
world/arm_clearance.py reads the table; tests/world/test_arm_clearance.py re-casts a few poses.
"""

from __future__ import annotations

import math
import sys

import pybullet

from world.arm import HOME
from world.scene import REACH_RADIUS, REACH_X, REACH_Y, scene_from_dict

RADII = (0.30, 0.38, 0.46, 0.54, 0.62, 0.70, 0.78)
HEIGHTS = (0.01, 0.04, 0.08, 0.12, 0.16, 0.22, 0.30)
U_BINS = tuple(round(-0.06 + 0.02 * i, 2) for i in range(19))  # -0.06 .. 0.30 m back toward the base
BANDS = (0.04, 0.08, 0.12, 0.16, 0.20)  # |v| up to, band by band from the middle out
ARM_LINKS = (1, 2, 3, 4, 5)  # panda_link2 .. panda_link6
GRID = 0.01
ANGLES = tuple(k * 0.35 for k in range(-3, 4))
YAWS = (-1.2, -0.5, 0.2, 0.9, 1.57)


def _sim():
    from world.sim import Sim

    scene = scene_from_dict({"version": 1, "objects": [
        {"id": 1, "kind": "block", "color": "red", "position": [0.3, -0.34, 0.025]}]})
    return Sim(scene)


def _pose(arm, point, yaw: float) -> float:
    """Set the arm at its IK pose for the grasp (point, yaw); the distance it is off (m)."""
    arm.reset_joints(HOME)
    for _ in range(5):
        arm.reset_joints(list(arm.ik(point, yaw, iterations=200)) + [0.04, 0.04])
    return math.dist(arm.ee_position(), point)


def cast(sim, point, yaw: float, reach: float = 0.32):
    """((u, v, height above the grasp point) for each ray that hits links 2-6) with the arm posed
    for `point`, `yaw`, or None when IK cannot reach it; u runs back toward the base."""
    arm = sim.arm
    cid = arm.cid
    if _pose(arm, point, yaw) > 0.005:
        return None
    x, y, z = point
    to_base = math.atan2(-y, -x)
    c, s = math.cos(to_base), math.sin(to_base)
    n = int(round(reach / GRID))
    rays, uv = ([], []), []
    for i in range(-n, n + 1):
        for j in range(-n, n + 1):
            u, v = i * GRID, j * GRID
            px, py = x + u * c - v * s, y + u * s + v * c
            rays[0].append((px, py, 0.0005))
            rays[1].append((px, py, 1.2))
            uv.append((u, v))
    out = []
    for k in range(0, len(uv), 4000):
        hits = pybullet.rayTestBatch(rays[0][k:k + 4000], rays[1][k:k + 4000], physicsClientId=cid)
        for (u, v), hit in zip(uv[k:k + 4000], hits):
            if hit[0] == arm.body and hit[1] in ARM_LINKS:
                out.append((u, v, hit[3][2] - z))
    return out


def survey() -> dict:
    """{(radius, height): [[least height per U_BIN] per band]} over the directions and yaws."""
    sim = _sim()
    table = {}
    for r in RADII:
        for z in HEIGHTS:
            rows = [[9.0] * len(U_BINS) for _ in BANDS]
            for th in ANGLES:
                x, y = r * math.cos(th), r * math.sin(th)
                if not (REACH_X[0] - 0.05 <= x <= REACH_X[1] + 0.05 and abs(y) <= REACH_Y[1] + 0.05
                        and r <= REACH_RADIUS + 0.01):
                    continue
                for yaw in YAWS:
                    hits = cast(sim, (x, y, z), yaw)
                    for u, v, h in hits or ():
                        band = next((b for b, w in enumerate(BANDS) if abs(v) <= w + 1e-9), None)
                        f = (u - U_BINS[0]) / 0.02  # a ray counts for both bins it lies between
                        for i in {math.floor(f + 1e-9), math.ceil(f - 1e-9)}:
                            if band is not None and 0 <= i < len(U_BINS):
                                rows[band][i] = min(rows[band][i], h)
            table[(r, z)] = [[round(h, 3) for h in row] for row in rows]
            print(f"r {r} z {z}: {table[(r, z)]}", file=sys.stderr)
    sim.close()
    return table


def main() -> int:
    table = survey()
    print('"""The arm\'s underside around a top-down grasp, as `python -m world.arm_survey` measured it."""')
    print()
    print(f"RADII = {RADII}")
    print(f"HEIGHTS = {HEIGHTS}")
    print(f"U_BINS = {U_BINS}")
    print(f"BANDS = {BANDS}")
    print("# (radius, grasp height) -> per band, least height of links 2-6 above the grasp point per U_BIN")
    print("UNDERSIDE = {")
    for key, rows in table.items():
        print(f"    {key}: {rows},")
    print("}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
