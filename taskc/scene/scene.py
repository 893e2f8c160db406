"""PlanningScene: an immutable snapshot of robot state, objects and allowed collisions."""

from __future__ import annotations

from collections.abc import Iterable, Mapping, Sequence
from types import MappingProxyType

import numpy as np
import pinocchio as pin

from taskc.core.kinematic_scene import ClearanceResult as KinematicClearance
from taskc.errors import unknown_name
from taskc.scene import frames, kinematic
from taskc.scene.acm import AllowedCollisionMatrix, as_names
from taskc.scene.checks import check_acm_names, check_link, check_new_name, check_state
from taskc.scene.errors import SceneError
from taskc.scene.objects import POSE_TOLERANCE, AttachedObject, CollisionObject
from taskc.scene.queries import (
    Clearance,
    Contact,
    FloatArray,
    PairSet,
    clearance,
    colliding,
    contacts,
)
from taskc.scene.robot_info import WORLD_FRAME, robot_info
from taskc.scene.world import Binding, BoolArray, CollisionWorld, RobotLike

TOUCH_TOLERANCE = 1e-6
"""Penetration (m) up to which two bodies only touch (see ``PlanningScene.penetrating_pairs``).

An object resting on a table touches it at float precision; MoveIt (FCL) does not
call that a collision, so MTC's pick demo attaches the object before it allows the
object–table contact. coal reports such a contact with a depth of ~0.
"""


class PlanningScene:
    """An immutable planning scene: joint state, world and attached objects, ACM.

    Every edit returns a new scene and shares all it can with this one: the
    robot model is never copied, and the collision world (pinocchio geometry,
    broadphase manager) is shared by every scene with the same object names
    and shapes. A state change shares everything; moving, attaching and
    detaching objects only changes the placements written into the world
    before a query; an ACM edit only changes the active pairs.

    ``is_valid(q)`` for many ``q`` in a row on one scene is the planning hot
    path: one broadphase collision check, nothing else.

    Names: robot links and tool frames are pinocchio BODY/OP frames; world and
    attached objects share one name space, disjoint from the robot's frames;
    an object's subframe is ``"object/subframe"``; ``"world"`` is the fixed
    world frame.
    """

    __slots__ = ("_acm", "_attached", "_binding", "_info", "_objects", "_q", "_world")

    def __init__(
        self,
        robot: RobotLike,
        q: Iterable[float] | None = None,
        objects: Iterable[CollisionObject] = (),
        attached: Iterable[AttachedObject] = (),
        acm: AllowedCollisionMatrix | None = None,
    ) -> None:
        """Create a scene.

        Args:
            robot: The robot (``taskc.robot.load_robot(...)``).
            q: Joint positions (``robot.model.nq`` values); the neutral
                configuration when omitted.
            objects: World objects, poses in the world frame.
            attached: Objects held by robot links.
            acm: Allowed collisions on top of the robot's SRDF-disabled pairs.

        Raises:
            SceneError: Duplicate or clashing names, unknown links, a wrong state size.
        """
        info = robot_info(robot)
        self._info = info
        if q is None:
            model = robot.model
            q = np.clip(pin.neutral(model), model.lowerPositionLimit, model.upperPositionLimit)
        self._q = check_state(info, q)
        world_objects: dict[str, CollisionObject] = {}
        held: dict[str, AttachedObject] = {}
        for obj in objects:
            check_new_name(self._info, obj.name, world_objects, held)
            world_objects[obj.name] = obj
        for att in attached:
            check_new_name(self._info, att.name, world_objects, held)
            check_link(self._info, att.link, "attach link")
            for link in att.touch_links:
                check_link(self._info, link, "touch link")
            held[att.name] = att
        self._objects: Mapping[str, CollisionObject] = MappingProxyType(world_objects)
        self._attached: Mapping[str, AttachedObject] = MappingProxyType(held)
        self._acm = info.default_acm if acm is None else info.default_acm.merged(acm)
        self._world = self._world_for(world_objects, held)
        self._binding: Binding | None = None

    # ----------------------------------------------------------------- derivation

    def _derive(
        self,
        *,
        q: FloatArray | None = None,
        objects: Mapping[str, CollisionObject] | None = None,
        attached: Mapping[str, AttachedObject] | None = None,
        acm: AllowedCollisionMatrix | None = None,
        changed: Iterable[str] | None = None,
    ) -> PlanningScene:
        """A new scene sharing everything not given.

        Args:
            q: New joint state.
            objects: New world objects.
            attached: New attached objects.
            acm: New ACM.
            changed: Names whose pair decisions may differ from this scene's
                (``()`` when only poses changed); None to decide all again.
        """
        scene = PlanningScene.__new__(PlanningScene)
        scene._info = self._info
        scene._q = self._q if q is None else q
        scene._objects = self._objects if objects is None else MappingProxyType(dict(objects))
        scene._attached = self._attached if attached is None else MappingProxyType(dict(attached))
        scene._acm = self._acm if acm is None else acm
        geometry_changed = objects is not None or attached is not None
        world = (
            scene._world_for(scene._objects, scene._attached) if geometry_changed else self._world
        )
        scene._world = world
        parent = self._binding
        scene._binding = None  # computed on the first query
        if not geometry_changed and acm is None:
            scene._binding = parent
        elif parent is not None and world is self._world and changed is not None:
            placements = parent.placements
            if geometry_changed:
                placements = world.placements(scene._objects, scene._attached)
            names = tuple(changed)
            if names:
                decisions = world.decide(scene._attached, scene._acm, parent.decisions, names)
                scene._binding = world.binding(placements, decisions)
            else:
                scene._binding = Binding(
                    placements, parent.decisions, parent.active, parent.active_indices
                )
        return scene

    def with_state(self, q: Iterable[float]) -> PlanningScene:
        """The same scene with the robot at ``q``; shares the world and its binding."""
        return self._derive(q=check_state(self._info, q))

    def with_object(self, obj: CollisionObject, relative_to: str | None = None) -> PlanningScene:
        """Add a world object, or replace the world object of the same name.

        Args:
            obj: The object.
            relative_to: A frame its pose is expressed in (default: world),
                resolved at this scene's state.
        """
        if obj.name in self._attached:
            raise SceneError(f"object '{obj.name}' is attached to the robot; detach it first")
        check_new_name(self._info, obj.name)
        if relative_to is not None:
            obj = obj.with_pose(self.frame_pose(relative_to) * obj.pose)
        objects = dict(self._objects)
        same_shape = obj.name in objects and objects[obj.name].shape == obj.shape
        objects[obj.name] = obj
        return self._derive(objects=objects, changed=() if same_shape else None)

    def without_object(self, name: str) -> PlanningScene:
        """Remove world object ``name``."""
        self._world_object(name)
        objects = {k: v for k, v in self._objects.items() if k != name}
        return self._derive(objects=objects)

    def move_object(
        self, name: str, pose: pin.SE3, relative_to: str | None = None
    ) -> PlanningScene:
        """Move world object ``name`` to ``pose`` (in ``relative_to``, default world)."""
        obj = self._world_object(name)
        if relative_to is not None:
            pose = self.frame_pose(relative_to) * pose
        objects = dict(self._objects)
        objects[name] = obj.with_pose(pose)
        return self._derive(objects=objects, changed=())

    def attach(self, name: str, link: str, touch_links: str | Iterable[str] = ()) -> PlanningScene:
        """Attach world object ``name`` to ``link``, keeping its current world pose.

        The object then moves with the link; its collisions with ``link`` and
        ``touch_links`` are ignored.
        """
        obj = self._world_object(name)
        check_link(self._info, link, "attach link")
        touch = frozenset(as_names(touch_links))
        for other in touch:
            check_link(self._info, other, "touch link")
        relative = self.frame_pose(link).actInv(obj.pose)
        objects = {k: v for k, v in self._objects.items() if k != name}
        attached = dict(self._attached)
        attached[name] = AttachedObject(obj.with_pose(relative), link, touch)
        return self._derive(objects=objects, attached=attached, changed=(name,))

    def with_attached(self, attached_object: AttachedObject) -> PlanningScene:
        """Add an attached object directly (its pose relative to its link)."""
        name = attached_object.name
        check_new_name(self._info, name, self._objects, self._attached)
        check_link(self._info, attached_object.link, "attach link")
        for other in attached_object.touch_links:
            check_link(self._info, other, "touch link")
        attached = dict(self._attached)
        attached[name] = attached_object
        return self._derive(attached=attached)

    def detach(self, name: str) -> PlanningScene:
        """Detach ``name``: it becomes a world object at its current pose."""
        if name not in self._attached:
            known = list(self._attached)
            if name in self._objects:
                raise SceneError(f"object '{name}' is not attached to the robot")
            raise SceneError(unknown_name("attached object", name, known))
        held = self._attached[name]
        pose = self.frame_pose(held.link) * held.object.pose
        attached = {k: v for k, v in self._attached.items() if k != name}
        objects = dict(self._objects)
        objects[name] = held.object.with_pose(pose)
        return self._derive(objects=objects, attached=attached, changed=(name,))

    def allow(self, first: str | Iterable[str], second: str | Iterable[str]) -> PlanningScene:
        """Allow collisions between every name of ``first`` and of ``second``."""
        check_acm_names(self._info, self.object_names(), first, second)
        changed = (*as_names(first), *as_names(second))
        return self._derive(acm=self._acm.allow(first, second), changed=changed)

    def forbid(self, first: str | Iterable[str], second: str | Iterable[str]) -> PlanningScene:
        """Forbid collisions between every name of ``first`` and of ``second``."""
        check_acm_names(self._info, self.object_names(), first, second)
        changed = (*as_names(first), *as_names(second))
        return self._derive(acm=self._acm.forbid(first, second), changed=changed)

    def allow_all(self, names: str | Iterable[str]) -> PlanningScene:
        """Allow ``names`` to touch anything."""
        check_acm_names(self._info, self.object_names(), names)
        return self._derive(acm=self._acm.allow_all(names), changed=as_names(names))

    def forbid_all(self, names: str | Iterable[str]) -> PlanningScene:
        """Forbid ``names`` to touch anything (undoes :meth:`allow_all`)."""
        check_acm_names(self._info, self.object_names(), names)
        return self._derive(acm=self._acm.forbid_all(names), changed=as_names(names))

    def with_acm(self, acm: AllowedCollisionMatrix) -> PlanningScene:
        """The same scene with ``acm`` as its whole allowed-collision matrix."""
        return self._derive(acm=acm)

    # ------------------------------------------------------------------- queries

    def _bind(self) -> Binding:
        """This scene's binding (built on first use), written into the shared world."""
        binding = self._binding
        if binding is None:
            world = self._world
            placements = world.placements(self._objects, self._attached)
            decisions = world.decide_through(self._attached, self._acm, self._info.default_acm)
            binding = self._binding = world.binding(placements, decisions)
        if self._world.bound is not binding:
            self._world.bind(binding)
        return binding

    def _state_arg(self, q: FloatArray | None) -> FloatArray:
        if q is None:
            return self._q
        return q if type(q) is np.ndarray else np.asarray(q, dtype=float)

    def _bad_state(self, q: FloatArray | None) -> SceneError:
        state = np.asarray(self._q if q is None else q)
        if state.shape == (self._info.nq,):
            return SceneError(f"joint state must hold floats, got dtype {state.dtype}")
        return SceneError(f"joint state needs {self._info.nq} values, got shape {state.shape}")

    def is_valid(self, q: FloatArray | None = None) -> bool:
        """Whether the robot at ``q`` (default: the scene's state) is collision-free.

        Checks robot self-collision, robot and attached objects against world
        objects, and attached objects against the robot, minus allowed pairs.
        Joint limits are not checked.
        """
        self._bind()
        world = self._world
        state = self._q if q is None else q if type(q) is np.ndarray else np.asarray(q, float)
        try:
            return not pin.computeCollisions(world.model, world.data, world.manager, state, True)
        except (ValueError, TypeError):
            raise self._bad_state(state) from None

    def are_valid(self, states: FloatArray, threads: int = 1) -> BoolArray:
        """Collision-free verdict of each row of ``states`` (shape ``(N, nq)``).

        With ``threads`` above 1, one call into pinocchio for the whole batch on
        that many OpenMP threads; else a loop over the world's manager in one
        function (:meth:`taskc.scene.world.CollisionWorld.collide_batch`).
        """
        return ~self._collide_batch(states, threads, stop_at_first=False)

    def all_valid(self, states: FloatArray, threads: int = 1) -> bool:
        """Whether every row of ``states`` is collision-free; stops at the first collision."""
        return not bool(np.any(self._collide_batch(states, threads, stop_at_first=True)))

    def _collide_batch(self, states: FloatArray, threads: int, stop_at_first: bool) -> BoolArray:
        batch = np.ascontiguousarray(states, dtype=float)
        if batch.ndim != 2 or batch.shape[1] != self._info.nq:
            raise SceneError(f"states need shape (N, {self._info.nq}), got {batch.shape}")
        if threads < 1:
            raise SceneError(f"threads must be at least 1, got {threads}")
        if not len(batch):
            return np.zeros(0, dtype=bool)
        binding = self._bind()
        return self._world.collide_batch(binding, batch, threads, stop_at_first)

    def colliding_pairs(self, q: FloatArray | None = None) -> list[tuple[str, str]]:
        """The pairs of names (links, objects) in collision, each sorted, sorted."""
        binding = self._bind()
        try:
            return colliding(self._world, binding, self._state_arg(q))
        except (ValueError, TypeError):
            raise self._bad_state(q) from None

    def checked_pairs(self) -> list[tuple[str, str]]:
        """The name pairs (links, objects) that collision queries check, each sorted, sorted."""
        binding = self._bind()
        world = self._world
        checked = zip(world.name_pairs, binding.decisions, strict=True)
        return sorted({(a, b) if a <= b else (b, a) for (a, b), on in checked if on})

    def contacts(self, q: FloatArray | None = None) -> list[Contact]:
        """One contact (point, normal, depth) per colliding geometry pair."""
        binding = self._bind()
        try:
            return contacts(self._world, binding, self._state_arg(q))
        except (ValueError, TypeError):
            raise self._bad_state(q) from None

    def penetrating_pairs(
        self, q: FloatArray | None = None, tolerance: float = TOUCH_TOLERANCE
    ) -> list[tuple[str, str]]:
        """The colliding pairs that penetrate by more than ``tolerance`` (m), sorted.

        Bodies that only touch (an object resting on a table, at float precision)
        are not in collision by this measure, as MoveIt's FCL check has it.
        """
        if self.is_valid(q):
            return []
        return sorted({c.pair for c in self.contacts(q) if c.depth > tolerance})

    def min_distance(self, q: FloatArray | None = None, include: PairSet = "all") -> Clearance:
        """The closest checked pair and its distance (negative or 0 when colliding).

        Args:
            q: Joint positions; the scene's state by default.
            include: ``"all"`` checked pairs, ``"self"`` (robot and attached
                objects among themselves) or ``"world"`` (anything against a
                world object).
        """
        binding = self._bind()
        objects = frozenset(self._objects)
        try:
            return clearance(self._world, binding, self._state_arg(q), objects, include)
        except (ValueError, TypeError):
            raise self._bad_state(q) from None

    # ------------------------------------------- KinematicScene (cost terms)

    def joint_positions(self, joint_names: Sequence[str]) -> FloatArray:
        """The scene's values of ``joint_names`` (core's ``KinematicScene``)."""
        return kinematic.joint_positions(self, joint_names)

    def link_pose(self, link: str, joint_names: Sequence[str], positions: FloatArray) -> FloatArray:
        """World pose (4x4) of ``link`` with the given joints set; KeyError if unknown."""
        return kinematic.link_pose(self, link, joint_names, positions)

    def clearance(
        self,
        joint_names: Sequence[str],
        positions: FloatArray,
        *,
        group: str | None,
        with_world: bool,
        cumulative: bool,
    ) -> KinematicClearance:
        """Distance of ``group`` to the world or the robot (see ``taskc.scene.kinematic``)."""
        return kinematic.clearance(
            self,
            joint_names,
            positions,
            group=group,
            with_world=with_world,
            cumulative=cumulative,
        )

    # -------------------------------------------------------------------- frames

    def frame_pose(
        self, name: str, q: FloatArray | None = None, relative_to: str | None = None
    ) -> pin.SE3:
        """The pose of frame ``name``, in the world or in frame ``relative_to``.

        Frames: ``"world"``, robot links and tool frames, world and attached
        objects, and their subframes as ``"object/subframe"``.

        Raises:
            SceneError: An unknown frame (with the closest match) or a bad state.
        """
        state = self._state_arg(q)
        pose = self._world_pose(name, state)
        if relative_to is None or relative_to == WORLD_FRAME:
            return pose
        return self._world_pose(relative_to, state).actInv(pose)

    def _world_pose(self, name: str, q: FloatArray) -> pin.SE3:
        try:
            pose = frames.world_pose(
                self._info, self._world.frame_data, self._objects, self._attached, name, q
            )
        except (ValueError, TypeError):
            raise self._bad_state(q) from None
        if pose is None:
            raise SceneError(unknown_name("frame", name, self.frame_names()))
        return pose

    def has_frame(self, name: str) -> bool:
        """Whether :meth:`frame_pose` knows ``name``."""
        return frames.has_frame(self._info, self._objects, self._attached, name)

    def frame_names(self) -> list[str]:
        """Every frame name :meth:`frame_pose` accepts, sorted."""
        return frames.frame_names(self._info, self._objects, self._attached)

    # ------------------------------------------------------------ comparisons

    def is_compatible(self, other: PlanningScene, tolerance: float = POSE_TOLERANCE) -> bool:
        """Whether a Connect stage may join this scene to ``other`` (MTC's rule).

        Same robot; the same world objects with the same shapes and poses
        within ``tolerance``; the same attached objects on the same links with
        the same poses relative to them. Joint states and ACMs may differ.
        """
        if self._info is not other._info:
            return False
        if self._objects.keys() != other._objects.keys():
            return False
        if self._attached.keys() != other._attached.keys():
            return False
        return all(
            o.matches(other._objects[n], tolerance) for n, o in self._objects.items()
        ) and all(a.matches(other._attached[n], tolerance) for n, a in self._attached.items())

    def __eq__(self, other: object) -> bool:
        if not isinstance(other, PlanningScene):
            return NotImplemented
        return (
            self._info is other._info
            and np.array_equal(self._q, other._q)
            and dict(self._objects) == dict(other._objects)
            and dict(self._attached) == dict(other._attached)
            and self._acm == other._acm
        )

    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        return (
            f"PlanningScene(objects={sorted(self._objects)}, attached={sorted(self._attached)}, "
            f"acm={len(self._acm)} entries)"
        )

    # --------------------------------------------------------------- accessors

    @property
    def robot(self) -> RobotLike:
        """The robot."""
        return self._info.robot

    @property
    def q(self) -> FloatArray:
        """Joint positions (read-only array)."""
        return self._q

    @property
    def objects(self) -> Mapping[str, CollisionObject]:
        """World objects by name, poses in the world frame."""
        return self._objects

    @property
    def attached(self) -> Mapping[str, AttachedObject]:
        """Attached objects by name, poses relative to their links."""
        return self._attached

    @property
    def acm(self) -> AllowedCollisionMatrix:
        """The allowed-collision matrix, SRDF-disabled pairs included."""
        return self._acm

    @property
    def world(self) -> CollisionWorld:
        """The shared collision world (geometry, broadphase manager)."""
        return self._world

    @property
    def links(self) -> frozenset[str]:
        """The robot's link names."""
        return self._info.links

    def object_names(self) -> list[str]:
        """World and attached object names, sorted."""
        return sorted([*self._objects, *self._attached])

    # ------------------------------------------------------------------ checks

    def _world_for(
        self, objects: Mapping[str, CollisionObject], attached: Mapping[str, AttachedObject]
    ) -> CollisionWorld:
        shapes = [(n, o.shape) for n, o in objects.items()]
        shapes += [(n, a.object.shape) for n, a in attached.items()]
        return self._info.worlds.get(shapes)

    def _world_object(self, name: str) -> CollisionObject:
        obj = self._objects.get(name)
        if obj is None:
            if name in self._attached:
                raise SceneError(f"object '{name}' is attached to the robot; detach it first")
            raise SceneError(unknown_name("object", name, self._objects))
        return obj
