"""Headless pybullet world: a table, the Panda, the scene's objects; pick, place, stack, point, undo.

Every operation runs real physics (the fingers squeeze the object and friction lifts it, or a
fixed constraint holds it in the "constraint" setting; a released object lands by simulation)
and then checks itself against the physics: a pick must leave the object off the table and
moving with the hand; a place must leave it within `place_tolerance` of the target, upright,
with no other object pushed more than `disturb_tolerance`. A failure restores the world saved
before the call and comes back as an ActionResult with a reason and a sentence.

Speed: resting objects are put to sleep (Bullet skips them until touched), the hand moves
along IK waypoints a few physics steps apart, and settling stops as soon as everything is still,
so a pick costs a few hundred steps of 1/240 s.

Parts: world/bodies.py builds the bodies, world/grasp.py plans a grasp (closing axis, height,
opening) clear of the neighbours, world/arm.py moves the Panda, world/picking.py and
world/placing.py run and verify the operations, world/checks.py holds the physical checks.
"""

from __future__ import annotations

import hashlib
import json
import math
from dataclasses import dataclass, field, replace

import pybullet

from world import checks, picking, placing
from world.arm import HOME, Arm, ArmConfig
from world.bodies import load_arm, load_scene_bodies, load_table
from world.grasp import FINGER_REACH
from world.outcome import (
    GRASP_SLIPPED,
    NO_SUCH_OBJECT,
    NOTHING_TO_UNDO,
    OFF_TABLE,
    TOO_CLOSE,
    ActionResult,
)
from world.picking import name
from world.scene import Scene, SceneObject

GRASP_MODES = ("friction", "constraint")


@dataclass(frozen=True)
class SimConfig:
    """Physics and motion settings; the defaults are what the benchmark measures."""

    grasp: str = "friction"  # or "constraint": a fixed joint holds the object once the fingers close
    seed: int = 0  # recorded for replays; the physics itself has no randomness
    time_step: float = 1 / 240  # pybullet's default: stable contacts for 3 cm objects
    solver_iterations: int = 50  # while anything is awake Bullet solves every resting contact: cost scales with this
    load_settle_steps: int = 24  # let a loaded scene come to rest before it sleeps
    grip_steps: int = 30  # the fingers need ~0.1 s to close and build up force
    release_steps: int = 15
    settle_steps: int = 150  # at most; settling ends as soon as everything is still
    lift: float = 0.1  # lift at least this far above the pick height
    travel_clearance: float = 0.04  # carried things pass this far above the tallest object
    drop_gap: float = 0.006  # release with the object's bottom this far above its support (a few mm fall)
    approach_speed: float = 0.45  # m/s for the last straight part down to a grasp or a release
    place_tolerance: float = 0.015  # the 1.5 cm
    disturb_tolerance: float = 0.01  # the 1 cm
    tilt_tolerance: float = 0.2  # rad (11 degrees): beyond this a placed object is not upright
    history: int = 32  # undo steps kept
    arm: ArmConfig = field(default_factory=ArmConfig)


@dataclass(frozen=True)
class _Saved:
    state: int
    held: int | None
    yaw: float
    finger: float
    label: str


class Sim:
    """A pybullet DIRECT world built from a Scene. See the module docstring for the contract."""

    def __init__(self, scene: Scene, config: SimConfig | None = None):
        """Build the world. Raises ValueError for a scene that is not a Scene or an unknown grasp mode."""
        self.config = config or SimConfig()
        if self.config.grasp not in GRASP_MODES:
            raise ValueError(f"unknown grasp mode {self.config.grasp!r}; choose one of {', '.join(GRASP_MODES)}")
        if not isinstance(scene, Scene):
            raise ValueError(f"Sim needs a world.scene.Scene, got {type(scene).__name__}; load one with load_scene")
        self._cid = pybullet.connect(pybullet.DIRECT)
        self.n_steps = 0
        self._history: list[_Saved] = []
        self._scene0 = scene
        self.reset(scene)

    # -- world lifecycle ---------------------------------------------------------------------
    def reset(self, scene: Scene | None = None) -> None:
        """Rebuild the world from `scene` (default: the scene this Sim last started from)."""
        scene = scene if isinstance(scene, Scene) else self._scene0
        cid, cfg = self._cid, self.config
        for saved in self._history:
            self._drop(saved)
        pybullet.resetSimulation(physicsClientId=cid)
        pybullet.setGravity(0, 0, -9.81, physicsClientId=cid)
        pybullet.setPhysicsEngineParameter(fixedTimeStep=cfg.time_step, numSolverIterations=cfg.solver_iterations,
                                           deterministicOverlappingPairs=1, physicsClientId=cid)
        self._scene0 = scene
        self._objects = {o.id: o for o in scene.objects}
        self._table = load_table(cid)
        self._bodies = load_scene_bodies(cid, scene)
        for body in self._bodies.values():
            pybullet.changeDynamics(body, -1, activationState=pybullet.ACTIVATION_STATE_ENABLE_SLEEPING,
                                    physicsClientId=cid)
        self._arm = Arm(cid, load_arm(cid), self._step, cfg.arm)
        self.held: int | None = None
        self._constraint: int | None = None
        self._history: list[_Saved] = []
        self.last_target: int | None = None
        self._step(cfg.load_settle_steps)
        self._settle(list(self._bodies))  # whatever was set down badly falls now, not during the first action
        self._sleep_resting()

    def close(self) -> None:
        """Disconnect the physics client; the Sim is unusable afterwards."""
        if getattr(self, "_cid", -1) >= 0:
            for saved in self._history:
                pybullet.removeState(saved.state, physicsClientId=self._cid)
            pybullet.disconnect(physicsClientId=self._cid)
            self._cid = -1

    def __del__(self):  # a Sim dropped without close() must not keep its physics client alive
        try:
            self.close()
        except Exception:  # noqa: BLE001 - interpreter shutdown may have torn pybullet down already
            pass

    def __enter__(self) -> Sim:
        return self

    def __exit__(self, *exc) -> None:
        self.close()

    def _step(self, n: int) -> None:
        for _ in range(n):
            pybullet.stepSimulation(physicsClientId=self._cid)
        self.n_steps += n

    def _sleep_resting(self) -> None:
        """Put every still object to sleep so that Bullet skips it until something touches it."""
        for oid, body in self._bodies.items():
            if oid != self.held and checks.is_still(self._cid, body):
                pybullet.changeDynamics(body, -1, activationState=pybullet.ACTIVATION_STATE_SLEEP,
                                        physicsClientId=self._cid)

    # -- reading the world -------------------------------------------------------------------
    def pose(self, object_id: int) -> tuple[tuple[float, float, float], float, float]:
        """(position, yaw, tilt) of an object now; tilt is the angle of its up axis from vertical."""
        return checks.pose(self._cid, self._bodies[object_id])

    def positions(self) -> dict[int, tuple[float, float, float]]:
        """Every object's position now, by id."""
        return {oid: self.pose(oid)[0] for oid in self._bodies}

    def scene(self) -> Scene:
        """The current poses as a Scene with the same ids and attributes.

        Structures keep only members still within 2 cm of where the scene put them, and only
        groups that keep at least two members: a row with its middle block taken is two blocks.
        """
        objects, kept = [], set()
        for obj in self._scene0.objects:
            pos, yaw, _ = self.pose(obj.id)
            objects.append(obj.moved(pos, yaw))
            if self.held != obj.id and math.dist(pos, obj.position) <= 0.02:
                kept.add(obj.id)
        structures = {}
        for kind, groups in self._scene0.structures.items():
            left = [[i for i in g if i in kept] for g in groups]
            structures[kind] = [g for g in left if len(g) >= 2]
        return replace(self._scene0, objects=tuple(objects), structures=structures)

    def state_digest(self) -> str:
        """sha256 of the poses (mm, centiradians) and the held id: same scene + same commands, same digest."""
        rows = []
        for oid in sorted(self._bodies):
            pos, yaw, _ = self.pose(oid)
            rows.append([oid, *(round(v, 3) + 0.0 for v in pos), round(yaw, 2) + 0.0])
        rows.append(["held", self.held])
        return hashlib.sha256(json.dumps(rows).encode()).hexdigest()

    # -- save / restore ----------------------------------------------------------------------
    def _save(self, label: str) -> _Saved:
        state = pybullet.saveState(physicsClientId=self._cid)
        return _Saved(state, self.held, self._arm.yaw, self._arm.finger_target, label)

    def _restore(self, saved: _Saved) -> None:
        self._detach()
        pybullet.restoreState(stateId=saved.state, physicsClientId=self._cid)
        self.held = saved.held
        self._arm.yaw = saved.yaw
        self._arm.finger_target = saved.finger
        self._arm.hold()
        if self.held is not None:
            self._attach(self.held)
        self._sleep_resting()

    def _drop(self, saved: _Saved) -> None:
        pybullet.removeState(saved.state, physicsClientId=self._cid)

    def _commit(self, saved: _Saved) -> None:
        self._history.append(saved)
        if len(self._history) > self.config.history:
            self._drop(self._history.pop(0))

    def _attach(self, object_id: int) -> None:
        """In the constraint setting, weld the held object to the hand where it is now."""
        if self.config.grasp != "constraint" or self._constraint is not None:
            return
        self._constraint = checks.weld(self._cid, self._arm.body, self._bodies[object_id])

    def _detach(self) -> None:
        if self._constraint is not None:
            pybullet.removeConstraint(self._constraint, physicsClientId=self._cid)
            self._constraint = None

    # -- result helpers ------------------------------------------------------------------------
    def _fail(self, action: str, object_id, reason: str, message: str, **kw) -> ActionResult:
        return ActionResult(ok=False, action=action, object_id=object_id if isinstance(object_id, int) else None,
                            reason=reason, message=message, **kw)

    def _lookup(self, action: str, object_id) -> SceneObject | ActionResult:
        obj = self._objects.get(object_id) if isinstance(object_id, int) and not isinstance(object_id, bool) else None
        if obj is not None:
            return obj
        ids = ", ".join(map(str, sorted(self._objects))) or "none"
        return self._fail(action, object_id, NO_SUCH_OBJECT,
                          f"there is no object {object_id!r} on the table; the ids are {ids}")

    def _run(self, action: str, obj: SceneObject | None, label: str, body, *args) -> ActionResult:
        """Save, run `body(obj, *args)` (an ActionResult), restore on failure, remember on success."""
        saved = self._save(label)
        if obj is not None:
            self.last_target = obj.id
        try:
            result = body(obj, *args)
        except pybullet.error as exc:  # a physics call refused: leave the world as it was
            result = self._fail(action, obj.id if obj else None, GRASP_SLIPPED,
                                f"the simulator refused the motion ({exc}); nothing moved")
        if result.ok:
            self._commit(saved)
        else:
            self._restore(saved)
            self._drop(saved)
        self._sleep_resting()
        return result

    # -- operations ------------------------------------------------------------------------------
    def pick(self, object_id: int) -> ActionResult:
        """Pick `object_id` up and hold it above the table; see the module docstring."""
        obj = self._lookup("pick", object_id)
        if isinstance(obj, ActionResult):
            return obj
        refusal = picking.refusal(self, obj)
        if refusal is not None:
            return refusal
        return self._run("pick", obj, f"pick of {name(obj)}", picking.do_pick, self, self.pose(obj.id)[0])

    def _gripping(self, object_id: int) -> bool:
        """Both fingers touch the object (constraint setting: the weld holds it)."""
        if self.config.grasp == "constraint":
            return True
        return self._arm.contacts(self._bodies[object_id]) == {9, 10} and self._arm.finger_opening() > 0.002

    def _disturbance(self, action: str, obj: SceneObject | None, moved: dict[int, float],
                     before: dict | None = None) -> ActionResult | None:
        """A failure when another object was knocked off the table or pushed too far, else None.

        Objects already off the table in `before` (fallen earlier) are not blamed on this action.
        """
        oid_ = obj.id if obj else self.held
        mover = f"moving {name(obj)}" if obj else "moving my arm"
        for oid in moved:
            was_on = before is None or checks.reach_problem(before[oid], table_only=True) is None
            if was_on and checks.reach_problem(self.pose(oid)[0], table_only=True) is not None:
                return self._fail(action, oid_, OFF_TABLE, f"{mover} knocked {name(self._objects[oid])} off the "
                                  "table; I put everything back", moved=moved)
        far = {oid: d for oid, d in moved.items() if d > self.config.disturb_tolerance
               and (before is None or checks.reach_problem(before[oid], table_only=True) is None)}
        if far:
            oid = max(far, key=far.get)
            return self._fail(action, oid_, TOO_CLOSE, f"{mover} pushed {name(self._objects[oid])} "
                              f"{far[oid] * 100:.1f} cm; I put everything back", moved=moved)
        return None

    def point(self, object_id: int) -> ActionResult:
        """Hold the hand 10 cm above `object_id`."""
        obj = self._lookup("point", object_id)
        if isinstance(obj, ActionResult):
            return obj
        pos = self.pose(obj.id)[0]
        where = checks.reach_problem(pos)
        if where is not None:
            return self._fail("point", obj.id, where[0], f"cannot point at {name(obj)} at {pos[0]:.2f}, "
                              f"{pos[1]:.2f}: {where[1]}")
        return self._run("point", obj, f"pointing at {name(obj)}", self._do_point, pos)

    def _do_point(self, obj: SceneObject, pos) -> ActionResult:
        hang = self._hang()
        above = max(self._travel_z(hang=hang), pos[2] + obj.height / 2 + 0.1 + hang)
        before = self.positions()
        self._rise(above)
        self._arm.move_to((pos[0], pos[1], above))
        return self._motion_result("point", obj, before, f"pointed at {name(obj)} at {pos[0]:.2f}, {pos[1]:.2f}")

    def home(self) -> ActionResult:
        """Raise the hand clear of everything and fold the arm to its home pose (a held object stays held)."""
        return self._run("home", None, "move home", self._do_home)

    def _do_home(self, _obj) -> ActionResult:
        before = self.positions()
        self._rise(self._travel_z(hang=self._hang()))
        self._arm.move_joints(HOME[:7])
        return self._motion_result("home", None, before, "moved home")

    def _motion_result(self, action: str, obj: SceneObject | None, before, summary: str) -> ActionResult:
        """Check a motion that should touch nothing: the held object is still held, nothing was pushed."""
        if self.held is not None and self.held_lost():
            return self._fail(action, self.held, GRASP_SLIPPED, f"{name(self._objects[self.held])} slipped out "
                              "of my fingers on the way; it is back in my hand")
        moved = checks.displaced(before, self.positions(), exclude={self.held})
        problem = self._disturbance(action, obj, moved, before)
        if problem is not None:
            return problem
        return ActionResult(ok=True, action=action, object_id=obj.id if obj else self.held, moved=moved,
                            summary=summary)

    def held_lost(self) -> bool:
        """Whether the held object has left the hand (fallen or slid out)."""
        if self.held is None:
            return False
        pos = self.pose(self.held)[0]
        return math.dist(pos, self._arm.ee_position()) > 0.6 * self._objects[self.held].height + 0.03 \
            or not self._gripping(self.held)

    def undo(self) -> ActionResult:
        """Put the world back as it was before the last successful operation."""
        if not self._history:
            return self._fail("undo", None, NOTHING_TO_UNDO, "there is nothing to undo")
        saved = self._history.pop()
        self._restore(saved)
        self._drop(saved)
        return ActionResult(ok=True, action="undo", object_id=self.held, summary=f"undid the {saved.label}")

    # -- places ------------------------------------------------------------------------------
    def place(self, object_id: int, position) -> ActionResult:
        """Set `object_id` down on the table at (x, y); a z, if given, is ignored (use place_on to stack).

        Picks the object first when the hand is empty.
        """
        return placing.place(self, object_id, position)

    def place_on(self, object_id: int, other_id: int) -> ActionResult:
        """Stack `object_id` on `other_id` (into it, for a bowl); picks it first when the hand is empty."""
        return placing.place_on(self, object_id, other_id)

    # -- motion helpers ----------------------------------------------------------------------
    def _scene_now(self) -> list[tuple[SceneObject, tuple[float, float, float]]]:
        return [(obj, self.pose(oid)[0]) for oid, obj in self._objects.items()]

    def _neighbours(self, object_id: int):
        return [(o, p) for o, p in self._scene_now() if o.id not in (object_id, self.held)]

    def _hang(self) -> float:
        """How far below the grasp point the held object (or, empty, the fingertips) reaches."""
        if self.held is None:
            return FINGER_REACH
        obj = self._objects[self.held]
        return max(FINGER_REACH, self._arm.ee_position()[2] - (self.pose(obj.id)[0][2] - obj.height / 2))

    def _travel_z(self, hang: float) -> float:
        """Hand height at which whatever hangs `hang` below it passes over every object on the table."""
        tops = [p[2] + o.height / 2 for o, p in self._scene_now() if o.id != self.held]
        return min(0.6, max(tops + [0.0]) + self.config.travel_clearance + hang)

    def _rise(self, z: float) -> None:
        """Straight up to height z (never down): leave the current spot without sweeping across it."""
        x, y, z0 = self._arm.ee_position()
        if z > z0 + 0.005:
            self._arm.move_to((x, y, z))

    def _settle(self, bodies) -> None:
        """Step until `bodies` are still (or settle_steps ran out)."""
        for _ in range(0, self.config.settle_steps, 6):
            self._step(6)
            if all(checks.is_still(self._cid, self._bodies[o]) for o in bodies):
                return


__all__ = ["Sim", "SimConfig", "GRASP_MODES", "name"]
