"""Immutable planning scenes with collision and distance queries through coal.

A :class:`PlanningScene` is a snapshot: joint state, world objects, attached
objects and an allowed-collision matrix (ACM). Every edit returns a new scene
that shares the robot model and, when the set of object names and shapes is
unchanged, the collision world (one pinocchio ``GeometryModel`` with the robot
and the objects, and a broadphase manager, ``taskc.scene.world``)::

    import numpy as np
    import pinocchio as pin
    from taskc.robot import load_robot
    from taskc.scene import Box, CollisionObject, PlanningScene

    robot = load_robot("panda")
    below = pin.XYZQUATToSE3([0.5, 0.0, -0.03, 0.0, 0.0, 0.0, 1.0])
    table = CollisionObject("table", Box((1.0, 1.0, 0.05)), below)
    scene = PlanningScene(robot, robot.state("ready"), [table])
    assert scene.is_valid()                         # collision-free?
    print(scene.min_distance())                     # clearance (m) and the closest pair
    handle = {"handle": pin.XYZQUATToSE3([0, 0, 0.02, 0, 0, 0, 1])}
    box = CollisionObject("box", Box((0.02, 0.02, 0.06)), scene.frame_pose("tcp"), handle)
    touching = scene.with_object(box)
    print(touching.colliding_pairs())               # [("box", "panda_leftfinger"), ...]
    held = touching.attach("box", "panda_hand", ["panda_leftfinger", "panda_rightfinger"])
    assert held.is_valid()
    print(held.frame_pose("box/handle", relative_to="panda_hand"))

API (exact signatures in the classes):

* Shapes (frozen dataclasses): ``Box(size)``, ``Cylinder(radius, height)``
  (along z), ``Sphere(radius)``, ``Mesh(path, scale=(1, 1, 1))``.
* ``CollisionObject(name, shape, pose=SE3.Identity(), subframes={})``;
  ``AttachedObject(object, link, touch_links=frozenset())`` (object pose
  relative to ``link``; ``link`` is always a touch link).
* ``AllowedCollisionMatrix(entries=(), defaults=None)``: ``allow``, ``forbid``,
  ``allow_all``, ``forbid_all``, ``allowed(a, b)``, ``merged``, ``entries()``.
* ``PlanningScene(robot, q=None, objects=(), attached=(), acm=None)``; the
  robot's SRDF-disabled pairs are always the base of the ACM.

  - derive: ``with_state(q)``, ``with_object(obj, relative_to=None)``,
    ``without_object(name)``, ``move_object(name, pose, relative_to=None)``,
    ``attach(name, link, touch_links=())``, ``with_attached(att)``,
    ``detach(name)``, ``allow(a, b)``, ``forbid(a, b)``, ``allow_all(names)``,
    ``forbid_all(names)``, ``with_acm(acm)``;
  - collision: ``is_valid(q=None) -> bool`` (the hot path: one broadphase
    check), ``are_valid(states, threads=1) -> ndarray[bool]`` and
    ``all_valid(states, threads=1) -> bool`` (batches),
    ``colliding_pairs(q=None) -> list[tuple[str, str]]``,
    ``contacts(q=None) -> list[Contact]``, ``checked_pairs()``,
    ``min_distance(q=None, include="all") -> Clearance`` (``"all"``,
    ``"self"`` or ``"world"`` pairs);
  - frames: ``frame_pose(name, q=None, relative_to=None) -> SE3``,
    ``has_frame(name)``, ``frame_names()``;
  - comparison: ``is_compatible(other, tolerance=1e-4)`` (MTC's Connect
    rule) and ``==`` (exact: same robot, state, objects, attachments, ACM).

Errors are :class:`SceneError` (a ``TaskcError``) naming the closest valid name.

A collision world is shared state: scenes write their placements and active
pairs into it before each query. That is cheap and safe within one thread (the
GIL is held throughout), but scenes are not thread-safe; parallelism comes
from processes, or from ``are_valid(..., threads=n)``.
"""

from taskc.scene.acm import AllowedCollisionMatrix
from taskc.scene.errors import SceneError
from taskc.scene.objects import POSE_TOLERANCE, AttachedObject, CollisionObject, same_pose
from taskc.scene.queries import Clearance, Contact, PairSet
from taskc.scene.robot_info import WORLD_FRAME
from taskc.scene.scene import TOUCH_TOLERANCE, PlanningScene
from taskc.scene.shapes import Box, Cylinder, Mesh, Shape, Sphere
from taskc.scene.world import CollisionWorld, RobotLike

__all__ = [
    "POSE_TOLERANCE",
    "TOUCH_TOLERANCE",
    "WORLD_FRAME",
    "AllowedCollisionMatrix",
    "AttachedObject",
    "Box",
    "Clearance",
    "CollisionObject",
    "CollisionWorld",
    "Contact",
    "Cylinder",
    "Mesh",
    "PairSet",
    "PlanningScene",
    "RobotLike",
    "SceneError",
    "Shape",
    "Sphere",
    "same_pose",
]
