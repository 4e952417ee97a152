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
opening) clear of the neighbours, world/arm.py moves the Panda, world/picking.py,
world/placing.py and world/motions.py (point, home) check, run and verify the operations through
the narrow `Handles` of world/handles.py, world/outcome.py words their results and
world/checks.py holds the physical checks. The Sim owns the state (what the hand holds, the undo
history): it runs each operation between a save and a restore and applies its result.
"""

from __future__ import annotations

import hashlib
import json
import math
from collections.abc import Callable
from dataclasses import dataclass, replace
from types import MappingProxyType

import pybullet

from world import checks, motions, picking, placing
from world.arm import Arm
from world.bodies import load_arm, load_scene_bodies, load_table
from world.config import GRASP_MODES, SimConfig
from world.handles import Handles, carried_lost, find
from world.outcome import ActionResult, Reason, fail, name
from world.scene import Scene, SceneObject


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
        if getattr(self, "_arm", None) is not None:
            self._arm.close()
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
        self._arm = Arm(cid, load_arm(cid), self.step, cfg.arm)
        self.held: int | None = None
        self._constraint: int | None = None
        self._history: list[_Saved] = []
        self.last_target: int | None = None
        self.step(cfg.load_settle_steps)
        self._settle(list(self._bodies))  # whatever was set down badly falls now, not during the first action
        self._sleep_resting()

    def close(self) -> None:
        """Disconnect the physics client; the Sim is unusable afterwards."""
        if getattr(self, "_cid", -1) >= 0:
            if getattr(self, "_arm", None) is not None:
                self._arm.close()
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

    def step(self, n: int) -> None:
        """Advance the physics `n` steps of `config.time_step` (what every motion does; also for tests
        that let the world run between operations)."""
        for _ in range(n):
            pybullet.stepSimulation(physicsClientId=self._cid)
        self.n_steps += n

    def _sleep_resting(self) -> None:
        """Put every still object to sleep so that Bullet skips it until something touches it."""
        for oid, body in self._bodies.items():
            if oid != self.held and checks.is_still(self._cid, body):
                pybullet.changeDynamics(body, -1, activationState=pybullet.ACTIVATION_STATE_SLEEP,
                                        physicsClientId=self._cid)

    @property
    def arm(self) -> Arm:
        """The Panda this world moves (its motions step the physics but bypass save, restore and undo)."""
        return self._arm

    def teleport(self, object_id: int, position, orientation=(0.0, 0.0, 0.0, 1.0)) -> None:
        """Set `object_id` at `position` (and quaternion `orientation`) at once, with no physics in
        between: what an outside hand (an elbow, a test) does to the table. Undo does not see it."""
        pybullet.resetBasePositionAndOrientation(self._bodies[object_id], position, orientation,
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

    # -- running operations -------------------------------------------------------------------
    def handles(self) -> Handles:
        """The narrow view of this world that operations (world/picking.py, placing.py, motions.py) use.

        Motions made through it bypass save, restore and undo: `pick`, `place` and the other
        operations wrap them; tests may call a primitive on it directly.
        """
        return Handles(config=self.config, arm=self._arm, objects=MappingProxyType(self._objects),
                       held=self.held, pose=self.pose, positions=self.positions, scene_now=self._scene_now,
                       bottom_centre=self._bottom_centre, touching=self._touching, gripping=self._gripping,
                       attach=self._attach, detach=self._detach, settle=self._settle)

    def _run(self, action: str, obj: SceneObject | None, label: str, operation: Callable[[Handles], ActionResult],
             held_after: int | None) -> ActionResult:
        """Save, run `operation(handles)`, and on success hold `held_after` and remember the save for
        undo; on failure (or a physics call refused) restore the save."""
        saved = self._save(label)
        if obj is not None:
            self.last_target = obj.id
        try:
            result = operation(self.handles())
        except pybullet.error as exc:  # a physics call refused: leave the world as it was
            result = fail(action, obj.id if obj else None, Reason.GRASP_SLIPPED,
                          f"the simulator refused the motion ({exc}); nothing moved")
        if result.ok:
            self.held = held_after
            self._commit(saved)
        else:
            self._restore(saved)
            self._drop(saved)
        self._sleep_resting()
        return result

    # -- operations ------------------------------------------------------------------------------
    def pick(self, object_id: int) -> ActionResult:
        """Pick `object_id` up and hold it above the table; see the module docstring."""
        obj = find(self._objects, "pick", object_id)
        if isinstance(obj, ActionResult):
            return obj
        refusal = picking.refusal(self.handles(), obj)
        if refusal is not None:
            return refusal
        pos = self.pose(obj.id)[0]
        return self._run("pick", obj, f"pick of {name(obj)}", lambda h: picking.do_pick(h, obj, pos), obj.id)

    def place(self, object_id: int, position) -> ActionResult:
        """Set `object_id` down on the table at (x, y); a z, if given, is ignored (use place_on to stack).

        Picks the object first when the hand is empty.
        """
        obj = find(self._objects, "place", object_id)
        if isinstance(obj, ActionResult):
            return obj
        return self._put(obj, placing.plan_place(self.handles(), obj, position))

    def place_on(self, object_id: int, other_id: int) -> ActionResult:
        """Stack `object_id` on `other_id` (into it, for a bowl); picks it first when the hand is empty."""
        obj = find(self._objects, "place_on", object_id)
        if isinstance(obj, ActionResult):
            return obj
        other = find(self._objects, "place_on", other_id)
        if isinstance(other, ActionResult):
            return other
        return self._put(obj, placing.plan_place_on(self.handles(), obj, other))

    def _put(self, obj: SceneObject, plan: placing.Put | ActionResult) -> ActionResult:
        if isinstance(plan, ActionResult):
            return plan
        return self._run(plan.action, obj, plan.label, lambda h: placing.put(h, obj, plan), None)

    def point(self, object_id: int) -> ActionResult:
        """Hold the hand 10 cm above `object_id`."""
        obj = find(self._objects, "point", object_id)
        if isinstance(obj, ActionResult):
            return obj
        pos = self.pose(obj.id)[0]
        refusal = motions.point_refusal(obj, pos)
        if refusal is not None:
            return refusal
        return self._run("point", obj, f"pointing at {name(obj)}", lambda h: motions.do_point(h, obj, pos), self.held)

    def home(self) -> ActionResult:
        """Raise the hand clear of everything and fold the arm to its home pose (a held object stays held)."""
        return self._run("home", None, "move home", motions.do_home, self.held)

    def held_lost(self) -> bool:
        """Whether the held object has left the hand (fallen or slid out)."""
        return carried_lost(self.handles(), self.held)

    def undo(self) -> ActionResult:
        """Put the world back as it was before the last successful operation."""
        if not self._history:
            return fail("undo", None, Reason.NOTHING_TO_UNDO, "there is nothing to undo")
        saved = self._history.pop()
        self._restore(saved)
        self._drop(saved)
        return ActionResult(ok=True, action="undo", object_id=self.held, summary=f"undid the {saved.label}")

    # -- what the handles reach ----------------------------------------------------------------
    def _scene_now(self) -> list[tuple[SceneObject, tuple[float, float, float]]]:
        out = []
        for oid, obj in self._objects.items():  # with the yaw it has now: the hand checks a block's square
            pos, yaw, _ = self.pose(oid)
            out.append((obj.moved(pos, yaw), pos))
        return out

    def _bottom_centre(self, object_id: int) -> tuple[float, float, float]:
        return checks.bottom_centre(self._cid, self._bodies[object_id], self._objects[object_id].height)

    def _touching(self, object_id: int) -> bool:
        return self._arm.touching(self._bodies[object_id])

    def _gripping(self, object_id: int) -> bool:
        """Both fingers touch the object (constraint setting: the weld holds it)."""
        if self.config.grasp == "constraint":
            return True
        return self._arm.contacts(self._bodies[object_id]) == {9, 10} and self._arm.finger_opening() > 0.002

    def _settle(self, object_ids) -> None:
        """Step until the objects `object_ids` are still (or settle_steps ran out)."""
        for _ in range(0, self.config.settle_steps, 6):
            self.step(6)
            if all(checks.is_still(self._cid, self._bodies[o]) for o in object_ids):
                return


__all__ = ["Sim", "SimConfig", "GRASP_MODES", "name"]
