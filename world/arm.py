"""The Panda arm under position control: null-space IK, straight-line hand motion, the gripper.

The hand always points down; its pose is (x, y, z, yaw) of the grasp target (the point between
the finger pads, link `panda_grasptarget`). `yaw` is the angle of the fingers' closing axis in the
table plane; yaw and yaw + pi are the same grasp, and the wrist takes whichever joint 7 has room
for (near the base the folded arm needs the other half turn). Every motion steps the physics
through `Arm.step`, so whatever the hand or a held object touches is pushed for real.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import pybullet

from world.bodies import ARM_URDF, DATA

ARM_JOINTS = (0, 1, 2, 3, 4, 5, 6)
FINGER_JOINTS = (9, 10)
EE_LINK = 11  # panda_grasptarget: between the finger pads, 0.105 m below the hand flange
FINGER_LINKS = (9, 10)
# The nine movable joints (seven arm joints, two fingers): IK's null-space lists have one entry each.
LOWER = (-2.9671, -1.8326, -2.9671, -3.0718, -2.9671, -0.0175, -2.9671, 0.0, 0.0)
UPPER = (2.9671, 1.8326, 2.9671, -0.0698, 2.9671, 3.7525, 2.9671, 0.04, 0.04)
RANGES = tuple(u - lo for lo, u in zip(LOWER, UPPER))
HOME = (0.0, -0.6, 0.0, -2.4, 0.0, 1.8, math.pi / 4, 0.04, 0.04)  # hand over the table, out of the way
ARM_FORCES = (87.0, 87.0, 87.0, 87.0, 12.0, 12.0, 12.0)  # the Panda's joint torque limits (N m)
FINGER_OPEN = 0.04  # per finger: the gripper opens 8 cm
FINGER_REACH = 0.007  # the fingertips reach this far below the grasp target
FINISH_ITERATIONS = 50  # the plain IK solve that takes the null-space posture the last few mm
WRIST_MARGIN = 0.3  # rad: a grasp that leaves joint 7 less room than this is taken half a turn round


@dataclass(frozen=True)
class ArmConfig:
    """How the arm moves. The defaults trade a little smoothness for speed (a pick in ~0.2 s sim)."""

    position_gain: float = 0.3  # stiff tracking: the hand follows the interpolated targets closely
    speed: float = 0.9  # m/s along a straight hand path
    steps_per_waypoint: int = 5  # physics steps between IK waypoints
    settle_steps: int = 60  # at most this many extra steps to converge on a final pose
    tolerance: float = 0.0015  # m: a final pose counts as reached within this distance
    grip_force: float = 40.0  # N per finger: holds 0.2 kg by friction with a wide margin
    ik_iterations: int = 20  # seeded from the current pose a few mm away; _converge fixes the rest
    finger_friction: float = 1.5  # the pads' lateral friction (the object's is 1.0; Bullet multiplies them)


def hand_orientation(yaw: float):
    """Quaternion of a downward hand whose fingers close along the table direction `yaw`."""
    # Rz(psi) Rx(pi) sends the hand's y (finger) axis to (sin psi, -cos psi): psi = yaw + pi/2.
    return pybullet.getQuaternionFromEuler((math.pi, 0.0, yaw + math.pi / 2))


def wrap_yaw(yaw: float) -> float:
    """The equivalent closing axis in (-pi/2, pi/2]: the two fingers are symmetric."""
    yaw = math.fmod(yaw, math.pi)
    if yaw > math.pi / 2:
        yaw -= math.pi
    elif yaw <= -math.pi / 2:
        yaw += math.pi
    return yaw


class Arm:
    """A Panda body in client `cid`; `step(n)` advances the whole simulation n steps."""

    def __init__(self, cid: int, body: int, step, config: ArmConfig | None = None):
        self.cid, self.body, self.step = cid, body, step
        self.config = config or ArmConfig()
        self.yaw = 0.0
        self.finger_target = FINGER_OPEN
        for link in FINGER_LINKS:
            pybullet.changeDynamics(body, link, lateralFriction=self.config.finger_friction, spinningFriction=0.5,
                                    frictionAnchor=True, physicsClientId=cid)
        # A gear keeps the fingers symmetric: two independent saturated motors let the pair drift sideways.
        gear = pybullet.createConstraint(body, FINGER_JOINTS[0], body, FINGER_JOINTS[1], pybullet.JOINT_GEAR,
                                         [1, 0, 0], [0, 0, 0], [0, 0, 0], physicsClientId=cid)
        pybullet.changeConstraint(gear, gearRatio=-1, erp=0.1, maxForce=50, physicsClientId=cid)
        # The arm never sleeps: it must wake whatever it touches.
        pybullet.changeDynamics(body, -1, activationState=pybullet.ACTIVATION_STATE_DISABLE_SLEEPING,
                                physicsClientId=cid)
        self._twin: tuple[int, int] | None = None  # (client, body) of the kinematic twin, made on first need
        self.reset_joints(HOME)

    def close(self) -> None:
        """Disconnect the IK twin's client, if one was made (the Sim disconnects the arm's own)."""
        if self._twin is not None:
            pybullet.disconnect(physicsClientId=self._twin[0])
            self._twin = None

    # -- state -------------------------------------------------------------------------------
    def joints(self) -> list[float]:
        """The nine joint positions (seven arm joints, two fingers)."""
        states = pybullet.getJointStates(self.body, ARM_JOINTS + FINGER_JOINTS, physicsClientId=self.cid)
        return [s[0] for s in states]

    def reset_joints(self, q) -> None:
        """Put the joints at `q` (nine values) at rest and hold them there."""
        for j, v in zip(ARM_JOINTS + FINGER_JOINTS, q):
            pybullet.resetJointState(self.body, j, v, 0.0, physicsClientId=self.cid)
        self.finger_target = q[7]
        self._command(q[:7])
        self._command_fingers()
        self.yaw = self.measured_yaw()

    def ee_position(self) -> tuple[float, float, float]:
        """Where the grasp point (between the finger pads) is now."""
        state = pybullet.getLinkState(self.body, EE_LINK, computeForwardKinematics=True, physicsClientId=self.cid)
        return tuple(state[4])

    def measured_yaw(self) -> float:
        """The closing axis of the hand as it is now (inverse of hand_orientation), in (-pi/2, pi/2]."""
        orn = pybullet.getLinkState(self.body, EE_LINK, computeForwardKinematics=True, physicsClientId=self.cid)[5]
        return wrap_yaw(pybullet.getEulerFromQuaternion(orn)[2] - math.pi / 2)

    def wrist_room(self, position, yaw: float) -> float:
        """How far joint 7 stays from its limits in the IK solution for (position, yaw), seeded from now."""
        q7 = self.ik(position, yaw, iterations=100)[6]  # from afar: iterate to a real solution
        return min(q7 - LOWER[6], UPPER[6] - q7)

    def finger_opening(self) -> float:
        """Distance between the two finger pads' joint positions (m); 0.08 fully open."""
        q = self.joints()
        return q[7] + q[8]

    def hold(self) -> None:
        """Hold the joints where they are now (after a state restore the motors' old targets are stale)."""
        self._command(self.joints()[:7])
        self._command_fingers()

    # -- control ---------------------------------------------------------------------------
    def _command(self, q7) -> None:
        pybullet.setJointMotorControlArray(
            self.body, ARM_JOINTS, pybullet.POSITION_CONTROL, targetPositions=list(q7),
            forces=ARM_FORCES, positionGains=[self.config.position_gain] * 7, physicsClientId=self.cid)

    def _command_fingers(self) -> None:
        pybullet.setJointMotorControlArray(
            self.body, FINGER_JOINTS, pybullet.POSITION_CONTROL, targetPositions=[self.finger_target] * 2,
            forces=[self.config.grip_force] * 2, physicsClientId=self.cid)

    def ik(self, position, yaw: float, iterations: int | None = None, exact: bool = False) -> list[float]:
        """Null-space IK for the hand at `position` pointing down with closing axis `yaw` (7 arm joints).

        The null-space pull toward HOME leaves the solution 3-5 mm off `position` (which way
        depends on the pose); move_to's settle aims that out at the end of a motion. `exact`
        finishes the solve: a plain solve, seeded from the null-space posture on a kinematic twin
        (pybullet's IK seeds from a body's joints, and the simulated arm's must not be touched).
        """
        rest = list(HOME)
        rest[6] = HOME[6] + yaw  # pull the wrist toward the wanted yaw
        cid, body = self._twin_of_now() if exact else (self.cid, self.body)
        q = pybullet.calculateInverseKinematics(
            body, EE_LINK, list(position), hand_orientation(yaw), lowerLimits=LOWER, upperLimits=UPPER,
            jointRanges=RANGES, restPoses=rest, maxNumIterations=iterations or self.config.ik_iterations,
            residualThreshold=1e-5, physicsClientId=cid)
        if exact:
            for j, v in zip(ARM_JOINTS, q):
                pybullet.resetJointState(body, j, v, physicsClientId=cid)
            q = pybullet.calculateInverseKinematics(body, EE_LINK, list(position), hand_orientation(yaw),
                                                    maxNumIterations=FINISH_ITERATIONS, residualThreshold=1e-6,
                                                    physicsClientId=cid)
        return list(q[:7])

    def _twin_of_now(self) -> tuple[int, int]:
        """The kinematic twin (client, body), its joints set to the arm's now."""
        if self._twin is None:
            twin_cid = pybullet.connect(pybullet.DIRECT)
            self._twin = twin_cid, pybullet.loadURDF(str(DATA / ARM_URDF), [0, 0, 0], useFixedBase=True,
                                                     physicsClientId=twin_cid)
        cid, body = self._twin
        for j, v in zip(ARM_JOINTS + FINGER_JOINTS, self.joints()):
            pybullet.resetJointState(body, j, v, physicsClientId=cid)
        return cid, body

    def move_to(self, position, yaw: float | None = None, speed: float | None = None, exact: bool = False) -> float:
        """Move the hand along a straight line to `position` (and closing axis `yaw`); `exact` keeps
        it on the line from the first waypoint (see ik), where the plain IK starts with a jump of
        a few mm: what a lift between touching neighbours needs.

        Returns:
            The remaining distance (m) between the hand and `position` when the motion ends.
        """
        yaw = self.yaw if yaw is None else yaw
        start = self.ee_position()
        turn = abs(yaw - self.yaw)
        step_len = (speed or self.config.speed) * self.config.steps_per_waypoint / 240.0
        n = max(2, math.ceil(math.dist(start, position) / step_len))
        if self.finger_target > 0.0:
            if turn > 0.3:  # empty hand: turn the wrist first, then travel (IK tracks one big change at a time)
                self._line(start, start, yaw, math.ceil(turn / 0.2), exact)
        else:  # holding something: turn on the way, slowly enough that the object stays in the fingers
            n = max(n, math.ceil(turn / 0.08))
        self._line(start, position, yaw, n, exact)
        return self._converge(position, exact)

    def _line(self, start, end, yaw: float, n: int, exact: bool = False) -> None:
        """n IK waypoints from start to end while the yaw goes from self.yaw to `yaw`, on a smoothstep
        timing (start and stop without a jolt, so a held object stays put)."""
        yaw0 = self.yaw
        for i in range(1, n + 1):
            s = i / n
            s = s * s * (3 - 2 * s)
            self._command(self.ik([a + (b - a) * s for a, b in zip(start, end)], yaw0 + (yaw - yaw0) * s,
                                  exact=exact))
            self.step(self.config.steps_per_waypoint)
        self.yaw = yaw

    def _converge(self, position, exact: bool = False) -> float:
        """Hold the final pose until the hand is within tolerance, aiming past the error that gravity
        and the motors' finite gain leave (an integral correction), for at most settle_steps."""
        aim = list(position)
        ee = self.ee_position()
        err = math.dist(ee, position)
        for i in range(0, self.config.settle_steps, 4):
            if err <= self.config.tolerance:
                break
            if i >= 12:  # integrate only once the hand has caught up: earlier it winds up and overshoots
                aim = [a + 0.3 * (p - e) for a, p, e in zip(aim, position, ee)]
            push = math.dist(aim, position)
            if push > 0.01:  # past reach the error never closes: never aim more than 1 cm off
                aim = [p + (a - p) * 0.01 / push for a, p in zip(aim, position)]
            self._command(self.ik(aim, self.yaw, exact=exact))
            self.step(4)
            ee = self.ee_position()
            err = math.dist(ee, position)
        return err

    def move_joints(self, q, n_steps: int = 90) -> None:
        """Joint-space move to the seven arm joints `q` (e.g. HOME) over `n_steps`."""
        start = self.joints()[:7]
        n = max(1, n_steps // 3)
        for i in range(1, n + 1):
            s = i / n
            s = s * s * (3 - 2 * s)
            self._command([a + (b - a) * s for a, b in zip(start, q)])
            self.step(3)
        self.yaw = self.measured_yaw()

    def grip(self, opening: float, n_steps: int = 30) -> None:
        """Drive the fingers toward a total `opening` (m) and wait `n_steps`; 0 squeezes whatever is between."""
        self.finger_target = max(0.0, min(FINGER_OPEN, opening / 2))
        self._command_fingers()
        self.step(n_steps)

    def contacts(self, body: int) -> set[int]:
        """Which finger links (9, 10) touch `body` now."""
        points = pybullet.getContactPoints(self.body, body, physicsClientId=self.cid)
        return {p[3] for p in points if p[3] in FINGER_LINKS}

    def touching(self, body: int) -> bool:
        """Whether any arm link touches `body`."""
        return bool(pybullet.getContactPoints(self.body, body, physicsClientId=self.cid))


__all__ = ["Arm", "ArmConfig", "HOME", "EE_LINK", "FINGER_OPEN", "FINGER_REACH", "hand_orientation", "wrap_yaw"]
