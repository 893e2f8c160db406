"""An independent collision oracle: own URDF forward kinematics, python-fcl narrowphase.

Only mesh vertices and each geometry's offset come from pinocchio's parsed
GeometryModel; kinematics, transforms and the pair logic are this file's own.
"""

from __future__ import annotations

import itertools
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field

import coal
import fcl
import numpy as np

from taskc.scene import Box, Cylinder, Sphere


def rpy_matrix(r: float, p: float, y: float) -> np.ndarray:
    cr, sr, cp, sp, cy, sy = np.cos(r), np.sin(r), np.cos(p), np.sin(p), np.cos(y), np.sin(y)
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    return rz @ ry @ rx


def homogeneous(rotation: np.ndarray, translation: np.ndarray) -> np.ndarray:
    m = np.eye(4)
    m[:3, :3], m[:3, 3] = rotation, translation
    return m


def axis_angle(axis: np.ndarray, angle: float) -> np.ndarray:
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + np.sin(angle) * k + (1 - np.cos(angle)) * (k @ k)


@dataclass
class Joint:
    name: str
    kind: str
    parent: str
    child: str
    origin: np.ndarray
    axis: np.ndarray
    mimic: tuple[str, float, float] | None


class UrdfKinematics:
    """Forward kinematics straight from the URDF XML (no pinocchio)."""

    def __init__(self, urdf_path: str) -> None:
        root = ET.parse(urdf_path).getroot()
        self.joints: dict[str, Joint] = {}
        children: set[str] = set()
        for j in root.findall("joint"):
            o = j.find("origin")
            xyz = np.array(
                [float(v) for v in (o.get("xyz", "0 0 0") if o is not None else "0 0 0").split()]
            )
            rpy = [float(v) for v in (o.get("rpy", "0 0 0") if o is not None else "0 0 0").split()]
            a = j.find("axis")
            axis = np.array(
                [float(v) for v in (a.get("xyz") if a is not None else "1 0 0").split()]
            )
            m = j.find("mimic")
            mimic = None
            if m is not None:
                mimic = (m.get("joint"), float(m.get("multiplier", 1)), float(m.get("offset", 0)))
            child = j.find("child").get("link")
            children.add(child)
            self.joints[j.get("name")] = Joint(
                j.get("name"),
                j.get("type"),
                j.find("parent").get("link"),
                child,
                homogeneous(rpy_matrix(*rpy), xyz),
                axis / np.linalg.norm(axis),
                mimic,
            )
        self.links = [link.get("name") for link in root.findall("link")]
        self.root = next(link for link in self.links if link not in children)
        self.by_child = {j.child: j for j in self.joints.values()}

    def rigid_group(self, link: str) -> str:
        """The nearest ancestor (or itself) reached only through fixed joints."""
        while link in self.by_child and self.by_child[link].kind == "fixed":
            link = self.by_child[link].parent
        return link

    def link_poses(self, values: dict[str, float]) -> dict[str, np.ndarray]:
        values = dict(values)
        for j in self.joints.values():
            if j.mimic is not None:
                src, mult, off = j.mimic
                values[j.name] = mult * values[src] + off
        poses = {self.root: np.eye(4)}

        def pose(link: str) -> np.ndarray:
            if link not in poses:
                j = self.by_child[link]
                motion = np.eye(4)
                v = values.get(j.name, 0.0)
                if j.kind in ("revolute", "continuous"):
                    motion[:3, :3] = axis_angle(j.axis, v)
                elif j.kind == "prismatic":
                    motion[:3, 3] = j.axis * v
                poses[link] = pose(j.parent) @ j.origin @ motion
            return poses[link]

        for link in self.links:
            pose(link)
        return poses


def fcl_geometry(geometry) -> fcl.CollisionGeometry:
    if isinstance(geometry, coal.Box):
        return fcl.Box(*(2 * np.asarray(geometry.halfSide)))
    if isinstance(geometry, coal.BVHModelBase):
        vertices = np.asarray(geometry.vertices())
        tris = np.array(
            [[geometry.tri_indices(i)[k] for k in range(3)] for i in range(geometry.num_tris)]
        )
        model = fcl.BVHModel()
        model.beginModel(len(vertices), len(tris))
        model.addSubModel(vertices, tris)
        model.endModel()
        return model
    raise TypeError(type(geometry))


def fcl_shape(shape) -> fcl.CollisionGeometry:
    if isinstance(shape, Box):
        return fcl.Box(*shape.size)
    if isinstance(shape, Sphere):
        return fcl.Sphere(shape.radius)
    if isinstance(shape, Cylinder):
        return fcl.Cylinder(shape.radius, shape.height)
    raise TypeError(type(shape))


def set_pose(obj: fcl.CollisionObject, m: np.ndarray) -> None:
    obj.setTransform(fcl.Transform(m[:3, :3], m[:3, 3]))


@dataclass
class Body:
    """One fcl object with the name collisions are reported under."""

    name: str
    obj: fcl.CollisionObject
    offset: np.ndarray  # pose in its parent link frame (or world)
    link: str | None  # None: a world object


@dataclass
class Oracle:
    """Robot geometry, world objects and an optional held object, checked pair by pair."""

    kinematics: UrdfKinematics
    joint_names: tuple[str, ...]
    robot: list[Body]
    world: list[Body] = field(default_factory=list)
    held: list[Body] = field(default_factory=list)

    @classmethod
    def for_robot(cls, robot) -> Oracle:
        kin = UrdfKinematics(str(robot.urdf_path))
        model = robot.model
        bodies = []
        for go in robot.collision_model.geometryObjects:
            frame = model.frames[go.parentFrame]
            offset = (frame.placement.inverse() * go.placement).homogeneous
            obj = fcl.CollisionObject(fcl_geometry(go.geometry), fcl.Transform())
            bodies.append(Body(frame.name, obj, offset, frame.name))
        return cls(kin, robot.joint_names, bodies)

    def add_world(self, name: str, shape, pose: np.ndarray) -> None:
        obj = fcl.CollisionObject(fcl_shape(shape), fcl.Transform())
        set_pose(obj, pose)
        self.world.append(Body(name, obj, pose, None))

    def add_held(self, name: str, shape, link: str, offset: np.ndarray) -> None:
        self.held.append(
            Body(name, fcl.CollisionObject(fcl_shape(shape), fcl.Transform()), offset, link)
        )

    def colliding(self, q: np.ndarray) -> set[tuple[str, str]]:
        """Every colliding name pair, SRDF-disabled ones included; no ACM applied."""
        poses = self.kinematics.link_poses(dict(zip(self.joint_names, q, strict=True)))
        for body in [*self.robot, *self.held]:
            set_pose(body.obj, poses[body.link] @ body.offset)
        rigid = {b.name: self.kinematics.rigid_group(b.name) for b in self.robot}
        found: set[tuple[str, str]] = set()

        def check(a: Body, b: Body) -> None:
            key = tuple(sorted((a.name, b.name)))
            if key in found:
                return
            request, result = fcl.CollisionRequest(), fcl.CollisionResult()
            if fcl.collide(a.obj, b.obj, request, result) > 0:
                found.add(key)

        for a, b in itertools.combinations(self.robot, 2):
            if a.name == b.name or rigid[a.name] == rigid[b.name]:
                continue
            check(a, b)
        for a in [*self.robot, *self.held]:
            for w in self.world:
                check(a, w)
        for h in self.held:
            for a in self.robot:
                check(h, a)
        for a, b in itertools.combinations(self.held, 2):
            check(a, b)
        return found

    def min_distance(self, q: np.ndarray, disabled) -> tuple[float, tuple[str, str]]:
        """Minimum distance over robot self pairs (minus ``disabled``) and robot-world pairs."""
        poses = self.kinematics.link_poses(dict(zip(self.joint_names, q, strict=True)))
        for body in self.robot:
            set_pose(body.obj, poses[body.link] @ body.offset)
        rigid = {b.name: self.kinematics.rigid_group(b.name) for b in self.robot}
        candidates = [
            (a, b)
            for a, b in itertools.combinations(self.robot, 2)
            if rigid[a.name] != rigid[b.name] and frozenset((a.name, b.name)) not in disabled
        ]
        candidates += [(a, w) for a in self.robot for w in self.world]
        best = (float("inf"), ("", ""))
        for a, b in candidates:
            result = fcl.DistanceResult()
            d = fcl.distance(a.obj, b.obj, fcl.DistanceRequest(), result)
            if d < best[0]:
                best = (d, tuple(sorted((a.name, b.name))))
        return best
