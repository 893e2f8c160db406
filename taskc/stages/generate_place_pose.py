"""GeneratePlacePose: place poses of an attached object about world z (MTC GeneratePlacePose)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pinocchio as pin

from taskc.core.context import InitContext
from taskc.core.properties import PropertyError
from taskc.core.solution import Solution, SubTrajectory
from taskc.core.stage import Stage
from taskc.core.state import InterfaceState
from taskc.scene import Box, Cylinder, PlanningScene, SceneError, Shape, Sphere
from taskc.spec.stages.generators import GeneratePlacePoseSpec
from taskc.stages._gen_common import as_frame_pose
from taskc.stages._gen_pose import PoseGenerator
from taskc.stages.frames import WORLD, FramePose, IKFrame

__all__ = ["GeneratePlacePose", "place_candidates", "rotation_count"]


def rotation_count(shape: Shape | None) -> tuple[int, bool]:
    """``(rotations about world z, whether allow_z_flip applies)`` for an object's shape.

    MTC's counts: cylinder and sphere 10; a box 4 if its x and y sizes agree
    (within 1e-5), else 2; anything else (meshes, subframes) only the given pose and
    its flip about the object's x axis, whatever ``allow_z_flip`` says.
    """
    if isinstance(shape, Cylinder | Sphere):
        return 10, True
    if isinstance(shape, Box):
        dx, dy, _ = shape.size
        return (4 if abs(dx - dy) < 1e-5 else 2), True
    return 1, False


def place_candidates(nominal: pin.SE3, shape: Shape | None, allow_z_flip: bool) -> list[pin.SE3]:
    """The object poses tried for a place at ``nominal``.

    ``nominal`` (and its flip about its own x axis, if allowed) rotated about the
    world z axis through its position, in equal steps.

    Counts (see ``rotation_count``): cylinder/sphere 10, square box 4, other box 2,
    doubled with ``allow_z_flip``; other shapes 2 (nominal and flipped).
    """
    rotations, flip_option = rotation_count(shape)
    flips = (2 if allow_z_flip else 1) if flip_option else 2
    poses = []
    for flip in range(flips):
        pose = nominal * pin.SE3(
            pin.AngleAxis(flip * math.pi, np.array([1.0, 0, 0])).matrix(), np.zeros(3)
        )
        for i in range(rotations):
            turn = pin.AngleAxis(i * 2.0 * math.pi / rotations, np.array([0, 0, 1.0])).matrix()
            poses.append(pin.SE3(turn @ pose.rotation, pose.translation.copy()))
    return poses


class GeneratePlacePose(PoseGenerator):
    """Spawns place poses for the attached ``object``, rotated about the world z axis.

    For each monitored solution (cheapest first): the ``pose`` where the object's
    frame should go is resolved in the world, and each of ``place_candidates`` is
    spawned with the properties ``target_pose`` (``FramePose("world", candidate)``)
    and ``ik_frame`` (``IKFrame(object)``), so a ComputeIK around it moves the
    object itself to the target. Each candidate carries a ``"place frame"`` marker.
    A monitored scene where the object is unknown or not attached gives the failure
    ``"frame 'X' is not known"`` / ``"object 'X' is not attached to the robot"``.

    Args:
        name: The stage's name.
        monitor: The monitored stage, or its path below the task root.
        object: The attached object (or ``object/subframe``) to place (inherited).
        pose: Where its frame goes (FramePose or world ``pin.SE3``).
        allow_z_flip: Also try it upside down (flipped about its x axis).
        **kwargs: Passed on to ``Stage``.

    Properties:
        object (str): The attached object.
        pose (FramePose): The nominal place pose of the object frame.
        allow_z_flip (bool): Also try the object upside down.
    """

    marker_name = "place frame"

    def __init__(
        self,
        name: str = "generate place pose",
        monitor: Stage | str | None = None,
        *,
        object: str | None = None,
        pose: FramePose | pin.SE3 | None = None,
        allow_z_flip: bool = GeneratePlacePoseSpec.default("allow_z_flip"),
        **kwargs: Any,
    ) -> None:
        super().__init__(name, monitor, **kwargs)
        p = self.properties
        p.declare("object", str, description="The attached object to place.")
        p.declare("pose", FramePose, description="Where the object frame is placed.")
        p.declare(
            "allow_z_flip",
            bool,
            GeneratePlacePoseSpec.default("allow_z_flip"),
            "Also try placing the object upside down.",
        )
        p.configure_init_from("parent", ["object"])
        if object is not None:
            p.set("object", object)
        if pose is not None:
            p.set("pose", as_frame_pose(pose))
        p.set("allow_z_flip", allow_z_flip)

    def init(self, ctx: InitContext) -> None:
        """Require ``object`` and ``pose``."""
        super().init(ctx)
        for name in ("object", "pose"):
            try:
                self.require(name, anonymous=True)
            except PropertyError as exc:
                ctx.error(self, exc.message)

    def check_upstream(self, scene: PlanningScene) -> str:
        """The object must be known and attached to the robot."""
        obj = self.properties.get("object")
        base = obj.partition("/")[0]
        if not scene.has_frame(obj):
            return f"frame '{obj}' is not known"
        if base not in scene.attached:
            return f"object '{base}' is not attached to the robot"
        return ""

    def generate(self, upstream: Solution) -> None:
        """Spawn every candidate pose."""
        scene = self.upstream_scene(upstream)
        p = self.properties
        obj: str = p.get("object")
        pose: FramePose = p.get("pose")
        try:
            nominal = pose.resolve(scene)
        except SceneError as exc:
            self.spawn(InterfaceState(scene), SubTrajectory.failure(f"place pose: {exc}"))
            return
        held = scene.attached.get(obj)
        shape = held.object.shape if held is not None else None
        for candidate in place_candidates(nominal, shape, p.get("allow_z_flip")):
            self.spawn_target(
                upstream,
                scene,
                FramePose(WORLD, candidate),
                properties={"ik_frame": IKFrame(obj)},
            )
