"""GeneratePose: one target pose per monitored solution, for ComputeIK (MTC GeneratePose)."""

from __future__ import annotations

from typing import Any

import pinocchio as pin

from taskc.core.context import InitContext
from taskc.core.properties import PropertyError
from taskc.core.solution import Solution
from taskc.core.stage import Stage
from taskc.stages._gen_common import as_frame_pose
from taskc.stages._gen_pose import PoseGenerator
from taskc.stages.frames import FramePose

__all__ = ["GeneratePose"]


class GeneratePose(PoseGenerator):
    """Spawns the monitored solution's end scene with ``target_pose = pose``.

    Wrap it in ``ComputeIK``, which reads ``target_pose`` from the spawned state. A
    pose whose frame is unknown in the scene is spawned as a failure naming the
    frame and the closest known one. Marker: ``"pose frame"``.

    Args:
        name: The stage's name.
        monitor: The monitored stage, or its path below the task root.
        pose: The target pose (a FramePose, or a ``pin.SE3`` in the world frame).
        **kwargs: Passed on to ``Stage``.

    Properties:
        pose (FramePose): The target pose.
    """

    def __init__(
        self,
        name: str = "generate pose",
        monitor: Stage | str | None = None,
        pose: FramePose | pin.SE3 | None = None,
        **kwargs: Any,
    ) -> None:
        super().__init__(name, monitor, **kwargs)
        self.properties.declare(
            "pose", FramePose, description="The target pose, relative to a named frame."
        )
        if pose is not None:
            self.properties.set("pose", as_frame_pose(pose))

    def init(self, ctx: InitContext) -> None:
        """Require ``pose``."""
        super().init(ctx)
        try:
            self.require("pose", anonymous=True)
        except PropertyError as exc:
            ctx.error(self, exc.message)

    def generate(self, upstream: Solution) -> None:
        """Spawn one state with the target pose."""
        scene = self.upstream_scene(upstream)
        self.spawn_target(upstream, scene, self.properties.get("pose"))
