"""The shared collision world: robot plus object geometry in one pinocchio GeometryModel."""

from __future__ import annotations

from collections import OrderedDict
from collections.abc import Iterable, Mapping
from dataclasses import dataclass
from typing import Any, Protocol

import numpy as np
import pinocchio as pin
from numpy.typing import NDArray

from taskc.scene.acm import AllowedCollisionMatrix
from taskc.scene.objects import AttachedObject, CollisionObject
from taskc.scene.shapes import Shape, coal_geometry

BoolMatrix = NDArray[np.bool_]
BoolArray = NDArray[np.bool_]
FloatMatrix = NDArray[np.float64]
GeometryKey = tuple[tuple[str, Shape], ...]
"""The geometry set a world is built for: ``(object name, shape)`` sorted by name."""

#: Worlds with at most this many geometries use coal's naive broadphase (every
#: pair's AABBs tested, no tree to update), larger ones a dynamic AABB tree.
#: Measured on the Panda (17 geometries) plus N small boxes, CPU time per
#: state over random states: 19 geometries naive 12.5 µs, tree 21.2 µs; 59:
#: 25.5 against 39.0 µs; 99: 48.5 against 58.8 µs (a batch on the tree pool:
#: 47.4 µs). On the free states of planned Panda trajectories: naive 6.4 µs,
#: tree pool 8.3 µs.
NAIVE_BROADPHASE_UP_TO = 64

#: Pair decisions a world keeps, by ACM and attachments (see ``decide_through``).
DECISIONS_KEPT = 64


class RobotLike(Protocol):
    """What the scene needs of a robot (``taskc.robot.RobotModel`` provides it)."""

    @property
    def model(self) -> Any:
        """The kinematic ``pinocchio.Model``."""

    @property
    def collision_model(self) -> Any:
        """The ``pinocchio.GeometryModel`` with the self-collision pairs to check."""

    @property
    def disabled_collisions(self) -> frozenset[frozenset[str]]:
        """Link pairs never checked (SRDF ``disable_collisions``)."""


@dataclass(frozen=True, eq=False)
class Binding:
    """The per-scene part of a world: object placements and active pairs.

    Attributes:
        placements: ``(parent joint, parent frame, placement)`` for each object
            geometry, in world order.
        decisions: Whether each of the world's name pairs is checked.
        active: Symmetric ``ngeoms × ngeoms`` matrix of the pairs to check.
        active_indices: Indices into ``geometry.collisionPairs`` of those pairs.
    """

    placements: tuple[tuple[int, int, pin.SE3], ...]
    decisions: BoolArray
    active: BoolMatrix
    active_indices: tuple[int, ...]


class CollisionWorld:
    """Robot and object geometry in one GeometryModel, with a broadphase manager.

    The manager is coal's naive one (all pairs of AABBs) up to
    :data:`NAIVE_BROADPHASE_UP_TO` geometries, else a dynamic AABB tree.

    A world depends only on the robot and on the set of object names and
    shapes, so every scene with that set shares it: poses, attachments and the
    ACM are a :class:`Binding` written into the world before a query
    (:meth:`bind`), which is a no-op when the same binding is already in.
    Robot geometry comes first, with the robot's indices; objects follow,
    sorted by name. Coal shapes are shared, never copied.

    Checked pairs: the robot's self pairs plus its SRDF-disabled link pairs
    (so an ACM can re-enable them), every robot geometry with every object,
    and every pair of objects where at least one is attached.
    """

    def __init__(self, robot: RobotLike, key: GeometryKey) -> None:
        """Build the world of ``robot`` with the objects of ``key``."""
        self.robot = robot
        self.key = key
        model = robot.model
        self.model = model
        robot_geometry = robot.collision_model
        geometry = pin.GeometryModel()
        for go in robot_geometry.geometryObjects:
            geometry.addGeometryObject(go)
        self.num_robot_geometries: int = int(robot_geometry.ngeoms)
        owners = [model.frames[go.parentFrame].name for go in robot_geometry.geometryObjects]
        self.object_ids: dict[str, int] = {}
        for name, shape in key:
            go = pin.GeometryObject(name, 0, 0, pin.SE3.Identity(), coal_geometry(shape))
            self.object_ids[name] = int(geometry.addGeometryObject(go))
            owners.append(name)
        self.owners: tuple[str, ...] = tuple(owners)
        self.geometry = geometry
        self._add_pairs(robot, robot_geometry)
        self.pairs = np.array(
            [(cp.first, cp.second) for cp in geometry.collisionPairs], dtype=int
        ).reshape(-1, 2)
        self._robot_names = frozenset(owners[: self.num_robot_geometries])
        name_pair_index: dict[tuple[str, str], int] = {}
        for i, j in self.pairs:
            name_pair_index.setdefault((owners[i], owners[j]), len(name_pair_index))
        self.name_pairs: tuple[tuple[str, str], ...] = tuple(name_pair_index)
        """Distinct ``(owner, owner)`` name pairs, in pair order."""
        self.pair_name_ids = np.array(
            [name_pair_index[(owners[i], owners[j])] for i, j in self.pairs], dtype=int
        )
        """For each collision pair, the index of its name pair."""
        self.name_pair_ids: dict[str, list[int]] = {}
        for k, (a, b) in enumerate(self.name_pairs):
            self.name_pair_ids.setdefault(a, []).append(k)
            self.name_pair_ids.setdefault(b, []).append(k)
        self.data = model.createData()
        self.frame_data = model.createData()
        self.geometry_data = geometry.createData()
        self.naive = geometry.ngeoms <= NAIVE_BROADPHASE_UP_TO
        """Whether the manager is the naive one (single-threaded batches loop over it)."""
        manager_type = (
            pin.BroadPhaseManager_NaiveCollisionManager
            if self.naive
            else pin.BroadPhaseManager_DynamicAABBTreeCollisionManager
        )
        self.manager = manager_type(model, geometry, self.geometry_data)
        self.aabbs: list[Any] = [obj.getAABB() for obj in self.manager.getCollisionObjects()]
        """World AABB of every geometry (live views, updated by each broadphase check)."""
        self.bound: Binding | None = None
        self._reference: tuple[AllowedCollisionMatrix, BoolArray] | None = None
        self._decided: OrderedDict[
            tuple[AllowedCollisionMatrix, tuple[tuple[str, frozenset[str]], ...]], BoolArray
        ] = OrderedDict()
        self._pool: Any = None
        self._pool_bound: Binding | None = None

    def _add_pairs(self, robot: RobotLike, robot_geometry: Any) -> None:
        geometry = self.geometry
        n = self.num_robot_geometries
        seen: set[tuple[int, int]] = set()
        for cp in robot_geometry.collisionPairs:
            geometry.addCollisionPair(pin.CollisionPair(cp.first, cp.second))
            seen.add((min(cp.first, cp.second), max(cp.first, cp.second)))
        joints = [go.parentJoint for go in robot_geometry.geometryObjects]
        disabled = robot.disabled_collisions
        for i in range(n):
            for j in range(i + 1, n):
                pair = frozenset((self.owners[i], self.owners[j]))
                if (i, j) not in seen and joints[i] != joints[j] and pair in disabled:
                    geometry.addCollisionPair(pin.CollisionPair(i, j))
        objects = sorted(self.object_ids.values())
        for k, o in enumerate(objects):
            for i in range(n):
                geometry.addCollisionPair(pin.CollisionPair(i, o))
            for p in objects[:k]:
                geometry.addCollisionPair(pin.CollisionPair(p, o))

    def is_robot_geometry(self, index: int) -> bool:
        """Whether geometry ``index`` belongs to the robot (not to an object)."""
        return index < self.num_robot_geometries

    def placements(
        self,
        objects: Mapping[str, CollisionObject],
        attached: Mapping[str, AttachedObject],
    ) -> tuple[tuple[int, int, pin.SE3], ...]:
        """Parent joint, parent frame and placement of each object geometry."""
        model = self.model
        out: list[tuple[int, int, pin.SE3]] = []
        for name, _shape in self.key:
            if name in objects:
                out.append((0, 0, objects[name].pose))
            else:
                held = attached[name]
                frame_id = int(model.getFrameId(held.link))
                frame = model.frames[frame_id]
                out.append((int(frame.parentJoint), frame_id, frame.placement * held.object.pose))
        return tuple(out)

    def decide(
        self,
        attached: Mapping[str, AttachedObject],
        acm: AllowedCollisionMatrix,
        base: BoolArray | None = None,
        names: Iterable[str] = (),
    ) -> BoolArray:
        """Whether each name pair is checked, given the attachments and the ACM.

        With ``base`` (the decisions of a parent scene), only the name pairs
        involving ``names`` are decided again.
        """
        if base is None:
            todo: Iterable[int] = range(len(self.name_pairs))
            decisions = np.zeros(len(self.name_pairs), dtype=bool)
        else:
            todo = sorted({k for name in names for k in self.name_pair_ids.get(name, ())})
            decisions = base.copy()
        for k in todo:
            a, b = self.name_pairs[k]
            decisions[k] = self._check(
                a, a in self._robot_names, b, b in self._robot_names, attached, acm
            )
        return decisions

    def decide_through(
        self,
        attached: Mapping[str, AttachedObject],
        acm: AllowedCollisionMatrix,
        reference: AllowedCollisionMatrix,
    ) -> BoolArray:
        """:meth:`decide` from scratch, by way of earlier answers of this world (kept).

        Decisions depend only on the ACM and on which objects are attached with
        which touch links, so scenes that differ in poses alone (each grasp of
        an object, say) share them. Otherwise, with nothing attached and
        ``reference`` as the ACM, every name pair is decided once per world; a
        scene whose ACM is close to ``reference`` (a robot's default ACM with a
        few edits) then decides only the pairs of the names its edits and
        attachments touch.
        """
        held = tuple(sorted((name, a.touch_links) for name, a in attached.items()))
        key = (acm, held)
        known = self._decided.get(key)
        if known is not None:
            self._decided.move_to_end(key)
            return known
        kept = self._reference
        if kept is None or kept[0] is not reference:
            kept = self._reference = (reference, self.decide({}, reference))
        names = set(attached)
        for pair in acm.differing_pairs(reference):
            names.update(pair)
        ours, theirs = acm.defaults(), reference.defaults()
        names.update(
            n for n in ours.keys() | theirs.keys() if ours.get(n, False) != theirs.get(n, False)
        )
        decisions = self.decide(attached, acm, kept[1], names)
        decisions.setflags(write=False)
        self._decided[key] = decisions
        while len(self._decided) > DECISIONS_KEPT:
            self._decided.popitem(last=False)
        return decisions

    @staticmethod
    def _check(
        a: str,
        a_robot: bool,
        b: str,
        b_robot: bool,
        attached: Mapping[str, AttachedObject],
        acm: AllowedCollisionMatrix,
    ) -> bool:
        if acm.allowed(a, b):
            return False
        if a_robot and b_robot:
            return True
        held_a, held_b = attached.get(a), attached.get(b)
        if a_robot:
            return held_b is None or a not in held_b.touch_links
        if b_robot:
            return held_a is None or b not in held_a.touch_links
        return held_a is not None or held_b is not None

    def binding(
        self,
        placements: tuple[tuple[int, int, pin.SE3], ...],
        decisions: BoolArray,
    ) -> Binding:
        """The binding of these placements and name-pair decisions."""
        flat = decisions[self.pair_name_ids]
        active = np.zeros((len(self.owners), len(self.owners)), dtype=bool)
        first, second = self.pairs[flat].T
        active[first, second] = active[second, first] = True
        indices = tuple(np.flatnonzero(flat).tolist())
        return Binding(placements, decisions, active, indices)

    def bind(self, binding: Binding) -> None:
        """Write ``binding`` into the shared geometry, unless it is already there."""
        if self.bound is binding:
            return
        geometry_objects = self.geometry.geometryObjects
        for (name, _shape), (joint, frame, placement) in zip(
            self.key, binding.placements, strict=True
        ):
            go = geometry_objects[self.object_ids[name]]
            go.parentJoint = joint
            go.parentFrame = frame
            go.placement = placement
        self.geometry_data.setActiveCollisionPairs(self.geometry, binding.active)
        self.bound = binding

    def collide_batch(
        self, binding: Binding, states: FloatMatrix, threads: int, stop_at_first: bool
    ) -> BoolArray:
        """Collision flags of many states at once, on a pool of ``threads`` managers.

        With one thread and the naive manager, the states are checked in a loop
        over :attr:`manager` instead (cheaper per state than the tree pool).

        Args:
            binding: The scene's binding.
            states: Joint states, shape ``(N, nq)``.
            threads: OpenMP threads (pinocchio releases the GIL here).
            stop_at_first: Stop the batch at the first colliding state; the
                flags after it are then meaningless.
        """
        if len(states) == 0:
            return np.zeros(0, dtype=bool)
        self.bind(binding)
        if threads <= 1 and self.naive:
            return self._collide_loop(states, stop_at_first)
        pool = self._pool
        if pool is None or pool.size() < threads:
            pool = pin.BroadPhaseManagerPool_DynamicAABBTreeCollisionManager(
                self.model, self.geometry, max(threads, 1)
            )
            self._pool, self._pool_bound = pool, None
        if self._pool_bound is not binding:
            ids = pin.StdVec_Index()
            for index in self.object_ids.values():
                ids.append(index)
            pool.sync(self.geometry, ids)
            # The pool copies placements from geometry_data: give every geometry a real
            # placement first (a fresh GeometryData holds uninitialized ones, and coal
            # then rejects their bounding volumes at random).
            pin.updateGeometryPlacements(
                self.model, self.data, self.geometry, self.geometry_data, states[0]
            )
            pool.update(self.geometry_data)
            self._pool_bound = binding
        flags = pin.computeCollisionsInParallel(threads, pool, states.T, True, stop_at_first)
        return np.asarray(flags, dtype=bool)

    def _collide_loop(self, states: FloatMatrix, stop_at_first: bool) -> BoolArray:
        """Collision flags of ``states`` (already bound), one call per state."""
        flags = np.zeros(len(states), dtype=bool)
        collide = pin.computeCollisions
        model, data, manager = self.model, self.data, self.manager
        for k, q in enumerate(states):
            if collide(model, data, manager, q, True):
                flags[k] = True
                if stop_at_first:
                    break
        return flags


class WorldCache:
    """Least-recently-used collision worlds of one robot, keyed by geometry set."""

    def __init__(self, robot: RobotLike, size: int = 16) -> None:
        """A cache of at most ``size`` worlds for ``robot``."""
        self.robot = robot
        self.size = size
        self._worlds: OrderedDict[GeometryKey, CollisionWorld] = OrderedDict()

    def get(self, names_and_shapes: Iterable[tuple[str, Shape]]) -> CollisionWorld:
        """The world for these objects, built on first use."""
        key: GeometryKey = tuple(sorted(names_and_shapes, key=lambda item: item[0]))
        world = self._worlds.get(key)
        if world is None:
            world = CollisionWorld(self.robot, key)
            self._worlds[key] = world
            while len(self._worlds) > self.size:
                self._worlds.popitem(last=False)
        else:
            self._worlds.move_to_end(key)
        return world

    def __len__(self) -> int:
        return len(self._worlds)
