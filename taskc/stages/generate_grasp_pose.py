"""GenerateGraspPose: grasp candidates rotated about an object axis (MTC GenerateGraspPose)."""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import pinocchio as pin

from taskc.core.context import InitContext
from taskc.core.properties import PropertyError
from taskc.core.solution import Solution, SubTrajectory
from taskc.core.stage import Stage
from taskc.core.state import InterfaceState
from taskc.errors import TaskcError, unknown_name
from taskc.robot.model import RobotModel
from taskc.scene import PlanningScene
from taskc.spec.stages.generators import GenerateGraspPoseSpec
from taskc.stages._gen_common import StateSpec, apply_state, error_text, robot_of, task_robot
from taskc.stages._gen_pose import PoseGenerator
from taskc.stages.frames import FramePose

__all__ = ["GenerateGraspPose", "grasp_angles"]

_TAU = 2.0 * math.pi


def grasp_angles(angle_delta: float) -> list[float]:
    """``0, Δ, 2Δ, ...`` while ``|angle| < 2π``: ``⌈2π/|Δ|⌉`` angles (24 for π/12).

    Angles are ``i·Δ`` (not accumulated sums), so rounding never adds a candidate.
    """
    step = abs(float(angle_delta))
    n = math.ceil(_TAU / step - 1e-9)
    return [i * float(angle_delta) for i in range(n)]


class GenerateGraspPose(PoseGenerator):
    """Spawns grasp candidates about ``object``, with the end effector at ``pregrasp``.

    For each monitored solution (cheapest first) it spawns one state per angle of
    ``grasp_angles(angle_delta)``: the monitored end scene with the end effector's
    joints set to ``pregrasp``, and the properties

    * ``target_pose``: ``FramePose(object, rotation of angle about rotation_axis)``,
      the pose ComputeIK moves its ik_frame to;
    * ``pregrasp`` and ``grasp``: the end effector states, for the stages that open
      and close the hand.

    Each candidate's comment is ``"angle 1.05"``, and it carries a ``"grasp frame"``
    marker. A monitored scene without the object gives the failure
    ``"object 'X' not in scene"``; an unknown end effector or a pregrasp that is not
    a state of the end effector's group gives a failure saying so.

    Args:
        name: The stage's name.
        monitor: The monitored stage, or its path below the task root.
        eef: The end effector (inherited from the parent if not set).
        object: The object to grasp (inherited).
        angle_delta: Angle between candidates (rad, non-zero; negative turns the
            other way).
        rotation_axis: The axis of the object frame the candidates rotate about.
        pregrasp: The end effector's state before grasping (named state or joint map;
            inherited).
        grasp: Its state when grasping (inherited).
        **kwargs: Passed on to ``Stage``.

    Properties:
        eef (str): The end effector.
        object (str): The object frame.
        angle_delta (float): rad between candidates.
        rotation_axis (tuple, (0, 0, 1)): Axis in the object frame.
        pregrasp (any): End effector state before grasping.
        grasp (any): End effector state when grasping.
    """

    marker_name = "grasp frame"

    def __init__(
        self,
        name: str = "generate grasp pose",
        monitor: Stage | str | None = None,
        *,
        eef: str | None = None,
        object: str | None = None,
        angle_delta: float = GenerateGraspPoseSpec.default("angle_delta"),
        rotation_axis: Sequence[float] = GenerateGraspPoseSpec.default("rotation_axis"),
        pregrasp: StateSpec | None = None,
        grasp: StateSpec | None = None,
        **kwargs: Any,
    ) -> None:
        super().__init__(name, monitor, **kwargs)
        p = self.properties
        p.declare("eef", str, description="The end effector.")
        p.declare("object", str, description="The object to grasp.")
        p.declare(
            "angle_delta",
            float,
            GenerateGraspPoseSpec.default("angle_delta"),
            "Angle between grasp candidates (rad).",
        )
        p.declare(
            "rotation_axis",
            tuple,
            GenerateGraspPoseSpec.default("rotation_axis"),
            "Rotation axis in the object frame.",
        )
        p.declare("pregrasp", None, description="The end effector's state before grasping.")
        p.declare("grasp", None, description="The end effector's state when grasping.")
        p.configure_init_from("parent", ["eef", "object", "pregrasp", "grasp"])
        for key, value in (("eef", eef), ("object", object), ("pregrasp", pregrasp)):
            if value is not None:
                p.set(key, value)
        if grasp is not None:
            p.set("grasp", grasp)
        p.set("angle_delta", angle_delta)
        p.set("rotation_axis", tuple(float(v) for v in rotation_axis))

    def init(self, ctx: InitContext) -> None:
        """Check angle_delta and the axis; require eef, object, pregrasp (robot names too)."""
        super().init(ctx)
        if self.properties.get("angle_delta") == 0.0:
            ctx.error(self, "angle_delta must be non-zero")
        if np.linalg.norm(self.properties.get("rotation_axis")) == 0.0:
            ctx.error(self, "rotation_axis must not be zero")
        for name in ("eef", "object", "pregrasp"):
            try:
                self.require(name, anonymous=True)
            except PropertyError as exc:
                ctx.error(self, exc.message)
        robot = task_robot(ctx)
        eef, pregrasp = self.properties.get("eef", None), self.properties.get("pregrasp", None)
        if robot is None or eef is None:
            return
        if eef not in robot.end_effectors:
            ctx.error(self, unknown_name("end effector", eef, robot.end_effectors))
        elif pregrasp is not None:
            problem = _outside_group(robot, robot.end_effectors[eef].group, pregrasp)
            if problem:
                ctx.error(self, f"invalid pregrasp: {problem}")

    def check_upstream(self, scene: PlanningScene) -> str:
        """The object must be a frame of the monitored scene."""
        obj = self.properties.get("object")
        if not scene.has_frame(obj):
            return f"object '{obj}' not in scene"
        return ""

    def generate(self, upstream: Solution) -> None:
        """Spawn one candidate per angle."""
        base = self.upstream_scene(upstream)
        p = self.properties
        try:
            scene = self._pregrasp_scene(base, p.get("eef"), p.get("pregrasp"))
        except ValueError as exc:
            self.spawn(InterfaceState(base), SubTrajectory.failure(str(exc)))
            return
        obj = p.get("object")
        axis = np.asarray(p.get("rotation_axis"), dtype=float)
        axis = axis / np.linalg.norm(axis)
        states = {"pregrasp": p.get("pregrasp")}
        if p.get("grasp", None) is not None:
            states["grasp"] = p.get("grasp")
        for angle in grasp_angles(p.get("angle_delta")):
            rotation = pin.AngleAxis(angle, axis).matrix()
            target = FramePose(obj, pin.SE3(rotation, np.zeros(3)))
            self.spawn_target(
                upstream, scene, target, comment=f"angle {angle:.4g}", properties=dict(states)
            )

    @staticmethod
    def _pregrasp_scene(scene: PlanningScene, eef: str, pregrasp: StateSpec) -> PlanningScene:
        """``scene`` with the end effector at ``pregrasp``.

        Raises:
            ValueError: An unknown end effector, or a pregrasp that is not a state of
                the end effector's group.
        """
        robot = robot_of(scene)
        if eef not in robot.end_effectors:
            raise ValueError(unknown_name("end effector", eef, robot.end_effectors))
        group = robot.end_effectors[eef].group
        problem = _outside_group(robot, group, pregrasp)
        if problem:
            raise ValueError(f"invalid pregrasp: {problem}")
        try:
            q = apply_state(robot, np.array(scene.q), pregrasp)
        except TaskcError as exc:
            raise ValueError(f"invalid pregrasp: {error_text(exc)}") from None
        return scene.with_state(q)


def _outside_group(robot: RobotModel, group: str, spec: StateSpec) -> str:
    """Why ``spec`` sets joints outside ``group`` (``""`` if it does not)."""
    items = [spec] if isinstance(spec, str | Mapping) else list(spec)
    joints = set(robot.groups[group].joint_names) if group in robot.groups else set()
    for item in items:
        if isinstance(item, str):
            named = robot.named_states.get(item)
            if named is None:
                return unknown_name("named state", item, robot.named_states)
            if named.group != group:
                return (
                    f"named state '{item}' belongs to group '{named.group}', not to the "
                    f"end effector's group '{group}'"
                )
        else:
            outside = sorted(set(item) - joints)
            if outside:
                return f"joints {outside} are not in the end effector's group '{group}'"
    return ""
